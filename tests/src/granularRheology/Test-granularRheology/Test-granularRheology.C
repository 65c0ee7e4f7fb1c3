/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | rotatingGranularInterFoam
   \\    /   O peration     |
    \\  /    A nd           | An add-on to OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
    GPL-3.0-or-later.

    It is free software: you can redistribute it and/or modify it under the
    terms of the GNU General Public License as published by the Free Software
    Foundation, either version 3 of the License, or (at your option) any
    later version. It is distributed in the hope that it will be useful, but
    WITHOUT ANY WARRANTY; see <http://www.gnu.org/licenses/>.


Application
    Test-granularRheology

Description
    Unit tests of libgranularRheology (the mu(I) viscosity models muI,
    muIRegularised and the friction laws JFP, linear).

    Scalar checks call the per-point functions the field loops use
    (frictionLaw::mu, granularViscosityModel::evaluate,
    muIRegularised::pReg) and compare with values computed here from the
    equations (and a few literal values computed independently).

    Field checks (the mesh of the case given with -case, made by blockMesh;
    it must span 0 <= y <= H, with any patches): a linear shear
    U = (gammaDot y, 0, 0) with exact values on the non-coupled patches, a
    pressure p(x, y) set on cells and boundary faces; the models are built
    by viscosityModel::New from a dictionary and corrected; the registered
    fields nuGranular, I, muI are compared on every cell and every boundary
    face with the formula.

    The checks are in Test-granularRheologyPoints.C (per point) and
    Test-granularRheologyFields.C (fields); the shared equations in
    granularRheologyTestTools.H. Prints one line per check and exits 1 if
    any check fails.

\*---------------------------------------------------------------------------*/

#include "granularRheologyTestTools.H"

using namespace Foam;
using namespace Foam::testChecks;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    // ------------------------------------------------------------------ //
    // The flow: U = (gammaDot y, 0, 0), p(x, y) = p0 (1 - 2 y/H) + p1 x/L
    // ------------------------------------------------------------------ //

    const scalar gammaDot = 0.01;   // 1/s, small: cap, flow and zero

    const boundBox& bb = mesh.bounds();
    const scalar H = bb.max().y() - bb.min().y();
    const scalar L = bb.max().x() - bb.min().x();
    const scalar p0 = 8000;         // Pa
    const scalar p1 = 500;          // Pa

    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        fixedValueFvPatchVectorField::typeName
    );
    volScalarField p
    (
        IOobject("p", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimPressure, Zero),
        calculatedFvPatchScalarField::typeName
    );

    auto Uexact = [&](const vector& x)
    {
        return vector(gammaDot*(x.y() - bb.min().y()), 0, 0);
    };
    auto pExact = [&](const vector& x)
    {
        return
            p0*(1 - 2*(x.y() - bb.min().y())/H)
          + p1*(x.x() - bb.min().x())/L;
    };

    forAll(U, celli)
    {
        U[celli] = Uexact(mesh.C()[celli]);
        p[celli] = pExact(mesh.C()[celli]);
    }
    forAll(mesh.boundary(), patchi)
    {
        const vectorField& Cf = mesh.boundary()[patchi].Cf();
        fvPatchVectorField& Up = U.boundaryFieldRef()[patchi];
        fvPatchScalarField& pp = p.boundaryFieldRef()[patchi];
        if (!Up.coupled())
        {
            forAll(Up, facei)
            {
                Up[facei] = Uexact(Cf[facei]);
                pp[facei] = pExact(Cf[facei]);
            }
        }
        Info<< "    patch " << mesh.boundary()[patchi].name() << ": U "
            << Up.type() << ", " << Up.size() << " faces" << endl;
    }
    U.correctBoundaryConditions();
    p.correctBoundaryConditions();

    surfaceScalarField phi
    (
        IOobject("phi", runTime.timeName(), mesh),
        fvc::flux(U)
    );

    granularRheologyTest::testPointValues(U, phi);
    granularRheologyTest::testFieldPath(U, phi, p, gammaDot);

    return summary("Test-granularRheology");
}


// ************************************************************************* //

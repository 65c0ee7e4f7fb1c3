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

\*---------------------------------------------------------------------------*/

#include "rotatingFrame.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class GeoField, class CentreField>
Foam::tmp<GeoField> Foam::rotatingFrame::potentialField
(
    const word& name,
    const CentreField& C,
    const scalar t,
    const vector& gPotential
) const
{
    const dimensionedVector gp("g", dimAcceleration, gPotential);
    const dimensionedVector o("origin", dimLength, origin_);

    if (static_)
    {
        return tmp<GeoField>::New(name, gp & (C - o));
    }

    const dimensionedVector w("omega", dimless/dimTime, omega(t));

    return tmp<GeoField>::New
    (
        name,
        (gp & (C - o)) + 0.5*magSqr(w ^ (C - o))
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::rotatingFrame::gh
(
    const fvMesh& mesh,
    const scalar t,
    const vector& gPotential
) const
{
    return potentialField<volScalarField>("gh", mesh.C(), t, gPotential);
}


Foam::tmp<Foam::surfaceScalarField> Foam::rotatingFrame::ghf
(
    const fvMesh& mesh,
    const scalar t,
    const vector& gPotential
) const
{
    return potentialField<surfaceScalarField>("ghf", mesh.Cf(), t, gPotential);
}


Foam::tmp<Foam::scalarField> Foam::rotatingFrame::potential
(
    const pointField& x,
    const scalar t,
    const vector& gPotential
) const
{
    const vectorField r(x - origin_);
    tmp<scalarField> tphi(new scalarField(gPotential & r));
    if (!static_)
    {
        tphi.ref() += 0.5*magSqr(omega(t) ^ r);
    }
    return tphi;
}


void Foam::rotatingFrame::calcGh
(
    const scalar t,
    const vector& gPotential,
    volScalarField& gh,
    surfaceScalarField& ghf
) const
{
    gh = this->gh(gh.mesh(), t, gPotential);
    ghf = this->ghf(ghf.mesh(), t, gPotential);
}


Foam::tmp<Foam::volScalarField> Foam::rotatingFrame::centrifugalPotential
(
    const fvMesh& mesh,
    const scalar t
) const
{
    const dimensionedVector w("omega", dimless/dimTime, omega(t));
    const dimensionedVector o("origin", dimLength, origin_);

    return tmp<volScalarField>::New
    (
        "centrifugalPotential",
        0.5*magSqr(w ^ (mesh.C() - o))
    );
}


Foam::tmp<Foam::volVectorField> Foam::rotatingFrame::CoriolisForce
(
    const volScalarField& rho,
    const volVectorField& U,
    const scalar t
) const
{
    const dimensionedVector w("omega", dimless/dimTime, omega(t));

    return tmp<volVectorField>::New("CoriolisForce", (-2*rho)*(w ^ U));
}


Foam::tmp<Foam::volVectorField> Foam::rotatingFrame::centrifugalForce
(
    const volScalarField& rho,
    const scalar t
) const
{
    const fvMesh& mesh = rho.mesh();
    const dimensionedVector w("omega", dimless/dimTime, omega(t));
    const dimensionedVector o("origin", dimLength, origin_);

    return tmp<volVectorField>::New
    (
        "centrifugalForce",
        -rho*(w ^ (w ^ (mesh.C() - o)))
    );
}


Foam::tmp<Foam::volVectorField> Foam::rotatingFrame::EulerForce
(
    const volScalarField& rho,
    const scalar t
) const
{
    const fvMesh& mesh = rho.mesh();
    const dimensionedVector dw
    (
        "dOmegadt",
        dimless/sqr(dimTime),
        dOmegadt(t)*axis_
    );
    const dimensionedVector o("origin", dimLength, origin_);

    return tmp<volVectorField>::New("EulerForce", -rho*(dw ^ (mesh.C() - o)));
}


Foam::tmp<Foam::volVectorField> Foam::rotatingFrame::fictitiousForce
(
    const volScalarField& rho,
    const volVectorField& U,
    const scalar t
) const
{
    if (constantRate_)
    {
        return CoriolisForce(rho, U, t);
    }

    const fvMesh& mesh = rho.mesh();
    const dimensionedVector w("omega", dimless/dimTime, omega(t));
    const dimensionedVector dw
    (
        "dOmegadt",
        dimless/sqr(dimTime),
        dOmegadt(t)*axis_
    );
    const dimensionedVector o("origin", dimLength, origin_);

    return tmp<volVectorField>::New
    (
        "fictitiousForce",
        -rho*((2*(w ^ U)) + (dw ^ (mesh.C() - o)))
    );
}


// ************************************************************************* //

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

Application
    Test-navierSlip

Description
    Unit test of the navierSlip velocity condition on the patch "bottom" of
    a case whose 0/U gives it (type navierSlip; slipLength LAMBDA), with
    -slipLength LAMBDA passed to the test. For a cell velocity field with
    tangential and normal parts it checks, face by face, to 1e-12:
    - valueFraction = 1/(1 + lambda deltaCoeffs);
    - wall value = lambda deltaCoeffs/(1 + lambda deltaCoeffs) (I - n n).u_c
      and Navier's law u_wall = lambda (u_c,t - u_wall) deltaCoeffs, u.n = 0;
    - snGrad = (u_wall - u_c) deltaCoeffs and the implicit/explicit split
      used by the matrices (gradient and value coefficients);
    - after moving the mesh points (the channel stretched 2x in the wall
      normal direction) the same relations with the new deltaCoeffs (the
      coefficients are recomputed in updateCoeffs), and that the wall value
      did change;
    - write() and construction from the written dictionary, clone() and the
      mapping constructor give the same wall values;
    - slipLengthInDiameters with d gives lambda = n d; slipLength inf gives
      full slip (valueFraction 0, wall value = tangential cell value).
    Exits with status 1 if any check fails.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "navierSlipFvPatchVectorField.H"
#include "directFvPatchFieldMapper.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "testChecks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

using namespace testChecks;


static scalar maxDiff(const vectorField& a, const vectorField& b)
{
    return gMax(mag(a - b)());
}


// Check the relations of the condition on its patch for the current mesh;
// returns the wall values
static tmp<vectorField> checkRelations
(
    const word& label,
    const navierSlipFvPatchVectorField& pf,
    const scalar lambda,
    const scalar tol
)
{
    const fvPatch& p = pf.patch();
    const scalarField& dc = p.deltaCoeffs();
    const vectorField nf(p.nf());
    const vectorField uc(pf.patchInternalField());
    const vectorField ucT(uc - nf*(nf & uc));

    const scalarField fExpected(1.0/(1.0 + lambda*dc));
    checkError
    (
        label + ": max |valueFraction - 1/(1 + lambda deltaCoeffs)|",
        gMax(mag(pf.valueFraction() - fExpected)()),
        tol
    );

    const vectorField& uw = pf;
    checkError
    (
        label + ": max |u_wall - lambda dc/(1 + lambda dc) u_c,t| / |u_c|",
        maxDiff(uw, (lambda*dc/(1.0 + lambda*dc))*ucT)/gMax(mag(uc)()),
        tol
    );
    checkError
    (
        label + ": max |u_wall - lambda (u_c,t - u_wall) dc| / |u_c|",
        maxDiff(uw, lambda*dc*(ucT - uw))/gMax(mag(uc)()),
        tol
    );
    checkError
    (
        label + ": max |u_wall . n| / |u_c|",
        gMax(mag(nf & uw)())/gMax(mag(uc)()),
        tol
    );

    const vectorField sng(pf.snGrad());
    const scalar gradScale = gMax(mag(sng)());
    checkError
    (
        label + ": max |snGrad - (u_wall - u_c) dc| / |snGrad|",
        maxDiff(sng, dc*(uw - uc))/gradScale,
        tol
    );
    checkError
    (
        label + ": max |snGrad - (gradInternalCoeffs u_c + gradBoundaryCoeffs)|"
        " / |snGrad|",
        maxDiff
        (
            sng,
            cmptMultiply(pf.gradientInternalCoeffs()(), uc)
          + pf.gradientBoundaryCoeffs()()
        )/gradScale,
        tol
    );
    checkError
    (
        label + ": max |u_wall - (valueInternalCoeffs u_c + valueBoundaryCoeffs)|"
        " / |u_c|",
        maxDiff
        (
            uw,
            cmptMultiply(pf.valueInternalCoeffs(p.weights())(), uc)
          + pf.valueBoundaryCoeffs(p.weights())()
        )/gMax(mag(uc)()),
        tol
    );

    return tmp<vectorField>::New(uw);
}


int main(int argc, char *argv[])
{
    argList::addOption("slipLength", "value", "slip length of 0/U bottom");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const scalar lambda = args.get<scalar>("slipLength");
    const scalar tol = 1e-12;

    volVectorField U
    (
        IOobject
        (
            "U",
            runTime.timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        ),
        mesh
    );

    const label patchi = mesh.boundaryMesh().findPatchID("bottom");
    if (patchi < 0)
    {
        FatalErrorInFunction << "no patch bottom" << exit(FatalError);
    }
    const fvPatch& patch = mesh.boundary()[patchi];

    if (!isA<navierSlipFvPatchVectorField>(U.boundaryField()[patchi]))
    {
        Info<< "FAILED: U on bottom is "
            << U.boundaryField()[patchi].type() << ", not navierSlip" << endl;
        return 1;
    }
    const navierSlipFvPatchVectorField& ns =
        refCast<const navierSlipFvPatchVectorField>
        (
            U.boundaryField()[patchi]
        );

    checkError("slipLength() - lambda", ns.slipLength() - lambda, tol);

    // Cell velocities with tangential (x, z) and normal (y) parts varying
    // along the wall
    const volVectorField& C = mesh.C();
    forAll(U, celli)
    {
        const vector& c = C[celli];
        U[celli] = vector(2 + 3*c.x(), 0.7 - c.y(), 0.5*c.x());
    }
    U.correctBoundaryConditions();

    const vectorField uw0(checkRelations("initial mesh", ns, lambda, tol));

    // Stretch the mesh 2x in y: the wall-normal distance of the cell centres
    // doubles, the slip length must not
    {
        pointField newPoints(mesh.points());
        newPoints.replace(vector::Y, 2*newPoints.component(vector::Y));
        runTime++;
        mesh.movePoints(newPoints);
    }
    U.correctBoundaryConditions();

    const vectorField uw1(checkRelations("moved mesh", ns, lambda, tol));
    if (lambda > 0)
    {
        const scalar change = maxDiff(uw0, uw1)/gMax(mag(uw0)());
        checkTrue
        (
            "the wall value changed with the mesh: max relative change "
          + str(change) + " (must exceed 1e-3)",
            change > 1e-3
        );
    }

    // write() and re-read
    {
        OStringStream os;
        ns.write(os);
        Info<< "written entry:" << nl << os.str().c_str() << endl;

        IStringStream is(os.str());
        const dictionary dict(is);
        tmp<fvPatchVectorField> tre
        (
            fvPatchVectorField::New(patch, U, dict)
        );
        const navierSlipFvPatchVectorField& re =
            refCast<const navierSlipFvPatchVectorField>(tre());
        checkError("re-read: slipLength - lambda", re.slipLength() - lambda, tol);
        checkError
        (
            "re-read: max |u_wall(re-read) - u_wall| / |u_wall|",
            maxDiff(re, ns)/max(gMax(mag(ns)()), SMALL),
            tol
        );
        checkRelations("re-read", re, lambda, tol);
    }

    // clone() and the mapping constructor (identity map)
    {
        tmp<fvPatchVectorField> tcl(ns.clone(U));
        tcl.ref().evaluate();
        checkError
        (
            "clone: max |u_wall(clone) - u_wall|",
            maxDiff(tcl(), ns),
            tol
        );

        const labelList addr(identity(patch.size()));
        directFvPatchFieldMapper mapper(addr);
        tmp<fvPatchVectorField> tmapped
        (
            fvPatchVectorField::New(ns, patch, U, mapper)
        );
        tmapped.ref().evaluate();
        checkError
        (
            "mapped: max |u_wall(mapped) - u_wall|",
            maxDiff(tmapped(), ns),
            tol
        );
        checkRelations
        (
            "mapped",
            refCast<const navierSlipFvPatchVectorField>(tmapped()),
            lambda,
            tol
        );
    }

    // Slip length in grain diameters: 4 x 0.025 m = 0.1 m
    {
        IStringStream is
        (
            "type navierSlip; slipLengthInDiameters 4; d 0.025;"
            " value uniform (0 0 0);"
        );
        const dictionary dict(is);
        tmp<fvPatchVectorField> tpf(fvPatchVectorField::New(patch, U, dict));
        const navierSlipFvPatchVectorField& pf =
            refCast<const navierSlipFvPatchVectorField>(tpf());
        checkError("diameters: slipLength() - 0.1", pf.slipLength() - 0.1, tol);
        checkRelations("diameters", pf, 0.1, tol);
    }

    // Infinite slip length: full slip
    {
        IStringStream is("type navierSlip; slipLength inf;");
        const dictionary dict(is);
        tmp<fvPatchVectorField> tpf(fvPatchVectorField::New(patch, U, dict));
        const navierSlipFvPatchVectorField& pf =
            refCast<const navierSlipFvPatchVectorField>(tpf());

        const vectorField nf(patch.nf());
        const vectorField uc(pf.patchInternalField());
        checkTrue("slipLength inf is full slip", pf.fullSlip());
        checkError
        (
            "inf: max valueFraction",
            gMax(mag(pf.valueFraction())()),
            tol
        );
        checkError
        (
            "inf: max |u_wall - (I - n n).u_c| / |u_c|",
            maxDiff(pf, uc - nf*(nf & uc))/gMax(mag(uc)()),
            tol
        );
    }

    return summary("Test-navierSlip");
}


// ************************************************************************* //

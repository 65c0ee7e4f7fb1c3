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


Description
    Test-granularRheology, part two: the field path. The models are built
    by viscosityModel::New from a dictionary and corrected for the shear
    U = (gammaDot y, 0, 0) and the pressure set on the mesh; the registered
    fields nuGranular, I, muI are compared on every cell and every
    boundary face with the formula; then the rest state before the
    pressure field exists.

\*---------------------------------------------------------------------------*/

#include "granularRheologyTestTools.H"

using namespace Foam;
using namespace Foam::testChecks;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

void granularRheologyTest::testFieldPath
(
    const volVectorField& U,
    const surfaceScalarField& phi,
    const volScalarField& p,
    const scalar gammaDot
)
{
    const fvMesh& mesh = U.mesh();
    const Time& runTime = mesh.time();

    Info<< nl << "Field path: strain rate of U = (gammaDot y, 0, 0)" << nl
        << endl;
    {
        // What the models get from viscosityModel::strainRate()
        const volScalarField sr
        (
            std::sqrt(2.0)*mag(symm(fvc::grad(U)))
        );
        scalar errC = 0, errB = 0;
        forAll(sr, celli)
        {
            errC = max(errC, mag(sr[celli] - gammaDot)/gammaDot);
        }
        forAll(sr.boundaryField(), patchi)
        {
            forAll(sr.boundaryField()[patchi], facei)
            {
                errB = max
                (
                    errB,
                    mag(sr.boundaryField()[patchi][facei] - gammaDot)
                   /gammaDot
                );
            }
        }
        checkRel("strain rate in the cells = gammaDot (max rel. error)",
            errC, 0, 1e-10, 1);
        checkRel("strain rate on the boundary = gammaDot (max rel. error)",
            errB, 0, 1e-10, 1);
    }

    Info<< nl << "Field path: muI" << nl << endl;
    {
        autoPtr<viscosityModel> model
        (
            makeModel
            (
                "transportModel muI; muICoeffs {" + coeffs() + "} rho 1470;",
                U, phi
            )
        );
        model->correct();

        checkFields
        (
            "muI",
            mesh,
            gammaDot,
            p,
            [](scalar g, scalar pv, scalar& I, scalar& mu, scalar& eta)
            {
                // p <= 0: I is not defined (the model writes a large
                // value), mu -> mu_2; compare I and mu only where p > 0
                I = (pv > 0) ? dp*g/std::sqrt(pv/rho_p) : 0;
                mu = (pv > 0) ? muJFP(I) : mu_2;
                eta = etaThesis(g, pv, muJFP);
                if (pv <= 0)
                {
                    I = dp*g/1e-150;
                }
            },
            1e-9,
            nuMax
        );

        const volScalarField& nu = model->nu()();
        checkTrue("nu() is the registered field nuGranular",
            &nu == &mesh.lookupObject<volScalarField>("nuGranular"));
        checkTrue("nu(patchi) = boundary values of nu()",
            mag(gMax(model->nu(0)() - nu.boundaryField()[0])) == 0);
    }

    Info<< nl << "Field path: muI with frictionLaw linear, p named pTest"
        << nl << endl;
    {
        volScalarField pTest
        (
            IOobject("pTest", runTime.timeName(), mesh),
            p
        );
        autoPtr<viscosityModel> model
        (
            makeModel
            (
                "transportModel muI; muICoeffs { frictionLaw linear;"
                " mu_s 0.364; b 1.02; d 0.5e-3; rho_p 2450; p pTest; }"
                " rho 1470;",
                U, phi
            )
        );
        model->correct();

        checkFields
        (
            "muI linear",
            mesh,
            gammaDot,
            pTest,
            [](scalar g, scalar pv, scalar& I, scalar& mu, scalar& eta)
            {
                I = (pv > 0) ? dp*g/std::sqrt(pv/rho_p) : dp*g/1e-150;
                mu = muLinear(I);
                eta = etaThesis(g, pv, muLinear);
            },
            1e-9,
            nuMax
        );
    }

    Info<< nl << "Field path: muIRegularised (coefficients from muICoeffs)"
        << nl << endl;
    {
        autoPtr<viscosityModel> model
        (
            makeModel
            (
                "transportModel muIRegularised; muICoeffs {" + coeffs()
              + "} rho 1470;",
                U, phi
            )
        );
        model->correct();

        checkFields
        (
            "muIRegularised",
            mesh,
            gammaDot,
            p,
            [](scalar g, scalar pv, scalar& I, scalar& mu, scalar& eta)
            {
                // p >= -8500 Pa here: pRegExact loses digits for p < 0
                // (relative ~ p^2 eps/lambda_p^2); use the exact identity
                const scalar s = std::sqrt(pv*pv + lambdaP*lambdaP);
                const scalar pr =
                    (pv >= 0) ? 0.5*(pv + s) : 0.5*lambdaP*lambdaP/(s - pv);
                I = dp*g/std::sqrt(pr/rho_p);
                mu = muJFP(I);
                eta = mu*pr/std::sqrt(g*g + lambdaEta*lambdaEta);
            },
            1e-9,
            1e6
        );
    }

    Info<< nl << "Field path: muIRegularised with a binding cap nuMax 50"
        << nl << endl;
    {
        autoPtr<viscosityModel> model
        (
            makeModel
            (
                "transportModel muIRegularised; muIRegularisedCoeffs {"
              + coeffs() + " nuMax 50; lambda_eta 2e-3; lambda_p 10;}"
                " rho 1470;",
                U, phi
            )
        );
        model->correct();

        const label nCapped = checkFields
        (
            "muIRegularised capped",
            mesh,
            gammaDot,
            p,
            [](scalar g, scalar pv, scalar& I, scalar& mu, scalar& eta)
            {
                const scalar lp = 10, le = 2e-3;
                const scalar s = std::sqrt(pv*pv + lp*lp);
                const scalar pr =
                    (pv >= 0) ? 0.5*(pv + s) : 0.5*lp*lp/(s - pv);
                I = dp*g/std::sqrt(pr/rho_p);
                mu = muJFP(I);
                eta = std::min
                (
                    mu*pr/std::sqrt(g*g + le*le),
                    rhoG*50
                );
            },
            1e-9,
            50
        );
        checkTrue("muIRegularised capped: some points at the cap",
            nCapped > 0);
    }

    Info<< nl << "Field path: no pressure field yet (rest state)" << nl
        << endl;
    {
        autoPtr<viscosityModel> model
        (
            makeModel
            (
                "transportModel muI; muICoeffs {" + coeffs()
              + " p pNotThere;} rho 1470;",
                U, phi
            )
        );
        model->correct();
        const volScalarField& nu = model->nu()();
        const volScalarField& I =
            mesh.lookupObject<volScalarField>("I");
        const volScalarField& mu =
            mesh.lookupObject<volScalarField>("muI");

        checkRel("rest: min nu = nuMax", gMin(nu), nuMax, 0);
        checkRel("rest: max nu = nuMax", gMax(nu), nuMax, 0);
        checkRel("rest: wall nu = nuMax", gMin(model->nu(0)()), nuMax, 0);
        checkRel("rest: max I = 0", gMax(I), 0, 0, 1);
        checkRel("rest: mu = mu_s", gMax(mu), mu_s, 0);
    }
}


// ************************************************************************* //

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
    Test-granularRheology, part one: the friction laws and the per-point
    functions of muI and muIRegularised against the equations and literal
    values.

\*---------------------------------------------------------------------------*/

#include "granularRheologyTestTools.H"
#include "muIRegularised.H"
#include "frictionLaw.H"

using namespace Foam;
using namespace Foam::testChecks;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

void granularRheologyTest::testPointValues
(
    const volVectorField& U,
    const surfaceScalarField& phi
)
{
    Info<< nl << "Friction laws" << nl << endl;
    {
        IStringStream is(coeffs());
        dictionary dict(is);
        autoPtr<frictionLaw> jfp(frictionLaw::New(dict));
        checkTrue("default frictionLaw is JFP", jfp->type() == "JFP");
        checkRel("JFP mu(0) = mu_s", jfp->mu(0), mu_s, 0);
        checkRel("JFP mu(I0) = (mu_s + mu_2)/2", jfp->mu(I0), 0.5*(mu_s+mu_2),
            1e-15);
        checkRel("JFP mu(1e12) -> mu_2", jfp->mu(1e12), mu_2, 1e-12);
        checkRel("JFP mu(VGREAT) = mu_2", jfp->mu(VGREAT), mu_2, 1e-15);
        checkRel("JFP mu(0.1)", jfp->mu(0.1), muJFP(0.1), 1e-14);
        checkRel("JFP mu(0.1), literal 0.364 + 0.285/3.79",
            jfp->mu(0.1), 0.364 + 0.285/3.79, 1e-14);
        checkRel("JFP mu(-1) = mu_s (I < 0 as 0)", jfp->mu(-1), mu_s, 0);
        checkTrue("JFP mu increasing",
            jfp->mu(0.01) < jfp->mu(0.1) && jfp->mu(0.1) < jfp->mu(1));

        IStringStream is2
        (
            "frictionLaw linear; mu_s 0.364; b 1.02;"
        );
        dictionary dict2(is2);
        autoPtr<frictionLaw> lin(frictionLaw::New(dict2));
        checkTrue("frictionLaw linear selected", lin->type() == "linear");
        checkRel("linear mu(0) = mu_s", lin->mu(0), mu_s, 0);
        checkRel("linear mu(0.5) = mu_s + b/2", lin->mu(0.5), mu_s + 0.51,
            1e-15);
        checkRel("linear mu(0.5), literal 0.874", lin->mu(0.5), 0.874, 1e-15);
    }

    Info<< nl << "Model muI: per-point values" << nl << endl;
    {
        autoPtr<viscosityModel> model
        (
            makeModel
            (
                "transportModel muI; muICoeffs {" + coeffs() + "} rho 1470;",
                U, phi
            )
        );
        const granularViscosityModel& m =
            refCast<const granularViscosityModel>(model());

        checkTrue("muI selected", model->type() == "muI");
        checkRel("muI default nuMax = 100 m2/s", m.nuMax(), 100, 0);
        checkRel("muI rho_grain from the phase's rho", m.rhoGrain(), rhoG, 0);
        checkRel("muI etaMax = rho nuMax", m.etaMax(), rhoG*nuMax, 1e-15);

        scalar I, mu, eta;
        m.evaluate(10, 1000, I, mu, eta);
        checkRel("I(10 1/s, 1000 Pa), literal", I, 0.007826237921249264,
            1e-13);
        checkRel("mu(10 1/s, 1000 Pa), literal", mu, 0.3717764078479056,
            1e-13);
        checkRel("eta(10 1/s, 1000 Pa), literal (Pa s)", eta,
            37.17764078479056, 1e-13);
        checkRel("nu(10 1/s, 1000 Pa) = eta/rho (m2/s)", m.nuGrain(10, 1000),
            0.02529091209849698, 1e-13);
        checkRel("eta(0.1 1/s, 2000 Pa), literal", m.eta(0.1, 2000),
            7281.130375060234, 1e-13);
        checkRel("eta(0.3 1/s, 5e4 Pa) formula", m.eta(0.3, 5e4),
            etaThesis(0.3, 5e4, muJFP), 1e-13);
        checkRel("eta(1e-2 1/s, 1e5 Pa) = cap", m.eta(1e-2, 1e5),
            rhoG*nuMax, 0);
        checkRel("eta(1e-30 1/s, 1000 Pa) = cap", m.eta(1e-30, 1000),
            rhoG*nuMax, 0);
        checkRel("eta(0, 1000 Pa) = cap", m.eta(0, 1000), rhoG*nuMax, 0);
        checkRel("I(0, 1000 Pa) = 0", m.inertialNumber(0, 1000), 0, 0, 1);
        checkRel("mu(0, 1000 Pa) = mu_s", m.friction(0, 1000), mu_s, 0);
        checkRel("eta(10 1/s, 0 Pa) = 0", m.eta(10, 0), 0, 0, 1);
        checkRel("eta(0, 0 Pa) = 0", m.eta(0, 0), 0, 0, 1);
        checkRel("eta(10 1/s, -500 Pa) = 0", m.eta(10, -500), 0, 0, 1);
        checkRel("eta(0, -500 Pa) = 0", m.eta(0, -500), 0, 0, 1);
        checkRel("eta(10 1/s, 1e-12 Pa) -> 0 (~ mu_2 p/g)", m.eta(10, 1e-12),
            mu_2*1e-13, 1e-3);
        checkRel("mu(10 1/s, 0 Pa) = mu_2 (I -> infinity)", m.friction(10, 0),
            mu_2, 1e-15);

        checkFiniteBounded("muI", m);
    }

    Info<< nl << "Model muIRegularised: per-point values" << nl << endl;
    {
        autoPtr<viscosityModel> model
        (
            makeModel
            (
                "transportModel muIRegularised; muIRegularisedCoeffs {"
              + coeffs() + "} rho 1470;",
                U, phi
            )
        );
        const viscosityModels::muIRegularised& m =
            refCast<const viscosityModels::muIRegularised>(model());

        checkTrue("muIRegularised selected",
            model->type() == "muIRegularised");
        checkRel("default lambda_eta = 1e-3 1/s", m.lambdaEta(), 1e-3, 0);
        checkRel("default lambda_p = 1e-3 Pa", m.lambdaP(), 1e-3, 0);
        checkRel("default nuMax = 1e6 m2/s", m.nuMax(), 1e6, 0);

        // p_reg
        checkRel("p_reg(1000 Pa) -> p (rel. difference (lambda_p/2p)^2)",
            m.pReg(1000), 1000, 1e-12);
        checkRel("p_reg(1000 Pa) = (p + sqrt(p^2 + lambda_p^2))/2",
            m.pReg(1000), pRegExact(1000), 1e-15);
        checkRel("p_reg(1 Pa) = (1 + sqrt(1 + 1e-6))/2", m.pReg(1),
            pRegExact(1), 1e-15);
        checkRel("p_reg(0) = lambda_p/2", m.pReg(0), 0.5e-3, 1e-15);
        checkRel("p_reg(-1e-3 Pa) = (sqrt 2 - 1) 1e-3/2", m.pReg(-1e-3),
            0.5e-3*(std::sqrt(2.0) - 1), 1e-12);
        checkRel("p_reg(-1e4 Pa) = lambda_p^2/(4 |p|) (-> 0)", m.pReg(-1e4),
            1e-6/4e4, 1e-8);
        checkTrue("p_reg(-1e4 Pa) > 0", m.pReg(-1e4) > 0);
        checkRel("p_reg(-1e8 Pa) = lambda_p^2/(4 |p|) = 2.5e-15 (-> 0)",
            m.pReg(-1e8), 2.5e-15, 1e-8);

        // Limits
        checkRel("gammaDot = 10 >> lambda_eta, p = 1000 >> lambda_p: "
            "eta -> muI's eta (literal)", m.eta(10, 1000),
            37.17764078479056, 1e-8);
        checkRel("gammaDot = 10, p = 1000: eta formula", m.eta(10, 1000),
            etaReg(10, 1000), 1e-13);
        checkRel("gammaDot = 0: eta = mu_s p_reg/lambda_eta, literal",
            m.eta(0, 1000), 364000.00000009104, 1e-13);
        checkRel("gammaDot = 0, p = 1000 Pa: mu = mu_s", m.friction(0, 1000),
            mu_s, 0);
        checkRel("gammaDot = 1e-3, p = 50 Pa: formula", m.eta(1e-3, 50),
            etaReg(1e-3, 50), 1e-13);
        checkRel("gammaDot = 1, p = 0: eta = mu(I(lambda_p/2)) lambda_p/2/"
            "sqrt(1 + lambda_eta^2)", m.eta(1, 0), etaReg(1, 0), 1e-13);
        checkTrue("p = -1e4 Pa: 0 < eta < 1e-10 Pa s (-> 0)",
            m.eta(1, -1e4) > 0 && m.eta(1, -1e4) < 1e-10);
        checkTrue("stress eta gammaDot < mu_2 p_reg (no capped plug)",
            m.eta(1e-4, 1e4)*1e-4 < mu_2*m.pReg(1e4));

        checkFiniteBounded("muIRegularised", m);
    }
}


// ************************************************************************* //

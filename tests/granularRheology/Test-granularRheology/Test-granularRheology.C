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

    Prints one line per check and exits 1 if any check fails.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "viscosityModel.H"
#include "granularViscosityModel.H"
#include "muIRegularised.H"
#include "frictionLaw.H"
#include "IStringStream.H"
#include "testChecks.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

using namespace testChecks;

// The thesis' coefficients
const scalar mu_s = 0.364;
const scalar mu_2 = 0.649;
const scalar I0 = 0.279;
const scalar dp = 0.5e-3;
const scalar rho_p = 2450;
const scalar rhoG = 1470;
const scalar nuMax = 100;
const scalar lambdaEta = 1e-3;
const scalar lambdaP = 1e-3;
const scalar bLin = 1.02;


// The equations, written out independently of the library
scalar muJFP(const scalar I)
{
    return (I > 0) ? mu_s + (mu_2 - mu_s)/(I0/I + 1) : mu_s;
}

scalar muLinear(const scalar I)
{
    return mu_s + bLin*I;
}

// Thesis model (p > 0, gammaDot > 0 unless capped)
scalar etaThesis(const scalar g, const scalar p, scalar (*law)(scalar))
{
    if (p <= 0)
    {
        return 0;
    }
    if (g == 0)
    {
        return rhoG*nuMax;
    }
    const scalar I = dp*g/std::sqrt(p/rho_p);
    return std::min(law(I)*p/g, rhoG*nuMax);
}

scalar pRegExact(const scalar p)
{
    return 0.5*(p + std::sqrt(p*p + lambdaP*lambdaP));
}

// Regularised model (p not much below -lambda_p: no cancellation here)
scalar etaReg(const scalar g, const scalar p)
{
    const scalar pr = pRegExact(p);
    const scalar I = dp*g/std::sqrt(pr/rho_p);
    return muJFP(I)*pr/std::sqrt(g*g + lambdaEta*lambdaEta);
}


string coeffs(const word& extra = word::null)
{
    return
        "mu_s 0.364; mu_2 0.649; I0 0.279; d 0.5e-3; rho_p 2450;"
        " phi 0.6; " + extra;
}


autoPtr<viscosityModel> makeModel
(
    const string& text,
    const volVectorField& U,
    const surfaceScalarField& phi
)
{
    IStringStream is(text);
    dictionary dict(is);
    dict.name() = "Test-granularRheology:grains";
    return viscosityModel::New("nu1", dict, U, phi);
}


bool finite3(const scalar a, const scalar b, const scalar c)
{
    return std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
}


// Compare the registered fields of a granular model with the formulae
// expected(g, p, I, mu, eta) on every cell and every non-empty boundary face
template<class Expected>
label checkFields
(
    const std::string& tag,
    const fvMesh& mesh,
    const scalar gammaDot,
    const volScalarField& p,
    const Expected& expected,
    const scalar tol,
    const scalar nuCap
)
{
    const volScalarField& nu =
        mesh.lookupObject<volScalarField>(granularViscosityModel::nuName);
    const volScalarField& I =
        mesh.lookupObject<volScalarField>(granularViscosityModel::IName);
    const volScalarField& mu =
        mesh.lookupObject<volScalarField>(granularViscosityModel::muName);

    scalar errNu = 0, errI = 0, errMu = 0;
    label nPoints = 0, nCapped = 0, nZero = 0, nFlow = 0;

    auto compare = [&](const scalar pv, const scalar nuv, const scalar Iv,
                       const scalar muv)
    {
        scalar Ie, mue, etae;
        expected(gammaDot, pv, Ie, mue, etae);
        const scalar nue = etae/rhoG;
        errNu = max(errNu, mag(nuv - nue)/max(nue, 1e-30));
        if (nue == 0)
        {
            errNu = max(errNu, mag(nuv));   // exactly zero expected
        }
        errI = max(errI, mag(Iv - Ie)/max(Ie, 1e-30));
        errMu = max(errMu, mag(muv - mue)/mue);
        ++nPoints;
        if (nue >= nuCap*(1 - 1e-12)) ++nCapped;
        else if (nue == 0) ++nZero;
        else ++nFlow;
    };

    forAll(nu, celli)
    {
        compare(p[celli], nu[celli], I[celli], mu[celli]);
    }

    const label nCells = nPoints;

    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& pp = mesh.boundary()[patchi];
        if (pp.coupled() || pp.size() == 0)
        {
            continue;
        }
        forAll(pp, facei)
        {
            compare
            (
                p.boundaryField()[patchi][facei],
                nu.boundaryField()[patchi][facei],
                I.boundaryField()[patchi][facei],
                mu.boundaryField()[patchi][facei]
            );
        }
    }

    Info<< "    " << tag.c_str() << ": " << nCells << " cells and "
        << nPoints - nCells << " boundary faces: " << nCapped
        << " capped, " << nZero << " zero, " << nFlow << " flowing" << endl;

    checkRel(tag + ": max rel. error of nuGranular", errNu, 0, tol, 1);
    checkRel(tag + ": max rel. error of I", errI, 0, tol, 1);
    checkRel(tag + ": max rel. error of muI", errMu, 0, tol, 1);
    checkTrue(tag + ": boundary faces compared", nPoints > nCells);

    return nCapped;
}

} // End anonymous namespace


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

        bool allFinite = true;
        bool allBounded = true;
        for (const scalar g : {0.0, 1e-300, 1e-12, 1e-3, 1.0, 1e6})
        {
            for
            (
                const scalar pv
              : {-1e8, -1.0, -1e-300, 0.0, 1e-300, 1e-12, 1.0, 1e8}
            )
            {
                m.evaluate(g, pv, I, mu, eta);
                allFinite = allFinite && finite3(I, mu, eta);
                allBounded = allBounded
                    && eta >= 0 && eta <= m.etaMax() && I >= 0;
            }
        }
        checkTrue("muI: I, mu, eta finite for gammaDot in [0, 1e6],"
            " p in [-1e8, 1e8]", allFinite);
        checkTrue("muI: 0 <= eta <= etaMax, I >= 0 there", allBounded);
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

        bool allFinite = true;
        bool allBounded = true;
        scalar I, mu, eta;
        for (const scalar g : {0.0, 1e-300, 1e-12, 1e-3, 1.0, 1e6})
        {
            for
            (
                const scalar pv
              : {-1e8, -1.0, -1e-300, 0.0, 1e-300, 1e-12, 1.0, 1e8}
            )
            {
                m.evaluate(g, pv, I, mu, eta);
                allFinite = allFinite && finite3(I, mu, eta);
                allBounded = allBounded
                    && eta >= 0 && eta <= m.etaMax() && I >= 0;
            }
        }
        checkTrue("muIRegularised: I, mu, eta finite for gammaDot in"
            " [0, 1e6], p in [-1e8, 1e8]", allFinite);
        checkTrue("muIRegularised: 0 <= eta <= etaMax, I >= 0 there",
            allBounded);
    }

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

    return summary("Test-granularRheology");
}


// ************************************************************************* //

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
    The shared part of Test-granularRheology: the thesis' coefficients, the
    equations written out independently of the library, the construction
    of a model from text, and the checks used by both halves (the
    per-point values and the field path).

\*---------------------------------------------------------------------------*/

#ifndef granularRheologyTestTools_H
#define granularRheologyTestTools_H

#include "fvCFD.H"
#include "viscosityModel.H"
#include "granularViscosityModel.H"
#include "IStringStream.H"
#include "testChecks.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace granularRheologyTest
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
inline scalar muJFP(const scalar I)
{
    return (I > 0) ? mu_s + (mu_2 - mu_s)/(I0/I + 1) : mu_s;
}

inline scalar muLinear(const scalar I)
{
    return mu_s + bLin*I;
}

// Thesis model (p > 0, gammaDot > 0 unless capped)
inline scalar etaThesis(const scalar g, const scalar p, scalar (*law)(scalar))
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

inline scalar pRegExact(const scalar p)
{
    return 0.5*(p + std::sqrt(p*p + lambdaP*lambdaP));
}

// Regularised model (p not much below -lambda_p: no cancellation here)
inline scalar etaReg(const scalar g, const scalar p)
{
    const scalar pr = pRegExact(p);
    const scalar I = dp*g/std::sqrt(pr/rho_p);
    return muJFP(I)*pr/std::sqrt(g*g + lambdaEta*lambdaEta);
}


inline string coeffs(const word& extra = word::null)
{
    return
        "mu_s 0.364; mu_2 0.649; I0 0.279; d 0.5e-3; rho_p 2450;"
        " phi 0.6; " + extra;
}


inline autoPtr<viscosityModel> makeModel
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


inline bool finite3(const scalar a, const scalar b, const scalar c)
{
    return std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
}


// Compare the registered fields of a granular model with the formulae
// expected(g, p, I, mu, eta) on every cell and every non-empty boundary face
template<class Expected>
inline label checkFields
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

// I, mu and eta of the model finite, 0 <= eta <= etaMax and I >= 0 on a
// grid of strain rates and pressures from the extremes to the ordinary
inline void checkFiniteBounded
(
    const std::string& tag,
    const granularViscosityModel& m
)
{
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
    checkTrue(tag + ": I, mu, eta finite for gammaDot in [0, 1e6],"
        " p in [-1e8, 1e8]", allFinite);
    checkTrue(tag + ": 0 <= eta <= etaMax, I >= 0 there", allBounded);
}


//- Friction laws and per-point values of muI and muIRegularised
void testPointValues(const volVectorField& U, const surfaceScalarField& phi);

//- The registered fields of the models for the shear U (rate gammaDot)
//  and the pressure p set on the mesh
void testFieldPath
(
    const volVectorField& U,
    const surfaceScalarField& phi,
    const volScalarField& p,
    const scalar gammaDot
);

} // End namespace granularRheologyTest

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

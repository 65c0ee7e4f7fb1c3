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

#include "faultGuard.H"
#include "granularInput.H"
#include "fvcSurfaceIntegrate.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * //

constexpr Foam::scalar Foam::faultGuard::maxCoAbortDefault;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::faultGuard::faultGuard(const Time& runTime)
:
    runTime_(runTime),
    maxCoAbort_(maxCoAbortDefault)
{
    read();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::faultGuard::read()
{
    OStringStream what;
    what<< "the Courant number above which the run stops as unstable,"
        << " default " << maxCoAbortDefault;

    maxCoAbort_ = granularInput::getScalarInRangeOrDefault
    (
        runTime_.controlDict(), "maxCoAbort", dimless, maxCoAbortDefault,
        granularInput::interval::gt(0), what.str()
    );
}


Foam::scalar Foam::faultGuard::courantNumber
(
    const surfaceScalarField& phi
) const
{
    const fvMesh& mesh = phi.mesh();

    if (!mesh.nInternalFaces())
    {
        return 0;
    }

    return
        0.5*gMax
        (
            fvc::surfaceSum(mag(phi))().primitiveField()/mesh.V().field()
        )*runTime_.deltaTValue();
}


void Foam::faultGuard::check
(
    const volVectorField& U,
    const volScalarField& p_rgh,
    const volScalarField& alpha1,
    const surfaceScalarField& phi,
    const bool lastCorrector
) const
{
    // Name of the field with a non-finite value, the first one found
    word badField;
    scalar badSum = 0;

    const scalar sumU = gSum(mag(U.primitiveField()));
    const scalar sumP = gSum(mag(p_rgh.primitiveField()));
    const scalar sumAlpha = gSum(mag(alpha1.primitiveField()));

    if (!std::isfinite(sumU)) { badField = U.name(); badSum = sumU; }
    else if (!std::isfinite(sumP)) { badField = p_rgh.name(); badSum = sumP; }
    else if (!std::isfinite(sumAlpha))
    {
        badField = alpha1.name(); badSum = sumAlpha;
    }

    const scalar CoStep =
        (badField.empty() && lastCorrector) ? courantNumber(phi) : 0;

    if (badField.empty() && std::isfinite(CoStep) && !(CoStep > maxCoAbort_))
    {
        return;
    }

    // The latest time directory on disk: the last good write
    word lastWritten("none");
    for (const instant& t : runTime_.times())
    {
        if (t.name() != runTime_.constant()) lastWritten = t.name();
    }

    if (badField.size())
    {
        FatalErrorInFunction
            << "Numerical fault at time " << runTime_.timeName()
            << " (time step " << runTime_.timeIndex() << ", deltaT "
            << runTime_.deltaTValue() << " s): field '" << badField
            << "' has non-finite values (sum over the cells of |"
            << badField << "| = " << badSum << ")." << nl;
    }
    else
    {
        FatalErrorInFunction
            << "Numerical fault at time " << runTime_.timeName()
            << " (time step " << runTime_.timeIndex() << ", deltaT "
            << runTime_.deltaTValue() << " s): Courant number " << CoStep
            << " is above maxCoAbort " << maxCoAbort_ << " ("
            << runTime_.controlDict().name() << "): the solution is blowing"
            << " up." << nl;
    }
    FatalError
        << "Time " << runTime_.timeName() << " is not written; the last"
        << " time directory is " << lastWritten << ". Use a smaller"
        << " deltaT or adjustTimeStep yes (maxCo, maxAlphaCo)." << nl
        << exit(FatalError);
}


void Foam::faultGuard::check
(
    const volVectorField& U,
    const volScalarField& p_rgh,
    const volScalarField& alpha1,
    const surfaceScalarField& phi,
    const pimpleControl& pimple
) const
{
    check
    (
        U, p_rgh, alpha1, phi,
        pimple.finalIter() && pimple.corrPISO() >= pimple.nCorrPISO()
    );
}


// ************************************************************************* //

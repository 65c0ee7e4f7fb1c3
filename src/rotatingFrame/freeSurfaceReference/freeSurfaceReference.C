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

#include "freeSurfaceReference.H"
#include "granularInput.H"
#include "alphaCrossings.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::freeSurfaceReference::pressureMode>
Foam::freeSurfaceReference::pressureModeNames
({
    { pressureMode::atmosphere, "atmosphere" },
    { pressureMode::referenceCell, "referenceCell" },
});

const Foam::scalar Foam::freeSurfaceReference::alphaAir_ = 0.01;

const Foam::Enum<Foam::freeSurfaceReference::potentialMode>
Foam::freeSurfaceReference::potentialModeNames
({
    { potentialMode::freeSurface, "freeSurface" },
    { potentialMode::origin, "origin" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::freeSurfaceReference::warnNoSurface(const char* what) const
{
    if (!warnedNoSurface_)
    {
        WarningInFunction
            << "No free surface (alpha = 0.5 iso-surface of "
            << alpha_.name() << ") in the domain: " << what
            << " falls back to the reference cell / the origin (said once)"
            << endl;
        warnedNoSurface_ = true;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::freeSurfaceReference::freeSurfaceReference
(
    const volScalarField& alpha,
    const dictionary& pimpleDict,
    const bool closed
)
:
    alpha_(alpha),
    closed_(closed),
    pressureMode_(pressureMode::atmosphere),
    potentialMode_(potentialMode::freeSurface),
    ghRef_(0),
    warnedNoSurface_(false)
{
    read(pimpleDict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::freeSurfaceReference::surfaceMean
(
    const volScalarField& alpha,
    const volScalarField& f,
    scalar& mean,
    const scalar iso
)
{
    // Pass 0: moments of all crossings; pass 1: those within 2 standard
    // deviations of the mean (drops a pocket of air in the bed or a drop
    // of grains in the air, whose potential lies far from the surface's)
    scalar lower = -GREAT;
    scalar upper = GREAT;
    scalar sumW = 0;

    for (int pass = 0; pass < 2; ++pass)
    {
        sumW = 0;
        scalar sumWf = 0;
        scalar sumWff = 0;

        // A coupled face is visited from both sides: half each
        forAllAlphaCrossings
        (
            alpha, f, iso,
            [&](label, label N, scalar magSf, scalar fs)
            {
                if (fs >= lower && fs <= upper)
                {
                    const scalar w = (N < 0 ? 0.5*magSf : magSf);
                    sumW += w;
                    sumWf += w*fs;
                    sumWff += w*sqr(fs);
                }
            }
        );

        reduce(sumW, sumOp<scalar>());
        reduce(sumWf, sumOp<scalar>());
        reduce(sumWff, sumOp<scalar>());

        if (sumW <= VSMALL)
        {
            return false;
        }

        mean = sumWf/sumW;
        const scalar sigma = Foam::sqrt(max(sumWff/sumW - sqr(mean), 0.0));
        lower = mean - 2*sigma - SMALL*(1 + mag(mean));
        upper = mean + 2*sigma + SMALL*(1 + mag(mean));
    }

    return true;
}


bool Foam::freeSurfaceReference::phaseMean
(
    const volScalarField& alpha,
    const volScalarField& f,
    scalar& mean,
    const scalar alphaMax
)
{
    const scalarField& V = alpha.mesh().V();

    scalar sumW = 0;
    scalar sumWf = 0;

    forAll(alpha, celli)
    {
        if (alpha[celli] < alphaMax)
        {
            sumW += V[celli];
            sumWf += V[celli]*f[celli];
        }
    }

    reduce(sumW, sumOp<scalar>());
    reduce(sumWf, sumOp<scalar>());

    if (sumW <= VSMALL)
    {
        return false;
    }

    mean = sumWf/sumW;
    return true;
}


void Foam::freeSurfaceReference::read(const dictionary& pimpleDict)
{
    using granularInput::getWordInListOrDefault;

    pressureMode_ = pressureModeNames.get
    (
        getWordInListOrDefault
        (
            pimpleDict, "pressureReference",
            pressureModeNames[pressureMode::atmosphere],
            pressureModeNames.toc(), "where p = 0 in a closed domain"
        )
    );
    potentialMode_ = potentialModeNames.get
    (
        getWordInListOrDefault
        (
            pimpleDict, "hydrostaticReference",
            potentialModeNames[potentialMode::freeSurface],
            potentialModeNames.toc(), "where gh = 0 in a closed domain"
        )
    );
}


Foam::scalar Foam::freeSurfaceReference::updateGhRef(const volScalarField& gh)
{
    if (!potentialAtSurface())
    {
        return 0;
    }

    // gh is referenced to the current ghRef: its surface mean is the change
    scalar shift = 0;
    if (surfaceMean(alpha_, gh, shift))
    {
        ghRef_ += shift;
        return shift;
    }

    warnNoSurface("hydrostaticReference");
    return 0;
}


void Foam::freeSurfaceReference::referenceGh
(
    volScalarField& gh,
    surfaceScalarField& ghf
) const
{
    if (ghRef_ != 0)
    {
        const dimensionedScalar ref("ghRef", gh.dimensions(), ghRef_);
        gh -= ref;
        ghf -= ref;
    }
}


bool Foam::freeSurfaceReference::referencePressure
(
    volScalarField& p,
    volScalarField& p_rgh
) const
{
    if (!pressureAtSurface())
    {
        return false;
    }

    // p_rgh = p - rho gh is the air's pressure extrapolated along its own
    // hydrostatic gradient to gh = 0, the free surface (when gh is
    // referenced there): the air's mean of it is the surface pressure,
    // without the air's hydrostatic offset of its centroid
    scalar pSurface = 0;
    if (!phaseMean(alpha_, p_rgh, pSurface, alphaAir_))
    {
        warnNoSurface("pressureReference");
        return false;
    }

    const dimensionedScalar shift("pSurface", p.dimensions(), pSurface);
    p -= shift;
    p_rgh -= shift;

    return true;
}


void Foam::freeSurfaceReference::writeInfo(Ostream& os) const
{
    if (!closed_)
    {
        os  << "Pressure and hydrostatic reference: the boundary conditions"
            << " (open domain; pressureReference and hydrostaticReference"
            << " are not used)" << nl;
        return;
    }

    os  << "Pressure reference: " << pressureModeNames[pressureMode_];
    if (pressureMode_ == pressureMode::atmosphere)
    {
        os  << " (p = 0 on average over the cells with " << alpha_.name()
            << " < " << alphaAir_ << ")" << nl;
    }
    else
    {
        os  << " (p = pRefValue in the reference cell)" << nl;
    }

    os  << "Hydrostatic reference: " << potentialModeNames[potentialMode_];
    if (potentialMode_ == potentialMode::freeSurface)
    {
        os  << " (gh = 0 on the free surface, updated every time step)" << nl;
    }
    else
    {
        os  << " (gh = 0 at the frame's origin)" << nl;
    }
}


// ************************************************************************* //

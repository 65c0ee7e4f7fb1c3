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

#include "progressReport.H"
#include "granularInput.H"
#include "IOmanip.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * //

constexpr Foam::label Foam::progressReport::intervalDefault;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::progressReport::progressReport
(
    const Time& runTime,
    const volScalarField& alpha1
)
:
    runTime_(runTime),
    alpha1_(alpha1),
    interval_(intervalDefault),
    startTime_(runTime.value()),
    startClock_(runTime.elapsedClockTime()),
    alpha1Volume0_(alpha1Volume())
{
    read();

    Info<< "Volume of " << alpha1_.name() << " at the start: "
        << alpha1Volume0_ << " m3; progress every " << interval_
        << " time steps" << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::progressReport::read()
{
    OStringStream what;
    what<< "the number of time steps between progress lines, >= 1, default "
        << intervalDefault;

    interval_ = granularInput::getLabelInRangeOrDefault
    (
        runTime_.controlDict(), "progressInterval", intervalDefault,
        1, labelMax, what.str()
    );
}


Foam::scalar Foam::progressReport::alpha1Volume() const
{
    return gSum(alpha1_.mesh().V().field()*alpha1_.primitiveField());
}


bool Foam::progressReport::due() const
{
    const scalar t = runTime_.value();
    const scalar dt = runTime_.deltaTValue();
    const bool last = (runTime_.endTime().value() - t) < 0.5*dt;

    return
        last
     || (runTime_.timeIndex() - runTime_.startTimeIndex()) % interval_ == 0;
}


void Foam::progressReport::writeLine
(
    const scalar CoNum,
    const scalar alphaCoNum,
    const bool rotating,
    const scalar revolutions
) const
{
    const scalar t = runTime_.value();
    const scalar dt = runTime_.deltaTValue();

    const scalar V1 = alpha1Volume();
    const scalar drift =
    (
        mag(alpha1Volume0_) > VSMALL
      ? (V1 - alpha1Volume0_)/alpha1Volume0_
      : V1 - alpha1Volume0_
    );

    const scalar wall = runTime_.elapsedClockTime() - startClock_;
    const scalar done = t - startTime_;
    const scalar left =
    (
        done > VSMALL
      ? wall*max(runTime_.endTime().value() - t, scalar(0))/done
      : 0
    );

    Info<< setprecision(6) << "Progress: t = " << t;
    if (rotating)
    {
        Info<< " (" << revolutions << " rev)";
    }
    Info<< ", dt = " << dt
        << ", Co = " << CoNum << ", alphaCo = " << alphaCoNum
        << ", V(" << alpha1_.name() << ") = " << V1
        << " (drift " << drift << ")"
        << ", wall " << wall << " s, left ~ " << label(left + 0.5)
        << " s" << setprecision(IOstream::defaultPrecision()) << nl
        << endl;
}


// ************************************************************************* //

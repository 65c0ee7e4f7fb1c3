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

Class
    Foam::progressReport

Description
    Compact progress line every progressInterval time steps (and at the last
    one): simulated time, revolutions done (rotating frame), deltaT, Courant
    and interface Courant numbers (of the step's time-step choice), volume
    of phase 1 and its drift since the start of the run, wall-clock time
    and an estimate of the time left. Construction reports the volume of
    phase 1 at the start.

Usage
    system/controlDict (optional, read on construction and by read(), which
    the solver calls every time step):
    \verbatim
    progressInterval 10;    // time steps between progress lines, >= 1
    \endverbatim

    In the solver (frame: anything with isStatic() and revolutions(t),
    e.g. a rotatingFrame):
    \verbatim
    progressReport progress(runTime, alpha1);
    while (runTime.run())
    {
        progress.read();
        ...
        runTime.write();
        progress.write(frame, CoNum, alphaCoNum);
    }
    \endverbatim

SourceFiles
    progressReport.C

\*---------------------------------------------------------------------------*/

#ifndef progressReport_H
#define progressReport_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class progressReport Declaration
\*---------------------------------------------------------------------------*/

class progressReport
{
    // Private Data

        const Time& runTime_;

        //- Phase 1 (the grains)
        const volScalarField& alpha1_;

        //- Time steps between two progress lines
        label interval_;

        //- Simulated and wall-clock time at the start of this run
        const scalar startTime_;
        const scalar startClock_;

        //- Volume of phase 1 at the start
        const scalar alpha1Volume0_;


    // Private Member Functions

        //- Write the line; the revolutions only for a rotating frame
        void writeLine
        (
            const scalar CoNum,
            const scalar alphaCoNum,
            const bool rotating,
            const scalar revolutions
        ) const;


public:

    // Static Data

        //- Default progressInterval
        static constexpr label intervalDefault = 10;


    // Constructors

        //- Construct for runTime and phase 1, reading progressInterval
        progressReport(const Time& runTime, const volScalarField& alpha1);


    // Member Functions

        //- Re-read progressInterval (the controlDict may have changed)
        void read();

        //- Time steps between two progress lines
        label interval() const
        {
            return interval_;
        }

        //- The volume of phase 1 now
        scalar alpha1Volume() const;

        //- Is a line due in this time step: every interval() steps since
        //  the start of this run, and at the last one
        bool due() const;

        //- Write the progress line if it is due
        template<class Frame>
        void write
        (
            const Frame& frame,
            const scalar CoNum,
            const scalar alphaCoNum
        ) const
        {
            if (due())
            {
                const bool rotating = !frame.isStatic();
                writeLine
                (
                    CoNum,
                    alphaCoNum,
                    rotating,
                    rotating ? frame.revolutions(runTime_.value()) : 0
                );
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

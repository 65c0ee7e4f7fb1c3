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
    Foam::startTimeCheck

Description
    Start-up check that the start time directory is complete, so that a run
    killed while it was writing (SIGKILL, a full disk, a node lost) is never
    restarted from half-written fields. Run right after createTime.H.

    The fields a time directory must hold: U, p_rgh and alpha.<first phase>
    (the solver's must-read fields) and, when starting from a later time,
    every file of the time directory written before it other than the
    first (the solver writes the same set every time: phi, alphaPhi0.*, p,
    ...). Files only in the first directory (alpha.*.orig, cellLevel of a
    mesh tool) are not required. In the start directory (in parallel: in
    every processor directory):
      - each of those fields must exist and be non-empty;
      - every field file present (including those read only when present,
        phi, alphaPhi0.<phase>, rho) must parse completely: FoamFile header,
        internalField and boundaryField;
      - unless it is the first time directory, uniform/time must parse and
        hold 'value', 'index' and 'deltaT' (without it v1912 silently
        restarts the time-step history and the time index from controlDict).
    Otherwise the run stops (every processor together) with
        time directory <t> is incomplete: <field> missing/truncated; remove
        it or restart from <previous time>
    The check reads each field file of the start time once more (start-up
    only; nothing per time step).

Usage
    Nothing to set; the solver always runs it:
    \verbatim
    #include "createTime.H"
    startTimeCheck(runTime).check();
    \endverbatim

SourceFiles
    startTimeCheck.C

\*---------------------------------------------------------------------------*/

#ifndef startTimeCheck_H
#define startTimeCheck_H

#include "Time.H"
#include "HashSet.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class startTimeCheck Declaration
\*---------------------------------------------------------------------------*/

class startTimeCheck
{
    // Private Data

        const Time& runTime_;


    // Private Member Functions

        //- The file names of dir, without hidden files and backups
        static wordHashSet fieldFiles(const fileName& dir);

        //- The files the start directory must hold: the must-read fields
        //  and, unless previous is the first directory, previous's files
        wordHashSet requiredFiles
        (
            const word& previousName,
            const word& firstName
        ) const;

        //- Parse one file completely: "" when it is good, else why not;
        //  field: it must have internalField and boundaryField
        string parseProblem(const fileName& path, const bool field) const;

        //- What is wrong with uniform/time of a later start directory
        string uniformTimeProblem(const fileName& timeFile) const;


public:

    // Constructors

        //- Construct for the start time of runTime
        explicit startTimeCheck(const Time& runTime);


    // Member Functions

        //- What is wrong with this processor's start directory, the advice
        //  (remove it, restart from ...) last; empty when it is complete
        DynamicList<string> problems() const;

        //- Stop with a FatalError naming the problems of every processor,
        //  else report the start directory complete
        void check() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

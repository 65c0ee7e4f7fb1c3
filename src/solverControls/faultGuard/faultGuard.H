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
    Foam::faultGuard

Description
    Numerical-fault guard, run after every pressure corrector, so before
    anything of the time step is written: the run stops with a FatalError
    naming the reason, the field and the time, and the time is not written
    (no time directory with non-finite or exploded fields), if
      - U, p_rgh or alpha1 has a non-finite value (NaN or Inf), tested on
        sum(|f|) over the cells (one reduction per field: a NaN or an Inf
        anywhere makes the sum non-finite; a max would skip a NaN). It runs
        after every corrector because, without floating-point trapping, a
        second p_rgh solve of a time step with NaN residuals already stops
        v1912 with an unrelated message (reading 'nan' from
        data.solverPerformance.p_rgh);
      - after the last corrector of the time step: the Courant number of
        the flux,
            Co = 0.5 max_cells(sum_faces |phi| / V) deltaT,
        is above maxCoAbort: the solution has blown up (with adjustTimeStep
        the Courant number stays near maxCo).

    With FOAM_SIGFPE set (floating-point trapping), an operation creating a
    NaN or an overflow aborts the run at once with OpenFOAM's sigFpe stack
    trace, which also writes nothing; the Courant test usually stops a
    blow-up before that.

Usage
    system/controlDict (optional, read on construction and by read(), which
    the solver calls at the start of every time step):
    \verbatim
    maxCoAbort      100;    // Courant number that stops the run, > 0
    \endverbatim
    Default 100 (200 times the drum template's maxCo 0.5).

    In the solver:
    \verbatim
    faultGuard faults(runTime);
    ...
    faults.read();                          // every time step
    ...
    while (pimple.correct())
    {
        #include "pEqn.H"
        faults.check(U, p_rgh, alpha1, phi, pimple);
    }
    \endverbatim

SourceFiles
    faultGuard.C

\*---------------------------------------------------------------------------*/

#ifndef faultGuard_H
#define faultGuard_H

#include "volFields.H"
#include "surfaceFields.H"
#include "pimpleControl.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class faultGuard Declaration
\*---------------------------------------------------------------------------*/

class faultGuard
{
    // Private Data

        const Time& runTime_;

        //- The Courant number that stops the run
        scalar maxCoAbort_;


public:

    // Static Data

        //- Default maxCoAbort: 200 times the drum template's maxCo 0.5
        static constexpr scalar maxCoAbortDefault = 100;


    // Constructors

        //- Construct for runTime, reading maxCoAbort from its controlDict
        explicit faultGuard(const Time& runTime);


    // Member Functions

        //- Re-read maxCoAbort (the controlDict may have changed)
        void read();

        //- The Courant number that stops the run
        scalar maxCoAbort() const
        {
            return maxCoAbort_;
        }

        //- The Courant number of the flux phi over the time step,
        //  0.5 max_cells(sum_faces |phi| / V) deltaT
        scalar courantNumber(const surfaceScalarField& phi) const;

        //- Stop with a FatalError if U, p_rgh or alpha1 is not finite or,
        //  after the last corrector, the Courant number is above maxCoAbort
        void check
        (
            const volVectorField& U,
            const volScalarField& p_rgh,
            const volScalarField& alpha1,
            const surfaceScalarField& phi,
            const bool lastCorrector
        ) const;

        //- check(), the last corrector being that of pimple's last outer
        //  iteration
        void check
        (
            const volVectorField& U,
            const volScalarField& p_rgh,
            const volScalarField& alpha1,
            const surfaceScalarField& phi,
            const pimpleControl& pimple
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

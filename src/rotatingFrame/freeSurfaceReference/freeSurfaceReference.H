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
    Foam::freeSurfaceReference

Description
    References of the pressure and of the hydrostatic potential in a closed
    two-phase domain (a drum): the air and the free surface (the
    alpha = 0.5 iso-surface) instead of a drum-fixed point.

    pressureReference atmosphere shifts p and p_rgh after every pressure
    solve so that the air's mean of p_rgh is zero (p ~ 0 on the free
    surface, whatever the fill and pRefPoint); referenceCell is interFoam's
    p = pRefValue in a cell. hydrostaticReference freeSurface references gh
    and ghf to the potential's mean on the free surface, re-evaluated every
    time step; origin is gh = 0 on the axis. The means are global sums
    (the same in serial and parallel). In an open domain the entries are
    not used; without air or surface the reference cell and the last ghRef
    stand, with a warning. The method: doc/rotatingFrame.md section 3.

Usage
    system/fvSolution:
    \verbatim
    PIMPLE
    {
        pressureReference     atmosphere;   // or referenceCell
        hydrostaticReference  freeSurface;  // or origin
        pRefPoint             (5e-05 5e-05 0.003125); // level of the solve
        pRefValue             0;
    }
    \endverbatim

    \table
        Property             | Description             | Required | Default
        pressureReference    | atmosphere or referenceCell | no   | atmosphere
        hydrostaticReference | freeSurface or origin   | no       | freeSurface
    \endtable

    Any other value stops with a FatalIOError that names the keyword, the
    dictionary and the allowed values.

SourceFiles
    freeSurfaceReference.C

\*---------------------------------------------------------------------------*/

#ifndef freeSurfaceReference_H
#define freeSurfaceReference_H

#include "volFields.H"
#include "surfaceFields.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class freeSurfaceReference Declaration
\*---------------------------------------------------------------------------*/

class freeSurfaceReference
{
public:

    //- Where the pressure is zero (pRefValue)
    enum class pressureMode { atmosphere, referenceCell };

    //- Where the hydrostatic potential gh is zero
    enum class potentialMode { freeSurface, origin };

    static const Enum<pressureMode> pressureModeNames;
    static const Enum<potentialMode> potentialModeNames;


private:

    // Private data

        //- Cells with alpha below this are air (pressureReference)
        static const scalar alphaAir_;

        //- The volume fraction whose 0.5 iso-surface is the free surface
        const volScalarField& alpha_;

        //- True in a closed domain (p_rgh needs a reference)
        const bool closed_;

        pressureMode pressureMode_;

        potentialMode potentialMode_;

        //- The potential at the free surface subtracted from gh [m2/s2]
        scalar ghRef_;

        //- Warned already that no free surface was found
        mutable bool warnedNoSurface_;


    // Private Member Functions

        //- Warn once that there is no free surface
        void warnNoSurface(const char* what) const;

        //- No copy construct
        freeSurfaceReference(const freeSurfaceReference&) = delete;

        //- No copy assignment
        void operator=(const freeSurfaceReference&) = delete;


public:

    // Constructors

        //- From the volume fraction, the PIMPLE dictionary and whether the
        //  domain is closed (p_rgh.needReference())
        freeSurfaceReference
        (
            const volScalarField& alpha,
            const dictionary& pimpleDict,
            const bool closed
        );


    // Member Functions

        //- Area-weighted mean of f on the alpha = iso surface; false (and
        //  mean untouched) when no cell-centre line crosses it
        static bool surfaceMean
        (
            const volScalarField& alpha,
            const volScalarField& f,
            scalar& mean,
            const scalar iso = 0.5
        );

        //- Volume-weighted mean of f over the cells with alpha < alphaMax;
        //  false (and mean untouched) when there is none
        static bool phaseMean
        (
            const volScalarField& alpha,
            const volScalarField& f,
            scalar& mean,
            const scalar alphaMax
        );

        //- Re-read the entries (they may change during a run)
        void read(const dictionary& pimpleDict);

        //- Is the pressure referenced to the free surface?
        bool pressureAtSurface() const
        {
            return closed_ && pressureMode_ == pressureMode::atmosphere;
        }

        //- Is gh referenced to the free surface?
        bool potentialAtSurface() const
        {
            return closed_ && potentialMode_ == potentialMode::freeSurface;
        }

        //- The current potential reference [m2/s2] (0 unless at the surface)
        //- Move ghRef by a change measured elsewhere (e.g. the cut
        //  cells' mean level); returns it
        scalar shiftGhRef(const scalar change)
        {
            ghRef_ += change;
            return change;
        }

        scalar ghRef() const
        {
            return ghRef_;
        }

        //- Update ghRef from gh (referenced to the current ghRef) and the
        //  current alpha; returns the change, to be subtracted from gh and
        //  ghf (0 when it does not apply or there is no free surface)
        scalar updateGhRef(const volScalarField& gh);

        //- Subtract ghRef from gh and ghf (no-op unless at the surface)
        void referenceGh(volScalarField& gh, surfaceScalarField& ghf) const;

        //- Shift p and p_rgh so that the air's mean p_rgh is 0; returns
        //  false (nothing changed) when it does not apply or there is no
        //  surface, for the caller to use its reference cell
        bool referencePressure
        (
            volScalarField& p,
            volScalarField& p_rgh
        ) const;

        //- Log the settings
        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

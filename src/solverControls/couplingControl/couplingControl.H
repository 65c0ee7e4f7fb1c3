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
    Foam::couplingControl

Description
    The limit of the consistent (SIMPLEC) pressure-velocity coupling:
    consistentMaxRatio, the largest rAtU/rAU, the factor by which SIMPLEC
    may strengthen the pressure's action over interFoam's rAU (used by the
    solver's pEqn.H with consistent yes). pimpleFoam's fixed 10 undoes only
    a tenth of a granular bed's viscous diagonal, where A/(rho/dt) reaches
    1e3 to 1e5; 1 gives interFoam's coupling.

Usage
    system/fvSolution (optional, read on construction and by read(), which
    the solver calls every time step):
    \verbatim
    PIMPLE
    {
        consistentMaxRatio 1e4;     // a number >= 1
    }
    \endverbatim

    In the solver:
    \verbatim
    couplingControl coupling(pimple.dict());
    ...
    coupling.read(pimple.dict());           // every time step
    \endverbatim

SourceFiles
    couplingControl.C

\*---------------------------------------------------------------------------*/

#ifndef couplingControl_H
#define couplingControl_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class couplingControl Declaration
\*---------------------------------------------------------------------------*/

class couplingControl
{
    // Private Data

        //- The largest rAtU/rAU
        scalar maxRatio_;


public:

    // Static Data

        //- Default consistentMaxRatio
        static constexpr scalar maxRatioDefault = 1e4;


    // Constructors

        //- Construct reading consistentMaxRatio from the PIMPLE dictionary
        explicit couplingControl(const dictionary& pimpleDict);


    // Member Functions

        //- Re-read consistentMaxRatio (fvSolution may have changed)
        void read(const dictionary& pimpleDict);

        //- The largest rAtU/rAU
        const scalar& maxRatio() const
        {
            return maxRatio_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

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
    Foam::wallSlipCheck

Description
    Input check of the wall slip (the start time's U): on partialSlip
    patches the valueFraction is the thesis' beta, 0 (full slip) <= beta
    <= 1 (no slip). v1912's partialSlip accepts any value (beta > 1 or < 0
    extrapolates the wall velocity, an unphysical wall); here it stops with
    a FatalIOError naming 'valueFraction', the patch, the file and the
    range. (navierSlip checks its own entries.) In parallel the range is
    reduced over the processors: all stop together.

Usage
    \verbatim
    wallSlipCheck(U).check();
    \endverbatim

SourceFiles
    wallSlipCheck.C

\*---------------------------------------------------------------------------*/

#ifndef wallSlipCheck_H
#define wallSlipCheck_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class wallSlipCheck Declaration
\*---------------------------------------------------------------------------*/

class wallSlipCheck
{
    // Private Data

        //- The velocity with the wall conditions
        const volVectorField& U_;


public:

    // Constructors

        //- Construct for the velocity U
        explicit wallSlipCheck(const volVectorField& U);


    // Member Functions

        //- Stop with a FatalIOError at the first bad partialSlip patch
        void check() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

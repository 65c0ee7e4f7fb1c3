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

#include "frictionLaw.H"
#include "granularInput.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(frictionLaw, 0);
    defineRunTimeSelectionTable(frictionLaw, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frictionLaw::frictionLaw(const dictionary& dict)
:
    dict_(dict),
    mu_s_(0)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::frictionLaw::readStaticFriction
(
    const dictionary& dict,
    const string& what
)
{
    dict_ = dict;

    mu_s_ = granularInput::getScalarInRange
    (
        dict, "mu_s", dimless, granularInput::interval::ge(0), what
    );
}


// ************************************************************************* //

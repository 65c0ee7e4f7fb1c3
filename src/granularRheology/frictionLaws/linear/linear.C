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

#include "linear.H"
#include "granularInput.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionLaws
{
    defineTypeNameAndDebug(linear, 0);
    addToRunTimeSelectionTable(frictionLaw, linear, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frictionLaws::linear::linear(const dictionary& dict)
:
    frictionLaw(dict),
    b_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::frictionLaws::linear::mu(const scalar I) const
{
    return mu_s_ + b_*min(max(I, scalar(0)), VGREAT);
}


Foam::wordList Foam::frictionLaws::linear::keywords() const
{
    wordList keys(frictionLaw::keywords());
    keys.append("b");
    return keys;
}


bool Foam::frictionLaws::linear::read(const dictionary& dict)
{
    readStaticFriction
    (
        dict, "the static friction coefficient mu_s [-], mu_s >= 0"
    );
    b_ = granularInput::getScalarInRange
    (
        dict, "b", dimless, granularInput::interval::ge(0),
        "the slope b of mu(I) = mu_s + b I [-], b >= 0"
    );

    return true;
}


void Foam::frictionLaws::linear::writeInfo(Ostream& os) const
{
    os  << "frictionLaw " << typeName << ": mu(I) = mu_s + b I with mu_s "
        << mu_s_ << ", b " << b_ << nl;
}


// ************************************************************************* //

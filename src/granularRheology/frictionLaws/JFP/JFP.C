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

#include "JFP.H"
#include "granularInput.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionLaws
{
    defineTypeNameAndDebug(JFP, 0);
    addToRunTimeSelectionTable(frictionLaw, JFP, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frictionLaws::JFP::JFP(const dictionary& dict)
:
    frictionLaw(dict),
    mu_2_(0),
    I0_(1)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::frictionLaws::JFP::mu(const scalar I) const
{
    // I/(I0 + I) in [0, 1): no division by zero at I = 0, and no
    // infinity/infinity for large (finite) I
    const scalar x = min(max(I, scalar(0)), VGREAT);

    return mu_s_ + (mu_2_ - mu_s_)*(x/(I0_ + x));
}


Foam::wordList Foam::frictionLaws::JFP::keywords() const
{
    wordList keys(frictionLaw::keywords());
    keys.append(wordList({"mu_2", "I0"}));
    return keys;
}


bool Foam::frictionLaws::JFP::read(const dictionary& dict)
{
    using namespace granularInput;

    readStaticFriction
    (
        dict, "the static friction coefficient mu_s [-], 0 <= mu_s < mu_2"
    );
    mu_2_ = getScalarInRange
    (
        dict, "mu_2", dimless, interval::gt(mu_s_),
        "the limiting friction coefficient mu_2 [-], mu_2 > mu_s >= 0"
        " (mu_s = " + Foam::name(mu_s_) + ")"
    );
    I0_ = getScalarInRange
    (
        dict, "I0", dimless, interval::gt(0),
        "the inertial number scale I0 [-], I0 > 0"
    );

    return true;
}


void Foam::frictionLaws::JFP::writeInfo(Ostream& os) const
{
    os  << "frictionLaw " << typeName << ": mu(I) = mu_s + (mu_2 - mu_s)"
        << " I/(I0 + I) with mu_s " << mu_s_ << ", mu_2 " << mu_2_
        << ", I0 " << I0_ << nl;
}


// ************************************************************************* //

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

#include "phaseNamesCheck.H"
#include "fatalErrorTrap.H"
#include "IOdictionary.H"
#include "OStringStream.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::phaseNamesCheck::phaseNamesCheck(const dictionary& dict)
:
    dict_(dict),
    names_(),
    found_("missing")
{
    const entry* phasesEntry = dict.findEntry("phases", keyType::LITERAL);

    if (phasesEntry && phasesEntry->isStream())
    {
        ITstream& is = phasesEntry->stream();
        OStringStream raw;
        forAll(is, i)
        {
            raw<< (i ? " " : "") << is[i];
        }
        found_ = "'" + raw.str() + "'";

        const fatalErrorTrap trap;
        try
        {
            is.rewind();
            is >> names_;
            if (!is.eof())
            {
                names_.clear();     // something after the list
            }
        }
        catch (const Foam::error&)
        {
            names_.clear();
        }
    }
    else if (phasesEntry)
    {
        found_ = "a sub-dictionary";
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::phaseNamesCheck::valid() const
{
    return names_.size() == 2 && names_[0] != names_[1];
}


void Foam::phaseNamesCheck::check() const
{
    if (!valid())
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'phases' in " << dict_.name() << " is "
            << found_.c_str() << ": it must be a list of two different phase"
            << " names, the grains (alpha1 = 1) first, e.g. phases (grains"
            << " air);" << nl
            << exit(FatalIOError);
    }
}


void Foam::phaseNamesCheck::check(const objectRegistry& db)
{
    const IOdictionary transportDict
    (
        IOobject
        (
            "transportProperties",
            db.time().constant(),
            db,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    phaseNamesCheck(transportDict).check();
}


// ************************************************************************* //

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
    Foam::phaseNamesCheck

Description
    Input check of constant/transportProperties before the mixture reads it:
    'phases' must be a list of exactly two different names, the grains
    (alpha1 = 1) first, e.g.
    \verbatim
    phases (grains air);
    \endverbatim
    v1912's twoPhaseMixture takes the first two names of any list (a third
    one was ignored silently; one name crashed the solver). Anything else
    stops with a FatalIOError naming 'phases' and the file.

Usage
    \verbatim
    phaseNamesCheck::check(mesh);   // reads constant/transportProperties
    phaseNamesCheck(dict).check();  // a dictionary read elsewhere
    \endverbatim

SourceFiles
    phaseNamesCheck.C

\*---------------------------------------------------------------------------*/

#ifndef phaseNamesCheck_H
#define phaseNamesCheck_H

#include "dictionary.H"
#include "objectRegistry.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class phaseNamesCheck Declaration
\*---------------------------------------------------------------------------*/

class phaseNamesCheck
{
    // Private Data

        //- The dictionary with the 'phases' entry
        const dictionary& dict_;

        //- The names read; empty if 'phases' is not a list of names
        wordList names_;

        //- The entry as found, for the message ("missing", "'(a b c)'")
        string found_;


public:

    // Constructors

        //- Parse the 'phases' entry of dict (transportProperties)
        explicit phaseNamesCheck(const dictionary& dict);


    // Member Functions

        //- The phase names read (empty if they do not parse)
        const wordList& names() const
        {
            return names_;
        }

        //- Exactly two different names
        bool valid() const;

        //- Stop with a FatalIOError unless valid()
        void check() const;

        //- Read constant/transportProperties of db and check it
        static void check(const objectRegistry& db);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

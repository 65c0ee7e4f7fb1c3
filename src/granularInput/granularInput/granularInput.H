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

Namespace
    Foam::granularInput

Description
    Validated reading of dictionary entries (scalars, integers, vectors,
    words) for every library and the solver of the project. Every failure is a FatalIOError that names the
    keyword, the dictionary (with its file) and what is allowed:

    - a missing required entry;
    - an entry that is not a number: a scalar entry is either a plain number
      (in the SI units documented for the keyword) or a dimensioned number
      `[dims] value` whose dimensions must be the expected ones;
    - a value outside its allowed range: the getters taking an interval
      check it themselves (NaN and inf are never inside), and rangeError
      serves checks that depend on several entries.

    checkKeywords() warns about entries of a coefficient dictionary that no
    model reads (typically a misspelt optional keyword, which would otherwise
    silently leave its default in place).

Usage
    \verbatim
    using namespace granularInput;
    const scalar dp = getScalarInRange
    (
        dict, "dp", dimLength, interval::gt(0), "the grain diameter [m]"
    );
    const label n = getLabelInRangeOrDefault
    (
        dict, "progressInterval", 10, 1, labelMax, "time steps per line"
    );
    \endverbatim

SourceFiles
    granularInput.C

\*---------------------------------------------------------------------------*/

#ifndef granularInput_H
#define granularInput_H

#include "dictionary.H"
#include "dimensionSet.H"
#include "wordList.H"
#include "vector.H"
#include <limits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularInput
{

/*---------------------------------------------------------------------------*\
                          Class interval Declaration
\*---------------------------------------------------------------------------*/

//- The allowed values of an entry: an interval, open or closed at each end
//  (OpenFOAM's scalarRange has no interval open at both ends)
class interval
{
public:

    scalar low;
    bool lowOpen;
    scalar high;
    bool highOpen;

    static constexpr scalar inf = std::numeric_limits<scalar>::infinity();

    //- value > low
    static interval gt(const scalar l) { return {l, true, inf, true}; }

    //- value >= low
    static interval ge(const scalar l) { return {l, false, inf, true}; }

    //- low <= value <= high
    static interval closed(const scalar l, const scalar h)
    {
        return {l, false, h, false};
    }

    //- low < value <= high
    static interval gtLe(const scalar l, const scalar h)
    {
        return {l, true, h, false};
    }

    //- low < value < high
    static interval open(const scalar l, const scalar h)
    {
        return {l, true, h, true};
    }

    //- low <= value < high
    static interval geLt(const scalar l, const scalar h)
    {
        return {l, false, h, true};
    }

    //- True if v lies inside (never for NaN; inf only at an infinite end)
    bool contains(const scalar v) const;

    //- The interval as a condition on key, e.g. "0 < fitFraction <= 1"
    string str(const word& key) const;
};


//- Read the required scalar entry key (plain number or [dims] number)
//  \param what  meaning, units and allowed range, for the error messages
scalar getScalar
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const string& what
);

//- Read the optional scalar entry key, deflt if it is absent
scalar getScalarOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const scalar deflt,
    const string& what
);

//- Read the required scalar entry key and check it lies in allowed
scalar getScalarInRange
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const interval& allowed,
    const string& what
);

//- Read the optional scalar entry key and check it lies in allowed;
//  deflt (not checked) if it is absent
scalar getScalarInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const scalar deflt,
    const interval& allowed,
    const string& what
);

//- Read the required scalar entry key: a number in allowed, or the word
//  inf, for which it returns infinity (e.g. a slip length: full slip)
scalar getScalarInRangeOrInf
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const interval& allowed,
    const string& what
);

//- Read the optional integer entry key, low <= value <= high; deflt if it
//  is absent
label getLabelInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label low,
    const label high,
    const string& what
);

//- Read the required vector entry key, (x y z) with finite components
vector getVector
(
    const dictionary& dict,
    const word& key,
    const string& what
);

//- Read the optional word entry key, deflt if it is absent
word getWordOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const string& what
);

//- Read the optional word entry key, one of allowed; deflt if it is
//  absent (e.g. an Enum's names: names.get(getWordInListOrDefault(dict,
//  key, names[deflt], names.toc(), what)))
word getWordInListOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& allowed,
    const string& what
);

//- Stop with a FatalIOError unless exactly one of the entries key1 and
//  key2 is in dict; true if it is key1
//  \param what  the two choices, for the error message
bool eitherKeyword
(
    const dictionary& dict,
    const word& key1,
    const word& key2,
    const string& what
);

//- Stop with a FatalIOError: entry key = value is outside range
void rangeError
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const string& range
);

//- Warn about entries of dict that are not in allowed
void checkKeywords(const dictionary& dict, const wordList& allowed);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularInput
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

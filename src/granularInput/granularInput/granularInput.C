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

#include "granularInput.H"
#include "fatalErrorTrap.H"
#include "ITstream.H"
#include "token.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The tokens of an entry, space-separated
std::string tokensString(const Foam::ITstream& is)
{
    Foam::OStringStream os;
    forAll(is, i)
    {
        if (i)
        {
            os << ' ';
        }
        os << is[i];
    }
    return os.str();
}


// The entry key of dict (literal match, this dictionary only) that must be
// a primitive entry; nullptr if absent
const Foam::entry* findPrimitive
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::string& what
)
{
    using namespace Foam;

    const entry* eptr = dict.findEntry(key, keyType::LITERAL);

    if (eptr && eptr->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is a sub-dictionary; expected " << what.c_str() << nl
            << exit(FatalIOError);
    }

    return eptr;
}


Foam::scalar readScalarEntry
(
    const Foam::dictionary& dict,
    const Foam::entry& e,
    const Foam::dimensionSet& dims,
    const Foam::string& what
)
{
    using namespace Foam;

    const word& key = e.keyword();
    const ITstream& is = e.stream();
    const label n = is.size();

    // Plain number
    if (n == 1 && is[0].isNumber())
    {
        return is[0].number();
    }

    // Dimensioned: [dims] value, optionally preceded by a name
    label start = 0;
    if (n >= 1 && is[0].isWord())
    {
        start = 1;
    }

    if
    (
        n - start >= 3
     && is[start] == token::BEGIN_SQR
     && is[n-1].isNumber()
    )
    {
        ITstream dimsIs(is);
        dimsIs.rewind();
        if (start)
        {
            token name(dimsIs);
        }

        scalar multiplier = 1;
        dimensionSet readDims(dimless);
        readDims.read(dimsIs, multiplier);

        token value(dimsIs);

        if (!value.isNumber() || dimsIs.nRemainingTokens())
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' in dictionary " << dict.name()
                << " is not a number (found: " << tokensString(is).c_str() << ")." << nl
                << "Expected " << what.c_str() << nl
                << exit(FatalIOError);
        }

        if (readDims != dims)
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' in dictionary " << dict.name()
                << " has the dimensions " << readDims
                << "; expected " << dims << " (" << what.c_str() << ")" << nl
                << exit(FatalIOError);
        }

        return multiplier*value.number();
    }

    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' in dictionary " << dict.name()
        << " is not a number (found: " << tokensString(is).c_str() << ")." << nl
        << "Expected " << what.c_str() << nl
        << exit(FatalIOError);

    return 0;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::granularInput::getScalar
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const string& what
)
{
    const entry* eptr = findPrimitive(dict, key, what);

    if (!eptr)
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry '" << key << "' in dictionary " << dict.name()
            << nl << "Expected " << what.c_str() << nl
            << exit(FatalIOError);
    }

    return readScalarEntry(dict, *eptr, dims, what);
}


Foam::scalar Foam::granularInput::getScalarOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const scalar deflt,
    const string& what
)
{
    const entry* eptr = findPrimitive(dict, key, what);

    if (!eptr)
    {
        return deflt;
    }

    return readScalarEntry(dict, *eptr, dims, what);
}


bool Foam::granularInput::interval::contains(const scalar v) const
{
    // Ordered comparisons of a NaN raise FE_INVALID, which FOAM_SIGFPE traps
    if (std::isnan(v))
    {
        return false;
    }
    const bool aboveLow = lowOpen ? (v > low) : (v >= low);
    const bool belowHigh = highOpen ? (v < high) : (v <= high);
    return aboveLow && belowHigh;
}


Foam::string Foam::granularInput::interval::str(const word& key) const
{
    OStringStream os;
    if (low > -inf)
    {
        os << low << (lowOpen ? " < " : " <= ");
    }
    os << key.c_str();
    if (high < inf)
    {
        os << (highOpen ? " < " : " <= ") << high;
    }
    return os.str();
}


Foam::scalar Foam::granularInput::getScalarInRange
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const interval& allowed,
    const string& what
)
{
    const scalar value = getScalar(dict, key, dims, what);
    if (!allowed.contains(value))
    {
        rangeError(dict, key, value, allowed.str(key) + " (" + what + ")");
    }
    return value;
}


Foam::scalar Foam::granularInput::getScalarInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const scalar deflt,
    const interval& allowed,
    const string& what
)
{
    if (!findPrimitive(dict, key, what))
    {
        return deflt;
    }
    return getScalarInRange(dict, key, dims, allowed, what);
}


Foam::scalar Foam::granularInput::getScalarInRangeOrInf
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const interval& allowed,
    const string& what
)
{
    const entry* eptr = findPrimitive(dict, key, what);
    if (eptr)
    {
        const ITstream& is = eptr->stream();
        if (is.size() == 1 && is[0].isWord() && is[0].wordToken() == "inf")
        {
            return interval::inf;
        }
    }
    return getScalarInRange(dict, key, dims, allowed, what);
}


Foam::label Foam::granularInput::getLabelInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label low,
    const label high,
    const string& what
)
{
    const entry* eptr = findPrimitive(dict, key, what);
    if (!eptr)
    {
        return deflt;
    }

    OStringStream range;
    range<< "an integer, " << low << " <= " << key.c_str();
    if (high < labelMax)
    {
        range<< " <= " << high;
    }
    range<< " (" << what.c_str() << ")";

    const ITstream& is = eptr->stream();
    if (is.size() != 1 || !is[0].isLabel())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is not an integer (found: " << tokensString(is).c_str()
            << ")." << nl << "Allowed: " << range.str().c_str() << nl
            << exit(FatalIOError);
    }

    const label value = is[0].labelToken();
    if (value < low || value > high)
    {
        rangeError(dict, key, value, range.str());
    }
    return value;
}


Foam::vector Foam::granularInput::getVector
(
    const dictionary& dict,
    const word& key,
    const string& what
)
{
    const entry* eptr = findPrimitive(dict, key, what);
    if (!eptr)
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry '" << key << "' in dictionary " << dict.name()
            << nl << "Expected " << what.c_str() << ", a vector (x y z)" << nl
            << exit(FatalIOError);
    }

    const ITstream& is = eptr->stream();
    ITstream vecIs(is);
    vecIs.rewind();
    vector value(Zero);
    bool good = true;
    {
        const fatalErrorTrap trap;
        try
        {
            vecIs >> value;
            good = !vecIs.bad() && !vecIs.nRemainingTokens();
        }
        catch (const Foam::error&)
        {
            good = false;
        }
    }
    for (direction d = 0; good && d < vector::nComponents; ++d)
    {
        good = std::isfinite(value[d]);
    }

    if (!good)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is not a vector of finite numbers (found: "
            << tokensString(is).c_str() << ")." << nl
            << "Expected " << what.c_str() << ", a vector (x y z)" << nl
            << exit(FatalIOError);
    }
    return value;
}


Foam::word Foam::granularInput::getWordOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const string& what
)
{
    const entry* eptr = findPrimitive(dict, key, what);

    if (!eptr)
    {
        return deflt;
    }

    const ITstream& is = eptr->stream();

    if (is.size() != 1 || !is[0].isWord())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is not a single word (found: " << tokensString(is).c_str() << ")."
            << nl << "Expected " << what.c_str() << nl
            << exit(FatalIOError);
    }

    return is[0].wordToken();
}


Foam::word Foam::granularInput::getWordInListOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& allowed,
    const string& what
)
{
    const word value(getWordOrDefault(dict, key, deflt, what));

    if (!allowed.found(value))
    {
        OStringStream words;
        forAll(allowed, i)
        {
            words<< (i ? ", " : "") << allowed[i].c_str();
        }
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is '" << value << "', not an allowed word." << nl
            << "Allowed: " << words.str().c_str() << " (default "
            << deflt << "; " << what.c_str() << ")" << nl
            << exit(FatalIOError);
    }

    return value;
}


bool Foam::granularInput::eitherKeyword
(
    const dictionary& dict,
    const word& key1,
    const word& key2,
    const string& what
)
{
    const bool has1 = dict.found(key1, keyType::LITERAL);
    const bool has2 = dict.found(key2, keyType::LITERAL);

    if (has1 == has2)
    {
        FatalIOErrorInFunction(dict)
            << (has1 ? "Both keywords " : "Missing keyword ")
            << key1 << (has1 ? " and " : " or ") << key2
            << (has1 ? " given" : "") << " in dictionary "
            << dict.name() << nl
            << "    give exactly one: " << what.c_str() << nl
            << exit(FatalIOError);
    }

    return has1;
}


void Foam::granularInput::rangeError
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const string& range
)
{
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' = " << value << " in dictionary "
        << dict.name() << " is out of range." << nl
        << "Allowed: " << range.c_str() << nl
        << exit(FatalIOError);
}


void Foam::granularInput::checkKeywords
(
    const dictionary& dict,
    const wordList& allowed
)
{
    wordList unknown;

    for (const entry& e : dict)
    {
        if (!allowed.found(e.keyword()))
        {
            unknown.append(e.keyword());
        }
    }

    if (unknown.size())
    {
        WarningInFunction
            << "Dictionary " << dict.name() << " has entries that are not"
            << " used: " << unknown << nl
            << "    Known entries: " << allowed << nl
            << "    (a misspelt optional entry keeps its default)" << endl;
    }
}


// ************************************************************************* //

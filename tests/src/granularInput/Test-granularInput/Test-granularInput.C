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


Application
    Test-granularInput

Description
    Unit test of libgranularInput, the validated-entry reader: every
    function with good input (plain and dimensioned numbers, defaults, the
    ends of each kind of interval, the word inf), and every FatalIOError
    path, caught as an exception (FatalIOError.throwExceptions()), whose
    message must name the keyword, the dictionary and the allowed range or
    choice.

    Needs no case. Prints one line per check and exits 1 if any fails.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IStringStream.H"
#include "granularInput.H"
#include "testChecks.H"

#include <cmath>
#include <functional>

using namespace Foam;
using namespace Foam::granularInput;
using namespace Foam::testChecks;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

const word dictName("testDict");

//- A dictionary from its text, named dictName
dictionary makeDict(const std::string& text)
{
    IStringStream is(text);
    dictionary dict(is);
    dict.name() = dictName;
    return dict;
}


//- f must stop with a FatalIOError whose message names the dictionary and
//  contains every string of parts
void expectError
(
    const std::string& what,
    const std::function<void()>& f,
    const std::initializer_list<std::string> parts
)
{
    bool thrown = false;
    std::string msg;
    try
    {
        f();
    }
    catch (const Foam::IOerror& e)
    {
        thrown = true;
        msg = e.message();
    }

    std::string missing;
    for (const std::string& part : std::initializer_list<std::string>(parts))
    {
        if (msg.find(part) == std::string::npos)
        {
            missing += " '" + part + "'";
        }
    }
    if (msg.find(dictName) == std::string::npos)
    {
        missing += " '" + dictName + "'";
    }

    count
    (
        what + ": FatalIOError",
        thrown && missing.empty(),
        !thrown
      ? std::string(" (none raised)")
      : missing.empty() ? std::string("") : " (message lacks" + missing + ")"
    );
}


void testInterval()
{
    Info<< nl << "interval" << endl;

    const interval gt(interval::gt(0));
    checkTrue("gt(0) excludes 0, contains 1e-300", !gt.contains(0) && gt.contains(1e-300));
    checkTrue("gt(0) excludes inf", !gt.contains(interval::inf));

    const interval ge(interval::ge(0));
    checkTrue("ge(0) contains 0, excludes -1e-300", ge.contains(0) && !ge.contains(-1e-300));

    const interval closed(interval::closed(0, 1));
    checkTrue("closed(0, 1) contains 0 and 1, excludes 1.0001", closed.contains(0) && closed.contains(1) && !closed.contains(1.0001));

    const interval gtLe(interval::gtLe(0, 1));
    checkTrue("gtLe(0, 1) excludes 0, contains 1", !gtLe.contains(0) && gtLe.contains(1));

    const interval open(interval::open(0, 1));
    checkTrue("open(0, 1) excludes 0 and 1, contains 0.5", !open.contains(0) && !open.contains(1) && open.contains(0.5));

    const interval geLt(interval::geLt(0, 90));
    checkTrue("geLt(0, 90) contains 0, excludes 90", geLt.contains(0) && !geLt.contains(90));
    checkTrue
    (
        "no interval contains NaN (and no FE_INVALID trap)",
        !closed.contains(std::nan("")) && !geLt.contains(std::nan(""))
    );

    checkTrue("gt(0).str(d) is '0 < d'", gt.str("d") == "0 < d");
    checkTrue("closed(0, 1).str(x) is '0 <= x <= 1'", closed.str("x") == "0 <= x <= 1");
    checkTrue("gtLe(0, 0.5).str(a) is '0 < a <= 0.5'", interval::gtLe(0, 0.5).str("a") == "0 < a <= 0.5");
    checkTrue("open(0, 1).str(x) is '0 < x < 1'", open.str("x") == "0 < x < 1");
    checkTrue("geLt(0, 90).str(t) is '0 <= t < 90'", geLt.str("t") == "0 <= t < 90");
}


void testScalars()
{
    Info<< nl << "getScalar, getScalarOrDefault" << endl;

    const dictionary dict
    (
        makeDict
        (
            "d 0.5e-3; dl [0 1 0 0 0 0 0] 2; named named [0 1 0 0 0 0 0] 3;"
            " bad large; two 1 2; dims [1 0 0 0 0 0 0] 4; sub { x 1; }"
            " neg -1;"
        )
    );

    checkAbs("plain number", getScalar(dict, "d", dimLength, "d"), 0.5e-3, 0);
    checkAbs("[dims] number", getScalar(dict, "dl", dimLength, "dl"), 2, 0);
    checkAbs("name [dims] number", getScalar(dict, "named", dimLength, "named"), 3, 0);

    expectError("missing", [&]{ getScalar(dict, "x", dimLength, "the x"); }, {"Missing entry 'x'", "the x"});
    expectError("a word", [&]{ getScalar(dict, "bad", dimless, "the bad"); }, {"'bad'", "not a number", "large", "the bad"});
    expectError("two numbers", [&]{ getScalar(dict, "two", dimless, "the two"); }, {"'two'", "not a number", "1 2"});
    expectError("wrong dimensions", [&]{ getScalar(dict, "dims", dimLength, "the dims"); }, {"'dims'", "dimensions", "the dims"});
    expectError("a sub-dictionary", [&]{ getScalar(dict, "sub", dimless, "the sub"); }, {"'sub'", "sub-dictionary", "the sub"});

    checkAbs("OrDefault: absent", getScalarOrDefault(dict, "x", dimless, 7, "x"), 7, 0);
    checkAbs("OrDefault: present", getScalarOrDefault(dict, "d", dimLength, 7, "d"), 0.5e-3, 0);
    expectError("OrDefault: a word", [&]{ getScalarOrDefault(dict, "bad", dimless, 1, "the bad"); }, {"'bad'", "not a number"});

    Info<< nl << "getScalarInRange, getScalarInRangeOrDefault" << endl;

    checkAbs("InRange: inside", getScalarInRange(dict, "d", dimLength, interval::gt(0), "d"), 0.5e-3, 0);
    checkAbs("InRange: at a closed end", getScalarInRange(dict, "dl", dimLength, interval::closed(0, 2), "dl"), 2, 0);
    expectError("InRange: outside", [&]{ getScalarInRange(dict, "neg", dimless, interval::ge(0), "the neg"); }, {"'neg' = -1", "out of range", "0 <= neg", "the neg"});
    expectError("InRange: at an open end", [&]{ getScalarInRange(dict, "dl", dimLength, interval::gtLe(2, 3), "the dl"); }, {"'dl' = 2", "2 < dl <= 3"});
    expectError("InRange: missing", [&]{ getScalarInRange(dict, "x", dimless, interval::gt(0), "the x"); }, {"Missing entry 'x'"});

    checkAbs("InRangeOrDefault: absent, default not checked", getScalarInRangeOrDefault(dict, "x", dimless, -5, interval::gt(0), "x"), -5, 0);
    checkAbs("InRangeOrDefault: present", getScalarInRangeOrDefault(dict, "d", dimLength, 1, interval::gt(0), "d"), 0.5e-3, 0);
    expectError("InRangeOrDefault: outside", [&]{ getScalarInRangeOrDefault(dict, "neg", dimless, 1, interval::gt(0), "the neg"); }, {"'neg' = -1", "0 < neg"});

    Info<< nl << "getScalarInRangeOrInf" << endl;

    const dictionary idict(makeDict("l inf; m 2e-3; n -1; w infinite;"));
    checkTrue("OrInf: the word inf is infinity", std::isinf(getScalarInRangeOrInf(idict, "l", dimLength, interval::ge(0), "l")));
    checkAbs("OrInf: a number", getScalarInRangeOrInf(idict, "m", dimLength, interval::ge(0), "m"), 2e-3, 0);
    expectError("OrInf: outside", [&]{ getScalarInRangeOrInf(idict, "n", dimLength, interval::ge(0), "n >= 0 or the word inf"); }, {"'n' = -1", "0 <= n", "or the word inf"});
    expectError("OrInf: another word", [&]{ getScalarInRangeOrInf(idict, "w", dimLength, interval::ge(0), "w >= 0 or the word inf"); }, {"'w'", "infinite", "or the word inf"});
    expectError("OrInf: missing", [&]{ getScalarInRangeOrInf(idict, "x", dimLength, interval::ge(0), "x >= 0 or the word inf"); }, {"Missing entry 'x'", "or the word inf"});
}


void testLabels()
{
    Info<< nl << "getLabelInRangeOrDefault" << endl;

    const dictionary dict(makeDict("n 5; zero 0; big 11; frac 2.5; w many;"));

    checkTrue("absent: default", getLabelInRangeOrDefault(dict, "x", 3, 1, labelMax, "x") == 3);
    checkTrue("present", getLabelInRangeOrDefault(dict, "n", 3, 1, 10, "n") == 5);
    checkTrue("at both ends", getLabelInRangeOrDefault(dict, "n", 3, 5, 5, "n") == 5);
    expectError("below low", [&]{ getLabelInRangeOrDefault(dict, "zero", 3, 1, labelMax, "the zero"); }, {"'zero' = 0", "out of range", "1 <= zero", "the zero"});
    expectError("above high", [&]{ getLabelInRangeOrDefault(dict, "big", 3, 1, 10, "the big"); }, {"'big' = 11", "1 <= big <= 10"});
    expectError("not an integer", [&]{ getLabelInRangeOrDefault(dict, "frac", 3, 1, 10, "the frac"); }, {"'frac'", "not an integer", "2.5", "1 <= frac <= 10"});
    expectError("a word", [&]{ getLabelInRangeOrDefault(dict, "w", 3, 1, 10, "the w"); }, {"'w'", "not an integer", "many"});
}


void testVectors()
{
    Info<< nl << "getVector" << endl;

    const dictionary dict
    (
        makeDict("v (1 2 3); short (1 2); long (1 2 3 4); w up; wv (1 a 3);")
    );

    checkVector("(1 2 3)", getVector(dict, "v", "v"), vector(1, 2, 3), 0);
    expectError("missing", [&]{ getVector(dict, "x", "the axis"); }, {"Missing entry 'x'", "the axis", "(x y z)"});
    expectError("two components", [&]{ getVector(dict, "short", "the short"); }, {"'short'", "not a vector", "the short"});
    expectError("four components", [&]{ getVector(dict, "long", "the long"); }, {"'long'", "not a vector"});
    expectError("a word", [&]{ getVector(dict, "w", "the w"); }, {"'w'", "not a vector", "up"});
    expectError("a word component", [&]{ getVector(dict, "wv", "the wv"); }, {"'wv'", "not a vector"});
    checkTrue("FatalIOError still throws after getVector", FatalIOError.throwExceptions());
}


void testWords()
{
    Info<< nl << "getWordOrDefault, getWordInListOrDefault" << endl;

    const dictionary dict(makeDict("m freeSurface; n 3; two a b; bad cellCentre;"));

    checkTrue("absent: default", getWordOrDefault(dict, "x", "p", "x") == "p");
    checkTrue("present", getWordOrDefault(dict, "m", "p", "m") == "freeSurface");
    expectError("a number", [&]{ getWordOrDefault(dict, "n", "p", "the n"); }, {"'n'", "not a single word", "the n"});
    expectError("two words", [&]{ getWordOrDefault(dict, "two", "p", "the two"); }, {"'two'", "not a single word", "a b"});

    const wordList modes({"faceCentre", "freeSurface", "cutLevel"});
    checkTrue("InList: absent: default", getWordInListOrDefault(dict, "x", "faceCentre", modes, "x") == "faceCentre");
    checkTrue("InList: allowed", getWordInListOrDefault(dict, "m", "faceCentre", modes, "m") == "freeSurface");
    expectError("InList: not allowed", [&]{ getWordInListOrDefault(dict, "bad", "faceCentre", modes, "the potential"); }, {"'bad'", "cellCentre", "faceCentre, freeSurface, cutLevel", "default faceCentre", "the potential"});
    expectError("InList: a number", [&]{ getWordInListOrDefault(dict, "n", "faceCentre", modes, "the n"); }, {"'n'", "not a single word"});
}


void testChoices()
{
    Info<< nl << "eitherKeyword, rangeError, checkKeywords" << endl;

    const dictionary one(makeDict("a 1;"));
    const dictionary other(makeDict("b 1;"));
    const dictionary both(makeDict("a 1; b 2;"));
    const dictionary none(makeDict("c 1;"));

    checkTrue("either: the first", eitherKeyword(one, "a", "b", "a or b"));
    checkTrue("either: the second", !eitherKeyword(other, "a", "b", "a or b"));
    expectError("either: both", [&]{ eitherKeyword(both, "a", "b", "a [m] or b [-]"); }, {"Both keywords a and b", "give exactly one", "a [m] or b [-]"});
    expectError("either: none", [&]{ eitherKeyword(none, "a", "b", "a [m] or b [-]"); }, {"Missing keyword a or b", "give exactly one"});

    expectError("rangeError", [&]{ rangeError(one, "a", 1, "a > 2 (the a)"); }, {"'a' = 1", "out of range", "Allowed: a > 2 (the a)"});

    bool threw = false;
    try
    {
        checkKeywords(both, wordList({"a", "b"}));
        checkKeywords(both, wordList({"a"}));
    }
    catch (const Foam::error&)
    {
        threw = true;
    }
    checkTrue("checkKeywords warns only (no error)", !threw);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList args(argc, argv);

    FatalIOError.throwExceptions();

    testInterval();
    testScalars();
    testLabels();
    testVectors();
    testWords();
    testChoices();

    return summary("Test-granularInput");
}


// ************************************************************************* //

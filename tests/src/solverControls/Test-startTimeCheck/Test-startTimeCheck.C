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
    Test-startTimeCheck

Description
    Unit test of startTimeCheck (libsolverControls) on the start time of
    -case (the test script builds complete and damaged cases):
    - without -incomplete: the start directory has no problem and check()
      raises nothing;
    - with -incomplete '<text>|<text>...': the
      problems name every text, and check() raises a FatalError
      "time directory <t> is incomplete: ..." naming them too.

    Prints one line per check and exits 1 if any check fails.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "startTimeCheck.H"
#include "errorChecks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

using namespace Foam;
using namespace Foam::testChecks;

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addOption
    (
        "incomplete",
        "text",
        "the start directory must be incomplete, its problems naming each"
        " '|'-separated text"
    );
    #include "setRootCase.H"
    #include "createTime.H"

    const startTimeCheck startCheck(runTime);
    const DynamicList<string> problems(startCheck.problems());

    std::string joined;
    for (const string& p : problems)
    {
        joined += (joined.empty() ? "" : " / ") + p;
    }
    Info<< "Start time " << runTime.timeName() << ": " << problems.size()
        << " problems: " << joined.c_str() << endl;

    string expected;
    if (!args.readIfPresent("incomplete", expected))
    {
        checkTrue
        (
            "start directory " + runTime.timeName() + " has no problem",
            problems.empty()
        );
        checkNoError("check() passes", [&]{ startCheck.check(); });
        return summary("Test-startTimeCheck");
    }

    checkTrue
    (
        "start directory " + runTime.timeName() + " has problems",
        problems.size()
    );

    std::string texts(expected);
    size_t from = 0;
    while (from <= texts.size())
    {
        const size_t to = std::min(texts.find('|', from), texts.size());
        const std::string text(texts.substr(from, to - from));
        from = to + 1;
        if (text.empty()) continue;

        checkTrue
        (
            "the problems name '" + text + "'",
            joined.find(text) != std::string::npos
        );
        checkFatalError
        (
            "check() stops naming '" + text + "'",
            [&]{ startCheck.check(); },
            {"time directory " + runTime.timeName() + " is incomplete: ", text}
        );
    }

    return summary("Test-startTimeCheck");
}


// ************************************************************************* //

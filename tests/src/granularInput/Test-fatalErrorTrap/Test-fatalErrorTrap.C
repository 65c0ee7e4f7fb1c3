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
    Test-fatalErrorTrap

Description
    Unit tests of fatalErrorTrap (libgranularInput): outside a trap
    FatalError and FatalIOError do not throw; inside one both throw and the
    errors are caught with their messages (an IOerror with its file); the
    destructor restores the previous states, after a nested trap (still
    throwing) and when an exception leaves the scope; a state set to throw
    before the trap is kept.

    Prints one line per check and exits 1 if any check fails.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "dictionary.H"
#include "errorChecks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

using namespace Foam;
using namespace Foam::testChecks;

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList args(argc, argv);

    const auto states = []
    {
        return std::make_pair(FatalError.throwing(), FatalIOError.throwing());
    };

    checkTrue
    (
        "no throwing before a trap",
        states() == std::make_pair(false, false)
    );

    {
        const fatalErrorTrap trap;
        checkTrue
        (
            "both throw inside a trap",
            states() == std::make_pair(true, true)
        );
        {
            const fatalErrorTrap inner;
            checkTrue
            (
                "both throw in a nested trap",
                states() == std::make_pair(true, true)
            );
        }
        checkTrue
        (
            "a nested trap restores the outer (throwing) states",
            states() == std::make_pair(true, true)
        );
    }
    checkTrue
    (
        "the trap restores both states",
        states() == std::make_pair(false, false)
    );

    checkFatalError
    (
        "FatalError caught with its message",
        []{ FatalErrorInFunction << "the first message" << exit(FatalError); },
        {"the first message"}
    );

    dictionary dict;
    dict.name() = "some/case/system/someDict";
    checkFatalIOError
    (
        "FatalIOError caught as an IOerror with its file",
        [&]
        {
            FatalIOErrorInFunction(dict)
                << "the second message" << exit(FatalIOError);
        },
        {"the second message", "some/case/system/someDict"}
    );
    checkTrue
    (
        "states restored after caught errors",
        states() == std::make_pair(false, false)
    );

    // An exception leaving the trap's scope: the destructor still restores
    bool caughtOutside = false;
    try
    {
        const fatalErrorTrap trap;
        FatalErrorInFunction << "leaves the scope" << exit(FatalError);
    }
    catch (const Foam::error& err)
    {
        caughtOutside =
            (err.message().find("leaves the scope") != std::string::npos);
    }
    checkTrue
    (
        "an error thrown out of the trap's scope is caught outside",
        caughtOutside
    );
    checkTrue
    (
        "states restored when an exception leaves the scope",
        states() == std::make_pair(false, false)
    );

    // A state set before the trap is kept
    FatalIOError.throwExceptions();
    {
        const fatalErrorTrap trap;
    }
    checkTrue
    (
        "a throwing FatalIOError before the trap stays throwing",
        states() == std::make_pair(false, true)
    );
    FatalIOError.dontThrowExceptions();

    return summary("Test-fatalErrorTrap");
}


// ************************************************************************* //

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
    Foam::testChecks

Description
    Checks of the errors a call raises, for the Test- programs (with
    testChecks.H): the call runs inside a
    fatalErrorTrap, so an error is caught instead of ending the program.

    - checkFatalIOError: the call raises a FatalIOError whose message and
      file name every key (the keyword, the file, the range);
    - checkFatalError: the call raises a FatalError (not an IO error) whose
      message names every key;
    - checkNoError: the call raises nothing.

Usage
    \verbatim
    checkFatalIOError
    (
        "maxCoAbort 0", [&]{ guard.read(); },
        {"'maxCoAbort'", "controlDict", "0 < maxCoAbort"}
    );
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef errorChecks_H
#define errorChecks_H

#include "testChecks.H"
#include "fatalErrorTrap.H"

#include <initializer_list>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace testChecks
{

//- What a call raised
struct raised
{
    bool any = false;
    bool io = false;
    std::string text;       // the message (and the file of an IO error)
};


//- Run f inside a fatalErrorTrap
template<class Call>
raised runTrapped(const Call& f)
{
    raised r;
    const fatalErrorTrap trap;
    try
    {
        f();
    }
    catch (const Foam::IOerror& err)
    {
        r.any = true;
        r.io = true;
        r.text = err.message() + " [file " + err.ioFileName() + "]";
    }
    catch (const Foam::error& err)
    {
        r.any = true;
        r.text = err.message();
    }
    return r;
}


//- The first key not in text, "" if every key is there
inline std::string missingKey
(
    const std::string& text,
    const std::initializer_list<std::string>& keys
)
{
    for (const std::string& key : keys)
    {
        if (text.find(key) == std::string::npos)
        {
            return key;
        }
    }
    return "";
}


//- The message on one line, for the check lines
inline std::string oneLine(std::string text)
{
    for (char& c : text)
    {
        if (c == '\n') c = ' ';
    }
    return text.size() > 240 ? text.substr(0, 240) + " ..." : text;
}


template<class Call>
bool checkRaises
(
    const std::string& what,
    const Call& f,
    const bool io,
    const std::initializer_list<std::string>& keys
)
{
    const raised r(runTrapped(f));
    const std::string missing(missingKey(r.text, keys));
    const char* kind = io ? "FatalIOError" : "FatalError";

    if (!r.any)
    {
        return count(what, false, std::string(": no ") + kind + " raised");
    }
    if (r.io != io)
    {
        return count
        (
            what, false,
            std::string(": expected a ") + kind + ", got another error: "
          + oneLine(r.text)
        );
    }
    if (missing.size())
    {
        return count
        (
            what, false,
            ": the message does not name '" + missing + "': "
          + oneLine(r.text)
        );
    }
    return count(what, true, std::string(": ") + kind + ": " + oneLine(r.text));
}


//- f raises a FatalIOError naming every key (message or file)
template<class Call>
bool checkFatalIOError
(
    const std::string& what,
    const Call& f,
    const std::initializer_list<std::string>& keys
)
{
    return checkRaises(what, f, true, keys);
}


//- f raises a FatalError naming every key
template<class Call>
bool checkFatalError
(
    const std::string& what,
    const Call& f,
    const std::initializer_list<std::string>& keys
)
{
    return checkRaises(what, f, false, keys);
}


//- f raises no error
template<class Call>
bool checkNoError(const std::string& what, const Call& f)
{
    const raised r(runTrapped(f));
    return count
    (
        what, !r.any,
        r.any ? ": unexpected error: " + oneLine(r.text) : std::string()
    );
}

} // End namespace testChecks
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

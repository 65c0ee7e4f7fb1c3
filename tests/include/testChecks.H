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
    The checks of the Test- programs: each prints one line, "ok: ..." or
    "FAILED: ...", and is counted; summary() prints the count and, if any
    check failed, ends the program with exit status 1 (std::exit: the value
    main returns is lost at OpenFOAM v1912's shutdown, which exits 0). A value that is not
    finite fails every check.

Usage
    \verbatim
    #include "testChecks.H"
    using namespace Foam::testChecks;

    checkAbs("mean", r.mean, 3.25, 1e-14);      // |value - expected| <= tol
    checkRel("nu", nu, nuExact, 1e-9);          // relative to |expected|
    checkError("max |U|", gMax(mag(U)), 1e-6);  // an error <= tol
    checkTrue("boundary faces compared", n > 0);
    return summary("Test-myLibrary");           // in main()
    \endverbatim

    Build: -I$(WM_PROJECT_USER_DIR)/tests/include in Make/options.

\*---------------------------------------------------------------------------*/

#ifndef testChecks_H
#define testChecks_H

#include "scalar.H"
#include "vector.H"
#include "messageStream.H"
#include <cstdlib>
#include "OStringStream.H"

#include <cmath>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace testChecks
{

//- The number of checks made and failed so far
inline label& nChecks() { static label n = 0; return n; }
inline label& nFailed() { static label n = 0; return n; }

//- Count a check and print its line; true if it passed
inline bool count(const std::string& what, const bool ok, const std::string& detail)
{
    ++nChecks();
    if (!ok)
    {
        ++nFailed();
    }
    Info<< (ok ? "ok: " : "FAILED: ") << what.c_str() << detail.c_str()
        << endl;
    return ok;
}

//- A finite number as text, for the check lines
inline std::string str(const scalar x)
{
    OStringStream os;
    os  << x;
    return os.str();
}

//- An error (a difference, a residual) at most tol
inline bool checkError(const std::string& what, const scalar err, const scalar tol)
{
    return count
    (
        what, std::isfinite(err) && err <= tol,
        ": error " + str(err) + " (tolerance " + str(tol) + ")"
    );
}

//- |value - expected| at most tol
inline bool checkAbs
(
    const std::string& what,
    const scalar value,
    const scalar expected,
    const scalar tol
)
{
    const scalar err = mag(value - expected);
    return count
    (
        what, std::isfinite(value) && err <= tol,
        " = " + str(value) + ", expected " + str(expected)
      + " (tolerance " + str(tol) + ")"
    );
}

//- |value - expected| at most tol max(|expected|, floor)
inline bool checkRel
(
    const std::string& what,
    const scalar value,
    const scalar expected,
    const scalar tol,
    const scalar floor = VSMALL
)
{
    const scalar err = mag(value - expected)/max(mag(expected), floor);
    return count
    (
        what, std::isfinite(value) && err <= tol,
        " = " + str(value) + " (expected " + str(expected)
      + ", rel. error " + str(err) + ", tol " + str(tol) + ")"
    );
}

//- |value - expected| at most tol, for vectors
inline bool checkVector
(
    const std::string& what,
    const vector& value,
    const vector& expected,
    const scalar tol
)
{
    const scalar err = mag(value - expected);
    OStringStream os;
    os  << " = " << value << ", expected " << expected << " (error " << err
        << ", tolerance " << tol << ")";
    return count(what, std::isfinite(err) && err <= tol, os.str());
}

//- A condition
inline bool checkTrue(const std::string& what, const bool ok)
{
    return count(what, ok, "");
}

//- Print the count; the exit status of the program (0: every check passed)
inline int summary(const std::string& program)
{
    Info<< nl << program.c_str() << ": " << nChecks() - nFailed() << " of "
        << nChecks() << " checks passed" << endl;
    if (nFailed() || !nChecks())
    {
        Info<< "FAILED: " << nFailed() << " checks"
            << (nChecks() ? "" : " (no check made)") << endl;
        std::exit(1);
    }
    Info<< "End" << endl;
    return 0;
}

} // End namespace testChecks
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

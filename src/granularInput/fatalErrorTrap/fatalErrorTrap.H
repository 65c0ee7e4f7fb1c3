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
    Foam::fatalErrorTrap

Description
    A scope in which FatalError and FatalIOError throw a Foam::error (an
    IOerror for FatalIOError) instead of ending the program; the destructor
    restores the previous throwing state of both, also when the scope is
    left by an exception.

    For checks that must turn an OpenFOAM read error into their own message
    (a half-written file, an unreadable list), and for tests that expect an
    error.

Usage
    \verbatim
    {
        const fatalErrorTrap trap;
        try
        {
            is >> names;
        }
        catch (const Foam::error& err)
        {
            // err.message() holds the message; nothing was printed
        }
    }
    \endverbatim

SourceFiles
    fatalErrorTrap.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef fatalErrorTrap_H
#define fatalErrorTrap_H

#include "error.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class fatalErrorTrap Declaration
\*---------------------------------------------------------------------------*/

class fatalErrorTrap
{
    // Private Data

        //- FatalIOError's throwing state before this scope
        const bool throwIO_;

        //- FatalError's throwing state before this scope
        const bool throwFatal_;


public:

    // Constructors

        //- Make FatalIOError and FatalError throw
        fatalErrorTrap()
        :
            throwIO_(FatalIOError.throwExceptions()),
            throwFatal_(FatalError.throwExceptions())
        {}

        //- No copy construct
        fatalErrorTrap(const fatalErrorTrap&) = delete;

        //- No copy assignment
        void operator=(const fatalErrorTrap&) = delete;


    //- Destructor: restore the previous throwing states
    ~fatalErrorTrap()
    {
        FatalIOError.throwExceptions(throwIO_);
        FatalError.throwExceptions(throwFatal_);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

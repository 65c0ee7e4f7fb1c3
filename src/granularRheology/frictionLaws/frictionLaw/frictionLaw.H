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
    Foam::frictionLaws

Description
    A namespace for the friction laws mu(I) of the granular viscosity models.

Class
    Foam::frictionLaw

Description
    Abstract base class of the friction laws mu(I): the ratio of shear stress
    to pressure of a dense granular flow as a function of the inertial number

        I = d gammaDot / sqrt(p/rho_p)

    The law is selected by the optional entry frictionLaw of the granular
    viscosity model's coefficient dictionary and reads its own coefficients
    from the same dictionary:

    \verbatim
        muICoeffs
        {
            frictionLaw     JFP;    // optional, default JFP
            mu_s            0.364;  // coefficients of the selected law
            mu_2            0.649;
            I0              0.279;
            ...
        }
    \endverbatim

    Usage:
    \table
        Property    | Description                        | Required | Default
        frictionLaw | the law: JFP or linear             | no       | JFP
    \endtable

    A new law derives from frictionLaw, implements mu(I) and keywords(),
    and adds itself to the table with addToRunTimeSelectionTable
    (frictionLaw, newLaw, dictionary): the viscosity models need no change.

SourceFiles
    frictionLaw.C
    frictionLawNew.C

\*---------------------------------------------------------------------------*/

#ifndef frictionLaw_H
#define frictionLaw_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class frictionLaw Declaration
\*---------------------------------------------------------------------------*/

class frictionLaw
{
protected:

    // Protected Data

        //- The coefficient dictionary the law was read from
        dictionary dict_;

        //- Static friction coefficient mu(0), common to the laws
        scalar mu_s_;


    // Protected Member Functions

        //- No copy construct
        frictionLaw(const frictionLaw&) = delete;

        //- No copy assignment
        void operator=(const frictionLaw&) = delete;

        //- Keep dict and read mu_s from it (>= 0; what: its meaning and
        //  range, for the error message); the start of every read()
        void readStaticFriction(const dictionary& dict, const string& what);


public:

    //- Runtime type information
    TypeName("frictionLaw");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            frictionLaw,
            dictionary,
            (
                const dictionary& dict
            ),
            (dict)
        );


    // Selectors

        //- Select the law named by the optional entry frictionLaw of dict
        //  (default JFP)
        static autoPtr<frictionLaw> New(const dictionary& dict);


    // Constructors

        //- Construct from the coefficient dictionary
        explicit frictionLaw(const dictionary& dict);


    //- Destructor
    virtual ~frictionLaw() = default;


    // Member Functions

        //- The friction coefficient at the inertial number I >= 0
        //  (negative I is treated as 0); finite for every finite I
        virtual scalar mu(const scalar I) const = 0;

        //- The static friction coefficient mu(0)
        scalar muStatic() const
        {
            return mu(0);
        }

        //- The static friction coefficient mu_s
        scalar mu_s() const
        {
            return mu_s_;
        }

        //- The keywords the law reads (for the unused-entry check):
        //  frictionLaw and mu_s, and the law's own
        virtual wordList keywords() const
        {
            return wordList({"frictionLaw", "mu_s"});
        }

        //- Re-read the coefficients from dict
        virtual bool read(const dictionary& dict) = 0;

        //- Write the coefficients to the log
        virtual void writeInfo(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

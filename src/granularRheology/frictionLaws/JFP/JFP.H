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
    Foam::frictionLaws::JFP

Description
    The friction law of Jop, Forterre & Pouliquen (Nature 441, 2006):

        mu(I) = mu_s + (mu_2 - mu_s) I/(I0 + I)

    (= mu_s + (mu_2 - mu_s)/(I0/I + 1), written without I0/I so that I = 0
    gives mu_s without a division by zero). mu(0) = mu_s, mu(I0) =
    (mu_s + mu_2)/2, mu -> mu_2 for I -> infinity.

    Usage (entries of the granular viscosity model's Coeffs dictionary):
    \table
        Property | Description                          | Required | Default
        frictionLaw | JFP                               | no       | JFP
        mu_s     | static friction coefficient [-], >= 0       | yes |
        mu_2     | limiting friction coefficient [-], > mu_s   | yes |
        I0       | inertial number scale [-], > 0              | yes |
    \endtable

    Example (the values of the thesis: tan 20 deg, tan 33 deg, 0.279):
    \verbatim
        frictionLaw JFP;
        mu_s        0.364;
        mu_2        0.649;
        I0          0.279;
    \endverbatim

SourceFiles
    JFP.C

\*---------------------------------------------------------------------------*/

#ifndef frictionLaws_JFP_H
#define frictionLaws_JFP_H

#include "frictionLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionLaws
{

/*---------------------------------------------------------------------------*\
                             Class JFP Declaration
\*---------------------------------------------------------------------------*/

class JFP
:
    public frictionLaw
{
    // Private Data

        //- Limiting friction coefficient at large I
        scalar mu_2_;

        //- Inertial number scale
        scalar I0_;


public:

    //- Runtime type information
    TypeName("JFP");


    // Constructors

        //- Construct from the coefficient dictionary
        explicit JFP(const dictionary& dict);


    //- Destructor
    virtual ~JFP() = default;


    // Member Functions

        //- mu_s + (mu_2 - mu_s) I/(I0 + I), I >= 0
        virtual scalar mu(const scalar I) const;

        //- mu_2, I0 and the common keywords
        virtual wordList keywords() const;

        //- Read and check mu_s, mu_2, I0
        virtual bool read(const dictionary& dict);

        //- Write the coefficients
        virtual void writeInfo(Ostream& os) const;

        // Access

            scalar mu_2() const
            {
                return mu_2_;
            }

            scalar I0() const
            {
                return I0_;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frictionLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

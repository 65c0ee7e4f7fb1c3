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
    Foam::frictionLaws::linear

Description
    A linear friction law

        mu(I) = mu_s + b I

    (the small-I expansion of JFP has b = (mu_2 - mu_s)/I0). Mainly an
    example of a second law in the frictionLaw table, and a simple law for
    checks.

    Usage (entries of the granular viscosity model's Coeffs dictionary):
    \table
        Property    | Description                             | Required
        frictionLaw | linear                                  | yes
        mu_s        | static friction coefficient [-], >= 0   | yes
        b           | slope d mu/d I [-], >= 0                | yes
    \endtable

    Example:
    \verbatim
        frictionLaw linear;
        mu_s        0.364;
        b           1.02;
    \endverbatim

SourceFiles
    linear.C

\*---------------------------------------------------------------------------*/

#ifndef frictionLaws_linear_H
#define frictionLaws_linear_H

#include "frictionLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionLaws
{

/*---------------------------------------------------------------------------*\
                            Class linear Declaration
\*---------------------------------------------------------------------------*/

class linear
:
    public frictionLaw
{
    // Private Data

        //- Slope of mu(I)
        scalar b_;


public:

    //- Runtime type information
    TypeName("linear");


    // Constructors

        //- Construct from the coefficient dictionary
        explicit linear(const dictionary& dict);


    //- Destructor
    virtual ~linear() = default;


    // Member Functions

        //- mu_s + b I, I >= 0
        virtual scalar mu(const scalar I) const;

        //- b and the common keywords
        virtual wordList keywords() const;

        //- Read and check mu_s, b
        virtual bool read(const dictionary& dict);

        //- Write the coefficients
        virtual void writeInfo(Ostream& os) const;

        // Access

            scalar b() const
            {
                return b_;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frictionLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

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
    Foam::lineFit

Description
    The least-squares line y = c + b s through the central part of a set of
    points (s, y) with outlier rejection: the free-surface line of a drum's
    cell layer (class functionObjects::drumObservables). No mesh: points
    in, line out.

    The points with |s - s_c| <= fitFraction (s_max - s_min)/2,
    s_c = (s_min + s_max)/2, are fitted, but for those with another point
    within outlierDistance along s and more than outlierDistance above them
    (a point under the surface: air under the bed, bubbles). Then the points
    farther than outlierDistance from the line (normal distance
    |y - c - b s|/sqrt(1 + b^2)) are rejected and the line fitted again,
    until none is rejected (at most maxPasses times). The fit fails with
    fewer than two points or when the points' s are (nearly) all equal.

Usage
    \verbatim
        lineFit fit(0.6, 0.05*D);
        if (fit.fit(s, y))
        {
            Info<< "y = " << fit.c() << " + " << fit.b() << " s" << nl;
        }
    \endverbatim

SourceFiles
    lineFit.C

\*---------------------------------------------------------------------------*/

#ifndef lineFit_H
#define lineFit_H

#include "boolList.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class lineFit Declaration
\*---------------------------------------------------------------------------*/

class lineFit
{
    // Private Data

        //- Central fraction of the chord fitted, 0 < . <= 1
        scalar fitFraction_;

        //- Rejection distance (> 0)
        scalar outlierDistance_;

        //- Slope and intercept of the last fit
        scalar b_;
        scalar c_;

        //- The points used in the last fit
        boolList use_;


    // Private Member Functions

        //- Least-squares line of the points in use_; false (b_, c_
        //  unchanged) if fewer than two or degenerate
        bool leastSquares(const UList<scalar>& s, const UList<scalar>& y);


public:

    //- The most rejection passes
    static const label maxPasses = 5;


    // Constructors

        //- Construct from the fitted fraction of the chord and the
        //  rejection distance
        lineFit(const scalar fitFraction, const scalar outlierDistance);


    // Member Functions

        //- Fit the points (s, y); false if no line could be fitted
        bool fit(const UList<scalar>& s, const UList<scalar>& y);

        //- Slope b of the last fit (when fit returned true)
        scalar b() const
        {
            return b_;
        }

        //- Intercept c of the last fit (when fit returned true)
        scalar c() const
        {
            return c_;
        }

        //- Which points the last fit used
        const boolList& used() const
        {
            return use_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

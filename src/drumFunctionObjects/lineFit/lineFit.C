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

\*---------------------------------------------------------------------------*/

#include "lineFit.H"
#include "scalarField.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::lineFit::leastSquares
(
    const UList<scalar>& s,
    const UList<scalar>& y
)
{
    scalar n = 0, Ss = 0, Sy = 0, Sss = 0, Ssy = 0;
    forAll(s, i)
    {
        if (use_[i])
        {
            n += 1;
            Ss += s[i];
            Sy += y[i];
            Sss += sqr(s[i]);
            Ssy += s[i]*y[i];
        }
    }
    const scalar den = n*Sss - sqr(Ss);
    if (n < 2 || den <= SMALL*max(n*Sss, VSMALL))
    {
        return false;
    }
    b_ = (n*Ssy - Ss*Sy)/den;
    c_ = (Sy - b_*Ss)/n;
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lineFit::lineFit
(
    const scalar fitFraction,
    const scalar outlierDistance
)
:
    fitFraction_(fitFraction),
    outlierDistance_(outlierDistance),
    b_(0),
    c_(0),
    use_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::lineFit::fit(const UList<scalar>& s, const UList<scalar>& y)
{
    b_ = 0;
    c_ = 0;
    use_.setSize(s.size());
    use_ = false;
    if (s.size() < 2)
    {
        return false;
    }
    const scalar sMin = min(s);
    const scalar sMax = max(s);
    const scalar sc = 0.5*(sMin + sMax);
    const scalar half = 0.5*fitFraction_*(sMax - sMin);

    // The free surface bounds the bed from above: a point with another one
    // above it (within dOut along the chord, more than dOut higher) belongs
    // to air under the surface (air dragged along a moving wall in the
    // laboratory frame, bubbles), not to the surface
    const scalar dOut = outlierDistance_;
    forAll(s, i)
    {
        use_[i] = (mag(s[i] - sc) <= half);
        for (label j = 0; use_[i] && j < s.size(); ++j)
        {
            if (mag(s[j] - s[i]) < dOut && y[j] > y[i] + dOut)
            {
                use_[i] = false;
            }
        }
    }
    if (!leastSquares(s, y))
    {
        return false;
    }

    // Reject points farther than outlierDistance from the line (drops,
    // bubbles) and fit again, until none is rejected (at most maxPasses
    // times)
    bool fitted = true;
    for (label pass = 0; pass < maxPasses && fitted; ++pass)
    {
        label nRejected = 0;
        const scalar N = ::sqrt(1 + sqr(b_));
        forAll(s, i)
        {
            if (use_[i] && mag(y[i] - c_ - b_*s[i])/N > dOut)
            {
                use_[i] = false;
                ++nRejected;
            }
        }
        if (!nRejected)
        {
            break;
        }
        fitted = leastSquares(s, y);
    }
    return fitted;
}


// ************************************************************************* //

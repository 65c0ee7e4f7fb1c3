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

#include "windowStatistics.H"
#include "DynamicList.H"

#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

const Foam::scalar NaN = std::numeric_limits<Foam::scalar>::quiet_NaN();

// Mean and standard error of batch means m[first .. first + n - 1] about
// their own mean
void batchStats
(
    const Foam::UList<Foam::scalar>& m,
    const Foam::label first,
    const Foam::label n,
    Foam::scalar& mean,
    Foam::scalar& stdErr
)
{
    mean = 0;
    for (Foam::label j = first; j < first + n; ++j)
    {
        mean += m[j];
    }
    mean /= n;
    Foam::scalar ss = 0;
    for (Foam::label j = first; j < first + n; ++j)
    {
        ss += Foam::sqr(m[j] - mean);
    }
    stdErr = std::sqrt(ss/(n*(n - 1)));
}

} // End anonymous namespace


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::scalar Foam::windowStatistics::integral
(
    const UList<scalar>& lo,
    const UList<scalar>& hi,
    const UList<scalar>& xs,
    const scalar a,
    const scalar b
)
{
    scalar sum = 0;
    forAll(xs, k)
    {
        const scalar overlap = min(hi[k], b) - max(lo[k], a);
        if (overlap > 0)
        {
            sum += overlap*xs[k];
        }
    }
    return sum;
}


Foam::windowStatistics::result Foam::windowStatistics::compute
(
    const UList<scalar>& t,
    const UList<scalar>& x,
    const scalar tStart,
    const label nBatches
)
{
    result r{0, NaN, NaN, NaN, NaN, 0, NaN, NaN, NaN, false};

    // The finite samples of the window
    DynamicList<scalar> ts(t.size()), xs(t.size());
    forAll(t, i)
    {
        if (t[i] >= tStart && std::isfinite(x[i]) && std::isfinite(t[i]))
        {
            ts.append(t[i]);
            xs.append(x[i]);
        }
    }
    const label n = ts.size();
    r.n = n;
    if (n == 0)
    {
        return r;
    }
    r.start = ts.first();
    r.end = ts.last();
    if (n == 1 || !(r.end > r.start))
    {
        // One instant: its value, no spread, no error
        r.mean = xs[0];
        r.stdDev = 0;
        return r;
    }

    // The interval each sample stands for
    scalarList lo(n), hi(n);
    forAll(ts, k)
    {
        lo[k] = (k == 0) ? ts[k] : 0.5*(ts[k-1] + ts[k]);
        hi[k] = (k == n - 1) ? ts[k] : 0.5*(ts[k] + ts[k+1]);
    }
    const scalar span = r.end - r.start;

    scalar sum = 0;
    forAll(xs, k)
    {
        sum += (hi[k] - lo[k])*xs[k];
    }
    r.mean = sum/span;
    scalar var = 0;
    forAll(xs, k)
    {
        var += (hi[k] - lo[k])*sqr(xs[k] - r.mean);
    }
    r.stdDev = std::sqrt(var/span);

    // Batches: at most n/2 (two samples per batch on average)
    const label nb = min(nBatches, n/2);
    if (nb < minBatches)
    {
        return r;
    }
    r.nBatches = nb;

    const scalar L = span/nb;
    scalarList m(nb);
    forAll(m, j)
    {
        const scalar a = r.start + j*L;
        const scalar b = (j == nb - 1) ? r.end : a + L;
        m[j] = integral(lo, hi, xs, a, b)/(b - a);
    }

    scalar meanAll;
    batchStats(m, 0, nb, meanAll, r.stdErr);

    // Least-squares line through the batch means (at the batches'
    // centres, in batch units), the slope's standard error from the
    // residuals (nb - 2 degrees of freedom)
    const scalar jMean = 0.5*(nb - 1);
    scalar Sjj = 0, Sjm = 0;
    forAll(m, j)
    {
        Sjj += sqr(j - jMean);
        Sjm += (j - jMean)*(m[j] - meanAll);
    }
    const scalar slope = Sjm/Sjj;
    scalar ss = 0;
    forAll(m, j)
    {
        ss += sqr(m[j] - meanAll - slope*(j - jMean));
    }
    const scalar slopeErr = std::sqrt(ss/(nb - 2)/Sjj);

    // The change of the line over half the window
    r.drift = 0.5*nb*slope;
    r.driftStdErr = 0.5*nb*slopeErr;
    r.steady = (mag(r.drift) <= 2*r.driftStdErr);

    return r;
}


// ************************************************************************* //

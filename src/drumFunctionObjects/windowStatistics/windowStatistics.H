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
    Foam::windowStatistics

Description
    Statistics of a sampled time series over a window: the time-weighted
    mean and standard deviation, the standard error of the mean from batch
    means, and a test of the drift over the window.

    Samples x_k at times t_k (ascending; non-finite samples are left out).
    Each sample stands for the times nearer to it than to its neighbours,

        w_k = (t_{k+1} - t_{k-1})/2     (the two ends: half their interval)

    so that a series sampled every N steps of an adaptive time step is
    weighted by time, not by step:

        mean = sum(w x)/sum(w),   std = sqrt(sum(w (x - mean)^2)/sum(w))

    Standard error (batch means): the covered span [t_first, t_last] is cut
    into nBatches batches of equal length (at most half the number of
    samples, at least 4); each batch mean m_j is the time integral
    of the piecewise-constant series over the batch divided by its length:

        stdErr = sqrt(sum_j (m_j - mean)^2 / (nBatches (nBatches - 1)))

    which accounts for the autocorrelation of the series as long as a batch
    is longer than its correlation time.

    Drift: the least-squares line through the batch means (against the
    batches' centre times); drift is its change over half the window (for
    a linear trend the second half's mean minus the first's), driftStdErr
    the standard error of that change from the line's residuals
    (nBatches - 2 degrees of freedom):

        steady  <=>  |drift| <= 2 driftStdErr

    About 9 % of stationary windows fail it with 8 batches (Student t, 6
    degrees of freedom), and a trend of 20 standard errors over the window
    fails it in 99 %.

Usage
    \verbatim
        const windowStatistics::result r =
            windowStatistics::compute(times, values, tStart, 8);
        Info<< r.mean << " +- " << r.stdErr
            << (r.steady ? " (steady)" : " (drifting)") << nl;
    \endverbatim

SourceFiles
    windowStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef windowStatistics_H
#define windowStatistics_H

#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class windowStatistics Declaration
\*---------------------------------------------------------------------------*/

class windowStatistics
{
public:

    //- The statistics of one series over a window (NaN: not available)
    struct result
    {
        //- Finite samples in the window
        label n;
        //- Covered span: first and last sample time
        scalar start;
        scalar end;
        //- Time-weighted mean and standard deviation
        scalar mean;
        scalar stdDev;
        //- Batches used (0: too few samples for a standard error)
        label nBatches;
        //- Standard error of the mean (batch means)
        scalar stdErr;
        //- Change of the batch means' fitted line over half the
        //  window, and its standard error
        scalar drift;
        scalar driftStdErr;
        //- |drift| <= 2 driftStdErr (false when not available)
        bool steady;
    };

    //- The least number of batches (a line and its error)
    static const label minBatches = 4;


    // Static Member Functions

        //- Statistics of the samples (t, x) with t >= tStart, with at most
        //  nBatches batches (>= minBatches)
        static result compute
        (
            const UList<scalar>& t,
            const UList<scalar>& x,
            const scalar tStart,
            const label nBatches
        );

        //- Time integral over [a, b] of the piecewise-constant series
        //  whose sample k holds the value xs[k] over [lo[k], hi[k]]
        static scalar integral
        (
            const UList<scalar>& lo,
            const UList<scalar>& hi,
            const UList<scalar>& xs,
            const scalar a,
            const scalar b
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

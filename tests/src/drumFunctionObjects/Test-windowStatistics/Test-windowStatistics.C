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

Application
    Test-windowStatistics

Description
    Unit tests of windowStatistics (libdrumFunctionObjects) on synthetic
    series with known answers:
    - a constant on an irregular time grid: mean exact, std, stdErr and
      drift zero, steady;
    - a two-level series sampled densely before t = 5 and sparsely after:
      the time-weighted mean and std against their closed forms (the plain
      sample mean is far off, the control);
    - samples before tStart and non-finite samples are left out (the
      neighbours' intervals absorb theirs);
    - too few samples for 4 batches: no standard error, not steady;
    - a pure linear trend: drift = slope x half the span, not steady;
    - AR(1) noise (phi 0.9, unit variance; 20000 samples, 8 batches; 400
      replicates, fixed seed): the mean standard error within 10 % of the
      exact sqrt((1 + phi)/(1 - phi)/N) (to first order), the coverage of
      mean +- 2 stdErr between 0.85 and 0.97 (Student t, 7 degrees of
      freedom: 0.914), while std/sqrt(N), which ignores the
      autocorrelation, covers less than half; the drift test calls
      at least 85 % of the stationary replicates steady, and at most 5 %
      of those with a linear trend of 10 exact standard errors over the
      window.

    Prints one line per check and exits 1 if any check fails.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "windowStatistics.H"
#include "Random.H"
#include "testChecks.H"

#include <cmath>
#include <limits>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace testChecks;

const scalar NaN = std::numeric_limits<scalar>::quiet_NaN();

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList args(argc, argv);

    // Constant on an irregular grid
    {
        scalarList t(50), x(50, 3.25);
        scalar ti = 0;
        forAll(t, i)
        {
            t[i] = ti;
            ti += 0.01*(1 + (i % 7));
        }
        const windowStatistics::result r =
            windowStatistics::compute(t, x, 0, 8);
        checkAbs("constant: mean", r.mean, 3.25, 1e-14);
        checkAbs("constant: std", r.stdDev, 0, 1e-14);
        checkAbs("constant: stdErr", r.stdErr, 0, 1e-14);
        checkAbs("constant: drift", r.drift, 0, 1e-14);
        checkAbs("constant: batches", r.nBatches, 8, 0);
        checkTrue("constant: steady", r.steady);
    }

    // Two levels: 1 at t = 0, 0.01, ..., 4.99 (500 samples), 3 at t = 5,
    // 5.5, ..., 10 (11 samples). The switch is at the midpoint 4.995:
    // mean = (4.995 + 3 x 5.005)/10, std = 2 sqrt(w1 w2), w1 = 0.4995
    {
        DynamicList<scalar> t, x;
        for (label i = 0; i < 500; ++i)
        {
            t.append(0.01*i);
            x.append(1);
        }
        for (label i = 0; i <= 10; ++i)
        {
            t.append(5 + 0.5*i);
            x.append(3);
        }
        const windowStatistics::result r =
            windowStatistics::compute(t, x, 0, 8);
        const scalar w1 = 0.4995, w2 = 1 - w1;
        checkAbs("two levels: time-weighted mean", r.mean, w1 + 3*w2, 1e-12);
        checkAbs("two levels: time-weighted std", r.stdDev, 2*std::sqrt(w1*w2), 1e-12);
        checkAbs("two levels: window start", r.start, 0, 0);
        checkAbs("two levels: window end", r.end, 10, 0);
        const scalar plain = (500 + 3*11)/511.0;
        checkTrue
        (
            "two levels: the plain sample mean (" + std::to_string(plain)
          + ") is off by more than 0.5 (control)",
            mag(plain - r.mean) > 0.5
        );
        // Drift: first half 1 (up to 4.995), second half 3 but for 0.005
        checkTrue("two levels: not steady", !r.steady);
    }

    // tStart and non-finite samples: samples 0, 1, 2, 3, 4 at t = 0 .. 4,
    // x = 10, 1, NaN, 2, 4; tStart 0.5 keeps t = 1, 3, 4 with intervals
    // [1, 2], [2, 3.5], [3.5, 4]
    {
        const scalarList t({0, 1, 2, 3, 4});
        const scalarList x({10, 1, NaN, 2, 4});
        const windowStatistics::result r =
            windowStatistics::compute(t, x, 0.5, 8);
        checkAbs("tStart/NaN: samples", r.n, 3, 0);
        checkAbs("tStart/NaN: mean", r.mean, (1*1 + 2*1.5 + 4*0.5)/3, 1e-14);
        checkAbs("tStart/NaN: batches (too few samples)", r.nBatches, 0, 0);
        checkTrue("tStart/NaN: no stdErr", !std::isfinite(r.stdErr));
        checkTrue("tStart/NaN: not steady", !r.steady);
    }

    // Linear trend x = 2 t on t = 0, 0.001, ..., 8: drift = 2 x 4, no
    // residuals
    {
        scalarList t(8001), x(8001);
        forAll(t, i)
        {
            t[i] = 0.001*i;
            x[i] = 2*t[i];
        }
        const windowStatistics::result r =
            windowStatistics::compute(t, x, 0, 8);
        checkAbs("trend: mean", r.mean, 8, 1e-9);
        checkAbs("trend: drift", r.drift, 8, 1e-9);
        checkTrue("trend: not steady", !r.steady);
        checkAbs("trend: driftStdErr", r.driftStdErr, 0, 1e-9);
    }

    // AR(1) replicates
    {
        const label N = 20000, M = 400;
        const scalar phi = 0.9;
        const scalar exactSE = std::sqrt((1 + phi)/(1 - phi)/N);
        Random rnd(1234567);
        scalarList t(N), x(N), xt(N);
        forAll(t, i)
        {
            t[i] = i;
        }
        scalar seSum = 0;
        label covered = 0, coveredNaive = 0, steady = 0, steadyTrend = 0;
        for (label m = 0; m < M; ++m)
        {
            scalar xi = rnd.GaussNormal<scalar>();
            forAll(x, i)
            {
                x[i] = xi;
                // A trend of 20 exact standard errors over the window
                xt[i] = xi + 20*exactSE*(scalar(i)/(N - 1) - 0.5);
                xi = phi*xi + std::sqrt(1 - phi*phi)*rnd.GaussNormal<scalar>();
            }
            const windowStatistics::result r =
                windowStatistics::compute(t, x, 0, 8);
            seSum += r.stdErr;
            covered += (mag(r.mean) <= 2*r.stdErr);
            coveredNaive += (mag(r.mean) <= 2*r.stdDev/std::sqrt(scalar(N)));
            steady += r.steady;
            steadyTrend += windowStatistics::compute(t, xt, 0, 8).steady;
        }
        Info<< "    AR(1): exact standard error " << exactSE << endl;
        checkAbs("AR(1): mean stdErr / exact", seSum/M/exactSE, 1, 0.1);
        checkAbs("AR(1): coverage of mean +- 2 stdErr", scalar(covered)/M, 0.91, 0.06);
        checkTrue
        (
            "AR(1): std/sqrt(N) covers less than half (control): "
          + std::to_string(scalar(coveredNaive)/M),
            coveredNaive < M/2
        );
        checkTrue
        (
            "AR(1): steady in >= 85 % of the stationary replicates: "
          + std::to_string(scalar(steady)/M),
            steady >= 0.85*M
        );
        checkTrue
        (
            "AR(1) + trend: steady in <= 5 % of the replicates: "
          + std::to_string(scalar(steadyTrend)/M),
            steadyTrend <= 0.05*M
        );
    }

    return summary("Test-windowStatistics");
}


// ************************************************************************* //

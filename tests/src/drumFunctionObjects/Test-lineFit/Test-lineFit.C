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
    Test-lineFit

Description
    Unit tests of lineFit (libdrumFunctionObjects), the surface-line fit of
    drumObservables, on points with known answers (41 points on
    y = 0.2 + 0.5 s, s = -1 .. 1 step 0.05, fitFraction 0.61, outlier
    distance 0.04):
    - the exact line: b and c to rounding, exactly the 25 points with
      |s| <= 0.6 used;
    - a drop 0.5 above the line at s = 0.105: rejected after the first fit
      (the line stays exact), and the point at s = 0.1 under it left out;
    - air 0.3 under the surface at s = -0.21: left out before the fit;
    - noise of +-0.005 and an outlier 0.1 above the line at s = 0.325: the
      outlier rejected, the two points under it left out, b and c within
      the noise;
    - fewer than two points, all s equal: no line.

    Prints one line per check and exits 1 if any check fails.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "lineFit.H"
#include "DynamicList.H"
#include "testChecks.H"

using namespace Foam;
using namespace testChecks;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList args(argc, argv);

    const scalar b0 = 0.5, c0 = 0.2, dOut = 0.04, fraction = 0.61;
    DynamicList<scalar> s0, y0;
    for (label i = 0; i <= 40; ++i)
    {
        s0.append(-1 + 0.05*i);
        y0.append(c0 + b0*s0.last());
    }

    // The exact line
    {
        lineFit fit(fraction, dOut);
        checkTrue("exact: fitted", fit.fit(s0, y0));
        checkAbs("exact: b", fit.b(), b0, 1e-12);
        checkAbs("exact: c", fit.c(), c0, 1e-12);
        bool centralUsed = true;
        forAll(s0, i)
        {
            centralUsed =
                centralUsed && (fit.used()[i] == (mag(s0[i]) < fraction));
        }
        checkTrue("exact: the points with |s| <= 0.6 used, no other", centralUsed);
    }

    // A drop above the surface: rejected; the point under it left out
    {
        DynamicList<scalar> s(s0), y(y0);
        s.append(0.105);
        y.append(c0 + b0*0.105 + 0.5);
        lineFit fit(fraction, dOut);
        checkTrue("drop: fitted", fit.fit(s, y));
        checkAbs("drop: b", fit.b(), b0, 1e-12);
        checkAbs("drop: c", fit.c(), c0, 1e-12);
        checkTrue("drop: rejected", !fit.used()[s.size() - 1]);
        checkTrue("drop: the point at s = 0.1 under it left out", !fit.used()[22]);
        checkTrue
        (
            "drop: the points at s = 0.05 and 0.15 used",
            fit.used()[21] && fit.used()[23]
        );
    }

    // Air under the surface: left out before the fit
    {
        DynamicList<scalar> s(s0), y(y0);
        s.append(-0.21);
        y.append(c0 - b0*0.21 - 0.3);
        lineFit fit(fraction, dOut);
        checkTrue("air under: fitted", fit.fit(s, y));
        checkAbs("air under: b", fit.b(), b0, 1e-12);
        checkAbs("air under: c", fit.c(), c0, 1e-12);
        checkTrue("air under: left out", !fit.used()[s.size() - 1]);
    }

    // Noise and an outlier above the line
    {
        DynamicList<scalar> s(s0), y(y0);
        forAll(y, i)
        {
            y[i] += ((i % 3) - 1)*0.005;
        }
        s.append(0.325);
        y.append(c0 + b0*0.325 + 0.1);
        lineFit fit(fraction, dOut);
        checkTrue("noise: fitted", fit.fit(s, y));
        checkAbs("noise: b", fit.b(), b0, 0.005);
        checkAbs("noise: c", fit.c(), c0, 0.005);
        checkTrue("noise: outlier rejected", !fit.used()[s.size() - 1]);
        label nUsed = 0;
        forAll(fit.used(), i)
        {
            nUsed += fit.used()[i];
        }
        checkTrue
        (
            "noise: the points at s = 0.3 and 0.35 under it left out",
            !fit.used()[26] && !fit.used()[27]
        );
        checkAbs("noise: 23 of the 25 central points used", nUsed, 23, 0);
    }

    // No line
    {
        lineFit fit(fraction, dOut);
        checkTrue("one point: no line", !fit.fit(scalarList(1, 0.3), scalarList(1, 0.1)));
        checkTrue("empty: no line", !fit.fit(scalarList(), scalarList()));
        checkTrue
        (
            "all s equal: no line",
            !fit.fit(scalarList(5, 0.3), scalarList({0.1, 0.11, 0.12, 0.13, 0.14}))
        );
    }

    return summary("Test-lineFit");
}


// ************************************************************************* //

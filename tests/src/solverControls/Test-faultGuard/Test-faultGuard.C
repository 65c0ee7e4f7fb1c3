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
    Test-faultGuard

Description
    Unit tests of faultGuard (libsolverControls) on the mesh of -case (a
    uniform 2D box; its controlDict without maxCoAbort):
    - maxCoAbort: the default 100 when absent, a value set and re-read by
      read(), and FatalIOErrors naming 'maxCoAbort', the controlDict and
      the range for 0 and -5, or saying it is not a number for inf and a
      word;
    - finite fields pass; a NaN in U, an Inf in p_rgh and a NaN in alpha1
      raise a FatalError naming the field and saying the time is not
      written;
    - the Courant number of a uniform internal flux F against its formula
      0.5 (4 F / V) deltaT (the interior cells have four internal faces);
      above maxCoAbort it raises a FatalError naming both numbers after the
      last corrector only; below it passes.

    Prints one line per check and exits 1 if any check fails.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "faultGuard.H"
#include "errorChecks.H"

#include <limits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

using namespace Foam::testChecks;

int main(int argc, char *argv[])
{
    argList::noParallel();
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    // The tests change entries of the controlDict in memory
    dictionary& controlDict = const_cast<dictionary&>(runTime.controlDict());
    controlDict.remove("maxCoAbort");

    faultGuard guard(runTime);
    checkAbs("maxCoAbortDefault", faultGuard::maxCoAbortDefault, 100, 0);
    checkAbs("maxCoAbort absent: the default", guard.maxCoAbort(), 100, 0);

    controlDict.set("maxCoAbort", 250.0);
    checkNoError("maxCoAbort 250 is read", [&]{ guard.read(); });
    checkAbs("maxCoAbort re-read", guard.maxCoAbort(), 250, 0);

    const std::string file(controlDict.name());
    for (const scalar value : {scalar(0), scalar(-5)})
    {
        controlDict.set("maxCoAbort", value);
        checkFatalIOError
        (
            "maxCoAbort " + str(value) + " refused", [&]{ guard.read(); },
            {"'maxCoAbort'", file, "0 < maxCoAbort"}
        );
    }
    for (const word value : {"inf", "high"})
    {
        controlDict.set("maxCoAbort", value);
        checkFatalIOError
        (
            "maxCoAbort " + value + " refused", [&]{ guard.read(); },
            {"'maxCoAbort'", file, "not a number"}
        );
    }
    controlDict.remove("maxCoAbort");
    guard.read();
    checkAbs
    (
        "maxCoAbort removed: the default again",
        guard.maxCoAbort(),
        100,
        0
    );

    // Fields
    const auto io = [&](const word& name)
    {
        return IOobject
        (
            name, runTime.timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE
        );
    };
    volVectorField U(io("U"), mesh, dimensionedVector(dimVelocity, Zero));
    volScalarField p_rgh
    (
        io("p_rgh"),
        mesh,
        dimensionedScalar("p", dimPressure, 0)
    );
    volScalarField alpha1
    (
        io("alpha.grains"),
        mesh,
        dimensionedScalar("a", dimless, 0.5)
    );
    surfaceScalarField phi
    (
        io("phi"), mesh, dimensionedScalar("phi", dimVolume/dimTime, 0)
    );

    checkNoError
    (
        "finite fields, no flux: no fault",
        [&]{ guard.check(U, p_rgh, alpha1, phi, true); }
    );

    const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
    const scalar inf = std::numeric_limits<scalar>::infinity();
    const label celli = mesh.nCells()/2;

    U.primitiveFieldRef()[celli] = vector(0, nan, 0);
    checkFatalError
    (
        "a NaN in U", [&]{ guard.check(U, p_rgh, alpha1, phi, false); },
        {"Numerical fault at time", "field 'U' has non-finite values",
         "is not written"}
    );
    U.primitiveFieldRef()[celli] = Zero;

    p_rgh.primitiveFieldRef()[celli] = inf;
    checkFatalError
    (
        "an Inf in p_rgh", [&]{ guard.check(U, p_rgh, alpha1, phi, false); },
        {"field 'p_rgh' has non-finite values", "is not written"}
    );
    p_rgh.primitiveFieldRef()[celli] = 0;

    alpha1.primitiveFieldRef()[celli] = nan;
    checkFatalError
    (
        "a NaN in alpha1", [&]{ guard.check(U, p_rgh, alpha1, phi, false); },
        {"field 'alpha.grains' has non-finite values"}
    );
    alpha1.primitiveFieldRef()[celli] = 0.5;

    // Courant number of a uniform internal flux: the largest sum is that of
    // an interior cell, four faces (2D)
    const scalar V = gMax(mesh.V().field());
    const scalar dt = runTime.deltaTValue();
    const auto fluxFor = [&](const scalar Co) { return Co*V/(2*dt); };

    phi.primitiveFieldRef() = fluxFor(150);
    checkRel
    (
        "Courant number of a uniform flux",
        guard.courantNumber(phi),
        150,
        1e-12
    );
    checkFatalError
    (
        "Courant number 150 > maxCoAbort 100",
        [&]{ guard.check(U, p_rgh, alpha1, phi, true); },
        {"Courant number 150", "is above maxCoAbort 100", file,
         "the solution is blowing up", "is not written"}
    );
    checkNoError
    (
        "Courant number 150 before the last corrector: not tested",
        [&]{ guard.check(U, p_rgh, alpha1, phi, false); }
    );

    phi.primitiveFieldRef() = fluxFor(80);
    checkNoError
    (
        "Courant number 80 <= maxCoAbort 100: no fault",
        [&]{ guard.check(U, p_rgh, alpha1, phi, true); }
    );

    controlDict.set("maxCoAbort", 50.0);
    guard.read();
    checkFatalError
    (
        "Courant number 80 > a re-read maxCoAbort 50",
        [&]{ guard.check(U, p_rgh, alpha1, phi, true); },
        {"Courant number 80", "is above maxCoAbort 50"}
    );

    return summary("Test-faultGuard");
}


// ************************************************************************* //

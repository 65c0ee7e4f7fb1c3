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
    Test-progressReport

Description
    Unit tests of progressReport (libsolverControls) on the mesh of -case
    (alpha1 = 0.5 everywhere):
    - progressInterval: the default 10 when absent, a value set and re-read
      by read(), and FatalIOErrors naming 'progressInterval', the
      controlDict and ">= 1" for 0 and -1, "not an integer" for 2.5 and a
      word;
    - the volume of phase 1 (0.5 times the mesh volume);
    - with progressInterval 3 over 10 time steps, a line is due at steps 3,
      6 and 9 and at the last one, 10.

    Writes the progress lines of those steps, with the revolutions of a
    rotating frame, and one more for a static frame (the test script
    counts them: 4 with revolutions, 1 without). Prints one line per check
    and exits 1 if any check fails.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "progressReport.H"
#include "errorChecks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

// Frames for the progress line: two revolutions per second, or static
struct rotatingStub
{
    bool isStatic() const { return false; }
    Foam::scalar revolutions(const Foam::scalar t) const { return 2*t; }
};

struct staticStub
{
    bool isStatic() const { return true; }
    Foam::scalar revolutions(const Foam::scalar) const { return 0; }
};

} // End anonymous namespace


using namespace Foam::testChecks;

int main(int argc, char *argv[])
{
    argList::noParallel();
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    // The tests change entries of the controlDict in memory
    dictionary& controlDict = const_cast<dictionary&>(runTime.controlDict());
    controlDict.remove("progressInterval");
    const std::string file(controlDict.name());

    volScalarField alpha1
    (
        IOobject
        (
            "alpha.grains", runTime.timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar("a", dimless, 0.5)
    );

    progressReport progress(runTime, alpha1);
    checkTrue("intervalDefault = 10", progressReport::intervalDefault == 10);
    checkTrue
    (
        "progressInterval absent: the default 10",
        progress.interval() == 10
    );
    checkRel
    (
        "volume of phase 1", progress.alpha1Volume(),
        0.5*gSum(mesh.V().field()), 1e-14
    );

    controlDict.set("progressInterval", label(4));
    checkNoError("progressInterval 4 is read", [&]{ progress.read(); });
    checkTrue("progressInterval re-read: 4", progress.interval() == 4);

    for (const label value : {label(0), label(-1)})
    {
        controlDict.set("progressInterval", value);
        checkFatalIOError
        (
            "progressInterval " + std::to_string(value) + " refused",
            [&]{ progress.read(); },
            {"'progressInterval'", file, ">= 1"}
        );
    }
    controlDict.set("progressInterval", scalar(2.5));
    checkFatalIOError
    (
        "progressInterval 2.5 refused", [&]{ progress.read(); },
        {"'progressInterval'", file, "not an integer"}
    );
    controlDict.set("progressInterval", word("often"));
    checkFatalIOError
    (
        "progressInterval often refused", [&]{ progress.read(); },
        {"'progressInterval'", file, "not an integer"}
    );

    // Lines over 10 time steps, every 3
    controlDict.set("progressInterval", label(3));
    progress.read();
    runTime.setEndTime(10*runTime.deltaTValue());

    labelList dueSteps;
    for (label step = 1; step <= 10; ++step)
    {
        ++runTime;
        if (progress.due())
        {
            dueSteps.append(runTime.timeIndex() - runTime.startTimeIndex());
        }
        progress.write(rotatingStub(), 0.25, 0.125);
    }
    OStringStream dueStr;
    dueStr<< dueSteps;
    checkTrue
    (
        "progress lines due at the steps " + dueStr.str()
      + ", expected (3 6 9 10)",
        dueSteps == labelList({3, 6, 9, 10})
    );

    // The last step again, for a static frame: a line without revolutions
    progress.write(staticStub(), 0.25, 0.125);

    return summary("Test-progressReport");
}


// ************************************************************************* //

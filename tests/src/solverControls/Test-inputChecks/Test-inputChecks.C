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
    Test-inputChecks

Description
    Unit tests of the input checks of libsolverControls on the mesh and
    constant/transportProperties of -case (a box with the wall patch
    'walls'):
    - phaseNamesCheck: (grains air) passes, with its names; one name, three
      names, two equal names, a word, numbers, a sub-dictionary and a
      missing entry raise a FatalIOError naming 'phases' and the file; the
      case's transportProperties passes;
    - wallSlipCheck: partialSlip walls with beta 0, 0.5 and 1 pass; 1.5,
      -0.1 and (without FOAM_SIGFPE) a NaN on one face raise a FatalIOError
      naming 'valueFraction', the patch, the file of U and the range;
    - couplingControl: consistentMaxRatio defaults to 1e4, reads 1 and
      100, re-reads a changed dictionary; 0.5 and a word raise a
      FatalIOError naming 'consistentMaxRatio' and the dictionary.

    Prints one line per check and exits 1 if any check fails.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "partialSlipFvPatchFields.H"
#include "sigFpe.H"
#include "phaseNamesCheck.H"
#include "wallSlipCheck.H"
#include "couplingControl.H"
#include "errorChecks.H"

#include <limits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

Foam::dictionary dictOf(const std::string& s, const Foam::fileName& name)
{
    Foam::IStringStream is(s);
    Foam::dictionary dict(is);
    dict.name() = name;
    return dict;
}

} // End anonymous namespace


using namespace Foam::testChecks;

int main(int argc, char *argv[])
{
    argList::noParallel();
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    // phaseNamesCheck
    const fileName tpName("case/constant/transportProperties");
    {
        const dictionary dict(dictOf("phases (grains air);", tpName));
        const phaseNamesCheck phases(dict);
        checkTrue("phases (grains air) valid", phases.valid());
        checkTrue
        (
            "phases (grains air): names",
            phases.names() == wordList({"grains", "air"})
        );
        checkNoError("phases (grains air) passes", [&]{ phases.check(); });
    }
    for
    (
        const std::string entries :
        {
            "phases (grains);", "phases (grains air sand);",
            "phases (grains grains);", "phases grains;", "phases (1 2);",
            "phases { grains; air; }", "phase (grains air);",
            "phases (grains air) extra;"
        }
    )
    {
        const dictionary dict(dictOf(entries, tpName));
        checkFatalIOError
        (
            "'" + entries + "' refused",
            [&]{ phaseNamesCheck(dict).check(); },
            {"'phases'", tpName, "two different phase names"}
        );
    }
    checkNoError
    (
        "the case's transportProperties passes",
        [&]{ phaseNamesCheck::check(mesh); }
    );

    // wallSlipCheck
    const label wallsi = mesh.boundaryMesh().findPatchID("walls");
    checkTrue("the case has the patch walls", wallsi >= 0);
    wordList patchTypes(mesh.boundaryMesh().types());
    patchTypes[wallsi] = partialSlipFvPatchVectorField::typeName;
    volVectorField U
    (
        IOobject
        (
            "U", runTime.timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE
        ),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        patchTypes
    );
    scalarField& beta =
        refCast<partialSlipFvPatchVectorField>
        (
            U.boundaryFieldRef()[wallsi]
        ).valueFraction();

    for (const scalar b : {scalar(0), scalar(0.5), scalar(1)})
    {
        beta = b;
        checkNoError
        (
            "partialSlip beta " + str(b) + " passes",
            [&]{ wallSlipCheck(U).check(); }
        );
    }
    const std::string uFile(U.objectPath());
    for (const scalar b : {scalar(1.5), scalar(-0.1)})
    {
        beta = 0.5;
        beta[0] = b;
        checkFatalIOError
        (
            "partialSlip beta " + str(b) + " on one face refused",
            [&]{ wallSlipCheck(U).check(); },
            {"'valueFraction'", "walls", uFile, "0 (full slip) <= beta"}
        );
    }
    // Comparing a NaN traps with FOAM_SIGFPE (a sigFpe stack trace, in the
    // solver too): this case runs only without trapping
    if (sigFpe::requested())
    {
        Info<< "note: a NaN beta is tested only with FOAM_SIGFPE=false" << endl;
    }
    else
    {
        beta = 0.5;
        beta[0] = std::numeric_limits<scalar>::quiet_NaN();
        checkFatalIOError
        (
            "partialSlip beta NaN on one face refused",
            [&]{ wallSlipCheck(U).check(); },
            {"'valueFraction'", "walls", uFile, "not finite"}
        );
    }

    // couplingControl
    const fileName fvsName("case/system/fvSolution.PIMPLE");
    checkAbs("maxRatioDefault", couplingControl::maxRatioDefault, 1e4, 0);
    {
        couplingControl coupling(dictOf("", fvsName));
        checkAbs
        (
            "consistentMaxRatio absent: the default",
            coupling.maxRatio(),
            1e4,
            0
        );
        coupling.read(dictOf("consistentMaxRatio 100;", fvsName));
        checkAbs("consistentMaxRatio re-read", coupling.maxRatio(), 100, 0);
        coupling.read(dictOf("consistentMaxRatio 1;", fvsName));
        checkAbs
        (
            "consistentMaxRatio 1 (interFoam's coupling)",
            coupling.maxRatio(),
            1,
            0
        );
    }
    checkFatalIOError
    (
        "consistentMaxRatio 0.5 refused",
        [&]{ couplingControl(dictOf("consistentMaxRatio 0.5;", fvsName)); },
        {"'consistentMaxRatio'", fvsName, ">= 1"}
    );
    checkFatalIOError
    (
        "consistentMaxRatio large refused",
        [&]{ couplingControl(dictOf("consistentMaxRatio large;", fvsName)); },
        {"'consistentMaxRatio'", fvsName, "not a number"}
    );

    return summary("Test-inputChecks");
}


// ************************************************************************* //

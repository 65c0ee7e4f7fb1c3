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
    - viscosityPimpleControl: viscosityTolerance is 0 (off) when absent,
      reads 0.02; 0, 1 and a word raise a FatalIOError naming
      'viscosityTolerance', the dictionary and the range; the relative
      change of the viscosity: uniform 2 -> 1 is 0.5 (mean and max),
      with alpha1 0.25 the mean is the same and the max (alpha1 >= 0.5
      only) 0, both zero is 0, one cell from 1 to 4 of uniform 1 gives
      the mean 0.75 V_0/V and the max 0.75.

    Prints one line per check and exits 1 if any check fails.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "partialSlipFvPatchFields.H"
#include "sigFpe.H"
#include "phaseNamesCheck.H"
#include "wallSlipCheck.H"
#include "couplingControl.H"
#include "viscosityPimpleControl.H"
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

    // viscosityPimpleControl: the tolerance
    checkAbs
    (
        "viscosityTolerance absent: 0 (off)",
        viscosityPimpleControl::readTolerance(dictOf("", fvsName)),
        0,
        0
    );
    checkAbs
    (
        "viscosityTolerance 0.02",
        viscosityPimpleControl::readTolerance
        (
            dictOf("viscosityTolerance 0.02;", fvsName)
        ),
        0.02,
        0
    );
    for (const std::string tol : {"0", "1"})
    {
        checkFatalIOError
        (
            "viscosityTolerance " + tol + " refused",
            [&]
            {
                viscosityPimpleControl::readTolerance
                (
                    dictOf("viscosityTolerance " + tol + ";", fvsName)
                );
            },
            {"'viscosityTolerance'", fvsName, "0 < viscosityTolerance < 1"}
        );
    }
    checkFatalIOError
    (
        "viscosityTolerance small refused",
        [&]
        {
            viscosityPimpleControl::readTolerance
            (
                dictOf("viscosityTolerance small;", fvsName)
            );
        },
        {"'viscosityTolerance'", fvsName, "not a number"}
    );

    // viscosityPimpleControl: the relative change
    {
        const auto field = [&](const word& name, const scalar value)
        {
            return volScalarField
            (
                IOobject
                (
                    name, runTime.timeName(), mesh,
                    IOobject::NO_READ, IOobject::NO_WRITE, false
                ),
                mesh,
                dimensionedScalar("value", dimless, value)
            );
        };
        volScalarField nuUsed(field("nuUsed", 2));
        volScalarField nuNew(field("nuNew", 1));
        volScalarField alpha1(field("alpha1", 1));

        Pair<scalar> c =
            viscosityPimpleControl::relativeChange(nuUsed, nuNew, alpha1);
        checkAbs("change 2 -> 1: mean", c.first(), 0.5, 1e-14);
        checkAbs("change 2 -> 1: max", c.second(), 0.5, 1e-14);

        alpha1 = dimensionedScalar("value", dimless, 0.25);
        c = viscosityPimpleControl::relativeChange(nuUsed, nuNew, alpha1);
        checkAbs("change 2 -> 1, alpha1 0.25: mean", c.first(), 0.5, 1e-14);
        checkAbs
        (
            "change 2 -> 1, alpha1 0.25: max (no cell alpha1 >= 0.5)",
            c.second(),
            0,
            0
        );

        alpha1 = dimensionedScalar("value", dimless, 1);
        nuUsed = dimensionedScalar("value", dimless, 0);
        nuNew = dimensionedScalar("value", dimless, 0);
        c = viscosityPimpleControl::relativeChange(nuUsed, nuNew, alpha1);
        checkAbs("change 0 -> 0: mean", c.first(), 0, 0);
        checkAbs("change 0 -> 0: max", c.second(), 0, 0);

        nuUsed = dimensionedScalar("value", dimless, 1);
        nuNew = dimensionedScalar("value", dimless, 1);
        nuNew.primitiveFieldRef()[0] = 4;
        c = viscosityPimpleControl::relativeChange(nuUsed, nuNew, alpha1);
        checkAbs
        (
            "change of one cell 1 -> 4: mean",
            c.first(),
            0.75*mesh.V()[0]/gSum(mesh.V()),
            1e-14
        );
        checkAbs("change of one cell 1 -> 4: max", c.second(), 0.75, 1e-14);
    }

    return summary("Test-inputChecks");
}


// ************************************************************************* //

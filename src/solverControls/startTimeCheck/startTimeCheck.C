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

#include "startTimeCheck.H"
#include "fatalErrorTrap.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "OStringStream.H"
#include "Pstream.H"
#include "fileOperation.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::wordHashSet Foam::startTimeCheck::fieldFiles(const fileName& dir)
{
    wordHashSet names;
    for (const fileName& f : readDir(dir, fileName::FILE))
    {
        if (f.empty() || f[0] == '.' || f.back() == '~') continue;
        names.insert(f);
    }
    return names;
}


Foam::wordHashSet Foam::startTimeCheck::requiredFiles
(
    const word& previousName,
    const word& firstName
) const
{
    wordHashSet required;
    required.insert("U");
    required.insert("p_rgh");
    {
        const fatalErrorTrap trap;
        try
        {
            const IOdictionary transportDict
            (
                IOobject
                (
                    "transportProperties", runTime_.constant(), runTime_,
                    IOobject::MUST_READ, IOobject::NO_WRITE, false
                )
            );
            wordList phaseNames;
            if
            (
                transportDict.readIfPresent("phases", phaseNames)
             && phaseNames.size()
            )
            {
                required.insert("alpha." + phaseNames.first());
            }
        }
        catch (const Foam::error&)
        {
            // phaseNamesCheck reports a bad transportProperties
        }
    }

    // For a later time, every file of the previous later time directory
    // (the solver writes the same set each time: phi, alphaPhi0, p, ...).
    // Other files of the first directory (alpha.*.orig, mesh-tool fields
    // such as cellLevel) are not required: they are not rewritten at write
    // times.
    const bool isFirst = (firstName == runTime_.timeName());
    if (!isFirst && previousName.size() && previousName != firstName)
    {
        required |= fieldFiles(runTime_.path()/previousName);
    }
    return required;
}


Foam::string Foam::startTimeCheck::parseProblem
(
    const fileName& path,
    const bool field
) const
{
    const fatalErrorTrap trap;
    string why;
    try
    {
        autoPtr<ISstream> isPtr(fileHandler().NewIFstream(path));
        ISstream& is = isPtr();
        IOobject io
        (
            path.name(), runTime_.timeName(), runTime_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
        if (!is.good() || !io.readHeader(is))
        {
            why = "has no readable FoamFile header";
        }
        else
        {
            const dictionary dict(is);
            if (is.bad())
            {
                why = "cannot be read to its end";
            }
            else if
            (
                field
             && io.headerClassName().endsWith("Field")
             && !(dict.found("internalField") && dict.found("boundaryField"))
            )
            {
                why = "has no internalField or boundaryField (cut off)";
            }
        }
    }
    catch (const Foam::error& err)
    {
        why = "does not parse (" + err.message() + ")";
        why.replaceAll("\n", " ");
    }
    return why;
}


Foam::string Foam::startTimeCheck::uniformTimeProblem
(
    const fileName& timeFile
) const
{
    if (!isFile(timeFile))
    {
        return "missing";
    }

    string why(parseProblem(timeFile, false));
    if (why.empty())
    {
        autoPtr<ISstream> isPtr(fileHandler().NewIFstream(timeFile));
        ISstream& is = isPtr();
        IOobject io
        (
            "time", runTime_.timeName()/"uniform", runTime_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
        io.readHeader(is);
        const dictionary dict(is);
        for (const char* key : {"value", "index", "deltaT"})
        {
            if (!dict.found(key))
            {
                why += string(why.empty() ? "" : ", ") + "no '" + key + "'";
            }
        }
    }
    return why.empty() ? why : string("truncated: " + why);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::startTimeCheck::startTimeCheck(const Time& runTime)
:
    runTime_(runTime)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::DynamicList<Foam::string> Foam::startTimeCheck::problems() const
{
    // The time directories of this (processor) case, without 'constant'
    DynamicList<instant> timeDirs;
    for (const instant& t : runTime_.times())
    {
        if (t.name() != runTime_.constant())
        {
            timeDirs.append(t);
        }
    }

    const word startName(runTime_.timeName());
    const fileName startDir(runTime_.timePath());

    DynamicList<string> problems;

    if (timeDirs.empty() || !isDir(startDir))
    {
        problems.append("the directory " + startDir + " does not exist");
        return problems;
    }

    const word firstName(timeDirs.first().name());
    const bool isFirst = (firstName == startName);

    // The latest time directory before the start time
    word previousName;
    for (const instant& t : timeDirs)
    {
        if (t.value() < runTime_.value() && t.name() != startName)
        {
            previousName = t.name();
        }
    }

    const wordHashSet required(requiredFiles(previousName, firstName));
    const wordHashSet present(fieldFiles(startDir));

    for (const word& name : required.sortedToc())
    {
        const fileName path(startDir/name);
        if (!isFile(path))
        {
            problems.append(name + " missing");
        }
        else if (fileSize(path) <= 0 && fileSize(path + ".gz") <= 0)
        {
            problems.append(name + " truncated (empty file)");
        }
    }
    for (const word& name : present.sortedToc())
    {
        const fileName path(startDir/name);
        if (fileSize(path) <= 0 && fileSize(path + ".gz") <= 0)
        {
            if (!required.found(name))
            {
                problems.append(name + " truncated (empty file)");
            }
            continue;
        }
        const string why(parseProblem(path, true));
        if (!why.empty())
        {
            problems.append(name + " truncated: " + why);
        }
    }

    if (!isFirst)
    {
        const string why(uniformTimeProblem(startDir/"uniform"/"time"));
        if (!why.empty())
        {
            problems.append("uniform/time " + why);
        }
    }

    if (problems.size())
    {
        problems.append
        (
            isFirst
          ? string
            (
                "it is the first time directory: restore it (e.g. from"
                " 0.orig or a new case)"
            )
          : previousName.size()
          ? string("remove it or restart from " + previousName)
          : string("remove it or restart from an earlier time")
        );
    }

    return problems;
}


void Foam::startTimeCheck::check() const
{
    const DynamicList<string> problems(this->problems());

    // In parallel every processor directory is checked; all stop together
    List<string> procProblems(Pstream::nProcs());
    {
        string joined;
        forAll(problems, i)
        {
            if (i + 1 == problems.size() && problems.size() > 1)
            {
                joined += "; ";
            }
            else if (i)
            {
                joined += ", ";
            }
            joined += problems[i];
        }
        procProblems[Pstream::myProcNo()] = joined;
    }
    Pstream::gatherList(procProblems);
    Pstream::scatterList(procProblems);

    OStringStream report;
    bool complete = true;
    forAll(procProblems, proci)
    {
        if (procProblems[proci].size())
        {
            complete = false;
            if (Pstream::parRun())
            {
                report<< "processor" << proci << ": ";
            }
            report<< procProblems[proci].c_str() << nl;
        }
    }

    if (!complete)
    {
        FatalErrorInFunction
            << "time directory " << runTime_.timeName() << " is incomplete: "
            << report.str().c_str()
            << "Case: " << runTime_.rootPath()/runTime_.globalCaseName()
            << ", startFrom "
            << runTime_.controlDict().lookupOrDefault<word>("startFrom", "?")
            << " in " << runTime_.controlDict().name() << nl
            << exit(FatalError);
    }

    Info<< "Start time directory " << runTime_.timeName() << ": complete"
        << nl << endl;
}


// ************************************************************************* //

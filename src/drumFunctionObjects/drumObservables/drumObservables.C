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

Description
    Class Foam::functionObjects::drumObservables: the run-time selection,
    the names of the history columns, the constructor, read() (the
    dictionary entries with their range checks), execute() (one history
    row), write() and end(). The rest of the class: drumObservablesGeometry.C
    (gravity, D, W, cell layers, d_p, beta), drumObservablesSurface.C (the
    free-surface crossings and the line fit of each layer),
    drumObservablesSampling.C (the normal line: h, u_mid), drumObservablesIO.C
    (history, profiles, summary).

\*---------------------------------------------------------------------------*/

#include "drumObservables.H"
#include "drumObservablesTools.H"
#include "windowStatistics.H"
#include "addToRunTimeSelectionTable.H"
#include "interpolation.H"
#include "OFstream.H"
#include "Switch.H"

using namespace Foam::functionObjects::drumObservablesTools;

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(drumObservables, 0);
    addToRunTimeSelectionTable(functionObject, drumObservables, dictionary);
}
}


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const char* const
Foam::functionObjects::drumObservables::columnNames[nColumns] =
{
    "theta_centre", "theta_wall", "h_centre", "h_wall",
    "u_mid_centre", "u_mid_wall", "u_abs_centre", "u_abs_wall",
    "u_axial_centre", "u_axial_wall"
};


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::drumObservables::readRanged
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar low,
    const bool lowOpen,
    const scalar high,
    const bool highOpen,
    const char* meaning
)
{
    const scalar v = dict.lookupOrDefault<scalar>(key, deflt);
    const bool okLow = lowOpen ? (v > low) : (v >= low);
    const bool okHigh = highOpen ? (v < high) : (v <= high);
    if (!okLow || !okHigh || !std::isfinite(v))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << v << " in dictionary "
            << dict.name() << " is out of range: " << meaning
            << ", allowed " << low << (lowOpen ? " < " : " <= ") << key
            << (highOpen ? " < " : " <= ") << high << nl
            << exit(FatalIOError);
    }
    return v;
}


Foam::label Foam::functionObjects::drumObservables::readLabelRanged
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label low,
    const label high,
    const char* meaning
)
{
    const scalar v = readRanged(dict, key, deflt, low, false, high, false, meaning);
    if (v != std::round(v))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " must be an integer, allowed " << low << " <= " << key
            << " <= " << high << Foam::nl << exit(FatalIOError);
    }
    return label(v);
}


Foam::scalar Foam::functionObjects::drumObservables::readOptionalPositive
(
    const dictionary& dict,
    const word& key,
    const char* meaning
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return -1;
    }
    const scalar v = dict.get<scalar>(key, keyType::LITERAL);
    if (!(v > 0) || !std::isfinite(v))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << v << " in dictionary "
            << dict.name() << " is out of range: " << meaning
            << ", allowed " << key << " > 0" << nl
            << exit(FatalIOError);
    }
    return v;
}



// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::drumObservables::drumObservables
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    alphaName_("alpha.grains"),
    UName_("U"),
    IName_("I"),
    isoValue_(0.5),
    alphaBed_(0.9),
    fitFraction_(0.6),
    nSamples_(200),
    interpolationScheme_("cellGradient"),
    averageWindow_(0.5),
    nLayersBins_(0),
    readHistory_(true),
    outlierDistance_(-1),
    DUser_(-1),
    WUser_(-1),
    dpUser_(-1),
    betaUser_(-1),
    betaCase_(-1),
    dpCase_(-1),
    frame_(new rotatingFrame(mesh_)),
    gLab_(Zero),
    up_(Zero),
    eh_(Zero),
    D_(0),
    W_(0),
    centreLayer_(0),
    wallLayer_(0),
    lastTime_(-GREAT),
    executed_(false)
{
    read(dict);
    readGravity();
    calcGeometry();
    dpCase_ = readDp();
    if (readHistory_)
    {
        readOldHistory();
    }
    writeFileHeader(file());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::drumObservables::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    alphaName_ = dict.lookupOrDefault<word>("alpha", "alpha.grains");
    UName_ = dict.lookupOrDefault<word>("U", "U");
    IName_ = dict.lookupOrDefault<word>("inertialNumber", "I");

    isoValue_ = readRanged
    (
        dict, "isoValue", 0.5, 0, true, 1, true,
        "alpha of the free surface"
    );
    alphaBed_ = readRanged
    (
        dict, "alphaBed", 0.9, isoValue_, true, 1, false,
        "alpha of the top of the bed (surface velocity), isoValue < . <= 1"
    );
    fitFraction_ = readRanged
    (
        dict, "fitFraction", 0.6, 0, true, 1, false,
        "central fraction of the surface chord used in the line fit"
    );
    nSamples_ = readLabelRanged
    (
        dict, "nSamples", 200, 10, 100000,
        "number of samples along the normal line"
    );
    averageWindow_ = readRanged
    (
        dict, "averageWindow", 0.5, 0, true, 1000, false,
        "averaging window at the end of the run, in revolutions"
    );
    nBatches_ = readLabelRanged
    (
        dict, "nBatches", 8, windowStatistics::minBatches, 1000,
        "batches of the standard error of the window means"
    );
    nLayersBins_ = readLabelRanged
    (
        dict, "nLayers", 0, 0, 10000,
        "0: layers of cells along the axis, > 0: number of z bins"
    );

    readHistory_ = true;
    if (dict.found("readHistory", keyType::LITERAL))
    {
        ITstream& is = dict.lookup("readHistory", keyType::LITERAL);
        const token tok(is);
        bool ok = false;
        if (tok.isWord())
        {
            const Switch sw(tok.wordToken(), true);
            ok = sw.valid();
            readHistory_ = sw;
        }
        else if (tok.isLabel() && (tok.labelToken() == 0 || tok.labelToken() == 1))
        {
            ok = true;
            readHistory_ = tok.labelToken();
        }
        if (!ok)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'readHistory' " << tok << " in dictionary "
                << dict.name() << " is not a switch: allowed yes/no, "
                << "true/false, on/off" << Foam::nl << exit(FatalIOError);
        }
    }

    interpolationScheme_ =
        dict.lookupOrDefault<word>("interpolationScheme", "cellGradient");
    if
    (
        interpolationScheme_ != "cellGradient"
     && (
            !interpolation<vector>::dictionaryConstructorTablePtr_
         || !interpolation<vector>::dictionaryConstructorTablePtr_->found
            (
                interpolationScheme_
            )
        )
    )
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'interpolationScheme' " << interpolationScheme_
            << " in dictionary " << dict.name() << " is not an "
            << "interpolation scheme; allowed: cellGradient or one of "
            << interpolation<vector>::dictionaryConstructorTablePtr_->sortedToc()
            << Foam::nl << exit(FatalIOError);
    }

    outlierDistance_ = readOptionalPositive
    (
        dict, "outlierDistance",
        "distance from the fitted line beyond which surface points are "
        "rejected [m]"
    );
    DUser_ = readOptionalPositive(dict, "D", "drum diameter [m]");
    WUser_ = readOptionalPositive(dict, "W", "drum width [m]");
    dpUser_ = readOptionalPositive(dict, "dp", "particle diameter [m]");
    betaUser_ = -1;
    if (dict.found("beta", keyType::LITERAL))
    {
        betaUser_ = readRanged
        (
            dict, "beta", 0, 0, false, 1, false, "wall slip coefficient"
        );
    }

    return true;
}


bool Foam::functionObjects::drumObservables::execute()
{
    const scalar t = time_.value();
    if (!calcSurface(t))
    {
        return true;
    }
    calcLayers(t);
    lastTime_ = t;
    executed_ = true;

    const layerResult& rc = results_[centreLayer_];
    const layerResult& rw = results_[wallLayer_];
    historyRow v;
    v[0] = rc.valid ? rc.theta : NaN;
    v[1] = rw.valid ? rw.theta : NaN;
    v[2] = rc.hValid ? rc.h : NaN;
    v[3] = rw.hValid ? rw.h : NaN;
    v[4] = rc.uValid ? rc.uMid : NaN;
    v[5] = rw.uValid ? rw.uMid : NaN;
    v[6] = rc.uValid ? rc.uAbs : NaN;
    v[7] = rw.uValid ? rw.uAbs : NaN;
    v[8] = rc.uValid ? rc.uAxial : NaN;
    v[9] = rw.uValid ? rw.uAxial : NaN;

    // Replace a sample of the same time (postProcess, repeated calls)
    if (times_.size() && times_.last() == t)
    {
        history_.last() = v;
    }
    else
    {
        times_.append(t);
        history_.append(v);

        if (Pstream::master() && writeToFile())
        {
            // The time at the file's precision (timeName() rounds to the
            // time precision: small steps would repeat a time)
            OFstream& os = file();
            os  << setw(charWidth())
                << (useUserTime_ ? time_.timeOutputValue() : t);
            for (label j = 0; j < nColumns; ++j)
            {
                os  << tab;
                writeValue(os, true, v[j]);
            }
            os  << endl;
        }
    }

    Log << type() << ' ' << name() << " (lab frame): theta centre/wall = "
        << v[0] << '/' << v[1] << " deg, h = " << v[2] << '/' << v[3]
        << " m, u_mid = " << v[4] << '/' << v[5] << " m/s" << endl;

    return true;
}


bool Foam::functionObjects::drumObservables::write()
{
    if (!executed_ || lastTime_ != time_.value())
    {
        if (!calcSurface(time_.value()))
        {
            return true;
        }
        calcLayers(time_.value());
        lastTime_ = time_.value();
        executed_ = true;
    }
    writeProfiles();
    writeSummary(false);
    return true;
}


bool Foam::functionObjects::drumObservables::end()
{
    writeSummary(true);
    return true;
}


// ************************************************************************* //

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
#include "granularInput.H"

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


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Read the optional switch entry key (yes/no, true/false, on/off, 1/0),
//  deflt if it is absent; anything else is a FatalIOError naming the key
//  (granularInput has no switch getter)
bool getSwitchOrDefault
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const bool deflt,
    const char* what
)
{
    using namespace Foam;

    const entry* eptr = dict.findEntry(key, keyType::LITERAL);
    if (!eptr)
    {
        return deflt;
    }
    bool value = deflt;
    bool ok = false;
    if (!eptr->isDict())
    {
        ITstream& is = eptr->stream();
        const token tok(is);
        if (tok.isWord())
        {
            const Switch sw(tok.wordToken(), true);
            ok = sw.valid();
            value = sw;
        }
        else if
        (
            tok.isLabel()
         && (tok.labelToken() == 0 || tok.labelToken() == 1)
        )
        {
            ok = true;
            value = tok.labelToken();
        }
        ok = ok && !is.nRemainingTokens();
    }
    if (!ok)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is not a switch (" << what << "): allowed yes/no, "
            << "true/false, on/off" << nl << exit(FatalIOError);
    }
    return value;
}

} // End anonymous namespace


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

    using namespace granularInput;

    alphaName_ = getWordOrDefault
    (
        dict, "alpha", "alpha.grains", "name of the volume fraction field"
    );
    UName_ = getWordOrDefault
    (
        dict, "U", "U", "name of the drum-frame velocity field"
    );
    IName_ = getWordOrDefault
    (
        dict, "inertialNumber", "I", "name of the inertial number field"
    );

    isoValue_ = getScalarInRangeOrDefault
    (
        dict, "isoValue", dimless, 0.5, interval::open(0, 1),
        "alpha of the free surface"
    );

    // The default is checked too: it must lie above the isoValue given
    const interval bedRange(interval::gtLe(isoValue_, 1));
    alphaBed_ = getScalarInRangeOrDefault
    (
        dict, "alphaBed", dimless, 0.9, bedRange,
        "alpha of the top of the bed (surface velocity)"
    );
    if (!bedRange.contains(alphaBed_))
    {
        rangeError
        (
            dict, "alphaBed", alphaBed_,
            bedRange.str("alphaBed") + " (the default; give alphaBed)"
        );
    }

    fitFraction_ = getScalarInRangeOrDefault
    (
        dict, "fitFraction", dimless, 0.6, interval::gtLe(0, 1),
        "central fraction of the surface chord used in the line fit"
    );
    nSamples_ = getLabelInRangeOrDefault
    (
        dict, "nSamples", 200, 10, 100000,
        "number of samples along the normal line"
    );
    averageWindow_ = getScalarInRangeOrDefault
    (
        dict, "averageWindow", dimless, 0.5, interval::gtLe(0, 1000),
        "averaging window at the end of the run, in revolutions"
    );
    nBatches_ = getLabelInRangeOrDefault
    (
        dict, "nBatches", 8, windowStatistics::minBatches, 1000,
        "batches of the standard error of the window means"
    );
    nLayersBins_ = getLabelInRangeOrDefault
    (
        dict, "nLayers", 0, 0, 10000,
        "0: layers of cells along the axis, > 0: number of z bins"
    );
    readHistory_ = getSwitchOrDefault
    (
        dict, "readHistory", true,
        "average the history rows of earlier runs too"
    );

    // Any interpolation scheme of OpenFOAM's run-time selection table,
    // which includes this library's cellGradient
    interpolationScheme_ = getWordInListOrDefault
    (
        dict, "interpolationScheme", "cellGradient",
        interpolation<vector>::dictionaryConstructorTablePtr_->sortedToc(),
        "the interpolation scheme on the normal line"
    );

    // Optional parameters: -1 (not checked) takes them from the case
    outlierDistance_ = getScalarInRangeOrDefault
    (
        dict, "outlierDistance", dimLength, -1, interval::gt(0),
        "distance from the fitted line beyond which surface points are "
        "rejected [m]"
    );
    DUser_ = getScalarInRangeOrDefault
    (
        dict, "D", dimLength, -1, interval::gt(0), "drum diameter [m]"
    );
    WUser_ = getScalarInRangeOrDefault
    (
        dict, "W", dimLength, -1, interval::gt(0), "drum width [m]"
    );
    dpUser_ = getScalarInRangeOrDefault
    (
        dict, "dp", dimLength, -1, interval::gt(0), "particle diameter [m]"
    );
    betaUser_ = getScalarInRangeOrDefault
    (
        dict, "beta", dimless, -1, interval::closed(0, 1),
        "wall slip coefficient"
    );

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

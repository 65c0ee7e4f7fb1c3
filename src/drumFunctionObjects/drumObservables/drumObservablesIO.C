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
    Input and output of class Foam::functionObjects::drumObservables: the
    history rows of earlier runs (readOldHistory), the header of the history
    file (writeFileHeader), the profile files of a write time
    (writeProfiles) and the JSON summary with the window statistics
    (writeSummary).

\*---------------------------------------------------------------------------*/

#include "drumObservables.H"
#include "drumObservablesTools.H"
#include "windowStatistics.H"
#include "OFstream.H"
#include "IFstream.H"
#include "mathematicalConstants.H"
#include <algorithm>
#include <initializer_list>
#include <utility>
#include <cstdlib>

using namespace Foam::functionObjects::drumObservablesTools;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A value of a profile file, nan unless valid; name: written before it
//  (nullptr: no name)
struct namedValue
{
    const char* name;
    bool valid;
    Foam::scalar value;
};

//- Write the values, each after a space (and its name and a space)
void writeValues
(
    Foam::Ostream& os,
    std::initializer_list<namedValue> values
)
{
    for (const namedValue& v : values)
    {
        os  << ' ';
        if (v.name)
        {
            os  << v.name << ' ';
        }
        writeValue(os, v.valid, v.value);
    }
}

//- Write the entries ,\n  "key": value of a JSON object (null for a value
//  that is not finite)
void writeJsonEntries
(
    Foam::Ostream& os,
    std::initializer_list<std::pair<const char*, Foam::scalar>> entries
)
{
    for (const auto& e : entries)
    {
        os  << "," << Foam::nl << "  \"" << e.first << "\": ";
        writeJson(os, e.second);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::drumObservables::readOldHistory()
{
    const scalar t0 = time_.startTime().value();
    const fileName dir(baseFileDir()/prefix_);
    if (!Pstream::master() || !isDir(dir))
    {
        return;
    }

    // Start-time directories before this run's start, in time order
    DynamicList<scalar> starts;
    for (const fileName& d : readDir(dir, fileName::DIRECTORY))
    {
        scalar ts;
        if (readScalar(d, ts) && ts < t0)
        {
            starts.append(ts);
        }
    }
    std::sort(starts.begin(), starts.end());

    DynamicList<scalar> times;
    DynamicList<historyRow> rows;
    for (const scalar ts : starts)
    {
        // The directory of this start time (its name as written)
        fileName sub;
        for (const fileName& d : readDir(dir, fileName::DIRECTORY))
        {
            scalar v;
            if (readScalar(d, v) && v == ts)
            {
                sub = dir/d;
            }
        }
        fileNameList files(readDir(sub, fileName::FILE));
        Foam::sort(files);
        for (const fileName& f : files)
        {
            if (!f.startsWith("drumObservables") || f.ext() != "dat")
            {
                continue;
            }
            IFstream is(sub/f);
            string line;
            while (is.good() && is.getLine(line).good())
            {
                if (line.empty() || line[0] == '#')
                {
                    continue;
                }
                // The time and the columns; files of earlier versions have
                // the first six columns only (the others are then nan)
                const char* p = line.c_str();
                char* end = nullptr;
                FixedList<scalar, nColumns + 1> v(NaN);
                label nRead = 0;
                for (label j = 0; j <= nColumns; ++j)
                {
                    const scalar vj = std::strtod(p, &end);
                    if (end == p)
                    {
                        break;
                    }
                    v[j] = vj;
                    nRead = j + 1;
                    p = end;
                }
                if (nRead < 7 || v[0] >= t0)
                {
                    continue;
                }
                // A later file replaces the rows from its own start on
                while (times.size() && times.last() >= v[0])
                {
                    times.remove();
                    rows.remove();
                }
                historyRow r;
                for (label j = 0; j < nColumns; ++j)
                {
                    r[j] = v[j + 1];
                }
                times.append(v[0]);
                rows.append(r);
            }
        }
    }

    if (times.size())
    {
        Log << type() << ' ' << name() << ": " << times.size()
            << " history rows of earlier runs (t = " << times.first()
            << " .. " << times.last() << ") join the averages" << endl;
    }
    times_.transfer(times);
    history_.transfer(rows);
}


void Foam::functionObjects::drumObservables::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Drum observables (lab frame)");
    writeHeaderValue(os, "D [m]", D_);
    writeHeaderValue(os, "W [m]", W_);
    writeHeaderValue(os, "centre layer z [m]", layerZ_[centreLayer_]);
    writeHeaderValue(os, "wall layer z [m]", layerZ_[wallLayer_]);
    writeHeaderValue(os, "theta [deg], h [m], u [m/s]", word("nan: none"));
    writeHeaderValue
    (
        os,
        "u_mid, u_abs, u_axial",
        word("surface_velocity:_tangential_down_the_slope,_|u|,_axial")
    );
    writeCommented(os, "Time");
    for (label j = 0; j < nColumns; ++j)
    {
        writeTabbed(os, columnNames[j]);
    }
    os  << endl;
    writtenHeader_ = true;
}


void Foam::functionObjects::drumObservables::writeProfiles()
{
    if (!Pstream::master())
    {
        return;
    }
    const point& o = frame_->origin();
    const vector& a = frame_->axis();
    const fileName dir(baseTimeDir());
    mkDir(dir);

    // All surface points
    {
        OFstream os(dir/"surface.xy");
        os.precision(writePrecision_);
        os  << "# Free surface alpha = " << isoValue_ << " (lab frame)" << nl
            << "# layer x y z u_x u_y u_z" << nl;
        forAll(surfPoint_, i)
        {
            const point& p = surfPoint_[i];
            const vector& u = surfU_[i];
            os  << surfLayer_[i] << ' ' << p.x() << ' ' << p.y() << ' '
                << p.z() << ' ' << u.x() << ' ' << u.y() << ' ' << u.z()
                << nl;
        }
    }

    const labelPair layers(centreLayer_, wallLayer_);
    const FixedList<word, 2> names({"centre", "wall"});
    for (label j = 0; j < 2; ++j)
    {
        const label l = layers[j];

        // Profile s y, sorted by s
        {
            DynamicList<scalar> s, y;
            forAll(surfPoint_, i)
            {
                if (surfLayer_[i] == l)
                {
                    s.append((surfPoint_[i] - o) & eh_);
                    y.append((surfPoint_[i] - o) & up_);
                }
            }
            labelList order;
            sortedOrder(s, order);
            OFstream os(dir/("surface_" + names[j] + ".xy"));
            os.precision(writePrecision_);
            os  << "# Free surface of the " << names[j] << " layer z = "
                << layerZ_[l] << ": s (horizontal) y (up), from the axis"
                << nl << "# s y" << nl;
            for (const label i : order)
            {
                os  << s[i] << ' ' << y[i] << nl;
            }
        }

        // Radial profile along the normal line
        {
            const layerResult& res = results_[l];
            OFstream os(dir/("profile_" + names[j] + ".xy"));
            os.precision(writePrecision_);
            os  << "# Profile along the normal through the axis, "
                << names[j] << " layer z = " << layerZ_[l] << nl
                << '#';
            writeValues
            (
                os,
                {
                    {"theta", res.valid, res.theta},
                    {"h", res.hValid, res.h},
                    {"u_mid", res.uValid, res.uMid},
                    {"u_abs", res.uValid, res.uAbs},
                    {"u_axial", res.uValid, res.uAxial},
                    {"d_surface", res.surfaceValid, res.dSurface}
                }
            );
            os  << nl << "# d x y z u_x u_y u_z u_t u_n mag(u) alpha";
            if (res.I.size())
            {
                os  << " I";
            }
            os  << nl;
            forAll(res.depth, k)
            {
                const point& p = res.pts[k];
                const vector& u = res.uLab[k];
                os  << res.depth[k] << ' ' << p.x() << ' ' << p.y() << ' '
                    << p.z() << ' ' << u.x() << ' ' << u.y() << ' '
                    << u.z() << ' ' << (u & res.t) << ' ' << (u & res.n)
                    << ' ' << mag(u) << ' ' << res.alpha[k];
                if (res.I.size())
                {
                    os  << ' ' << res.I[k];
                }
                os  << nl;
            }
        }
    }

    // Axial profiles
    {
        OFstream os(dir/"zProfile.dat");
        os.precision(writePrecision_);
        os  << "# Per cell layer along the axis (lab frame)" << nl
            << "# z theta[deg] h[m] u_mid[m/s] mean_surface_u_z[m/s]" << nl;
        forAll(results_, l)
        {
            const layerResult& res = results_[l];
            os  << layerZ_[l];
            writeValues
            (
                os,
                {
                    {nullptr, res.valid, res.theta},
                    {nullptr, res.hValid, res.h},
                    {nullptr, res.uValid, res.uMid},
                    {nullptr, res.valid, res.uzMean}
                }
            );
            os  << nl;
        }
    }
    (void)a;
}


void Foam::functionObjects::drumObservables::writeSummary(const bool final)
{
    if (!Pstream::master() || times_.empty())
    {
        return;
    }

    const scalar tEnd = times_.last();
    const scalar revEnd = frame_->revolutions(tEnd);
    const bool rotating = !frame_->isStatic();
    scalar tStart = times_.first();

    // The window: the samples of the last averageWindow revolutions (all
    // of them in a static frame)
    label nWindow = 0;
    forAll(times_, i)
    {
        const scalar ti = times_[i];
        if
        (
            !rotating
         || mag(revEnd - frame_->revolutions(ti)) <= averageWindow_*(1 + 1e-9)
        )
        {
            if (nWindow == 0)
            {
                tStart = ti;
            }
            ++nWindow;
        }
    }

    List<windowStatistics::result> stats(nColumns);
    {
        scalarList x(times_.size());
        for (label j = 0; j < nColumns; ++j)
        {
            forAll(times_, i)
            {
                x[i] = history_[i][j];
            }
            stats[j] = windowStatistics::compute(times_, x, tStart, nBatches_);
        }
    }

    // Steady: theta, h and u_mid at the centre and the wall (the measured
    // ones) are
    bool steady = true;
    label nMeasured = 0;
    for (label j = 0; j < 6; ++j)
    {
        if (stats[j].n > 0)
        {
            ++nMeasured;
            steady = steady && stats[j].steady;
        }
    }
    steady = steady && nMeasured > 0;

    const scalar Omega = frame_->Omega(tEnd);
    const scalar dp = (dpUser_ > 0) ? dpUser_ : dpCase_;
    const scalar beta = (betaUser_ >= 0) ? betaUser_ : betaCase_;
    const scalar Fr = sqr(Omega)*0.5*D_/mag(gLab_);

    const fileName dir(baseFileDir()/prefix_);
    mkDir(dir);
    OFstream os(dir/"summary");
    os.precision(max(label(10), writePrecision_));

    os  << "{" << nl
        << "  \"name\": \"" << name().c_str() << "\"," << nl
        << "  \"D\": ";
    writeJson(os, D_);
    writeJsonEntries
    (
        os,
        {
            {"W", W_},
            {"AR", W_/D_},
            {"dp", dp > 0 ? dp : NaN},
            {"D_dp", dp > 0 ? D_/dp : NaN},
            {"Omega", Omega},
            {"rpm", Omega*60/constant::mathematical::twoPi},
            {"g", mag(gLab_)},
            {"Fr", Fr},
            {"beta", beta >= 0 ? beta : NaN},
            {"averageWindow", averageWindow_},
            {"windowStart", tStart},
            {"windowEnd", tEnd}
        }
    );
    os  << "," << nl << "  \"windowSamples\": " << nWindow;
    writeJsonEntries(os, {{"revolutions", revEnd}});
    os  << "," << nl << "  \"nBatches\": " << nBatches_;
    os  << "," << nl << "  \"steady\": " << (steady ? "true" : "false");
    for (label j = 0; j < nColumns; ++j)
    {
        const windowStatistics::result& r = stats[j];
        os  << "," << nl << "  \"" << columnNames[j] << "\": {\"mean\": ";
        writeJson(os, r.mean);
        os  << ", \"std\": ";
        writeJson(os, r.stdDev);
        os  << ", \"n\": " << r.n << ", \"stdErr\": ";
        writeJson(os, r.stdErr);
        os  << ", \"drift\": ";
        writeJson(os, r.drift);
        os  << ", \"driftStdErr\": ";
        writeJson(os, r.driftStdErr);
        os  << ", \"steady\": " << (r.steady ? "true" : "false") << "}";
    }
    os  << nl << "}" << nl;

    if (log && final)
    {
        Info<< type() << ' ' << name() << ": window t = " << tStart << " .. "
            << tEnd << " (" << nWindow << " samples, " << nBatches_
            << " batches): " << (steady ? "steady" : "NOT steady") << nl;
        for (label j = 0; j < 6; ++j)
        {
            const windowStatistics::result& r = stats[j];
            Info<< "    " << columnNames[j] << " = " << r.mean << " +- "
                << r.stdErr << " (std " << r.stdDev << ", drift " << r.drift
                << " +- " << r.driftStdErr << ")" << nl;
        }
        Info<< endl;
    }
}


// ************************************************************************* //

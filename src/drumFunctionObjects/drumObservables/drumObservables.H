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

Class
    Foam::functionObjects::drumObservables

Group
    grpFieldFunctionObjects

Description
    Observables of the granular flow in a rotating drum, measured in the
    laboratory (fixed) frame although the fields live in the drum frame.

    The frame is read from constant/rotatingFrameProperties (class
    rotatingFrame: origin o, unit axis a, angle theta(t), rate Omega(t)).
    With R = R(theta(t)) and r = x - o (drum frame):

        x_lab = o + R & r
        u_lab = R & (U + w x r),        w = Omega a

    Lab basis (from the lab gravity vector g of constant/g):

        up  = -(g - (g.a) a)/|g - (g.a) a|      (against gravity)
        e_h = up x a                            (horizontal, in the section)
        s = (x_lab - o).e_h,  y = (x_lab - o).up,  z = (x_lab - o).a

    Cell layers: the cells are grouped into layers along the axis by the z
    of their centres (centres closer than 1e-6 D form one layer), or into
    nLayers equal bins of z when nLayers > 0 (meshes that are not layered).
    The centre layer is the one whose z is closest to 0 (the centre plane,
    or the first cell layer of a half drum), the wall layer the one with
    the largest z (the last layer before the end wall z = W/2).

    Free surface (alpha = isoValue): for every internal face whose two cells
    lie in the same layer and whose cell values of alpha bracket isoValue,
    the crossing point on the segment between the two cell centres, by
    linear interpolation of alpha (exact for an alpha linear in space; for
    polyhedral meshes as for hexahedra; no iso-surface topology needed,
    which is why this is preferred here to libsampling's isoSurface: every
    layer gives its own 2D profile directly). The velocity at a crossing
    point is interpolated with the same weight. Accuracy of the angle
    (tests/observables): exact for an alpha linear across the surface;
    0.01-0.05 deg for a surface two cells wide (as MULES keeps it); up to
    0.7 deg for a surface sharper than one cell (one of the two values is
    then clipped at 0 or 1).

    Dynamic angle: in each layer, the least-squares line y = c + b s through
    the surface points of the central part of the chord,
    |s - s_c| <= fitFraction (s_max - s_min)/2, s_c = (s_min + s_max)/2;

        theta_dyn = atan(b) sign(Omega)     [deg]   (sign(0) = 1)

    so that the angle is positive for the bed lifted by the rotation. A
    point with another one within outlierDistance (default 0.05 D) along
    the chord and more than outlierDistance above it is not on the free
    surface (air under the bed, e.g. dragged along a moving wall) and is
    left out; points farther than outlierDistance from the line (drops,
    bubbles) are rejected and the line fitted again, until none is.

    Surface midpoint and normal line: the unit upward surface normal
    n = (up - b e_h)/sqrt(1 + b^2) and tangent t = (e_h + b up)/sqrt(1+b^2);
    the line through the axis along n meets the fitted surface at

        P_s = o + c/sqrt(1 + b^2) n      (in the layer's plane z)

    Along the normal line, at depths d_k = -dUp + k (dUp + dMax)/(nSamples-1)
    below P_s, from dUp = 2 outlierDistance above the fitted line (the local
    surface may lie above it) down to dMax = c/sqrt(1 + b^2) + D/2 (the far
    wall), the frame point of each lab point is located in the mesh, U interpolated there with the
    selected interpolation scheme and turned into u_lab. The default scheme
    cellGradient takes the value of the cell c holding the point plus the
    least-squares gradient (grad U)_c & (x - C_c): exact for fields linear
    in space on any mesh, and, on meshes extruded along the axis (sampled at
    the cell-centre z), free of the end-wall boundary values, which
    cellPoint mixes into the layer next to the wall through its point values
    (a no-slip wall then drags the wall-layer profile towards the rigid
    rotation). Any interpolation scheme of OpenFOAM may be chosen instead.
    The local free surface on the normal line, d_s: the crossing of
    alpha = isoValue from the air above to the grains below that lies
    nearest to P_s (linear between the two samples). Its height above the
    fitted line, -d_s, is written to the profiles. Then:

        h     = depth below the local surface where the velocity down the
                slope, u_lab.t_down, first vanishes, linearly interpolated
                between the two samples (or the surface and the sample) that
                bracket it: the flowing-layer thickness (Felix et al. 2007);
                h = 0 when the surface does not move down the slope (a bed
                in rigid rotation whose surface passes through the axis)
        u_s   = u_lab of the grains at the local surface: the velocity of
                the top of the bed (the first sample below d_s with alpha >=
                alphaBed, default 0.9) and of a sample below it, extrapolated
                linearly to d_s (exact for a velocity linear in depth)
        u_mid = u_s . t_down, the tangential surface velocity, positive
                down the slope (t_down = -sign(b) t)
        u_ax  = u_s . a, the axial surface velocity
        |u|   = |u_s|, with the normal component (the former u_mid)

    Taking the grains' velocity below d_s keeps the air's (spurious)
    currents out of u_mid (in a 2D drum they changed its window mean by
    25 % between the drum and the laboratory frame). Quantities that
    cannot be measured (no surface, no sign change) are written as nan and
    left out of the statistics.

    Output (postProcessing/<name>/):
    - <startTime>/drumObservables.dat: every execution (use executeControl
      and executeInterval to choose how often, e.g. every N time steps):
      time theta_centre theta_wall h_centre h_wall u_mid_centre u_mid_wall
      u_abs_centre u_abs_wall u_axial_centre u_axial_wall
      (theta in degrees, h in m, u in m/s)
    - <time>/ at write times (writeControl, writeInterval):
      - surface.xy: all free-surface points: layer, x y z (lab), u_lab, with
        u_z = u_lab.a the axial velocity of the surface (axial flow map)
      - surface_centre.xy, surface_wall.xy: the profiles s y of the two
        layers (lab, relative to the axis), sorted by s
      - profile_centre.xy, profile_wall.xy: along the normal line, d (depth
        below the fitted line's P_s; the header gives the local surface
        d_s), x y z (lab), u_lab (3), u_t, u_n, |u_lab|,
        alpha, and I when the field inertialNumber exists (nan where
        alpha < alphaBed: I is undefined in the air and the surface layer)
      - zProfile.dat: per layer z, theta, h, u_mid, mean surface u_z
    - summary (JSON), at every write and at the end: per history column,
      over the last averageWindow revolutions (class windowStatistics):
      the time-weighted mean and standard deviation ("mean", "std"), the
      standard error of the mean from nBatches batch means ("stdErr"), the
      drift over the window (the change of the batch means' fitted line
      over half the window) with its standard error ("drift",
      "driftStdErr") and "steady" (|drift| <= 2 driftStdErr); "steady" at
      the top level: theta, h and u_mid at the centre and the wall are all
      steady. Also the parameters D, W, AR, d_p, D/d_p, Omega, rpm,
      Fr = Omega^2 (D/2)/|g|, beta (null when unknown). The log gives the
      window means +- their standard errors at the end. (OpenFOAM's
      timeControl calls end() only at an execute or write time: end a run
      on a write time, or the summary is that of the last write.)

    D: from the entry, or twice the largest distance of a mesh point from
    the axis. W: from the entry, or from the extent of the mesh along the
    axis (doubled when the mesh starts at z = 0: a half drum). d_p: from the
    entry, or the entry d of a coefficient dictionary of the first phase of
    constant/transportProperties. beta: from the entry, or the average
    valueFraction of the partialSlip patches of U (not coulombFriction).

Usage
    In system/controlDict functions, or in the functions of a dictionary
    for postProcess -dict DICT. For postProcess -func drumObservables copy
    src/drumFunctionObjects/caseDicts/drumObservables (these entries) into
    the case's system/ (postProcess looks there first). postProcess reads
    the fields of each time itself; with -func, the fields need not be
    listed (the function object reads alpha, U and I when they are not
    registered). executeControl/executeInterval set how often the history
    is sampled (e.g. every N time steps; timeControl also executes at
    every write time), writeControl when the profiles and the summary are
    written:
    \verbatim
    drum
    {
        type            drumObservables;
        libs            ("libdrumFunctionObjects.so");
        executeControl  timeStep;
        executeInterval 10;
        writeControl    writeTime;

        alpha           alpha.grains;
        U               U;
        inertialNumber  I;
        isoValue        0.5;
        alphaBed        0.9;
        fitFraction     0.6;
        nSamples        200;
        interpolationScheme cellGradient;
        averageWindow   0.5;
        nBatches        8;
        nLayers         0;
        readHistory     yes;
        // outlierDistance 0.025;
        // D  0.5;  W  0.05;  dp  0.5e-3;  beta  0.1;
    }
    \endverbatim

    \table
        Property     | Description                          | Required | Default
        type         | drumObservables                      | yes |
        alpha        | name of the volume fraction field    | no  | alpha.grains
        U            | name of the (drum-frame) velocity    | no  | U
        inertialNumber | name of the inertial number field (optional) | no | I
        isoValue     | alpha of the free surface, 0 < . < 1 | no  | 0.5
        alphaBed     | alpha of the top of the bed (u_mid), isoValue < . <= 1 | no | 0.9
        fitFraction  | central fraction of the chord fitted, 0 < . <= 1 | no | 0.6
        nSamples     | samples along the normal line, 10 <= . <= 100000 | no | 200
        interpolationScheme | cellGradient, or cell, cellPoint, ... | no | cellGradient
        averageWindow | window of the averages [rev], 0 < . <= 1000 | no | 0.5
        nBatches     | batches of the standard error, 4 <= . <= 1000 | no | 8
        nLayers      | 0: cell layers; > 0: that many z bins (<= 10000) | no | 0
        readHistory  | a restarted run averages the earlier runs' rows too | no | yes
        outlierDistance | rejection distance of the line fit [m], > 0 | no | 0.05 D
        D            | drum diameter [m], > 0               | no  | from mesh
        W            | drum width [m], > 0                  | no  | from mesh
        dp           | particle diameter [m], > 0           | no  | transportProperties
        beta         | wall slip coefficient, 0 <= . <= 1   | no  | partialSlip of U
        writePrecision | precision of the output            | no  | 6
        executeControl, executeInterval, writeControl, writeInterval | see timeControl | no | timeStep 1
    \endtable

    Any other value stops with a FatalIOError naming the keyword, the
    dictionary and the allowed range. The averages are over the samples of
    this run and, with readHistory (default), over the rows before its start
    time in the drumObservables*.dat files of earlier runs of the same name
    (a restart: the later file wins from its own start time on).

    Parallel runs: the samples on the normal line and the surface points are
    gathered from all processors; surface crossings across processor
    boundaries are not used (a few points fewer on the profile).

SourceFiles
    drumObservables.C
    drumObservablesGeometry.C
    drumObservablesSurface.C
    drumObservablesSampling.C
    drumObservablesIO.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_drumObservables_H
#define functionObjects_drumObservables_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "volFields.H"
#include "rotatingFrame.H"
#include "DynamicList.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class drumObservables Declaration
\*---------------------------------------------------------------------------*/

class drumObservables
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    //- Columns of the history (after the time)
    static const label nColumns = 10;

    //- One history row
    typedef FixedList<scalar, nColumns> historyRow;

    //- Names of the history columns
    static const char* const columnNames[nColumns];

    //- What is measured in one cell layer
    struct layerResult
    {
        //- A surface line was fitted
        bool valid = false;
        //- Dynamic angle [deg]
        scalar theta = 0;
        //- Slope and intercept of y = c + b s
        scalar b = 0;
        scalar c = 0;
        //- Flowing-layer thickness [m] (valid if hValid)
        bool hValid = false;
        scalar h = 0;
        //- Surface velocity at the local surface (valid if uValid):
        //  tangential (down the slope), |u_lab|, axial
        bool uValid = false;
        scalar uMid = 0;
        scalar uAbs = 0;
        scalar uAxial = 0;
        //- Depth of the local free surface below P_s (valid if
        //  surfaceValid; negative: above the fitted line)
        bool surfaceValid = false;
        scalar dSurface = 0;
        //- Mean axial velocity of the surface points of the layer
        scalar uzMean = 0;
        //- Lab surface midpoint, normal and tangent
        point Ps = Zero;
        vector n = Zero;
        vector t = Zero;
        //- Samples along the normal line (lab): depth, point, u_lab,
        //  alpha, I (I only if the field exists)
        DynamicList<scalar> depth;
        DynamicList<point> pts;
        DynamicList<vector> uLab;
        DynamicList<scalar> alpha;
        DynamicList<scalar> I;
    };


private:

    // Private Data

        //- Names of the fields
        word alphaName_;
        word UName_;
        word IName_;

        //- Settings
        scalar isoValue_;

        //- alpha of the top of the bed, where u_mid is taken
        scalar alphaBed_;
        scalar fitFraction_;
        label nSamples_;
        word interpolationScheme_;
        scalar averageWindow_;
        label nBatches_;
        label nLayersBins_;
        bool readHistory_;
        scalar outlierDistance_;

        //- Parameters (negative: take from the case)
        scalar DUser_;
        scalar WUser_;
        scalar dpUser_;
        scalar betaUser_;

        //- Slip coefficient of the U patches (-1: none found)
        scalar betaCase_;

        //- Particle diameter of transportProperties (-1: none found)
        scalar dpCase_;

        //- The rotating frame
        autoPtr<rotatingFrame> frame_;

        //- Lab gravity (constant/g) and the lab basis
        vector gLab_;
        vector up_;
        vector eh_;

        //- Geometry of the mesh
        scalar D_;
        scalar W_;

        //- Layer of each cell, z of each layer
        labelList cellLayer_;
        scalarField layerZ_;
        label centreLayer_;
        label wallLayer_;

        //- History of the time series (for the averages)
        DynamicList<scalar> times_;
        DynamicList<historyRow> history_;

        //- Results of the last execution
        List<layerResult> results_;
        //- Surface points of the last execution: layer, lab point, u_lab
        DynamicList<label> surfLayer_;
        DynamicList<point> surfPoint_;
        DynamicList<vector> surfU_;
        //- Time of the last execution
        scalar lastTime_;
        bool executed_;


    // Private Member Functions

        //- Build the layers and the geometry (D, W)
        void calcGeometry();

        //- Lab gravity from constant/g
        void readGravity();

        //- Particle diameter from transportProperties (-1 if not found)
        scalar readDp() const;

        //- Slip coefficient from the partialSlip patches of U (-1 if none)
        static scalar readBeta(const volVectorField& U);

        //- Surface points of all layers at time t; false (with a
        //  warning) if the fields are neither registered nor readable
        bool calcSurface(const scalar t);

        //- Line fit (theta, P_s, n, t) of every layer's surface points
        //  at time t (class lineFit)
        void fitLayers(const scalar t);

        //- Fit (fitLayers), normal line, h and u_mid of every layer at
        //  time t
        void calcLayers(const scalar t);

        //- Seed the history (for the averages) with the rows before the
        //  start time in the history files of earlier runs (restarts)
        void readOldHistory();

        //- Write the header of the history file
        virtual void writeFileHeader(Ostream& os);

        //- Write the profile files for the current time
        void writeProfiles();

        //- Write the summary file (and, if final, the window means to
        //  the log)
        void writeSummary(const bool final);

        //- No copy construct
        drumObservables(const drumObservables&) = delete;

        //- No copy assignment
        void operator=(const drumObservables&) = delete;


public:

    //- Runtime type information
    TypeName("drumObservables");


    // Constructors

        //- Construct from Time and dictionary
        drumObservables
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~drumObservables() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Measure and append to the history
        virtual bool execute();

        //- Write the profiles and the summary
        virtual bool write();

        //- Write the summary at the end of the run
        virtual bool end();

        //- Results of the last execution (per layer)
        const List<layerResult>& results() const
        {
            return results_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

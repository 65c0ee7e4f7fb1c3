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
    laboratory frame although the fields live in the drum frame (frame of
    constant/rotatingFrameProperties, gravity of constant/g):

        x_lab = o + R(theta(t)) & (x - o)
        u_lab = R(theta(t)) & (U + Omega a x (x - o))

    In every cell layer along the axis the free surface alpha = isoValue is
    found on the segments between neighbouring cell centres, and the
    least-squares line y = c + b s through the central part of the chord
    (class lineFit) gives the dynamic angle

        theta = atan(b) sign(Omega)   [deg]

    Along the surface normal through the axis, U and alpha are sampled (by
    default with the interpolation scheme cellGradient, class
    interpolationCellGradient): the flowing-layer thickness h is the depth
    below the local surface where the velocity down the slope vanishes,
    u_mid the grains' velocity down the slope at the local surface. The
    centre and the wall layer are written every execution (history), the
    profiles at write times, and a JSON summary of the window statistics
    over the last averageWindow revolutions (class windowStatistics).

    The method (layers, crossings, the fit, the normal line, the output
    files, the window statistics, restarts, parallel runs) is described in
    doc/drumObservables.md.

Usage
    In system/controlDict functions, or for postProcess (-func
    drumObservables with a copy of src/drumFunctionObjects/caseDicts/
    drumObservables in system/; postProcess reads alpha, U and I itself):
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
    dictionary and the allowed range.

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

"""The dictionaries of the snappyHexMesh drum (makeDrumCase --mesh snappy):
the background box, the feature edges, snappyHexMeshDict and the
changeDictionaryDict that makes the centre plane a symmetry plane.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
from .formats import exact, vertices


def snappy_background(R, W, n_across, layout="half", nz=4):
    """Background box of snappyHexMesh around the drum: cell size
    D/n_across across, and along z nz cells between the drum's end planes
    plus one outside each: the planes cut the cells next to them at a
    quarter of their thickness (never through a cell centre or on a face),
    so that castellation stops a quarter cell short of them and snapping
    moves the faces onto them. Returns (text of blockMeshDict, a point
    inside the drum for locationInMesh)."""
    z0, z1 = (0.0, 0.5 * W) if layout == "half" else (-0.5 * W, 0.5 * W)
    dz = (z1 - z0) / (nz + 0.5)
    za, zb = z0 - 0.75 * dz, z1 + 0.75 * dz
    dx = 2 * R / n_across
    nx = n_across + 2
    xa = -R - dx * 1.0 - 0.2371 * dx           # off-centre, not symmetric
    xb = xa + nx * dx
    inside = (0.1234 * dx, 0.3456 * dx, z0 + 0.5 * (z1 - z0) + 0.1357 * dz)
    lines = [
        "// Background box for snappyHexMesh (system/snappyHexMeshDict):",
        "// %d x %d x %d cells of %s x %s x %s m around the drum"
        % (nx, nx, nz + 2, exact(dx), exact(dx), exact(dz)),
        "",
    ]
    lines += vertices(((xa, xa), (xb, xa), (xb, xb), (xa, xb)), (za, zb))
    lines += [
        "blocks",
        "(",
        "    hex (0 1 2 3 4 5 6 7) (%d %d %d) simpleGrading (1 1 1)"
        % (nx, nx, nz + 2),
        ");",
        "",
        "edges ();",
        "",
        "// The box's faces are all removed by snappyHexMesh; naming them",
        "// 'wall' (the drum wall's patch) leaves no empty extra patch",
        "boundary",
        "(",
        "    wall",
        "    {",
        "        type wall;",
        "        faces",
        "        (",
        "            (0 3 2 1)",
        "            (4 5 6 7)",
        "            (0 1 5 4)",
        "            (1 2 6 5)",
        "            (2 3 7 6)",
        "            (3 0 4 7)",
        "        );",
        "    }",
        ");",
        "",
        "mergePatchPairs ();",
        "",
    ]
    return "\n".join(lines), inside


def surface_feature_extract_dict(header=""):
    """Text of surfaceFeatureExtractDict: the feature edges of drum.stl for
    snappyHexMesh's explicit feature snapping."""
    return header + """// Feature edges of the drum surface (the circles where the wall meets the
// end wall and the centre plane, the lifters' edges) for snappyHexMesh's
// explicit feature snapping: constant/triSurface/drum.eMesh

drum.stl
{
    extractionMethod    extractFromSurface;

    // edges whose faces meet at less than 150 deg are features: the wall's
    // facets meet at a few degrees, its corners at 90
    includedAngle       150;

    subsetFeatures
    {
        nonManifoldEdges    no;
        openEdges           yes;
    }

    writeObj            no;
}
"""


def snappy_hex_mesh_dict(inside, layout="half", level=0, header=""):
    """Text of snappyHexMeshDict: castellate and snap to drum.stl (no
    layers), the STL solids become the patches wall, endWall (wall) and
    centrePlane. The centre plane is meshed as a plain patch: snapping
    keeps the points of a symmetry patch in their plane, so they would not
    reach the surface; change_dictionary_dict() makes it symmetry after."""
    regions = [("wall", "wall"), ("endWall", "wall")]
    if layout == "half":
        regions.append(("centrePlane", "patch"))
    geo = "\n".join("            %s { name %s; }" % (r, r) for r, _ in regions)
    # the level refines at the cylindrical wall (and lifters) only
    ref = "\n".join(
        "                %s\n                {\n"
        "                    level       (%d %d);\n"
        "                    patchInfo   { type %s; }\n"
        "                }" % (r, level if r == "wall" else 0,
                             level if r == "wall" else 0, t)
        for r, t in regions)
    return header + """// The drum of constant/triSurface/drum.stl (written by makeDrumCase
// --mesh snappy): castellated from the background box of blockMeshDict,
// snapped onto the surface and its feature edges; no boundary layers.

castellatedMesh true;
snap            true;
addLayers       false;

geometry
{
    drum.stl
    {
        type    triSurfaceMesh;
        name    drum;
        regions         // STL solid -> patch name
        {
%(geo)s
        }
    }
}

castellatedMeshControls
{
    maxLocalCells       2000000;
    maxGlobalCells      4000000;
    minRefinementCells  0;
    maxLoadUnbalance    0.10;
    nCellsBetweenLevels 3;

    features
    (
        { file "drum.eMesh"; level %(level)d; }
    );

    refinementSurfaces
    {
        drum
        {
            level   (0 0);
            regions
            {
%(ref)s
            }
        }
    }

    resolveFeatureAngle 30;
    refinementRegions {}

    locationInMesh (%(inside)s);
    allowFreeStandingZoneFaces false;
}

snapControls
{
    nSmoothPatch    3;
    tolerance       2.0;
    nSolveIter      50;
    nRelaxIter      5;
    nFeatureSnapIter 10;
    implicitFeatureSnap false;
    explicitFeatureSnap true;
    multiRegionFeatureSnap true;
}

addLayersControls
{
    relativeSizes   true;
    layers          {}
    expansionRatio  1.0;
    finalLayerThickness 0.3;
    minThickness    0.1;
    nGrow           0;
    featureAngle    60;
    nRelaxIter      3;
    nSmoothSurfaceNormals 1;
    nSmoothNormals  3;
    nSmoothThickness 10;
    maxFaceThicknessRatio 0.5;
    maxThicknessToMedialRatio 0.3;
    minMedialAxisAngle 90;
    nBufferCellsNoExtrude 0;
    nLayerIter      50;
}

meshQualityControls
{
    maxNonOrtho         65;
    maxBoundarySkewness 20;
    maxInternalSkewness 4;
    maxConcave          80;
    minVol              1e-13;
    minTetQuality       1e-15;
    minArea             -1;
    minTwist            0.02;
    minDeterminant      0.001;
    minFaceWeight       0.05;
    minVolRatio         0.01;
    minTriangleTwist    -1;
    nSmoothScale        4;
    errorReduction      0.75;
}

mergeTolerance  1e-6;
""" % dict(geo=geo, ref=ref, level=level,
           inside=" ".join(exact(x) for x in inside))


def change_dictionary_dict(header=""):
    """changeDictionaryDict: centrePlane (meshed by snappyHexMesh as a
    patch) becomes the symmetry plane."""
    return header + """// After snappyHexMesh: the centre plane z = 0 is the symmetry plane
// (snapped as a plain patch: snapping would hold a symmetry patch's points
// in their castellated plane)

boundary
{
    centrePlane
    {
        type        symmetry;
        inGroups    (symmetry);
    }
}
"""

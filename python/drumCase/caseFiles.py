"""Writing a drum case: the template filled in, the mesh dictionaries
(blockMesh O-grid or Cartesian box, the 2D polyhedral extrusion, the
snappyHexMesh surface and dictionaries), system/drumParameters and the
<case>.foam of ParaView.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import os
import shutil

from . import blockMesh, drumSurface, snappyDicts
from .formats import fmt, write_dict
from .templates import TEMPLATE, fill_template, substitutions


def parameters_dict(P):
    """The body of system/drumParameters: the case's parameters, read back
    by makeDrumCase --set-fill (fill, mesh) and the post-processing."""
    kind, val = P["slip"]

    def plain(*keys):
        """The lines 'key value;' of the parameters P[key]."""
        return ["%-16s%s;" % (key, fmt(P[key])) for key in keys]

    lines = [
        "// Written by makeDrumCase: the parameters of this case. Read back by",
        "// 'makeDrumCase --set-fill .' (fill, mesh); informative otherwise.",
        "",
        "D               %s;     // drum diameter (m)" % fmt(P["D"]),
        "W               %s;     // drum width (m), AR = W/D = %s"
        % (fmt(P["W"]), fmt(P["AR"])),
        "fill            %s;     // fill fraction of the volume" % fmt(P["fill"]),
    ] + plain("d", "rho_p", "phi", "mu_s", "mu_2", "I0") + [
        "rheology        %s;" % P["rheology"],
        "nuAir           %s;     // m2/s (constant/transportProperties)"
        % fmt(P["nuAir"]),
        "omega           %s;     // rad/s" % fmt(P["omega"]),
        "rpm             %s;" % fmt(P["rpm"]),
        "Fr              %.6g;   // Omega^2 R/g" % P["Fr"],
        "wallSlip        %s;" % kind,
        "%s %s;" % ("beta           " if kind == "partialSlip"
                    else "slipLength     ", fmt(val)),
        "wallFriction    %s;     // coulombFriction mu_w (none: off)"
        % (fmt(P["friction"][0]) if P.get("friction") else "none"),
        "wallFrictionOn  %s;" % (P["friction"][1] if P.get("friction")
                                 else "none"),
        "layout          %s;     // 2d, half (symmetry at z = 0), full"
        % P["layout"],
        "mesh            %s;     // block (O-grid), poly (polyDualMesh), "
        "snappy, cartesian" % P["mesh"],
    ] + plain("nAcross", "nz", "innerRatio", "innerCurvature",
              "radialGrading", "endWallGrading", "centreGrading") + [
        "solver          %s;" % P["solver"],
        "preset          %s;     // numerical settings (system/fvSolution, "
        "controlDict)" % P["preset"],
    ]
    if P["mesh"] == "snappy":
        lines += [
            "lifters         %d;     // snappy: bars on the wall" % P["lifters"],
        ] + plain("lifterHeight", "lifterWidth", "snappyLevel")
    return "\n".join(lines) + "\n"


def touch_foam_file(case):
    """An empty <case name>.foam in the case for ParaView's OpenFOAM reader
    (paraFoam -touch), unless there is one."""
    path = os.path.join(case, os.path.basename(os.path.abspath(case))
                        + ".foam")
    if not os.path.exists(path):
        open(path, "a").close()


def write_case(case, P):
    """Write the case directory for the case parameters P: the template
    with its placeholders filled, the mesh dictionaries,
    system/drumParameters and <case>.foam."""
    S = substitutions(P)
    for root, dirs, files in os.walk(TEMPLATE):
        rel = os.path.relpath(root, TEMPLATE)
        out_dir = os.path.join(case, rel)
        os.makedirs(out_dir, exist_ok=True)
        for name in files:
            src = os.path.join(root, name)
            dst = os.path.join(out_dir, name)
            with open(src) as f:
                text = fill_template(f.read(), S, src)
            with open(dst, "w") as f:
                f.write(text)
            shutil.copymode(src, dst)
    if P["mesh"] == "snappy":
        write_snappy(case, P)
    elif P["mesh"] == "cartesian":
        write_dict(case, "blockMeshDict", blockMesh.cartesian_block_mesh_dict(
            R=P["R"], W=P["W"], n_across=P["nAcross"], layout=P["layout"],
            nz=P["nz"], end_wall_grading=P["endWallGrading"],
            centre_grading=P["centreGrading"]))
        write_dict(case, "topoSetDict", blockMesh.topo_set_dict(P["R"],
                                                                P["W"]))
    else:
        write_o_grid(case, P)
    write_dict(case, "drumParameters", parameters_dict(P))
    touch_foam_file(case)


def write_o_grid(case, P):
    """The O-grid's blockMeshDict and, for a 2D polyhedral mesh, the
    dictionaries that extrude its dual into one layer again."""
    poly2d = P["mesh"] == "poly" and P["layout"] == "2d"
    write_dict(case, "blockMeshDict", blockMesh.block_mesh_dict(
        R=P["R"], W=P["W"], n_across=P["nAcross"],
        inner_ratio=P["innerRatio"], inner_curvature=P["innerCurvature"],
        radial_grading=P["radialGrading"], layout=P["layout"], nz=P["nz"],
        end_wall_grading=P["endWallGrading"],
        centre_grading=P["centreGrading"], split_front_back=poly2d,
        # the half fill's flat surface (y = 0) on cell faces of the
        # hexahedra or of their dual
        centre="cells" if P["mesh"] == "poly" else "faces"))
    if not poly2d:
        return
    write_dict(case, "extrudeMeshDict", (
        "// 2D polyhedral mesh: the dual of the 2D O-grid is not one "
        "cell thick;\n// its front patch (polygons) is extruded "
        "again into one layer.\n\n"
        "constructFrom   patch;\n"
        "sourceCase      \"$FOAM_CASE\";\n"
        "sourcePatches   (front);\n"
        "exposedPatchName back;\n"
        "flipNormals     true;\n"
        "extrudeModel    linearNormal;\n"
        "nLayers         1;\n"
        "expansionRatio  1;\n"
        "linearNormalCoeffs\n{\n    thickness   %s;\n}\n"
        "mergeFaces      false;\n"
        "mergeTol        0;\n") % fmt(0.5 * P["W"]))
    write_dict(case, "createPatchDict", (
        "pointSync       false;\n\n"
        "patches\n(\n    {\n        name        frontAndBack;\n"
        "        patchInfo   { type empty; }\n"
        "        constructFrom patches;\n"
        "        patches     (front back);\n    }\n);\n"))


def write_snappy(case, P):
    """The drum surface and the snappyHexMesh dictionaries."""
    R, W, lay = P["R"], P["W"], P["layout"]
    tri = os.path.join(case, "constant", "triSurface")
    os.makedirs(tri, exist_ok=True)
    with open(os.path.join(tri, "drum.stl"), "w") as f:
        f.write(drumSurface.drum_stl(
            R, W, layout=lay, n_lifters=P["lifters"],
            lifter_height=P["lifterHeight"], lifter_width=P["lifterWidth"],
            n_arc=max(144, 4 * P["nAcross"])))
    # along z: the cells between the end planes (as the O-grid's nz, but
    # uniform), the box one cell beyond
    bm, inside = snappyDicts.snappy_background(R, W, P["nAcross"], lay,
                                               P["nz"])
    write_dict(case, "blockMeshDict", bm)
    write_dict(case, "surfaceFeatureExtractDict",
               snappyDicts.surface_feature_extract_dict())
    write_dict(case, "snappyHexMeshDict", snappyDicts.snappy_hex_mesh_dict(
        inside, lay, P["snappyLevel"]))
    if lay == "half":
        write_dict(case, "changeDictionaryDict",
                   snappyDicts.change_dictionary_dict())

"""The case template etc/templates/rotatingDrum and its substitutions: the
values of its @KEY@ placeholders from the case parameters.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import os
import re

from .formats import fmt
from .meshing import mesh_steps
from .presets import P_TOLERANCE, PROJECT

TEMPLATE = os.path.join(PROJECT, "etc", "templates", "rotatingDrum")

RELAXATION = """relaxationFactors
{
    equations
    {
        ".*"            1;
    }
}"""


def substitutions(P):
    """The values of the template's @KEY@ placeholders (a dict by KEY) for
    the case parameters P (parameters.resolve)."""
    S = {}
    for part in (_walls, _physics, _control, _numerics, _allrun):
        S.update(part(P))
    return S


def _walls(P):
    """The wall boundary conditions of U, p_rgh and alpha.grains, and the
    relaxation factors that go with them."""
    S = {}
    kind, val = P["slip"]
    if kind == "partialSlip":
        S["WALLDESC"] = ("partialSlip, valueFraction beta = %s (0 full slip, "
                         "1 adherence)" % fmt(val))
        wallU = ("        type            partialSlip;\n"
                 "        valueFraction   uniform %s;\n"
                 "        value           uniform (0 0 0);" % fmt(val))
    else:
        S["WALLDESC"] = ("navierSlip, slip length %s m (mesh independent)"
                         % fmt(val))
        wallU = ("        type            navierSlip;\n"
                 "        slipLength      %s;\n"
                 "        value           uniform (0 0 0);" % fmt(val))
    endWallU = wallU
    friction = P.get("friction")
    S["RELAXATION"] = RELAXATION
    if friction is not None:
        coulomb = ("        type            coulombFriction;\n"
                   "        mu_w            %s;\n"
                   "        value           uniform (0 0 0);" % fmt(friction[0]))
        desc = "coulombFriction, mu_w = %s" % fmt(friction[0])
        if friction[1] == "both":
            S["WALLDESC"] = desc
        else:
            S["WALLDESC"] = "%s %s; the other wall %s" % (
                "cylinder" if friction[1] == "wall" else "end wall", desc,
                S["WALLDESC"])
        if friction[1] in ("wall", "both"):
            wallU = coulomb
        if friction[1] in ("endWall", "both"):
            endWallU = coulomb
        # No relaxationFactors: v1912's fvMatrix::relax(1) adds max - min
        # of a wall's internal coefficients to the tangential diagonal,
        # with the old velocity in the source, a drag towards the last
        # step's velocity on sliding faces (tests/src/granularBoundaryConditions/
        # coulombIncline)
        S["RELAXATION"] = (
            "// No relaxationFactors: with coulombFriction walls even a "
            "factor 1 would\n// add a drag towards the last time step's "
            "velocity on the sliding faces\n// (fvMatrix::relax; "
            "src/granularBoundaryConditions/coulombFriction).")
    S["WALLU"] = wallU
    lay = P["layout"]

    def other(endwall_body, sym="symmetry", empty="empty"):
        if lay == "2d":
            return ("    frontAndBack\n    {\n        type            %s;\n"
                    "    }" % empty)
        out = "    endWall\n    {\n%s\n    }" % endwall_body
        if lay == "half":
            out += "\n    centrePlane\n    {\n        type            %s;\n    }" % sym
        return out

    S["OTHERU"] = other(endWallU)
    S["OTHERP"] = other("        type            fixedFluxPressure;\n"
                        "        value           $internalField;")
    S["OTHERALPHA"] = other("        type            zeroGradient;")
    return S


def _physics(P):
    """The fill, the phases' transport properties, the rotation, the
    application and its libraries."""
    S = {}
    kind = P["slip"][0]
    friction = P.get("friction")
    S["FILL"] = fmt(P["fill"])
    S["NUAIR"] = fmt(P["nuAir"])
    if P["solver"] == "interFoam":
        S["RATEDESC"] = "Not read by the packaged interFoam (check case)."
        S["RATE"] = "omega       0;"
    else:
        S["RATEDESC"] = ("Omega = %s rad/s = %s rpm, Fr = Omega^2 R/g = %.4g."
                         % (fmt(P["omega"]), fmt(P["rpm"]), P["Fr"]))
        S["RATE"] = "omega       %s;        // rad/s (%s rpm)" % (
            fmt(P["omega"]), fmt(P["rpm"]))
    if P["solver"] == "interFoam":
        S["GRAINDESC"] = ("Newtonian stand-in (check case for the packaged "
                          "interFoam), rho = phi rho_p.")
        S["GRAINS"] = ("    transportModel  Newtonian;\n"
                       "    nu              %s;\n"
                       "    rho             %s;" % (fmt(P["nuGrains"]),
                                                    fmt(P["rho"])))
    else:
        S["GRAINDESC"] = ("%s (mu(I) of Jop, Forterre & Pouliquen 2006), "
                          "viscosity capped at nuMax." % P["rheology"])
        S["GRAINS"] = (
            "    transportModel  %s;\n\n"
            "    %sCoeffs\n    {\n"
            "        mu_s        %s;\n"
            "        mu_2        %s;\n"
            "        I0          %s;\n"
            "        d           %s;     // particle diameter (m)\n"
            "        rho_p       %s;     // particle density (kg/m3)\n"
            "%s"
            "        phi         %s;     // solid fraction: rho = phi rho_p\n"
            "    }\n\n"
            "    rho             %s;"
            % (P["rheology"], P["rheology"], fmt(P["mu_s"]), fmt(P["mu_2"]),
               fmt(P["I0"]), fmt(P["d"]), fmt(P["rho_p"]),
               ("        nuMax       %s;     // viscosity cap (m2/s)\n"
                % fmt(P["nuMax"])) if P["nuMax"] is not None else
               "        // nuMax: the model's default\n",
               fmt(P["phi"]), fmt(P["rho"])))
    S["APPLICATION"] = P["solver"]
    libs = []
    if P["solver"] != "interFoam":
        libs.append('"libgranularRheology.so"')
        if kind == "navierSlip" or friction is not None:
            libs.append('"libgranularBoundaryConditions.so"')
    elif kind == "navierSlip" or friction is not None:
        libs.append('"libgranularBoundaryConditions.so"')
    S["LIBS"] = "libs            (%s);" % " ".join(libs) if libs else ""
    return S


def _control(P):
    """The time control of system/controlDict and the drumObservables
    function object."""
    S = {}
    kind, val = P["slip"]
    friction = P.get("friction")
    S["ENDTIME"] = fmt(P["endTime"])
    S["ENDTIMEDESC"] = P["endDesc"]
    S["WRITEINTERVAL"] = fmt(P["writeInterval"])
    S["MAXCO"] = fmt(P["maxCo"])
    S["MAXALPHACO"] = fmt(P["maxAlphaCo"])
    S["MAXDELTAT"] = fmt(P["maxDeltaT"])
    S["AVERAGEWINDOW"] = fmt(P["averageWindow"])
    S["OBSERVEINTERVAL"] = str(P["observeInterval"])
    obsp = ["D %s;" % fmt(P["D"]), "W %s;" % fmt(P["W"]),
            "dp %s;" % fmt(P["d"])]
    if kind == "partialSlip" and (friction is None
                                  or friction[1] == "endWall"):
        obsp.append("beta %s;" % fmt(val))
    if P["mesh"] in ("poly", "snappy") and P["layout"] != "2d":
        # cell centres of the 3D dual and of the snapped cells are not in
        # planes z = const: average over nz equal bins of z instead
        obsp.append("nLayers %d;" % P["nz"])
    S["OBSERVEPARAMETERS"] = "  ".join(obsp)
    return S


def _numerics(P):
    """The numerical settings of system/fvSolution and fvSchemes (the
    preset's, the options'), the pressure reference point and the
    decomposition."""
    S = {}
    lay = P["layout"]
    S["PRESET"] = P["preset"]
    S["OUTERTOLERANCE"] = fmt(P["outerTolerance"])
    S["NCORRECTORS"] = str(P["nCorrectors"])
    S["NALPHACORR"] = str(P["nAlphaCorr"])
    S["NALPHASUBCYCLES"] = str(P["nAlphaSubCycles"])
    S["MULESCORR"] = P["mulesCorr"]
    S["NLIMITERITER"] = str(P["nLimiterIter"])
    S["PRELTOL"] = fmt(P["pRelTol"])
    S["NONORTH"] = P["nonOrth"]
    S["BUOYANCYSNGRAD"] = P["buoyancySnGrad"]
    S["VISCOUSLAPLACIAN"] = P["viscousLaplacian"]
    S["MOMENTUMPREDICTOR"] = P["momentumPredictor"]
    S["CONSISTENT"] = P["consistent"]
    S["PRESSUREREFERENCE"] = P["pressureReference"]
    S["HYDROSTATICREFERENCE"] = P["hydrostaticReference"]
    S["BUOYANCYPOTENTIAL"] = P["buoyancyPotential"]
    S["NOUTER"] = str(P["nOuter"])
    # PIMPLE viscosityTolerance (viscosityPimpleControl), only when given
    S["VISCOSITYTOLERANCE"] = (
        "" if P.get("viscosityTolerance") is None else
        "\n\n    // The outer loops end once the grains' viscosity changes by"
        "\n    // less than this from one loop to the next (alpha-weighted mean"
        "\n    // relative change), at most nOuterCorrectors loops"
        "\n    viscosityTolerance  %s;" % fmt(P["viscosityTolerance"]))
    # pressure reference on the axis: a point just off it (1e-4 D) and off
    # the z face planes, so that exactly one cell holds it (also in parallel)
    if lay == "full":
        zref = 0.25 * P["W"] / P["nz"]
    else:
        zref = 0.25 * P["W"] / (1 if lay == "2d" else P["nz"])
    S["ZREF"] = fmt(zref)
    S["XREF"] = fmt(1e-4 * P["D"])
    S["NPROCS"] = str(P["nProcs"])
    if P["pSolver"] == "GAMG":
        S["PSOLVER"] = ("        solver          GAMG;\n"
                        "        smoother        %s;\n"
                        "        nCellsInCoarsestLevel %d;\n"
                        "        tolerance       %s;"
                        % (P["gamgSmoother"], P["gamgCoarsest"],
                           fmt(P["pTolerance"] or P_TOLERANCE["GAMG"])))
    else:
        S["PSOLVER"] = ("        solver          PCG;\n"
                        "        preconditioner  DIC;\n"
                        "        tolerance       %s;"
                        % fmt(P["pTolerance"] or P_TOLERANCE["PCG"]))
    return S


def _allrun(P):
    """The Allrun's meshing steps after blockMesh, its description of the
    case and how it runs the solver."""
    S = {}
    lay = P["layout"]
    S["POLYSTEPS"] = "\n".join("runApplication " + " ".join(cmd)
                               for cmd in mesh_steps(P))
    mesh_desc = {
        "block": "blockMesh O-grid (hexahedra)",
        "poly": "polyDualMesh of the blockMesh O-grid (polyhedra)",
        "snappy": "snappyHexMesh of constant/triSurface/drum.stl in a "
                  "blockMesh box",
        "cartesian": "Cartesian cells inside the cylinder (staircase wall)"}
    desc = ["# %s drum, %d cells across D, %s"
            % ({"2d": "2D", "half": "Half-width (symmetry plane z = 0)",
                "full": "Full-width"}[lay], P["nAcross"],
               "solver in parallel\n# (decomposePar, metis, %d subdomains, "
               "mpirun, reconstructPar)" % P["nProcs"]
               if P["parallel"] else "serial solver"),
            "# Mesh: %s" % mesh_desc[P["mesh"]]]
    if P["mesh"] == "snappy":
        desc.append("# (%d lifters; add them with makeDrumCase --mesh snappy "
                    "--lifters N\n# [--lifter-height H --lifter-width W], or "
                    "replace drum.stl: solids wall,\n# endWall, centrePlane)"
                    % P["lifters"])
    if P.get("command"):
        desc.append("# Generated by: %s" % P["command"])
    S["CASEDESC"] = "\n".join(desc)
    # bin/foamRun: the application of system/controlDict, log.<application>
    if P["parallel"]:
        S["PARALLEL"] = "foamRun -parallel"
    else:
        S["PARALLEL"] = "foamRun"
    return S


def fill_template(text, S, path):
    """The template text (of the file path) with every @KEY@ replaced by
    S[KEY]; KeyError naming the file and key without a value."""
    def rep(m):
        key = m.group(1)
        if key not in S:
            raise KeyError("%s: no value for @%s@" % (path, key))
        return S[key]
    return re.sub(r"@([A-Z]+)@", rep, text)


"""The numerical presets of makeDrumCase (--preset): the option defaults
each one gives.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

"standard": the defaults, chosen by the accuracy-cost benchmark
bench/drumFrontier (its README has the numbers), are STANDARD_PRESET here,
their one place. "thesis": doc/theory.md section 4, read from the solver's
preset dictionaries (applications/solvers/rotatingGranularInterFoam/
presets/*.thesis), the one source of the thesis' numerics, so that a case
made here and a case that copies the presets run the same scheme: every
entry of theirs that an option sets is read from them (THESIS_ENTRIES);
the others (cAlpha, the pcorr and U solvers, deltaT, ...) are the same in
both presets and written by the template etc/templates/rotatingDrum. The
test drumCase.thesisPreset checks that a case made with --preset thesis
carries every entry of the preset files but the case's own (its reference
point, run and output control).
"""
import os
import sys

import foamCase

PROJECT = os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.realpath(__file__))))

# The air's kinematic viscosity of the thesis (rho_air = 1 kg/m3)
AIR_NU = 1.48e-5

STANDARD_PRESET = dict(max_co=0.25, max_delta_t=4e-3, n_outer=1,
                       outer_tolerance=1e-8, n_correctors=3, n_alpha_corr=1,
                       n_alpha_subcycles=1, n_limiter_iter=25,
                       mules_corr="yes", momentum_predictor="no",
                       consistent="no", non_orthogonal="corrected",
                       p_solver="GAMG", p_tolerance=None, p_rel_tol=0.01,
                       gamg_smoother="DIC",
                       gamg_coarsest=10, pressure_reference="atmosphere",
                       hydrostatic_reference="freeSurface",
                       buoyancy_potential="faceCentre", nu_air=1e-2)

PRESET_DIR = os.path.join(PROJECT, "applications", "solvers",
                          "rotatingGranularInterFoam", "presets")

# The p_rgh tolerance of a preset without p_tolerance, by linear solver
P_TOLERANCE = {"PCG": 1e-10, "GAMG": 1e-8}

# makeDrumCase's option (as argparse's dest): (preset file, entry, type)
THESIS_ENTRIES = {
    "max_co": ("controlDict.thesis", "maxCo", float),
    "max_delta_t": ("controlDict.thesis", "maxDeltaT", float),
    "n_outer": ("fvSolution.thesis", "PIMPLE/nOuterCorrectors", int),
    "outer_tolerance": ("fvSolution.thesis",
                        "PIMPLE/residualControl/p_rgh/tolerance", float),
    "n_correctors": ("fvSolution.thesis", "PIMPLE/nCorrectors", int),
    "momentum_predictor": ("fvSolution.thesis", "PIMPLE/momentumPredictor",
                           str),
    "consistent": ("fvSolution.thesis", "PIMPLE/consistent", str),
    "pressure_reference": ("fvSolution.thesis", "PIMPLE/pressureReference",
                           str),
    "hydrostatic_reference": ("fvSolution.thesis",
                              "PIMPLE/hydrostaticReference", str),
    "buoyancy_potential": ("fvSolution.thesis", "PIMPLE/buoyancyPotential",
                           str),
    "n_alpha_corr": ("fvSolution.thesis", "solvers/alpha.grains/nAlphaCorr",
                     int),
    "n_alpha_subcycles": ("fvSolution.thesis",
                          "solvers/alpha.grains/nAlphaSubCycles", int),
    "n_limiter_iter": ("fvSolution.thesis",
                       "solvers/alpha.grains/nLimiterIter", int),
    "mules_corr": ("fvSolution.thesis", "solvers/alpha.grains/MULESCorr",
                   str),
    "p_solver": ("fvSolution.thesis", "solvers/p_rgh/solver", str),
    "p_rel_tol": ("fvSolution.thesis", "solvers/p_rgh/relTol", float),
    "gamg_smoother": ("fvSolution.thesis", "solvers/p_rgh/smoother", str),
    "p_tolerance": ("fvSolution.thesis", "solvers/p_rgh/tolerance", float),
    "gamg_coarsest": ("fvSolution.thesis",
                      "solvers/p_rgh/nCellsInCoarsestLevel", int),
}


def thesis_preset():
    """The thesis preset, read from the preset dictionaries (exits with a
    message naming the file and entry if one cannot be read)."""
    preset = dict(non_orthogonal="corrected", nu_air=AIR_NU)
    for key, (name, entry, kind) in THESIS_ENTRIES.items():
        try:
            value = foamCase.entry(PRESET_DIR, name, entry)
        except KeyError as err:
            sys.exit("makeDrumCase: the thesis preset: %s" % err)
        if kind is str:
            # OpenFOAM's switches: on/true/yes are all "yes" here
            value = {"on": "yes", "true": "yes", "off": "no",
                     "false": "no"}.get(value, value)
        preset[key] = kind(value)
    return preset


def preset_values(name):
    """The makeDrumCase defaults of the named preset (standard or thesis),
    by option (argparse's dest)."""
    return dict(STANDARD_PRESET) if name == "standard" else thesis_preset()


PRESETS = ("standard", "thesis")

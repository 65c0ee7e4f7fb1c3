"""The variants of the drum's numerical settings that bench/drumFrontier/run
compares (each a group and its makeDrumCase options): the matrix at the
full and the second rate, the --steady variants and the --quick ones,
with the variants whose cost alone is measured and their proxies.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""

# name: (group, makeDrumCase options). Mesh level is --n-across; the
# standard preset at 40 across is the baseline the others vary from.
THESIS = ["--preset", "thesis"]
VARIANTS = {
    # reference: the thesis' numerics (GAMG, limiter 3, residual target
    # 1e-8, maxCo 0.5, maxDeltaT 1e-3) with 5 outer loops, on the finest
    # hexahedral mesh affordable here
    "reference": ("reference", THESIS + ["--n-outer", "5",
                                         "--n-across", "80"]),
    # the thesis' settings as written (50 outer loops towards 1e-8) on its
    # polyhedral mesh: cost measured on a short window, observables of the
    # 5-loop proxy
    "thesis": ("thesis", THESIS + ["--mesh", "poly", "--n-across", "40"]),
    "thesis-outer5": ("thesis", THESIS + ["--n-outer", "5", "--mesh", "poly",
                                          "--n-across", "40"]),
    # mesh level and cell type (standard preset, 3 alpha corrections)
    "block30": ("mesh", ["--n-across", "30"]),
    "block40": ("mesh", ["--n-across", "40"]),
    "block60": ("mesh", ["--n-across", "60"]),
    "block80": ("mesh", ["--n-across", "80"]),
    "poly40": ("mesh", ["--mesh", "poly", "--n-across", "40"]),
    # time step: the cap maxDeltaT, and maxCo / maxAlphaCo once the cap is
    # lifted
    "dt2e-3": ("time step", ["--n-across", "40", "--max-delta-t", "2e-3"]),
    "dt4e-3": ("time step", ["--n-across", "40", "--max-delta-t", "4e-3"]),
    "co1-dt1e-2": ("time step", ["--n-across", "40", "--max-co", "1",
                                 "--max-delta-t", "1e-2"]),
    "co1-alphaCo0.5": ("time step", ["--n-across", "40", "--max-co", "1",
                                     "--max-alpha-co", "0.5",
                                     "--max-delta-t", "1e-2"]),
    # PIMPLE loops
    "outer2": ("loops", ["--n-across", "40", "--n-outer", "2"]),
    "correctors2": ("loops", ["--n-across", "40", "--n-correctors", "2"]),
    "alphaCorr1": ("loops", ["--n-across", "40", "--n-alpha-corr", "1"]),
    "alphaSubCycles2": ("loops", ["--n-across", "40",
                                  "--n-alpha-subcycles", "2"]),
    "limiter3": ("loops", ["--n-across", "40", "--n-limiter-iter", "3"]),
    # viscosity cap eta_max = rho nuMax and the regularised model
    "nuMax10": ("eta_max", ["--n-across", "40", "--nu-max", "10"]),
    "regularised": ("eta_max", ["--n-across", "40",
                                "--rheology", "muIRegularised"]),
    # combinations at the tutorials' mesh level (60 across): the cheaper
    # settings of the groups above that may keep the error within bounds
    "block60-dt2e-3": ("combined", ["--n-across", "60",
                                    "--max-delta-t", "2e-3"]),
    "block60-correctors2": ("combined", ["--n-across", "60",
                                         "--n-correctors", "2"]),
    "block60-alphaCorr1": ("combined", ["--n-across", "60",
                                        "--n-alpha-corr", "1"]),
    # p_rgh linear solver
    "GAMG": ("solver", ["--n-across", "40", "--p-solver", "GAMG"]),
    # pressure-velocity coupling (doc/pressureVelocityCoupling.md): SIMPLEC
    # with the momentum predictor, and 2 outer loops that update the
    # viscosity within the step, under the Courant limit
    "simplec": ("coupling", ["--n-across", "40", "--consistent", "yes",
                             "--momentum-predictor", "yes"]),
    "simplec-dt4e-3": ("coupling", ["--n-across", "40", "--consistent",
                                    "yes", "--momentum-predictor", "yes",
                                    "--max-delta-t", "4e-3"]),
    "simplec-outer2-dt4e-3": ("coupling", ["--n-across", "40",
                                           "--consistent", "yes",
                                           "--momentum-predictor", "yes",
                                           "--n-outer", "2",
                                           "--n-correctors", "1",
                                           "--max-delta-t", "4e-3"]),
}
# The matrix varies from the standard preset as it was when the matrix was
# run (3 alpha corrections per step; this benchmark moved the default to 1),
# so the variants name it: a rerun gives the same runs
BASELINE = ["--n-alpha-corr", "3"]
for _name, (_group, _opts) in VARIANTS.items():
    if "--preset" not in _opts and "--n-alpha-corr" not in _opts:
        VARIANTS[_name] = (_group, BASELINE + _opts)

# cost measured on a short window only; observables from the proxy
COST_ONLY = {"thesis": "thesis-outer5"}
# variants run at the second rate (the reference, the thesis and the
# candidates for the defaults)
SECOND_RATE = ["reference", "block40", "block60", "dt2e-3", "dt4e-3",
               "block60-correctors2", "block60-alphaCorr1"]

SECOND_RATE_REFERENCE = ["--n-across", "60"]
# the rate that runs the whole matrix (the others: SECOND_RATE)
FULL_MATRIX_RPM = 5.0

# --steady: from rest to 1.5 revolutions, the observables of drumObservables'
# summary (the last half revolution, time-step weighted, with batch-means
# standard errors and its steadiness test) against the 80-across reference
# of the standard numerics at maxDeltaT 1e-3 s. Every variant names its step
# controls, so that a change of makeDrumCase's defaults reruns nothing.
STEADY_END_REVOLUTIONS = 1.5
STEADY_WINDOW_REVOLUTIONS = 0.5
STEADY_REFERENCE = "block80"
_STEP = lambda co, dt: ["--max-co", co, "--max-delta-t", dt]
_SIMPLEC = ["--consistent", "yes", "--momentum-predictor", "yes"]
# the p_rgh solver of the rows run before GAMG became the default
_PCG = ["--p-solver", "PCG"]
STEADY_PCG = {
    "block80": ("reference", ["--n-across", "80"] + _STEP("0.5", "1e-3")),
    "block60-dt1e-3": ("mesh", ["--n-across", "60"] + _STEP("0.5", "1e-3")),
    "block40-dt1e-3": ("mesh", ["--n-across", "40"] + _STEP("0.5", "1e-3")),
    "block60-dt2e-3": ("time step", ["--n-across", "60"] +
                       _STEP("0.5", "2e-3")),
    "block60-dt4e-3": ("time step", ["--n-across", "60"] +
                       _STEP("0.5", "4e-3")),
    "block60-co0.25": ("time step", ["--n-across", "60"] +
                       _STEP("0.25", "4e-3")),
    "block60-co0.5": ("time step", ["--n-across", "60"] +
                      _STEP("0.5", "1e-2")),
    "block60-co1": ("time step", ["--n-across", "60"] + _STEP("1", "1e-2")),
    "block40-dt4e-3": ("time step", ["--n-across", "40"] +
                       _STEP("0.5", "4e-3")),
    "block60-dt4e-3-ptol1e-8": ("solver", ["--n-across", "60",
                                           "--p-tolerance", "1e-8"] +
                                _STEP("0.5", "4e-3")),
    "block60-simplec-dt4e-3": ("coupling", ["--n-across", "60"] + _SIMPLEC +
                               _STEP("0.5", "4e-3")),
}
STEADY = dict((name, (group, opts + _PCG))
              for name, (group, opts) in STEADY_PCG.items())
STEADY["block60-co0.25-gamg"] = ("solver", ["--n-across", "60", "--p-solver",
                                            "GAMG"] + _STEP("0.25", "4e-3"))
# Candidates for a new default (#15), GAMG on 60 across. The Courant
# number with one loop: 0.5 holds 5 rpm and turns the 10 rpm centre plane
# intermittent; 0.3-0.4 look for the largest that holds 10 rpm; 0.18 (under
# the default's cap) asks whether the default's step holds faster than that
_GAMG60 = ["--n-across", "60", "--p-solver", "GAMG"]
for _co in ("0.3", "0.35", "0.4", "0.5"):
    STEADY["block60-co%s-gamg" % _co] = ("time step",
                                         _GAMG60 + _STEP(_co, "1e-2"))
STEADY["block60-co0.18-gamg"] = ("time step", _GAMG60 + _STEP("0.18", "4e-3"))
# maxCo 0.5 with more work per step: which part holds the 10 rpm surface?
# Alpha in 2 sub-cycles (the interface's transport); 2 outer loops of 1
# corrector (alpha, the viscosity and the momentum matrix once more, about
# the pressure work of one loop of 3 correctors); one loop of 5 correctors
# (the pressure-velocity coupling further, the viscosity still lagged);
# outer loops until the grains' viscosity has converged
# (viscosityPimpleControl, at most 10 loops)
_CO05 = _GAMG60 + _STEP("0.5", "1e-2")
STEADY["block60-co0.5-sub2"] = ("loops", _CO05 + ["--n-alpha-subcycles", "2"])
STEADY["block60-co0.5-outer2-corr1"] = ("loops", _CO05 + [
    "--n-outer", "2", "--n-correctors", "1"])
STEADY["block60-co0.5-corr5"] = ("loops", _CO05 + ["--n-correctors", "5"])
_VTOL = lambda tol: ["--n-outer", "10", "--viscosity-tolerance", tol]
for _tol in ("0.01", "0.02", "0.03", "0.05"):
    STEADY["block60-co0.5-vtol" + _tol] = ("coupling", _CO05 + _VTOL(_tol))
# the reference's own lag of the viscosity: block80 with the same loops
STEADY["block80-vtol0.01"] = ("reference",
                              STEADY["block80"][1] + _VTOL("0.01"))

QUICK = {
    "reference": ("reference", ["--2d", "--n-across", "30", "--preset",
                                "thesis", "--n-outer", "3"]),
    "thesis": ("thesis", ["--2d", "--n-across", "20", "--preset", "thesis"]),
    "thesis-outer3": ("thesis", ["--2d", "--n-across", "20", "--preset",
                                 "thesis", "--n-outer", "3"]),
    "block20": ("mesh", ["--2d", "--n-across", "20"]),
    "dt2e-3": ("time step", ["--2d", "--n-across", "20",
                             "--max-delta-t", "2e-3"]),
}
QUICK_COST_ONLY = {"thesis": "thesis-outer3"}

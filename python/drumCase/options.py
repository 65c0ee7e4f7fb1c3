"""makeDrumCase's command line: the argparse parser, its options and help.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import argparse

from .presets import PRESETS


def parser():
    """The argparse parser of makeDrumCase."""
    p = argparse.ArgumentParser(
        prog="makeDrumCase",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Write a rotating-drum case for rotatingGranularInterFoam "
        "(or a Newtonian\ncheck case for the packaged interFoam) from the "
        "template\netc/templates/rotatingDrum: mesh it (O-grid blockMesh, its "
        "polyDualMesh, or\na Cartesian staircase), print checkMesh's "
        "non-orthogonality and skewness,\nand write the exact initial fill "
        "into 0/alpha.grains.\n\nDefaults are the "
        "thesis' parameters (D 0.5 m, AR 0.1, d 0.5 mm, rho_p 2450, "
        "phi 0.6,\nmu_s 0.364, mu_2 0.649, I0 0.279, 5 rpm, beta 0.1, "
        "half fill, half width with a\nsymmetry plane at z = 0).",
        epilog="Examples:\n"
        "  makeDrumCase drum                       # the thesis' reference case\n"
        "  makeDrumCase --rpm 10 --AR 0.5 --beta 1 drum10\n"
        "  makeDrumCase --2d --n-across 40 drum2d  # quick 2D test case\n"
        "  makeDrumCase --slip-length 1e-3 --mesh poly drumPoly\n"
        "  makeDrumCase --set-fill drum            # re-write 0/alpha.grains\n")
    p.add_argument("case", help="case directory to write (must not exist "
                   "unless --force)")
    g = p.add_argument_group("drum")
    g.add_argument("--D", type=float, default=0.5, help="drum diameter [m] "
                   "(default 0.5)")
    w = g.add_mutually_exclusive_group()
    w.add_argument("--W", type=float, help="drum width (axial length) [m]")
    w.add_argument("--AR", type=float, help="aspect ratio W/D (default 0.1)")
    g.add_argument("--fill", type=float, default=0.5, help="fill fraction "
                   "of the drum volume, 0 < fill < 1 (default 0.5)")
    gg = p.add_argument_group("grains (mu(I) rheology)")
    gg.add_argument("--d", type=float, default=0.5e-3, help="particle "
                    "diameter [m] (default 0.5e-3)")
    gg.add_argument("--rho-p", type=float, default=2450.0, help="particle "
                    "density [kg/m3] (default 2450)")
    gg.add_argument("--phi", type=float, default=0.6, help="solid fraction, "
                    "0 < phi <= 1; bulk density phi rho_p (default 0.6)")
    gg.add_argument("--mu-s", type=float, default=0.364, help="mu_s "
                    "(default 0.364 = tan 20 deg)")
    gg.add_argument("--mu-2", type=float, default=0.649, help="mu_2 > mu_s "
                    "(default 0.649 = tan 33 deg)")
    gg.add_argument("--I0", type=float, default=0.279, help="I0 > 0 "
                    "(default 0.279)")
    gg.add_argument("--rheology", choices=("muI", "muIRegularised"),
                    default="muI", help="granular viscosity model (default "
                    "muI, the thesis' capped model)")
    gg.add_argument("--nu-max", type=float, help="viscosity cap nuMax "
                    "[m2/s] > 0 (default: muI 100, the thesis'; "
                    "muIRegularised: the model's default, 1e6)")
    gr = p.add_argument_group("rotation (one of)")
    r = gr.add_mutually_exclusive_group()
    r.add_argument("--rpm", type=float, help="rotation rate [rev/min] "
                   "(default 5)")
    r.add_argument("--omega", type=float, help="rotation rate [rad/s]")
    r.add_argument("--Fr", type=float, help="Froude number Omega^2 R / g")
    gs = p.add_argument_group("wall slip (one of)")
    s = gs.add_mutually_exclusive_group()
    s.add_argument("--beta", type=float, help="partialSlip valueFraction, "
                   "0 (full slip) <= beta <= 1 (adherence) (default 0.1)")
    s.add_argument("--slip-length", type=float, help="Navier slip length "
                   "[m] >= 0 (navierSlip, mesh independent)")
    gs.add_argument("--wall-friction", type=float, metavar="MU_W",
                    help="Coulomb wall friction (coulombFriction): the "
                    "walls of --wall-friction-on stick while their shear "
                    "stress is below MU_W p and slide at MU_W p beyond, "
                    "MU_W >= 0; the other walls keep --beta/--slip-length")
    gs.add_argument("--wall-friction-on", choices=("wall", "endWall", "both"),
                    default="both", help="the walls with --wall-friction: "
                    "the cylinder (wall), the end wall (endWall, 3D) or "
                    "both (default both; a 2D drum has the cylinder only)")
    gm = p.add_argument_group("mesh")
    gm.add_argument("--mesh", choices=("block", "poly", "snappy",
                    "cartesian"), default="block",
                    help="block: the blockMesh O-grid (hexahedra); poly: its "
                    "polyDualMesh (polyhedra, as the thesis); snappy: the "
                    "drum as a surface (constant/triSurface/drum.stl, solids "
                    "wall, endWall, centrePlane; optional lifters) meshed by "
                    "snappyHexMesh in a blockMesh box (3D only); cartesian: the "
                    "cells of a Cartesian box inside the cylinder (a "
                    "staircase wall: the only drum mesh on which the packaged "
                    "interFoam keeps a drum at rest, see "
                    "tests/drumCase/quiescentStability.md; wall slip is not "
                    "represented faithfully on it) (default block)")
    gm.add_argument("--poly-angle", type=float, default=80.0, help="feature "
                    "angle of polyDualMesh [deg] (default 80)")
    gm.add_argument("--lifters", type=int, default=0, help="--mesh snappy: "
                    "number of lifters, rectangular bars along the axis on "
                    "the wall, equally spaced, the first at the bottom "
                    "(default 0)")
    gm.add_argument("--lifter-height", type=float, help="--mesh snappy: "
                    "how far a lifter reaches in from the wall [m], "
                    "0 < h < R/2 (default D/20)")
    gm.add_argument("--lifter-width", type=float, help="--mesh snappy: "
                    "lifter width [m], 0 < w < R/2 (default D/20)")
    gm.add_argument("--snappy-level", type=int, help="--mesh snappy: "
                    "refinement level at the cylindrical wall and lifters, "
                    "0 .. 3 (default 0, 1 with lifters)")
    gm.add_argument("--n-across", type=int, default=40, help="cells across "
                    "the diameter (default 40)")
    gm.add_argument("--nz", type=int, help="cells along z (3D; default: "
                    "the in-plane cell size at the middle, at least 4)")
    gm.add_argument("--end-wall-grading", type=float, default=3.0,
                    help="3D: size of the middle cell / size of the end-wall "
                    "cell, >= 1 refines at the end wall (default 3)")
    gm.add_argument("--centre-grading", type=float, default=3.0,
                    help="3D half width: size of the middle cell / size of "
                    "the centre-plane cell (default 3)")
    gm.add_argument("--inner-ratio", type=float, default=0.5,
                    help="O-grid: radius of the inner block's corners / R, "
                    "0.1 .. 0.9 (default 0.5)")
    gm.add_argument("--inner-curvature", type=float, default=0.0,
                    help="O-grid: 0 straight inner block edges, 1 arcs "
                    "through the corners' circle, 0 .. 0.9 (default 0)")
    gm.add_argument("--radial-grading", type=float, default=1.0,
                    help="O-grid: cell size at the inner block / size at the "
                    "wall (default 1)")
    lay = gm.add_mutually_exclusive_group()
    lay.add_argument("--2d", dest="two_d", action="store_true",
                     help="2D: one cell in z, empty front and back (quick "
                     "tests; the slice is W/2 thick)")
    lay.add_argument("--full-width", action="store_true", help="mesh the "
                     "full width (end walls at z = -W/2 and W/2) instead of "
                     "the half with a symmetry plane at z = 0")
    gn = p.add_argument_group("run")
    gn.add_argument("--solver", choices=("rotatingGranularInterFoam",
                    "interFoam"), default="rotatingGranularInterFoam",
                    help="interFoam writes a Newtonian check case for the "
                    "packaged solver (no rotation: --rpm 0)")
    gn.add_argument("--nu-grains", type=float, default=1e-3,
                    help="--solver interFoam: kinematic viscosity of the "
                    "grains phase [m2/s] (default 1e-3)")
    gn.add_argument("--nu-air", type=float,
                    help="kinematic viscosity of the air [m2/s], a scene "
                    "setting: the air only stands in for the void "
                    "(rho_air/rho_grains = 7e-4). Standard preset 1e-2 "
                    "(damps the spurious air currents, the grains' "
                    "observables unchanged within their scatter), thesis "
                    "and --solver interFoam 1.48e-5 (doc/pressureReference.md)")
    gn.add_argument("--end-time", type=float, help="end time [s] (default: "
                    "one revolution; 1 s without rotation)")
    gn.add_argument("--write-interval", type=float, help="write interval "
                    "[s] (default end time / 20)")
    gn.add_argument("--average-window", type=float, default=0.5,
                    help="drumObservables: averaging window of the summary, "
                    "the last N revolutions, 0 < N <= 1000 (default 0.5, "
                    "the thesis' last half revolution)")
    gn.add_argument("--observe-interval", type=int, default=10,
                    help="drumObservables: evaluate every N time steps, "
                    "N >= 1 (default 10)")
    gn.add_argument("--preset", choices=sorted(PRESETS), default="standard",
                    help="numerical settings: standard (the tuned defaults, "
                    "bench/drumFrontier) or thesis (outer loops until the "
                    "residuals are below 1e-8, p_rgh by GAMG, 3 limiter "
                    "iterations); the options below override single "
                    "settings (default standard)")
    gn.add_argument("--max-co", type=float, help="maximum Courant number "
                    "(standard 0.25; thesis 0.5). Above 0.3 under a cap "
                    "above 1e-3 s, faster than the 0.5 m drum's 5 rpm "
                    "(Froude number) and without --viscosity-tolerance <= "
                    "0.01, it warns: at 10 rpm the centre plane's surface "
                    "turns intermittent from 0.35 on")
    gn.add_argument("--max-alpha-co", type=float, help="maximum interface "
                    "Courant number (default: --max-co)")
    gn.add_argument("--max-delta-t", type=float, help="maximum time step [s] "
                    "(standard 4e-3, so that --max-co sets the step of the "
                    "rolling bed, and 1e-3 at rest, Omega = 0; thesis 1e-3). "
                    "The first avalanche from rest is first order in the "
                    "step: for it use --n-outer 40 --viscosity-tolerance "
                    "1e-3, or 5e-4 (doc/pressureVelocityCoupling.md)")
    gn.add_argument("--n-outer", type=int, help="PIMPLE outer correctors; "
                    "with more than 1 the loop stops once the initial "
                    "residuals are below --outer-tolerance, or with "
                    "--viscosity-tolerance once the grains' viscosity has "
                    "converged: then the cap (standard 1, thesis 50)")
    gn.add_argument("--outer-tolerance", type=float, help="PIMPLE "
                    "residualControl: initial residual that ends the outer "
                    "loop (default 1e-8, the thesis')")
    gn.add_argument("--viscosity-tolerance", type=float, help="PIMPLE "
                    "viscosityTolerance, 0 < tol < 1: the outer loops of a "
                    "step, at most --n-outer (>= 2), end once the grains' "
                    "viscosity changes by less than tol from one loop to the "
                    "next (alpha-weighted mean relative change); off by "
                    "default (doc/pressureVelocityCoupling.md)")
    gn.add_argument("--n-correctors", type=int, help="PIMPLE pressure "
                    "correctors per outer loop (default 3, the thesis')")
    gn.add_argument("--n-alpha-corr", type=int, help="alpha (MULES) "
                    "solutions per time step (standard 1, thesis 1)")
    gn.add_argument("--n-alpha-subcycles", type=int, help="alpha "
                    "sub-cycles per time step (standard 1, thesis 3)")
    gn.add_argument("--mules-corr", choices=("yes", "no"),
                    help="MULESCorr: semi-implicit MULES, an implicit "
                    "upwind predictor and a limited correction (standard "
                    "yes), or explicit MULES (thesis)")
    gn.add_argument("--n-limiter-iter", type=int, help="MULES limiter "
                    "iterations (standard 25, thesis 3)")
    gn.add_argument("--pressure-reference",
                    choices=("atmosphere", "referenceCell"),
                    help="PIMPLE pressureReference: p = 0 in the air "
                    "(standard) or at pRefPoint on the axis (thesis; wrong "
                    "above half fill, doc/pressureReference.md)")
    gn.add_argument("--hydrostatic-reference",
                    choices=("freeSurface", "origin"),
                    help="PIMPLE hydrostaticReference: gh = 0 on the free "
                    "surface (standard) or on the axis (thesis)")
    gn.add_argument("--buoyancy-potential",
                    choices=("freeSurface", "faceCentre", "cutLevel"),
                    help="PIMPLE buoyancyPotential: gh of the buoyancy flux "
                    "at the face centres (interFoam; both presets), at "
                    "the free surface (under test), or the level that cuts "
                    "each interface cell (a drum at rest; written by "
                    "default at --rpm 0: a laboratory-frame run that moves "
                    "the wall needs faceCentre and --viscous-laplacian "
                    "corrected; doc/pressureReference.md)")
    gn.add_argument("--momentum-predictor", choices=("yes", "no"),
                    help="PIMPLE momentumPredictor (standard no, thesis yes)")
    gn.add_argument("--consistent", choices=("yes", "no"),
                    help="PIMPLE consistent: SIMPLEC pressure-velocity "
                    "coupling, the pressure acting through 1/(A - H1) "
                    "rather than 1/A (default no)")
    gn.add_argument("--non-orthogonal", choices=("corrected", "uncorrected"),
                    help="laplacian and snGrad schemes' non-orthogonal "
                    "treatment (default corrected)")
    gn.add_argument("--buoyancy-sngrad", choices=("corrected", "uncorrected"),
                    help="snGrad(rho) of the buoyancy flux (default: "
                    "uncorrected without rotation, where it keeps a drum "
                    "whose flat surface lies on cell faces exactly at rest; "
                    "corrected when rotating, where the tilted surface "
                    "crosses cells and the corrected gradient halves the "
                    "spurious air velocities)")
    gn.add_argument("--viscous-laplacian",
                    choices=("corrected", "uncorrected"),
                    help="non-orthogonal treatment of the viscous term "
                    "laplacian((rho*nuEff),U) (default: uncorrected without "
                    "rotation, where the explicit correction of the bed's "
                    "viscosity at its cap grows a mode next to the air; "
                    "otherwise as --non-orthogonal: rotating, the "
                    "correction is needed for accuracy)")
    gn.add_argument("--p-solver", choices=("PCG", "GAMG"),
                    help="p_rgh linear solver: GAMG (both presets; "
                    "8-14 %% less CPU than PCG on the tutorials' drum, "
                    "rotating, with the same observables, and the same "
                    "balance at rest), or PCG + DIC")
    gn.add_argument("--p-tolerance", type=float, help="p_rgh tolerance "
                    "(default 1e-10 with PCG, 1e-8 with GAMG)")
    gn.add_argument("--p-rel-tol", type=float, help="p_rgh relTol of the "
                    "correctors before the final one, 0 <= r < 1 (default "
                    "0.01)")
    gn.add_argument("--gamg-smoother", choices=("DIC", "GaussSeidel",
                    "DICGaussSeidel"), help="--p-solver GAMG: smoother "
                    "(default DIC)")
    gn.add_argument("--gamg-coarsest", type=int, help="--p-solver GAMG: "
                    "nCellsInCoarsestLevel >= 1 (default 10)")
    gn.add_argument("--n-procs", type=int, default=2, help="subdomains in "
                    "system/decomposeParDict (metis) (default 2)")
    gn.add_argument("--parallel", action="store_true", help="Allrun runs "
                    "the solver in parallel (decomposePar, mpirun)")
    gn.add_argument("--no-mesh", action="store_true", help="only write the "
                    "files; Allrun meshes")
    gn.add_argument("--force", action="store_true", help="overwrite an "
                    "existing case directory")
    gn.add_argument("--set-fill", action="store_true", help="only re-write "
                    "0/alpha.grains of the existing CASE from its mesh and "
                    "system/drumParameters (and write CASE/<name>.foam if "
                    "it is missing)")
    return p

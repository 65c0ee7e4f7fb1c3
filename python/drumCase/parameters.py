"""makeDrumCase's case parameters: the options validated (an InputError
names the option and its allowed range) and the physical and numerical
parameters derived from them.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import math

from .messages import InputError, warn
from .presets import AIR_NU, preset_values

# The largest step cap of a drum at rest: no Courant number limits the step
# there, and the balance at rest is verified up to 1e-3 s (tests/drumCase/
# restCutCells; a polyhedral half drum at fill 0.7 moved at 1.3 cm/s
# within 1 s at 4e-3 s)
REST_MAX_DELTA_T = 1e-3

G = 9.81

# A step above maxCo 0.3 and above a 1e-3 s cap is verified only up to the
# Froude number of the thesis drum at 5 rpm (D 0.5 m), unless the grains'
# viscosity converges within it (viscosity tolerance <= 0.01): on its
# 60-across half drum at 10 rpm the centre plane's surface turned
# intermittent from maxCo 0.35 on with one loop (theta 1.9-7 deg low), and
# at maxCo 0.5 with 2 fixed outer loops, 5 correctors, 2 alpha sub-cycles
# or tolerances 0.02-0.05 too; at 7.5 rpm maxCo 0.5 put theta 1.2-2.5 deg
# below the default's. Under a 1e-3 s cap 10 rpm held (block60-dt1e-3), and
# at 5 rpm maxCo 0.5 holds (bench/drumFrontier/README.md, "The Courant
# number between 0.25 and 0.5")
LARGE_STEP_MAX_CO = 0.3
LARGE_STEP_MAX_FR = (5 * 2 * math.pi / 60) ** 2 * 0.25 / G
LARGE_STEP_SAFE_DELTA_T = 1e-3
LARGE_STEP_VISCOSITY_TOLERANCE = 0.01

# Rolling-regime bounds on the Froude number Fr = Omega^2 R / g used for the
# warning: the thesis' range is 7e-5 .. 1.1e-1 (rolling); below 1e-5 the flow
# is expected to slump (avalanches), above 0.1 to cascade/cataract.
FR_MIN = 1e-5
FR_MAX = 0.1

# Minimum resolution: cells across the diameter, and cells across the
# granular bed depth and across the air gap on the vertical through the axis
MIN_CELLS_ACROSS = 10
MIN_CELLS_BED = 3


def check(cond, option, rng, value):
    """InputError "option = value is out of range: allowed rng" unless
    cond."""
    if not cond:
        raise InputError("%s = %s is out of range: allowed %s"
                         % (option, value, rng))


def segment_fill_height(fill):
    """y_fill / R of a flat surface holding `fill` of a circle's area."""
    lo, hi = -1.0, 1.0
    for _ in range(100):
        h = 0.5 * (lo + hi)
        th = math.acos(-h)   # half-angle of the segment below y = h R
        frac = (th - math.sin(th) * math.cos(th)) / math.pi
        if frac < fill:
            lo = h
        else:
            hi = h
    return 0.5 * (lo + hi)


def resolve(a):
    """Validate the options a (options.parser's) and derive the case
    parameters (a dict); InputError at the first bad option. The options of
    the numerical settings that are not given get the preset's values (in
    a)."""
    P = _drum(a)
    P.update(_rotation(a, P["R"]))
    P.update(_walls(a))
    P.update(_numerics(a, P["omega"], P["Fr"]))
    P.update(_mesh(a, P["R"], P["W"]))
    P.update(_run(a, P["omega"]))
    return P


def _drum(a):
    """The drum's size and fill, the grains."""
    check(a.D > 0, "--D", "> 0 m", a.D)
    if a.W is not None:
        check(a.W > 0, "--W", "> 0 m", a.W)
        W = a.W
    else:
        AR = 0.1 if a.AR is None else a.AR
        check(AR > 0, "--AR", "> 0", AR)
        W = AR * a.D
    R = 0.5 * a.D
    check(0 < a.fill < 1, "--fill", "0 < fill < 1", a.fill)
    check(a.d > 0, "--d", "> 0 m", a.d)
    check(a.d < a.D, "--d", "< D", a.d)
    check(a.rho_p > 0, "--rho-p", "> 0 kg/m3", a.rho_p)
    check(0 < a.phi <= 1, "--phi", "0 < phi <= 1", a.phi)
    check(a.mu_s >= 0, "--mu-s", ">= 0", a.mu_s)
    check(a.mu_2 > a.mu_s, "--mu-2", "> mu_s = %g" % a.mu_s, a.mu_2)
    check(a.I0 > 0, "--I0", "> 0", a.I0)
    if a.nu_max is not None:
        check(a.nu_max > 0, "--nu-max", "> 0 m2/s", a.nu_max)
    nu_max = a.nu_max
    if nu_max is None and a.rheology == "muI":
        nu_max = 100.0
    check(a.nu_grains > 0, "--nu-grains", "> 0 m2/s", a.nu_grains)
    return dict(D=a.D, R=R, W=W, AR=W / a.D, fill=a.fill, d=a.d,
                rho_p=a.rho_p, phi=a.phi, rho=a.phi * a.rho_p, mu_s=a.mu_s,
                mu_2=a.mu_2, I0=a.I0, nuMax=nu_max, rheology=a.rheology,
                nuGrains=a.nu_grains, solver=a.solver)


def _rotation(a, R):
    """The rotation rate (one of --rpm, --omega, --Fr); a warning outside
    the rolling regime."""
    if a.omega is not None:
        check(a.omega >= 0, "--omega", ">= 0 rad/s", a.omega)
        omega = a.omega
    elif a.Fr is not None:
        check(a.Fr >= 0, "--Fr", ">= 0", a.Fr)
        omega = math.sqrt(a.Fr * G / R)
    else:
        rpm = 5.0 if a.rpm is None else a.rpm
        check(rpm >= 0, "--rpm", ">= 0 rev/min", rpm)
        if a.solver == "interFoam" and a.rpm is None:
            rpm = 0.0
        omega = rpm * 2 * math.pi / 60.0
    rpm = omega * 60.0 / (2 * math.pi)
    Fr = omega ** 2 * R / G
    if a.solver == "interFoam" and omega != 0:
        raise InputError("--solver interFoam has no rotating frame: the "
                         "rotation rate must be 0 (give --rpm 0)")
    if omega > 0 and not (FR_MIN <= Fr <= FR_MAX):
        warn("Fr = Omega^2 R/g = %.3g is outside the rolling regime "
             "%g <= Fr <= %g (slumping below, cascading/cataracting above; "
             "the model has neither)" % (Fr, FR_MIN, FR_MAX))
    return dict(omega=omega, rpm=rpm, Fr=Fr)


def _walls(a):
    """The wall slip (--beta or --slip-length) and Coulomb friction."""
    if a.slip_length is not None:
        check(a.slip_length >= 0, "--slip-length", ">= 0 m", a.slip_length)
        slip = ("navierSlip", a.slip_length)
    else:
        beta = 0.1 if a.beta is None else a.beta
        check(0 <= beta <= 1, "--beta", "0 <= beta <= 1", beta)
        slip = ("partialSlip", beta)

    friction = None
    if a.wall_friction is not None:
        check(a.wall_friction >= 0 and math.isfinite(a.wall_friction),
              "--wall-friction", "MU_W >= 0", a.wall_friction)
        if a.two_d and a.wall_friction_on == "endWall":
            raise InputError("--wall-friction-on endWall: a 2D drum (--2d) "
                             "has no end wall; give wall or both")
        on = a.wall_friction_on
        if a.two_d:
            on = "wall"
        friction = (a.wall_friction, on)
    return dict(slip=slip, friction=friction)


def _numerics(a, omega, Fr):
    """The O-grid's and polyDualMesh's shape options, then the numerical
    settings: the preset's where no option is given (set in a), checked;
    the step cap at rest; a warning for a step above maxCo 0.3 faster than
    the thesis drum's 5 rpm whose viscosity is not converged."""
    check(a.n_across >= MIN_CELLS_ACROSS, "--n-across",
          ">= %d cells across the diameter" % MIN_CELLS_ACROSS, a.n_across)
    check(0.1 <= a.inner_ratio <= 0.9, "--inner-ratio", "0.1 .. 0.9",
          a.inner_ratio)
    check(0 <= a.inner_curvature <= 0.9, "--inner-curvature", "0 .. 0.9",
          a.inner_curvature)
    check(a.radial_grading > 0, "--radial-grading", "> 0", a.radial_grading)
    check(a.end_wall_grading > 0, "--end-wall-grading", "> 0",
          a.end_wall_grading)
    check(a.centre_grading > 0, "--centre-grading", "> 0", a.centre_grading)
    check(0 < a.poly_angle < 180, "--poly-angle", "0 < angle < 180 deg",
          a.poly_angle)
    preset = preset_values(a.preset)
    if (a.p_solver or preset["p_solver"]) != "GAMG":
        for opt, val in (("--gamg-smoother", a.gamg_smoother),
                         ("--gamg-coarsest", a.gamg_coarsest)):
            if val is not None:
                raise InputError("%s is an option of --p-solver GAMG" % opt)
    if a.nu_air is None and a.solver == "interFoam":
        a.nu_air = AIR_NU
    buoyancy_potential_given = a.buoyancy_potential is not None
    max_delta_t_given = a.max_delta_t is not None
    for key, val in preset.items():
        if getattr(a, key) is None:
            setattr(a, key, val)
    if a.max_alpha_co is None:
        a.max_alpha_co = a.max_co
    check(a.max_co > 0, "--max-co", "> 0", a.max_co)
    check(0 < a.nu_air <= 1, "--nu-air", "0 < nu <= 1 m2/s", a.nu_air)
    check(a.max_alpha_co > 0, "--max-alpha-co", "> 0", a.max_alpha_co)
    check(a.max_delta_t > 0, "--max-delta-t", "> 0 s", a.max_delta_t)
    if omega == 0 and a.max_delta_t > REST_MAX_DELTA_T:
        if max_delta_t_given:
            warn("--max-delta-t %g at rest (Omega = 0): the balance of a "
                 "drum at rest is verified up to %g s only (a polyhedral "
                 "half drum at fill 0.7 moved at 1.3 cm/s with 4e-3 s)"
                 % (a.max_delta_t, REST_MAX_DELTA_T))
        else:
            a.max_delta_t = REST_MAX_DELTA_T
    check(a.n_outer >= 1, "--n-outer", ">= 1", a.n_outer)
    check(0 < a.outer_tolerance < 1, "--outer-tolerance", "0 < tol < 1",
          a.outer_tolerance)
    if a.viscosity_tolerance is not None:
        check(0 < a.viscosity_tolerance < 1, "--viscosity-tolerance",
              "0 < tol < 1", a.viscosity_tolerance)
        if a.n_outer < 2:
            raise InputError(
                "--viscosity-tolerance needs --n-outer >= 2, the most outer "
                "loops per step (the %s preset has %d)"
                % (a.preset, a.n_outer))
    viscosity_converged = (
        a.viscosity_tolerance is not None
        and a.viscosity_tolerance <= LARGE_STEP_VISCOSITY_TOLERANCE)
    if (a.max_co > LARGE_STEP_MAX_CO and Fr > LARGE_STEP_MAX_FR
            and a.max_delta_t > LARGE_STEP_SAFE_DELTA_T
            and not viscosity_converged):
        warn("--max-co %g under --max-delta-t %g at Fr = %.3g: a step whose "
             "viscosity is not converged is verified only up to maxCo %g "
             "above Fr = %.3g (the 0.5 m drum at 5 rpm); at 10 rpm the "
             "centre plane's surface turned intermittent from maxCo 0.35 on "
             "(bench/drumFrontier). Keep --max-co <= %g or --max-delta-t <= "
             "%g, or converge the viscosity within the step (--n-outer 10 "
             "--viscosity-tolerance %g)"
             % (a.max_co, a.max_delta_t, Fr, LARGE_STEP_MAX_CO,
                LARGE_STEP_MAX_FR, LARGE_STEP_MAX_CO,
                LARGE_STEP_SAFE_DELTA_T, LARGE_STEP_VISCOSITY_TOLERANCE))
    check(a.n_correctors >= 1, "--n-correctors", ">= 1", a.n_correctors)
    check(a.n_alpha_corr >= 1, "--n-alpha-corr", ">= 1", a.n_alpha_corr)
    check(a.n_alpha_subcycles >= 1, "--n-alpha-subcycles", ">= 1",
          a.n_alpha_subcycles)
    check(a.n_limiter_iter >= 1, "--n-limiter-iter", ">= 1",
          a.n_limiter_iter)
    check(0 <= a.p_rel_tol < 1, "--p-rel-tol", "0 <= relTol < 1",
          a.p_rel_tol)
    if a.p_tolerance is not None:
        check(0 < a.p_tolerance < 1, "--p-tolerance", "0 < tolerance < 1",
              a.p_tolerance)
    check(a.gamg_coarsest >= 1, "--gamg-coarsest", ">= 1", a.gamg_coarsest)
    check(a.n_procs >= 1, "--n-procs", ">= 1", a.n_procs)
    return dict(
        maxCo=a.max_co, maxAlphaCo=a.max_alpha_co, maxDeltaT=a.max_delta_t,
        nOuter=a.n_outer, outerTolerance=a.outer_tolerance,
        viscosityTolerance=a.viscosity_tolerance,
        nCorrectors=a.n_correctors, nAlphaCorr=a.n_alpha_corr,
        nAlphaSubCycles=a.n_alpha_subcycles, mulesCorr=a.mules_corr,
        nLimiterIter=a.n_limiter_iter, pRelTol=a.p_rel_tol,
        pTolerance=a.p_tolerance,
        gamgSmoother=a.gamg_smoother, gamgCoarsest=a.gamg_coarsest,
        preset=a.preset,
        momentumPredictor=a.momentum_predictor,
        consistent=a.consistent,
        pressureReference=a.pressure_reference,
        hydrostaticReference=a.hydrostatic_reference,
        # At rest (rotatingGranularInterFoam, gh from the free
        # surface) the level-cut buoyancy balances a surface that cuts
        # cells (doc/pressureReference.md)
        buoyancyPotential=(
            a.buoyancy_potential if buoyancy_potential_given
            or omega != 0 or a.solver != "rotatingGranularInterFoam"
            or a.hydrostatic_reference != "freeSurface"
            else "cutLevel"),
        viscousLaplacian=(
            a.viscous_laplacian or ("uncorrected" if omega == 0
                                    and a.solver
                                    == "rotatingGranularInterFoam"
                                    else a.non_orthogonal)),
        buoyancySnGrad=(a.buoyancy_sngrad or ("uncorrected" if omega == 0
                        else "corrected")),
        nonOrth=a.non_orthogonal, pSolver=a.p_solver, nProcs=a.n_procs,
        nuAir=a.nu_air)


def _mesh(a, R, W):
    """The mesh: resolution of the fill, layout, the snappyHexMesh
    options, cells along z."""
    # The fill must be resolved: cells across the bed and the air gap on the
    # vertical through the axis (the O-grid is near-uniform there)
    h = segment_fill_height(a.fill)
    dx = a.D / a.n_across
    bed, gap = (1 + h) * R / dx, (1 - h) * R / dx
    if min(bed, gap) < MIN_CELLS_BED:
        raise InputError(
            "--n-across = %d is too coarse to hold --fill = %g: %.1f cells "
            "across the bed and %.1f across the air gap, allowed >= %d each"
            % (a.n_across, a.fill, bed, gap, MIN_CELLS_BED))

    layout = "2d" if a.two_d else ("full" if a.full_width else "half")
    check(a.lifters >= 0, "--lifters", ">= 0", a.lifters)
    if a.mesh != "snappy":
        for opt, val in (("--lifters", a.lifters or None),
                         ("--lifter-height", a.lifter_height),
                         ("--lifter-width", a.lifter_width),
                         ("--snappy-level", a.snappy_level)):
            if val is not None:
                raise InputError("%s is an option of --mesh snappy (given "
                                 "--mesh %s)" % (opt, a.mesh))
    lifter_h = 0.05 * a.D if a.lifter_height is None else a.lifter_height
    lifter_w = 0.05 * a.D if a.lifter_width is None else a.lifter_width
    snappy_level = (1 if a.lifters else 0) if a.snappy_level is None \
        else a.snappy_level
    if a.mesh == "snappy":
        if layout == "2d":
            raise InputError("--mesh snappy is 3D only: allowed with the "
                             "half (default) or --full-width layout, not --2d")
        check(0 < lifter_h < 0.5 * R, "--lifter-height", "0 < h < R/2 = %g m"
              % (0.5 * R), lifter_h)
        check(0 < lifter_w < 0.5 * R, "--lifter-width", "0 < w < R/2 = %g m"
              % (0.5 * R), lifter_w)
        if a.lifters:
            pitch = 2 * math.pi * R / a.lifters
            check(lifter_w < 0.4 * pitch, "--lifter-width", "< 0.4 x the "
                  "spacing of %d lifters on the wall = %g m"
                  % (a.lifters, 0.4 * pitch), lifter_w)
        check(0 <= snappy_level <= 3, "--snappy-level", "0 .. 3",
              snappy_level)
    if layout == "2d":
        nz = 1
    elif a.nz is not None:
        check(a.nz >= 1, "--nz", ">= 1", a.nz)
        nz = a.nz
    else:
        length = W if layout == "full" else 0.5 * W
        nz = max(4, int(math.ceil(length / dx)))
    return dict(
        layout=layout, nz=nz, mesh=a.mesh, polyAngle=a.poly_angle,
        nAcross=a.n_across, endWallGrading=a.end_wall_grading,
        centreGrading=a.centre_grading, innerRatio=a.inner_ratio,
        innerCurvature=a.inner_curvature, radialGrading=a.radial_grading,
        lifters=a.lifters, lifterHeight=lifter_h, lifterWidth=lifter_w,
        snappyLevel=snappy_level)


def _run(a, omega):
    """The run's end time and writes, the observables' averaging and
    interval, serial or parallel."""
    if a.end_time is not None:
        check(a.end_time > 0, "--end-time", "> 0 s", a.end_time)
        end_time = a.end_time
        end_desc = "given"
    elif omega > 0:
        end_time = 2 * math.pi / omega
        end_desc = "one revolution"
    else:
        end_time = 1.0
        end_desc = "no rotation: 1 s"
    if a.write_interval is not None:
        check(a.write_interval > 0, "--write-interval", "> 0 s",
              a.write_interval)
        write_interval = a.write_interval
    else:
        write_interval = end_time / 20.0

    check(0 < a.average_window <= 1000, "--average-window",
          "0 < N <= 1000 revolutions", a.average_window)
    check(a.observe_interval >= 1, "--observe-interval", ">= 1 time steps",
          a.observe_interval)
    return dict(endTime=end_time, endDesc=end_desc,
                writeInterval=write_interval,
                averageWindow=a.average_window,
                observeInterval=a.observe_interval, parallel=a.parallel)

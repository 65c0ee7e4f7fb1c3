"""Parameter sweeps of the rotating drum (bin/drumSweep): case names, running
the cases, collecting their drumObservables summaries into one table, power-
law fits y = c Omega^n and the log-log plots.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

Layout of a sweep directory:
    <sweepDir>/<name>/            one drum case per parameter set
    <sweepDir>/<name>/sweepCase   the makeDrumCase command that wrote it
    <sweepDir>/sweep.csv          one row per case: parameters, status,
                                  mean, std and number of valid samples n
                                  of theta, h, u_mid (centre, wall) over
                                  the summary's window (windowSamples)
    <sweepDir>/sweepFits.json     the fitted power laws per (AR, beta) group
    <sweepDir>/sweep.png          h(Omega) and theta(Omega), log-log, with
                                  the fits

The modules: names (constants, case names, option checks, the makeDrumCase
command), cases (a case's status and table row), running (writing and
running cases, running them on until steady), table (sweep.csv, the fits,
the printed table) and plot (sweep.png); their public names are all
importable from drumSweep itself.
"""
from .names import (COLUMNS, G, MAKE_LOG, OBSERVABLES, OWN_OPTIONS, PLACES,
                    QUANTITIES, STATISTICS, InputError, case_name,
                    check_passthrough, check_values, fmt, make_command,
                    omega_of)
from .cases import (case_row, case_status, recorded_command, solver_log,
                    summary_path)
from .running import extend_until_steady, run_case
from .table import (fit_power_law, fit_table, groups, read_csv, text_table,
                    valid_fraction, write_csv)
from .plot import plot

__all__ = ["COLUMNS", "G", "MAKE_LOG", "OBSERVABLES", "OWN_OPTIONS", "PLACES",
           "QUANTITIES", "STATISTICS", "InputError", "case_name",
           "check_passthrough", "check_values", "fmt", "make_command",
           "omega_of", "case_row", "case_status", "recorded_command",
           "solver_log", "summary_path", "extend_until_steady", "run_case",
           "fit_power_law", "fit_table", "groups", "read_csv", "text_table",
           "valid_fraction", "write_csv", "plot"]

"""makeDrumCase's error and warning messages.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import sys


class InputError(Exception):
    """An option out of its range or options that do not go together: the
    message names the option and what is allowed."""


def die(msg):
    """Print 'makeDrumCase: error: msg' to stderr and exit with status 2."""
    print("makeDrumCase: error: " + msg, file=sys.stderr)
    sys.exit(2)


def warn(msg):
    """Print 'makeDrumCase: warning: msg' to stderr."""
    print("makeDrumCase: warning: " + msg, file=sys.stderr)

#!/usr/bin/python3
"""Turn a drum case written by makeDrumCase (rpm 0) into its laboratory-frame
twin: the wall moves with the drum (rotatingWallVelocity about the z axis
through the origin, rate OMEGA) and the initial velocity is the rigid
rotation w x r of the drum frame's state at rest.

Usage: labFrameInitialU.py CASE OMEGA     (needs CASE/0/C: writeCellCentres)
"""
import re
import sys

import foamFields


def main():
    case, omega = sys.argv[1], float(sys.argv[2])
    centres = foamFields.read_internal_field(case + "/0/C")
    path = case + "/0/U"
    text = open(path).read()
    rows = "\n".join("(%.15g %.15g 0)" % (-omega * c[1], omega * c[0])
                     for c in centres)
    field = ("internalField   nonuniform List<vector>\n%d\n(\n%s\n)\n;"
             % (len(centres), rows))
    text, n_field = re.subn(r"internalField\s+uniform\s+\([^)]*\)\s*;",
                            lambda m: field, text, count=1)
    wall = ("        type            rotatingWallVelocity;\n"
            "        origin          (0 0 0);\n"
            "        axis            (0 0 1);\n"
            "        omega           %.15g;\n"
            "        value           uniform (0 0 0);\n    }" % omega)
    text, n_wall = re.subn(r"(\n    wall\n    \{\n)[^}]*\}",
                           lambda m: m.group(1) + wall, text, count=1)
    if n_field != 1 or n_wall != 1:
        sys.exit("labFrameInitialU.py: %s has no uniform internalField or no "
                 "'wall' patch entry" % path)
    open(path, "w").write(text)


if __name__ == "__main__":
    main()

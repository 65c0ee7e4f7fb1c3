"""Number formats and the dictionary frame of the files makeDrumCase
writes.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import os


def fmt(x):
    """A parameter as makeDrumCase writes it into the case (10 digits)."""
    return "%.10g" % x


def exact(x):
    """A mesh coordinate or size, to 12 digits."""
    return "%.12g" % x


def vertices(points, zs):
    """The lines 'scale 1;' and 'vertices (...);' of a blockMeshDict: the
    in-plane points [(x, y), ...] at each z of zs, in that order."""
    lines = ["scale   1;", "", "vertices", "("]
    for z in zs:
        for (x, y) in points:
            lines.append("    (%s %s %s)" % (exact(x), exact(y), exact(z)))
    lines += [");", ""]
    return lines


HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
| rotatingGranularInterFoam: OpenFOAM v1912 add-on for dense granular flow    |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "system";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""
FOOTER = "\n// ************************************************************************* //\n"


def write_dict(case, name, body):
    """Write the dictionary system/<name> of the case: the header, body and
    footer."""
    with open(os.path.join(case, "system", name), "w") as f:
        f.write(HEADER % name + body + FOOTER)

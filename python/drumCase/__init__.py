"""drumCase: the rotating-drum cases of bin/makeDrumCase.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

Modules, by responsibility:
    options       the command line (argparse parser, help text)
    presets       the numerical presets (standard; thesis, read from the
                  solver's presets/*.thesis)
    parameters    the options validated, the case parameters derived
    templates     the substitutions into etc/templates/rotatingDrum
    caseFiles     writing the case: template, mesh dictionaries,
                  system/drumParameters, <case>.foam
    meshing       running the meshing utilities and checkMesh
    fill          the exact initial fill (--set-fill)
    blockMesh     blockMeshDict of the O-grid and of the Cartesian box
    drumSurface   the drum's cross-section and STL surface (lifters)
    snappyDicts   the snappyHexMesh dictionaries
    cellVolumes   exact cell volumes below a plane, the fill fraction field
    formats       number formats, the dictionary header and footer
    messages      error and warning messages, InputError
"""

#!/usr/bin/python3
"""checkPreset.py PRESET_DIR PRESET CASE: the case carries every entry of
the preset's dictionaries PRESET_DIR/fvSolution.PRESET and
controlDict.PRESET (each entry that is not a sub-dictionary, found by
foamDictionary) with the same value, except the case's own: its
reference point and its run and output control. Prints one line an entry,
'mismatch' lines and exits 1 on a difference or a missing entry.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.environ["RGIF_PROJECT_DIR"], "python"))
import foamCase  # noqa: E402

# The entries that are each case's own: where its axis is, what it runs,
# for how long, and how it writes
CASE_OWN = {
    "fvSolution": {"PIMPLE/pRefPoint"},
    "controlDict": {
        "application", "libs", "startFrom", "startTime", "stopAt",
        "endTime", "writeControl", "writeInterval", "purgeWrite",
        "writeFormat", "writePrecision", "writeCompression", "timeFormat",
        "timePrecision", "runTimeModifiable", "progressInterval"},
}


def same(a, b):
    """Numbers equal as numbers (1e-08 and 1e-8), words as text."""
    try:
        return float(a) == float(b)
    except ValueError:
        return a.split() == b.split()


def main(preset_dir, preset, case):
    """Compare the preset's entries with the case's; the exit status."""
    checked, bad = 0, 0
    for name in ("fvSolution", "controlDict"):
        file = "%s.%s" % (name, preset)
        for key in foamCase.leaf_entries(preset_dir, file):
            if key in CASE_OWN[name]:
                print("case's own: %s %s" % (name, key))
                continue
            want = foamCase.entry(preset_dir, file, key)
            try:
                got = foamCase.entry(case, os.path.join("system", name), key)
            except KeyError:
                got = None
            if got is None or not same(want, got):
                print("mismatch: %s %s: preset %s, case %s"
                      % (name, key, want, got))
                bad += 1
            else:
                print("ok: %s %s = %s" % (name, key, got))
            checked += 1
    print("%d entries of the %s preset compared, %d differ"
          % (checked, preset, bad))
    return 1 if bad or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))

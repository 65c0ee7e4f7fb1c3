"""Read (and set) a case's dictionary entries through foamDictionary, so the
values are the ones OpenFOAM itself sees (#include, #eval and $variables
expanded)."""
import os
import re
import subprocess


def entry(case, dict_path, key):
    """The expanded value of `key` (slash-separated for sub-dictionaries)
    in the case's dictionary file `dict_path` (e.g. "constant/g"), as text."""
    path = os.path.join(case, dict_path)
    out = subprocess.run(
        ["foamDictionary", "-case", case, "-entry", key, "-value", path],
        capture_output=True, text=True)
    if out.returncode != 0:
        raise KeyError(f"{path}: cannot read entry '{key}':\n{out.stderr.strip()[-400:]}")
    return out.stdout.strip()


def set_entry(path, key, value):
    """Set `key` (slash-separated for sub-dictionaries) of the dictionary
    file `path` to `value` with foamDictionary -set; RuntimeError with
    foamDictionary's message if it fails."""
    out = subprocess.run(
        ["foamDictionary", "-entry", key, "-set", str(value), path],
        capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(f"{path}: cannot set entry '{key}' to '{value}':\n"
                           f"{out.stderr.strip()[-400:]}")


def scalar(case, dict_path, key):
    """The entry as a number (the value of a dimensionedScalar)."""
    text = entry(case, dict_path, key)
    # a dimensionedScalar may be written as "name [dims] value"
    return float(text.split()[-1].rstrip(";"))


def vector(case, dict_path, key):
    """The entry as a vector [x, y, z] (its last parenthesised list)."""
    text = entry(case, dict_path, key)
    m = re.search(r"\(([^()]*)\)\s*$", text)
    if not m:
        raise ValueError(f"{dict_path}: entry '{key}' is not a vector: {text}")
    return [float(x) for x in m.group(1).split()]


def time_dirs(case):
    """Numeric time directories of a case, sorted (0 included)."""
    times = []
    for name in os.listdir(case):
        try:
            value = float(name)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, name)):
            times.append((value, name))
    return [name for _, name in sorted(times)]


def drum_parameters(case):
    """The entries of system/drumParameters (written by makeDrumCase) as
    text, {} without the file."""
    path = os.path.join(case, "system", "drumParameters")
    if not os.path.isfile(path):
        return {}
    with open(path) as f:
        return dict(re.findall(r"^(\w+)\s+([^;\s]+);", f.read(), re.M))


def keywords(case, dict_path, key=None):
    """The keywords of the case's dictionary file `dict_path` (of its
    sub-dictionary `key`, slash-separated, if given) as foamDictionary
    lists them (patterns keep their quotes); None if `key` is not a
    dictionary."""
    cmd = ["foamDictionary", "-case", case, "-keywords",
           os.path.join(case, dict_path)]
    if key:
        cmd[1:1] = ["-entry", key]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        return None
    return out.stdout.split()


def leaf_entries(case, dict_path, key=None):
    """The slash-separated names of every entry of the dictionary file
    `dict_path` (below `key` if given) that is not a sub-dictionary,
    in the file's order (the FoamFile header left out)."""
    names = []
    for word in keywords(case, dict_path, key) or []:
        if word == "FoamFile" and not key:
            continue
        name = key + "/" + word if key else word
        if keywords(case, dict_path, name) is None:
            names.append(name)
        else:
            names += leaf_entries(case, dict_path, name)
    return names

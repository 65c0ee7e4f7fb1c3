"""Read OpenFOAM ASCII files: fields (uniform or nonuniform internalField)
and the polyMesh; write a scalar field's internalField.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

A small reader for the tests and post-processing scripts: it handles the
scalar and vector lists OpenFOAM writes in ASCII format, which is what the
project's cases use.

- read_internal_field(path, n_cells): the internalField as a numpy array;
- read_poly_mesh(case): points, faces, owner, neighbour of an ASCII
  constant/polyMesh;
- write_scalar_internal_field(path, values, template_text): a field file
  whose internalField is the nonuniform list of values.
"""
import os
import re
import numpy as np

_NUMBER = r"[-+0-9.eE]+"


def read_internal_field(path, n_cells=None):
    """Return the internalField of an ASCII field file as a numpy array.

    Scalars give shape (n,), vectors (n, 3). A uniform field needs n_cells.
    """
    with open(path) as f:
        text = f.read()
    m = re.search(r"internalField\s+uniform\s+([^;]+);", text)
    if m:
        if n_cells is None:
            raise ValueError(f"{path}: uniform internalField needs n_cells")
        value = m.group(1).strip()
        if value.startswith("("):
            vec = [float(x) for x in value.strip("()").split()]
            return np.tile(np.array(vec), (n_cells, 1))
        return np.full(n_cells, float(value))
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    if not m:
        raise ValueError(f"{path}: no ASCII internalField found")
    kind, n = m.group(1), int(m.group(2))
    body = text[m.end():]
    # the list closes at the first ")" not inside a vector "( x y z )"
    depth, end = 1, None
    for i, c in enumerate(body):
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                end = i
                break
    if end is None:
        raise ValueError(f"{path}: unterminated internalField list")
    values = np.array(re.findall(_NUMBER, body[:end]), dtype=float)
    if kind == "vector":
        values = values.reshape(-1, 3)
    elif kind != "scalar":
        raise ValueError(f"{path}: unsupported field type {kind}")
    if len(values) != n:
        raise ValueError(f"{path}: expected {n} values, read {len(values)}")
    return values


def write_scalar_internal_field(path, values, template_text):
    """Write to path the field file template_text with its
    'internalField ...;' replaced by the nonuniform list of values."""
    body = "internalField   nonuniform List<scalar>\n%d\n(\n%s\n)\n;" % (
        len(values), "\n".join("%.12g" % v for v in values))
    text, n = re.subn(r"internalField\s+[^;]*;", lambda m: body, template_text,
                      count=1)
    if n != 1:
        raise ValueError("no internalField entry in the template of %s" % path)
    with open(path, "w") as f:
        f.write(text)


# ---------------------------------------------------------------------------
# polyMesh (ASCII)
# ---------------------------------------------------------------------------

def _strip_header(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    m = re.search(r"FoamFile\s*\{.*?\}", text, flags=re.S)
    if m:
        text = text[m.end():]
    return text


def _read_list_body(path):
    with open(path) as f:
        text = _strip_header(f.read())
    if "binary" in text[:200]:
        raise ValueError("%s: binary format is not supported" % path)
    m = re.search(r"(\d+)\s*\(", text)
    if not m:
        raise ValueError("%s: no list found" % path)
    return int(m.group(1)), text[m.end():]


def read_points(path):
    """The points of an ASCII polyMesh/points file, shape (n, 3)."""
    n, body = _read_list_body(path)
    nums = re.findall(r"[-+0-9.eE]+", body[: body.rindex(")")])
    pts = np.array(nums[: 3 * n], dtype=float).reshape(n, 3)
    return pts


def read_faces(path):
    """The faces of an ASCII polyMesh/faces file: lists of point labels."""
    n, body = _read_list_body(path)
    faces = [list(map(int, f.split()))
             for f in re.findall(r"\d+\(([^()]*)\)", body)]
    if len(faces) != n:
        raise ValueError("%s: expected %d faces, read %d" % (path, n, len(faces)))
    return faces


def read_labels(path):
    """An ASCII label list (polyMesh/owner, neighbour) as an int array."""
    n, body = _read_list_body(path)
    nums = re.findall(r"-?\d+", body[: body.rindex(")")])
    return np.array(nums[:n], dtype=int)


def read_poly_mesh(case):
    """(points, faces, owner, neighbour) of the case's ASCII
    constant/polyMesh."""
    d = os.path.join(case, "constant", "polyMesh")
    points = read_points(os.path.join(d, "points"))
    faces = read_faces(os.path.join(d, "faces"))
    owner = read_labels(os.path.join(d, "owner"))
    neighbour = read_labels(os.path.join(d, "neighbour"))
    return points, faces, owner, neighbour

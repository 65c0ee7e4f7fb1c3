#!/bin/bash
#------------------------------------------------------------------------------
# makeDrumCase --mesh snappy: the drum as a surface (constant/triSurface/
# drum.stl, ASCII, solids wall / endWall / centrePlane), meshed by
# blockMesh + surfaceFeatureExtract + snappyHexMesh (+ changeDictionary for
# the symmetry plane). For a plain half drum and a full-width drum with 4
# lifters: checkMesh clean ('Mesh OK.', no '***' line), the patches and
# their types, the fill exact (sum(alpha V)/sum(V) within 1e-5 of the
# request, V from OpenFOAM's cell volumes: on snapped, warped faces they
# differ from makeDrumCase's exact polyhedron volumes by ~2e-6 relative,
# the brief asks 1e-3), the snapped volume within 1% of
# the surface's (cross-section polygon area x length: the castellated mesh
# alone would miss it by a quarter cell at each end plane, ~6%), and the
# bounding box in z within 10% of a cell of the end planes. Then bad lifter
# options must be refused naming the option.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/drumCase/drumCaseFunctions"

checkSnappy()
{
    local name="$1" z0="$2" z1="$3"
    shift 3
    runLogged log.$name makeDrumCase --n-across 30 --mesh snappy "$@" $name
    grep "mesh:" log.$name
    local stl=$name/constant/triSurface/drum.stl
    [ -f $stl ] || fail "$name: no $stl"
    checkMeshClean $name
    python3 - "$name" "$z0" "$z1" > $name.check <<'PY'
import sys, re
import numpy as np
from foamFields import read_internal_field
case, z0, z1 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
text = open(case + "/constant/triSurface/drum.stl").read()
print("solids " + ",".join(re.findall(r"^solid (\w+)", text, re.M)))
# cross-section area: the z = z1 cap triangles (solid endWall)
end = re.search(r"^solid endWall\n(.*?)^endsolid", text, re.M | re.S).group(1)
v = np.array([[float(x) for x in l.split()[1:]] for l in end.splitlines()
              if l.strip().startswith("vertex")]).reshape(-1, 3, 3)
v = v[np.abs(v[:, 0, 2] - z1) < 1e-12]
area = 0.5 * np.abs(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])[:, 2]).sum()
V = read_internal_field(case + "/0/V")
a = read_internal_field(case + "/0/alpha.grains", len(V))
fill = float(re.search(r"^fill\s+(\S+);", open(case + "/system/drumParameters").read(), re.M).group(1))
print("fillError %.3e" % ((a * V).sum() / V.sum() - fill))
print("volumeError %.3e" % (V.sum() / (area * (z1 - z0)) - 1))
log = open(case + "/log.checkMesh.test").read()
m = re.search(r"Overall domain bounding box \(\S+ \S+ (\S+)\) \(\S+ \S+ (\S+)\)", log)
# the background cell height along z (snappy_background: (z1 - z0)/(nz + 0.5))
nz = int(re.search(r"^nz\s+(\d+);", open(case + "/system/drumParameters").read(), re.M).group(1))
dz = (z1 - z0) / (nz + 0.5)
print("zError %.3e" % (max(abs(float(m.group(1)) - z0), abs(float(m.group(2)) - z1)) / dz))
PY
    cat $name.check
    checkLess "$name fill error" "$(awk '$1=="fillError"{print $2}' $name.check)" 1e-5
    checkLess "$name meshed volume / surface volume - 1" "$(awk '$1=="volumeError"{print $2}' $name.check)" 0.01
    checkLess "$name end planes: bounding box in z - surface (cells)" "$(awk '$1=="zError"{print $2}' $name.check)" 0.1
}

# D 0.5 m, AR 0.1: half drum z in [0, 0.025], full width [-0.025, 0.025]
checkSnappy half 0 0.025
grep -q "^solids wall,endWall,centrePlane$" half.check || fail "half: STL solids are not wall, endWall, centrePlane"
checkSnappy lifters -0.025 0.025 --full-width --lifters 4 --lifter-height 0.03 --lifter-width 0.03
grep -q "^solids wall,endWall$" lifters.check || fail "lifters: STL solids are not wall, endWall"

boundaryType()
{
    awk -v p="$2" '$1 == p { f = 1 } f && $1 == "type" { gsub(";", "", $2); print $2; exit }' \
        "$1/constant/polyMesh/boundary"
}
for p in wall:wall endWall:wall centrePlane:symmetry
do
    t=$(boundaryType half ${p%%:*})
    [ "$t" = "${p#*:}" ] || fail "half: patch ${p%%:*} has type '$t', expected ${p#*:}"
done
[ "$(boundaryType lifters wall)" = wall ] && [ "$(boundaryType lifters endWall)" = wall ] \
    || fail "lifters: patches wall/endWall missing or not of type wall"
grep -q "^    centrePlane" lifters/constant/polyMesh/boundary && fail "lifters: a full-width drum has no centrePlane"
echo "ok: patches and types"

# 4 lifters of 3 x 3 cm take 4 x 9e-4 m2 of the cross-section: fewer cells
# than a plain full-width drum would have: the lifter mesh must lose volume
python3 - <<'PY' || fail "lifters: the mesh does not have the lifters' volume removed"
import math
from foamFields import read_internal_field
V = read_internal_field("lifters/0/V").sum()
plain = math.pi * 0.25 ** 2 * 0.05
print("lifters: meshed volume %.6g m3, plain drum %.6g m3, lifters %.3g m3 (expected ~%.3g)"
      % (V, plain, plain - V, 4 * 0.03 * 0.03 * 0.05))
assert 0.8 < (plain - V) / (4 * 0.03 * 0.03 * 0.05) < 1.2
PY

# bad input: the option is named
badInput()
{
    local what="$1"
    shift
    if makeDrumCase --force "$@" bad > log.bad 2>&1
    then
        fail "makeDrumCase $* was accepted"
    fi
    grep -q -- "$what" log.bad || { cat log.bad; fail "makeDrumCase $*: the error does not name $what"; }
    echo "ok: refused ($what): $(tail -n 1 log.bad)"
}
badInput "--lifters" --mesh block --lifters 3
badInput "--lifter-height" --mesh snappy --lifters 3 --lifter-height 0.2
badInput "--lifter-width" --mesh snappy --lifters 40 --lifter-width 0.05
badInput "--mesh snappy" --mesh snappy --2d
badInput "--snappy-level" --mesh snappy --snappy-level 5

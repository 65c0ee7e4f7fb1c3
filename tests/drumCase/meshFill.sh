#!/bin/bash
# Generated drum meshes pass checkMesh ('Mesh OK.', no '***' line) and the
# initial fill is exact: sum(alpha V)/sum(V) within 1e-6 of the request
# (the brief asks 1e-3; the computed cut volumes are exact, so 1e-6 is
# used), with V from OpenFOAM's own cell volumes. The meshed (faceted)
# volume is within 1% of the cylinder's pi R^2 L (2.5% for the 3D dual mesh). Cases: 2D and 3D
# half-drum O-grids (fills 0.5 and 0.3 so that the surface cuts cells),
# the polyhedral 3D half drum, the full-width drum, the Cartesian 2D drum.
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/drumCase/drumCaseFunctions"

checkCase()
{
    local name="$1" fill="$2" length="$3"
    shift 3
    runLogged log.$name makeDrumCase --n-across 20 --fill "$fill" "$@" $name
    checkMeshClean $name
    python3 - "$name" "$fill" "$length" > $name.fill <<'PY'
import sys, math
sys.path.insert(0, __import__("os").environ["RGIF_TESTS"])
from foamFields import read_internal_field
case, fill, length = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
V = read_internal_field(case + "/0/V")
a = read_internal_field(case + "/0/alpha.grains", len(V))
assert len(a) == len(V)
assert a.min() >= 0 and a.max() <= 1, "alpha outside [0, 1]"
print("fillError %.3e" % ((a * V).sum() / V.sum() - fill))
print("volumeError %.3e" % (V.sum() / (math.pi * 0.25**2 * length) - 1))
print("partialCells %d" % ((a > 1e-9) & (a < 1 - 1e-9)).sum())
PY
    cat $name.fill
    checkLess "$name fill error" "$(awk '$1=="fillError"{print $2}' $name.fill)" 1e-6
    checkLess "$name meshed volume / cylinder volume - 1" "$(awk '$1=="volumeError"{print $2}' $name.fill)" "${VOLTOL:-0.01}"
}

# default D = 0.5 m, AR 0.1: the meshed length is W/2 = 0.025 m (2D slice
# and half drum) or W = 0.05 m (full width)
checkCase o2d      0.5 0.025 --2d
checkCase o2d03    0.3 0.025 --2d
checkCase o3dHalf  0.3 0.025
# the 3D dual loses ~1.8% of the volume at the wall (20 cells across)
VOLTOL=0.025 checkCase poly3d   0.5 0.025 --mesh poly
checkCase poly2d   0.3 0.025 --mesh poly --2d
checkCase full     0.5 0.05  --full-width --slip-length 1e-3
checkCase cart2d   0.3 0.025 --mesh cartesian --2d

# the surface must cut cells where the fill is not on a face line
[ "$(awk '$1=="partialCells"{print $2}' o3dHalf.fill)" -gt 0 ] || fail "o3dHalf: no cut cells at fill 0.3?"

# The patches: wall, endWall, centrePlane (symmetry) for the half drum
for p in wall endWall centrePlane
do
    grep -q "^    $p$" o3dHalf/constant/polyMesh/boundary || fail "o3dHalf: no patch $p"
done
grep -A2 "^    centrePlane" o3dHalf/constant/polyMesh/boundary | grep -q "type *symmetry;" \
    || fail "o3dHalf: centrePlane is not of type symmetry"
grep -A2 "^    frontAndBack" o2d/constant/polyMesh/boundary | grep -q "type *empty;" \
    || fail "o2d: frontAndBack is not of type empty"
echo "ok: patches"

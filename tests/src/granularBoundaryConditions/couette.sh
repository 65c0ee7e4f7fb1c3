#!/bin/bash
# Plane Couette flow with a Navier slip bottom wall (navierSlip), icoFoam to
# steady state. Channel height H = 1 m, top wall at U0 = 1 m/s, exact
# profile u(y) = U0 (y + lambda)/(H + lambda); the finite-volume solution is
# exact for a linear profile, so every error below must be at round-off
# level (tolerance 1e-9, the brief asks for 1e-3 or better):
#   - wall velocity = U0 lambda/(H + lambda), and = lambda du/dy with du/dy
#     fitted to the cell values (Navier's law), u.n = 0 on the wall;
#   - the cell profile matches the exact one;
#   - for lambda = 0.1 and 0.5 m on 8 and 20 uniform cells (and 20 cells
#     graded 1:5 for lambda = 0.1) the wall velocity is the same on every mesh;
#   - slipLength 0 is no slip, slipLength inf is full slip (u = U0),
#     slipLengthInDiameters 5 with d 0.05 is lambda = 0.25 m;
#   - control: partialSlip with valueFraction beta = 0.5 on 8 and 20 cells
#     gives the slip length delta (1 - beta)/beta of doc/wallSlip.md, so the
#     wall velocities differ by the factor 41/17 = 2.41 between the meshes;
#   - write() and re-reading: the written fields restart (20 more steps)
#     with the same slip length entries and the same result.
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/src/granularBoundaryConditions/couetteCase"

tol=1e-9
time=200

ns="value uniform (0 0 0);"
makeCouetteCase n1 8 1  "type navierSlip; slipLength 0.1; $ns"
makeCouetteCase n2 20 1 "type navierSlip; slipLength 0.1; $ns"
makeCouetteCase n3 20 5 "type navierSlip; slipLength 0.1; $ns"
makeCouetteCase m1 8 1  "type navierSlip; slipLength 0.5; $ns"
makeCouetteCase m2 20 1 "type navierSlip; slipLength 0.5; $ns"
makeCouetteCase d1 8 1  "type navierSlip; slipLengthInDiameters 5; d 0.05; $ns"
makeCouetteCase z1 8 1  "type navierSlip; slipLength 0; $ns"
makeCouetteCase i1 8 1  "type navierSlip; slipLength inf; $ns"
makeCouetteCase p1 8 1  "type partialSlip; valueFraction uniform 0.5; $ns"
makeCouetteCase p2 20 1 "type partialSlip; valueFraction uniform 0.5; $ns"

declare -A lambda=(
    [n1]=0.1 [n2]=0.1 [n3]=0.1 [m1]=0.5 [m2]=0.5 [d1]=0.25 [z1]=0 [i1]=inf
    [p1]=beta=0.5 [p2]=beta=0.5
)
declare -A uWall

check()
{
    local c="$1" t="$2"
    runLogged "$c/log.postProcess.$t" postProcess -case "$c" -time "$t" \
        -funcs '(writeCellCentres "patchAverage(name=bottom,U)")'
    python3 "$RGIF_TESTS/src/granularBoundaryConditions/couetteCheck.py" \
        "$c" "$t" "${lambda[$c]}" > "$c/check.$t"
    echo "-- $c (t = $t): $(tr '\n' ' ' < "$c/check.$t")"
    local v
    for v in wallSpread wallExactError navierError profileError \
        valueVsAverage normalVelocity
    do
        checkLess "$c $v" "$(awk -v k="$v" '$1 == k {print $2}' "$c/check.$t")" "$tol"
    done
    uWall[$c]=$(awk '$1 == "uWall" {print $2}' "$c/check.$t")
}

for c in n1 n2 n3 m1 m2 d1 z1 i1 p1 p2
do
    runCouette "$c"
    check "$c" "$time"
done

relDiff()
{
    awk -v a="$1" -v b="$2" 'BEGIN { d = (a - b)/b; print (d < 0 ? -d : d) }'
}

# The same slip length gives the same wall velocity on every mesh
checkLess "navierSlip lambda 0.1: |uWall(8) - uWall(20)|/uWall" \
    "$(relDiff "${uWall[n1]}" "${uWall[n2]}")" "$tol"
checkLess "navierSlip lambda 0.1: |uWall(8) - uWall(20 graded)|/uWall" \
    "$(relDiff "${uWall[n1]}" "${uWall[n3]}")" "$tol"
checkLess "navierSlip lambda 0.5: |uWall(8) - uWall(20)|/uWall" \
    "$(relDiff "${uWall[m1]}" "${uWall[m2]}")" "$tol"

# partialSlip with a fixed beta does not: its slip length is delta (1-beta)/beta
checkRange "partialSlip beta 0.5: uWall(8)/uWall(20) (exact 41/17 = 2.4118)" \
    "$(awk -v a="${uWall[p1]}" -v b="${uWall[p2]}" 'BEGIN {print a/b}')" \
    2.4117 2.4119

# write(): the entries as given, plus the value
for c in n1 d1 i1
do
    grep -q "type *navierSlip;" "$c/$time/U" || fail "$c/$time/U: no type navierSlip"
    grep -q "value *nonuniform List<vector>" "$c/$time/U" \
        || fail "$c/$time/U: no value written"
done
grep -q "slipLength *0.1;" n1/$time/U || fail "n1/$time/U: slipLength 0.1 not written"
grep -q "slipLength *inf;" i1/$time/U || fail "i1/$time/U: slipLength inf not written"
grep -q "slipLengthInDiameters *5;" d1/$time/U \
    || fail "d1/$time/U: slipLengthInDiameters 5 not written"
grep -q "^ *d *0.05;" d1/$time/U || fail "d1/$time/U: d 0.05 not written"
echo "ok: write() gives slipLength / slipLengthInDiameters and d, and value"

# ... and the written fields are read back: restart for 20 more steps
for c in n1 d1 i1
do
    foamDictionary -entry endTime -set 400 "$c/system/controlDict" > /dev/null
    runLogged "$c/log.icoFoam.restart" icoFoam -case "$c"
    grep -q "^Starting time loop" "$c/log.icoFoam.restart" || fail "$c restart did not start"
    [ -d "$c/400" ] || fail "$c restart wrote no time 400"
    check "$c" 400
done

echo "navierSlip plane Couette flow: passed"

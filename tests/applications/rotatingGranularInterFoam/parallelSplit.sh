#!/bin/bash
# The periodic body-force split in parallel: the periodicFilm case cut in
# two across x (simple 2 1 1), so that the cyclic faces become
# processorCyclic patches and the local cyclic patches are empty. The
# 2-process run must still find the periodic direction (1 0 0) and give
# the serial run's velocity after 0.05 s (400 steps) to 1e-8 of its
# maximum.
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/applications/rotatingGranularInterFoam/periodicFilm" serial
foamDictionary -entry endTime -set 0.05 serial/system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 400 serial/system/controlDict > /dev/null
runLogged log.blockMesh blockMesh -case serial
cp -r serial parallel
cat > parallel/system/decomposeParDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
DICT
runLogged log.decomposePar decomposePar -case parallel
grep -q processorCyclic parallel/processor0/constant/polyMesh/boundary \
    || fail "the decomposition has no processorCyclic patch"

runLogged log.serial rotatingGranularInterFoam -case serial
runLogged log.parallel mpirun -np 2 rotatingGranularInterFoam -parallel -case parallel
grep -A1 "^Periodic body-force split" log.parallel
grep -A1 "^Periodic body-force split" log.parallel \
    | grep -q "(1 0 0)  (patches left right)" \
    || fail "the parallel run did not find the periodic direction (1 0 0)"
runLogged log.reconstructPar reconstructPar -latestTime -case parallel

diff=$(python3 - <<'PY'
import numpy as np
from foamFields import read_internal_field
s = read_internal_field("serial/0.05/U")
p = read_internal_field("parallel/0.05/U")
print(np.abs(s - p).max()/np.abs(s).max())
PY
)
checkLess "max |U_parallel - U_serial| / max |U|" "$diff" 1e-8
echo "periodic split in parallel: passed"

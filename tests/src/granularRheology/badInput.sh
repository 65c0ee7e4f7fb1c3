#!/bin/bash
# Input validation of libgranularRheology through the stock interFoam: a
# 1 x 4 x 1 column (grains below air, 1 time step, libs
# ("libgranularRheology.so")). The reference transportProperties must run
# (and write I, muI, nuGranular: at rest, nuGranular = nuMax in the grains);
# every bad variant (one entry changed) must fail with a FOAM FATAL IO ERROR
# whose message names the keyword and the file (transportProperties).
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/src/granularRheology/column" case
runLogged log.blockMesh blockMesh -case case
cp case/constant/transportProperties transportProperties.orig

reset() { cp transportProperties.orig case/constant/transportProperties; }

# set ENTRY VALUE: set (or add) one entry of case/constant/transportProperties
set_() { foamDictionary -case case -entry "$1" -set "$2" \
            case/constant/transportProperties > /dev/null; }
remove_() { foamDictionary -case case -entry "$1" -remove \
            case/constant/transportProperties > /dev/null; }

C=grains/muICoeffs
nBad=0

# The reference case runs (two time steps: the viscosity of a step uses the
# pressure of the step before; the first one starts from p_rgh = 0); at rest
# (gammaDot ~ 0) the grain cells (the lower two) have nuGranular = nuMax =
# 100 m2/s with muI, and mu_s p_reg/(rho lambda_eta) = 0.364 p/(1470 x 1e-3)
# with muIRegularised (default nuMax; p as written by interFoam, p >>
# lambda_p)
foamDictionary -case case -entry endTime -set 2e-4 case/system/controlDict \
    > /dev/null
for model in muI muIRegularised
do
    reset
    set_ grains/transportModel $model
    [ $model = muI ] || remove_ $C/nuMax
    rm -rf case/0.0001 case/0.0002
    runLogged log.good.$model interFoam -case case
    grep -q "^End" log.good.$model || fail "reference case ($model) did not finish"
    ! grep -q "FOAM Warning" log.good.$model \
        || fail "reference case ($model) gave a warning"
    for f in I muI nuGranular
    do
        [ -f case/0.0002/$f ] || fail "$model: field $f not written"
    done
    echo "ok: reference case with $model runs, writes I muI nuGranular"
    err=$(python3 - "$model" <<'PY'
import re, sys
def rd(path, n):
    # short lists are written inline, N(a b c ...): read them here
    text = open(path).read()
    m = re.search(r"internalField\s+uniform\s+([^;]+);", text)
    if m:
        return [float(m.group(1))]*n
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*"
                  r"\(([^)]*)\)", text)
    return [float(x) for x in m.group(2).split()]
model = sys.argv[1]
p = rd("case/0.0002/p", 4)
nu = rd("case/0.0002/nuGranular", 4)
err = 0.0
for i in (0, 1):
    expected = 100.0 if model == "muI" else 0.364*p[i]/(1470*1e-3)
    err = max(err, abs(nu[i] - expected)/expected)
    print("   cell %d: p %.6g Pa, nuGranular %.10g m2/s (expected %.10g)"
          % (i, p[i], nu[i], expected), file=sys.stderr)
print("%.3e" % err)
PY
)
    checkLess "$model at rest: rel. error of nuGranular in the grains" "$err" 1e-6
done
foamDictionary -case case -entry endTime -set 1e-4 case/system/controlDict \
    > /dev/null
rm -rf case/0.0001 case/0.0002

# expectFail NAME KEYWORD-PATTERN: run interFoam, check the failure
expectFail()
{
    local name="$1" pattern="$2" log="log.bad.$1"
    nBad=$((nBad + 1))
    expectFatalIOError "$log" transportProperties "$pattern" -- \
        interFoam -case case
    echo "ok: $name fails: $(grep -m1 -F -- "$pattern" "$log" | sed 's/^ *//')"
    reset
}

reset; set_ $C/d 0;            expectFail "d = 0"              "'d'"
reset; set_ $C/d -1e-3;        expectFail "d < 0"              "'d'"
reset; remove_ $C/d;           expectFail "d missing"          "'d'"
reset; set_ $C/d abc;          expectFail "d not a number"     "'d'"
reset; set_ $C/d "[1 0 0 0 0 0 0] 0.5e-3"
                               expectFail "d with wrong dimensions" "'d'"
reset; set_ $C/rho_p 0;        expectFail "rho_p = 0"          "'rho_p'"
reset; remove_ $C/rho_p;       expectFail "rho_p missing"      "'rho_p'"
reset; set_ $C/I0 0;           expectFail "I0 = 0"             "'I0'"
reset; set_ $C/I0 "(0.279)";   expectFail "I0 not a number"    "'I0'"
reset; set_ $C/nuMax 0;        expectFail "nuMax = 0"          "'nuMax'"
reset; set_ $C/nuMax -100;     expectFail "nuMax < 0"          "'nuMax'"
reset; set_ $C/nuMax large;    expectFail "nuMax not a number" "'nuMax'"
reset; set_ $C/mu_2 0.3;       expectFail "mu_2 < mu_s"        "'mu_2'"
reset; set_ $C/mu_2 0.364;     expectFail "mu_2 = mu_s"        "'mu_2'"
reset; set_ $C/mu_s -0.1;      expectFail "mu_s < 0"           "'mu_s'"
reset; remove_ $C/mu_s;        expectFail "mu_s missing"       "'mu_s'"
reset; set_ $C/mu_2 high;      expectFail "mu_2 not a number"  "'mu_2'"
reset; set_ $C/frictionLaw foo; expectFail "unknown frictionLaw" "frictionLaw"
reset; set_ $C/frictionLaw linear; remove_ $C/mu_2; remove_ $C/I0
       set_ $C/b -1;           expectFail "linear: b < 0"      "'b'"
reset; set_ $C/frictionLaw linear
                               expectFail "linear: b missing"  "'b'"
reset; set_ $C/phi 0;          expectFail "phi = 0"            "'phi'"
reset; set_ $C/phi 1.5;        expectFail "phi > 1"            "'phi'"
reset; set_ $C/phi 0.5;        expectFail "rho != phi rho_p"   "'rho'"
reset; set_ grains/rho 1500;   expectFail "rho 2% above phi rho_p" "'phi'"
reset; set_ grains/rho 0;      expectFail "rho = 0"            "'rho'"
reset; set_ $C/p alpha.grains; expectFail "p names a dimensionless field" "'p'"
reset; set_ grains/transportModel muIRegularised; set_ $C/lambda_eta 0
                               expectFail "lambda_eta = 0"     "'lambda_eta'"
reset; set_ grains/transportModel muIRegularised; set_ $C/lambda_eta x
                               expectFail "lambda_eta not a number" "'lambda_eta'"
reset; set_ grains/transportModel muIRegularised; set_ $C/lambda_p -1e-3
                               expectFail "lambda_p < 0"       "'lambda_p'"
reset; set_ grains/transportModel muIRegularised; set_ $C/nuMax 0
                               expectFail "muIRegularised: nuMax = 0" "'nuMax'"

# A misspelt optional entry runs, with a warning naming it
reset; set_ $C/numax 50
runLogged log.misspelt interFoam -case case
grep -q "FOAM Warning" log.misspelt && grep -q "numax" log.misspelt \
    || fail "misspelt entry numax: no warning naming it"
echo "ok: misspelt optional entry 'numax' is reported by a warning"

echo "granularRheology bad input: $nBad bad variants failed as required"

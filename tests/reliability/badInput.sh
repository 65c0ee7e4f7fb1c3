#!/bin/bash
# Bad input: every variant of a good 2D drum case (one entry
# changed) must stop before the first time step with a FOAM FATAL IO ERROR
# naming the keyword and the file, leave the case's files unchanged (same
# checksum) and write no time directory; every bad makeDrumCase call must
# stop with the generator's error naming the option, write nothing and,
# with --force on an existing case, leave that case unchanged. Covers the
# mu(I) coefficients (muI, muIRegularised, friction laws), the wall slip
# (partialSlip beta, navierSlip), rotatingFrameProperties, the phases of
# transportProperties and the solver's controlDict keywords. Self-contained
# (same kinds of variants as tests/src/granularRheology/badInput.sh and
# tests/applications/rotatingGranularInterFoam/badInput.sh, here on a drum case and the drum solver).
# Prints each bad input and the first line of its error message.
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/reliability/reliabilityFunctions"

makeDrum base --end-time 0.002 --write-interval 0.001
runLogged log.good rotatingGranularInterFoam -case base
grep -q "^End" log.good || fail "the good drum case did not run"
[ "$(timeDirs base | tail -1)" = 0.002 ] || fail "the good case wrote no 0.002"
rm -rf base/0.00[12] base/postProcessing
echo "ok: the unmodified drum case runs"

TP=constant/transportProperties
RF=constant/rotatingFrameProperties
CD=system/controlDict
C=grains/muICoeffs
nBad=0

# bad NAME FILE KEYWORD COMMAND...: copy base to NAME, apply COMMAND there
# (in NAME), run the solver; it must fail as required
bad()
{
    local name="$1" file="$2" key="$3"
    shift 3
    rm -rf "$name"
    cp -r base "$name"
    (cd "$name" && eval "$*") || fail "$name: could not apply '$*'"
    local before after log="log.$name"
    before=$(caseSum "$name")
    expectFatalIOError "$log" "$file" "$key" -- \
        rotatingGranularInterFoam -case "$name"
    if grep -q "^Time = " "$log"
    then
        [ "${firstStepOk:-0}" = 1 ] \
            || fail "$name: a time step was started before the error"
        echo "   note: $name is caught in the first time step (nothing written)"
    elif [ -e "$name/postProcessing" ]
    then
        fail "$name: postProcessing/ written before the error"
    fi
    after=$(caseSum "$name")
    [ "$before" = "$after" ] || fail "$name: the case files changed"
    [ "$(timeDirs "$name")" = 0 ] \
        || fail "$name: time directories written: $(timeDirs "$name" | xargs)"
    nBad=$((nBad + 1))
    printf 'ok: %-28s %-45s -> %s\n' "$name" "$*" "$(firstError "$log" | cut -c1-150)"
}

s() { foamDictionary -entry "$2" -set "$3" "$1" > /dev/null; }
r() { foamDictionary -entry "$2" -remove "$1" > /dev/null; }

echo "--- mu(I) rheology ($TP)"
bad mu_sMissing     $TP "'mu_s'"   r $TP $C/mu_s
bad mu_sNegative    $TP "'mu_s'"   s $TP $C/mu_s -0.1
bad mu_2Missing     $TP "'mu_2'"   r $TP $C/mu_2
bad mu_2EqualMu_s   $TP "'mu_2'"   s $TP $C/mu_2 0.364
bad mu_2BelowMu_s   $TP "'mu_2'"   s $TP $C/mu_2 0.3
bad mu_2Word        $TP "'mu_2'"   s $TP $C/mu_2 high
bad I0Missing       $TP "'I0'"     r $TP $C/I0
bad I0Zero          $TP "'I0'"     s $TP $C/I0 0
bad I0Negative      $TP "'I0'"     s $TP $C/I0 -0.279
bad dMissing        $TP "'d'"      r $TP $C/d
bad dZero           $TP "'d'"      s $TP $C/d 0
bad dNegative       $TP "'d'"      s $TP $C/d -5e-4
bad dDimensions     $TP "'d'"      s $TP $C/d "'[1 0 0 0 0 0 0] 5e-4'"
bad rho_pMissing    $TP "'rho_p'"  r $TP $C/rho_p
bad rho_pZero       $TP "'rho_p'"  s $TP $C/rho_p 0
bad phiZero         $TP "'phi'"    s $TP $C/phi 0
bad phiAboveOne     $TP "'phi'"    s $TP $C/phi 1.5
bad rhoNotPhiRho_p  $TP "'rho'"    s $TP grains/rho 1000
bad nuMaxZero       $TP "'nuMax'"  s $TP $C/nuMax 0
bad nuMaxNegative   $TP "'nuMax'"  s $TP $C/nuMax -100
bad frictionLawFoo  $TP "frictionLaw" s $TP $C/frictionLaw foo
bad linearBMissing  $TP "'b'"      s $TP $C/frictionLaw linear
bad linearBNegative $TP "'b'"      "s $TP $C/frictionLaw linear; r $TP $C/mu_2; r $TP $C/I0; s $TP $C/b -1"
bad lambda_etaZero  $TP "'lambda_eta'" "s $TP grains/transportModel muIRegularised; r $TP $C/nuMax; s $TP $C/lambda_eta 0"
bad lambda_pNegative $TP "'lambda_p'"  "s $TP grains/transportModel muIRegularised; r $TP $C/nuMax; s $TP $C/lambda_p -1e-3"
bad modelUnknown    $TP "muJ"      s $TP grains/transportModel muJ

echo "--- phases ($TP)"
bad phasesOne       $TP "'phases'" s $TP phases "'(grains)'"
bad phasesThree     $TP "'phases'" s $TP phases "'(grains air sand)'"
bad phasesSame      $TP "'phases'" s $TP phases "'(grains grains)'"
bad phasesWord      $TP "'phases'" s $TP phases grains
bad phasesNumbers   $TP "'phases'" s $TP phases "'(1 2)'"
bad phasesMissing   $TP "'phases'" r $TP phases

echo "--- wall slip (0/U)"
bad betaAboveOne    0/U "'valueFraction'" s 0/U boundaryField/wall/valueFraction "'uniform 1.5'"
bad betaNegative    0/U "'valueFraction'" s 0/U boundaryField/wall/valueFraction "'uniform -0.1'"
libsBC="s $CD libs '(\"libgranularRheology.so\" \"libgranularBoundaryConditions.so\")'"
bad slipLengthNegative 0/U "slipLength" \
    "$libsBC; s 0/U boundaryField/wall '{type navierSlip; slipLength -1e-3; value uniform (0 0 0);}'"
bad slipLengthMissing  0/U "slipLength" \
    "$libsBC; s 0/U boundaryField/wall '{type navierSlip; value uniform (0 0 0);}'"
bad slipDiametersNegative 0/U "slipLengthInDiameters" \
    "$libsBC; s 0/U boundaryField/wall '{type navierSlip; slipLengthInDiameters -2; d 5e-4; value uniform (0 0 0);}'"

echo "--- rotating frame ($RF)"
bad rateMissing     $RF "'omega'"  r $RF omega
bad rateKeyRps      $RF "'rpm'"    "r $RF omega; s $RF rps 5"
bad rateBothKeys    $RF "'rpm'"    s $RF rpm 5
bad rpmWord         $RF "rpm"      "r $RF omega; s $RF rpm fast"
bad omegaWithUnit   $RF "'omega'"  s $RF omega "'2 rpm'"
bad axisZero        $RF "'axis'"   s $RF axis "'(0 0 0)'"
bad axisMissing     $RF "'axis'"   r $RF axis
bad originMissing   $RF "'origin'" r $RF origin

echo "--- solver controls ($CD)"
bad maxCoAbortZero  $CD "'maxCoAbort'" s $CD maxCoAbort 0
bad maxCoAbortNegative $CD "'maxCoAbort'" s $CD maxCoAbort -5
bad progressZero    $CD "'progressInterval'" s $CD progressInterval 0
# validated in createFields.H, before the first time step
bad fluxReconstructionFoo system/fvSolution "fluxReconstruction" \
    s system/fvSolution PIMPLE/fluxReconstruction foo

echo "--- makeDrumCase"
makeDrum existing --end-time 0.01
existingSum=$(caseSum existing)
nGen=0
# badGen NAME OPTION-NAME OPTIONS...: the generator must refuse
badGen()
{
    local name="$1" opt="$2"
    shift 2
    local log="log.gen.$name"
    if makeDrumCase --2d --n-across 20 "$@" "gen.$name" > "$log" 2>&1
    then
        fail "makeDrumCase $* accepted"
    fi
    grep -q "makeDrumCase: error: .*$opt" "$log" \
        || { cat "$log"; fail "makeDrumCase $*: no error naming $opt"; }
    [ ! -e "gen.$name" ] || fail "makeDrumCase $*: wrote gen.$name"
    # the same on an existing case with --force: untouched
    if makeDrumCase --2d --n-across 20 "$@" --force existing > "$log.force" 2>&1
    then
        fail "makeDrumCase $* --force accepted"
    fi
    [ "$(caseSum existing)" = "$existingSum" ] \
        || fail "makeDrumCase $* --force changed the existing case"
    nGen=$((nGen + 1))
    printf 'ok: %-28s %-45s -> %s\n' "$name" "makeDrumCase $*" \
        "$(grep -m1 "makeDrumCase: error" "$log" | cut -c1-150)"
}
badGen WZero         "--W"  --W 0
badGen WNegative     "--W"  --W -0.05
badGen fillZero      "--fill" --fill 0
badGen fillOne       "--fill" --fill 1
badGen fillAbove     "--fill" --fill 1.2
badGen fillNegative  "--fill" --fill -0.5
badGen fillTooSmall  "--n-across" --fill 0.02
badGen fillTooLarge  "--n-across" --fill 0.98
badGen nAcrossCoarse "--n-across" --n-across 6
badGen betaAbove     "--beta" --beta 1.5
badGen slipNegative  "--slip-length" --slip-length=-1e-3

echo "bad input: $nBad solver variants and $nGen generator calls refused as required"

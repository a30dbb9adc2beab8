#!/usr/bin/env bash
# Short bics pair studies, one per CASE; every check fails the test by its exit status.
#   pair_short.sh BICS MPIEXEC SOURCE_DIR CASE
#   CASE: unbounded, periodic, default-box, load-upsample, rigid, skalak, mean-rule, volume-correction
set -euo pipefail
bics=$1
case=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { [ -f log ] && cat log; echo "FAILED ($case): $*"; exit 1; }
run() { "$bics" pair -o out "$@" > log 2>&1 || fail "bics pair $* exited with status $?"; }
# the table's row for W = 3: W, dZ0, dZ0/W, ... (pair.csv)
row() { awk -F, '$1 == 3' out/pair.csv; }
in_range() {  # in_range VALUE LO HI WHAT
  awk -v v="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(v + 0 >= lo && v + 0 <= hi) }' || fail "$4 = $1 not in [$2, $3]"
}
case "$case" in
  unbounded)
    run --gaps 3 --box none --t-max 0.3 --rule range --window 0.1
    [ -s out/orbit-W3.00.csv ] || fail "no orbit file"
    grep -Eq "W = 3 R: dZ0 = 3[.][0-9]+ R = 1[.]2[0-9]+ W [+]- 0[.][0-9]+ W, dX0 = [+]0[.]05[0-9]* R after 0[.]3 strain units [(]NOT stationary[)]" log ||
      fail "the summary line"
    row | grep -q ',no,[0-9.e-]*$' || fail "pair.csv says the pair is not stationary"
    in_range "$(row | cut -d, -f3)" 1.2 1.3 "dZ0/W" ;;
  periodic)
    run --gaps 3 --box 9,16 --t-max 0.3 --rule range --window 0.1
    grep -q 'wall_smooth = "table"' out/scene-W3.00.toml || fail "a box 9 x 16 keeps the table"
    in_range "$(row | cut -d, -f3)" 1.2 1.3 "dZ0/W" ;;
  default-box)
    # the paper's box by default, and in it the smooth wall part by its Ewald-type split
    run --gaps 3 --p 4 --t-max 0.3 --rule range --window 0.1
    grep -q 'box = \[18, 36\]' out/scene-W3.00.toml || fail "the default box is 18 x 36"
    grep -q 'wall_smooth = "spectral"' out/scene-W3.00.toml || fail "the default box uses the spectral smooth part"
    grep -q 'bending = 0.0024' out/scene-W3.00.toml || fail "capsules have the paper's bending modulus by default"
    grep -q 'load_upsample = 4' out/scene-W3.00.toml || fail "the membrane loads on 4p by default"
    in_range "$(row | cut -d, -f3)" 1.2 1.3 "dZ0/W" ;;
  rigid)
    run --model rigid --p 4 --gaps 3 --integrator heun --dt 0.1 --t-max 0.3 --rule range --window 0.1
    grep -Eq "W = 3 R: dZ0 = 3[.][0-9]+ R" log || fail "the summary line"
    in_range "$(row | cut -d, -f3)" 1.2 1.3 "dZ0/W" ;;
  skalak)
    run --gaps 3 --law skalak --integrator ros2 --dt 0.02 --t-max 0.3 --rule range --window 0.1
    grep -Eq "W = 3 R: dZ0 = 3[.][0-9]+ R = 1[.]2[0-9]+ W [+]- 0[.][0-9]+ W, dX0 = [+]0[.]05[0-9]* R after 0[.]3 strain units" log ||
      fail "the summary line"
    in_range "$(row | cut -d, -f3)" 1.2 1.3 "dZ0/W" ;;
  load-upsample)
    # the membrane loads on the grid of order 3p, written into the gap's scene; out of range refused
    run --gaps 3 --p 4 --load-upsample 3 --t-max 0.3 --rule range --window 0.1
    grep -q 'load_upsample = 3' out/scene-W3.00.toml || fail "the scene has load_upsample = 3"
    in_range "$(row | cut -d, -f3)" 1.2 1.3 "dZ0/W"
    set +e
    "$bics" pair -o refused --gaps 3 --load-upsample 9 > log 2>&1
    rc=$?
    set -e
    [ $rc -eq 1 ] || fail "--load-upsample 9 exited with $rc, not 1"
    grep -q "load-upsample: takes a whole number in \[1, 8\]" log || fail "the message names the option and its range"
    [ ! -e refused ] || fail "a refused command wrote refused/" ;;
  mean-rule)
    run --gaps 3 --t-max 0.5 --window 0.2 --rule mean
    grep -q "means over the last 0.2" log || fail "the mean rule is named"
    in_range "$(row | cut -d, -f3)" 1.2 1.3 "dZ0/W" ;;
  volume-correction)
    # the cells' volumes restored whenever |dV/V0| passes 1e-5 (uncorrected: 3e-5 by t = 0.5)
    run --gaps 3 --p 4 --t-max 0.5 --rule range --window 0.2 --volume-correction 1e-5
    grep -Eq "volume error up to [0-9.]+e-06 [(][1-9][0-9]* corrections[)]" log || fail "the corrections are reported"
    awk -F, 'NR > 1 && ($4 > 1.2e-5 || $4 < -1.2e-5) { exit 1 }' out/orbit-W3.00.csv || fail "a volume error above 1.2e-5" ;;
  *) fail "unknown case" ;;
esac
echo "pair_short $case: all checks passed"

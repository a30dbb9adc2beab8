#!/usr/bin/env bash
# bics pair continued: a gap stopped by --max-steps (or interrupted) continues from its saved
# state (also on another number of ranks), a gap reported as not stationary continues when --t-max
# is raised, and both give the orbit and table row of the uninterrupted run; a saved state is
# refused, with nothing written, when the command's options differ from those that started it.
#   pair_resume.sh BICS MPIEXEC
set -euo pipefail
bics=$1
mpiexec=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAILED: $*"; exit 1; }
opts="--gaps 3 --p 4 --box none --rule range --window 0.5"

"$bics" pair -o full $opts --t-max 1.6 > full.log 2>&1 || { cat full.log; fail "the uninterrupted study"; }
for f in pair.csv orbit-W3.00.csv scene-W3.00.toml state-W3.00.h5; do [ -s "full/$f" ] || fail "full/$f missing"; done
[ "$(wc -l < full/orbit-W3.00.csv)" -eq 18 ] || fail "the orbit has a header and rows t = 0, 0.1, ..., 1.6"
head -1 full/orbit-W3.00.csv | grep -qx "t,dX,dZ,volume_error,area_error" || fail "the orbit's columns"
awk -F, 'NR > 2 && !($4 > 0 && $4 < 1e-3 && $5 > 0 && $5 < 0.05) { exit 1 }' full/orbit-W3.00.csv || fail "the orbit's volume and area errors"
grep -q "volume error up to [0-9.]*e-0[4-9]" full.log || { cat full.log; fail "the console line gives the largest volume error"; }
"$bics" check full/scene-W3.00.toml > check.log 2>&1 || { cat check.log; fail "the gap's scene is a valid bics scene"; }

"$bics" pair -o part $opts --t-max 1.2 --max-steps 23 > p1.log 2>&1 || { cat p1.log; fail "the stopped study"; }
grep -q "stopped after 23 steps at W = 3 R, t = 0.46" p1.log || { cat p1.log; fail "the stop names its step and time"; }
[ "$(wc -l < part/pair.csv)" -eq 1 ] || fail "a stopped gap has no table row"
[ -s part/state-W3.00.h5 ] || fail "a stopped gap saves its state"

sum() { find part -type f -exec md5sum {} + | sort; }
before=$(sum)
if "$bics" pair -o part $opts --t-max 1.2 --dt 0.01 > p2.log 2>&1; then fail "a saved state was continued with another dt"; fi
grep -q "unfinished W = 3.00 run with other options" p2.log || { cat p2.log; fail "the refusal names the gap and the cause"; }
[ "$before" = "$(sum)" ] || fail "the refused command wrote something"

"$mpiexec" -n 2 --oversubscribe "$bics" pair -o part $opts --t-max 1.2 > p3.log 2>&1 || { cat p3.log; fail "continued at np = 2"; }
grep -q "continuing from part/state-W3.00.h5 at t = 0.46" p3.log || { cat p3.log; fail "the continuation is announced"; }
grep -q "^3,.*,1.2,.*,no,[0-9.e-]*$" part/pair.csv || { cat part/pair.csv; fail "the gap ends at t = 1.2, not stationary"; }
"$bics" pair -o part $opts --t-max 1.6 > p4.log 2>&1 || { cat p4.log; fail "continued with a raised --t-max"; }
grep -q "continuing from part/state-W3.00.h5 at t = 1.2" p4.log || { cat p4.log; fail "a not stationary gap is continued"; }
[ "$(wc -l < part/pair.csv)" -eq 2 ] || { cat part/pair.csv; fail "the continued gap's row replaces the old one"; }

# the same orbit as the uninterrupted run (to round-off: the np = 2 part sums in another order)
paste -d, full/orbit-W3.00.csv part/orbit-W3.00.csv | awk -F, '
  NR == 1 { next }
  { n++; h = NF / 2; for (k = 1; k <= h; k++) { d = $k - $(k + h); if (d < 0) d = -d; if (d > 1e-9) bad = 1 } }
  END { exit !(n == 17 && !bad) }' || fail "the continued orbit differs from the uninterrupted one"
cut -d, -f1-6,8 full/pair.csv > a.csv
cut -d, -f1-6,8 part/pair.csv > b.csv
diff a.csv b.csv > diff.log || { cat diff.log; fail "the continued gap's row differs from the uninterrupted one's"; }

# the default rule (fit): its estimate and error bar continue as if uninterrupted. Started near
# its distance, the pair's dZ stays within a quarter of the accuracy (1 %) over the windows, so
# with a short fit window the first estimate (at t = 4: 2.5 windows of orbit and the estimate half
# a window before) is the answer.
fopts="--gaps 3 --p 4 --box none --dz0 1.87 --dx0 0.006 --fit-window 1 --t-max 6"
"$bics" pair -o ffull $fopts > f1.log 2>&1 || { cat f1.log; fail "the uninterrupted fit-rule study"; }
grep -Eq "^3,[0-9.]+,[0-9.]+,[-0-9.e]+,-?1,4,[0-9.]+,yes,0[.][0-9]+$" ffull/pair.csv ||
  { cat ffull/pair.csv; fail "the fit rule stops at t = 4 with an error bar"; }
grep -Eq "dZ0 = [0-9.]+ R = [0-9.]+ W [+]- 0[.][0-9]+ W, .* after 4 strain units [(]stationary[)]" f1.log ||
  { cat f1.log; fail "the summary line gives the error bar"; }
"$bics" pair -o fpart $fopts --max-steps 130 > f2.log 2>&1 || { cat f2.log; fail "the stopped fit-rule study"; }
"$bics" pair -o fpart $fopts > f3.log 2>&1 || { cat f3.log; fail "the continued fit-rule study"; }
cut -d, -f1-6,8,9 ffull/pair.csv > a.csv
cut -d, -f1-6,8,9 fpart/pair.csv > b.csv
diff a.csv b.csv > diff.log || { cat diff.log; fail "the continued fit-rule row differs from the uninterrupted one's"; }
# a stationary gap whose row is missing (a run stopped after saving its state at the strain unit
# where the rule was then asked) is judged where its state is, and its row written, without a
# step more
head -1 ffull/pair.csv > lost.csv && mv lost.csv ffull/pair.csv
"$bics" pair -o ffull $fopts > f4.log 2>&1 || { cat f4.log; fail "the gap whose row was lost"; }
grep -q "continuing from ffull/state-W3.00.h5 at t = 4$" f4.log || { cat f4.log; fail "it continues from the state at t = 4"; }
cut -d, -f1-6,8,9 ffull/pair.csv > c.csv
diff a.csv c.csv > diff.log || { cat diff.log; fail "the rewritten row differs from the one that was lost"; }

# two gaps not stationary by --t-max, continued by one command with a raised --t-max: the second
# gap's continuation rewrites the table, which keeps the first gap's new row
mopts="--gaps 3,3.5 --p 4 --box none --rule range --window 0.1"
"$bics" pair -o two $mopts --t-max 0.3 > m1.log 2>&1 || { cat m1.log; fail "the two-gap study"; }
[ "$(grep -c ',no,' two/pair.csv)" -eq 2 ] || { cat two/pair.csv; fail "both gaps not stationary at t = 0.3"; }
"$bics" pair -o two $mopts --t-max 0.6 > m2.log 2>&1 || { cat m2.log; fail "the two gaps continued"; }
[ "$(wc -l < two/pair.csv)" -eq 3 ] || { cat two/pair.csv; fail "the table keeps a row for each of the two gaps"; }
grep -q '^3,.*,0.6,' two/pair.csv && grep -q '^3.5,.*,0.6,' two/pair.csv ||
  { cat two/pair.csv; fail "both rows are those of the continued runs (to t = 0.6)"; }
[ ! -e two/pair.csv.tmp ] || fail "the table's temporary file is left behind"
echo "pair_resume: all checks passed"

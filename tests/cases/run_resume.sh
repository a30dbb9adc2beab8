#!/usr/bin/env bash
# bics run end to end: output files, no overwrite of a finished run, --resume (on another number of
# ranks) giving the same results as the uninterrupted run, and bad input writing nothing.
#   run_resume.sh BICS MPIEXEC
set -euo pipefail
bics=$1
mpiexec=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cat > pair.toml <<'TOML'
[[cell]]
model = "drop"
Ca = 0.1
center = [0.5, 0.0, -1.3]
[[cell]]
model = "capsule"
law = "neo-hookean"
Ca = 0.2
center = [-0.5, 0.0, 1.3]
[numerics]
p = 6
dt = 0.01
t_end = 0.3
[output]
every = 0.05
checkpoint_every = 0.1
surfaces_every = 0.1
TOML
fail() { echo "FAILED: $*"; exit 1; }

"$bics" run pair.toml -o full > full.log 2>&1 || { cat full.log; fail "the uninterrupted run"; }
for f in summary.json diagnostics.csv; do [ -s "full/$f" ] || fail "full/$f missing"; done
[ "$(ls full/checkpoint-*.h5 | wc -l)" -eq 2 ] || fail "the last two checkpoints are kept"
[ "$(wc -l < full/diagnostics.csv)" -eq 8 ] || fail "diagnostics.csv has a header and 7 rows (t = 0 ... 0.3)"
head -1 full/diagnostics.csv | grep -q ",dX,dY,dZ,gap$" || fail "a two-cell run writes dX, dY, dZ and the gap"
# the cells start 0.62715 apart (a unit sphere and the capsule's prolate spheroid, semi-axes
# 0.90406, 1.19904, pointing at it: found by a search along the meridian) and approach
awk -F, 'NR == 2 && ($NF < 0.62705 || $NF > 0.62725) { exit 1 } NR > 2 && !($NF > 0.4 && $NF < 0.6272) { exit 1 }' full/diagnostics.csv || fail "the gap of the two cells is in the last column"
grep -q '"cells"' full/summary.json || fail "summary.json lists the cells"
for f in run.h5 run.xmf; do [ -s "full/$f" ] || fail "full/$f missing"; done
[ "$(grep -c '<Time Value=' full/run.xmf)" -eq 4 ] || fail "run.xmf lists the frames t = 0, 0.1, 0.2, 0.3"
[ "$(grep -c 'run.h5:/frames/' full/run.xmf)" -eq 8 ] || fail "run.xmf points at both cells of every frame, relative to run.h5"

if "$bics" run pair.toml -o full > again.log 2>&1; then fail "a finished run was overwritten"; fi
grep -q "finished run" again.log || fail "the refusal names the finished run"

"$bics" run pair.toml -o part --max-steps 13 > part1.log 2>&1 || { cat part1.log; fail "the interrupted run"; }
[ ! -e part/summary.json ] || fail "an interrupted run has no summary"
if "$bics" run pair.toml -o part > part2.log 2>&1; then fail "an unfinished run was restarted silently"; fi
"$mpiexec" -n 2 --oversubscribe "$bics" run pair.toml -o part --resume > part3.log 2>&1 || { cat part3.log; fail "resume at np = 2"; }
diff full/diagnostics.csv part/diagnostics.csv > diff.log || { cat diff.log; fail "resumed run differs from the uninterrupted one"; }
diff full/run.xmf part/run.xmf > diffx.log || { cat diffx.log; fail "the resumed run.xmf differs from the uninterrupted one"; }

printf '[[cell]]\nmodel = "capsule"\nCa = 0.1\nshape = 3\n' > bad.toml
if "$bics" run bad.toml -o badout > bad.log 2>&1; then fail "a bad scene was accepted"; fi
grep -q "bad.toml:4: \[\[cell\]\] shape: unknown key" bad.log || { cat bad.log; fail "the message names file, line and key"; }
[ ! -e badout ] || fail "a bad scene wrote output"
echo "run_resume: all checks passed"

#!/usr/bin/env bash
# bics run --from: a new run from another run's checkpoint, at the same or another resolution,
# continues that run (same p: the same rows; p 6 -> 8: the same cells),
# and bad uses are refused with nothing written; two checkpoints are kept unless [output]
# checkpoints_kept says otherwise (0: all).
#   run_from.sh BICS
set -euo pipefail
bics=$1
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
cd "$work"
scene() {  # scene P T_END
  cat <<TOML
[[cell]]
model = "capsule"
law = "neo-hookean"
Ca = 0.2
center = [0.0, 0.0, -1.3]
[[cell]]
model = "capsule"
law = "neo-hookean"
Ca = 0.2
center = [0.3, 0.0, 1.3]
[numerics]
p = $1
dt = 0.01
t_end = $2
[output]
every = 0.05
checkpoint_every = 0.1
surfaces = false
TOML
}
fail() { echo "FAILED: $*"; exit 1; }
scene 6 0.3 > p6.toml
scene 8 0.3 > p8.toml
scene 6 0.2 > short.toml
printf '[[cell]]\nmodel = "capsule"\nCa = 0.2\n[numerics]\np = 6\ndt = 0.01\nt_end = 0.3\n' > one.toml

"$bics" run p6.toml -o full > full.log 2>&1 || { cat full.log; fail "the uninterrupted run"; }
ck=full/checkpoint-000000020.h5
[ -s $ck ] || fail "the run keeps its checkpoint at t = 0.2"
[ "$(ls full/checkpoint-*.h5 | wc -l)" -eq 2 ] || fail "the run keeps its newest two checkpoints"
sed 's/^checkpoint_every = 0.1/checkpoint_every = 0.1\ncheckpoints_kept = 0/' p6.toml > all.toml
"$bics" run all.toml -o all > all.log 2>&1 || { cat all.log; fail "the run that keeps all checkpoints"; }
[ "$(ls all/checkpoint-*.h5 | wc -l)" -eq 3 ] || fail "checkpoints_kept = 0 keeps every checkpoint (t = 0.1, 0.2, 0.3)"
cmp <(tail -n 1 full/diagnostics.csv) <(tail -n 1 all/diagnostics.csv) || fail "keeping checkpoints changed the run"

# same p: the rows after the checkpoint are the uninterrupted run's
"$bics" run p6.toml -o same --from $ck > same.log 2>&1 || { cat same.log; fail "--from at the same p"; }
grep -q "starting from $ck at t = 0.2: shapes of order 6 as they are" same.log || { cat same.log; fail "the note on stderr"; }
[ "$(wc -l < same/diagnostics.csv)" -eq 4 ] || fail "the new run's rows are t = 0.2, 0.25, 0.3"
diff <(tail -n 2 full/diagnostics.csv) <(tail -n 2 same/diagnostics.csv) > d1.log || { cat d1.log; fail "rows after the checkpoint differ"; }
# the first row: the checkpoint's state (positions, volume errors against the first run's start)
diff <(sed -n 6p full/diagnostics.csv | cut -d, -f1,5-7,13-17,23) <(sed -n 2p same/diagnostics.csv | cut -d, -f1,5-7,13-17,23) > d2.log ||
  { cat d2.log; fail "the first row is not the checkpoint's state"; }

# p = 6 -> 8: padded exactly, so the first row's centroids agree to the difference of the two grids'
# quadratures of the same surface (1e-8 here), and it runs on
"$bics" run p8.toml -o finer --from $ck > finer.log 2>&1 || { cat finer.log; fail "--from at a higher p"; }
grep -q "shapes of order 6 padded to p = 8" finer.log || { cat finer.log; fail "the note names the padding"; }
paste -d, <(sed -n 6p full/diagnostics.csv) <(sed -n 2p finer/diagnostics.csv) | awk -F, -v n="$(head -1 full/diagnostics.csv | tr ',' '\n' | wc -l)" '
  { for (c = 5; c <= 7; ++c) { d = $c - $(c + n); if (d < 0) d = -d; if (d > 1e-6) exit 1 } }' || fail "the padded shapes moved the centroids"
[ "$(tail -n 1 finer/diagnostics.csv | cut -d, -f1)" = "0.3" ] || fail "the finer run reaches t_end"

# refusals, nothing written
if "$bics" run one.toml -o bad1 --from $ck > bad1.log 2>&1; then fail "a checkpoint of other cells was accepted"; fi
grep -q "holds 2 cells, the scene 1" bad1.log || { cat bad1.log; fail "the cell-count message"; }
if "$bics" run short.toml -o bad2 --from full/checkpoint-000000030.h5 > bad2.log 2>&1; then fail "a checkpoint at t_end was accepted"; fi
grep -q "raise t_end" bad2.log || { cat bad2.log; fail "the t_end message"; }
if "$bics" run p6.toml -o bad3 --from nosuch.h5 > bad3.log 2>&1; then fail "a missing checkpoint was accepted"; fi
grep -q "no checkpoint file 'nosuch.h5'" bad3.log || { cat bad3.log; fail "the missing-file message"; }
if "$bics" run p6.toml -o full --overwrite --from $ck > bad4.log 2>&1; then fail "--from its own output directory was accepted"; fi
grep -q "lies in the output directory" bad4.log || { cat bad4.log; fail "the same-directory message"; }
[ -s $ck ] || fail "the refused run removed the checkpoint"
if "$bics" run p6.toml -o same --resume --from $ck > bad5.log 2>&1; then fail "--resume with --from was accepted"; fi
grep -q "exclude each other" bad5.log || { cat bad5.log; fail "the --resume/--from message"; }
for d in bad1 bad2 bad3; do [ ! -e $d ] || fail "a refused run wrote $d"; done
# a semi-implicit run from the checkpoint: its rows count the GMRES iterations of its steps
sed 's/^dt = 0.01/integrator = "ros2"\ndt = 0.01/; s/^t_end = 0.3/t_end = 0.25/' p6.toml > ros2.toml
"$bics" run ros2.toml -o implicit --from $ck > implicit.log 2>&1 || { cat implicit.log; fail "a semi-implicit run --from"; }
awk -F, 'NR > 2 && !($4 > 0) { exit 1 }' implicit/diagnostics.csv || fail "gmres_iterations counts the semi-implicit steps' iterations"
echo "run_from: all checks passed"

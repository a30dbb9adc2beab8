#!/usr/bin/env bash
# bics accuracy wall-grid at p = 6: the smooth wall part on coarser target grids changes the
# velocities less the finer the grid (q = 5 < q = 4 < q = 3), and the cells' mean velocities by
# about 7.5e-7 at q = 4 (the sources stay on the order-p grid; docs/walls.md): asserted as bounds.
#   accuracy_wall_grid.sh BICS MPIEXEC SOURCE_DIR
set -euo pipefail
bics=$1
out=$("$bics" accuracy wall-grid --csv --pmax 6)
err() { printf '%s\n' "$out" | awk -F, -v q="$1" -v k="$2" '$1 == "wall-grid:p=6" && $2 == k && $3 == q { print $5 }'; }
fail() { printf '%s\n' "$out"; echo "FAILED: $*"; exit 1; }
check() {  # check VALUE LO HI WHAT
  awk -v v="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(v != "" && v + 0 >= lo && v + 0 <= hi) }' || fail "$4 = '$1' not in [$2, $3]"
}
check "$(err 6 velocity)" 0 0 "the change at q = p"
check "$(err 4 cell-mean)" 1e-7 5e-6 "the cells' mean-velocity change at q = 4"
v5=$(err 5 velocity) v4=$(err 4 velocity) v3=$(err 3 velocity)
check "$v5" 1e-6 "$v4" "the velocity change at q = 5 (below q = 4's)"
check "$v4" "$v5" "$v3" "the velocity change at q = 4 (between q = 5's and q = 3's)"
check "$(err 6 no-walls)" 0.1 1 "the walls' own effect on the velocities"
echo "accuracy_wall_grid: all checks passed"

#!/usr/bin/env bash
# bics probe on a saved pair state (data/states/pair-skalak-2.9): the flow at the pair's centre
# vanishes along x and z and across y (the pair is symmetric under a half turn about y and a
# mirror in y), the flow beside a cell does not; probes into a cell or a wall are refused with the
# reason and nothing written. --cell-velocities on the same state: the two cells move oppositely
# (the half turn), unloaded cells follow the shear, and the parts due to each cell's loads add up to
# the whole (V = V[cells 1] + V[cells 2] - V[none]); options that do not go with it are refused.
#   probe.sh BICS MPIEXEC SOURCE_DIR
set -euo pipefail
bics=$1
state=$3/data/states/pair-skalak-2.9
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bics" probe "$state/scene-W2.90.toml" --state "$state/state-W2.90.h5" --at 0,0,0 --line 0,0,4.5:0,0,5.5:3 --radius 0.5 -o "$work/p.csv"
[ "$(wc -l < "$work/p.csv")" -eq 5 ] || { echo "probe: expected a header and 4 rows"; exit 1; }
awk -F, 'NR == 2 { if (($4 < 0 ? -$4 : $4) > 1e-7 || ($5 < 0 ? -$5 : $5) > 1e-9 || ($6 < 0 ? -$6 : $6) > 1e-7) { print "probe: flow at the centre " $4, $5, $6; exit 1 } }
         NR == 3 { if ($4 < 1e-2) { print "probe: no normal flow beside the cell: " $4; exit 1 } }' "$work/p.csv"
for bad in "--at 0,0,2.5" "--at 0.6,0,0 --radius 1" "--line 0,0:1,1:3"; do
  if "$bics" probe "$state/scene-W2.90.toml" $bad -o "$work/bad.csv" 2> "$work/err"; then echo "probe: '$bad' accepted"; exit 1; fi
  grep -Eq "reaches cell 2|crosses a wall|--line takes" "$work/err" || { echo "probe: '$bad': unclear message"; cat "$work/err"; exit 1; }
  [ ! -e "$work/bad.csv" ] || { echo "probe: '$bad' wrote a file"; exit 1; }
done
sc=$state/scene-W2.90.toml st=$state/state-W2.90.h5
for c in all 1 2 none; do
  opt=(); [ "$c" = all ] || opt=(--cells "$c")
  "$bics" probe "$sc" --state "$st" --cell-velocities "${opt[@]}" -o "$work/v-$c.csv"
  [ "$(wc -l < "$work/v-$c.csv")" -eq 3 ] || { echo "probe: --cell-velocities $c: expected a header and 2 rows"; exit 1; }
done
paste -d, "$work/v-all.csv" "$work/v-1.csv" "$work/v-2.csv" "$work/v-none.csv" | awk -F, '
  function abs(v) { return v < 0 ? -v : v }
  NR == 1 { next }
  { for (k = 5; k <= 7; ++k) { s = $(k + 7) + $(k + 14) - $(k + 21)
      if (abs($k - s) > 1e-12) { print "probe: cell " $1 " velocity " k - 4 ": parts add to " s ", whole " $k; bad = 1 } }
    if (abs($28 - $23) > 1e-12 || abs($26) > 1e-12) { print "probe: unloaded cell " $1 " does not follow the shear"; bad = 1 }
    vx[NR] = $5; vz[NR] = $7; px[NR] = $12 }
  END { if (abs(vx[2] + vx[3]) > 1e-9 || abs(vz[2] + vz[3]) > 1e-9) { print "probe: the cells do not move oppositely"; bad = 1 }
        if (abs(px[3]) < 1e-5) { print "probe: no push of cell 1 on cell 2"; bad = 1 }
        exit bad }'
for bad in "--cell-velocities --at 0,0,0" "--cell-velocities --radius 0.5" "--at 0,0,0 --cells none" "--cell-velocities --cells 3"; do
  if "$bics" probe "$sc" --state "$st" $bad -o "$work/bad.csv" 2> "$work/err"; then echo "probe: '$bad' accepted"; exit 1; fi
  grep -Eq "leave out --at|meant for --cell-velocities|the scene has 2 cells" "$work/err" || { echo "probe: '$bad': unclear message"; cat "$work/err"; exit 1; }
  [ ! -e "$work/bad.csv" ] || { echo "probe: '$bad' wrote a file"; exit 1; }
done
echo "probe: all checks passed"

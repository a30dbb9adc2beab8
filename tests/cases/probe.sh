#!/usr/bin/env bash
# bics probe on a saved pair state (data/states/pair-skalak-2.9): the flow at the pair's centre
# vanishes along x and z and across y (the pair is symmetric under a half turn about y and a
# mirror in y), the flow beside a cell does not; probes into a cell or a wall are refused with the
# reason and nothing written.
#   probe.sh BICS SOURCE_DIR
set -euo pipefail
bics=$1
state=$2/data/states/pair-skalak-2.9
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
echo "probe: all checks passed"

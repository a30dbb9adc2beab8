#!/usr/bin/env bash
# Soak test: a scene run for a long time uninterrupted, and again in segments, each one stopped by
# --max-steps and continued with --resume; the two diagnostics.csv must be identical, and the peak
# resident memory of each segment is reported (it must not grow from segment to segment).
#   scripts/soak.sh SCENE SEGMENTS STEPS_PER_SEGMENT OUT_DIR
# Runs the two in parallel (two cores). Prints one line per segment: segment, t, peak RSS (MB).
set -euo pipefail
cd "$(dirname "$0")/.."
scene=$1 segments=$2 steps=$3 out=$4
bics=build/release/bics
mkdir -p "$out"
rss() { /usr/bin/time -f "%M" -o "$1" "${@:2}"; }
( rss "$out/full.rss" "$bics" run "$scene" -o "$out/full" --overwrite > "$out/full.log" 2>&1 ) &
full=$!
rss "$out/seg1.rss" "$bics" run "$scene" -o "$out/parts" --overwrite --max-steps "$steps" > "$out/seg1.log" 2>&1
for k in $(seq 2 "$segments"); do
  rss "$out/seg$k.rss" "$bics" run "$scene" -o "$out/parts" --resume --max-steps "$steps" > "$out/seg$k.log" 2>&1
done
[ -e "$out/parts/summary.json" ] || "$bics" run "$scene" -o "$out/parts" --resume > "$out/seg-last.log" 2>&1
wait $full
echo "segment,t,peak_rss_MB"
for k in $(seq 1 "$segments"); do
  t=$(grep -o "at t = [0-9.e+-]*" "$out/seg$k.log" | tail -1 | cut -d' ' -f4)
  echo "$k,${t:-end},$(awk '{ printf "%.1f", $1 / 1024 }' "$out/seg$k.rss")"
done
echo "uninterrupted,end,$(awk '{ printf "%.1f", $1 / 1024 }' "$out/full.rss")"
if diff -q "$out/full/diagnostics.csv" "$out/parts/diagnostics.csv" > /dev/null; then
  echo "soak: the segmented run's diagnostics.csv equals the uninterrupted run's ($(($(wc -l < "$out/full/diagnostics.csv") - 1)) rows)"
else
  echo "soak: FAILED: the diagnostics differ"; exit 1
fi

#!/usr/bin/env bash
# A run killed with SIGKILL at random moments and resumed each time ends with the same
# diagnostics.csv and run.xmf as the uninterrupted run: checkpoints, diagnostics, surfaces and
# summary are written so that an interruption anywhere leaves a resumable directory.
#   kill_resume.sh BICS MPIEXEC SOURCE_DIR [KILLS]
set -euo pipefail
bics=$1
kills_wanted=${4:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cat > scene.toml <<'TOML'
[[cell]]
model = "capsule"
law = "neo-hookean"
Ca = 0.2
center = [0.0, 0.0, -1.3]
[[cell]]
model = "drop"
Ca = 0.1
center = [0.3, 0.0, 1.3]
[numerics]
p = 4
dt = 0.01
t_end = 1.0
[output]
every = 0.02
checkpoint_every = 0.02
surfaces_every = 0.04
TOML
fail() { echo "FAILED: $*"; exit 1; }
start=$(date +%s.%N)
"$bics" run scene.toml -o full > full.log 2>&1 || { cat full.log; fail "the uninterrupted run"; }
seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
# rounds of a run from scratch, killed at random moments within the run's own length and resumed
# until it finishes; rounds go on until KILLS kills have landed, each round compared with the
# uninterrupted run
RANDOM=20261221
kills=0 resumes=0 attempts=0 rounds=0
while [ "$kills" -lt "$kills_wanted" ]; do
  rounds=$((rounds + 1))
  rm -rf part
  while [ ! -e part/summary.json ]; do
    attempts=$((attempts + 1))
    [ "$attempts" -le 300 ] || fail "no end after 300 attempts ($kills kills)"
    if ls part/checkpoint-*.h5 > /dev/null 2>&1; then how=--resume; resumes=$((resumes + 1)); else how=--overwrite; fi
    "$bics" run scene.toml -o part $how > "log$attempts" 2>&1 &
    pid=$!
    sleep "$(awk -v s="$seconds" -v r=$RANDOM 'BEGIN { print s * (0.02 + 0.6 * r / 32767) }')"
    if kill -9 "$pid" 2> /dev/null; then kills=$((kills + 1)); fi
    wait "$pid" 2> /dev/null || true
    grep -q "internal error" "log$attempts" && { cat "log$attempts"; fail "an internal error after a kill"; }
    [ "$kills" -lt 1000 ]
  done
  diff full/diagnostics.csv part/diagnostics.csv > diff.log || { head diff.log; fail "round $rounds: the killed and resumed run's diagnostics differ"; }
  diff full/run.xmf part/run.xmf > diffx.log || { head diffx.log; fail "round $rounds: the killed and resumed run's run.xmf differs"; }
done
[ "$resumes" -gt 0 ] || fail "no kill landed after a checkpoint"
echo "kill_resume: $kills kills, $resumes resumes in $rounds rounds, nothing lost: all checks passed"

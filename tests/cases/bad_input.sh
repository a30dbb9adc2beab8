#!/usr/bin/env bash
# Mistakes a user makes, each refused with a message that names the problem and the fix, exit
# status 1 and nothing written (or, on resume, nothing changed); and what may change on resume.
#   bad_input.sh BICS MPIEXEC SOURCE_DIR
set -uo pipefail
bics=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fails=0
fail() { echo "FAILED: $*"; fails=$((fails + 1)); }
# refused STATUS REGEX ARGS...: bics ARGS exits with STATUS, its output matches REGEX, and it
# printed no "internal error"
refused() {
  local want=$1 regex=$2
  shift 2
  local out got
  out=$("$bics" "$@" 2>&1)
  got=$?
  out=$(printf '%s' "$out" | tr '\n' ' ')
  if [ "$got" -ne "$want" ] || ! printf '%s\n' "$out" | grep -Eq -- "$regex" || printf '%s' "$out" | grep -q "internal error"; then
    printf '%s\n' "$out" | tail -5
    fail "bics $* (exit $got, expected $want and /$regex/)"
  fi
}
scene() {  # scene CA T_END [extra numerics lines]
  cat <<TOML
[[cell]]
model = "capsule"
law = "neo-hookean"
Ca = $1
center = [0.0, 0.0, -1.3]
[[cell]]
model = "drop"
Ca = 0.1
center = [0.3, 0.0, 1.3]
[numerics]
p = 4
dt = 0.01
t_end = $2
${3:-}
[output]
every = 0.05
checkpoint_every = 0.05
surfaces = false
TOML
}
scene 0.2 0.2 > a.toml

# a single-dash argument that is no PETSc option is refused before anything is written
refused 1 "unknown option '-O'.*bics run --help" run a.toml -O outdir
[ ! -e outdir ] && [ ! -e out ] || fail "-O wrote output"
# a PETSc option that nothing used is an error (a misspelling)
refused 1 "PETSc option -log_veiw was never used" check a.toml -log_veiw
# -o naming a file, an unwritable directory, a path below a file
touch afile
refused 1 "afile: this is a file, not a directory" run a.toml -o afile
refused 1 "cannot create files in /proc" run a.toml -o /proc/bics-out
refused 1 "afile is a file, so the directory cannot be made" run a.toml -o afile/sub
refused 1 "cannot create files in /proc" check a.toml -o /proc/bics-out
# an unwritable kernel cache, in bics check and bics run
printf '[domain]\nwalls = "two"\ngap = 3\n' > w.toml
scene 0.2 0.2 'kernel_cache = "/proc/bics-cache.h5"' | sed 's/\[0.3, 0.0, 1.3\]/[0.0, 0.0, 1.3]/' >> w.toml
refused 1 "kernel_cache = \"/proc/bics-cache.h5\": cannot create files in /proc" check w.toml
refused 1 "kernel_cache = \"/proc/bics-cache.h5\": cannot create files in /proc" run w.toml -o wout
[ ! -e wout ] || fail "a refused kernel cache wrote output"
# --max-steps 0
refused 1 "--max-steps: takes a whole number >= 1" run a.toml -o m0 --max-steps 0
[ ! -e m0 ] || fail "--max-steps 0 wrote output"
# bics pair with a bad option writes nothing
refused 1 "dt" pair -o pairout --gaps 3 --dt -1
[ ! -e pairout ] || fail "bics pair with a bad --dt wrote output"

# --resume compares the scene with the run
"$bics" run a.toml -o r --max-steps 12 > r1.log 2>&1 || { cat r1.log; fail "the first part of the run"; }
cp -r r r.orig
scene 0.25 0.2 > ca.toml
refused 1 "cell1.Ca: the checkpoint has 0.20000000000000001, the scene 0.25" run ca.toml -o r --resume
sed 's/gap = 3/gap = 4/' w.toml > /dev/null
{ sed -n '1,5p' a.toml; printf '[numerics]\np = 4\ndt = 0.01\nt_end = 0.2\n[output]\nevery = 0.05\ncheckpoint_every = 0.05\nsurfaces = false\n'; } > one.toml
refused 1 "cells: the checkpoint has 2, the scene 1" run one.toml -o r --resume
scene 0.2 0.2 'integrator = "heun"' > heun.toml
refused 1 "numerics.integrator: the checkpoint has rk4, the scene heun" run heun.toml -o r --resume
diff -r r r.orig > /dev/null || fail "a refused resume changed the run's directory"
# t_end may change on resume, and the note says what may
scene 0.2 0.25 > longer.toml
refused 0 "note: resuming: numerics.t_end" run longer.toml -o r --resume
[ -e r/summary.json ] || fail "the resumed run with a later t_end did not finish"

# the newest checkpoint damaged: resume falls back to the older one and says so, and ends as the
# uninterrupted run
"$bics" run a.toml -o full > full.log 2>&1 || fail "the uninterrupted run"
"$bics" run a.toml -o d --max-steps 12 > d1.log 2>&1 || fail "the interrupted run"
newest=$(ls d/checkpoint-*.h5 | tail -1)
head -c 1000 "$newest" > cut && mv cut "$newest"
refused 0 "is damaged.*passed over" run a.toml -o d --resume
diff full/diagnostics.csv d/diagnostics.csv > /dev/null || fail "resumed from the older checkpoint, the diagnostics differ"
# a checkpoint with a changed byte fails its checksum (or HDF5's own checks)
"$bics" run a.toml -o e --max-steps 12 > e1.log 2>&1 || fail "the interrupted run"
for f in e/checkpoint-*.h5; do
  size=$(stat -c %s "$f")
  printf '\x55' | dd of="$f" bs=1 seek=$((size - 200)) conv=notrunc 2> /dev/null
done
refused 1 "no checkpoint in e can be read.*damaged" run a.toml -o e --resume
# a damaged diagnostics.csv: the line is named
"$bics" run a.toml -o c --max-steps 12 > c1.log 2>&1 || fail "the interrupted run"
sed -i '3s/.*/garbage/' c/diagnostics.csv
refused 1 "diagnostics.csv:3 is damaged" run a.toml -o c --resume

# --from: a changed cell parameter only with --allow-changed, and then in summary.json
ck=$(ls r/checkpoint-*.h5 | tail -1)
scene 0.25 0.3 > ca3.toml
refused 1 "--from: the scene changes what defined the run.*cell1.Ca.*--allow-changed" run ca3.toml -o f --from "$ck"
[ ! -e f ] || fail "a refused --from wrote output"
refused 0 "note: --from with a changed definition: cell1.Ca" run ca3.toml -o f --from "$ck" --allow-changed cell.Ca
/usr/bin/python3 - f/summary.json <<'PY' || fail "summary.json records the allowed change and the resolved scene as fields"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["allowed_changes"] == ["cell1.Ca: the checkpoint has 0.20000000000000001, the scene 0.25"], s["allowed_changes"]
assert s["from"].endswith(".h5")
r = s["resolved"]
assert r["cells"][0]["Ca"] == 0.25 and r["cells"][1]["model"] == "drop" and r["cells"][1]["center"] == [0.3, 0.0, 1.3], r["cells"]
assert r["numerics"]["p"] == 4 and r["numerics"]["t_end"] == 0.3 and r["domain"]["walls"] == "none"
assert s["units"]["length"].startswith("R") and "SI" not in s["units"]
assert len(s["cells"]) == 2 and s["steps"] == 30
PY
refused 1 "--allow-changed goes with --from" run a.toml -o g --allow-changed cell.Ca
# a scene in physical units: summary.json gives the SI values of the units
printf '[units]\nsystem = "physical"\nradius = 4.0\nviscosity = 1.2\n[flow]\nshear_rate = 100.0\n[[cell]]\nmodel = "drop"\nsurface_tension = 10.0\n[numerics]\np = 4\ndt = 0.0001\nt_end = 0.0003\n[output]\nsurfaces = false\n' > phys.toml
refused 0 "finished" run phys.toml -o phys
/usr/bin/python3 - phys/summary.json <<'PY' || fail "summary.json gives the SI units of a physical scene"
import json, sys
u = json.load(open(sys.argv[1]))["units"]["SI"]
assert abs(u["R_m"] - 4e-6) < 1e-18 and abs(u["time_s"] - 0.01) < 1e-15 and abs(u["stress_Pa"] - 0.12) < 1e-12, u
PY

# a checkpoint that holds a non-finite state: named by its cell's number (from 1) and the cause
if /usr/bin/python3 -c 'import h5py, numpy' 2> /dev/null; then
  mkdir nan && cp "$ck" nan/src.h5
  /usr/bin/python3 - nan/src.h5 nan/bad.h5 <<'PY'
import sys, shutil, h5py, numpy as np
src, dst = sys.argv[1], sys.argv[2]
shutil.copy(src, dst)
with h5py.File(dst, "r+") as f:
    c = f["coefficients"][...]
    n, p = int(f["header"][3]), int(f["header"][4])
    per = 3 * (p + 1) * (p + 2) // 2 * 2
    c[per + 4] = np.nan  # the second cell
    f["coefficients"][...] = c
    h = 1469598103934665603
    data = b"".join(np.asarray(f[k][...], "<f8").tobytes() for k in ("header", "coefficients", "initial_volumes", "initial_areas", "wall_seconds"))
    d = f.attrs["definition"]
    data += (d.decode() if isinstance(d, bytes) else str(d)).encode()
    for b in data:
        h = ((h ^ b) * 1099511628211) % (1 << 64)
    f.attrs.create("checksum", np.bytes_("%016x" % h))
PY
  scene 0.2 0.3 > a3.toml
  refused 1 "not finite \(cell 2 at t = .*already gone unstable" run a3.toml -o nanout --from nan/bad.h5
else
  echo "bad_input: h5py missing, the non-finite checkpoint case is left out"
fi

[ "$fails" -eq 0 ] || { echo "bad_input: $fails check(s) failed"; exit 1; }
echo "bad_input: all checks passed"

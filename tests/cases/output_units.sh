#!/usr/bin/env bash
# [output] units = "physical": diagnostics.csv and run.h5 in um, s and Pa, named in the header and
# the attributes, equal to the reduced run's numbers times R, 1/shear_rate and shear_rate R; a run
# stopped and resumed writes the same file; without [units] physical the key is refused.
#   output_units.sh BICS MPIEXEC SOURCE_DIR
set -euo pipefail
bics=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAILED: $*"; exit 1; }
scene() {  # $1: the [output] units line (or nothing)
  cat <<TOML
[units]
system = "physical"
radius = 3.0
viscosity = 1.2
[flow]
shear_rate = 100.0
[[cell]]
model = "capsule"
law = "neo-hookean"
shear_modulus = 2.0
center = [0.0, 0.0, -3.9]
[[cell]]
model = "capsule"
law = "neo-hookean"
shear_modulus = 2.0
center = [0.9, 0.0, 3.9]
[numerics]
p = 4
dt = 0.0001
t_end = 0.005
[output]
every = 0.001
checkpoint_every = 0.002
surfaces_every = 0.0025
$1
TOML
}
scene 'units = "physical"' > phys.toml
scene '' > reduced.toml
"$bics" run phys.toml -o phys > phys.log 2>&1 || { cat phys.log; fail "the physical-units run"; }
"$bics" run reduced.toml -o reduced > reduced.log 2>&1 || { cat reduced.log; fail "the reduced-units run"; }
head -1 phys/diagnostics.csv | grep -q "^t_s,step,dt_s,gmres_iterations,cell1_x_um,cell1_y_um,cell1_z_um,cell1_vx_um_per_s,.*,cell1_D,cell1_angle,.*,cell1_Sxx_Pa_um3,.*,dX_um,dY_um,dZ_um,gap_um$" \
  || fail "the header names the units: $(head -1 phys/diagnostics.csv)"
# R = 3 um, 1/shear_rate = 0.01 s, shear_rate R = 300 um/s, mu shear_rate R^3 = 0.12 Pa x 27 um^3
/usr/bin/python3 - <<'PY' || fail "the physical numbers are the reduced ones times their units"
import csv
p = list(csv.reader(open("phys/diagnostics.csv"))); r = list(csv.reader(open("reduced/diagnostics.csv")))
assert len(p) == len(r) == 7, (len(p), len(r))
scale = {"": 1, "_um": 3.0, "_s": 0.01, "_um_per_s": 300.0, "_Pa_um3": 0.12 * 27}
for name, rname in zip(p[0], r[0]):
    suffix = name[len(rname):]
    assert name.startswith(rname) and suffix in scale, (name, rname)
    for a, b in zip(p[1:], r[1:]):
        i = p[0].index(name)
        assert abs(float(a[i]) - scale[suffix] * float(b[i])) <= 1e-9 * max(1.0, abs(float(a[i]))), (name, a[i], b[i])
PY
/usr/bin/python3 - <<'PY' || fail "run.h5 in um and s"
import h5py, numpy as np
with h5py.File("phys/run.h5") as f, h5py.File("reduced/run.h5") as g:
    assert f.attrs["length_unit"] == b"um" or f.attrs["length_unit"] == "um", f.attrs["length_unit"]
    for name in f["frames"]:
        assert abs(f["frames"][name].attrs["time"] - 0.01 * g["frames"][name].attrs["time"]) < 1e-15
        assert np.allclose(f["frames"][name]["cell_1"][()], 3.0 * g["frames"][name]["cell_1"][()], rtol=1e-12, atol=1e-12)
PY
# stopped after 25 steps (t = 0.0025 s) and resumed: the same file
"$bics" run phys.toml -o part --max-steps 25 > part.log 2>&1 || { cat part.log; fail "the first part"; }
"$bics" run phys.toml -o part --resume > resume.log 2>&1 || { cat resume.log; fail "the resume"; }
cmp -s part/diagnostics.csv phys/diagnostics.csv || { diff part/diagnostics.csv phys/diagnostics.csv | head; fail "a resumed physical-units run equals the uninterrupted one"; }
cmp -s part/run.xmf phys/run.xmf || fail "the resumed run.xmf equals the uninterrupted one"
# the key needs a scene in physical units
sed -e '/^\[units\]/,/^viscosity/d' -e 's/shear_modulus = 2.0/Ca = 0.2/' -e 's/shear_rate = 100.0/shear_rate = 1.0/' phys.toml > bad.toml
set +e
"$bics" check bad.toml > bad.log 2>&1; rc=$?
set -e
[ "$rc" -eq 1 ] || { cat bad.log; fail "units = physical without [units] physical exits with 1 (got $rc)"; }
grep -q 'units: "physical" needs the scene in physical units' bad.log || { cat bad.log; fail "the message names the key and the fix"; }
echo "output units: all checks passed"

"""bics compare: trajectories written from a bics run compare with it to round-off, a shift shows as itself."""

import numpy as np
import pytest

import bics
from conftest import make_run
from bics import compare

SCENE = """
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
p = 4
dt = 0.01
t_end = 0.5

[output]
every = 0.05
surfaces = false
"""
@pytest.fixture(scope="module")
def run_dir(tmp_path_factory, bics_binary):
    return make_run(tmp_path_factory, bics_binary, "cmp", SCENE)


def write_csv(path, run, shift=0.0, L=2.0, T=0.5, every=2):
    """The run's own cells as a plain trajectory CSV in other units (lengths x L, times x T), every
    second row, cell 2's x shifted by shift (in R)."""
    with open(path, "w") as f:
        f.write("t,cell,x,y,z,D,angle\n")
        t = run.diagnostics["t"]
        for k in range(0, len(t), every):
            for i in (1, 2):
                c = run.cell(i)
                x = c["x"][k] + (shift if i == 2 else 0.0)
                f.write(f"{t[k] * T!r},{i},{x * L!r},{c['y'][k] * L!r},{c['z'][k] * L!r},{c['D'][k]!r},{c['angle'][k]!r}\n")


def test_own_trajectories_compare_to_round_off(run_dir, tmp_path):
    run = bics.read_run(str(run_dir))
    write_csv(tmp_path / "t.csv", run)
    r = compare.main(["--run", str(run_dir), "--csv", str(tmp_path / "t.csv"), "--length-unit", "2", "--time-unit", "0.5",
                      "-o", str(tmp_path / "out")])
    assert r == 0
    rows = compare.compare(bics.lbm.read_trajectories(str(tmp_path / "t.csv"), 2.0, 0.5), run)
    assert {r[3] for r in rows} == set(compare.QUANTITIES)
    assert max(abs(r[5] - r[4]) for r in rows if r[3] not in compare.PAIR) < 1e-12
    # the pair's dZ and dX from the cells' centroids against diagnostics.csv's own columns, both
    # printed to 12 digits
    assert max(abs(r[5] - r[4]) for r in rows if r[3] in compare.PAIR) < 1e-10
    assert {r[1] for r in rows if r[3] in compare.PAIR} == {0}
    assert len({r[0] for r in rows}) == 6  # every second of 11 output times
    for f in ("compare.csv", "compare.md", "compare.png"):
        assert (tmp_path / "out" / f).exists()


def test_a_shift_shows_as_itself(run_dir, tmp_path):
    run = bics.read_run(str(run_dir))
    write_csv(tmp_path / "t.csv", run, shift=0.01)
    rows = compare.compare(bics.lbm.read_trajectories(str(tmp_path / "t.csv"), 2.0, 0.5), run)
    dx2 = [r[5] - r[4] for r in rows if r[3] == "x" and r[1] == 2]
    np.testing.assert_allclose(dx2, -0.01, atol=1e-12)
    # and in the pair's dX as half of it (dZ unchanged)
    np.testing.assert_allclose([r[5] - r[4] for r in rows if r[3] == "dX"], -0.005, atol=1e-10)
    assert max(abs(r[5] - r[4]) for r in rows if r[3] == "dZ") < 1e-10
    assert max(abs(r[5] - r[4]) for r in rows if not (r[3] == "x" and r[1] == 2) and r[3] not in compare.PAIR) < 1e-12
    # the cells are paired by their position across the gap, whatever their order in the file
    assert {(r[1], r[2]) for r in rows if r[3] not in compare.PAIR} == {(1, 1), (2, 2)}


def test_refusals(run_dir, tmp_path):
    p = tmp_path / "one.csv"
    p.write_text("t,cell,x,y,z\n0,1,0,0,0\n0.1,1,0,0,0.1\n")
    assert compare.main(["--run", str(run_dir), "--csv", str(p), "-o", str(tmp_path / "o")]) == 1
    p.write_text("t,cell,x,y,z\n5,1,0,0,0\n6,1,0,0,0\n5,2,0,0,0\n6,2,0,0,0\n")
    with pytest.raises(bics.FormatError, match="no LBM time lies within"):
        compare.compare(bics.lbm.read_trajectories(str(p)), bics.read_run(str(run_dir)))


def test_a_bics_run_in_hemocell_layout_reads_back(run_dir, tmp_path):
    """The run's centres written as HemoCell writes them (SI, its axes, one file per iteration) and
    read back through read_hemocell and to_bics: the same positions and dZ(t) to 1e-12."""
    run = bics.read_run(str(run_dir))
    R, rate, dt_lbm, z0, z1 = 3.21e-6, 1000.0, 5e-8, 0.0, 20e-6  # 20 um between the walls: cells well inside
    mid = 0.5 * (z0 + z1)
    (tmp_path / "csv").mkdir()
    t = run.diagnostics["t"]
    for k in range(len(t)):
        it = int(round(t[k] / rate / dt_lbm))
        lines = [bics.lbm.HEMOCELL_HEADER]
        for i in (1, 2):
            c = run.cell(i)
            X, Y, Z = -c["z"][k] * R, c["y"][k] * R, c["x"][k] * R + mid  # the wall at z1 moving towards -x
            lines.append(f"{X!r},{Y!r},{Z!r},1e-10,8e-17,0,{i - 1},{i - 1},0,0,0")
        (tmp_path / "csv" / f"RBC.{it:012d}.csv").write_text("\n".join(lines) + "\n")
    s = bics.lbm.read_hemocell(str(tmp_path), dt=dt_lbm)
    back = bics.lbm.to_bics(s, (z0, z1), R, rate, "-x")
    np.testing.assert_allclose(back[0]["t"], t, rtol=0, atol=1e-12)
    for i in (1, 2):
        for q in ("x", "y", "z"):
            np.testing.assert_allclose(back[i - 1][q], run.cell(i)[q], rtol=0, atol=1e-12)
    # dZ(t) of the cells as written (diagnostics.csv's own dZ column is printed to 12 digits: 1e-11)
    np.testing.assert_allclose(back[1]["z"] - back[0]["z"], run.cell(2)["z"] - run.cell(1)["z"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(back[1]["z"] - back[0]["z"], run.diagnostics["dZ"], rtol=0, atol=1e-10)


def test_non_increasing_times_are_refused(tmp_path):
    p = tmp_path / "t.csv"
    p.write_text("t,cell,x,y,z\n0,1,0,0,0\n0.2,1,0,0,0\n0.1,1,0,0,0\n")
    with pytest.raises(bics.FormatError, match="do not increase"):
        bics.lbm.read_trajectories(str(p))


def test_the_band_of_a_study(run_dir, tmp_path):
    """--study: the lowest and highest value over a study's runs at each LBM time; here the run
    itself and a copy of it with cell 2 moved by 0.02 across the gap."""
    import shutil
    run = bics.read_run(str(run_dir))
    write_csv(tmp_path / "t.csv", run)
    study = tmp_path / "study"
    shutil.copytree(run_dir, study / "a" / "run")
    shutil.copytree(run_dir, study / "b" / "run")
    diag = study / "b" / "run" / "diagnostics.csv"
    lines = diag.read_text().splitlines()
    head = lines[0].split(",")
    k = head.index("cell2_x")
    rows = [lines[0]]
    for line in lines[1:]:
        f = line.split(",")
        f[k] = repr(float(f[k]) + 0.02)
        rows.append(",".join(f))
    diag.write_text("\n".join(rows) + "\n")
    out = tmp_path / "out"
    assert compare.main(["--run", str(run_dir), "--csv", str(tmp_path / "t.csv"), "--length-unit", "2", "--time-unit", "0.5",
                         "--study", str(study), "-o", str(out)]) == 0
    import csv
    with open(out / "compare.csv") as f:
        got = list(csv.DictReader(f))
    for r in got:
        lo, hi, b = float(r["study_lo"]), float(r["study_hi"]), float(r["bics"])
        if r["quantity"] == "x" and r["lbm_cell"] == "2":
            assert lo == pytest.approx(b, abs=1e-12) and hi == pytest.approx(b + 0.02, abs=1e-9)
        elif r["quantity"] == "dX":  # diagnostics.csv's dX was not changed with cell 2's x
            assert lo == pytest.approx(b, abs=1e-12) and hi == pytest.approx(b, abs=1e-12)
        else:
            assert lo == pytest.approx(b, abs=1e-12) and hi == pytest.approx(b, abs=1e-12)
    assert "study band at that t" in (out / "compare.md").read_text()
    # not a study directory
    assert compare.main(["--run", str(run_dir), "--csv", str(tmp_path / "t.csv"), "--study", str(tmp_path / "t.csv"),
                         "-o", str(tmp_path / "o2")]) == 1

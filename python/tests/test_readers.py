"""The Python readers against what bics writes: a short run made here, and a shipped pair study."""
import os
import shutil

import numpy as np
import pytest

import bics
from conftest import bics_call, make_run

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
center = [2.5, 0.0, 1.3]

[numerics]
p = 4
dt = 0.01
t_end = 0.5

[output]
every = 0.1
surfaces_every = 0.25
checkpoint_every = 0.2
"""
@pytest.fixture(scope="module")
def run_dir(tmp_path_factory, bics_binary):
    return make_run(tmp_path_factory, bics_binary, "run", SCENE)


def test_run_diagnostics_and_summary(run_dir):
    run = bics.read_run(str(run_dir))
    assert run.finished and run.cells == 2
    np.testing.assert_allclose(run.diagnostics["t"], np.arange(6) * 0.1, atol=1e-12)
    c1 = run.cell(1)
    assert {"x", "z", "D", "angle", "volume_error"} <= set(c1)
    np.testing.assert_allclose(c1["z"][0], -1.3, atol=1e-12)
    assert run.summary["steps"] == 50 and run.summary["wall_seconds"] > 0
    with pytest.raises(bics.FormatError, match="no cell 3"):
        run.cell(3)


def test_run_frames(run_dir):
    frames = bics.read_run(str(run_dir)).frames()
    assert [round(t, 12) for t, _, _ in frames] == [0.0, 0.25, 0.5]
    t, step, pts = frames[-1]
    assert step == 50 and len(pts) == 2 and pts[0].shape[1] == 3
    # the points of a capsule of radius 1 (deformed, D about 0.2) about the centroid of diagnostics.csv
    c = bics.read_run(str(run_dir)).cell(2)
    centroid = np.array([c["x"][-1], c["y"][-1], c["z"][-1]])
    assert np.linalg.norm(pts[1].mean(axis=0) - centroid) < 0.05
    r = np.linalg.norm(pts[1] - centroid, axis=1)
    assert 0.7 < r.min() < 1.0 < r.max() < 1.4


def test_checkpoint_verified_and_matches_the_run(run_dir):
    run = bics.read_run(str(run_dir))
    assert len(run.checkpoints) >= 1
    c = bics.read_checkpoint(run.checkpoints[-1])
    assert c.format == 2 and c.cells == 2 and c.p == 4
    assert c.coefficients.shape == (2, 3, 15)
    assert c.definition["numerics.p"] == "4"
    # the newest two kept, every 0.2 strain units: 0.2 and 0.4; the step count matches the diagnostics row
    assert [round(bics.read_checkpoint(p).time, 12) for p in run.checkpoints] == [0.2, 0.4]
    row = int(np.argmin(abs(run.diagnostics["t"] - c.time)))
    assert c.step == run.diagnostics["step"][row] == 40
    np.testing.assert_allclose(c.initial_volumes, 4 * np.pi / 3 * np.ones(2), rtol=0.1)


def test_a_damaged_checkpoint_is_refused(run_dir, tmp_path):
    src = bics.read_run(str(run_dir)).checkpoints[-1]
    bad = tmp_path / "bad.h5"
    shutil.copy(src, bad)
    import h5py
    with h5py.File(bad, "r+") as f:
        v = f["coefficients"][()]
        v[3] += 1e-9
        f["coefficients"][...] = v
    with pytest.raises(bics.FormatError, match="damaged"):
        bics.read_checkpoint(str(bad))
    assert bics.read_checkpoint(str(bad), verify=False).cells == 2


def test_checkpoint_written_back_as_bics_writes_it(run_dir, tmp_path, bics_binary):
    src = bics.read_run(str(run_dir)).checkpoints[-1]
    c = bics.read_checkpoint(src)
    # unchanged: the same datasets and the same checksum as bics's own file
    same = tmp_path / "same.h5"
    bics.write_checkpoint(str(same), c)
    import h5py
    with h5py.File(src, "r") as a, h5py.File(same, "r") as b:
        assert a.attrs["checksum"] == b.attrs["checksum"]
        for name in ("header", "coefficients", "initial_volumes", "initial_areas", "wall_seconds"):
            np.testing.assert_array_equal(a[name][()], b[name][()])
    # cell 1 moved by (0, 0.5, 0.25): bics reads the file (its checksum verified) and finds the
    # centroid moved by that, cell 2 where it was
    m = tmp_path / "moved.h5"
    bics.write_checkpoint(str(m), bics.moved(c, 0, (0.0, 0.5, 0.25)))
    def centroids(state):
        r = bics_call(bics_binary, "probe", str(run_dir.parent / "scene.toml"), "--state", state, "--cell-velocities")
        assert r.returncode == 0, r.stderr
        rows = [line.split(",") for line in r.stdout.strip().splitlines()[1:]]
        return np.array([[float(v) for v in row[1:4]] for row in rows])
    before, after = centroids(str(same)), centroids(str(m))
    np.testing.assert_allclose(after[0] - before[0], [0.0, 0.5, 0.25], atol=1e-12)
    np.testing.assert_allclose(after[1], before[1], atol=0)
    assert not os.path.exists(str(m) + ".tmp")


def test_errors_name_the_file(tmp_path):
    with pytest.raises(bics.FormatError, match="no diagnostics.csv"):
        bics.read_run(str(tmp_path))
    (tmp_path / "diagnostics.csv").write_text("t,step\n0,0\n0.1\n")
    with pytest.raises(bics.FormatError, match=r"diagnostics.csv:3: 1 fields"):
        bics.read_run(str(tmp_path))
    with pytest.raises(bics.FormatError, match="not a readable HDF5"):
        bics.read_checkpoint(str(tmp_path / "diagnostics.csv"))


def test_a_shipped_pair_study(source_dir):
    d = os.path.join(source_dir, "data", "states", "pair-skalak-2.9")
    study = bics.read_pair_study(d)
    assert study.gaps == [2.9]
    row = study.result(2.9)
    assert row["dZ0_over_W"] == pytest.approx(1.8668817) and row["stationary"] == "yes"
    orbit = study.orbits[2.9]
    assert orbit["t"][-1] == pytest.approx(row["strain_units"])
    assert orbit["dZ"][-1] == pytest.approx(row["dZ0_over_R"], abs=0.02)  # the mean rule reports a window's mean
    state = bics.read_checkpoint(os.path.join(d, "state-W2.90.h5"))
    assert state.cells == 2 and state.time == pytest.approx(row["strain_units"])

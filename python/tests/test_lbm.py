"""The LBM readers on a real HemoCell output (tests/data/hemocell-onecellshear) and on made-up files."""
import math
import os
import shutil

import numpy as np
import pytest

import bics
from bics import lbm


@pytest.fixture(scope="module")
def hemocell(source_dir):
    return os.path.join(source_dir, "tests", "data", "hemocell-onecellshear")


def test_series(hemocell):
    s = lbm.read_hemocell(hemocell)
    assert s.dt == 5e-8 and s.dx == 5e-7  # from the surfaces' HDF5 attributes
    assert list(s.iterations) == list(range(0, 40001, 2000))
    assert list(s.cells) == [0]
    c = s.cells[0]
    np.testing.assert_allclose(c.t, s.iterations * 5e-8)
    assert c.z[0] == pytest.approx(4.5e-6) and c.volume[0] == pytest.approx(8.11163e-17)
    # this run wrote its velocities in m/s: the column matches the centre's displacement rate
    ratio = float(s.velocity_note.split("median ")[1].split()[0])
    assert ratio == pytest.approx(1.0, abs=0.05)


def test_surfaces_agree_with_the_series(hemocell):
    s = lbm.read_hemocell(hemocell)
    c = s.cells[0]
    for it in (0, 20000, 40000):
        cells = lbm.read_surfaces(hemocell, it)
        assert len(cells) == 1
        pos, tri = cells[0]
        assert pos.shape == (642, 3) and tri.shape == (1280, 3)
        V, A, centroid, _ = lbm.mesh_moments(pos, tri)
        k = list(s.iterations).index(it)
        assert V == pytest.approx(c.volume[k], rel=1e-5)
        assert A == pytest.approx(c.area[k], rel=1e-5)
        np.testing.assert_allclose(centroid, [c.x[k], c.y[k], c.z[k]], atol=1e-8)  # 0.01 um


def test_deformation_of_the_real_cell(hemocell):
    Q = lbm.axes_to_bics("-x")
    D = []
    for it in (0, 20000, 40000):
        pos, tri = lbm.read_surfaces(hemocell, it)[0]
        V, _, _, M = lbm.mesh_moments(pos, tri)
        D.append(lbm.taylor_deformation(Q @ M @ Q.T, V))
    # the disc starts face-on in the shear plane: a circle there, D = 0; then it stretches
    assert D[0][0] < 1e-4
    assert 0.3 < D[1][0] < D[2][0] < 0.5
    assert 0 < D[2][1] < math.pi / 4  # inclined towards the flow, as a sheared cell is


def ellipsoid_mesh(a, b, c, n):
    th = np.linspace(0, np.pi, n + 1)[1:-1]
    ph = np.linspace(0, 2 * np.pi, 2 * n, endpoint=False)
    T, P = np.meshgrid(th, ph, indexing="ij")
    pts = np.c_[a * np.sin(T).ravel() * np.cos(P).ravel(), b * np.sin(T).ravel() * np.sin(P).ravel(), c * np.cos(T).ravel()]
    pts = np.vstack([pts, [0, 0, c], [0, 0, -c]])
    north, south, m = len(pts) - 2, len(pts) - 1, 2 * n
    tri = []
    for i in range(n - 2):
        for j in range(m):
            p, q = i * m + j, i * m + (j + 1) % m
            tri += [[p, q, q + m], [p, q + m, p + m]]
    for j in range(m):
        tri += [[north, (j + 1) % m, j], [south, (n - 2) * m + j, (n - 2) * m + (j + 1) % m]]
    return pts, np.array(tri)


def test_ellipsoid_moments_converge_at_second_order():
    # semi-axes 1.5 (x), 1 (y), 0.8 (z): D in the x-z plane is (1.5 - 0.8)/(1.5 + 0.8), the long axis along x
    exact_D, exact_V = 0.7 / 2.3, 4 * math.pi / 3 * 1.5 * 0.8
    errors = []
    for n in (16, 32, 64):
        pos, tri = ellipsoid_mesh(1.5, 1.0, 0.8, n)
        V, _, centroid, M = lbm.mesh_moments(pos, tri)
        D, ang = lbm.taylor_deformation(M, V)
        assert abs(centroid).max() < 1e-12
        assert abs(ang) == pytest.approx(math.pi / 2)  # along x: upright in the shear plane
        errors.append((abs(D - exact_D), abs(V - exact_V)))
    for k in range(2):
        rates = [math.log2(errors[i][k] / errors[i + 1][k]) for i in range(2)]
        assert min(rates) > 1.8, rates


def test_mapping_to_bics(hemocell):
    s = lbm.read_hemocell(hemocell)
    b = lbm.to_bics(s, walls=(0.0, 9.5e-6), R=3.21e-6, shear_rate=1000.0, upper_wall_moves="-x", box=(20e-6, 20e-6))[0]
    assert b["t"][-1] == pytest.approx(2.0)  # 40000 steps of 5e-8 s at 1000 1/s
    assert b["x"][0] == pytest.approx((4.5 - 4.75) / 3.21)
    # below the mid-plane (x < 0) a cell moves against bics's flow direction z, as u = x e_z says
    assert b["x"].max() < 0 and np.all(np.diff(b["z"][5:]) < 0)
    with pytest.raises(bics.FormatError, match="leaves the gap"):
        lbm.to_bics(s, walls=(5e-6, 9.5e-6), R=3.21e-6, shear_rate=1000.0)


def test_unwrap():
    x = np.array([9.0, 9.5, 0.1, 0.6])  # crosses a periodic boundary at 10
    np.testing.assert_allclose(lbm.unwrap(x, 10.0), [9.0, 9.5, 10.1, 10.6])


def test_bad_hemocell_outputs(tmp_path, hemocell):
    with pytest.raises(bics.FormatError, match="no csv folder"):
        lbm.read_hemocell(str(tmp_path))
    shutil.copytree(os.path.join(hemocell, "csv"), tmp_path / "csv")
    with pytest.raises(bics.FormatError, match="cell types found: RBC"):
        lbm.read_hemocell(str(tmp_path), cell_type="PLT")
    with pytest.raises(bics.FormatError, match="give dt"):
        lbm.read_hemocell(str(tmp_path))  # no HDF5 surfaces to take the time step from
    assert len(lbm.read_hemocell(str(tmp_path), dt=5e-8).iterations) == 21
    f = tmp_path / "csv" / "RBC.000000002000.csv"
    f.write_text(f.read_text().replace("velocity_z", "vz"))
    with pytest.raises(bics.FormatError, match="RBC.000000002000.csv: the header"):
        lbm.read_hemocell(str(tmp_path), dt=5e-8)


def test_plain_trajectories(tmp_path):
    p = tmp_path / "traj.csv"
    p.write_text("t,cell,x,y,z,D\n0,1,0,0,0,0.1\n0,2,1,0,2,0.1\n0.5,1,0,0,0.5,0.2\n0.5,2,1,0,2.5,0.2\n")
    tr = lbm.read_trajectories(str(p), length_unit=2.0, time_unit=0.5)
    np.testing.assert_allclose(tr[2]["t"], [0, 1])
    np.testing.assert_allclose(tr[2]["z"], [1, 1.25])
    np.testing.assert_allclose(tr[1]["D"], [0.1, 0.2])
    p.write_text("t,cell,x,y,z\n0,1,0,0,0\n0,2,1,0,2\n0.5,1,0,0,0.5\n")
    with pytest.raises(bics.FormatError, match="cell 2 is missing"):
        lbm.read_trajectories(str(p))

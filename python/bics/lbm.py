"""Lattice-Boltzmann results next to bics: HemoCell's per-cell CSV series and surfaces, plain trajectory CSVs.

HemoCell (an LBM-IBM blood-flow code) writes, per cell type and output iteration,
<outputdir>/csv/<CellType>.<iteration>.csv with the header

    X,Y,Z,area,volume,atomic_block,cellId,baseCellId,velocity_x,velocity_y,velocity_z

(one row per cell), and the surfaces <outputdir>/hdf5/<iteration>/<CellType>.<iteration>.p.<block>.h5
(root attributes dx, dt in SI; float32 datasets per output variable, among them Position, and the
int32 Triangles). Its shear example has the flow along x, the vorticity along y and the walls at
z = z0, z1; bics has x across the gap (walls at -W/2, +W/2), y the vorticity and z the flow,
u = shear_rate x e_z. to_bics maps one onto the other:

    x_bics = (z - (z0 + z1)/2)/R,  y_bics = y/R,  z_bics = s x/R,  t_bics = shear_rate t,

with s = +1 when the wall at z1 moves towards +x, -1 when it moves towards -x (so that the flow
is u = shear_rate x e_z in bics's axes either way).
"""
import dataclasses
import glob
import math
import os
import re

import h5py
import numpy as np

from .errors import FormatError
from .table import read_columns

HEMOCELL_HEADER = "X,Y,Z,area,volume,atomic_block,cellId,baseCellId,velocity_x,velocity_y,velocity_z"
_NAME = re.compile(r"^(?P<type>.+)\.(?P<iteration>[0-9]+)\.csv$")


@dataclasses.dataclass
class CellSeries:
    """One cell's series, in the units of the files: t, centre x, y, z, area, volume, centre velocity."""
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    area: np.ndarray
    volume: np.ndarray
    velocity: np.ndarray  # (n, 3)


@dataclasses.dataclass
class HemoCellSeries:
    path: str
    cell_type: str
    dt: float                 # the LBM time step (s)
    dx: float                 # the lattice spacing (m), or nan where no HDF5 file gave it
    iterations: np.ndarray
    cells: dict               # baseCellId -> CellSeries
    velocity_note: str        # how the velocity column compares with the centres' displacement


def _csv_files(outdir, cell_type):
    root = os.path.join(outdir, "csv")
    if not os.path.isdir(root):
        raise FormatError(f"{outdir}: no csv folder: not a HemoCell output directory (its per-cell series are <outputdir>/csv/<CellType>.<iteration>.csv)")
    found = []
    for path in glob.glob(os.path.join(root, "**", "*.csv"), recursive=True):
        m = _NAME.match(os.path.basename(path))
        if m and m.group("type") == cell_type:
            found.append((int(m.group("iteration")), path))
    if not found:
        types = sorted({_NAME.match(os.path.basename(p)).group("type")
                        for p in glob.glob(os.path.join(root, "**", "*.csv"), recursive=True) if _NAME.match(os.path.basename(p))})
        raise FormatError(f"{root}: no {cell_type}.<iteration>.csv files" + (f" (cell types found: {', '.join(types)})" if types else ""))
    found.sort()
    for (a, pa), (b, pb) in zip(found, found[1:]):
        if a == b:
            raise FormatError(f"{pa} and {pb}: two files for iteration {a}")
    return found


def hdf5_steps(outdir, cell_type="RBC"):
    """dx and dt (SI) from the surfaces' HDF5 attributes, or None where there are none."""
    for path in sorted(glob.glob(os.path.join(outdir, "hdf5", "*", f"{cell_type}.*.p.*.h5"))):
        with h5py.File(path, "r") as f:
            if "dx" in f.attrs and "dt" in f.attrs:
                return float(np.ravel(f.attrs["dx"])[0]), float(np.ravel(f.attrs["dt"])[0])
    return None


def read_hemocell(outdir, cell_type="RBC", dt=None):
    """The per-cell CSV series of a HemoCell output directory. dt (s) from the HDF5 surfaces'
    attributes unless given; periodic copies of a cell (cellId != baseCellId) are dropped."""
    files = _csv_files(outdir, cell_type)
    steps = hdf5_steps(outdir, cell_type)
    if dt is None:
        if steps is None:
            raise FormatError(f"{outdir}: no HDF5 surfaces to take the time step from; give dt (the run's XML <dt>)")
        dt = steps[1]
    rows = {}  # baseCellId -> list of (iteration, row)
    for it, path in files:
        with open(path) as f:
            header = f.readline().strip()
        if header != HEMOCELL_HEADER:
            raise FormatError(f"{path}: the header is '{header}', not HemoCell's '{HEMOCELL_HEADER}'")
        cols = read_columns(path)
        for k in range(len(cols["X"])):
            if cols["cellId"][k] != cols["baseCellId"][k]:
                continue  # an envelope copy of a cell owned elsewhere
            rows.setdefault(int(cols["baseCellId"][k]), []).append((it, [cols[n][k] for n in HEMOCELL_HEADER.split(",")]))
    iterations = np.array([it for it, _ in files])
    cells = {}
    for cid, rs in rows.items():
        its = [it for it, _ in rs]
        if len(set(its)) != len(its):
            raise FormatError(f"{outdir}: cell {cid} appears twice in one iteration's file")
        a = np.array([r for _, r in rs])
        t = np.array(its) * dt
        cells[cid] = CellSeries(t, a[:, 0], a[:, 1], a[:, 2], a[:, 3], a[:, 4], a[:, 8:11])
    note = _velocity_units(cells)
    return HemoCellSeries(outdir, cell_type, dt, steps[0] if steps else math.nan, iterations, cells, note)


def _velocity_units(cells):
    """Compares the velocity column with the centres' displacement per unit time (central differences)."""
    ratios = []
    for c in cells.values():
        if len(c.t) < 3:
            continue
        v = np.gradient(c.x, c.t)[1:-1]
        col = c.velocity[1:-1, 0]
        ok = np.abs(v) > 0.1 * np.abs(v).max() if np.abs(v).max() > 0 else np.zeros_like(v, bool)
        ratios.extend(col[ok] / v[ok])
    if not ratios:
        return "no displacement to compare the velocity column with"
    r = float(np.median(ratios))
    return f"velocity column / displacement rate along the flow: median {r:.3g} (1: the same units)"


def unwrap(x, length):
    """A periodic coordinate made continuous in time (jumps of more than half the box undone)."""
    x = np.asarray(x, float).copy()
    for i in range(1, len(x)):
        x[i] -= length * round((x[i] - x[i - 1]) / length)
    return x


def to_bics(series, walls, R, shear_rate, upper_wall_moves="-x", box=None):
    """The cells' centres in bics's units and axes: {cell: {"t", "x", "y", "z"}} (t in strain units,
    lengths in R). walls = (z0, z1) and R in the files' length unit, shear_rate in 1/(time unit);
    box = (Lx, Ly) unwraps periodic crossings along the flow and the vorticity."""
    z0, z1 = walls
    if not z1 > z0:
        raise ValueError(f"walls must be (z0, z1) with z1 > z0 (got {walls})")
    if upper_wall_moves not in ("+x", "-x"):
        raise ValueError(f"upper_wall_moves must be '+x' or '-x' (got {upper_wall_moves!r})")
    s = 1.0 if upper_wall_moves == "+x" else -1.0
    out = {}
    for cid, c in series.cells.items():
        x, y = (c.x, c.y) if box is None else (unwrap(c.x, box[0]), unwrap(c.y, box[1]))
        if not np.all((c.z > z0) & (c.z < z1)):
            raise FormatError(f"{series.path}: cell {cid}'s centre leaves the gap ({z0:g}, {z1:g}): check the walls")
        out[cid] = {"t": c.t * shear_rate, "x": (c.z - 0.5 * (z0 + z1)) / R, "y": y / R, "z": s * x / R}
    return out


def read_surfaces(outdir, iteration, cell_type="RBC"):
    """The cells' surfaces of one output iteration: a list of (positions (n, 3), triangles (m, 3)),
    one per cell, split by connectivity, with copies of a cell in several block files dropped."""
    pattern = os.path.join(outdir, "hdf5", "*", f"{cell_type}.{iteration:012d}.p.*.h5")
    paths = sorted(glob.glob(pattern)) or sorted(
        p for p in glob.glob(os.path.join(outdir, "hdf5", "*", f"{cell_type}.*.p.*.h5"))
        if int(re.search(r"\.([0-9]+)\.p\.", os.path.basename(p)).group(1)) == iteration)
    if not paths:
        raise FormatError(f"{outdir}: no {cell_type} surfaces for iteration {iteration}")
    cells, seen = [], set()
    for path in paths:
        with h5py.File(path, "r") as f:
            for name in ("Position", "Triangles"):
                if name not in f:
                    raise FormatError(f"{path}: no dataset '{name}'")
            pos = np.asarray(f["Position"][()], float)
            tri = np.asarray(f["Triangles"][()], int)
        if tri.size and (tri.min() < 0 or tri.max() >= len(pos)):
            raise FormatError(f"{path}: triangle indices outside its {len(pos)} vertices")
        for p, t in _components(pos, tri):
            key = tuple(np.round(np.sort(p, axis=0).ravel()[:30], 12))
            if key in seen:
                continue
            seen.add(key)
            cells.append((p, t))
    return cells


def _components(pos, tri):
    parent = list(range(len(pos)))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b, c in tri:
        for u, v in ((a, b), (b, c)):
            ru, rv = find(u), find(v)
            if ru != rv:
                parent[ru] = rv
    roots = np.array([find(i) for i in range(len(pos))])
    out = []
    for r in np.unique(roots[tri[:, 0]]) if len(tri) else []:
        keep = np.where(roots == r)[0]
        index = -np.ones(len(pos), int)
        index[keep] = np.arange(len(keep))
        t = tri[roots[tri[:, 0]] == r]
        out.append((pos[keep], index[t]))
    return out


def mesh_moments(pos, tri):
    """Volume, area, centroid and central second moment int (x - c)(x - c)^T dV of a closed
    triangulated surface (outward or inward orientation alike)."""
    a, b, c = pos[tri[:, 0]], pos[tri[:, 1]], pos[tri[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum()
    o = pos.mean(axis=0)  # tetrahedra from a point near the cell, for round-off
    a, b, c = a - o, b - o, c - o
    v = np.einsum("ij,ij->i", a, np.cross(b, c)) / 6.0
    V = v.sum()
    sign = 1.0 if V > 0 else -1.0
    V *= sign
    centroid = (v[:, None] * (a + b + c)).sum(axis=0) / 4.0 * sign / V
    s = a + b + c
    M = (v[:, None, None] * (np.einsum("ni,nj->nij", a, a) + np.einsum("ni,nj->nij", b, b) + np.einsum("ni,nj->nij", c, c)
                             + np.einsum("ni,nj->nij", s, s))).sum(axis=0) / 20.0 * sign
    M -= V * np.outer(centroid, centroid)
    return V, area, centroid + o, M


def taylor_deformation(second_moment, volume):
    """D and the inclination in bics's shear plane as bics defines them (diagnostics/shape.hpp): the
    equivalent ellipsoid's semi-axes L >= B = sqrt(5 mu/V) of the (x, z) block's eigenvalues mu,
    D = (L - B)/(L + B), the long axis's angle from the flow z towards the gradient x in (-pi/2, pi/2].
    The moment must be in bics's axes."""
    S = second_moment
    M = np.array([[S[0, 0], S[0, 2]], [S[2, 0], S[2, 2]]])
    w, vec = np.linalg.eigh(M)
    L, B = math.sqrt(5 * w[1] / volume), math.sqrt(5 * w[0] / volume)
    ang = math.atan2(vec[0, 1], vec[1, 1])
    if ang > math.pi / 2:
        ang -= math.pi
    if ang <= -math.pi / 2:
        ang += math.pi
    return (L - B) / (L + B), ang


def axes_to_bics(upper_wall_moves="-x"):
    """The matrix that takes a vector in HemoCell's axes to bics's (see to_bics)."""
    s = 1.0 if upper_wall_moves == "+x" else -1.0
    return np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [s, 0.0, 0.0]])


def add_shapes(traj, series, walls, R, upper_wall_moves="-x"):
    """Adds "D" and "angle" (bics's definition, in its axes) to each cell of to_bics's result, at the
    iterations whose surfaces were written (nan elsewhere); each surface goes to the series cell
    nearest it across the gap."""
    Q = axes_to_bics(upper_wall_moves)
    for d in traj.values():
        d["D"], d["angle"] = np.full(len(d["t"]), np.nan), np.full(len(d["t"]), np.nan)
    for k, it in enumerate(series.iterations):
        try:
            cells = read_surfaces(series.path, int(it), series.cell_type)
        except FormatError:
            continue  # no surfaces at this iteration
        if len(cells) != len(traj):
            continue
        moments = [mesh_moments(pos, tri) for pos, tri in cells]
        for d in traj.values():
            V, _, cen, M = min(moments, key=lambda m: abs((m[2][2] - 0.5 * sum(walls)) / R - d["x"][k]))
            d["D"][k], d["angle"][k] = taylor_deformation(Q @ M @ Q.T, V)
    return traj


def parse_pair(text, name):
    """Two comma-separated numbers of a command-line option."""
    try:
        u, v = (float(x) for x in text.split(","))
        return u, v
    except (ValueError, AttributeError):
        raise FormatError(f"{name} takes two comma-separated numbers (got '{text}')") from None


def read_trajectories(path, length_unit=1.0, time_unit=1.0):
    """A plain trajectory CSV (t,cell,x,y,z and optionally D,angle), already in bics's axes: lengths
    divided by length_unit (R) and times by time_unit (1/shear_rate). Times must increase and every
    cell must be present at every time. Returns {cell: {"t", "x", "y", "z"[, "D", "angle"]}}."""
    cols = read_columns(path, required=("t", "cell", "x", "y", "z"))
    cells = sorted(set(int(c) for c in cols["cell"]))
    times = np.unique(cols["t"])
    out = {}
    for c in cells:
        m = cols["cell"] == c
        t = cols["t"][m]
        if np.any(np.diff(t) <= 0):
            raise FormatError(f"{path}: the times of cell {c} do not increase")
        if len(t) != len(times) or np.any(t != times):
            raise FormatError(f"{path}: cell {c} is missing at some times (every cell must be present at every time)")
        d = {"t": t / time_unit, "x": cols["x"][m] / length_unit, "y": cols["y"][m] / length_unit, "z": cols["z"][m] / length_unit}
        for k in ("D", "angle"):
            if k in cols:
                d[k] = cols[k][m]
        out[c] = d
    return out


def main(argv=None):
    from .compare import _join_signed
    """python3 -m bics.lbm OUTPUTDIR --walls Z0,Z1 --R R --shear-rate G [--upper-wall +x|-x] [--box LX,LY]
    [--cell-type RBC] [--dt DT]: a HemoCell output in bics's units and axes, as CSV on stdout
    (t, cell, x, y, z, and D, angle where the surfaces were written)."""
    import argparse
    import sys

    ap = argparse.ArgumentParser(prog="python3 -m bics.lbm", description=main.__doc__)
    ap.add_argument("outputdir")
    ap.add_argument("--walls", required=True, help="z0,z1: the walls, in the files' length unit")
    ap.add_argument("--R", type=float, required=True, help="bics's length unit in the files' length unit")
    ap.add_argument("--shear-rate", type=float, required=True, help="in 1/s")
    ap.add_argument("--upper-wall", default="-x", choices=("+x", "-x"), help="the direction the wall at z1 moves")
    ap.add_argument("--box", default=None, help="Lx,Ly: the periodic box, to unwrap crossings")
    ap.add_argument("--cell-type", default="RBC")
    ap.add_argument("--dt", type=float, default=None, help="the LBM time step (s), if no HDF5 file gives it")
    a = ap.parse_args(_join_signed(sys.argv[1:] if argv is None else argv))

    try:
        walls, box = parse_pair(a.walls, "--walls"), (parse_pair(a.box, "--box") if a.box else None)
        s = read_hemocell(a.outputdir, a.cell_type, a.dt)
        traj = add_shapes(to_bics(s, walls, a.R, a.shear_rate, a.upper_wall, box), s, walls, a.R, a.upper_wall)
    except FormatError as e:
        sys.exit(f"bics.lbm: {e}")
    print(f"# {s.velocity_note}", file=sys.stderr)
    print("t,cell,x,y,z,D,angle")
    for cid, d in traj.items():
        for k in range(len(s.iterations)):
            D, ang = d["D"][k], d["angle"][k]
            shape = f"{D:.6g},{ang:.6g}" if math.isfinite(D) else ","  # empty: no surface at this output
            print(f"{d['t'][k]:.6g},{cid},{d['x'][k]:.6g},{d['y'][k]:.6g},{d['z'][k]:.6g},{shape}")


if __name__ == "__main__":
    main()

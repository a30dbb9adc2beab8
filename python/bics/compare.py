"""bics compare: LBM results next to a bics run of the matching scene.

    bics compare --run DIR (--hemocell OUTPUTDIR --walls Z0,Z1 --R R --shear-rate G
                            [--upper-wall +x|-x] [--box LX,LY] | --csv FILE [--length-unit L] [--time-unit T])
                            [--study DIR] [--label NAME] [-o DIR]

Reads the LBM cells (python/bics/lbm.py) in bics's units and axes, pairs each with the bics cell
nearest it at the start, and compares at the LBM's output times (bics's diagnostics interpolated
in time, within the bics run's span): the position across the gap x, the displacements along the
vorticity y - y(0) and along the flow z - z(0) (the origins of the two codes' boxes differ), and D
and the inclination where the LBM surfaces were written; with two cells also the pair's dZ (cell 2's
z minus cell 1's, the minimum image in a periodic box) and dX (half cell 2's x minus cell 1's), as
bics's diagnostics give them (cells numbered as their bics partners). With --study, the runs of a `bics study`
output directory (each DIR/CASE/run) give the band of bics's values over its ladder at each
time. Writes DIR/compare.csv (t, cell, quantity, lbm, bics, difference, and the study's lowest and
highest value), DIR/compare.md (per quantity the largest and the last difference, and the
study's band at the last time) and DIR/compare.png (the band shaded).
"""
import glob
import argparse
import math
import os
import sys

import numpy as np

from . import lbm
from .errors import FormatError
from .run import read_run

QUANTITIES = ("x", "y - y0", "z - z0", "D", "angle", "dZ", "dX")
PAIR = ("dZ", "dX")  # two cells: the pair as bics's diagnostics give it, row cell 0


def lbm_cells(a):
    if a.hemocell:
        walls = lbm.parse_pair(a.walls, "--walls")
        box = lbm.parse_pair(a.box, "--box") if a.box else None
        s = lbm.read_hemocell(a.hemocell, a.cell_type, a.dt)
        return lbm.add_shapes(lbm.to_bics(s, walls, a.R, a.shear_rate, a.upper_wall, box), s, walls, a.R, a.upper_wall)
    if a.csv:
        return lbm.read_trajectories(a.csv, a.length_unit, a.time_unit)
    raise ValueError("give --hemocell or --csv")


def compare(traj, run):
    """Rows (t, lbm cell, quantity, lbm value, bics value) at the LBM times within the run's span."""
    diag = run.diagnostics
    n = run.cells
    if n != len(traj):
        raise FormatError(f"{run.path}: the bics run has {n} cells, the LBM result {len(traj)}")
    # each LBM cell paired with the bics cell nearest it across the gap at the start
    free = list(range(1, n + 1))
    pairs = {}
    for cid, d in traj.items():
        j = min(free, key=lambda j: abs(d["x"][0] - run.cell(j)["x"][0]))
        free.remove(j)
        pairs[cid] = j
    rows = []
    t_end = diag["t"][-1]
    for cid, d in traj.items():
        c = run.cell(pairs[cid])
        t = d["t"]
        keep = t <= t_end + 1e-9
        b = {"x": np.interp(t[keep], c["t"], c["x"]),
             "y - y0": np.interp(t[keep], c["t"], c["y"]) - c["y"][0],
             "z - z0": np.interp(t[keep], c["t"], c["z"]) - c["z"][0]}
        l_ = {"x": d["x"][keep], "y - y0": d["y"][keep] - d["y"][0], "z - z0": d["z"][keep] - d["z"][0]}
        if "D" in d and "D" in c:
            b["D"], l_["D"] = np.interp(t[keep], c["t"], c["D"]), d["D"][keep]
            b["angle"], l_["angle"] = np.interp(t[keep], c["t"], c["angle"]), d["angle"][keep]
        for q in QUANTITIES:
            if q not in b:
                continue
            for k, tk in enumerate(t[keep]):
                if math.isfinite(l_[q][k]):
                    rows.append((tk, cid, pairs[cid], q, float(l_[q][k]), float(b[q][k])))
    if n == 2 and "dZ" in diag:
        rows += _pair_rows(traj, pairs, run)
    if not rows:
        raise FormatError(f"{run.path}: no LBM time lies within the bics run (it ends at t = {t_end:g})")
    return rows


def _pair_rows(traj, pairs, run):
    """dZ and dX of the LBM pair (cells numbered as their bics partners) against bics's, at the
    LBM times both cells share within the run."""
    by_bics = {j: traj[cid] for cid, j in pairs.items()}
    a, b = by_bics[1], by_bics[2]
    t = np.intersect1d(a["t"], b["t"])
    t = t[t <= run.diagnostics["t"][-1] + 1e-9]
    za, zb = np.interp(t, a["t"], a["z"]), np.interp(t, b["t"], b["z"])
    xa, xb = np.interp(t, a["t"], a["x"]), np.interp(t, b["t"], b["x"])
    dz = zb - za
    box = (run.summary or {}).get("resolved", {}).get("domain", {}).get("box")
    if box:  # the minimum image along the flow, as bics's dZ
        dz = dz - box[1] * np.round(dz / box[1])
    lbm_v = {"dZ": dz, "dX": 0.5 * (xb - xa)}
    rows = []
    for q in PAIR:
        bv = np.interp(t, run.diagnostics["t"], run.diagnostics[q])
        rows += [(float(tk), 0, 0, q, float(lbm_v[q][k]), float(bv[k])) for k, tk in enumerate(t)]
    return rows


def study_runs(path):
    """The runs of a bics study directory (DIR/CASE/run with a diagnostics.csv), in name order."""
    if not os.path.isdir(path):
        raise FormatError(f"{path}: no such study directory")
    runs = [read_run(os.path.dirname(d)) for d in sorted(glob.glob(os.path.join(path, "*", "run", "diagnostics.csv")))]
    if not runs:
        raise FormatError(f"{path}: no run in it (CASE/run/diagnostics.csv): not a bics study output directory")
    return runs


def study_band(traj, runs):
    """{(t, lbm cell, quantity): (lowest, highest)} of the study runs' values at the LBM times
    (each run paired with the LBM cells as the main run is, and counted where it reaches t)."""
    band = {}
    for r in runs:
        try:
            rows = compare(traj, r)
        except FormatError as e:
            raise FormatError(f"study run {r.path}: {e}") from None
        for t, cid, _, q, _, bv in rows:
            lo, hi = band.get((t, cid, q), (bv, bv))
            band[(t, cid, q)] = (min(lo, bv), max(hi, bv))
    return band


def _bics_series(run, j, q):
    if q in PAIR:
        return run.diagnostics["t"], run.diagnostics[q]
    c = run.cell(j)
    if q == "x":
        return c["t"], c["x"]
    if q in ("y - y0", "z - z0"):
        v = c[q[0]]
        return c["t"], v - v[0]
    return c["t"], c[q]


def write(rows, out, label, run=None, band=None):
    os.makedirs(out, exist_ok=True)
    band = band or {}
    with open(os.path.join(out, "compare.csv"), "w") as f:
        f.write("t,lbm_cell,bics_cell,quantity,lbm,bics,difference,study_lo,study_hi\n")
        for t, cid, j, q, lv, bv in rows:
            lo, hi = (f"{v:.8g}" for v in band[(t, cid, q)]) if (t, cid, q) in band else ("", "")
            f.write(f"{t:.6g},{cid},{j},{q},{lv:.8g},{bv:.8g},{bv - lv:.3e},{lo},{hi}\n")
    lines = [f"| quantity | cell ({label}, bics) | largest difference | at t | last difference | at t | study band at that t |",
             "|---|---|---|---|---|---|---|"]
    for q in QUANTITIES:
        for cid in sorted({r[1] for r in rows}):
            sel = [r for r in rows if r[3] == q and r[1] == cid]
            if not sel:
                continue
            big = max(sel, key=lambda r: abs(r[5] - r[4]))
            last = max(sel, key=lambda r: r[0])
            b = band.get((last[0], cid, q))
            width = f"{b[1] - b[0]:.3g}" if b else ""
            who = "pair" if q in PAIR else f"{cid}, {sel[0][2]}"
            lines.append(f"| {q} | {who} | {big[5] - big[4]:+.4g} | {big[0]:.3g} | {last[5] - last[4]:+.4g} | {last[0]:.3g} | {width} |")
    with open(os.path.join(out, "compare.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    qs = [q for q in QUANTITIES if any(r[3] == q for r in rows)]
    fig, axes = plt.subplots(len(qs), 1, figsize=(6, 2.2 * len(qs)), sharex=True, squeeze=False)
    for ax, q in zip(axes[:, 0], qs):
        for cid in sorted({r[1] for r in rows}):
            sel = sorted((r for r in rows if r[3] == q and r[1] == cid), key=lambda r: r[0])
            if not sel:
                continue
            ax.plot([r[0] for r in sel], [r[4] for r in sel], "o", ms=3, label=f"{label} " + ("pair" if q in PAIR else f"cell {cid}"))
            inb = [r for r in sel if (r[0], cid, q) in band]
            if inb:
                ax.fill_between([r[0] for r in inb], [band[(r[0], cid, q)][0] for r in inb],
                                [band[(r[0], cid, q)][1] for r in inb], alpha=0.3, label=f"bics study, cell {sel[0][2]}")
            if run is not None:  # bics at every output time of its run
                ax.plot(*_bics_series(run, sel[0][2], q), "-", label=f"bics cell {sel[0][2]}")
            else:
                ax.plot([r[0] for r in sel], [r[5] for r in sel], "-", label=f"bics cell {sel[0][2]}")
        ax.set_ylabel(q)
    axes[-1, 0].set_xlabel("strain units")
    axes[0, 0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "compare.png"), dpi=110)
    plt.close(fig)
    return "\n".join(lines)


def _join_signed(argv):
    """--upper-wall -x as --upper-wall=-x (argparse takes -x for an option)."""
    out, i = [], 0
    while i < len(argv):
        if argv[i] == "--upper-wall" and i + 1 < len(argv) and argv[i + 1] in ("+x", "-x"):
            out.append("--upper-wall=" + argv[i + 1])
            i += 2
        else:
            out.append(argv[i])
            i += 1
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog="bics compare", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", required=True, help="the bics run directory of the matching scene")
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--hemocell", help="a HemoCell output directory (csv/ and hdf5/ below it)")
    src.add_argument("--csv", help="a plain trajectory CSV t,cell,x,y,z[,D,angle] in bics's axes")
    ap.add_argument("--walls", help="HemoCell: z0,z1 of the walls, in its length unit")
    ap.add_argument("--R", type=float, help="HemoCell: bics's length unit in its length unit")
    ap.add_argument("--shear-rate", type=float, help="HemoCell: the shear rate in 1/s")
    ap.add_argument("--upper-wall", default="-x", choices=("+x", "-x"))
    ap.add_argument("--box", default=None)
    ap.add_argument("--cell-type", default="RBC")
    ap.add_argument("--dt", type=float, default=None)
    ap.add_argument("--length-unit", type=float, default=1.0, help="CSV: R in its length unit")
    ap.add_argument("--time-unit", type=float, default=1.0, help="CSV: 1/shear_rate in its time unit")
    ap.add_argument("--study", default=None, help="a bics study output directory: the band of its runs")
    ap.add_argument("--label", default="LBM")
    ap.add_argument("-o", "--out", default="out/compare")
    a = ap.parse_args(_join_signed(sys.argv[1:] if argv is None else argv))
    if a.hemocell and (a.walls is None or a.R is None or a.shear_rate is None):
        ap.error("--hemocell needs --walls, --R and --shear-rate")
    try:
        run = read_run(a.run)
        traj = lbm_cells(a)
        rows = compare(traj, run)
        band = study_band(traj, study_runs(a.study)) if a.study else None
        print(write(rows, a.out, a.label, run, band))
    except FormatError as e:
        print(f"bics compare: error: {e}", file=sys.stderr)
        return 1
    print(f"wrote {a.out}/compare.csv, compare.md and compare.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())

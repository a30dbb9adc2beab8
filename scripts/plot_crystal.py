#!/usr/bin/env python3
"""Pattern of a many-cell run in a periodic box (the paper's Fig. 4 set-up): reads DIR/diagnostics.csv
and DIR/summary.json of `bics run`, writes DIR/crystal.png (the final positions in the (z, y) plane,
3 x 3 boxes; the nearest-neighbour distances and heights over time; and, every WINDOW/2 strain
units, the mirror mismatch and how far the relative positions moved over the WINDOW before, which
show whether and when the pattern settles) and prints the final
pattern: positions in the box, nearest-neighbour distances, how far the pattern still moves over
the last WINDOW strain units, and its mirror symmetry about the flow direction (the smallest
mismatch, over mirror lines y = const, between the pattern and its reflection, cells matched by
nearest images).

A run still going (or stopped) has no summary.json yet: give its box with --box Ly,Lz.

A run started from the positions of another at its time T (a new run from a pattern, --t0 T) is
shown on that run's time axis.

usage: /usr/bin/python3 scripts/plot_crystal.py DIR [--window T] [--box Ly,Lz] [--t0 T] [--every T] [--chain I,J,...]"""
import argparse
import itertools
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import bics  # noqa: E402


def wrap(d, L):
    return d - L * round(d / L)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--window", type=float, default=10.0, help="strain units over which the pattern's motion is measured")
    ap.add_argument("--box", help="Ly,Lz of the periodic box, for a run without summary.json (unfinished)")
    ap.add_argument("--t0", type=float, default=0.0, help="time of the run's start on the time axis shown (default 0)")
    ap.add_argument("--every", type=float, default=0.0,
                    help="also print, every T strain units, the y spread (the width of the narrowest band y0 <= y <= y1, "
                         "periodic in y, that holds all cells), "
                         "the nearest-neighbour distances and the mirror mismatch")
    ap.add_argument("--chain", help="cells I,J,K,... (numbered from 1) along a chain: with --every, also print their "
                                    "y spread and the distances between consecutive ones")
    a = ap.parse_args()
    chain = []
    if a.chain:
        try:
            chain = [int(v) - 1 for v in a.chain.split(",")]
        except ValueError:
            raise SystemExit(f"--chain takes cell numbers separated by commas such as 2,4,3 (got '{a.chain}')")
        if a.every <= 0:
            raise SystemExit("--chain is printed with the table of --every T: add --every (for example --every 40)")
    if a.box:
        try:
            Ly, Lz = (float(v) for v in a.box.split(","))
        except ValueError:
            raise SystemExit(f"--box takes two comma-separated numbers such as 18,25 (got '{a.box}')")
    try:
        run = bics.read_run(a.dir)
    except bics.FormatError as e:
        raise SystemExit(str(e))
    if not a.box:
        if run.summary is None:
            raise SystemExit(f"{os.path.join(a.dir, 'summary.json')} is missing (the run has not finished): give the box with --box Ly,Lz")
        resolved = run.summary.get("resolved")
        if isinstance(resolved, dict):  # the resolved scene as fields
            box = resolved.get("domain", {}).get("box")
            if not box:
                raise SystemExit(f"{a.dir}: not a run in a periodic box (no domain.box in summary.json)")
            Ly, Lz = float(box[0]), float(box[1])
        else:  # summary.json of an earlier bics: the resolved scene as text
            m = re.search(r"box L_y x L_z = ([0-9.eE+-]+) x ([0-9.eE+-]+)", resolved or "")
            if not m:
                raise SystemExit(f"{a.dir}: not a run in a periodic box (no box in summary.json)")
            Ly, Lz = float(m.group(1)), float(m.group(2))
    cols = run.diagnostics
    if len(cols["t"]) < 2:
        raise SystemExit(f"{a.dir}/diagnostics.csv has no time series yet")
    n = run.cells
    if any(not 0 <= c < n for c in chain) or len(chain) == 1:
        raise SystemExit(f"--chain takes two or more of the run's cells 1 ... {n} (got '{a.chain}')")
    t = [a.t0 + float(v) for v in cols["t"]]
    xyz = [[cols[f"cell{i + 1}_{q}"] for q in "xyz"] for i in range(n)]
    pos = [[(float(xyz[i][0][k]), float(xyz[i][1][k]), float(xyz[i][2][k])) for i in range(n)] for k in range(len(t))]

    def dist(p, i, j):  # distance of cells i and j in the (y, z) plane, minimum image
        return math.hypot(wrap(p[i][1] - p[j][1], Ly), wrap(p[i][2] - p[j][2], Lz))

    def nn(p):  # nearest-neighbour distance of each cell
        return [min(dist(p, i, j) for j in range(n) if j != i) for i in range(n)]

    def y_spread(p):  # width of the narrowest periodic band in y holding all cells: Ly less the widest empty gap
        ys = sorted(q[1] % Ly for q in p)
        gaps = [b - c for c, b in zip(ys, ys[1:])] + [ys[0] + Ly - ys[-1]]
        return Ly - max(gaps)

    def relative(p):  # positions relative to cell 1, minimum image
        return [(wrap(q[1] - p[0][1], Ly), wrap(q[2] - p[0][2], Lz)) for q in p]

    def mirror_mismatch(p):
        best = math.inf
        ys = [q[1] for q in p]
        axes = set()
        for i in range(n):
            for j in range(n):
                for k in (0, 1):  # y0 and y0 + Ly/2 give the same mirror in a periodic box
                    axes.add(0.5 * (ys[i] + ys[j]) + 0.5 * k * Ly)
        for y0 in axes:
            refl = [(2 * y0 - q[1], q[2]) for q in p]
            for perm in itertools.permutations(range(n)):
                e = max(math.hypot(wrap(p[i][1] - refl[perm[i]][0], Ly), wrap(p[i][2] - refl[perm[i]][1], Lz)) for i in range(n))
                best = min(best, e)
        return best

    def motion(k1):  # largest change of the relative positions over the window ending at row k1
        k0 = next(k for k in range(len(t)) if t[k] >= t[k1] - a.window - 1e-9)
        return t[k1] - t[k0], max(math.hypot(wrap(r1[0] - r0[0], Ly), wrap(r1[1] - r0[1], Lz))
                                  for r0, r1 in zip(relative(pos[k0]), relative(pos[k1])))

    final = pos[-1]
    span, drift = motion(len(t) - 1)
    print(f"{a.dir}: {n} cells in a box {Ly:g} x {Lz:g}, t = {t[-1]:g}")
    for i, q in enumerate(final):
        print(f"  cell {i + 1}: x = {q[0]:+.4f}  y = {wrap(q[1], Ly):+8.4f}  z = {wrap(q[2], Lz):+8.4f}")
    print("  nearest-neighbour distances: " + ", ".join(f"{d:.3f}" for d in nn(final)))
    print(f"  largest change of the relative positions over the last {span:g} strain units: {drift:.4f} R")
    if n <= 6:
        print(f"  mirror symmetry about the flow direction: mismatch {mirror_mismatch(final):.3f} R")
    if a.every > 0:
        print("  t, y spread, nearest-neighbour distances, mirror mismatch"
              + (f"; cells {a.chain}: y spread, distances along the chain:" if chain else ":"))
        next_t = t[0]
        for k in range(len(t)):
            if t[k] >= next_t - 1e-9 or k == len(t) - 1:
                mm = f"{mirror_mismatch(pos[k]):.3f}" if n <= 6 else "-"
                line = f"  {t[k]:8.1f}  {y_spread(pos[k]):.3f}  " + " ".join(f"{d:.3f}" for d in nn(pos[k])) + f"  {mm}"
                if chain:
                    line += f"  ; {y_spread([pos[k][c] for c in chain]):.3f}  " + " ".join(
                        f"{dist(pos[k], c, c1):.3f}" for c, c1 in zip(chain, chain[1:]))
                print(line)
                next_t = t[k] + a.every
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found (Debian: apt-get install python3-matplotlib); no plot written")
        return
    fig, (ax, bx, cx) = plt.subplots(1, 3, figsize=(16, 4.5), gridspec_kw={"width_ratios": [1.3, 1, 1]})
    for i, q in enumerate(final):
        y, z = wrap(q[1], Ly), wrap(q[2], Lz)
        for a_, b_ in itertools.product((-1, 0, 1), repeat=2):
            ax.add_patch(plt.Circle((z + b_ * Lz, y + a_ * Ly), 1.0, color=f"C{i}", alpha=1.0 if a_ == b_ == 0 else 0.4))
    ax.add_patch(plt.Rectangle((-Lz / 2, -Ly / 2), Lz, Ly, fill=False, lw=1.2))
    ax.set_xlim(-1.5 * Lz, 1.5 * Lz)
    ax.set_ylim(-1.5 * Ly, 1.5 * Ly)
    ax.set_aspect("equal")
    ax.set_xlabel("z / R (flow)")
    ax.set_ylabel("y / R (vorticity)")
    ax.set_title(f"t = {t[-1]:g}: {n} cells, box {Ly:g} x {Lz:g} (3 x 3 boxes)")
    d = [nn(p) for p in pos]
    for i in range(n):
        bx.plot(t, [di[i] for di in d], color=f"C{i}", label=f"cell {i + 1}")
    bx.set_xlabel("strain units")
    bx.set_ylabel("nearest-neighbour distance / R")
    bx2 = bx.twinx()
    for i in range(n):
        bx2.plot(t, [p[i][0] for p in pos], color=f"C{i}", ls=":", lw=0.8)
    bx2.set_ylabel("x / R (dotted)")
    bx.legend(fontsize=8, loc="lower right")
    # every half window: the pattern's motion over the window before, and its mirror mismatch
    rows_k, next_t = [], t[0] + a.window
    for k in range(len(t)):
        if t[k] >= next_t - 1e-9:
            rows_k.append(k)
            next_t = t[k] + 0.5 * a.window
    if rows_k and rows_k[-1] != len(t) - 1 and t[-1] >= t[0] + a.window:
        rows_k.append(len(t) - 1)
    cx.semilogy([t[k] for k in rows_k], [max(motion(k)[1], 1e-6) for k in rows_k], "k-",
                label=f"motion over {a.window:g} strain units")
    if n <= 6:
        cx.semilogy([t[k] for k in rows_k], [max(mirror_mismatch(pos[k]), 1e-6) for k in rows_k], "C3--",
                    label="mirror mismatch")
    cx.set_xlabel("strain units")
    cx.set_ylabel("R")
    cx.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(a.dir, "crystal.png")
    fig.savefig(png, dpi=120)
    print(f"  wrote {png}")


if __name__ == "__main__":
    main()

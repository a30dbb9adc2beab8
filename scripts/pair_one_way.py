#!/usr/bin/env python3
"""The pair distance that one cell's own flow predicts: where the wall-normal velocity it induces
on the mid-plane, at the place of a second cell, vanishes.

The paper's pair theory puts the stationary pair where the velocity normal to the walls that one
cell induces at the other vanishes, with the first cell a point stresslet (scripts/stresslet_zeros.py).
This script takes the first cell as it is: bics probe evaluates the flow of a real tank-treading cell
(no second cell in the fluid) along the flow direction on the mid-plane, and the zero of its
normal component u_x is found for three receivers:

  point   the second cell as a point:                 u_x
  rigid   a free rigid sphere of radius R (Faxen):    u_x + R^2/6 lap u_x, the mean over its surface
  drop    a drop of the fluid's viscosity (Faxen):    u_x + R^2/10 lap u_x

Neither receiver is a capsule, and the second cell's own flow acting back on the first (the
two-way coupling) is left out: where these zeros and bics pair's distances part, that coupling and
the receiver's deformability hold the pair.

Emitters:
  --single W1,W2,...   one capsule (neo-Hookean, Ca = 0.15, nu = 0.98, no bending, as in the pair
                       distances of docs/validation.md; p = 6, RK4 dt 0.02) alone at the centre of a gap W, run for 15 strain units to its
                       steady tank-treading (DIR/one-W.toml, DIR/run-W; a finished run is reused)
  --states D1,D2,...   cell 1 of a saved pair state (a bics pair output directory such as
                       data/states/pair-8: its scene-W*.toml and state-W*.h5; cell 2 left out),
                       the distance measured from cell 1's centre, next to the pair's own distance

Writes DIR/one-way.csv (source, W, the pair's reported distance if any, the three zeros, all in units
of W), prints it as a table and, with --plot FIG, draws the zeros and the pairs' distances against W/R.

  /usr/bin/python3 scripts/pair_one_way.py -o out/one-way --single 2.9,3.5,4,5,6,8,10 \\
      --states data/states/pair-skalak-2.9,data/states/pair-skalak-3.5,data/states/pair-skalak-4,\\
data/states/pair-skalak-5,data/states/pair-skalak-6,data/states/pair-8 --plot docs/figures/pair-one-way.png
"""
import argparse
import csv
import glob
import os
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

SINGLE = """# one capsule on the mid-plane between two walls W = {W} R apart (scripts/pair_one_way.py)
[domain]
walls = "two"
gap = {W}
[[cell]]
model = "capsule"
reduced_volume = 0.98
law = "neo-hookean"
Ca = 0.15
bending = 0
axis = [0.0, 0.0, 1.0]
center = [0.0, 0.0, 0.0]
[numerics]
p = 6
integrator = "rk4"
dt = 0.02
t_end = 15
[output]
every = 0.5
surfaces_every = 15
checkpoint_every = 15
"""


def zero(z, f):
    """The first sign change of f(z), refined by a cubic through the four nearest samples."""
    k = np.where(np.sign(f[:-1]) != np.sign(f[1:]))[0]
    if len(k) == 0:
        return float("nan")
    k = k[0]
    i0, i1 = max(0, k - 1), min(len(z), k + 3)
    c = np.polyfit(z[i0:i1], f[i0:i1], min(3, i1 - i0 - 1))
    roots = [r.real for r in np.roots(c) if abs(r.imag) < 1e-9 and z[k] - 1e-9 <= r.real <= z[k + 1] + 1e-9]
    return roots[0] if roots else float("nan")


def probe(bics, scene, state, z0, z1, n, out, cells=None):
    cmd = [bics, "probe", scene, "--state", state, "--line", f"0,0,{z0}:0,0,{z1}:{n}", "-o", out]
    if cells:
        cmd += ["--cells", cells]
    subprocess.run(cmd, check=True, stderr=subprocess.DEVNULL)
    rows = list(csv.DictReader(open(out)))
    col = lambda k: np.array([float(r[k]) for r in rows])
    z, u, lap = col("z"), col("ux"), col("lap_ux")
    return z, u, lap


def zeros(z, u, lap):
    return [zero(z, u), zero(z, u + lap / 6.0), zero(z, u + lap / 10.0)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("-o", default="out/one-way", help="output directory (default out/one-way)")
    ap.add_argument("--single", default="", help="gaps W/R of single-capsule emitters")
    ap.add_argument("--states", default="", help="bics pair output directories whose cell 1 emits")
    ap.add_argument("--range", default="1.6,2.3", help="Z/W scanned (default 1.6,2.3)")
    ap.add_argument("--points", type=int, default=15, help="points of the scan (default 15)")
    ap.add_argument("--bics", default=os.path.join(ROOT, "build", "release", "bics"))
    ap.add_argument("--plot", default="", help="figure: the zeros and the pairs' distances against W/R")
    a = ap.parse_args()
    if not os.access(a.bics, os.X_OK):
        sys.exit(f"pair_one_way.py: no bics at {a.bics}; build it (bash scripts/build.sh release) or give --bics")
    lo, hi = (float(v) for v in a.range.split(","))
    os.makedirs(a.o, exist_ok=True)
    table = []
    for w in [v for v in a.single.split(",") if v]:
        W = float(w)
        scene, run = os.path.join(a.o, f"one-{w}.toml"), os.path.join(a.o, f"run-{w}")
        if not os.path.exists(os.path.join(run, "summary.json")):
            open(scene, "w").write(SINGLE.format(W=w))
            print(f"W = {w}: running one capsule for 15 strain units ({run})", file=sys.stderr)
            with open(run + ".log", "w") as log:
                subprocess.run([a.bics, "run", scene, "-o", run, "--overwrite"], check=True, stdout=log, stderr=log)
        state = sorted(glob.glob(os.path.join(run, "checkpoint-*.h5")))[-1]
        z, u, lap = probe(a.bics, scene, state, lo * W, hi * W, a.points, os.path.join(a.o, f"probe-{w}.csv"))
        table.append(("one capsule", W, float("nan"), [x / W for x in zeros(z, u, lap)]))
    for d in [v for v in a.states.split(",") if v]:
        scene = sorted(glob.glob(os.path.join(d, "scene-W*.toml")))[0]
        tag = os.path.basename(scene)[len("scene-"):-len(".toml")]
        W = float(tag[1:])
        orbit = list(csv.DictReader(open(os.path.join(d, f"orbit-{tag}.csv"))))
        z1 = -0.5 * float(orbit[-1]["dZ"])  # cell 1's centre in the state (the cells at -+dZ/2 along the flow)
        rows = [r for r in csv.DictReader(open(os.path.join(d, "pair.csv"))) if abs(float(r["W_over_R"]) - W) < 1e-9]
        pz = float(rows[0]["dZ0_over_W"]) if rows else float("nan")  # the study's reported distance
        out = os.path.join(a.o, f"probe-{os.path.basename(os.path.normpath(d))}.csv")
        z, u, lap = probe(a.bics, scene, os.path.join(d, f"state-{tag}.h5"), z1 + lo * W, z1 + hi * W, a.points, out, "1")
        table.append((f"cell 1 of {d}", W, pz, [(x - z1) / W for x in zeros(z, u, lap)]))
    with open(os.path.join(a.o, "one-way.csv"), "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["emitter", "W_over_R", "pair_dZ0_over_W", "zero_point", "zero_rigid", "zero_drop"])
        for src, W, pz, zs in table:
            wr.writerow([src, W, f"{pz:.4f}"] + [f"{x:.4f}" for x in zs])
    print("| emitter | W/R | pair dZ0/W | zero, point | zero, rigid sphere | zero, drop |")
    print("|---|---|---|---|---|---|")
    for src, W, pz, zs in table:
        pzs = "" if pz != pz else f"{pz:.4f}"
        print(f"| {src} | {W:g} | {pzs} | " + " | ".join("beyond" if x != x else f"{x:.4f}" for x in zs) + " |")
    if a.plot:
        plot(table, a.plot)


def plot(table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    one = [t for t in table if t[0] == "one capsule"]
    pairs = [t for t in table if t[0] != "one capsule"]
    styles = [("point receiver", "C0", ":"), ("rigid-sphere receiver (Faxen R^2/6)", "C1", "-"), ("drop receiver (Faxen R^2/10)", "C2", "--")]
    for k, (label, colour, ls) in enumerate(styles):
        if one:
            ax.plot([t[1] for t in one], [t[3][k] for t in one], ls, color=colour, marker="o", ms=4,
                    label=f"one capsule's flow, {label}")
        if pairs:
            ax.plot([t[1] for t in pairs], [t[3][k] for t in pairs], linestyle="none", color=colour, marker="s", mfc="none", ms=6,
                    label="cell 1 of a pair state (squares, colours as the lines)" if k == 1 else None)
    if pairs:
        ax.plot([t[1] for t in pairs], [t[2] for t in pairs], "k*", ms=10, label="bics pair: the pairs' distances")
    ax.axhline(1.805, color="grey", lw=0.8, label="theory 1.805 W")
    ax.axhline(1.7966, color="grey", lw=0.8, ls="--", label="exact point stresslet 1.797 W")
    ax.set_xlabel("W / R")
    ax.set_ylabel("dZ0 / W (zero of the induced u_x)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


if __name__ == "__main__":
    main()

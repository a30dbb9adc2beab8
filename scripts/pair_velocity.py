#!/usr/bin/env python3
"""The pair's relative velocity along the flow as a function of its separation.

For one gap W, two cells start on the mid-plane (dX = 0) at each separation dZ of a list and run
for --t strain units in the laterally unbounded gap (bics pair --box none --dx0 0, and the range
rule at a tolerance it cannot meet, so every run goes to the time limit). After the shapes have relaxed (from --fit-from on) the script fits
dZ(t) by a straight line and averages dX(t):

  dZdt   = d(dZ)/dt, the rate at which the pair separates (> 0) or closes (< 0);
  V_int  = dZdt - 2 dX, the part not due to the shear carrying cells at heights -dX and +dX apart.

A stationary pair (the theory's fixed point) has dZdt = 0 with dX -> its steady value; where dZdt
changes sign from + (below) to - (above) the separation is stable. Writes DIR/velocity.csv and,
with matplotlib, DIR/velocity.png; runs already present in DIR are reused. --combine plots the
velocity.csv of several such directories in one figure (no runs).

  /usr/bin/python3 scripts/pair_velocity.py --gap 4 --dz 6,7,8,9 -o out/pair-velocity-4
  /usr/bin/python3 scripts/pair_velocity.py --combine out/pair-velocity-2.9,out/pair-velocity-4 -o fig.png
"""
import argparse
import csv
import os
import subprocess
import sys


def fit(rows, t0):
    pts = [(float(r["t"]), float(r["dX"]), float(r["dZ"])) for r in rows if float(r["t"]) >= t0 - 1e-9]
    if len(pts) < 3:
        raise SystemExit(f"pair_velocity: fewer than 3 samples after t = {t0}; raise --t or lower --fit-from")
    n = len(pts)
    tm = sum(p[0] for p in pts) / n
    zm = sum(p[2] for p in pts) / n
    xm = sum(p[1] for p in pts) / n
    stt = sum((p[0] - tm) ** 2 for p in pts)
    slope = sum((p[0] - tm) * (p[2] - zm) for p in pts) / stt
    return zm, xm, slope, pts[-1][1]


def combine(dirs, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    ax.axhline(0, color="0.6", lw=0.8)
    ax.axvline(1.805, color="C3", ls="--", lw=0.8, label="theory 1.805 W")
    for i, d in enumerate(dirs):
        path = os.path.join(d, "velocity.csv")
        if not os.path.exists(path):
            raise SystemExit(f"pair_velocity: {path} does not exist (run the study for that gap first)")
        rows = list(csv.DictReader(open(path)))
        W = float(rows[0]["W_over_R"])
        x = [float(r["dZ_over_W"]) for r in rows]
        ax.plot(x, [float(r["dZdt"]) for r in rows], "o-", color=f"C{i}", label=f"W = {W:g} R: d(dZ)/dt")
        ax.plot(x, [float(r["V_int"]) for r in rows], "s--", ms=3, color=f"C{i}", alpha=0.6)
    ax.set_xlabel("dZ / W")
    ax.set_ylabel("R per strain unit")
    ax.set_title("pair from dX = 0 (dashed: d(dZ)/dt - 2 dX)", fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gap", type=float, help="W/R")
    ap.add_argument("--dz", help="initial separations dZ/R, comma separated")
    ap.add_argument("-o", dest="out", required=True, help="output directory (with --combine: the figure)")
    ap.add_argument("--combine", help="directories of earlier studies, comma separated: plot them together")
    ap.add_argument("--t", type=float, default=12.0, help="strain units per run (default 12)")
    ap.add_argument("--fit-from", type=float, default=6.0, help="start of the fit window (default 6)")
    ap.add_argument("--bics", default="build/release/bics", help="the bics executable")
    ap.add_argument("--ca", default=None, help="capillary number (bics pair --ca)")
    ap.add_argument("--p", default=None, help="spherical-harmonic order (bics pair --p)")
    ap.add_argument("--bending", default=None, help="reduced bending modulus (bics pair --bending; its default 2.4e-3)")
    ap.add_argument("--load-upsample", default=None, help="the membrane loads' grid (bics pair --load-upsample; its default 4)")
    a = ap.parse_args()
    if a.combine:
        return combine(a.combine.split(","), a.out)
    if a.gap is None or a.dz is None:
        raise SystemExit("pair_velocity: give --gap and --dz (or --combine)")
    try:
        dzs = [float(v) for v in a.dz.split(",")]
    except ValueError:
        raise SystemExit("pair_velocity: --dz takes numbers separated by commas, e.g. --dz 6,7,8")
    if a.fit_from >= a.t:
        raise SystemExit("pair_velocity: --fit-from must be below --t")
    if not os.access(a.bics, os.X_OK):
        raise SystemExit(f"pair_velocity: {a.bics} is not an executable; build first (bash scripts/build.sh) or pass --bics")
    os.makedirs(a.out, exist_ok=True)
    results = []
    for dz in dzs:
        run = os.path.join(a.out, f"dz-{dz:g}")
        orbit = os.path.join(run, f"orbit-W{a.gap:.2f}.csv")
        if not os.path.exists(orbit) or float(list(csv.DictReader(open(orbit)))[-1]["t"]) < a.t - 1e-6:
            cmd = [a.bics, "pair", "-o", run, "--box", "none", "--rule", "range", "--gaps", f"{a.gap:g}",
                   "--dz0", repr(dz / a.gap), "--dx0", "0",
                   "--t-max", f"{a.t:g}", "--window", f"{a.t / 3:g}", "--tol", "1e-12", "--dx-rel", "0"]
            if a.ca:
                cmd += ["--ca", a.ca]
            if a.p:
                cmd += ["--p", a.p]
            if a.bending is not None:
                cmd += ["--bending", a.bending]
            if a.load_upsample is not None:
                cmd += ["--load-upsample", a.load_upsample]
            if os.path.exists(os.path.join(run, "pair.csv")):
                os.remove(os.path.join(run, "pair.csv"))
            print(" ".join(cmd), flush=True)
            if subprocess.run(cmd).returncode != 0:
                sys.exit(f"pair_velocity: the run at dZ = {dz} failed")
        zm, xm, slope, xlast = fit(list(csv.DictReader(open(orbit))), a.fit_from)
        results.append((a.gap, dz, zm, zm / a.gap, xm, xlast, slope, slope - 2.0 * xm))
    path = os.path.join(a.out, "velocity.csv")
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["W_over_R", "dZ0_over_R", "dZ_over_R", "dZ_over_W", "dX_mean", "dX_end", "dZdt", "V_int"])
        for r in results:
            w.writerow([f"{v:.6g}" for v in r])
    print(f"{'dZ/R':>8} {'dZ/W':>7} {'dX':>10} {'d(dZ)/dt':>10} {'V_int':>10}")
    for r in results:
        print(f"{r[2]:8.4f} {r[3]:7.4f} {r[4]:10.2e} {r[6]:10.2e} {r[7]:10.2e}")
    for (a1, b1) in zip(results, results[1:]):
        if a1[6] * b1[6] < 0:
            z = a1[2] - a1[6] * (b1[2] - a1[2]) / (b1[6] - a1[6])
            kind = "stable" if a1[6] > 0 else "unstable"
            print(f"d(dZ)/dt changes sign at dZ = {z:.3f} R = {z / a.gap:.3f} W ({kind})")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not available: no plot")
        return
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.axhline(0, color="0.6", lw=0.8)
    ax.axvline(1.805, color="C3", ls="--", lw=0.8, label="theory 1.805 W")
    ax.plot([r[3] for r in results], [r[6] for r in results], "o-", label="d(dZ)/dt")
    ax.plot([r[3] for r in results], [r[7] for r in results], "s--", ms=4, label="d(dZ)/dt - 2 dX")
    ax.set_xlabel("dZ / W")
    ax.set_ylabel("R per strain unit")
    ax.set_title(f"pair on the mid-plane, W = {a.gap:g} R")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "velocity.png"), dpi=120)
    print(f"wrote {path} and velocity.png")


if __name__ == "__main__":
    main()

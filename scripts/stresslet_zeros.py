#!/usr/bin/env python3
"""Where the wall-normal flow of a point stresslet on the mid-plane vanishes along the flow.

The paper's pair theory (Shen et al. 2018, supplement; docs/theory.md section 9) puts the stationary pair where the
velocity normal to the walls that one cell induces at the other, u_X, vanishes. A cell on the
mid-plane is a stresslet S_XZ (the components S_XX, S_ZZ, S_YY give no u_X on the mid-plane by the
mirror symmetry about it; the Hele-Shaw far field has no u_X at all), so u_X(Z) on the mid-plane is
purely the evanescent part of the two-wall flow, which the theory approximates by its leading
large-distance form sqrt(Z/W) exp(-b Z/W) cos(a Z/W - phi) (a = 2.25, b = 4.21, phi = 2.49) and
whose zeros it takes: Z/W = 0.409 (unstable) and 1.805 (stable). This script evaluates the same
u_X with bics's exact two-wall Green's function (bics green --exact, Liron & Mochon by quadrature),

    u_X(0, 0, Z) = d G_XX / d y_Z + d G_XZ / d y_X    (source y at the origin, central differences),

for a gap W = 1 (the result is a function of Z/W alone), scans Z/W, finds its sign changes and
refines each zero by the secant method on the same differences. Prints the zeros next to the
theory's and writes the scan to DIR/stresslet-zeros-h<h>.csv and its zeros to
DIR/stresslet-zeros-h<h>.roots.csv (a later run with the same scan reuses both).

--radius R1,R2,... adds an estimate of what the cells' finite size does to the zero, in the form it
takes for rigid spheres: a sphere of radius R emits (1 + R^2/10 lap_source) of its stresslet's flow
and moves with the surface mean (1 + R^2/6 lap_target) of the flow it is in (Faxen), so the zero of
u_X + R^2/6 lap_target u_X + R^2/10 lap_source u_X (second differences, step --s) is found for
each R/W over --fs-range (DIR/stresslet-finite-size-h<h>-s<s>.csv, reused likewise). It is an
expansion in R |k|, |k| = 4.8/W the evanescent mode's wavenumber: an estimate for W of 5 R and
more, not below.

--plot FIG draws the scan (u_X e^(bZ/W) with the theory's form fitted to it) and, with --radius,
the estimated zeros against W/R next to the pair distances of the bics pair tables given with
--compare (pair.csv files).

  /usr/bin/python3 scripts/stresslet_zeros.py -o out/stresslet --radius 0.25,0.2,0.1667,0.125,0.1 \
      --plot docs/figures/stresslet-zeros.png --compare data/states/pair-skalak-2.9/pair.csv,...
"""
import argparse
import csv
import math
import os
import subprocess
import sys


def green(bics, source, target):
    cmd = [bics, "green", "--walls", "two", "--gap", "1", "--exact",
           "--source", ",".join(repr(v) for v in source), "--target", ",".join(repr(v) for v in target)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"stresslet_zeros: {' '.join(cmd)} failed: {out.stderr.strip()}")
    rows = [list(map(float, line.split())) for line in out.stdout.splitlines() if not line.startswith("#")]
    if len(rows) != 3:
        raise SystemExit(f"stresslet_zeros: unexpected output of bics green:\n{out.stdout}")
    return rows


def ux_at(bics, y, x, h):
    """u_X at target x of a unit stresslet S_XZ at source y (differences in the source position)."""
    def shifted(k, d):
        return tuple(y[i] + (d if i == k else 0.0) for i in range(3))
    d1 = (green(bics, shifted(2, h), x)[0][0] - green(bics, shifted(2, -h), x)[0][0]) / (2 * h)
    d2 = (green(bics, shifted(0, h), x)[0][2] - green(bics, shifted(0, -h), x)[0][2]) / (2 * h)
    return d1 + d2


def ux(bics, z, h):
    return ux_at(bics, (0.0, 0.0, 0.0), (0.0, 0.0, z), h)


def laplacians(bics, z, h, s):
    """u_X and its Laplacians in the target and in the source position (second differences, step s)."""
    y0, x0 = (0.0, 0.0, 0.0), (0.0, 0.0, z)
    u0 = ux_at(bics, y0, x0, h)
    lt = ls = -6.0 * u0
    for k in range(3):
        for d in (s, -s):
            e = tuple(d if i == k else 0.0 for i in range(3))
            lt += ux_at(bics, y0, tuple(x0[i] + e[i] for i in range(3)), h)
            ls += ux_at(bics, tuple(y0[i] + e[i] for i in range(3)), x0, h)
    return u0, lt / s**2, ls / s**2


A, B, PHI = 2.25, 4.21, 2.49  # the theory's constants


def reuse(path, zs, columns):
    """The rows of a CSV written by an earlier run with the same scan points (and step h), or None."""
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if len(rows) != len(zs) or any(abs(float(r["Z_over_W"]) - z) > 1e-9 for r, z in zip(rows, zs)):
        return None
    if any(c not in rows[0] for c in columns):
        return None
    print(f"reusing {path}")
    return [[float(r[c]) for c in columns] for r in rows]


def scan(args):
    n = int(round((args.zmax - args.zmin) / args.dz)) + 1
    zs = [args.zmin + i * args.dz for i in range(n)]
    roots = os.path.join(args.out, f"stresslet-zeros-h{args.h:g}.roots.csv")
    data = os.path.join(args.out, f"stresslet-zeros-h{args.h:g}.csv")
    old = reuse(data, zs, ["ux"])
    if old is not None and os.path.exists(roots):
        with open(roots) as f:
            zeros = [(float(r["Z_over_W"]), r["sign_change"]) for r in csv.DictReader(f)]
        report(zeros, args)
        return zs, [r[0] for r in old], zeros
    vals = []
    for z in zs:
        vals.append(ux(args.bics, z, args.h))
        print(f"Z/W = {z:.3f}  u_X = {vals[-1]: .6e}", flush=True)
    zeros = []
    for i in range(n - 1):
        if vals[i] == 0.0 or vals[i] * vals[i + 1] > 0:
            continue
        a, fa, b, fb = zs[i], vals[i], zs[i + 1], vals[i + 1]
        c = a
        for _ in range(30):  # secant, safeguarded by bisection
            c = b - fb * (b - a) / (fb - fa)
            if not (min(a, b) < c < max(a, b)):
                c = 0.5 * (a + b)
            fc = ux(args.bics, c, args.h)
            if fa * fc < 0:
                b, fb = c, fc
            else:
                a, fa = c, fc
            if abs(b - a) < 1e-7 or fc == 0.0:
                break
        zeros.append((c, "- to +" if vals[i] < 0 else "+ to -"))
    with open(data, "w") as f:
        f.write("Z_over_W,ux\n")
        for z, v in zip(zs, vals):
            f.write(f"{z:.6f},{v:.10e}\n")
    with open(roots, "w") as f:
        f.write("Z_over_W,sign_change\n")
        for z, sgn in zeros:
            f.write(f"{z:.8f},{sgn}\n")
    report(zeros, args)
    return zs, vals, zeros


def report(zeros, args):
    th = [(math.pi / 2 + PHI + k * math.pi) / A for k in range(-1, 3)]
    print("\nzeros of u_X on the mid-plane (Z/W), exact kernel:")
    for z, sgn in zeros:
        t = min(th, key=lambda v: abs(v - z))
        print(f"  {z:.5f}  (u_X {sgn} with growing Z; nearest zero of the theory's cosine {t:.4f}, "
              f"{100 * (z - t) / t:+.2f} %)")
    missing = [t for t in th if args.zmin < t < args.zmax and all(abs(t - z) > 0.1 for z, _ in zeros)]
    for t in missing:
        print(f"  none near the theory's zero at {t:.4f}")


def cubic_root(zs, f, i):
    """The root in [zs[i], zs[i+1]] of the cubic through the (up to) four nearest scan points."""
    lo = max(0, min(i - 1, len(zs) - 4))
    pts = list(zip(zs[lo:lo + 4], f[lo:lo + 4]))

    def poly(z):
        total = 0.0
        for j, (zj, fj) in enumerate(pts):
            w = fj
            for k, (zk, _) in enumerate(pts):
                if k != j:
                    w *= (z - zk) / (zj - zk)
            total += w
        return total

    a, b = zs[i], zs[i + 1]
    fa = poly(a)
    for _ in range(60):
        c = 0.5 * (a + b)
        fc = poly(c)
        if fa * fc <= 0:
            b = c
        else:
            a, fa = c, fc
    return 0.5 * (a + b)


def finite_size(args, radii):
    lo, hi = (float(v) for v in args.fs_range.split(","))
    n = int(round((hi - lo) / args.dz)) + 1
    zs = [lo + i * args.dz for i in range(n)]
    data = os.path.join(args.out, f"stresslet-finite-size-h{args.h:g}-s{args.s:g}.csv")
    old = reuse(data, zs, ["Z_over_W", "ux", "lap_target", "lap_source"])
    rows = old or []
    for z in zs if old is None else []:
        u0, lt, ls = laplacians(args.bics, z, args.h, args.s)
        rows.append((z, u0, lt, ls))
        print(f"Z/W = {z:.3f}  u_X = {u0: .6e}  lap_target = {lt: .6e}  lap_source = {ls: .6e}", flush=True)
    if old is None:
        with open(data, "w") as f:
            f.write("Z_over_W,ux,lap_target,lap_source\n")
            for r in rows:
                f.write(",".join(f"{v:.10e}" for v in r) + "\n")
    print("\nzeros (Z/W) of u_X + R^2/6 lap_target + R^2/10 lap_source (cubic through the nearest scan points):")
    found = {}
    for rad in [0.0] + radii:
        f = [u + rad**2 / 6 * lt + rad**2 / 10 * ls for _, u, lt, ls in rows]
        found[rad] = [cubic_root(zs, f, i) for i in range(n - 1) if f[i] * f[i + 1] < 0]
        label = f"R/W = {rad:.4f} (W = {1 / rad:.2f} R)" if rad > 0 else "point stresslet"
        print(f"  {label}: " + (", ".join(f"{z:.4f}" for z in found[rad]) if found[rad] else
                                f"none in {lo} .. {hi}"))
    return found


def plot(args, zs, vals, zeros, found):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2 if found else 1, figsize=(11 if found else 5.5, 4.2), squeeze=False)
    ax = axes[0][0]
    g = [v * math.exp(B * z) for z, v in zip(zs, vals)]
    # the theory's form with its sqrt(Z/W) and with 1/sqrt(Z/W), each fitted (least squares) on Z >= 1.5 W
    for power, style in ((0.5, ":"), (-0.5, "--")):
        basis = [z**power * math.cos(A * z - PHI) for z in zs]
        sel = [i for i, z in enumerate(zs) if z >= 1.5]
        c = sum(basis[i] * g[i] for i in sel) / sum(basis[i] ** 2 for i in sel)
        ax.plot(zs, [c * b for b in basis], style,
                label=f"theory's form, (Z/W)^{power:+.1f} cos(aZ/W - phi), fitted on Z > 1.5 W")
    ax.plot(zs, g, "k-", label="exact two-wall kernel")
    for z, _ in zeros:
        ax.axvline(z, color="0.6", lw=0.6)
    ax.axhline(0, color="0.3", lw=0.6)
    ax.set_xlabel("Z / W")
    ax.set_ylabel("u_X e^(b Z/W)  (unit stresslet S_XZ, W = 1)")
    ax.set_ylim(-4 * abs(g[-1]) - 40, 40 + 4 * abs(g[-1]))
    ax.set_title("normal velocity on the mid-plane")
    ax.legend(fontsize=7)
    if found:
        ax = axes[0][1]
        ax.axhline((math.pi / 2 + PHI) / A, color="C1", label="theory, 1.805 W")
        if zeros:
            z0 = min((z for z, _ in zeros), key=lambda z: abs(z - 1.8))
            ax.axhline(z0, color="k", ls="--", label=f"point stresslet, exact kernel, {z0:.4f} W")
        pts = [(1 / r, z[0]) for r, z in found.items() if r > 0 and z]
        if pts:
            ax.plot(*zip(*sorted(pts)), "o-", color="C2", label="with rigid-sphere finite-size terms (estimate)")
        colors = {}  # one colour per label
        for spec in filter(None, args.compare.split(",")):
            label, _, path = (v.strip() for v in spec.rpartition("="))
            with open(path) as f:
                rows = list(csv.DictReader(f))
            color = colors.setdefault(label, f"C{3 + len(colors)}")
            for still, face, note in (("yes", color, ""), ("no", "none", " (not stationary: where it stopped)")):
                sel = [r for r in rows if r["stationary"] == still]
                if sel:
                    ax.plot([float(r["W_over_R"]) for r in sel], [float(r["dZ0_over_W"]) for r in sel], "s",
                            color=color, mfc=face, label=(label + note) if label else None)
        ax.set_xlabel("W / R")
        ax.set_ylabel("dZ0 / W")
        ax.set_title("stable pair distance")
        handles, labels = ax.get_legend_handles_labels()
        uniq = dict(zip(labels, handles))
        ax.legend(uniq.values(), uniq.keys(), fontsize=7)
    fig.tight_layout()
    fig.savefig(args.plot, dpi=130)
    print(f"wrote {args.plot}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bics", default="build/release/bics")
    ap.add_argument("-o", "--out", default="out/stresslet", help="directory for the CSV files")
    ap.add_argument("--zmin", type=float, default=0.2)
    ap.add_argument("--zmax", type=float, default=3.6)
    ap.add_argument("--dz", type=float, default=0.05)
    ap.add_argument("--h", type=float, default=1e-3, help="difference step of the stresslet (in W)")
    ap.add_argument("--radius", default="", help="comma-separated R/W for the finite-size estimate")
    ap.add_argument("--fs-range", default="1.7,1.95", help="Z/W range scanned for the finite-size zeros")
    ap.add_argument("--s", type=float, default=0.05, help="step of the Laplacians' differences (in W)")
    ap.add_argument("--plot", default="", help="figure to write (needs matplotlib)")
    ap.add_argument("--compare", default="", help="comma-separated [label=]pair.csv to plot beside the estimate")
    args = ap.parse_args()
    if not os.access(args.bics, os.X_OK):
        raise SystemExit(f"stresslet_zeros: {args.bics} is not an executable; build bics "
                         "(bash scripts/build.sh release) or pass --bics")
    radii = [float(r) for r in args.radius.split(",")] if args.radius else []
    if any(not 0 < r < 0.5 for r in radii):
        raise SystemExit("stresslet_zeros: --radius takes R/W values in (0, 0.5)")
    os.makedirs(args.out, exist_ok=True)
    zs, vals, zeros = scan(args)
    found = finite_size(args, radii) if radii else {}
    if args.plot:
        plot(args, zs, vals, zeros, found)
    return 0


if __name__ == "__main__":
    sys.exit(main())

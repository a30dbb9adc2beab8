#!/usr/bin/python3
"""Plot, or summarise, the pair separation dZ(t) and dX(t) of a two-cell run (bics run ... diagnostics.csv).

    /usr/bin/python3 scripts/plot_pair.py out/default/diagnostics.csv out/default/pair.png
    /usr/bin/python3 scripts/plot_pair.py out/rbc-pair-skalak/diagnostics.csv --summary --from 30 --period 2

--summary prints, instead of drawing, what a long pair run is judged by: each cell's largest volume
and area errors and its largest |y| (the mirror asymmetry about y = 0 of a pair started in the
mid-plane y = 0), the closest gap, the tumbles (the times at which a cell's orientation angle in the
shear plane passes through upright, +-pi/2, linearly interpolated between rows), and, from the
first tumble at or after --from, one line per period of --period tumbles: the time-weighted mean of
dZ over the period, its extrema (at rows) and dX's range, and how fast the mean changes from one
period to the next (per strain unit, between the periods' middles). A pair that swings with its
cells' tumbling is judged stationary by its period means, not by a fixed window, which would alias
the swing.
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bics.errors import FormatError  # noqa: E402
from bics.table import read_columns  # noqa: E402


def read(src):
    """diagnostics.csv by column (python/bics), as lists of floats; a clear exit on a bad file."""
    try:
        cols = read_columns(src)
    except FormatError as e:
        sys.exit(str(e))
    if "dZ" not in cols or not len(cols["dZ"]):
        sys.exit(f"{src}: no dX/dZ columns (a two-cell run writes them)")
    return {k: [float(x) for x in v] for k, v in cols.items()}


def plot(cols, dst):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = cols["t"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.4))
    a.plot(t, cols["dZ"])
    a.set_xlabel("t (1/shear rate)")
    a.set_ylabel("dZ / R (flow direction)")
    b.plot(t, cols["dX"])
    b.set_xlabel("t (1/shear rate)")
    b.set_ylabel("dX / R (half the gradient offset)")
    for ax in (a, b):
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)
    print(f"wrote {dst}")


def tumbles(t, angle):
    """Times at which the orientation angle (reported in (-pi/2, pi/2]) passes through +-pi/2.

    The angle is unwrapped (a jump of more than pi/2 between rows is a pass through upright), and
    each crossing of an odd multiple of pi/2 is interpolated linearly between its two rows."""
    unwrapped, offset = [angle[0]], 0.0
    for prev, a in zip(angle, angle[1:]):
        if a - prev > math.pi / 2:
            offset -= math.pi
        elif a - prev < -math.pi / 2:
            offset += math.pi
        unwrapped.append(a + offset)
    times = []
    for i in range(1, len(t)):
        a0, a1 = unwrapped[i - 1], unwrapped[i]
        k0, k1 = math.floor(a0 / math.pi + 0.5), math.floor(a1 / math.pi + 0.5)
        for k in range(min(k0, k1) + 1, max(k0, k1) + 1):
            target = (k - 0.5) * math.pi
            times.append(t[i - 1] + (target - a0) / (a1 - a0) * (t[i] - t[i - 1]))
    return times


def mean_over(t, y, t0, t1):
    """Time-weighted (trapezoidal) mean of y over [t0, t1], the ends interpolated."""
    t = np.asarray(t)
    ts = np.concatenate(([t0], t[(t > t0) & (t < t1)], [t1]))
    return np.trapz(np.interp(ts, t, y), ts) / (t1 - t0)


def summary(cols, t_from, per):
    t = cols["t"]
    print(f"t = {t[0]:g} ... {t[-1]:g} ({len(t)} rows)")
    cells = sorted({int(k[4:].split("_")[0]) for k in cols if k.startswith("cell") and k.endswith("_x")})
    for c in cells:
        parts = []
        for name, label in (("volume_error", "volume error"), ("area_error", "area error")):
            key = f"cell{c}_{name}"
            if key in cols:
                parts.append(f"|{label}| <= {max(abs(v) for v in cols[key]):.2e}")
        parts.append(f"|y| <= {max(abs(v) for v in cols[f'cell{c}_y']):.2e} R")
        print(f"cell {c}: " + ", ".join(parts))
    if "gap" in cols:
        i = min(range(len(t)), key=lambda j: cols["gap"][j])
        after = [j for j in range(len(t)) if t[j] >= t_from]
        line = f"closest gap {cols['gap'][i]:.3f} R at t = {t[i]:g}"
        if after and t_from > t[0]:
            k = min(after, key=lambda j: cols["gap"][j])
            line += f"; from t = {t_from:g}: {cols['gap'][k]:.3f} R at t = {t[k]:g}"
        print(line)
    if f"cell{cells[0]}_angle" not in cols:
        print("no orientation angles in this file: no tumbles, no periods")
        return
    if max(cols.get(f"cell{cells[0]}_D", [1.0])) < 1e-3:
        print(f"cell {cells[0]} stays (nearly) spherical, D < 1e-3: its orientation is not defined, no tumbles, no periods")
        return
    tumble = {c: tumbles(t, cols[f"cell{c}_angle"]) for c in cells if f"cell{c}_angle" in cols}
    first = tumble[cells[0]]
    print(f"cell {cells[0]} tumbles (through upright) at t = " + (", ".join(f"{s:.2f}" for s in first) or "never"))
    for c in cells[1:]:
        other = tumble.get(c, [])
        if len(other) == len(first) and all(abs(a - b) < 0.01 for a, b in zip(first, other)):
            print(f"cell {c} tumbles within 0.01 of cell {cells[0]}")
        else:
            print(f"cell {c} tumbles at t = " + (", ".join(f"{s:.2f}" for s in other) or "never"))
    if f"cell{cells[0]}_D" in cols:
        d = [v for s, v in zip(t, cols[f"cell{cells[0]}_D"]) if s >= t_from]
        if d:
            print(f"cell {cells[0]}'s D from t = {t_from:g}: {min(d):.3f} ... {max(d):.3f}")
    ends = [s for s in first if s >= t_from][::per]
    if len(ends) < 2:
        print(f"fewer than {per + 1} tumbles from t = {t_from:g}: no whole period of {per} tumbles")
        return
    print(f"periods of {per} tumble(s) from t = {ends[0]:.2f}:")
    print("  t0 ... t1: mean dZ; dZ min (at t) ... max (at t); dX min ... max; change of the mean per strain unit")
    prev = None
    for t0, t1 in zip(ends, ends[1:]):
        m = mean_over(t, cols["dZ"], t0, t1)
        inside = [j for j in range(len(t)) if t0 <= t[j] <= t1]
        if not inside:
            sys.exit(f"no row between the tumbles at t = {t0:.2f} and {t1:.2f}: the rows are too sparse for "
                     "periods (give the run a smaller output.every, or a larger --period)")
        lo = min(inside, key=lambda j: cols["dZ"][j])
        hi = max(inside, key=lambda j: cols["dZ"][j])
        dx = [cols["dX"][j] for j in inside]
        rate = ""
        if prev is not None:
            rate = f"; {(m - prev[0]) / (0.5 * (t0 + t1) - prev[1]):+.4f} R per strain unit"
        print(f"  {t0:.2f} ... {t1:.2f}: {m:.4f} R; {cols['dZ'][lo]:.3f} (t = {t[lo]:g}) ... "
              f"{cols['dZ'][hi]:.3f} (t = {t[hi]:g}); dX {min(dx):+.4f} ... {max(dx):+.4f}{rate}")
        prev = (m, 0.5 * (t0 + t1))
    last = ends[-1]
    if t[-1] > last:
        print(f"  (t = {last:.2f} ... {t[-1]:g} is not a whole period and is left out)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("diagnostics", help="diagnostics.csv of a two-cell bics run")
    ap.add_argument("figure", nargs="?", help="the figure to write (not with --summary)")
    ap.add_argument("--summary", action="store_true", help="print the run's checks, tumbles and period means instead")
    ap.add_argument("--from", dest="t_from", type=float, default=0.0,
                    help="with --summary: the closest gap and D also from this time, and the periods from the first "
                         "tumble at or after it (default 0)")
    ap.add_argument("--period", type=int, default=1, help="with --summary: tumbles per period (default 1)")
    a = ap.parse_args()
    if a.period < 1:
        sys.exit(f"--period takes a whole number of tumbles, 1 or more (got {a.period})")
    if a.summary == bool(a.figure):
        sys.exit("give either a figure to write or --summary (usage: plot_pair.py diagnostics.csv figure.png, "
                 "or plot_pair.py diagnostics.csv --summary [--from T] [--period N])")
    cols = read(a.diagnostics)
    if a.summary:
        summary(cols, a.t_from, a.period)
    else:
        plot(cols, a.figure)


if __name__ == "__main__":
    main()

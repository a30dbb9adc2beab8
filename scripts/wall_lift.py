#!/usr/bin/python3
"""Lift of a capsule far from one wall against V = -9 S_xx/(64 pi mu h^2) (docs/theory.md section 7).

The stresslet S_xx comes from the same capsule (nu = 0.98, neo-Hookean, Ca = 0.15) in unbounded
shear, as bics measures it (diagnostics.csv, cell1_Sxx, averaged over t = 2 ... 4); the lift is the
slope of the centroid's height h(t) over t = 2 ... 4 above the wall x = 0, for h0 = 3, 4, 6, 8.
Writes OUT/wall_lift.csv (h0, h_mean, v_measured, v_theory, ratio, seconds).

    /usr/bin/python3 scripts/wall_lift.py [--out out/wall_lift] [--bics build/release/bics]
"""
import argparse
import csv
import math
import os

from bics_study import run_scene, slope

CELL = """[[cell]]
model = "capsule"
reduced_volume = 0.98
law = "neo-hookean"
Ca = 0.15
axis = [0.0, 0.0, 1.0]
center = [{x0}, 0.0, 0.0]
[numerics]
p = 6
upsample = 2
dt = 0.02
t_end = 4.0
[output]
every = 0.1
surfaces = false
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/wall_lift")
    ap.add_argument("--bics", default="build/release/bics")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    late = lambda rows: [q for q in rows if float(q["t"]) >= 2.0 - 1e-9]  # noqa: E731
    free = late(run_scene(a.bics, a.out, "free", CELL.format(x0=0.0))[0])
    sxx = sum(float(q["cell1_Sxx"]) for q in free) / len(free)
    print(f"unbounded shear: S_xx = {sxx:.5f} (t = 2 ... 4)")
    out = []
    for h0 in (3.0, 4.0, 6.0, 8.0):
        rows, sec = run_scene(a.bics, a.out, f"h{h0:g}", '[domain]\nwalls = "one"\nwall = 0.0\n' + CELL.format(x0=h0))
        rows = late(rows)
        t = [float(q["t"]) for q in rows]
        h = [float(q["cell1_x"]) for q in rows]
        hm = sum(h) / len(h)
        v = slope(t, h)
        vt = -9.0 * sxx / (64.0 * math.pi * hm * hm)
        out.append({"h0": h0, "h_mean": hm, "v_measured": v, "v_theory": vt, "ratio": v / vt, "seconds": round(sec, 1)})
        print(f"h0 = {h0:g}: h {hm:.4f}, lift {v:.4e}, theory {vt:.4e}, ratio {v / vt:.3f} ({sec:.0f} s)", flush=True)
    with open(os.path.join(a.out, "wall_lift.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(out[0].keys()))
        w.writeheader()
        w.writerows(out)


if __name__ == "__main__":
    main()

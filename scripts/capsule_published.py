#!/usr/bin/env python3
"""Steady deformation of an initially spherical neo-Hookean capsule in unbounded shear against
published boundary-integral results (docs/validation.md, "Capsules at larger Ca").

Ramanujan & Pozrikidis (1998) and Pozrikidis (1995) define Ca = mu gamma_dot a / E_s with the
neo-Hookean membrane's E_s = 3 G_s, so their Ca = 0.05, 0.1, 0.2 are Ca = 0.15, 0.3, 0.6 in the G_s
units bics uses. For each, the script writes a scene (p, adaptive steps), runs bics, and prints D
(Taylor, from the inertia ellipsoid in the shear plane) and the inclination at the end, with its
change over the last strain unit as a check that the shape is steady.

  /usr/bin/python3 scripts/capsule_published.py [-o out/capsule-published] [--p 12] [--bics build/release/bics]
"""
import argparse
import csv
import os
import subprocess
import sys

# steady D read off Ramanujan & Pozrikidis (1998), neo-Hookean, lambda = 1, against their Ca
PUBLISHED = {0.05: 0.262, 0.1: 0.385, 0.2: 0.50}

SCENE = """[domain]
walls = "none"

[flow]
shear_rate = 1.0

[[cell]]
model = "capsule"
reduced_volume = 1.0
law = "neo-hookean"
Ca = {ca}
center = [0.0, 0.0, 0.0]

[numerics]
p = {p}
upsample = 2
integrator = "adaptive"
tolerance = 1e-5
dt = 0.01
t_end = {t_end}

[output]
every = 0.1
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", dest="out", default="out/capsule-published", help="output directory")
    ap.add_argument("--p", type=int, default=12, help="spherical-harmonic order (default 12)")
    ap.add_argument("--t-end", type=float, default=8.0, help="strain units (default 8)")
    ap.add_argument("--bics", default="build/release/bics", help="the bics executable")
    a = ap.parse_args()
    if not os.access(a.bics, os.X_OK):
        sys.exit(f"capsule_published: {a.bics} is not an executable; build first (bash scripts/build.sh) or pass --bics")
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for ca_e, d_pub in PUBLISHED.items():
        ca = 3.0 * ca_e
        run = os.path.join(a.out, f"ca-{ca:g}-p{a.p}")
        diag = os.path.join(run, "diagnostics.csv")
        if not os.path.exists(os.path.join(run, "summary.json")):
            scene = os.path.join(a.out, f"ca-{ca:g}-p{a.p}.toml")
            with open(scene, "w") as f:
                f.write(SCENE.format(ca=ca, p=a.p, t_end=a.t_end))
            cmd = [a.bics, "run", scene, "-o", run, "--overwrite"]
            print(" ".join(cmd), flush=True)
            if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode != 0:
                sys.exit(f"capsule_published: the run at Ca = {ca:g} failed")
        r = list(csv.DictReader(open(diag)))
        last = r[-1]
        t_end = float(last["t"])
        prev = min(r, key=lambda x: abs(float(x["t"]) - (t_end - 1.0)))
        D, Dp = float(last["cell1_D"]), float(prev["cell1_D"])
        rows.append((ca_e, ca, d_pub, D, D - Dp, float(last["cell1_angle"]), float(last["cell1_volume_error"])))
    print(f"{'Ca (E_s)':>8} {'Ca (G_s)':>8} {'D R&P 1998':>10} {'D bics':>8} {'diff':>7} {'dD last unit':>12} {'angle/pi':>8} {'vol err':>9}")
    for ca_e, ca, d_pub, D, dD, ang, ve in rows:
        print(f"{ca_e:8.2f} {ca:8.2f} {d_pub:10.3f} {D:8.4f} {100 * (D / d_pub - 1):+6.1f}% {dD:12.1e} {ang / 3.141592653589793:8.4f} {ve:9.1e}")


if __name__ == "__main__":
    main()

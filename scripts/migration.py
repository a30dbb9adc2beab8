#!/usr/bin/python3
"""Wall-induced migration between two walls (W = 3R): lateral velocity versus position.

Runs one capsule (reduced volume 0.98, neo-Hookean at the paper's Ca = 0.15 in G_s units; and the
same capsule with the paper's Skalak membrane, C = 200, in semi-implicit ROS2 steps) started at
x0 = 0.1 ... 0.5 and one rigid sphere at x0 = 0.1 ... 0.4 from the mid-plane (p = 6, upsample 2), with bics, and writes
OUT/migration.csv (model, x0, x_mean, v_lateral, volume_error, wall_seconds) and a plot
OUT/migration.png. The lateral velocity is the slope of the centroid's x(t) after the first strain
unit (the capsule's start-up transient).

    /usr/bin/python3 scripts/migration.py [--out out/migration] [--bics build/release/bics]
"""
import argparse
import csv
import os

from bics_study import run_scene, slope

SCENE = """[domain]
walls = "two"
gap = 3.0
[[cell]]
{cell}
center = [{x0}, 0.0, 0.0]
[numerics]
p = 6
upsample = 2
{numerics}
[output]
every = 0.1
surfaces = false
"""
# model: (cell keys, numerics keys, start of the fit, starting positions); the capsule spans
# 0.904 across the gap, the sphere 1.0
MODELS = {
    "capsule": ('model = "capsule"\nreduced_volume = 0.98\nlaw = "neo-hookean"\nCa = 0.15\naxis = [0.0, 0.0, 1.0]',
                'dt = 0.02\nt_end = 3.0', 1.0, (0.1, 0.2, 0.3, 0.4, 0.5)),
    "capsule-skalak": ('model = "capsule"\nreduced_volume = 0.98\nlaw = "skalak"\nC = 200.0\nCa = 0.15\naxis = [0.0, 0.0, 1.0]',
                       'integrator = "ros2"\ndt = 0.02\nt_end = 3.0', 1.0, (0.1, 0.2, 0.3, 0.4, 0.5)),
    "rigid": ('model = "rigid"', 'integrator = "heun"\ndt = 0.25\nt_end = 1.0', 0.0, (0.1, 0.2, 0.3, 0.4)),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/migration")
    ap.add_argument("--bics", default="build/release/bics")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for model, (cell, numerics, t_skip, starts) in MODELS.items():
        for x0 in starts:
            d, wall = run_scene(a.bics, a.out, f"{model}-x{x0}", SCENE.format(cell=cell, x0=x0, numerics=numerics))
            t = [float(r["t"]) for r in d if float(r["t"]) >= t_skip - 1e-9]
            x = [float(r["cell1_x"]) for r in d if float(r["t"]) >= t_skip - 1e-9]
            dv = max(abs(float(r["cell1_volume_error"])) for r in d)
            rows.append({"model": model, "x0": x0, "x_mean": sum(x) / len(x), "v_lateral": slope(t, x),
                         "volume_error": dv, "wall_seconds": round(wall, 1)})
            print(f"{model:8s} x0 = {x0:.1f}: x_mean {rows[-1]['x_mean']:.4f}, v_lateral {rows[-1]['v_lateral']:+.3e}, "
                  f"volume error {dv:.1e}, {wall:.0f} s", flush=True)
    with open(os.path.join(a.out, "migration.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    labels = {"capsule": "capsule, neo-Hookean", "capsule-skalak": "capsule, Skalak C = 200", "rigid": "rigid sphere"}
    for model, marker in (("capsule", "o-"), ("capsule-skalak", "^-"), ("rigid", "s--")):
        r = [q for q in rows if q["model"] == model]
        ax.plot([q["x_mean"] for q in r], [q["v_lateral"] for q in r], marker, label=labels[model])
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_xlabel("x / R (distance from the mid-plane; walls at 1.5)")
    ax.set_ylabel("lateral velocity / (shear rate R)")
    ax.set_title("Migration between two walls, W = 3R")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "migration.png"), dpi=130)
    print("wrote", os.path.join(a.out, "migration.csv"), "and migration.png")


if __name__ == "__main__":
    main()

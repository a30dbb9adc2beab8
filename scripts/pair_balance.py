#!/usr/bin/env python3
"""What holds a stationary pair: cell 2's velocity split into the parts due to each membrane.

For fixed shapes a cell's velocity is linear in the membrane loads, V = V[none] + P + O, with
V[none] the imposed shear's, P the part due to the partner's loads (cell 1's membrane) and O the
part due to the cell's own (bics probe --cell-velocities --cells 1, 2 or none). In a pair between
two walls the own part has two sources: the cell's offset x2 from the mid-plane (the walls push a
deformed cell back towards it, the migration of docs/validation.md) and the fore-aft asymmetry of
its shape that the partner causes. To tell them apart, O is evaluated a second time with cell 2
moved, shape unchanged, onto the mid-plane (O_mid): O - O_mid is the offset's part, and
(O - O_mid)/x2 the walls' restoring rate at that place.

For each saved pair state (a bics pair output directory, such as data/states/pair-skalak-2.9: its
scene-W*.toml and state-W*.h5; or SCENE.toml:CHECKPOINT.h5, e.g. a bics run checkpoint of such a
pair) the script prints and writes (DIR/balance.csv), for the downstream cell 2 at (x2, z2): t, W,
dZ/W, dX = (x2 - x1)/2 (bics pair's: the cells at +-dX), the normal components P_x, O_x, O_mid_x,
the offset part, the restoring rate, the total V_x; the partner's push on cell 2 moved onto the mid-plane, P_mid_x, its
slope along the flow (cell 2 moved by +-0.1 R) and the zero of that one-way push one Newton step
from the pair (dZ - P_mid_x/slope: where the partner's flow alone, on this receiver, would put the
pair); and along the flow the shear's x2 with the two disturbance parts P_z and O_z, all in units of
R and the shear rate.

With --mean, also the mean of each column over the states given (DIR/balance-mean.csv: over one
period of a pair whose cells' shapes oscillate, say).

  /usr/bin/python3 scripts/pair_balance.py -o out/balance data/states/pair-skalak-2.9 ...
"""
import argparse
import csv
import glob
import io
import os
import subprocess
import sys

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def velocities(bics, scene, state, cells):
    """bics probe --cell-velocities: {cell: (centroid, velocity)}"""
    cmd = [bics, "probe", scene, "--state", state, "--cell-velocities"] + (["--cells", cells] if cells else [])
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"pair_balance: {' '.join(cmd)} failed:\n{r.stderr}")
    out = {}
    for row in csv.DictReader(io.StringIO(r.stdout)):
        out[int(row["cell"])] = (np.array([float(row[k]) for k in "xyz"]), np.array([float(row[k]) for k in ("vx", "vy", "vz")]))
    return out


def shifted(state, cell, shift, path):
    """a copy of the checkpoint with one cell (0-based) moved by the vector shift, its shape unchanged"""
    with h5py.File(state, "r") as f:
        data = {k: f[k][:] for k in f.keys()}
    p = int(data["header"][4])
    nlm = (p + 1) * (p + 2) // 2
    # the (0, 0) coefficients of the cell's coordinates, real parts: orthonormal Y00 = 1/sqrt(4 pi)
    for k in range(3):
        data["coefficients"][(cell * 3 + k) * nlm * 2] += shift[k] * np.sqrt(4.0 * np.pi)
    with h5py.File(path, "w") as f:
        for k, v in data.items():
            f.create_dataset(k, data=v)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("states", nargs="+", help="bics pair output directories (scene-W*.toml, state-W*.h5) or SCENE:CHECKPOINT")
    ap.add_argument("--mean", action="store_true", help="also print and write the mean of every column")
    ap.add_argument("-o", "--out", default="out/balance", help="directory for balance.csv and the shifted states")
    ap.add_argument("--bics", default=os.path.join(ROOT, "build", "release", "bics"))
    a = ap.parse_args()
    if not os.access(a.bics, os.X_OK):
        sys.exit(f"pair_balance: no bics executable at {a.bics}; build it (scripts/build.sh release) or give --bics")
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for n, d in enumerate(a.states):
        if os.path.isdir(d):
            scenes, states = sorted(glob.glob(os.path.join(d, "scene-W*.toml"))), sorted(glob.glob(os.path.join(d, "state-W*.h5")))
            if len(scenes) != 1 or len(states) != 1:
                sys.exit(f"pair_balance: {d} should hold one scene-W*.toml and one state-W*.h5 (a bics pair output directory)")
            scene, state = scenes[0], states[0]
        else:
            scene, _, state = d.partition(":")
            if not (scene.endswith(".toml") and os.path.isfile(scene) and os.path.isfile(state)):
                sys.exit(f"pair_balance: '{d}' is neither a pair directory nor SCENE.toml:CHECKPOINT.h5 of files that exist")
        gaps = [line.split("=")[1] for line in open(scene) if line.replace(" ", "").startswith("gap=")]
        if len(gaps) != 1:
            sys.exit(f"pair_balance: {scene} does not give one gap (walls = \"two\", gap = W)")
        W = float(gaps[0])
        with h5py.File(state, "r") as f:
            t = float(f["header"][0])
        v_all, v_1, v_2, v_0 = (velocities(a.bics, scene, state, c) for c in ("", "1", "2", "none"))
        c1, c2 = v_all[1][0], v_all[2][0]
        mid = os.path.join(a.out, f"mid-{n}.h5")
        shifted(state, 1, (-c2[0], 0, 0), mid)
        v_mid, v_mid0 = velocities(a.bics, scene, mid, "2"), velocities(a.bics, scene, mid, "none")
        # the partner's push on cell 2 moved onto the mid-plane, and its slope along the flow
        # (cell 2 moved by +-h): the zero of the one-way push on this receiver, one Newton step away
        P_mid = velocities(a.bics, scene, mid, "1")[2][1][0] - v_mid0[2][1][0]
        h = 0.1
        slope = []
        for s in (h, -h):
            path = os.path.join(a.out, f"mid-{n}-z{s:+g}.h5")
            shifted(state, 1, (-c2[0], 0, s), path)
            slope.append(velocities(a.bics, scene, path, "1")[2][1][0] - velocities(a.bics, scene, path, "none")[2][1][0])
        dP = (slope[0] - slope[1]) / (2 * h)
        P = v_1[2][1] - v_0[2][1]
        O = v_2[2][1] - v_0[2][1]
        O_mid = v_mid[2][1] - v_mid0[2][1]
        if abs(v_mid[2][0][0]) > 1e-9:
            sys.exit(f"pair_balance: cell 2 of {mid} is at x = {v_mid[2][0][0]:.3g}, not on the mid-plane")
        rows.append({
            "t": t, "W": W, "dZ/W": (c2[2] - c1[2]) / W, "dX": 0.5 * (c2[0] - c1[0]), "x2": c2[0],
            "P_x": P[0], "O_x": O[0], "O_mid_x": O_mid[0], "offset_x": O[0] - O_mid[0],
            "restoring_rate": (O[0] - O_mid[0]) / c2[0] if c2[0] != 0 else float("nan"),
            "V_x": v_all[2][1][0], "P_mid_x": P_mid, "dP_mid_x/dz": dP,
            "one_way_zero/W": (c2[2] - c1[2] - P_mid / dP) / W, "shear_z": v_0[2][1][2], "P_z": P[2], "O_z": O[2], "V_z": v_all[2][1][2],
        })
    keys = list(rows[0].keys())
    tables = [("balance.csv", rows)]
    if a.mean:
        tables.append(("balance-mean.csv", [{k: float(np.mean([r[k] for r in rows])) for k in keys}]))
    print(" ".join(f"{k:>14}" for k in keys))
    for name, table in tables:
        with open(os.path.join(a.out, name), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            for r in table:
                w.writerow({k: f"{v:.6g}" for k, v in r.items()})
                print(" ".join(f"{r[k]:14.4g}" for k in keys) + ("   (mean)" if name == "balance-mean.csv" else ""))
        print(f"wrote {os.path.join(a.out, name)}")

if __name__ == "__main__":
    main()

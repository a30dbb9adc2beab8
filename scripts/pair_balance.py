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
pair) the script prints and writes (DIR/balance.csv), for the downstream cell 2 at (x2, z2): the source, t, W,
dZ/W, dX = (x2 - x1)/2 (bics pair's: the cells at +-dX), the normal components P_x, O_x, O_mid_x,
the offset part, the restoring rate, the total V_x; the partner's push on cell 2 moved onto the mid-plane, P_mid_x, its
slope along the flow (cell 2 moved by +-0.1 R) and the zero of that one-way push one Newton step
from the pair (dZ - P_mid_x/slope: where the partner's flow alone, on this receiver, would put the
pair); and along the flow the shear's x2 with the two disturbance parts P_z and O_z, all in units of
R and the shear rate.

A saved state is one moment; where the cells' shapes oscillate (a pair's membranes rotate, with a
period of about 7.5 strain units at W = 2.9), --period T first runs each pair directory's state on
for T strain units (bics run --from, a checkpoint kept every unit: DIR/NAME/run; a finished run is
reused) and splits every one of those states; DIR/balance-mean.csv gives the means per pair.
--plot FIG draws the pairs' distances, the zeros of the partner's push and the parts against W.

  D=data/states
  /usr/bin/python3 scripts/pair_balance.py -o out/balance --period 8 $D/pair-skalak-2.9 $D/pair-skalak-3.5 \\
      $D/pair-skalak-4 $D/pair-skalak-5 $D/pair-skalak-6 $D/pair-8 $D/pair-10 --plot docs/figures/pair-balance.png
"""
import argparse
import csv
import glob
import io
import json
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import bics as bics_py  # noqa: E402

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
    bics_py.write_checkpoint(path, bics_py.moved(bics_py.read_checkpoint(state), cell, shift))


def balance(bics, scene, state, work):
    """cell 2's velocity split by membrane for one state (a dict of the columns), kept in
    work/<state>.json and reused while the scene and the state are unchanged"""
    cache = os.path.join(work, os.path.splitext(os.path.basename(state))[0] + ".json")
    key = {"scene": open(scene).read(), "state_bytes": os.path.getsize(state), "state_mtime": os.path.getmtime(state)}
    if os.path.isfile(cache):
        with open(cache) as f:
            c = json.load(f)
        if c.get("key") == key:
            return c["row"]
    row = split(bics, scene, state, work)
    with open(cache, "w") as f:
        json.dump({"key": key, "row": row}, f)
    return row


def split(bics, scene, state, work):
    gaps = [line.split("=")[1] for line in open(scene) if line.replace(" ", "").startswith("gap=")]
    if len(gaps) != 1:
        sys.exit(f"pair_balance: {scene} does not give one gap (walls = \"two\", gap = W)")
    W = float(gaps[0])
    t = bics_py.read_checkpoint(state).time
    v_all, v_1, v_2, v_0 = (velocities(bics, scene, state, c) for c in ("", "1", "2", "none"))
    c1, c2 = v_all[1][0], v_all[2][0]
    mid = os.path.join(work, "mid.h5")
    shifted(state, 1, (-c2[0], 0, 0), mid)
    v_mid, v_mid0 = velocities(bics, scene, mid, "2"), velocities(bics, scene, mid, "none")
    if abs(v_mid[2][0][0]) > 1e-9:
        sys.exit(f"pair_balance: cell 2 of {mid} is at x = {v_mid[2][0][0]:.3g}, not on the mid-plane")
    # the partner's push on cell 2 moved onto the mid-plane, and its slope along the flow
    # (cell 2 moved by +-h): the zero of the one-way push on this receiver, one Newton step away
    P_mid = velocities(bics, scene, mid, "1")[2][1][0] - v_mid0[2][1][0]
    h = 0.1
    push = []
    for s in (h, -h):
        path = os.path.join(work, f"mid-z{s:+g}.h5")
        shifted(state, 1, (-c2[0], 0, s), path)
        push.append(velocities(bics, scene, path, "1")[2][1][0] - velocities(bics, scene, path, "none")[2][1][0])
    dP = (push[0] - push[1]) / (2 * h)
    P = v_1[2][1] - v_0[2][1]
    O = v_2[2][1] - v_0[2][1]
    O_mid = v_mid[2][1] - v_mid0[2][1]
    return {
        "t": t, "W": W, "dZ/W": (c2[2] - c1[2]) / W, "dX": 0.5 * (c2[0] - c1[0]), "x2": c2[0],
        "P_x": P[0], "O_x": O[0], "O_mid_x": O_mid[0], "offset_x": O[0] - O_mid[0],
        "restoring_rate": (O[0] - O_mid[0]) / c2[0] if c2[0] != 0 else float("nan"),
        "V_x": v_all[2][1][0], "P_mid_x": P_mid, "dP_mid_x/dz": dP,
        "one_way_zero/W": (c2[2] - c1[2] - P_mid / dP) / W, "shear_z": v_0[2][1][2], "P_z": P[2], "O_z": O[2], "V_z": v_all[2][1][2],
    }


def run_on(bics, scene, state, period, work):
    """bics run from a pair state for `period` strain units, a checkpoint kept every unit (a finished
    run is reused): the checkpoints"""
    os.makedirs(work, exist_ok=True)
    t0 = bics_py.read_checkpoint(state).time
    run = os.path.join(work, "run")
    if not os.path.isfile(os.path.join(run, "summary.json")):
        text = [line for line in open(scene) if not line.startswith("t_end")]
        if any(line.strip() == "[output]" for line in text):
            sys.exit(f"pair_balance: {scene} has an [output] table; --period writes its own")
        i = next(k for k, line in enumerate(text) if line.strip() == "[numerics]")
        text.insert(i + 1, f"t_end = {t0 + period:.10g}\n")
        text.append("[output]\nevery = 0.1\ncheckpoint_every = 1.0\ncheckpoints_kept = 0\nsurfaces = false\n")
        with open(os.path.join(work, "scene.toml"), "w") as f:
            f.writelines(text)
        with open(os.path.join(work, "run.log"), "w") as log:
            r = subprocess.run([bics, "run", os.path.join(work, "scene.toml"), "-o", run, "--overwrite", "--from", state], stdout=log,
                               stderr=subprocess.STDOUT)
        if r.returncode != 0:
            sys.exit(f"pair_balance: the run from {state} failed; see {os.path.join(work, 'run.log')}")
    return os.path.join(work, "scene.toml"), sorted(glob.glob(os.path.join(run, "checkpoint-*.h5")))


def write_table(path, rows):
    keys = list(rows[0].keys())
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: v if isinstance(v, str) else f"{v:.6g}" for k, v in r.items()})
    print(" ".join(f"{k:>14}" for k in keys))
    for r in rows:
        print(" ".join(f"{v:>14}" if isinstance(v, str) else f"{v:14.4g}" for v in r.values()))
    print(f"wrote {path}")


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = sorted(rows, key=lambda r: r["W"])
    W = np.array([r["W"] for r in rows])
    col = lambda k: np.array([r[k] for r in rows])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.8))
    a1.plot(W, col("dZ/W"), "ko-", label="the pair (bics pair)")
    a1.plot(W, col("one_way_zero/W"), "s--", color="tab:blue", mfc="none", label="zero of the partner's push alone")
    a1.axhline(1.805, color="grey", lw=0.8, label="theory 1.805 W")
    a1.set_xlabel("W / R")
    a1.set_ylabel("dZ / W")
    a1.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    a2.plot(W, col("P_x"), "o-", color="tab:blue", label="P_x: the partner's membrane")
    a2.plot(W, col("offset_x"), "v-", color="tab:red", label="own, the offset from the mid-plane (lift)")
    a2.plot(W, col("O_mid_x"), "^-", color="tab:orange", label="own, the shape")
    a2.plot(W, col("V_x"), "k.:", label="total")
    a2.axhline(0, color="grey", lw=0.5)
    a2.set_yscale("symlog", linthresh=1e-6)
    a2.set_xlabel("W / R")
    a2.set_ylabel("normal velocity of cell 2 (R per strain unit)")
    a2.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    fig.suptitle("what holds the pair: cell 2's normal velocity split by membrane" +
                 (f" (means over {rows[0]['states']} states run on)" if "states" in rows[0] else ""))
    fig.tight_layout()
    fig.savefig(path, dpi=120, metadata={"Software": None})
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("states", nargs="+", help="bics pair output directories (scene-W*.toml, state-W*.h5) or SCENE:CHECKPOINT")
    ap.add_argument("--period", type=float, default=0.0,
                    help="run each pair directory's state on for this many strain units first and use its checkpoints (every unit)")
    ap.add_argument("--plot", help="draw the pair, the zero of the partner's push and the parts against W into this file")
    ap.add_argument("-o", "--out", default="out/balance", help="directory for the tables, runs and shifted states")
    ap.add_argument("--bics", default=os.path.join(ROOT, "build", "release", "bics"))
    a = ap.parse_args()
    if not os.access(a.bics, os.X_OK):
        sys.exit(f"pair_balance: no bics executable at {a.bics}; build it (scripts/build.sh release) or give --bics")
    if a.period < 0:
        sys.exit("pair_balance: --period must not be negative")
    os.makedirs(a.out, exist_ok=True)
    rows, means = [], []
    for d in a.states:
        if os.path.isdir(d):
            scenes, states = sorted(glob.glob(os.path.join(d, "scene-W*.toml"))), sorted(glob.glob(os.path.join(d, "state-W*.h5")))
            if len(scenes) != 1 or len(states) != 1:
                sys.exit(f"pair_balance: {d} should hold one scene-W*.toml and one state-W*.h5 (a bics pair output directory)")
            scene, state = scenes[0], states[0]
        else:
            scene, _, state = d.partition(":")
            if not (scene.endswith(".toml") and os.path.isfile(scene) and os.path.isfile(state)):
                sys.exit(f"pair_balance: '{d}' is neither a pair directory nor SCENE.toml:CHECKPOINT.h5 of files that exist")
        name = os.path.basename(os.path.normpath(d)) if os.path.isdir(d) else os.path.splitext(os.path.basename(state))[0]
        work = os.path.join(a.out, name)
        os.makedirs(work, exist_ok=True)
        if a.period > 0 and os.path.isdir(d):
            scene, cks = run_on(a.bics, scene, state, a.period, work)
            group = [dict(source=name, **balance(a.bics, scene, ck, work)) for ck in cks]
            means.append(dict(source=name, states=f"{len(group)}", **{k: float(np.mean([r[k] for r in group])) for k in group[0] if k != "source"}))
            rows += group
        else:
            rows.append(dict(source=name, **balance(a.bics, scene, state, work)))
    write_table(os.path.join(a.out, "balance.csv"), rows)
    if means:
        write_table(os.path.join(a.out, "balance-mean.csv"), means)
    if a.plot:
        plot(means or rows, a.plot)


if __name__ == "__main__":
    main()

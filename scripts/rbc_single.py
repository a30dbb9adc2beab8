"""The single red cell in shear at several resolutions: tumbling or tank-treading, and how p converges it.

    /usr/bin/python3 scripts/rbc_single.py --out out/rbc-single --p 8,12 --t-end 30 [--walls 3] [--ca 0.15]

One RBC (reduced volume 0.64, its biconcave shape stress-free, the paper's Skalak membrane with
C = 200, reduced bending modulus 2.4e-3, lambda = 1) starts flat on the mid-plane (axis along x, the
velocity gradient) in unbounded shear, or between two walls W = WALLS apart (laterally unbounded),
and is run for T_END strain units at each order p (upsample 3, ROS2 at dt = 0.01, as
data/scenes/rbc-pair-skalak.toml). Each run goes to OUT/p<P>/ and continues from its checkpoint
when run again (bics run --resume), so a long study can be stopped and restarted. From each run's
diagnostics it reports, from T_FROM on (default: a third of T_END; with two tumbles or more, over
the whole tumbles):

  - the number of tumbles (passes of the orientation angle through upright) and, for two or more,
    the tumbling period (the mean time between them);
  - for a cell that never turns through upright (tank-treading or swinging), the time-weighted mean
    of the inclination (the orientation angle in the shear plane, pi/2 is upright) and its range
    (the swinging amplitude);
  - the mean, smallest and largest deformation D;
  - the wall seconds per strain unit.

Writes OUT/rbc-single.csv in the shared columns case,quantity,param,value,error,seconds, where
error is the difference from the finest p run, and prints the table.
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bics_study import ENV  # noqa: E402
from plot_pair import tumbles  # noqa: E402


def scene(p, t_end, walls, ca):
    domain = 'walls = "none"' if walls is None else f'walls = "two"\ngap = {walls}'
    return f"""# one RBC in shear (scripts/rbc_single.py)
[domain]
{domain}

[[cell]]
model = "rbc"
reduced_volume = 0.64
law = "skalak"
C = 200.0
Ca = {ca}
bending = 0.0024
axis = [1.0, 0.0, 0.0]
center = [0.0, 0.0, 0.0]

[numerics]
p = {p}
upsample = 3
integrator = "ros2"
dt = 0.01
precondition_every = 20
t_end = {t_end}

[output]
every = 0.1
checkpoint_every = 1.0
"""


def run(bics, out, p, t_end, walls, ca):
    """Runs (or continues) the order-p cell; returns its diagnostics columns and wall seconds."""
    path = os.path.join(out, f"p{p}")
    toml = path + ".toml"
    with open(toml, "w") as f:
        f.write(scene(p, t_end, walls, ca))
    done = os.path.exists(os.path.join(path, "summary.json"))
    args = [bics, "run", toml, "-o", path] + (["--resume"] if os.path.isdir(path) else [])
    if not done:
        print(f"p = {p}: running to t = {t_end} in {path}", flush=True)
        r = subprocess.run(args, env=ENV, text=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        if r.returncode != 0:
            last = [l for l in r.stderr.strip().splitlines() if l.startswith("bics: error")]
            print(f"p = {p}: the run failed: {last[-1] if last else r.stderr[-500:]}", flush=True)
            return None, float("nan")
    with open(os.path.join(path, "diagnostics.csv")) as f:
        rows = list(csv.DictReader(f))
    cols = {k: [float(r[k]) for r in rows] for k in ("t", "cell1_D", "cell1_angle")}
    with open(os.path.join(path, "summary.json")) as f:
        import json
        s = json.load(f)
    seconds = float(s.get("wall_seconds", s.get("elapsed_seconds", float("nan"))))
    return cols, seconds


def observe(cols, t_from):
    t, D, a = cols["t"], cols["cell1_D"], cols["cell1_angle"]
    turns = [s for s in tumbles(t, a) if s >= t_from]
    obs = {"tumbles": float(len(turns))}
    if len(turns) >= 2:
        obs["tumbling period"] = (turns[-1] - turns[0]) / (len(turns) - 1)
        t0, t1 = turns[0], turns[-1]
    else:
        t0, t1 = t_from, t[-1]
    sel = [i for i in range(len(t)) if t0 <= t[i] <= t1]
    if len(sel) < 2:
        return obs
    w = [(t[min(i + 1, len(t) - 1)] - t[max(i - 1, 0)]) / 2 for i in sel]
    mean = lambda x: sum(wi * x[i] for wi, i in zip(w, sel)) / sum(w)  # noqa: E731
    obs["D mean"] = mean(D)
    obs["D min"] = min(D[i] for i in sel)
    obs["D max"] = max(D[i] for i in sel)
    if not turns:  # tank-treading or swinging: the inclination is defined throughout
        obs["inclination mean / pi"] = mean(a) / math.pi
        obs["inclination range / pi"] = (max(a[i] for i in sel) - min(a[i] for i in sel)) / math.pi
    return obs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="out/rbc-single")
    ap.add_argument("--p", default="8,12", help="comma-separated orders")
    ap.add_argument("--t-end", type=float, default=30.0)
    ap.add_argument("--t-from", type=float, default=None, help="start of the measurement (default: T_END/3)")
    ap.add_argument("--walls", type=float, default=None, help="gap W/R between two walls (default: unbounded)")
    ap.add_argument("--ca", type=float, default=0.15, help="capillary number in G_s units")
    ap.add_argument("--bics", default="build/release/bics")
    a = ap.parse_args()
    try:
        ps = [int(x) for x in a.p.split(",")]
    except ValueError:
        sys.exit(f"--p takes comma-separated orders such as 8,12 (got '{a.p}')")
    if not os.path.exists(a.bics):
        sys.exit(f"{a.bics}: no bics binary there; build first (bash scripts/build.sh) or give --bics")
    os.makedirs(a.out, exist_ok=True)
    t_from = a.t_end / 3 if a.t_from is None else a.t_from
    results = {}
    for p in ps:
        t0 = time.time()
        cols, seconds = run(a.bics, a.out, p, a.t_end, a.walls, a.ca)
        if cols is None:
            results[p] = ({"failed": float("nan")}, float("nan"))
            continue
        if not math.isfinite(seconds):
            seconds = time.time() - t0
        results[p] = (observe(cols, t_from), seconds / max(cols["t"][-1], 1e-300))
    finest = results[max(p for p in ps if "failed" not in results[p][0])][0] if any("failed" not in results[p][0] for p in ps) else {}
    case = f"rbc-single-{'unbounded' if a.walls is None else f'W{a.walls:g}'}-Ca{a.ca:g}"
    with open(os.path.join(a.out, "rbc-single.csv"), "w") as f:
        f.write("case,quantity,param,value,error,seconds\n")
        print(f"{'p':>3} {'quantity':<26} {'value':>12} {'- finest':>12} {'s per unit':>11}")
        for p in ps:
            obs, per_unit = results[p]
            for q, v in obs.items():
                err = v - finest[q] if q in finest else float("nan")
                f.write(f"{case},{q},p={p},{v:.6g},{err:.3g},{per_unit:.4g}\n")
                print(f"{p:>3} {q:<26} {v:>12.6g} {err:>12.3g} {per_unit:>11.4g}")
    print(f"wrote {os.path.join(a.out, 'rbc-single.csv')}")


if __name__ == "__main__":
    main()

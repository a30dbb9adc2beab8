"""bics study: convergence ladders of a whole scene.

    bics study SCENE --vary KEY=V1,V2,... [--vary KEY=...] --observe OBS[,OBS...] [--set KEY=V ...]
               [-o DIR] [--jobs N]

Each --vary is a ladder of one scene key, the others as in SCENE, its values in order from coarse
to fine (the last is the reference). Each --set KEY=V changes one key of SCENE for every run (the
same ladder at another setting: --set numerics.load_upsample=4). KEY is a scene key as `bics check` names it: numerics.p,
numerics.dt, numerics.upsample, numerics.wall_order, numerics.kernel_tol, domain.box ([12,27]),
flow.shear_rate, cell.Ca (every cell), cell2.Ca (the second cell only), ...

OBS is a diagnostics.csv column with a rule:
    COL@t=T          the value at time T (linear between rows)
    COL@mean(A,B)    the time average over [A, B]
    COL@slope(A,B)   the least-squares slope over [A, B] (a migration velocity: cell1_x@slope(2,4))
    COL@end          the value at the end of the run
    COL@limit(L)     the limit the column relaxes to, fitted as bics pair --rule fit does with
                     windows L, 1.5 L, 2 L (the run must cover 3 L; the fit's error bar is printed)
    pair.dz0         a pair's stationary distance: dZ@limit(20) from dZ's first maximum on, as bics
                     pair's fit rule (a pair started below its distance overshoots it)

For each run it reports the value, its difference from the ladder's last run, the observed order
between successive differences (with the parameter as the step size h, or 1/p for orders), a
Richardson estimate of the converged value where three or more runs allow, and the run's wall
seconds. Writes DIR/study.csv (columns case,quantity,param,value,error,seconds; the orders and
estimates in DIR/study-orders.csv) and DIR/study.png (the error against the cost). Every scene is
checked (`bics check`) before anything runs; runs already finished in DIR with the same scene are
reused, unfinished ones continued (--resume), so an interrupted study goes on where it stopped.
A run that fails (one that goes unstable, say) is reported with its reason, its rows nan, and
the ladder goes on; DIR/<case>/failed.txt keeps the reason, so that a rerun reports it again
without running (remove the file to try again).
"""
import argparse
import concurrent.futures
import json
import math
import os
import re
import subprocess
import sys
import time
import tomllib

import numpy as np

from . import relaxation
from .errors import FormatError
from .scene import Scene, value_text
from .table import read_columns

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


class StudyError(Exception):
    """A user's mistake: the message names it and the fix."""


# --- scenes ---------------------------------------------------------------------------------------

def parse_values(text):
    """V1,V2,... where a value may be a bracketed list ([12,27]) or a quoted string."""
    out, depth, cur = [], 0, ""
    for ch in text:
        if ch == "[":
            depth += 1
        elif ch == "]":
            depth -= 1
        if ch == "," and depth == 0:
            out.append(cur)
            cur = ""
        else:
            cur += ch
    out.append(cur)
    vals = []
    for v in out:
        v = v.strip()
        if not v:
            raise StudyError(f"an empty value in '{text}'")
        try:
            vals.append(tomllib.loads(f"v = {v}")["v"])
        except tomllib.TOMLDecodeError:
            vals.append(v)  # a bare word: a string (law = skalak)
    return vals


# --- observables ------------------------------------------------------------------------------------

OBS = re.compile(r"^(?P<col>[A-Za-z0-9_]+)@(?:t=(?P<t>[-0-9.eE+]+)|mean\((?P<ma>[-0-9.eE+]+),(?P<mb>[-0-9.eE+]+)\)"
                 r"|slope\((?P<sa>[-0-9.eE+]+),(?P<sb>[-0-9.eE+]+)\)|limit\((?P<lw>[0-9.eE+]+)\)|(?P<end>end))$")
# named observables, parsed: pair.dz0 is dZ@limit(20) from dZ's first maximum on, as bics pair's fit rule
ALIASES = {"pair.dz0": ("dZ", "limit", (20.0, True))}


def parse_observable(text):
    if text.strip() in ALIASES:
        return ALIASES[text.strip()]
    m = OBS.match(text.strip())
    if not m:
        raise StudyError(f"--observe {text}: not COL@t=T, COL@mean(A,B), COL@slope(A,B), COL@limit(L), COL@end "
                         "or pair.dz0 (for instance cell1_D@t=5 or dZ@mean(20,30))")
    g = m.groupdict()
    if g["lw"] is not None:
        if not float(g["lw"]) > 0:
            raise StudyError(f"--observe {text}: the fit window L of limit(L) must be positive")
        return g["col"], "limit", (float(g["lw"]),)
    if g["t"] is not None:
        return g["col"], "t", (float(g["t"]),)
    if g["ma"] is not None:
        return g["col"], "mean", (float(g["ma"]), float(g["mb"]))
    if g["sa"] is not None:
        return g["col"], "slope", (float(g["sa"]), float(g["sb"]))
    return g["col"], "end", ()


def _label(obs):
    col, rule, args = obs
    if rule == "t":
        return f"{col}@t={args[0]:g}"
    if rule == "end":
        return f"{col}@end"
    if rule == "limit":
        return f"{col}@limit({args[0]:g})"
    return f"{col}@{rule}({args[0]:g},{args[1]:g})"


_COLUMN = re.compile(r"^(t|step|dt|gmres_iterations|dX|dY|dZ|gap|cell(?P<i>[0-9]+)_(x|y|z|vx|vy|vz|D|angle|volume_error|area_error|Sxx|Sxz))$")


def check_column(col, scene, name):
    """The diagnostics.csv columns a run of this scene writes (docs/user-guide.md)."""
    m = _COLUMN.match(col)
    cells = len(scene.cells)
    if not m:
        raise StudyError(f"--observe {col}: not a diagnostics.csv column (t, step, dt, gmres_iterations, cellI_x ... "
                         "cellI_D, cellI_angle, cellI_volume_error, cellI_Sxx, and with two cells dX, dY, dZ, gap)")
    if m.group("i") and not 1 <= int(m.group("i")) <= cells:
        raise StudyError(f"{name}: --observe {col}, but the scene has {cells} cells")
    if col in ("dX", "dY", "dZ", "gap") and cells != 2:
        raise StudyError(f"{name}: --observe {col} needs a scene of two cells (it has {cells})")


def latest_time(obs):
    col, rule, args = obs
    if rule == "limit":
        return 3.0 * args[0]  # the first estimate with an error bar
    return args[-1] if args else 0.0


def observe(cols, obs, where):
    col, rule, args = obs
    if col not in cols:
        raise StudyError(f"{where}: no column {col} in diagnostics.csv (columns: {', '.join(cols)})")
    t, v = cols["t"], cols[col]
    if rule == "end":
        return float(v[-1])
    if rule == "limit":
        # a window whose values stay within 0.25 % counts as its own limit, as in bics pair at
        # its default accuracy
        from_max = len(args) > 1 and args[1]
        got = relaxation.limit(t, v, args[0], flat=0.0025 * abs(float(v[-1])), from_first_maximum=from_max)
        if got is None:
            turned = " from its first maximum on" if from_max else ""
            raise StudyError(f"{where}: no limit of {col} with an error bar (the run must cover 3 x {args[0]:g} time "
                             f"units{turned}, to t = {t[-1]:g} now, and {col} must relax: the fits saw no decay); "
                             "run longer or use another observable")
        print(f"bics study: {where}: {col}@limit({args[0]:g}) = {got[1]:.8g} +- {got[2]:.2g} (at t = {got[0]:g})",
              file=sys.stderr)
        return float(got[1])
    if args[-1] > t[-1] + 1e-9:
        raise StudyError(f"{where}: the run ends at t = {t[-1]:g}, before {args[-1]:g}")
    if rule == "t":
        return float(np.interp(args[0], t, v))
    a, b = args
    if not b > a:
        raise StudyError(f"{col}@{rule}({a:g},{b:g}): the window must have b > a")
    m = (t >= a - 1e-9) & (t <= b + 1e-9)
    if m.sum() < 2:
        raise StudyError(f"{where}: fewer than two rows in [{a:g}, {b:g}]")
    tt, vv = t[m], v[m]
    if rule == "mean":
        return float(np.trapz(vv, tt) / (tt[-1] - tt[0]))
    return float(np.polyfit(tt, vv, 1)[0])


# --- runs ---------------------------------------------------------------------------------------

def run_case(bics, case_dir, text, ranks):
    """Runs (or reuses, or continues) one case; returns (diagnostics columns, wall seconds, None), or
    (None, nan, the reason) for a run that failed (one that went unstable, say): the ladder goes on."""
    scene = os.path.join(case_dir, "scene.toml")
    out = os.path.join(case_dir, "run")
    summary = os.path.join(out, "summary.json")
    failed = os.path.join(case_dir, "failed.txt")
    if os.path.exists(failed):
        with open(failed) as f:
            return None, float("nan"), f.read().strip()
    if not os.path.exists(summary):
        cmd = ([ "mpirun", "-n", str(ranks), "--oversubscribe"] if ranks > 1 else []) + [bics, "run", scene, "-o", out]
        if os.path.isdir(out):
            cmd.append("--resume")
        r = subprocess.run(cmd, env=ENV, capture_output=True, text=True)
        if r.returncode != 0:
            errors = [line for line in r.stderr.splitlines() if "error:" in line]
            why = errors[-1].split("error:", 1)[1].strip() if errors else f"exit {r.returncode}"
            with open(failed, "w") as f:
                f.write(why + "\n")
            return None, float("nan"), why
    with open(summary) as f:
        seconds = float(json.load(f)["wall_seconds"])
    try:
        cols = read_columns(os.path.join(out, "diagnostics.csv"), required=("t",))
    except FormatError as e:
        raise StudyError(str(e)) from None
    return cols, seconds, None


def orders(params, values, key):
    """Observed orders between successive differences and a Richardson estimate (three runs or more)."""
    h = [1.0 / v if key.endswith(".p") or key.endswith("upsample") else v for v in params]
    out = []
    for i in range(len(values) - 2):
        d1, d2 = values[i] - values[i + 1], values[i + 1] - values[i + 2]
        try:
            r = h[i] / h[i + 1]
            q = math.log(abs(d1 / d2)) / math.log(r) if d1 != 0 and d2 != 0 and r != 1 else float("nan")
        except (TypeError, ZeroDivisionError, ValueError):
            q = float("nan")
        est = values[i + 2] - d2 / (r ** q - 1) if math.isfinite(q) and q > 0 else float("nan")
        out.append((q, est))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog="bics study", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("--vary", action="append", required=True, metavar="KEY=V1,V2,...")
    ap.add_argument("--observe", action="append", required=True, metavar="OBS[,OBS...]")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=V", help="a key of SCENE changed for every run")
    ap.add_argument("-o", "--out", default=None, help="the study's directory (default out/study-<scene>)")
    ap.add_argument("--jobs", type=int, default=1, help="runs at a time (default 1; at most the number of cores)")
    ap.add_argument("--ranks", type=int, default=1, help="MPI ranks per run (default 1)")
    a = ap.parse_args(argv)
    try:
        study(a)
    except StudyError as e:
        print(f"bics study: error: {e}", file=sys.stderr)
        return 1
    return 0


def study(a):
    bics = os.environ.get("BICS", "bics")
    if a.jobs < 1 or a.ranks < 1:
        raise StudyError("--jobs and --ranks must be at least 1")
    try:
        base = Scene.load(a.scene)
    except FormatError as e:
        raise StudyError(str(e)) from None
    for s in a.set:
        if "=" not in s:
            raise StudyError(f"--set {s}: give KEY=V as in numerics.load_upsample=4")
        key, value = s.split("=", 1)
        vals = parse_values(value)
        if len(vals) != 1:
            raise StudyError(f"--set {s}: one value (a ladder is --vary)")
        try:
            base = base.set(key.strip(), vals[0])
        except FormatError as e:
            raise StudyError(f"--set {e}") from None
    observables = [parse_observable(o) for group in a.observe for o in re.split(r",(?![^()]*\))", group)]
    ladders = []
    for v in a.vary:
        if "=" not in v:
            raise StudyError(f"--vary {v}: give KEY=V1,V2,... as in numerics.p=6,8,12")
        key, values = v.split("=", 1)
        vals = parse_values(values)
        if len(vals) < 2:
            raise StudyError(f"--vary {v}: a ladder needs two values or more")
        ladders.append((key.strip(), vals))
    out = a.out or os.path.join("out", "study-" + os.path.splitext(os.path.basename(a.scene))[0])
    os.makedirs(out, exist_ok=True)
    # the cases: one per ladder value; identical scenes (a ladder value equal to the base) run once
    cases = []
    for key, vals in ladders:
        for v in vals:
            try:
                scene = base.copy().set(key, v)
            except FormatError as e:
                raise StudyError(f"--vary {e}") from None
            name = f"{key}={value_text(v).replace(' ', '')}"
            cases.append((key, v, name, scene.text(), scene))
    # every scene checked before anything runs, and every observable's times within every run
    for key, v, name, text, scene in cases:
        d = os.path.join(out, re.sub(r"[^A-Za-z0-9_.=,+-]", "_", name))
        os.makedirs(d, exist_ok=True)
        path = os.path.join(d, "scene.toml")
        if os.path.exists(path) and open(path).read() != text and os.path.isdir(os.path.join(d, "run")):
            raise StudyError(f"{d} holds a run of another scene; remove it or choose another -o")
        with open(path, "w") as f:
            f.write(text)
        r = subprocess.run([bics, "check", path, "-o", os.path.join(d, "run")], env=ENV, capture_output=True, text=True)
        if r.returncode != 0:
            raise StudyError(f"{name}: the scene does not pass bics check:\n{r.stderr.strip()}")
        t_end = scene.get("numerics.t_end")
        for obs in observables:
            check_column(obs[0], scene, name)
            if t_end is not None and latest_time(obs) > t_end + 1e-9:
                raise StudyError(f"{name}: an observable needs t = {latest_time(obs):g}, the scene ends at t_end = {t_end:g}")
    # the runs
    t0 = time.time()
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {}
        for key, v, name, text, scene in cases:
            d = os.path.join(out, re.sub(r"[^A-Za-z0-9_.=,+-]", "_", name))
            futures[pool.submit(run_case, bics, d, text, a.ranks)] = (key, v, name)
        for fut in concurrent.futures.as_completed(futures):
            key, v, name = futures[fut]
            results[name] = fut.result()
            if results[name][2]:
                print(f"bics study: {name} failed: {results[name][2]}", file=sys.stderr)
            else:
                print(f"bics study: {name} done ({results[name][1]:.0f} s; {time.time() - t0:.0f} s so far)", file=sys.stderr)
    # the table
    rows, order_rows = [], []
    case_name = os.path.splitext(os.path.basename(a.scene))[0]
    for key, vals in ladders:
        names = [c[2] for c in cases if c[0] == key]
        for obs in observables:
            label = _label(obs)
            values = [observe(results[n][0], obs, os.path.join(out, n)) if results[n][0] is not None else float("nan")
                      for n in names]
            for n, v, val in zip(names, vals, values):
                rows.append((case_name, label, n, val, val - values[-1], results[n][1]))
            if all(isinstance(v, (int, float)) for v in vals):
                for i, (q, est) in enumerate(orders(vals, values, key)):
                    order_rows.append((case_name, label, f"{names[i]} .. {names[i + 2]}", q, est))
    with open(os.path.join(out, "study.csv"), "w") as f:
        f.write("case,quantity,param,value,error,seconds\n")
        for r in rows:
            f.write(f"{r[0]},{r[1]},{r[2]},{r[3]:.10g},{r[4]:.3e},{r[5]:.4g}\n")
    with open(os.path.join(out, "study-orders.csv"), "w") as f:
        f.write("case,quantity,params,observed_order,richardson_estimate\n")
        for r in order_rows:
            f.write(f"{r[0]},{r[1]},{r[2]},{r[3]:.3f},{r[4]:.10g}\n")
    print(f"{'quantity':<28} {'param':<26} {'value':>16} {'- last':>11} {'seconds':>9}")
    for r in rows:
        print(f"{r[1]:<28} {r[2]:<26} {r[3]:>16.10g} {r[4]:>11.3e} {r[5]:>9.1f}")
    for r in order_rows:
        print(f"{r[1]}: observed order {r[3]:.2f} over {r[2]}, Richardson estimate {r[4]:.10g}")
    _figure(rows, os.path.join(out, "study.png"))
    print(f"wrote {os.path.join(out, 'study.csv')}, study-orders.csv and study.png")
    failed = [(n, r[2]) for n, r in results.items() if r[2]]
    for n, why in failed:
        print(f"{n} failed (its rows are nan): {why}")


def _figure(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for q in sorted({r[1] for r in rows}):
        pts = [(r[5], abs(r[4])) for r in rows if r[1] == q and r[4] != 0]
        if pts:
            ax.loglog(*zip(*pts), "o-", label=q)
    ax.set_xlabel("wall seconds of the run")
    ax.set_ylabel("|value - the ladder's last|")
    ax.set_title("what accuracy costs")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""scripts/plot_pair.py --summary on a made-up pair whose tumbles, period means and extrema are known.

Both cells turn at -pi/9 per strain unit from angle 0, so they pass through upright (-pi/2) at
t = 4.5 + 9 k; dZ = 8 + 0.2 sin(2 pi (t - 4.5) / 18) + 0.001 t swings over two tumbles and drifts by
1e-3 R per strain unit, so over the periods of two tumbles from t = 4.5 its means are exactly
8 + 0.001 (t0 + 9) (the trapezoidal rule on rows 0.5 apart integrates the whole sine period exactly),
rising by 0.0010 R per strain unit; its maxima 8.2 + 0.001 t at t = 9 + 18 k.

usage: plot_pair_summary.py scripts/plot_pair.py"""
import math
import os
import re
import subprocess
import sys
import tempfile

script = sys.argv[1]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAILED:", what)


def wrap(a):
    """into (-pi/2, pi/2], as bics reports a cell's orientation in the shear plane"""
    return a - math.pi * math.ceil(a / math.pi - 0.5)


def run(*args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True)


with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "diagnostics.csv")
    with open(path, "w") as f:
        f.write("t,cell1_x,cell1_y,cell1_z,cell1_D,cell1_angle,cell1_volume_error,cell1_area_error,"
                "cell2_x,cell2_y,cell2_z,cell2_D,cell2_angle,cell2_volume_error,cell2_area_error,dX,dY,dZ,gap\n")
        for i in range(0, 121):
            t = 0.5 * i
            phase = 2 * math.pi * (t - 4.5) / 18
            dz = 8 + 0.2 * math.sin(phase) + 0.001 * t
            dx = 0.02 * math.sin(phase)
            angle = wrap(-math.pi / 9 * t)
            ve = -3e-5 if i == 7 else 1e-6
            ae = 4e-4 if i == 11 else -1e-6
            y = 2e-9 if i == 13 else 0.0
            f.write(f"{t},{-dx},{y},{-dz / 2},0.5,{angle},{ve},{ae},{dx},{-y},{dz / 2},0.5,{angle},{ve},{ae},"
                    f"{dx},0,{dz},{dz - 2}\n")

    r = run(path, "--summary", "--period", "2")
    out = r.stdout
    print(out)
    check(r.returncode == 0, f"--summary exits 0 (got {r.returncode}: {r.stderr})")
    check("cell 1: |volume error| <= 3.00e-05, |area error| <= 4.00e-04, |y| <= 2.00e-09 R" in out,
          "cell 1's largest volume error, area error and |y|")
    m = re.search(r"tumbles \(through upright\) at t = ([0-9., ]+)\n", out)
    got = [float(v) for v in m.group(1).split(",")] if m else []
    want = [4.5 + 9 * k for k in range(7)]
    check(len(got) == len(want) and all(abs(a - b) < 1e-6 for a, b in zip(got, want)),
          f"tumbles at 4.5 + 9 k (got {got})")
    check("cell 2 tumbles within 0.01 of cell 1" in out, "cell 2 tumbles with cell 1")
    check("closest gap 5.800 R at t = 0\n" in out, "closest gap (dZ = 7.8 at t = 0)")
    periods = re.findall(r"  ([0-9.]+) \.\.\. ([0-9.]+): ([0-9.]+) R; ([0-9.]+) \(t = ([0-9.]+)\) \.\.\. "
                         r"([0-9.]+) \(t = ([0-9.]+)\); dX ([-+0-9.]+) \.\.\. ([-+0-9.]+)(; ([-+0-9.]+) R per)?", out)
    check(len(periods) == 3, f"three whole periods of two tumbles in t = 0 ... 60 (got {len(periods)})")
    for k, p in enumerate(periods):
        t0 = 4.5 + 18 * k
        check(abs(float(p[0]) - t0) < 0.01 and abs(float(p[1]) - t0 - 18) < 0.01, f"period {k} spans {t0} ... {t0 + 18}")
        check(abs(float(p[2]) - (8 + 0.001 * (t0 + 9))) < 1e-4, f"period {k}'s mean {p[2]}")
        check(abs(float(p[5]) - (8.2 + 0.001 * (t0 + 4.5))) < 1e-3 and abs(float(p[6]) - (t0 + 4.5)) < 1e-9,
              f"period {k}'s maximum {p[5]} at {p[6]}")
        check(abs(float(p[7]) + 0.02) < 1e-4 and abs(float(p[8]) - 0.02) < 1e-4, f"period {k}'s dX range")
        if k > 0:
            check(p[10] == "+0.0010", f"period {k}'s drift {p[10]} R per strain unit")
    check("(t = 58.50 ... 60 is not a whole period and is left out)" in out, "the unfinished period is named")

    r = run(path, "--summary", "--from", "10")
    check("periods of 1 tumble(s) from t = 13.50:" in r.stdout, "--from starts at the first tumble after it")
    check("closest gap 5.800 R at t = 0; from t = 10: 5.818 R at t = 18" in r.stdout, "closest gap from --from")

    sphere = os.path.join(tmp, "spheres.csv")
    with open(path) as f, open(sphere, "w") as g:
        head = f.readline()
        g.write(head)
        iD = head.strip().split(",").index("cell1_D")
        for line in f:
            v = line.strip().split(",")
            v[iD] = "0"
            g.write(",".join(v) + "\n")
    r = run(sphere, "--summary")
    check(r.returncode == 0 and "D < 1e-3: its orientation is not defined, no tumbles" in r.stdout
          and "tumbles (through upright)" not in r.stdout, "no tumbles for spherical cells")

    r = run(path, "--summary", "--period", "0")
    check(r.returncode != 0 and "--period takes a whole number of tumbles" in r.stderr, "--period 0 refused")
    r = run(path)
    check(r.returncode != 0 and "give either a figure to write or --summary" in r.stderr, "no figure, no --summary refused")
    r = run(os.path.join(tmp, "missing.csv"), "--summary")
    check(r.returncode != 0 and "missing.csv" in r.stderr and "Traceback" not in r.stderr, "a missing file named, no traceback")

if failures:
    sys.exit(f"plot_pair_summary: {len(failures)} check(s) failed")
print("plot_pair_summary: all checks passed")

#!/usr/bin/python3
"""Run bench_sh and fit the cost exponent k in time ~ p^k for each benchmark (p >= 16).

    /usr/bin/python3 scripts/bench_exponents.py build/release/bench/bench_sh
"""
import csv
import io
import math
import subprocess
import sys
from collections import defaultdict


def main(exe):
    out = subprocess.run([exe, "--benchmark_format=csv", "--benchmark_repetitions=3",
                          "--benchmark_report_aggregates_only=true"],
                         check=True, capture_output=True, text=True).stdout
    lines = out[out.index("name,"):]
    series = defaultdict(list)
    for row in csv.DictReader(io.StringIO(lines)):
        name = row["name"]
        if not name.endswith("_median") or "/" not in name:
            continue
        base, p = name[: -len("_median")].split("/")[:2]
        series[base].append((int(p), float(row["real_time"]) * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3}[row["time_unit"]]))
    ps = sorted({p for pts in series.values() for p, _ in pts})
    print("| operation | " + " | ".join(f"p = {p}" for p in ps) + " | exponent (p >= 16) |")
    print("|---" * (len(ps) + 2) + "|")
    for base, pts in series.items():
        pts.sort()
        fit = [(math.log(p), math.log(t)) for p, t in pts if p >= 16]
        n = len(fit)
        sx = sum(x for x, _ in fit); sy = sum(y for _, y in fit)
        sxx = sum(x * x for x, _ in fit); sxy = sum(x * y for x, y in fit)
        k = (n * sxy - sx * sy) / (n * sxx - sx * sx) if n >= 2 else float("nan")
        times = dict(pts)
        cells = " | ".join(f"{times[p] * 1e6:.1f} us" if p in times else "-" for p in ps)
        print(f"| {base[3:]} | {cells} | {k:.2f} |")

if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/release/bench/bench_sh")

#!/usr/bin/python3
"""Plot the pair separation dZ(t) and dX(t) of a two-cell run (bics run ... diagnostics.csv).

    /usr/bin/python3 scripts/plot_pair.py out/default/diagnostics.csv out/default/pair.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src, dst):
    with open(src) as f:
        rows = list(csv.DictReader(f))
    if not rows or "dZ" not in rows[0]:
        sys.exit(f"{src}: no dX/dZ columns (a two-cell run writes them)")
    t = [float(r["t"]) for r in rows]
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.4))
    a.plot(t, [float(r["dZ"]) for r in rows])
    a.set_xlabel("t (1/shear rate)")
    a.set_ylabel("dZ / R (flow direction)")
    b.plot(t, [float(r["dX"]) for r in rows])
    b.set_xlabel("t (1/shear rate)")
    b.set_ylabel("dX / R (half the gradient offset)")
    for ax in (a, b):
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)
    print(f"wrote {dst}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_pair.py diagnostics.csv figure.png")
    main(sys.argv[1], sys.argv[2])

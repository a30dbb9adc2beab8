#!/usr/bin/python3
"""Plot a `bics accuracy STUDY --csv` table: error versus param, one panel per quantity.

    build/release/bics accuracy surface --csv > surface.csv
    /usr/bin/python3 scripts/plot_accuracy.py surface.csv docs/figures/accuracy-surface.png
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src, dst):
    data = defaultdict(lambda: defaultdict(list))
    with open(src) as f:
        for row in csv.DictReader(f):
            data[row["quantity"]][row["case"]].append((float(row["param"]), float(row["error"])))
    quantities = list(data)
    fig, axes = plt.subplots(1, len(quantities), figsize=(4 * len(quantities), 3.6), squeeze=False)
    for ax, q in zip(axes[0], quantities):
        for case, pts in data[q].items():
            pts.sort()
            ax.semilogy([p for p, _ in pts], [max(e, 1e-17) for _, e in pts], "o-", ms=3, label=case)
        ax.set_title(q)
        ax.set_xlabel("p")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("error")
    axes[0][-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_accuracy.py TABLE.csv FIGURE.png")
    main(sys.argv[1], sys.argv[2])

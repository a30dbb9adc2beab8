#!/usr/bin/python3
"""The stationary pair distance dZ0/W against the gap W from finished gaps of bics pair studies, with
their error bars and the paper's theory (the stable 1.805 W), in one figure.

    /usr/bin/python3 scripts/plot_pair_distances.py -o FIGURE.png STUDY[:W1,W2,...] [STUDY[:W...] ...]
        [--label TEXT] [--mark W,VALUE,TEXT ...]

Each STUDY is a `bics pair` output directory; with :W1,W2 only those gaps are taken from it (a
study whose other gaps were run again from another start). A gap taken twice is an error, and so
is one that is not finished or not stationary. --mark adds a point of another origin (a value
converged in p, say) with its own legend entry. Prints the points it plots.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import bics  # noqa: E402

THEORY = 1.805  # the paper's stable distance, dZ0/W


def points(specs):
    out = {}
    for spec in specs:
        path, _, gaps = spec.partition(":")
        study = bics.read_pair_study(path)
        wanted = [float(w) for w in gaps.split(",")] if gaps else [w for w in study.table["W_over_R"]]
        for W in wanted:
            r = study.result(W)
            if r is None:
                sys.exit(f"plot_pair_distances: {path} has no finished gap W = {W:g}")
            if r["stationary"] != "yes":
                sys.exit(f"plot_pair_distances: {path}: W = {W:g} is not stationary (it ran to t = {r['strain_units']:g})")
            if W in out:
                sys.exit(f"plot_pair_distances: W = {W:g} is taken from both {out[W][2]} and {path}")
            err = r.get("dZ0_error_over_R")
            err = float(err) / W if err not in (None, "") and err == err else 0.0
            out[W] = (float(r["dZ0_over_W"]), err, path)
    return dict(sorted(out.items()))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("studies", nargs="+", metavar="STUDY[:W1,W2,...]")
    ap.add_argument("-o", "--out", required=True, help="the figure (PNG)")
    ap.add_argument("--label", default="bics", help="the legend's name of the points")
    ap.add_argument("--mark", action="append", default=[], metavar="W,VALUE,TEXT", help="another point, e.g. 3,1.8342,converged")
    a = ap.parse_args()
    pts = points(a.studies)
    print("W_over_R,dZ0_over_W,error_over_W,study")
    for W, (z, e, path) in pts.items():
        print(f"{W:g},{z:.5f},{e:.5f},{path}")
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    Ws = list(pts)
    ax.errorbar(Ws, [pts[w][0] for w in Ws], yerr=[pts[w][1] for w in Ws], fmt="o", capsize=3, label=a.label)
    for m in a.mark:
        parts = m.split(",", 2)
        if len(parts) != 3:
            sys.exit(f"plot_pair_distances: --mark takes W,VALUE,TEXT (got '{m}')")
        ax.plot([float(parts[0])], [float(parts[1])], "s", mfc="none", ms=7, label=parts[2])
    lo, hi = min(Ws) - 0.3, max(Ws) + 0.3
    ax.plot([lo, hi], [THEORY, THEORY], "k--", lw=1, label="the paper's theory, 1.805 W")
    ax.set_xlim(lo, hi)
    ax.set_xlabel("gap W / R")
    ax.set_ylabel("stationary distance dZ0 / W")
    ax.legend(frameon=False, fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)
    print("wrote", a.out)


main()

"""A bics run directory: diagnostics.csv, summary.json, run.h5 (the saved surfaces), checkpoints."""
import glob
import json
import os

import h5py
import numpy as np

from .errors import FormatError
from .table import read_columns


class Run:
    """What `bics run SCENE -o DIR` wrote into DIR."""

    def __init__(self, path):
        self.path = path
        if not os.path.isdir(path):
            raise FormatError(f"{path}: no such run directory")
        diag = os.path.join(path, "diagnostics.csv")
        if not os.path.exists(diag):
            raise FormatError(f"{path}: no diagnostics.csv: not a bics run directory, or a run that has not started")
        self.diagnostics = read_columns(diag, required=("t", "step"))
        summary = os.path.join(path, "summary.json")
        self.summary = None  # written when the run ends
        if os.path.exists(summary):
            try:
                with open(summary) as f:
                    self.summary = json.load(f)
            except (OSError, json.JSONDecodeError) as e:
                raise FormatError(f"{summary}: not readable JSON ({e})") from None
        self.checkpoints = sorted(glob.glob(os.path.join(path, "checkpoint-*.h5")))

    @property
    def finished(self):
        return self.summary is not None

    @property
    def cells(self):
        """The number of cells (from the diagnostics' columns)."""
        n = 0
        while f"cell{n + 1}_x" in self.diagnostics:
            n += 1
        return n

    def cell(self, i):
        """Cell i's columns (1-based, as in diagnostics.csv) without their prefix: x, y, z, vx, ..., D, angle."""
        prefix = f"cell{i}_"
        out = {k[len(prefix):]: v for k, v in self.diagnostics.items() if k.startswith(prefix)}
        if not out:
            raise FormatError(f"{self.path}/diagnostics.csv: no cell {i} (the run has {self.cells} cells)")
        out["t"] = self.diagnostics["t"]
        return out

    def frames(self):
        """The saved surfaces of run.h5: a list of (t, step, [points of each cell, (n, 3) arrays])."""
        h5 = os.path.join(self.path, "run.h5")
        if not os.path.exists(h5):
            return []
        out = []
        with h5py.File(h5, "r") as f:
            if "frames" not in f:
                raise FormatError(f"{h5}: no frames group: not a bics run.h5")
            for name in sorted(f["frames"]):
                g = f["frames"][name]
                cells = int(g.attrs["cells"])
                pts = [np.asarray(g[f"cell_{i + 1}"][()]) for i in range(cells)]
                out.append((float(g.attrs["time"]), int(g.attrs["step"]), pts))
        return out


def read_run(path):
    return Run(path)

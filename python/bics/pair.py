"""A bics pair study directory: pair.csv (one row per finished gap) and each gap's orbit-W*.csv."""
import glob
import os
import re

from .errors import FormatError
from .table import read_columns


class PairStudy:
    """What `bics pair -o DIR` wrote into DIR."""

    def __init__(self, path):
        self.path = path
        if not os.path.isdir(path):
            raise FormatError(f"{path}: no such study directory")
        table = os.path.join(path, "pair.csv")
        self.table = read_columns(table, required=("W_over_R", "dZ0_over_W")) if os.path.exists(table) else None
        self.orbits = {}
        for f in sorted(glob.glob(os.path.join(path, "orbit-W*.csv"))):
            m = re.search(r"orbit-W([0-9.]+)\.csv$", f)
            if m:
                self.orbits[float(m.group(1))] = read_columns(f, required=("t", "dX", "dZ"))
        if self.table is None and not self.orbits:
            raise FormatError(f"{path}: neither pair.csv nor an orbit-W*.csv: not a bics pair study")

    @property
    def gaps(self):
        """Every gap with an orbit, finished or not."""
        return sorted(self.orbits)

    def result(self, W):
        """The finished gap's row of pair.csv as a dict, or None while it is not finished."""
        if self.table is None:
            return None
        for i, w in enumerate(self.table["W_over_R"]):
            if abs(w - W) < 1e-9:
                return {k: v[i] for k, v in self.table.items()}
        return None


def read_pair_study(path):
    return PairStudy(path)

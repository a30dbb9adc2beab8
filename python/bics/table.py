"""CSV tables, by column: numbers as float arrays, text columns (such as pair.csv's stationary) as str arrays."""
import csv

import numpy as np

from .errors import FormatError


def read_columns(path, required=()):
    """The columns of a CSV file as a dict of numpy arrays, in file order."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise FormatError(f"{path}: cannot read it ({e.strerror})") from None
    if not rows:
        raise FormatError(f"{path}: empty, no header")
    header, body = rows[0], rows[1:]
    for name in required:
        if name not in header:
            raise FormatError(f"{path}: no column '{name}' (columns: {', '.join(header)})")
    for i, r in enumerate(body):
        if len(r) != len(header):
            raise FormatError(f"{path}:{i + 2}: {len(r)} fields, the header has {len(header)}")
    out = {}
    for j, name in enumerate(header):
        col = [r[j] for r in body]
        try:
            out[name] = np.array([float(v) for v in col])
        except ValueError:
            if name in required:
                bad = next(i for i, v in enumerate(col) if not _is_number(v))
                raise FormatError(f"{path}:{bad + 2}: column '{name}' holds '{col[bad]}', not a number") from None
            out[name] = np.array(col, dtype=str)
    return out


def _is_number(v):
    try:
        float(v)
        return True
    except ValueError:
        return False

"""bics checkpoints (checkpoint-*.h5 of bics run, state-W*.h5 of bics pair), format 2."""
import dataclasses
import os

import h5py
import numpy as np

from .errors import FormatError

_FNV_OFFSET, _FNV_PRIME, _MASK = 1469598103934665603, 1099511628211, (1 << 64) - 1
# the datasets in the order they are written, which is the order of the checksum
_DATASETS = ("header", "coefficients", "initial_volumes", "initial_areas", "wall_seconds")


def num_lm(p):
    """The number of coefficients of a real field of order p (0 <= m <= l <= p)."""
    return (p + 1) * (p + 2) // 2


def lm_index(p, l, m):
    """Where the coefficient (l, m) lies in an expansion of order p (m-major, as bics stores it)."""
    return m * (p + 1) - m * (m - 1) // 2 + (l - m)


def _fnv1a(chunks):
    h = _FNV_OFFSET
    for b in chunks:
        for byte in b:
            h = ((h ^ byte) * _FNV_PRIME) & _MASK
    return f"{h:016x}"


@dataclasses.dataclass
class Checkpoint:
    path: str
    time: float
    dt: float
    step: int
    p: int                       # order of the cells' spherical-harmonic expansions
    coefficients: np.ndarray     # complex, (cells, 3, (p + 1)(p + 2)/2): each cell's x, y, z expansions, m >= 0, lm_index order
    initial_volumes: np.ndarray
    initial_areas: np.ndarray
    wall_seconds: float
    definition: dict             # what defines the run (key -> value text), as --resume compares it
    format: int

    @property
    def cells(self):
        return self.coefficients.shape[0]


def _attr(f, name):
    v = f.attrs.get(name)
    return v.decode() if isinstance(v, bytes) else (None if v is None else str(v))


def read_checkpoint(path, verify=True):
    """Reads a checkpoint; with verify (the default) its checksum must match, as bics itself requires."""
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise FormatError(f"{path}: not a readable HDF5 file ({e})") from None
    with f:
        data = {}
        for name in _DATASETS:
            if name not in f:
                raise FormatError(f"{path}: no dataset '{name}': not a bics checkpoint")
            data[name] = np.asarray(f[name][()], dtype="<f8").ravel()
        definition_text = _attr(f, "definition") or ""
        fmt = int(_attr(f, "format") or 1)
        checksum = _attr(f, "checksum")
    if verify and fmt >= 2:
        if checksum is None:
            raise FormatError(f"{path}: no checksum")
        got = _fnv1a([data[n].tobytes() for n in _DATASETS] + [definition_text.encode()])
        if got != checksum:
            raise FormatError(f"{path}: damaged (checksum {got}, stored {checksum})")
    header = data["header"]
    if header.size != 5:
        raise FormatError(f"{path}: a header of {header.size} values, not 5")
    time, dt, step, cells, p = header[0], header[1], int(header[2]), int(header[3]), int(header[4])
    c = data["coefficients"]
    per = 3 * num_lm(p) * 2
    if c.size != cells * per:
        raise FormatError(f"{path}: {c.size} coefficient values, not {cells * per} for {cells} cells at p = {p}")
    coefficients = (c[0::2] + 1j * c[1::2]).reshape(cells, 3, num_lm(p))
    definition = {}
    for line in definition_text.splitlines():
        if " = " in line:
            k, v = line.split(" = ", 1)
            definition[k] = v
    return Checkpoint(path, float(time), float(dt), step, p, coefficients, data["initial_volumes"], data["initial_areas"],
                      float(data["wall_seconds"][0]), definition, fmt)


def moved(ck, cell, shift):
    """A copy of the checkpoint with one cell (0-based) moved by the vector shift, its shape unchanged:
    the (0, 0) coefficient of each coordinate (orthonormal Y00 = 1/sqrt(4 pi)) shifted."""
    c = ck.coefficients.copy()
    for k in range(3):
        c[cell, k, lm_index(ck.p, 0, 0)] += shift[k] * np.sqrt(4.0 * np.pi)
    return dataclasses.replace(ck, coefficients=c)


def _string_attr(f, name, value):
    # a fixed-length, null-terminated string, as bics writes (and reads) its attributes
    b = value.encode()
    f.attrs.create(name, np.array(b, dtype=f"S{len(b) + 1}"))


def write_checkpoint(path, ck):
    """Writes ck as bics does (format 2: the datasets, the run's definition and the checksum over
    them), whole: into path.tmp, then renamed over path."""
    cells, _, nlm = ck.coefficients.shape
    if nlm != num_lm(ck.p):
        raise FormatError(f"{path}: {nlm} coefficients per coordinate, not {num_lm(ck.p)} at p = {ck.p}")
    inter = np.empty(ck.coefficients.size * 2)
    inter[0::2], inter[1::2] = ck.coefficients.real.ravel(), ck.coefficients.imag.ravel()
    data = {
        "header": np.array([ck.time, ck.dt, float(ck.step), float(cells), float(ck.p)]),
        "coefficients": inter,
        "initial_volumes": np.asarray(ck.initial_volumes, dtype=float),
        "initial_areas": np.asarray(ck.initial_areas, dtype=float),
        "wall_seconds": np.array([ck.wall_seconds]),
    }
    definition = "".join(f"{k} = {v}\n" for k, v in ck.definition.items())
    tmp = path + ".tmp"
    with h5py.File(tmp, "w") as f:
        for name in _DATASETS:
            f.create_dataset(name, data=np.asarray(data[name], dtype="<f8"))
        _string_attr(f, "definition", definition)
        _string_attr(f, "format", "2")
        _string_attr(f, "checksum", _fnv1a([np.asarray(data[n], dtype="<f8").tobytes() for n in _DATASETS] + [definition.encode()]))
    os.replace(tmp, path)

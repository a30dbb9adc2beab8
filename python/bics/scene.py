"""Scenes: load a TOML scene, change keys, write it back (comments are not kept)."""
import copy
import json
import re
import tomllib

from .errors import FormatError


class Scene:
    """A bics scene as nested dicts: tables (numerics, domain, ...) and the list of cells."""

    def __init__(self, data=None):
        self.data = copy.deepcopy(data) if data else {}

    @classmethod
    def load(cls, path):
        try:
            with open(path, "rb") as f:
                return cls(tomllib.load(f))
        except OSError as e:
            raise FormatError(f"{path}: cannot read it ({e.strerror})") from None
        except tomllib.TOMLDecodeError as e:
            raise FormatError(f"{path}: not TOML ({e}); `bics check {path}` says more") from None

    @property
    def cells(self):
        return self.data.get("cell", [])

    def get(self, key, default=None):
        table, name = _split(key)
        m = re.fullmatch(r"cell([0-9]+)", table)
        if m:
            i = int(m.group(1))
            return self.cells[i - 1].get(name, default) if 1 <= i <= len(self.cells) else default
        return self.data.get(table, {}).get(name, default)

    def set(self, key, value):
        """KEY is table.key, cell.key (every cell) or cellN.key (the N-th cell, from 1)."""
        table, name = _split(key)
        m = re.fullmatch(r"cell([0-9]*)", table)
        if m:
            if not self.cells:
                raise FormatError(f"{key}: the scene has no [[cell]]")
            if m.group(1):
                i = int(m.group(1))
                if not 1 <= i <= len(self.cells):
                    raise FormatError(f"{key}: the scene has {len(self.cells)} cells (cell1 ... cell{len(self.cells)})")
                self.cells[i - 1][name] = value
            else:
                for c in self.cells:
                    c[name] = value
        else:
            self.data.setdefault(table, {})[name] = value
        return self

    def copy(self):
        return Scene(self.data)

    def text(self):
        lines = []
        for table, body in self.data.items():
            if isinstance(body, list):
                for item in body:
                    lines.append(f"[[{table}]]")
                    lines += [f"{k} = {value_text(v)}" for k, v in item.items()]
                    lines.append("")
            elif isinstance(body, dict):
                lines.append(f"[{table}]")
                lines += [f"{k} = {value_text(v)}" for k, v in body.items()]
                lines.append("")
            else:
                raise FormatError(f"the scene's top-level key {table} is not a table")
        return "\n".join(lines)

    def write(self, path):
        with open(path, "w") as f:
            f.write(self.text())


def _split(key):
    if "." not in key:
        raise FormatError(f"{key}: give the table too, as in numerics.p or cell.Ca")
    return key.split(".", 1)


def value_text(v):
    """A value as TOML writes it."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(value_text(x) for x in v) + "]"
    raise FormatError(f"cannot write {v!r} into a scene")

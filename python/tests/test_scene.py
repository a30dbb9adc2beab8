"""bics.Scene: load, change, write; the written scene is the same scene for bics too."""
import os

import pytest

import bics
from conftest import bics_call



def test_round_trip_and_keys(source_dir, tmp_path, bics_binary):
    s = bics.Scene.load(os.path.join(source_dir, "data", "scenes", "default.toml"))
    assert len(s.cells) == 2 and s.get("domain.walls") == "two"
    s.set("cell.Ca", 0.3).set("cell2.bending", 0.01).set("numerics.p", 6)
    assert [c["Ca"] for c in s.cells] == [0.3, 0.3] and s.get("cell2.bending") == 0.01 and s.get("cell1.bending", 0) != 0.01
    out = tmp_path / "changed.toml"
    s.write(out)
    again = bics.Scene.load(out)
    assert again.data == s.data
    r = bics_call(bics_binary, "check", str(out))
    assert r.returncode == 0, r.stderr


def test_refusals(tmp_path):
    s = bics.Scene({"numerics": {"p": 4}})
    with pytest.raises(bics.FormatError, match="no \\[\\[cell\\]\\]"):
        s.set("cell.Ca", 1.0)
    with pytest.raises(bics.FormatError, match="give the table too"):
        s.set("p", 6)
    (tmp_path / "bad.toml").write_text("[numerics\np = 4\n")
    with pytest.raises(bics.FormatError, match="not TOML"):
        bics.Scene.load(str(tmp_path / "bad.toml"))

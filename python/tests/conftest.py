import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(SOURCE, "python"))


@pytest.fixture(scope="session")
def bics_binary():
    path = os.environ.get("BICS", os.path.join(SOURCE, "build", "release", "bics"))
    if not os.path.exists(path):
        pytest.fail(f"no bics binary at {path}: build it, or set BICS")
    return path


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE


def bics_env():
    """The environment bics runs in (Open MPI as root), as the package's tools use it."""
    from bics.study import ENV
    return ENV


def bics_call(binary, *args):
    """bics ARGS with the tools' environment; the completed process (stdout, stderr as text)."""
    return subprocess.run([binary, *args], env=bics_env(), capture_output=True, text=True)


def make_run(tmp_path_factory, binary, name, scene):
    """A bics run of the scene text in a fresh directory; the run directory."""
    d = tmp_path_factory.mktemp(name)
    (d / "scene.toml").write_text(scene)
    r = bics_call(binary, "run", str(d / "scene.toml"), "-o", str(d / "run"))
    assert r.returncode == 0, r.stderr
    return d / "run"

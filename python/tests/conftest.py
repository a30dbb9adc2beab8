import os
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

"""The analysis scripts print the same numbers on the shipped states as when this test was written
(python/tests/expected/): plot_pair --summary, plot_crystal, pair_balance and plot_pair_distances. Words must match
exactly, numbers to 1e-6 relative (pair_balance's come from bics probe runs)."""
import os
import re
import shutil
import subprocess

import pytest
from conftest import bics_env

HERE = os.path.dirname(os.path.abspath(__file__))
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def same(expected, got, rtol=1e-6):
    """The same text up to numbers within rtol; the lines naming files written are left out."""
    keep = lambda text: [l for l in text.strip().splitlines() if not l.lstrip().startswith("wrote ")]  # noqa: E731
    e_lines, g_lines = keep(expected), keep(got)
    assert len(e_lines) == len(g_lines), f"{len(g_lines)} lines, expected {len(e_lines)}:\n{got}"
    for e, g in zip(e_lines, g_lines):
        assert NUMBER.sub("#", e) == NUMBER.sub("#", g), f"\nexpected: {e}\n     got: {g}"
        for a, b in zip(NUMBER.findall(e), NUMBER.findall(g)):
            assert float(b) == pytest.approx(float(a), rel=rtol, abs=1e-12), f"\nexpected: {e}\n     got: {g}"


def script(source_dir, name, *args, cwd=None):
    r = subprocess.run(["/usr/bin/python3", os.path.join(source_dir, "scripts", name), *args], env=bics_env(), capture_output=True,
                       text=True, cwd=cwd)
    assert r.returncode == 0, r.stderr
    return r.stdout


def expected(name):
    with open(os.path.join(HERE, "expected", name)) as f:
        return f.read()


def test_plot_pair_summary(source_dir):
    out = script(source_dir, "plot_pair.py", os.path.join(source_dir, "data/states/rbc-pair-skalak/diagnostics.csv"),
                 "--summary", "--from", "30", "--period", "2")
    same(expected("plot_pair-rbc-pair-skalak.txt"), out.replace(source_dir + "/", ""))


def test_plot_crystal(source_dir, tmp_path):
    d = tmp_path / "crystal-3c"  # the script writes its figure into the directory: a copy
    shutil.copytree(os.path.join(source_dir, "data/states/crystal-3c"), d)
    out = script(source_dir, "plot_crystal.py", "crystal-3c", "--box", "18,25", "--t0", "400", "--every", "20", cwd=tmp_path)
    same(expected("plot_crystal-crystal-3c.txt"), out)


def test_pair_balance(source_dir, tmp_path, bics_binary):
    out = script(source_dir, "pair_balance.py", "-o", str(tmp_path / "balance"), "--bics", bics_binary,
                 os.path.join(source_dir, "data/states/pair-skalak-2.9"))
    same(expected("pair_balance-pair-skalak-2.9.txt"), out)


def test_plot_pair_distances(source_dir, tmp_path):
    # the README's figure: the points are the shipped studies' rows, each gap from one study
    args = ["-o", str(tmp_path / "d.png"), "--mark", "3,1.8342,converged"]
    states = os.path.join(source_dir, "data/states")
    out = script(source_dir, "plot_pair_distances.py", *args, os.path.join(states, "pair-bending:2.9,3.5,4"),
                 os.path.join(states, "pair-answer-3-bending"), os.path.join(states, "pair-bending-near"))
    same(expected("plot_pair_distances-bending.txt"), out.replace(source_dir + "/", ""))
    assert os.path.getsize(tmp_path / "d.png") > 10000
    # W = 5 of pair-bending ran to its t-max, not stationary; W = 6 twice
    for studies, message in (([os.path.join(states, "pair-bending")], "W = 5 is not stationary"),
                             ([os.path.join(states, "pair-bending-near"), os.path.join(states, "pair-bending-near:6")],
                              "W = 6 is taken from both")):
        r = subprocess.run(["/usr/bin/python3", os.path.join(source_dir, "scripts", "plot_pair_distances.py"), *args, *studies],
                           capture_output=True, text=True)
        assert r.returncode != 0 and message in r.stderr, r.stderr

"""bics study: a time-step ladder with a known order, reuse of finished runs, and refusals before any run."""

import pytest
from conftest import bics_call

SCENE = """
[[cell]]
model = "capsule"
law = "neo-hookean"
Ca = 0.2

[numerics]
p = 4
integrator = "heun"
dt = 0.04
t_end = 0.4

[output]
every = 0.1
surfaces = false
"""


def study(bics_binary, *args):
    return bics_call(bics_binary, "study", *args)


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    p = tmp_path_factory.mktemp("study") / "capsule.toml"
    p.write_text(SCENE)
    return p


def read_csv(path):
    with open(path) as f:
        head, *rows = [line.strip().split(",") for line in f if line.strip()]
    return [dict(zip(head, r)) for r in rows]


def test_heun_ladder_is_second_order(bics_binary, scene, tmp_path):
    out = tmp_path / "s"
    r = study(bics_binary, str(scene), "--vary", "numerics.dt=0.04,0.02,0.01,0.005", "--observe", "cell1_D@t=0.4", "-o", str(out),
              "--jobs", "2")
    assert r.returncode == 0, r.stderr
    rows = read_csv(out / "study.csv")
    assert [x["param"] for x in rows] == [f"numerics.dt={d}" for d in ("0.04", "0.02", "0.01", "0.005")]
    assert float(rows[-1]["error"]) == 0.0
    orders = read_csv(out / "study-orders.csv")
    assert len(orders) == 2
    for o in orders:
        assert 1.8 < float(o["observed_order"]) < 2.2  # Heun's method
    # the Richardson estimates from (0.04, 0.02, 0.01) and from (0.02, 0.01, 0.005) agree far better
    # than the two finest runs do
    v = {x["param"]: float(x["value"]) for x in rows}
    e1, e2 = (float(o["richardson_estimate"]) for o in orders)
    assert abs(e1 - e2) < 0.05 * abs(v["numerics.dt=0.01"] - v["numerics.dt=0.005"])
    assert (out / "study.png").exists()
    # run again: every run is reused, nothing rewritten
    summary = out / "numerics.dt=0.02" / "run" / "summary.json"
    before = summary.stat().st_mtime_ns
    r = study(bics_binary, str(scene), "--vary", "numerics.dt=0.04,0.02,0.01,0.005", "--observe", "cell1_D@t=0.4", "-o", str(out))
    assert r.returncode == 0, r.stderr
    assert summary.stat().st_mtime_ns == before


@pytest.mark.parametrize("vary,observe,message", [
    ("numerics.p=1,4", "cell1_D@t=0.4", "does not pass bics check"),
    ("numerics.dt=0.04,0.02", "cell1_D@t=0.9", "the scene ends at t_end = 0.4"),
    ("numerics.dt=0.04,0.02", "cell2_D@t=0.1", "the scene has 1 cells"),
    ("numerics.dt=0.04,0.02", "dZ@end", "needs a scene of two cells"),
    ("numerics.dt=0.04,0.02", "cell1_Q@end", "not a diagnostics.csv column"),
    ("numerics.dt=0.04,0.02", "cell1_D@t0.1", "not COL@t=T"),
    ("numerics.dt=0.04", "cell1_D@end", "two values or more"),
    ("p=4,6", "cell1_D@end", "give the table too"),
    ("numerics.dt=0.04,0.02", "pair.dz0", "needs a scene of two cells"),
    ("numerics.dt=0.04,0.02", "cell1_D@limit(1)", "an observable needs t = 3, the scene ends at t_end = 0.4"),
    ("numerics.dt=0.04,0.02", "cell1_D@limit(0)", "the fit window L of limit(L) must be positive"),
])
def test_refused_before_any_run(bics_binary, scene, tmp_path, vary, observe, message):
    r = study(bics_binary, str(scene), "--vary", vary, "--observe", observe, "-o", str(tmp_path / "s"))
    assert r.returncode == 1 and message in r.stderr, r.stderr
    assert not list((tmp_path).rglob("diagnostics.csv"))


def test_richardson_on_a_manufactured_ladder():
    from bics.study import orders
    h = [0.4, 0.2, 0.1, 0.05]
    v = [1.0 + 3.0 * x ** 2 - 2.0 * x ** 3 for x in h]  # second order with a third-order term
    (q1, e1), (q2, e2) = orders(h, v, "numerics.dt")
    assert q1 < q2 < 2.0 and q2 == pytest.approx(2.0, abs=0.2)  # the third-order term fades as h shrinks
    assert abs(e2 - 1.0) < abs(e1 - 1.0) < abs(v[-1] - 1.0)
    # orders: the step size is 1/p, so p = 8, 16, 32 with an error of 5/p^3 gives the third order
    p = [8, 16, 32]
    (q, e), = orders(p, [2.0 + 5.0 / x ** 3 for x in p], "numerics.p")
    assert q == pytest.approx(3.0, rel=1e-9) and e == pytest.approx(2.0, rel=1e-12)


def test_limit_observable_on_a_manufactured_relaxation():
    """COL@limit(L) and pair.dz0: the fitted limit of a relaxing column; a run too short for the
    fits is refused with what to do."""
    import numpy as np
    from bics.study import StudyError, observe, parse_observable
    t = 0.1 * np.arange(1001)
    cols = {"t": t, "dZ": 5.6 + 0.4 * np.exp(-t / 30.0) + 0.002 * np.sin(2 * np.pi * t / 7.0)}
    obs = parse_observable("pair.dz0")
    assert obs == ("dZ", "limit", (20.0, True))  # from dZ's first maximum on, as bics pair
    assert parse_observable("dZ@limit(20)") == ("dZ", "limit", (20.0,))
    assert abs(observe(cols, obs, "case") - 5.6) < 0.01
    short = {"t": t[:500], "dZ": cols["dZ"][:500]}
    with pytest.raises(StudyError, match="must cover 3 x 20 time units from its first maximum on"):
        observe(short, obs, "case")
    # a column that rises to its limit has no first maximum: pair.dz0 refuses it, dZ@limit fits it
    rising = {"t": t, "dZ": 5.6 - 0.4 * np.exp(-t / 30.0)}
    with pytest.raises(StudyError, match="from its first maximum on"):
        observe(rising, obs, "case")
    assert abs(observe(rising, parse_observable("dZ@limit(20)"), "case") - 5.6) < 0.01


def test_a_failed_run_is_reported_and_the_ladder_goes_on(bics_binary, scene, tmp_path):
    # at Ca = 0.002 the membrane is so stiff that Heun at dt = 0.04 goes unstable within two steps
    out = tmp_path / "s"
    args = ["--vary", "cell.Ca=0.002,0.2,0.1", "--observe", "cell1_D@t=0.4", "-o", str(out)]
    r = study(bics_binary, str(scene), *args)
    assert r.returncode == 0, r.stderr
    assert "cell.Ca=0.002 failed" in r.stdout and "went unstable" in r.stdout
    rows = {x["param"]: x for x in read_csv(out / "study.csv")}
    assert rows["cell.Ca=0.002"]["value"] == "nan"
    assert float(rows["cell.Ca=0.2"]["value"]) > 0 and float(rows["cell.Ca=0.1"]["error"]) == 0.0
    assert (out / "cell.Ca=0.002" / "failed.txt").exists()
    # run again: the failure is reported from its file, nothing runs again
    r = study(bics_binary, str(scene), *args)
    assert r.returncode == 0 and "cell.Ca=0.002 failed" in r.stdout


def test_set_changes_a_key_for_every_run(bics_binary, scene, tmp_path):
    out = tmp_path / "s"
    r = study(bics_binary, str(scene), "--set", "numerics.load_upsample=3", "--set", "numerics.t_end=0.2", "--vary",
              "numerics.dt=0.04,0.02", "--observe", "cell1_D@t=0.2", "-o", str(out))
    assert r.returncode == 0, r.stderr
    for d in ("numerics.dt=0.04", "numerics.dt=0.02"):
        text = (out / d / "scene.toml").read_text()
        assert "load_upsample = 3" in text and "t_end = 0.2" in text, text
        assert "p = 4" in text  # the rest as in SCENE
    rows = read_csv(out / "study.csv")
    assert len(rows) == 2 and all(float(x["value"]) > 0 for x in rows)


@pytest.mark.parametrize("setting,message", [
    ("numerics.load_upsample", "give KEY=V"),
    ("numerics.load_upsample=3,4", "one value (a ladder is --vary)"),
    ("numerics.load_upsample=9", "does not pass bics check"),
])
def test_set_refused_before_any_run(bics_binary, scene, tmp_path, setting, message):
    r = study(bics_binary, str(scene), "--set", setting, "--vary", "numerics.dt=0.04,0.02", "--observe", "cell1_D@end", "-o",
              str(tmp_path / "s"))
    assert r.returncode == 1 and message in r.stderr, r.stderr
    assert not list((tmp_path).rglob("diagnostics.csv"))

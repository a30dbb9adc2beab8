"""Shared pieces of the study scripts (scripts/migration.py, scripts/wall_lift.py): run one scene
with bics and read its diagnostics, and a least-squares slope."""
import csv
import os
import subprocess
import time

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def run_scene(bics, out, name, text):
    """Writes OUT/NAME.toml, runs it into OUT/NAME; returns (diagnostics rows, wall seconds)."""
    scene = os.path.join(out, name + ".toml")
    with open(scene, "w") as f:
        f.write(text)
    t0 = time.time()
    r = subprocess.run([bics, "run", scene, "-o", os.path.join(out, name), "--overwrite"], env=ENV, capture_output=True,
                       text=True)
    if r.returncode != 0:
        raise SystemExit(f"bics run {scene} failed:\n{r.stderr}")
    with open(os.path.join(out, name, "diagnostics.csv")) as f:
        return list(csv.DictReader(f)), time.time() - t0


def slope(t, x):
    n = len(t)
    tm, xm = sum(t) / n, sum(x) / n
    return sum((a - tm) * (b - xm) for a, b in zip(t, x)) / sum((a - tm) ** 2 for a in t)

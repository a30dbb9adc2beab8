"""Read what bics writes: a run's directory, its checkpoints, a pair study.

    import bics
    run = bics.read_run("out/default")          # diagnostics.csv, summary.json, run.h5, checkpoints
    run.diagnostics["t"], run.cell(1)["D"]      # numpy arrays by column
    run.frames()                                # the saved surfaces: [(t, [points of each cell])]
    c = bics.read_checkpoint(run.checkpoints[-1])   # verified against its checksum
    study = bics.read_pair_study("out/pair")    # pair.csv and each gap's orbit
    s = bics.Scene.load("data/scenes/default.toml").set("cell.Ca", 0.3); s.write("ca03.toml")

Every reader checks what it reads and raises bics.FormatError naming the file and the problem.
"""
from .checkpoint import Checkpoint, moved, read_checkpoint, write_checkpoint
from .errors import FormatError
from .pair import PairStudy, read_pair_study
from .run import Run, read_run
from .scene import Scene

__all__ = [
    "Checkpoint", "FormatError", "PairStudy", "Run", "moved", "read_checkpoint", "read_pair_study", "read_run", "Scene",
    "write_checkpoint",
]

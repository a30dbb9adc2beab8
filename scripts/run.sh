#!/usr/bin/env bash
# Set up, build and run the main job (README's first command): the default scene
# data/scenes/default.toml into out/default (replacing an earlier run there), then plot dZ(t), dX(t).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# two MPI ranks (one cell each) where the machine has two cores
if [ "$(nproc)" -ge 2 ]; then
  mpirun --oversubscribe -np 2 build/release/bics run data/scenes/default.toml -o out/default --overwrite "$@"
else
  build/release/bics run data/scenes/default.toml -o out/default --overwrite "$@"
fi
/usr/bin/python3 scripts/plot_pair.py out/default/diagnostics.csv out/default/pair.png

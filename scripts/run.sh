#!/usr/bin/env bash
# Set up, build and run the main job (README's first command).
# Until `bics run` lands this is the surface accuracy study; it then becomes the default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
build/release/bics accuracy surface "$@"

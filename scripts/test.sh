#!/usr/bin/env bash
# Set up, build and run the whole test suite through ctest (README's second command, CI).
#   scripts/test.sh [PRESET] [ctest arguments...]     PRESET: release (default), debug, asan
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
[ $# -gt 0 ] && shift
bash scripts/build.sh "$preset"
# mpirun as root (containers, CI) needs these; harmless otherwise
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --preset "$preset" "$@"

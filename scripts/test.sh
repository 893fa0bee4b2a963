#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite. This is the README's test command and what CI runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
cd build && ctest --output-on-failure -j 2 -LE slurm "$@"   # label slurm (a real Slurm, root): .ci/run runs it

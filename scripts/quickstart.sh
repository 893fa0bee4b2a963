#!/usr/bin/env bash
# The README's main job: set up, build, and run the quick base-case campaign, then print its results.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/pipeline/campaign submit campaigns/quick.yaml --jobs 2
./build/pipeline/campaign results quick --format table

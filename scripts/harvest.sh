#!/usr/bin/env bash
# The main job: installs, builds, then flies the harvest mission in the embedded simulator
# (configs/missions/harvest_sim.yaml) and prints its progress and harvest summary. Extra arguments
# go to `dronebee run` (e.g. --seed 3, --world configs/worlds/crowded.yaml, --bag out.bag).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
# Only what the main job needs (the CLI and its libraries): the tests and benchmarks are built by
# scripts/test.sh, so the first harvest does not wait for them.
"$ROOT/scripts/build.sh" dronebee
BUILD="${DRONEBEE_BUILD_DIR:-$ROOT/build}"
cd "$ROOT"
exec "$BUILD/dronebee" run "$@"

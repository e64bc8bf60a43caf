#!/usr/bin/env bash
# The main job: installs, builds, then flies the harvest mission. Until the mission runtime flies
# it in the embedded simulator, the mission tree runs on the nominal mock scenario and prints its
# transitions. Extra arguments go to `dronebee tree run`.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
"$ROOT/scripts/build.sh"
BUILD="${DRONEBEE_BUILD_DIR:-$ROOT/build}"
cd "$ROOT"
exec "$BUILD/dronebee" tree run trees/harvest.xml --mocks trees/mocks/nominal.json "$@"

#!/usr/bin/env bash
# One command for all tests: installs, builds, then runs every CTest test (unit, conformance,
# fuzz corpus, integration missions, ROS tests with their own master).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
"$ROOT/scripts/build.sh"
BUILD="${DRONEBEE_BUILD_DIR:-$ROOT/build}"
cd "$BUILD"
ctest -j "${DRONEBEE_JOBS:-$(nproc)}" --output-on-failure --timeout 600

#!/usr/bin/env bash
# Installs the dependencies, configures and builds into ./build (Release, ccache, Ninja).
# Arguments are build targets (none: everything, tests and benchmarks included).
# DRONEBEE_WERROR=ON turns warnings into errors (CI does).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
export PATH="/usr/bin:$PATH"   # Debian's python3 first: ROS's CMake helpers need its modules
"$ROOT/scripts/install_deps.sh"
BUILD="${DRONEBEE_BUILD_DIR:-$ROOT/build}"
JOBS="${DRONEBEE_JOBS:-$(nproc)}"
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDRONEBEE_WERROR="${DRONEBEE_WERROR:-OFF}"
if [ "$#" -gt 0 ]; then
  cmake --build "$BUILD" -j "$JOBS" --target "$@"
else
  cmake --build "$BUILD" -j "$JOBS"
fi

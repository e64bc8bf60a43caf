#!/usr/bin/env bash
# The sanitizer jobs, each in a build folder of its own (ccache shares what it can):
#   build-asan  AddressSanitizer + UndefinedBehaviorSanitizer, every library and test; runs the
#               unit, bt_core and ros labels (the ROS tests start their own master)
#   build-tsan  ThreadSanitizer for the code with threads of its own: the mission recorder (its
#               writer thread, the bag round trips) and the ROS tests against a live master
# Both build at -O1 (fast enough to fly the node-pair mission within its timeout) without the
# benchmarks. DRONEBEE_SANITIZERS=asan or =tsan runs one of them only.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
export PATH="/usr/bin:$PATH"
JOBS="${DRONEBEE_JOBS:-$(nproc)}"
WHICH="${DRONEBEE_SANITIZERS:-asan tsan}"
configure() {  # folder sanitizers
  cmake -S "$ROOT" -B "$1" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DDRONEBEE_SANITIZE="$2" -DDRONEBEE_BUILD_BENCH=OFF -DDRONEBEE_WERROR="${DRONEBEE_WERROR:-OFF}" > /dev/null
}
if [[ " $WHICH " == *" asan "* ]]; then
  B="$ROOT/build-asan"
  configure "$B" address,undefined
  cmake --build "$B" -j "$JOBS"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$ROOT/tests/sanitizers/lsan.supp"
  (cd "$B" && ctest -j "$JOBS" -L '^(unit|bt_core|ros|ros_master)$' --output-on-failure --timeout 900)
fi
if [[ " $WHICH " == *" tsan "* ]]; then
  B="$ROOT/build-tsan"
  configure "$B" thread
  cmake --build "$B" -j "$JOBS" --target test_ros test_ros_live_master
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$ROOT/tests/sanitizers/tsan.supp"
  (cd "$B" && ctest -j "$JOBS" -R '^(MissionRecorder\.|test_ros_live_master)' \
     --output-on-failure --timeout 900)
fi
echo "sanitize: $WHICH clean"

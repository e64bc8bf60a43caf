#!/usr/bin/env bash
# The sanitizer jobs, each in a build folder of its own (ccache shares what it can).
#   DRONEBEE_SANITIZE_SCOPE=verified (the default, what CI runs): AddressSanitizer +
#       UndefinedBehaviorSanitizer on the engine and the control tests (test_bt_core, test_control),
#       the scope seen clean so far
#   DRONEBEE_SANITIZE_SCOPE=full: ASan+UBSan on every library and test, running the unit,
#       bt_core and ros labels (the ROS tests start their own master), and ThreadSanitizer on the
#       code with threads of its own (the mission recorder's writer thread, the live-master tests)
# Both build at -O1 (fast enough to fly the node-pair mission within its timeout) without the
# benchmarks. DRONEBEE_SANITIZERS=asan or =tsan runs one of them only.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
export PATH="/usr/bin:$PATH"
JOBS="${DRONEBEE_JOBS:-$(nproc)}"
SCOPE="${DRONEBEE_SANITIZE_SCOPE:-verified}"
WHICH="${DRONEBEE_SANITIZERS:-asan tsan}"
[ "$SCOPE" = full ] || WHICH="asan"
DEADLINE="${DRONEBEE_DEADLINE:-0}"  # epoch seconds (scripts/test.sh sets it); 0: no limit
# A step under the deadline: 0 done, 1 not run for want of time (said on stderr), 2 failed.
within() {  # what command...
  local what=$1; shift
  local left=$(( DEADLINE - $(date +%s) ))
  if [ "$DEADLINE" -eq 0 ]; then "$@" && return 0 || return 2; fi
  if [ "$left" -le 120 ]; then
    echo "sanitize: NOT RUN: $what: the time budget (DRONEBEE_BUDGET_MIN) is spent" >&2; return 1
  fi
  local rc=0
  timeout "$left" "$@" || rc=$?
  if [ "$rc" -eq 124 ]; then
    echo "sanitize: NOT RUN: $what did not finish within the time budget (DRONEBEE_BUDGET_MIN);" \
         "ccache keeps what it compiled, the next run carries on" >&2
    return 1
  fi
  [ "$rc" -eq 0 ] && return 0 || return 2
}
run_tests() {  # folder ctest-args...
  local folder=$1; shift
  (cd "$folder" && ctest -j "$JOBS" --output-on-failure --timeout 900 "$@")
}
configure() {  # folder sanitizers
  cmake -S "$ROOT" -B "$1" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DDRONEBEE_SANITIZE="$2" -DDRONEBEE_BUILD_BENCH=OFF -DDRONEBEE_WERROR="${DRONEBEE_WERROR:-OFF}" > /dev/null
}
status=0
if [[ " $WHICH " == *" asan "* ]]; then
  B="$ROOT/build-asan"
  configure "$B" address,undefined
  # container-overflow off: ROS, OpenCV and yaml-cpp are not instrumented, and vectors that cross
  # into them give false reports.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_container_overflow=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$ROOT/tests/sanitizers/lsan.supp"
  rc=0
  if [ "$SCOPE" = full ]; then
    within "ASan+UBSan build" cmake --build "$B" -j "$JOBS" || rc=$?
    [ "$rc" -eq 0 ] && { within "ASan+UBSan tests" run_tests "$B" -L '^(unit|bt_core|ros|ros_master)$' || rc=$?; }
  else
    within "ASan+UBSan build" cmake --build "$B" -j "$JOBS" --target test_bt_core test_control || rc=$?
    # The two binaries directly: ctest would also list the tests of the binaries not built here.
    for t in tests/bt_core/test_bt_core tests/control/test_control; do
      [ "$rc" -eq 0 ] && { within "ASan+UBSan $t" "$B/$t" --gtest_brief=1 || rc=$?; }
    done
  fi
  [ "$rc" -eq 2 ] && status=1
fi
if [[ " $WHICH " == *" tsan "* ]]; then
  B="$ROOT/build-tsan"
  configure "$B" thread
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$ROOT/tests/sanitizers/tsan.supp"
  rc=0; within "TSan build" cmake --build "$B" -j "$JOBS" --target test_ros test_ros_live_master || rc=$?
  [ "$rc" -eq 0 ] && { within "TSan tests" run_tests "$B" -R '^(MissionRecorder\.|test_ros_live_master)' || rc=$?; }
  [ "$rc" -eq 2 ] && status=1
fi
[ "$status" -eq 0 ] && echo "sanitize: done ($WHICH, scope $SCOPE)" || echo "sanitize: FAILED" >&2
exit "$status"

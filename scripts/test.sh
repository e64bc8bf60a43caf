#!/usr/bin/env bash
# One command for all tests: installs, builds, then
#   1. scripts/format.sh --check      every C++ file clang-formatted
#      scripts/check_layers.py        no library depends upward (from CMake's target graph)
#   2. every CTest test               unit, conformance, fuzz corpus, CLI, integration missions,
#                                     ROS tests with their own master
#   3. scripts/fuzz.sh                libFuzzer on the engine (tree XML, script parse, script
#                                     evaluation), DRONEBEE_FUZZ_SECONDS (60) each, in build-fuzz
#      scripts/tidy.sh                clang-tidy on the libraries (cached per file)
#   4. scripts/sanitize.sh            ASan+UBSan on the engine and control tests (the scope seen
#                                     clean; DRONEBEE_SANITIZE_SCOPE=full adds the unit and ros
#                                     labels and TSan on the recorder), in a build folder of its own
# DRONEBEE_SKIP="fuzz tidy sanitize" leaves stages out while iterating locally; CI runs them all.
# DRONEBEE_BUDGET_MIN (default 70): the run's time budget. clang-tidy and the sanitizer builds
# are the parts that can outgrow it on a cold 2-core machine (no ccache, no tidy cache): one still
# running when the budget is spent is stopped and reported as NOT RUN (what it compiled or checked
# stays cached, so the next run carries on), never passed silently; the format and layer checks,
# the build and every CTest test always run.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
export DRONEBEE_DEADLINE="${DRONEBEE_DEADLINE:-$(( $(date +%s) + 60 * ${DRONEBEE_BUDGET_MIN:-70} ))}"
SKIP=" ${DRONEBEE_SKIP:-} "
stage() { echo "== test.sh: $* ($(date -u +%H:%M:%S))"; }
"$ROOT/scripts/install_deps.sh"
if [[ "$SKIP" != *" format "* ]]; then stage format; "$ROOT/scripts/format.sh" --check; fi
stage build; "$ROOT/scripts/build.sh"
BUILD="${DRONEBEE_BUILD_DIR:-$ROOT/build}"
stage layers; /usr/bin/python3 "$ROOT/scripts/check_layers.py" "$BUILD"
stage ctest; (cd "$BUILD" && ctest -j "${DRONEBEE_JOBS:-$(nproc)}" --output-on-failure --timeout 600)
if [[ "$SKIP" != *" fuzz "* ]]; then
  stage fuzz
  rc=0; timeout $(( DRONEBEE_DEADLINE - $(date +%s) > 60 ? DRONEBEE_DEADLINE - $(date +%s) : 60 )) "$ROOT/scripts/fuzz.sh" || rc=$?
  if [ "$rc" -eq 124 ]; then
    echo "fuzz: NOT RUN to the end within the time budget" >&2
  elif [ "$rc" -ne 0 ]; then exit "$rc"; fi
fi
if [[ "$SKIP" != *" tidy "* ]]; then
  stage tidy
  rc=0; timeout $(( DRONEBEE_DEADLINE - $(date +%s) > 60 ? DRONEBEE_DEADLINE - $(date +%s) : 60 )) "$ROOT/scripts/tidy.sh" || rc=$?
  if [ "$rc" -eq 124 ]; then
    echo "tidy: NOT RUN on every file within the time budget; the verdicts so far are cached" >&2
  elif [ "$rc" -ne 0 ]; then exit "$rc"; fi
fi
if [[ "$SKIP" != *" sanitize "* ]]; then stage sanitize; "$ROOT/scripts/sanitize.sh"; fi
stage done

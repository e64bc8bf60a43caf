#!/usr/bin/env bash
# Coverage-guided fuzzing of the engine with libFuzzer (ASan + UBSan), every target in turn:
#   fuzz_tree_xml     loads and builds tree documents       (seeds: tests/fuzz/corpus/xml)
#   fuzz_script       parses and evaluates scripts           (seeds: tests/fuzz/corpus/script)
#   fuzz_script_eval  evaluates scripts on typed entries     (seeds: tests/fuzz/corpus/script)
# Configures build-fuzz (clang++, -DDRONEBEE_FUZZ=ON, ccache), builds the targets only, and runs
# each for DRONEBEE_FUZZ_SECONDS (default 60) on a copy of its corpus: the inputs it finds stay in
# build-fuzz/corpus-run/, never in the repository. Prints per target the seconds it ran and the
# inputs it executed; fails (exit 1) when a target found a crash, a timeout, a leak or ran out of
# memory (the input is kept in build-fuzz/artifacts/).
#   DRONEBEE_FUZZ_SECONDS=600 scripts/fuzz.sh      DRONEBEE_JOBS=1 (build jobs)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD="$ROOT/build-fuzz"
SECONDS_PER_TARGET="${DRONEBEE_FUZZ_SECONDS:-60}"
JOBS="${DRONEBEE_JOBS:-$(nproc)}"
TARGETS=(tree_xml script script_eval)

corpus_of() {
  case "$1" in
    tree_xml) echo xml ;;
    *) echo script ;;
  esac
}

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found (libFuzzer needs clang; apt-get install clang)" >&2
  exit 2
fi
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DDRONEBEE_FUZZ=ON "${launcher[@]}" >/dev/null
fi
ninja -C "$BUILD" -j "$JOBS" "${TARGETS[@]/#/fuzz_}"

mkdir -p "$BUILD/artifacts"
failed=()
summary=()
for t in "${TARGETS[@]}"; do
  run_corpus="$BUILD/corpus-run/$t"
  rm -rf "$run_corpus"
  mkdir -p "$run_corpus"
  cp "$ROOT/tests/fuzz/corpus/$(corpus_of "$t")"/* "$run_corpus/"
  log="$BUILD/fuzz_$t.log"
  start=$(date +%s)
  rc=0
  ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}" "$BUILD/tests/fuzz/fuzz_$t" "$run_corpus" \
    -max_total_time="$SECONDS_PER_TARGET" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$BUILD/artifacts/${t}-" >"$log" 2>&1 || rc=$?
  took=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  line="fuzz_$t: ${took} s, ${execs:-?} inputs executed"
  if [ "$rc" -ne 0 ] || grep -qE '^==[0-9]+==ERROR|SUMMARY: (Address|UndefinedBehavior)Sanitizer|ALARM: working on the last Unit|out-of-memory' "$log"; then
    line="$line: FOUND A PROBLEM (exit $rc; see $log and $BUILD/artifacts/)"
    failed+=("$t")
  fi
  summary+=("$line")
  echo "$line"
done

echo "fuzz: ${#TARGETS[@]} targets, ${SECONDS_PER_TARGET} s each"
for l in "${summary[@]}"; do echo "  $l"; done
if [ "${#failed[@]}" -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]}" >&2
  exit 1
fi

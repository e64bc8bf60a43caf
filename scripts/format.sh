#!/usr/bin/env bash
# clang-format over every C++ file the repository tracks (.clang-format at the root).
#   scripts/format.sh [FILE...]          rewrites the files in place (default: every tracked one)
#   scripts/format.sh --check [FILE...]  changes nothing; lists the files that differ and exits 1 if any
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT"
CLANG_FORMAT="${CLANG_FORMAT:-clang-format}"
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
if [ "$#" -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' ':!:tests/fuzz/corpus/*')
fi
if [ "$check" = 1 ]; then
  bad=()
  for f in "${files[@]}"; do
    "$CLANG_FORMAT" --style=file "$f" | cmp -s - "$f" || bad+=("$f")
  done
  if [ "${#bad[@]}" -gt 0 ]; then
    printf 'format: %s is not clang-formatted\n' "${bad[@]}" >&2
    echo "format: ${#bad[@]} of ${#files[@]} files differ; run scripts/format.sh" >&2
    exit 1
  fi
  echo "format: ${#files[@]} files clang-formatted"
else
  "$CLANG_FORMAT" --style=file -i "${files[@]}"
fi

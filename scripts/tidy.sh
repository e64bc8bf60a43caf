#!/usr/bin/env bash
# clang-tidy (.clang-tidy at the root) on the libraries' sources, from the compile commands of a
# configured build (default ./build). A file's verdict is cached under its preprocessed text, the
# compile flags, .clang-tidy and the clang-tidy version, so a run only checks what changed (the
# first run on a machine checks everything). Exit 1 on any finding.
#   scripts/tidy.sh [FILE.cpp ...]     (default: every library source)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD="${DRONEBEE_BUILD_DIR:-$ROOT/build}"
CACHE="${DRONEBEE_TIDY_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/dronebee-tidy}"
JOBS="${DRONEBEE_JOBS:-$(nproc)}"
CLANG_TIDY="${CLANG_TIDY:-clang-tidy}"
[ -f "$BUILD/compile_commands.json" ] || { echo "tidy: no $BUILD/compile_commands.json (build first)" >&2; exit 2; }
mkdir -p "$CACHE"
cd "$ROOT"
if [ "$#" -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files 'bt_core/*.cpp' 'config/*.cpp' 'description/*.cpp' 'control/*.cpp' \
    'estimation/*.cpp' 'sim/*.cpp' 'perception/*.cpp' 'planning/*.cpp' 'leaf_support/*.cpp' 'actions/*.cpp' 'conditions/*.cpp' \
    'runtime/*.cpp' 'experiments/*.cpp' 'ros/*.cpp' 'apps/*.cpp')
fi
export ROOT BUILD CACHE CLANG_TIDY
stamp=$( { "$CLANG_TIDY" --version; cat .clang-tidy; } | sha1sum | cut -c1-16)
export stamp
check_one() {
  local f=$1
  # The key: the file as the compiler sees it (every header it includes) and its flags.
  local cmd
  cmd=$(python3 - "$BUILD/compile_commands.json" "$ROOT/$f" <<'PY'
import json, shlex, sys
for e in json.load(open(sys.argv[1])):
    if e["file"] == sys.argv[2]:
        args = shlex.split(e["command"])
        if args and args[0].endswith("ccache"): args = args[1:]
        out = []
        skip = False
        for a in args:
            if skip: skip = False; continue
            if a in ("-o", "-MF", "-MT", "-MQ"): skip = True; continue
            if a in ("-c", "-MD", "-MMD"): continue
            out.append(a)
        print(e["directory"]); print(" ".join(shlex.quote(a) for a in out)); break
PY
)
  [ -n "$cmd" ] || { echo "tidy: $f is not in the compile commands (skipped)"; return 0; }
  local dir=${cmd%%$'\n'*} flags=${cmd#*$'\n'}
  local key
  key=$( { echo "$stamp $flags"; (cd "$dir" && eval "$flags -E -P -o -" 2>/dev/null); } | sha1sum | cut -c1-40)
  [ -f "$CACHE/$key" ] && return 0
  if "$CLANG_TIDY" --quiet --extra-arg-before=-Wno-unknown-warning-option -p "$BUILD" "$f" > "$CACHE/$key.out" 2>&1; then
    mv "$CACHE/$key.out" "$CACHE/$key"
  else
    grep -E "(warning|error):" "$CACHE/$key.out" | sed "s|^$ROOT/||" || cat "$CACHE/$key.out"
    rm -f "$CACHE/$key.out"
    return 1
  fi
}
export -f check_one
if printf '%s\n' "${files[@]}" | xargs -P "$JOBS" -I{} bash -c 'check_one "$@"' _ {}; then
  echo "tidy: ${#files[@]} files clean"
else
  echo "tidy: findings above (fix them, or say in .clang-tidy why a check is off)" >&2
  exit 1
fi

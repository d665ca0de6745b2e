#!/usr/bin/env bash
# clang-tidy (the curated checks in .clang-tidy) on footfall's own library and program sources
# (every folder's src/ and app/, headers included through them), using the compile database of a
# configured build. Any finding fails the run. tests/ is left out for time: its 36 gtest units
# take ~7 CPU-minutes in clang-tidy against ~2.5 for the 41 library units.
#   bash .ci/tidy.sh [build-dir]        # default: build
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
tidy=$(command -v clang-tidy-14 || command -v clang-tidy)
db=$build/compile_commands.json
[ -f "$db" ] || { echo "tidy: no $db (configure the build first)" >&2; exit 1; }

# Our translation units only: nothing generated in the build tree, no tests.
mapfile -t files < <(python3 - "$db" "$root" <<'PY'
import json, sys
db, root = sys.argv[1], sys.argv[2]
seen = set()
for e in json.load(open(db)):
    f = e["file"]
    rel = f[len(root):]
    if f.startswith(root + "/") and not rel.startswith(("/build", "/tests/")) and f not in seen:
        seen.add(f)
        print(f)
PY
)
log=$(mktemp)
printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 1 "$tidy" -p "$build" --quiet >"$log" 2>&1 \
  || true
findings=$(grep -cE "(warning|error): .*\[[a-z]" "$log" || true)
if [ "$findings" -ne 0 ]; then
  grep -E "(warning|error): .*\[[a-z]" -A3 "$log" | head -200 >&2
  echo "tidy: $findings findings in ${#files[@]} files" >&2
  rm -f "$log"
  exit 1
fi
if grep -qE "^Error|error: " "$log"; then
  head -50 "$log" >&2; echo "tidy: clang-tidy failed to run" >&2; rm -f "$log"; exit 1
fi
rm -f "$log"
echo "tidy: ${#files[@]} files, 0 findings"

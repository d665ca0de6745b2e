#!/usr/bin/env bash
# Fuzzing (libFuzzer, clang 14, ASan + UBSan): build every target in tests/fuzz, replay its kept
# inputs (seed corpus and past crashes: regression cases), then fuzz it for FUZZ_SECONDS
# (with tests/fuzz/<target>.dict when there is one).
# Any crash, sanitizer report, leak or timeout fails the run; the input is left in
# $build/artifacts/ (add it to tests/fuzz/corpus/<target>/ once fixed).
#   bash .ci/fuzz.sh [target ...]      # default: all targets
# Environment: FUZZ_SECONDS (default 60), FUZZ_BUILD_DIR (default build-fuzz), FUZZ_SEED
# (default 1: CI's runs are reproducible; set another seed, or 0 for a random one, to explore).
# Needs clang-14 and libclang-rt-14-dev (installed by .ci/setup.sh).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
secs=${FUZZ_SECONDS:-60}
seed=${FUZZ_SEED:-1}

san="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFOOTFALL_BUILD_TESTS=OFF -DFOOTFALL_FUZZ=ON \
  -DFOOTFALL_WERROR="$([ "${CI:-}" = true ] && echo ON || echo OFF)" \
  -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$build" -j "$(nproc)" --target footfall_fuzzers

targets=("$@")
if ((${#targets[@]} == 0)); then
  for exe in "$build"/tests/fuzz/fuzz_*; do targets+=("$(basename "$exe" | sed 's/^fuzz_//')"); done
fi
mkdir -p "$build/artifacts"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${targets[@]}"; do
  exe=$build/tests/fuzz/fuzz_$t
  corpus=$root/tests/fuzz/corpus/$t
  [ -d "$corpus" ] || { echo "fuzz: no seed corpus $corpus" >&2; exit 1; }
  echo "fuzz $t: replaying $(ls "$corpus" | wc -l) kept inputs"
  "$exe" -runs=0 "$corpus" 2>"$build/artifacts/$t-replay.log" \
    || { tail -40 "$build/artifacts/$t-replay.log" >&2; exit 1; }
  work=$(mktemp -d)
  dict=()
  [ -f "$root/tests/fuzz/$t.dict" ] && dict=(-dict="$root/tests/fuzz/$t.dict")
  echo "fuzz $t: ${secs} s"
  "$exe" "${dict[@]}" -seed="$seed" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t-" "$work" "$corpus" 2>"$build/artifacts/$t.log" \
    || { tail -60 "$build/artifacts/$t.log" >&2; rm -rf "$work"; exit 1; }
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$build/artifacts/$t.log" \
    | sed "s/^/fuzz $t: /"
  rm -rf "$work"
done
echo "fuzz: ${#targets[@]} targets clean"

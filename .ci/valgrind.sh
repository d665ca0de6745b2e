#!/usr/bin/env bash
# Valgrind memcheck on the FMU tests: every tests/fmu/*_test.cpp, i.e. the
# executables <build>/tests/fmu/fmu_<name>_test, run whole under
#   valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite
#            --show-leak-kinds=definite
# The run fails on any memcheck error (invalid read / write, use of uninitialised values,
# invalid or mismatched free, overlapping copies) and on definitely lost memory, and also
# when a test itself fails. The FMU binaries the tests load are the build's own .fmu files
# (the importer unzips and dlopens them), so this checks the FMU libraries, the importer and
# the tests together, with the compiler flags of that build.
#
#   bash .ci/valgrind.sh [build-dir]      # default: build (Release or RelWithDebInfo)
#
# Environment: VALGRIND_JOBS (default: the number of cores) tests run side by side;
# VALGRIND_LOG_DIR (default <build>/valgrind) keeps one log per test.
# Suppressions: .ci/valgrind.supp, one false positive of glibc's dynamic loader (explained
# there). One test case is left out for time: TimeModel.LongRunOfAMillionAccumulatedSteps
# (10^6 doSteps, ~6 s natively, ~10 min under memcheck) runs the same code as the 5,000-step
# runs of the same file, which are checked. fmu_self_contained_test runs ldd as a child
# process, which valgrind does not follow (no --trace-children), so only the test itself is
# checked.
# Wall time: 34 s for the five tests (Release, 2 cores, 2 jobs, other work running).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
build=$(cd "$build" && pwd)
jobs=${VALGRIND_JOBS:-$(nproc)}
logs=${VALGRIND_LOG_DIR:-$build/valgrind}
command -v valgrind >/dev/null || { echo "valgrind: not installed (apt-get install valgrind)" >&2; exit 2; }

tests=()
for src in "$root"/tests/fmu/*_test.cpp; do
  name=$(basename "$src" .cpp)
  exe=$build/tests/fmu/fmu_$name
  [ -x "$exe" ] || { echo "valgrind: $exe is not built (cmake --build $build)" >&2; exit 2; }
  tests+=("$name")
done
mkdir -p "$logs"

run_one() {  # name -> 0 clean, 1 memcheck errors or leaks, 2 test failure
  local name=$1 exe=$build/tests/fmu/fmu_$1 log=$logs/$1.log out=$logs/$1.out
  local rc=0
  GTEST_COLOR=no GTEST_FILTER='-*LongRunOfAMillionAccumulatedSteps*' valgrind --tool=memcheck --error-exitcode=1 --leak-check=full \
    --errors-for-leak-kinds=definite --show-leak-kinds=definite --num-callers=40 \
    --suppressions="$root/.ci/valgrind.supp" \
    --log-file="$log" "$exe" >"$out" 2>&1 || rc=$?
  if ! grep -q "ERROR SUMMARY: 0 errors" "$log"; then
    echo "valgrind $name: memcheck errors ($log):" >&2
    grep -E "^==[0-9]+== (Invalid|Conditional|Use of|Mismatched|Source and|Syscall|[0-9,]+ .*definitely lost)" "$log" \
      | head -20 >&2 || true
    return 1
  fi
  if [ "$rc" -ne 0 ]; then
    echo "valgrind $name: the test failed under valgrind (exit $rc, $out):" >&2
    grep -E "FAILED|Failure" "$out" | head -20 >&2 || true
    return 2
  fi
  echo "valgrind $name: clean ($(grep -oE '\[  PASSED  \] [0-9]+ tests?' "$out" || echo 'passed'))"
}

start=$(date +%s)
for name in "${tests[@]}"; do
  while (( $(jobs -rp | wc -l) >= jobs )); do wait -n || true; done
  ( rc=0; run_one "$name" > "$logs/$name.status" 2>&1 || rc=$?; echo "$rc" > "$logs/$name.rc" ) &
done
wait
failed=0
for name in "${tests[@]}"; do
  cat "$logs/$name.status"
  [ "$(cat "$logs/$name.rc" 2>/dev/null || echo 1)" = 0 ] || failed=$((failed + 1))
done
echo "valgrind: ${#tests[@]} FMU tests, $failed failed, $(( $(date +%s) - start )) s wall (logs: $logs)"
(( failed == 0 ))

#!/usr/bin/env bash
# The installed footfall works from any prefix, without the build or source tree:
#   1. `cmake --install BUILD --prefix P`, then the prefix is moved elsewhere (P is deleted):
#      the program must find its data next to itself (`footfall --version` names the directory);
#   2. `footfall run` on the installed suite, and on a scenario with the FMU backend (the
#      installed FMU);
#   3. the consumer example (examples/estimator_from_csv, a separate CMake project) finds the
#      package with find_package(footfall), builds, and reproduces the s_hat that `footfall run
#      --fmu-inputs` recorded, sample for sample;
#   4. an estimator-only program builds with pkg-config (footfall-estimator.pc) alone.
# Usage: install_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
SRC=$1
BUILD=$2
TMP=$(mktemp -d /tmp/footfall_install.XXXXXX)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "install_test: FAIL: $*" >&2; exit 1; }

cmake --install "$BUILD" --prefix "$TMP/p" >/dev/null
cp -a "$TMP/p" "$TMP/moved"
rm -rf "$TMP/p"
P=$TMP/moved
FF=$P/bin/footfall

"$FF" --version >"$TMP/version.txt"
grep -q "^data $P/share/footfall$" "$TMP/version.txt" || fail "data directory: $(cat "$TMP/version.txt")"
for f in urdf/cheetah3.urdf fmu/footfall_estimator.fmu fmu/footfall_estimator_fmi3.fmu \
         suite/paper_flat_trot.yaml sweeps/cutoff_seeds.yaml; do
  [ -f "$P/share/footfall/$f" ] || fail "share/footfall/$f not installed"
done
[ -f "$P/lib/cmake/footfall/footfallConfig.cmake" ] || fail "no CMake package"
[ -f "$P/share/doc/footfall/LICENSE" ] || fail "no licence"

# 2. The installed suite file (shortened by a scenario that sets it as its base is not a
#    feature of run; run one whole file) and the installed FMU.
cd "$TMP"
"$FF" run "$P/share/footfall/suite/small_step.yaml" --out run-suite --no-progress >run-suite.txt ||
  fail "run on the installed suite: $(cat run-suite.txt)"
printf 'name: fmu3\nduration: 1.5\nsettle: 1\nestimator: {backend: fmi3}\n' >fmu3.yaml
"$FF" run fmu3.yaml --out run-fmu --no-progress >run-fmu.txt || fail "FMU backend: $(cat run-fmu.txt)"
grep -q '"complete": true' run-fmu/fmu3.timed.json || fail "FMU run incomplete"

# 3. The consumer example against the moved prefix.
printf 'name: rec\nduration: 1.2\nsettle: 1\n' >rec.yaml
"$FF" run rec.yaml --out run-rec --fmu-inputs rec --no-progress >/dev/null
cmake -S "$SRC/examples/estimator_from_csv" -B example -DCMAKE_PREFIX_PATH="$P" \
  -DCMAKE_BUILD_TYPE=Release >example-configure.txt 2>&1 || fail "example configure: $(cat example-configure.txt)"
cmake --build example -j 2 >example-build.txt 2>&1 || fail "example build: $(cat example-build.txt)"
example/estimator_from_csv "$P/share/footfall/urdf/cheetah3.urdf" rec/rec.timed.fmi2.csv \
  rec/rec.timed.outputs.csv >example.txt || fail "example: $(tail -3 example.txt)"
grep -q "differs from footfall's recorded outputs in 0 leg-samples" example.txt || fail "example output"

# 4. pkg-config, estimator only (Eigen and the estimator library, nothing of the plant).
cat >pc.cpp <<'CPP'
#include <footfall/estimator/estimator.hpp>
int main() {
  footfall::estimator::Estimator e{footfall::estimator::EstimatorParams{}};
  return e.output().accepted == 0 ? 0 : 1;
}
CPP
# shellcheck disable=SC2046
g++ pc.cpp -o pc $(PKG_CONFIG_PATH="$P/lib/pkgconfig" pkg-config --cflags --libs footfall-estimator) ||
  fail "pkg-config build"
./pc || fail "pkg-config program"
echo "install_test: ok (prefix moved to $P; example: $(tail -1 example.txt))"

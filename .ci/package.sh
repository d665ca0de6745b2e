#!/usr/bin/env bash
# The Debian package: `cpack -G DEB` in BUILD_DIR makes footfall_<version>_amd64.deb (Depends from
# dpkg-shlibdeps); it is installed with apt-get, `footfall --help` and the main job run from
# the installed package with the build tree and the source tree's data hidden (so nothing can
# fall back on them), and the package is removed again. Needs root (apt-get).
#   bash .ci/package.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
cd "$build"
rm -f footfall_*.deb
cpack -G DEB >/dev/null
deb=$(ls "$build"/footfall_*_amd64.deb)
echo "package: $(basename "$deb"): $(dpkg-deb -f "$deb" Depends)"
export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq "$deb" >/dev/null

hidden=()
restore() {
  for p in "${hidden[@]}"; do mv "$p.hidden-by-package-test" "$p"; done
  apt-get remove -y -qq footfall >/dev/null || true
}
trap restore EXIT
for p in "$build" "$root/model/urdf" "$root/scenarios/suite" "$root/scenarios/sweeps"; do
  mv "$p" "$p.hidden-by-package-test"
  hidden+=("$p")
done
out=$(mktemp -d /tmp/footfall_package.XXXXXX)
cd "$out"
footfall --help >/dev/null
footfall --version | tee version.txt
grep -q "^data /usr/share/footfall$" version.txt
footfall main --out "$out/results" >main.txt || { tail -30 main.txt; exit 1; }
grep -q "trace byte-identical: yes" "$out/results/report.md"
echo "package: main job from the installed package: ok ($(grep -c . "$out/results/report.md") report lines)"
cd /
rm -rf "$out"

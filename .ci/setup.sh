#!/usr/bin/env bash
# footfall set-up: install the missing Debian packages (idempotent), configure and build
# Release, then run what was asked for.
#   bash .ci/setup.sh main   # build, then the main job on the embedded Cheetah 3 model
#   bash .ci/setup.sh test   # build, then the whole test suite (ctest)
#   bash .ci/setup.sh build  # build only
# Environment: BUILD_DIR (default build), CI=true turns warnings into errors,
# JOBS (default: number of cores), EXTRA_PACKAGES (more Debian packages to make sure of; .ci/run
# adds its checking tools this way).
set -euo pipefail

what=${1:-main}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$root/build}
jobs=${JOBS:-$(nproc)}

# One line per package, each justified in README.md ("Dependencies").
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsundials-dev libsimbody-dev liburdfdom-dev
  libyaml-cpp-dev libnlopt-dev libzip-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox libxml2-utils
)
read -r -a extra <<<"${EXTRA_PACKAGES:-}"
packages+=("${extra[@]}")

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "footfall set-up: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "footfall set-up: run as root (apt-get needs it), or install: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

werror=OFF
[ "${CI:-}" = true ] && werror=ON
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFOOTFALL_WERROR=$werror
cmake --build "$build" -j "$jobs"

case "$what" in
  build) ;;
  main)
    mkdir -p "$root/results"
    "$build/scenarios/footfall" main --out "$root/results"
    ;;
  test)
    ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 600
    ;;
  *)
    echo "usage: bash .ci/setup.sh main|test|build" >&2
    exit 2
    ;;
esac

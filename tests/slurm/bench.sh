#!/usr/bin/env bash
# The Slurm path's overhead against a local run of the same sweep, on the single-node cluster
# of tests/slurm/cluster.sh (as root): wall time from `footfall sweep --slurm --submit` to the
# merge job's merged.csv, against `footfall sweep -j 2` + `footfall merge`; both print the
# same merged table (checked). Not run by ctest; prints the figures.
#   bash tests/slurm/bench.sh /path/to/footfall [RUNS] [DURATION_S]   (defaults 24 runs, 4 s)
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)
ROOT=$(cd "$HERE/../.." && pwd -P)
FOOTFALL=${1:?usage: bench.sh FOOTFALL [RUNS] [DURATION_S]}
RUNS=${2:-24}
DURATION=${3:-4}
TMP=$(mktemp -d /tmp/footfall-slurm-bench.XXXXXX)
trap '"$HERE/cluster.sh" stop "$TMP/cluster" >/dev/null 2>&1 || true; rm -rf "$TMP"' EXIT
"$HERE/cluster.sh" start "$TMP/cluster" >/dev/null
eval "$("$HERE/cluster.sh" env "$TMP/cluster")"
cat >"$TMP/b.yaml" <<EOF
name: bench
base: $ROOT/scenarios/suite/paper_flat_trot.yaml
modes: [timed]
set:
  duration: $DURATION
  settle: $(python3 -c "print(min(1.0, $DURATION / 4))")
grid:
  seed: range(0, $RUNS)
EOF
now() { date +%s.%N; }
t0=$(now)
"$FOOTFALL" sweep "$TMP/b.yaml" --out "$TMP/local" -j 2 --no-progress >/dev/null
"$FOOTFALL" merge "$TMP/local" --no-plots >/dev/null
t1=$(now)
"$FOOTFALL" sweep "$TMP/b.yaml" --out "$TMP/slurm" --slurm --shards 2 --submit >"$TMP/submit.txt"
read -r array merge < <(sed -nE 's/^submitted array job ([0-9]+) and merge job ([0-9]+).*/\1 \2/p' "$TMP/submit.txt")
while [[ -n $(squeue -h -j "$array,$merge" 2>/dev/null) ]]; do sleep 0.2; done
t2=$(now)
cmp -s "$TMP/local/merged.csv" "$TMP/slurm/merged.csv" || { echo "bench: merged tables differ" >&2; exit 1; }
python3 - "$t0" "$t1" "$t2" "$RUNS" "$DURATION" "$(uptime)" <<'PY'
import sys
t0, t1, t2 = map(float, sys.argv[1:4]); runs, dur = int(sys.argv[4]), float(sys.argv[5])
local, slurm = t1 - t0, t2 - t1
print(f"sweep of {runs} runs x {dur:g} s paper trot, 2-core machine ({sys.argv[6].strip()})")
print(f"  local  -j 2 + merge:                  {local:7.1f} s  ({60 * runs / local:.1f} runs/min)")
print(f"  Slurm  2 array tasks + afterok merge: {slurm:7.1f} s  ({60 * runs / slurm:.1f} runs/min)")
print(f"  overhead of the Slurm path: {slurm - local:+.1f} s ({100 * (slurm / local - 1):+.1f} %); merged tables identical")
PY

#!/usr/bin/env bash
# `footfall sweep --slurm --submit` on a real single-node Slurm (tests/slurm/cluster.sh), run
# as root. Checks, against Slurm's own job array, afterok dependency and scancel:
#   1. a 12-run sweep submitted as a 4-task job array, merged by the dependent job
#      (--dependency=afterok), gives merged.csv, merged.json and stats.md byte-identical to
#      the same sweep run locally with -j 2 and to a local run in 3 shards (other shard count,
#      other completion order);
#   2. `scancel` of one running array task leaves that task's finished runs intact (whole
#      JSON results), the merge job never runs (afterok is not satisfied), `footfall merge`
#      reports exactly the runs that are missing, by id, with exit 1, and `footfall sweep
#      --resume` completes them (it runs only those), after which the merge matches (1).
#
#   bash tests/slurm/sweep_test.sh /path/to/footfall
# Exit: 0 pass, 1 fail, 77 skipped (not root, Slurm not installed, or the daemons cannot
# start: the reason is printed).
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)
ROOT=$(cd "$HERE/../.." && pwd -P)
FOOTFALL=${1:?usage: sweep_test.sh FOOTFALL}
T0=$SECONDS
say() { printf 'slurm sweep: [%3d s] %s\n' "$((SECONDS - T0))" "$*"; }
fail() { echo "slurm sweep: FAIL: $*" >&2; exit 1; }
skip() { echo "slurm sweep: SKIPPED: $*"; exit 77; }

[[ $(id -u) -eq 0 ]] || skip "needs root (the daemons run as root)"
for p in slurmctld slurmd munged sbatch squeue scancel; do
  command -v "$p" >/dev/null || skip "$p not found (Debian: apt-get install slurm-wlm munge)"
done

TMP=$(mktemp -d /tmp/footfall-slurm-sweep.XXXXXX)
cleanup() {
  local rc=$?
  "$HERE/cluster.sh" stop "$TMP/cluster" >/dev/null 2>&1 || true
  if ((rc == 0)); then rm -rf "$TMP"; else echo "slurm sweep: files kept in $TMP" >&2; fi
  exit $rc
}
trap cleanup EXIT

rc=0
"$HERE/cluster.sh" start "$TMP/cluster" || rc=$?
((rc != 3)) || skip "the Slurm daemons could not start (logs in $TMP/cluster)"
((rc == 0)) || fail "cluster.sh start exited $rc"
eval "$("$HERE/cluster.sh" env "$TMP/cluster")"
say "cluster up ($(sinfo -h -o '%N %c CPUs %T'))"

# Waits until none of the given jobs is queued or running (timeout $2 s).
wait_gone() {
  local ids=$1 limit=$2 t=$SECONDS
  while [[ -n $(squeue -h -j "$ids" -t PENDING,RUNNING,CONFIGURING,COMPLETING 2>/dev/null) ]]; do
    ((SECONDS - t < limit)) || fail "jobs $ids still queued after $limit s: $(squeue -h -j "$ids")"
    sleep 1
  done
}
same() {  # two sweep output dirs: the merged files byte-identical
  local f
  for f in merged.csv merged.json stats.md; do
    cmp -s "$1/$f" "$2/$f" || fail "$f differs between $1 and $2: $(diff "$1/$f" "$2/$f" | head -5)"
  done
}

# ---- 1. the array + merge job against local runs ----
cat >"$TMP/s.yaml" <<EOF
name: slurmcheck
base: $ROOT/scenarios/suite/paper_flat_trot.yaml
modes: [timed]
set:
  duration: 0.6
  settle: 0.2
grid:
  seed: range(0, 6)
  estimator.cutoff_hz: [10, 15]
EOF
"$FOOTFALL" sweep "$TMP/s.yaml" --out "$TMP/slurm" --slurm --shards 4 --submit >"$TMP/submit.txt"
cat "$TMP/submit.txt"
read -r array merge < <(sed -nE 's/^submitted array job ([0-9]+) and merge job ([0-9]+).*/\1 \2/p' "$TMP/submit.txt")
[[ -n ${array:-} && -n ${merge:-} ]] || fail "no job ids in: $(cat "$TMP/submit.txt")"
"$FOOTFALL" sweep "$TMP/s.yaml" --out "$TMP/local" -j 2 --no-progress >/dev/null
"$FOOTFALL" merge "$TMP/local" >/dev/null
for i in 2 0 1; do
  "$FOOTFALL" sweep "$TMP/s.yaml" --out "$TMP/three" --shard "$i/3" -j 1 --no-progress >/dev/null
done
"$FOOTFALL" merge "$TMP/three" >/dev/null
wait_gone "$array,$merge" 600
[[ -f $TMP/slurm/merged.csv ]] || fail "the merge job wrote no merged.csv: $(cat "$TMP/slurm/slurm/logs/merge.out" 2>/dev/null)"
grep -q "12 of 12 runs merged" "$TMP/slurm/slurm/logs/merge.out" || fail "merge log: $(cat "$TMP/slurm/slurm/logs/merge.out")"
same "$TMP/local" "$TMP/slurm"
same "$TMP/local" "$TMP/three"
say "array of 4 + afterok merge == local -j 2 == 3 local shards (merged.csv, merged.json, stats.md)"

# ---- 2. scancel one running task; merge reports the missing runs; --resume completes ----
sed -e 's/name: slurmcheck/name: slurmcancel/' -e 's/duration: 0.6/duration: 2.5/' "$TMP/s.yaml" >"$TMP/c.yaml"
"$FOOTFALL" sweep "$TMP/c.yaml" --out "$TMP/cancel" --slurm --shards 3 --submit >"$TMP/submit2.txt"
read -r array merge < <(sed -nE 's/^submitted array job ([0-9]+) and merge job ([0-9]+).*/\1 \2/p' "$TMP/submit2.txt")
[[ -n ${array:-} ]] || fail "no job ids in: $(cat "$TMP/submit2.txt")"
# Shard 1's runs are the manifest's runs with index mod 3 == 1: cancel task 1 once its first
# run's result exists (so there are finished runs to keep and unfinished ones to miss).
mapfile -t shard1 < <(python3 - "$TMP/cancel/sweep.json" <<'PY'
import json, sys
for r in json.load(open(sys.argv[1]))["runs"]:
    if r["index"] % 3 == 1:
        print(r["id"])
PY
)
((${#shard1[@]} == 4)) || fail "expected 4 runs in shard 1, got ${#shard1[@]}"
t=$SECONDS
until [[ -f $TMP/cancel/runs/${shard1[0]}.json ]]; do
  ((SECONDS - t < 300)) || fail "shard 1 finished no run in 300 s"
  sleep 0.2
done
scancel "${array}_1"
say "cancelled task ${array}_1 after its first run"
wait_gone "$array" 600
state=$(squeue -h -t all -j "${array}_1" -o %T 2>/dev/null | head -1)
[[ $state == CANCELLED* ]] || fail "task ${array}_1 is '$state', expected CANCELLED"
# The scheduler marks the dependency unsatisfiable on its next pass (reason Dependency until then).
t=$SECONDS
reason=
while ((SECONDS - t < 60)); do
  reason=$(squeue -h -j "$merge" -o %r 2>/dev/null || true)
  [[ $reason == *DependencyNeverSatisfied* ]] && break
  sleep 1
done
[[ $reason == *DependencyNeverSatisfied* ]] || fail "merge job $merge: '$reason', expected DependencyNeverSatisfied"
scancel "$merge"
kept=() missing=()
for id in "${shard1[@]}"; do
  if [[ -f $TMP/cancel/runs/$id.json ]]; then kept+=("$id"); else missing+=("$id"); fi
done
((${#kept[@]} >= 1 && ${#missing[@]} >= 1)) || fail "kept ${#kept[@]}, missing ${#missing[@]} of shard 1"
for id in "${kept[@]}"; do
  python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["complete"] and j["sweep"]["id"]==sys.argv[2]' \
    "$TMP/cancel/runs/$id.json" "$id" || fail "result $id is not whole"
done
rc=0
"$FOOTFALL" merge "$TMP/cancel" --no-plots >"$TMP/merge2.txt" || rc=$?
((rc == 1)) || fail "merge with missing runs exited $rc (expected 1): $(cat "$TMP/merge2.txt")"
reported=$(sed -nE 's/^  missing ([0-9a-f]+)$/\1/p' "$TMP/merge2.txt" | sort | tr '\n' ' ')
expected=$(printf '%s\n' "${missing[@]}" | sort | tr '\n' ' ')
[[ $reported == "$expected" ]] || fail "merge reported missing [$reported], expected [$expected]"
say "scancel: ${#kept[@]} finished runs of the task kept whole, ${#missing[@]} reported missing by id"
"$FOOTFALL" sweep "$TMP/c.yaml" --out "$TMP/cancel" --resume -j 2 --no-progress >"$TMP/resume.txt"
grep -q "^sweep 'slurmcancel' shard 0/1: ${#missing[@]} ran, $((12 - ${#missing[@]})) resumed, 0 failed" "$TMP/resume.txt" ||
  fail "resume: $(cat "$TMP/resume.txt")"
"$FOOTFALL" merge "$TMP/cancel" --no-plots >/dev/null || fail "merge after resume failed"
"$FOOTFALL" sweep "$TMP/c.yaml" --out "$TMP/cancel-local" -j 2 --no-progress >/dev/null
"$FOOTFALL" merge "$TMP/cancel-local" --no-plots >/dev/null
same "$TMP/cancel-local" "$TMP/cancel"
say "resume ran exactly the missing runs; merged == local"
echo "slurm sweep: all checks passed"

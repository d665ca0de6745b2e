#!/usr/bin/env bash
# Smoke test of a real single-node Slurm started by tests/slurm/cluster.sh (run as root).
#
# Checks, against the real slurmctld/slurmd (the outside facts are Slurm's documented
# semantics of job arrays, --dependency=afterok and scancel):
#   1. a 4-task array writes out.0..out.3 and a job with --dependency=afterok:<array> only
#      runs after all of them, concatenating "0 1 2 3";
#   2. two 1-CPU tasks run at once on the 2-CPU node (their [start, end] intervals overlap);
#   3. `scancel ARRAY_1` on a running task of a second array ends that task CANCELLED
#      (scontrol/squeue -t all and DIR/jobcomp.txt say so, its output lacks its last line
#      and has slurmstepd's "*** JOB ... CANCELLED AT" line) while the others COMPLETE;
#   4. afterok on a failed job leaves the dependent job PENDING with reason
#      DependencyNeverSatisfied (it never runs and never leaves squeue by itself).
# Completion is observed without accounting: poll `squeue -h -j ID` until empty, then read
# the state from `squeue -t all` (jobs stay listed MinJobAge=300 s after they end) and from
# the jobcomp/filetxt log.
#
# Installs slurm-wlm and munge with apt-get if missing. Exit 0 on success, 77 (skip) if the
# daemons cannot start, 1 on a failed check.
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)
T0=$SECONDS
fail() { echo "smoke: FAIL: $*" >&2; exit 1; }
say() { printf 'smoke: [%3d s] %s\n' "$((SECONDS - T0))" "$*"; }

[[ $(id -u) -eq 0 ]] || { echo "smoke: skipped: needs root" >&2; exit 77; }
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  say "installing slurm-wlm munge"
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurm-wlm munge >/dev/null
fi

DIR=$(mktemp -d /tmp/footfall-slurm.XXXXXX)
cleanup() {
  local rc=$?
  "$HERE/cluster.sh" stop "$DIR" >/dev/null 2>&1 || true
  if ((rc == 0)); then rm -rf "$DIR"; else echo "smoke: logs kept in $DIR" >&2; fi
  exit $rc
}
trap cleanup EXIT

set +e
envs=$("$HERE/cluster.sh" start "$DIR")
rc=$?
set -e
if ((rc == 3)); then echo "smoke: skipped: Slurm daemons could not start (see above)" >&2; exit 77; fi
((rc == 0)) || fail "cluster.sh start exited $rc"
eval "$envs"
say "cluster up: $(sinfo -h -o '%P %N %c CPUs %T')"

wait_gone() { # wait_gone SECONDS JOBID...: until squeue lists none of them as pending/running
  local deadline=$((SECONDS + $1)) ids
  shift
  ids=$(IFS=,; echo "$*")
  while [[ -n $(squeue -h -j "$ids" 2>/dev/null) ]]; do
    ((SECONDS < deadline)) || fail "jobs $ids still queued after timeout: $(squeue -h -j "$ids" -o '%i %T %r' | tr '\n' ';')"
    sleep 0.2
  done
}
state_of() { squeue -h -t all -j "$1" -o %T; } # JOB or ARRAY_TASK id; empty once purged
jobcomp_state() { # jobcomp_state ARRAY_ID TASK
  grep -E "ArrayJobId=$1 ArrayTaskId=$2 " "$DIR/jobcomp.txt" | grep -oE 'JobState=[A-Z_]+' | cut -d= -f2
}

# 1 + 2: array of 4 and a dependent merge.
W1=$DIR/array
mkdir -p "$W1"
# shellcheck disable=SC2016 # $SLURM_ARRAY_TASK_ID expands in the job, not here
A=$(sbatch --parsable --array=0-3 --chdir="$W1" --output="$W1/slurm-%A_%a.log" \
  --wrap 'date +%s.%N > t.$SLURM_ARRAY_TASK_ID; sleep 2; echo $SLURM_ARRAY_TASK_ID > out.$SLURM_ARRAY_TASK_ID; date +%s.%N >> t.$SLURM_ARRAY_TASK_ID')
M=$(sbatch --parsable --dependency=afterok:"$A" --chdir="$W1" --output="$W1/merge.log" \
  --wrap 'cat out.0 out.1 out.2 out.3 > merged')
say "submitted array $A and merge $M (afterok:$A); merge state: $(squeue -h -j "$M" -o '%T/%r')"
wait_gone 60 "$A" "$M"
[[ $(tr '\n' ' ' <"$W1/merged") == "0 1 2 3 " ]] || fail "merged is '$(cat "$W1/merged")'"
[[ $(state_of "$M") == COMPLETED ]] || fail "merge state $(state_of "$M")"
for i in 0 1 2 3; do [[ $(state_of "${A}_$i") == COMPLETED ]] || fail "task $i: $(state_of "${A}_$i")"; done
# Merge started after the last array task ended (afterok).
merge_start=$(grep -E "^JobId=$M " "$DIR/jobcomp.txt" | grep -oE 'StartTime=[^ ]+')
say "array tasks COMPLETED, merged = $(tr '\n' ' ' <"$W1/merged")(merge $merge_start)"
overlap=$(cat "$W1"/t.* | paste - - | sort -n | awk 'NR > 1 && $1 < end { o = 1 } { if ($2 > end) end = $2 } END { print o + 0 }')
((overlap == 1)) || fail "no two array tasks ran at once: $(cat "$W1"/t.* | paste - - | tr '\n' ';')"
say "two 1-CPU tasks ran concurrently"

# 3: cancel one running task of a second array.
W2=$DIR/cancel
mkdir -p "$W2"
# shellcheck disable=SC2016
B=$(sbatch --parsable --array=0-2 --chdir="$W2" --output="$W2/task.%a.out" \
  --wrap 'echo start $SLURM_ARRAY_TASK_ID; sleep 5; echo done $SLURM_ARRAY_TASK_ID')
deadline=$((SECONDS + 30))
until [[ $(squeue -h -j "${B}_1" -o %T) == RUNNING ]] && grep -q start "$W2/task.1.out" 2>/dev/null; do
  ((SECONDS < deadline)) || fail "task ${B}_1 never ran"
  sleep 0.1
done
scancel "${B}_1"
say "scancel ${B}_1 while running"
wait_gone 60 "$B"
for i in 0 1 2; do
  s=$(state_of "${B}_$i")
  c=$(jobcomp_state "$B" "$i")
  say "  ${B}_$i: squeue -t all: $s; jobcomp.txt: $c; output: $(tr '\n' '|' <"$W2/task.$i.out")"
  if ((i == 1)); then
    [[ $s == CANCELLED && $c == CANCELLED ]] || fail "cancelled task is $s / $c"
    ! grep -q '^done' "$W2/task.1.out" || fail "cancelled task printed its last line"
    grep -q 'CANCELLED AT' "$W2/task.1.out" || fail "no slurmstepd CANCELLED line in task.1.out"
  else
    [[ $s == COMPLETED && $c == COMPLETED ]] || fail "task $i is $s / $c"
    grep -q "^done $i" "$W2/task.$i.out" || fail "task $i lacks its last line"
  fi
done
say "  scontrol: $(scontrol show job "${B}_1" | grep -oE 'JobState=[A-Z]+|ExitCode=[0-9:]+' | tr '\n' ' ')"

# 4: afterok on a failed job.
F=$(sbatch --parsable --chdir="$W2" --output="$W2/fail.out" --wrap 'exit 3')
N=$(sbatch --parsable --dependency=afterok:"$F" --chdir="$W2" --output="$W2/never.out" --wrap 'echo ran')
wait_gone 30 "$F"
deadline=$((SECONDS + 30))
until [[ $(squeue -h -j "$N" -o %r) == DependencyNeverSatisfied ]]; do
  ((SECONDS < deadline)) || fail "dependent of failed job: $(squeue -h -j "$N" -o '%T %r')"
  sleep 0.2
done
say "failed job $F: $(state_of "$F") $(scontrol show job "$F" | grep -oE ' ExitCode=[0-9:]+'); dependent $N: $(squeue -h -j "$N" -o '%T %r')"
scancel "$N"
wait_gone 30 "$N"
[[ ! -e $W2/never.out ]] || fail "dependent of a failed job ran"

t_stop=$SECONDS
"$HERE/cluster.sh" stop "$DIR" 2>/dev/null
for f in munge/munged.pid slurmctld.pid slurmd.pid; do [[ ! -e $DIR/$f ]] || fail "$f left"; done
say "cluster stopped in $((SECONDS - t_stop)) s"
say "PASS"

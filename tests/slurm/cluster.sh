#!/usr/bin/env bash
# A private single-node Slurm cluster for tests and CI, run as root without systemd.
#
#   tests/slurm/cluster.sh start  DIR   # write DIR/slurm.conf, start munged, slurmctld, slurmd
#   tests/slurm/cluster.sh stop   DIR   # stop them by the pid files in DIR (TERM, wait, KILL)
#   tests/slurm/cluster.sh status DIR   # exit 0 if all three run and the node answers
#   tests/slurm/cluster.sh env    DIR   # print the exports clients need (same as env.sh DIR)
#
# FOOTFALL_SLURM_EXTRA_CONF: lines appended to DIR/slurm.conf (later keys win).
#
# Exit codes: 0 ok; 2 usage; 3 the daemons could not start (the reason is printed on
# stderr as "cluster.sh: cannot start: <reason>", logs are left in DIR); 1 other errors.
#
# What it touches (nothing else):
#   - DIR: slurm.conf, plugstack.conf (empty), munge.key, munge/ (socket, pid, log,
#     seed), state/ (StateSaveLocation), spool/ (SlurmdSpoolDir), *.pid, *.log,
#     jobcomp.txt (one line per finished job: JobId, JobState incl. CANCELLED, ExitCode).
#   - The lock file /tmp/footfall-slurm-ports.lock (FOOTFALL_SLURM_LOCK overrides), held
#     while a start picks its ports, so concurrent starts pick different ones.
#   - Two TCP ports on this host (SlurmctldPort, SlurmdPort): the first free pair in
#     16817..16996 (FOOTFALL_SLURM_PORT_BASE overrides the start), free meaning no
#     listening socket as `ss -ltn` would show, read from /proc/net/tcp{,6}; recorded in
#     DIR/slurm.conf.
#   - Processes: one munged, one slurmctld (+ its slurmscriptd), one slurmd and the
#     slurmstepd children slurmd forks for jobs, all as root, pids in DIR/*.pid. stop also
#     KILLs a slurmstepd left behind whose environment has SLURM_CONF=DIR/slurm.conf
#     (none in normal runs). The machine's /etc/slurm, /etc/munge, /run/munge and systemd
#     units are neither used nor changed: daemons and clients get SLURM_CONF=DIR/slurm.conf,
#     munged gets explicit paths for key, socket, pid, log and seed, and Slurm's munge
#     plugins (auth and cred) get the socket through AuthInfo=socket=DIR/munge/munge.socket.
#   - The node is this host under its short name (`hostname -s`) with the CPUs and memory
#     `slurmd -C` reports; one partition `debug`. No cgroups (proctrack/linuxproc,
#     task/none), no accounting (AccountingStorageType=accounting_storage/none).
#   Two clusters in two DIRs can run at once (different ports, sockets, spools).
set -euo pipefail

die() { echo "cluster.sh: $*" >&2; exit 1; }
STARTING=0
cannot_start() {
  echo "cluster.sh: cannot start: $*" >&2
  # Leave nothing running after a failed start (logs stay in DIR).
  if ((STARTING)); then
    STARTING=0
    trap - ERR
    (do_stop) >/dev/null 2>&1 || true
  fi
  exit 3
}

usage() {
  echo "usage: $0 start|stop|status|env DIR" >&2
  exit 2
}

[[ $# -eq 2 ]] || usage
cmd=$1
DIR=$2
[[ -n $DIR ]] || usage
if [[ $cmd == start ]]; then mkdir -p "$DIR"; fi
if [[ -d $DIR ]]; then DIR=$(cd "$DIR" && pwd -P); elif [[ $cmd != env ]]; then die "no directory $DIR"; fi

MUNGE_SOCKET=$DIR/munge/munge.socket
CONF=$DIR/slurm.conf

print_env() {
  # SLURM_CONF is all the clients (sbatch, squeue, scancel, sinfo, scontrol) need: the munge
  # socket reaches them through AuthInfo in slurm.conf.
  printf 'export SLURM_CONF=%q\n' "$CONF"
}

port_in_use() {
  # What `ss -ltn` shows, read from the kernel directly (no iproute2 needed): rows of
  # /proc/net/tcp{,6} with state 0A (LISTEN) and local port $1 (hex after the colon).
  local hex
  hex=$(printf '%04X' "$1")
  awk -v port="$hex" '$4 == "0A" { split($2, a, ":"); if (a[2] == port) found = 1 }
    END { exit !found }' /proc/net/tcp /proc/net/tcp6 2>/dev/null
}

# Two starts at once (ctest -j) could pick the same free ports before either binds: the
# pick-to-listen window runs under an flock on $LOCK (fd 9, closed for the daemons so they
# do not inherit the lock).
LOCK=${FOOTFALL_SLURM_LOCK:-/tmp/footfall-slurm-ports.lock}
take_port_lock() {
  exec 9>>"$LOCK"
  flock -w 120 9 || cannot_start "could not lock $LOCK within 120 s"
}

pick_ports() {
  local base=${FOOTFALL_SLURM_PORT_BASE:-16817} p
  if ! [[ $base =~ ^[0-9]+$ ]] || ((base < 1024 || base > 65000)); then
    cannot_start "FOOTFALL_SLURM_PORT_BASE=$base is not a port in 1024..65000"
  fi
  for ((p = base; p < base + 180; p += 2)); do
    if ! port_in_use "$p" && ! port_in_use "$((p + 1))"; then
      CTLD_PORT=$p
      SLURMD_PORT=$((p + 1))
      return 0
    fi
  done
  cannot_start "no free port pair in $base..$((base + 180))"
}

write_conf() {
  local host node_line
  host=$(hostname -s)
  # slurmd -C prints "NodeName=vm CPUs=2 Boards=1 SocketsPerBoard=1 CoresPerSocket=2
  # ThreadsPerCore=1 RealMemory=24104": keep the hardware fields, name the node $host.
  node_line=$(slurmd -C | head -n 1) || cannot_start "slurmd -C failed"
  node_line=$(sed -E 's/^NodeName=[^ ]+ //' <<<"$node_line")
  [[ $node_line == *CPUs=* && $node_line == *RealMemory=* ]] ||
    cannot_start "unexpected slurmd -C output: $node_line"
  pick_ports
  cat >"$CONF" <<EOF
# Written by tests/slurm/cluster.sh: a private single-node cluster under $DIR
ClusterName=footfall
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET
CredType=cred/munge
MpiDefault=none
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$DIR/jobcomp.txt
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
SlurmctldTimeout=10
SlurmdTimeout=10
MessageTimeout=5
InactiveLimit=0
MinJobAge=300
KillWait=2
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$DIR/plugstack.conf
NodeName=$host NodeAddr=127.0.0.1 $node_line State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  # Extra lines for experiments, e.g. FOOTFALL_SLURM_EXTRA_CONF='SchedulerParameters=...'.
  if [[ -n ${FOOTFALL_SLURM_EXTRA_CONF:-} ]]; then printf '%s\n' "$FOOTFALL_SLURM_EXTRA_CONF" >>"$CONF"; fi
  : >"$DIR/plugstack.conf"
}

pid_alive() {
  local f=$1 pid
  [[ -s $f ]] || return 1
  pid=$(<"$f")
  [[ $pid =~ ^[0-9]+$ ]] && kill -0 "$pid" 2>/dev/null
}

wait_for() { # wait_for SECONDS command...: poll every 0.1 s
  local deadline=$((SECONDS + $1))
  shift
  until "$@"; do
    ((SECONDS < deadline)) || return 1
    sleep 0.1
  done
}

last_log_lines() { if [[ -f $1 ]]; then tail -n 5 "$1" | sed 's/^/    /' >&2; fi; }

start_munge() {
  mkdir -p "$DIR/munge"
  # munged wants the socket dir searchable by all (else a warning) and writable by root only.
  chmod 0755 "$DIR" "$DIR/munge"
  if [[ ! -s $DIR/munge.key ]]; then
    mungekey --create --keyfile="$DIR/munge.key" >/dev/null 2>&1 ||
      dd if=/dev/urandom of="$DIR/munge.key" bs=1024 count=1 status=none
  fi
  chmod 0600 "$DIR/munge.key"
  # --force: not needed on this machine (munged starts without it under a 0755 DIR in the
  # sticky /tmp); kept so munged still starts where its permission checks on the parents
  # of DIR fail (e.g. a group-writable parent) — the paths it uses here are root-only.
  munged --force \
    --key-file="$DIR/munge.key" \
    --socket="$MUNGE_SOCKET" \
    --pid-file="$DIR/munge/munged.pid" \
    --log-file="$DIR/munge/munged.log" \
    --seed-file="$DIR/munge/munged.seed" 9>&- ||
    { last_log_lines "$DIR/munge/munged.log"; cannot_start "munged failed"; }
  wait_for 10 test -S "$MUNGE_SOCKET" ||
    { last_log_lines "$DIR/munge/munged.log"; cannot_start "munged socket did not appear"; }
  munge -n -S "$MUNGE_SOCKET" | unmunge -S "$MUNGE_SOCKET" >/dev/null ||
    cannot_start "munge round trip through $MUNGE_SOCKET failed"
}

start_slurmctld() {
  mkdir -p "$DIR/state"
  port_in_use "$CTLD_PORT" && cannot_start "port $CTLD_PORT was taken meanwhile"
  # -c: clear saved state (a fresh cluster each start). -i: ignore state errors.
  SLURM_CONF=$CONF slurmctld -c -i 9>&- ||
    { last_log_lines "$DIR/slurmctld.log"; cannot_start "slurmctld failed"; }
  wait_for 15 slurmctld_up ||
    { last_log_lines "$DIR/slurmctld.log"; cannot_start "slurmctld does not answer"; }
}

slurmctld_up() { SLURM_CONF=$CONF scontrol ping 2>/dev/null | grep -q 'is UP'; }

start_slurmd() {
  mkdir -p "$DIR/spool"
  port_in_use "$SLURMD_PORT" && cannot_start "port $SLURMD_PORT was taken meanwhile"
  SLURM_CONF=$CONF slurmd 9>&- ||
    { last_log_lines "$DIR/slurmd.log"; cannot_start "slurmd failed"; }
}

node_idle() {
  local s
  s=$(SLURM_CONF=$CONF sinfo -h -o %T 2>/dev/null) || return 1
  [[ $s == idle ]]
}

read_ports() {
  CTLD_PORT=$(sed -n 's/^SlurmctldPort=//p' "$CONF")
  SLURMD_PORT=$(sed -n 's/^SlurmdPort=//p' "$CONF")
}

do_start() {
  command -v munged >/dev/null || cannot_start "munged not installed (apt-get install munge)"
  command -v slurmctld >/dev/null || cannot_start "slurmctld not installed (apt-get install slurm-wlm)"
  command -v slurmd >/dev/null || cannot_start "slurmd not installed (apt-get install slurm-wlm)"
  [[ $(id -u) -eq 0 ]] || cannot_start "must run as root (SlurmUser=root)"
  for f in munge/munged.pid slurmctld.pid slurmd.pid; do
    pid_alive "$DIR/$f" && die "a cluster already runs in $DIR ($f); stop it first"
  done
  local t0=$SECONDS
  STARTING=1
  take_port_lock
  # Any failing command while starting (e.g. mkdir on a file) counts as "cannot start"
  # and stops what was already started.
  set -E
  trap 'cannot_start "command failed (line $LINENO): $BASH_COMMAND"' ERR
  write_conf
  start_munge
  start_slurmctld
  start_slurmd
  if ! wait_for 30 node_idle; then
    local state
    state=$(SLURM_CONF=$CONF sinfo -h -o '%T %E' 2>&1 || true)
    last_log_lines "$DIR/slurmd.log"
    last_log_lines "$DIR/slurmctld.log"
    cannot_start "node not idle after 30 s (sinfo: ${state:-nothing})"
  fi
  STARTING=0
  trap - ERR
  exec 9>&- # release the port lock: both daemons listen now
  echo "cluster.sh: started in $DIR in $((SECONDS - t0)) s (slurmctld port $CTLD_PORT, slurmd port $SLURMD_PORT)" >&2
  print_env
}

stop_pidfile() { # stop_pidfile FILE NAME: TERM, wait up to 10 s, then KILL
  local f=$1 name=$2 pid i
  [[ -s $f ]] || return 0
  pid=$(<"$f")
  [[ $pid =~ ^[0-9]+$ ]] || return 0
  # Only signal the pid if it still is the daemon we started (pids get reused).
  [[ -r /proc/$pid/comm && $(<"/proc/$pid/comm") == "$name" ]] || { rm -f "$f"; return 0; }
  kill -TERM "$pid" 2>/dev/null || true
  for ((i = 0; i < 100; i++)); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$pid" 2>/dev/null; then
    echo "cluster.sh: $name ($pid) ignored TERM for 10 s; sending KILL" >&2
    kill -KILL "$pid" 2>/dev/null || true
  fi
  rm -f "$f"
}

queue_empty() { [[ -z $(SLURM_CONF=$CONF squeue -h -o %i 2>/dev/null) ]]; }

# The slurmstepd processes slurmd forks for jobs have no pid file; ours are those whose
# environment holds SLURM_CONF=$CONF (slurmd passes its own environment on).
our_stepds() {
  local e pid comm
  for e in /proc/[0-9]*/environ; do
    pid=${e#/proc/}
    pid=${pid%/environ}
    comm=
    { read -r comm <"/proc/$pid/comm"; } 2>/dev/null || continue
    [[ $comm == slurmstepd ]] || continue
    tr '\0' '\n' 2>/dev/null <"$e" | grep -qxF "SLURM_CONF=$CONF" && echo "$pid"
  done
  return 0
}

do_stop() {
  [[ -f $CONF ]] || die "no cluster in $DIR (no slurm.conf)"
  # Cancel what still runs and let the steps end while slurmctld can still hear of it;
  # else slurmd takes >10 s to exit on TERM and a slurmstepd outlives it, retrying.
  if pid_alive "$DIR/slurmctld.pid"; then
    SLURM_CONF=$CONF timeout 10 scancel --quiet --user=root 2>/dev/null || true
    wait_for 20 queue_empty || echo "cluster.sh: jobs still listed after scancel + 20 s" >&2
  fi
  # slurmd and slurmctld take ~1-2 s each to exit on TERM: stop them together, then munged.
  stop_pidfile "$DIR/slurmd.pid" slurmd &
  stop_pidfile "$DIR/slurmctld.pid" slurmctld &
  wait
  stop_pidfile "$DIR/munge/munged.pid" munged
  local left pid
  left=$(our_stepds)
  if [[ -n $left ]]; then
    echo "cluster.sh: killing leftover slurmstepd of this cluster: $left" >&2
    for pid in $left; do kill -KILL "$pid" 2>/dev/null || true; done
  fi
  echo "cluster.sh: stopped $DIR" >&2
}

do_status() {
  local ok=0 f
  for f in munge/munged.pid slurmctld.pid slurmd.pid; do
    if pid_alive "$DIR/$f"; then echo "$f: running ($(<"$DIR/$f"))"; else echo "$f: not running"; ok=1; fi
  done
  if ((ok == 0)); then
    SLURM_CONF=$CONF sinfo -h -o 'node %N %T' || ok=1
  fi
  return $ok
}

case $cmd in
  start) do_start ;;
  stop) do_stop ;;
  status) do_status ;;
  env) print_env ;;
  *) usage ;;
esac

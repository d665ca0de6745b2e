#!/usr/bin/env bash
# Print the exports a client of the cluster in DIR needs (from tests/slurm/cluster.sh):
#   eval "$(tests/slurm/env.sh DIR)"
# SLURM_CONF alone suffices: sbatch, squeue, scancel, sinfo and scontrol read it, and the
# munge socket reaches them through AuthInfo=socket=... in that slurm.conf.
set -euo pipefail
[[ $# -eq 1 ]] || { echo "usage: $0 DIR" >&2; exit 2; }
exec "$(dirname "${BASH_SOURCE[0]}")/cluster.sh" env "$1"

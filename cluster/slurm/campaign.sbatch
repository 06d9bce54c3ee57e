#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A campaign queue (cluster/campaign.py run) as a SLURM job on one node that continues itself until
# the campaign is done: the queue runs --jobs = the job's CPUs, one rank each; shortly before the
# job's time limit it is stopped (its runs write their checkpoints), and this job submits its
# successor (same options, --dependency=afterok:<this job>), which resumes every stage where it
# stopped. A campaign's stages cannot be a fixed array of jobs (a relax segment's successor depends
# on its verdict), so the queue itself is what the chain continues.
#
#   sbatch -N1 -c J [--time=T] [...] cluster/slurm/campaign.sbatch LIST... --root ROOT [run options]
#
# Everything after the sbatch options goes to `campaign.py run` (--jobs comes from the job's CPUs:
# SLURM_CPUS_PER_TASK, default 1). Each job appends one line to ROOT/campaign-chain.log, and the
# queue its log to ROOT/campaign.log. The chain ends when the queue finishes (every stage done, or
# a stage failed: the queue's exit 1), on bad input (exit 2), on scancel (SIGTERM: the queue stops
# its runs at their checkpoints; submit again to continue) or after BAGNOLD_MAX_CHAIN jobs.
#
# Environment (optional; exported to the successors):
#   BAGNOLD_ROOT        the bagnold checkout (default: found from this script's path)
#   BAGNOLD             the binary (default: $BAGNOLD_ROOT/build/portable/bagnold, as run.sbatch)
#   BAGNOLD_MARGIN_S    seconds kept back from the time limit for the runs to checkpoint and the
#                       successor to be submitted (default 300, at most a quarter of it)
#   BAGNOLD_WALL_LIMIT  HH:MM:SS, overrides the queue's time taken from the job's time limit
#   BAGNOLD_MAX_CHAIN   most jobs in one chain (default 50)
#   BAGNOLD_SBATCH_ARGS extra sbatch options for the successors
#SBATCH --job-name=bagnold-campaign
set -uo pipefail

die() { echo "campaign.sbatch: $*" >&2; exit "${code:-1}"; }

args=("$@")
root=/work/campaign  # campaign.py's default
for ((i = 0; i < ${#args[@]}; i++)); do
  case "${args[i]}" in
    --root) root=${args[i + 1]:-} ;;
    --root=*) root=${args[i]#--root=} ;;
    --jobs | --jobs=* | --background | --dry-run) code=2 die "${args[i]%%=*} is this script's to set (--jobs: sbatch -c)" ;;
    --bagnold | --bagnold=*) code=2 die "--bagnold: set BAGNOLD instead (the successors inherit it)" ;;
  esac
done
(($# >= 1)) || code=2 die "usage: sbatch -N1 -c J cluster/slurm/campaign.sbatch LIST... --root ROOT [campaign.py run options]"
root=$(realpath -m -- "$root")

if [[ -z "${BAGNOLD_ROOT:-}" ]]; then
  self=""
  [[ -n "${SLURM_JOB_ID:-}" ]] &&
    self=$(scontrol show job "$SLURM_JOB_ID" -o 2>/dev/null | tr ' ' '\n' | sed -n 's/^Command=//p')
  [[ -f "$self" ]] || self=${BASH_SOURCE[0]}
  BAGNOLD_ROOT=$(cd "$(dirname "$self")/../.." && pwd)
fi
export BAGNOLD_ROOT
export BAGNOLD=${BAGNOLD:-$BAGNOLD_ROOT/build/portable/bagnold}
[[ -x "$BAGNOLD" ]] ||
  die "no bagnold binary at $BAGNOLD (build it: cmake --preset portable && cmake --build --preset portable --target bagnold; or set BAGNOLD)"
chain=${BAGNOLD_CHAIN_INDEX:-0}
max_chain=${BAGNOLD_MAX_CHAIN:-50}
jobs=${SLURM_CPUS_PER_TASK:-1}
job=${SLURM_JOB_ID:-local}
mkdir -p "$root" || die "cannot create $root"

log() { echo "job=$job chain=$chain jobs=$jobs $*" >>"$root/campaign-chain.log"; echo "campaign.sbatch: $*"; }

# --- the queue's time: the job's time left less the margin ------------------------------------
source "$BAGNOLD_ROOT/cluster/slurm/slurm_time.sh"  # to_seconds
time_limit="" wall=""
[[ -n "${BAGNOLD_WALL_LIMIT:-}" ]] && wall=$(to_seconds "$BAGNOLD_WALL_LIMIT")
if [[ "$job" != local ]]; then
  read -r time_limit time_left < <(squeue -h -j "$job" -o "%l %L" 2>/dev/null)
  left=$(to_seconds "${time_left:-}")
  if [[ -z "$wall" && -n "$left" ]]; then
    margin=${BAGNOLD_MARGIN_S:-300}
    ((margin > left / 4)) && margin=$((left / 4))
    wall=$((left - margin))
  fi
fi

# --- the queue, stopped at the wall (timeout: SIGTERM, then exit 124) ------------------------
echo "campaign.sbatch: campaign.py run ${args[*]} --jobs $jobs (for ${wall:-unlimited} s)"
limit=()
[[ -n "$wall" ]] && limit=(timeout --signal=TERM --kill-after=600 "$wall")
"${limit[@]}" /usr/bin/python3 "$BAGNOLD_ROOT/cluster/campaign.py" run "${args[@]}" --jobs "$jobs" --bagnold "$BAGNOLD" &
queue=$!
cancelled=""
trap 'cancelled=1; kill -TERM "$queue" 2>/dev/null' TERM
while :; do
  wait "$queue"
  rc=$?
  kill -0 "$queue" 2>/dev/null || break  # a trapped signal ended the wait, not the queue
done
trap - TERM
walled=""
[[ -n "$wall" && -z "$cancelled" && $rc -eq 124 ]] && { walled=1; rc=0; }

# --- done, or the successor -------------------------------------------------------------------
summary="rc=$rc wall_s=${wall:-none}"
[[ -n "$cancelled" ]] && { log "$summary state=cancelled (SIGTERM; submit again to continue)"; exit "$rc"; }
if [[ -z "$walled" ]]; then
  case $rc in
    0) log "$summary state=done" ;;
    1) log "$summary state=done_with_failures (campaign.py status says which)" ;;
    *) log "$summary state=failed" ;;
  esac
  exit "$rc"
fi
if ((chain + 1 >= max_chain)); then
  log "$summary state=interrupted (BAGNOLD_MAX_CHAIN=$max_chain jobs reached; submit again to continue)"
  exit 1
fi
[[ "$job" == local ]] && { log "$summary state=interrupted (not in SLURM: continue by running again)"; exit 0; }
opts=(--parsable --dependency="afterok:$job" --kill-on-invalid-dep=yes --job-name="${SLURM_JOB_NAME:-bagnold-campaign}"
      --nodes=1 --cpus-per-task="$jobs" --output="$root/slurm-campaign-%j.out"
      --export="ALL,BAGNOLD_CHAIN_INDEX=$((chain + 1))")
[[ -n "$time_limit" && "$time_limit" =~ ^[0-9] ]] && opts+=(--time="$time_limit")
[[ -n "${SLURM_JOB_PARTITION:-}" ]] && opts+=(--partition="$SLURM_JOB_PARTITION")
[[ -n "${SLURM_JOB_ACCOUNT:-}" && "$SLURM_JOB_ACCOUNT" != "(null)" ]] && opts+=(--account="$SLURM_JOB_ACCOUNT")
read -r -a extra <<<"${BAGNOLD_SBATCH_ARGS:-}"
next=$(sbatch "${opts[@]}" "${extra[@]}" "$BAGNOLD_ROOT/cluster/slurm/campaign.sbatch" "${args[@]}") ||
  { log "$summary state=interrupted (sbatch of the successor failed)"; exit 1; }
log "$summary state=interrupted next=$next"
exit 0

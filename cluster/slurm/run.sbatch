#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One bagnold run as a SLURM job that continues itself from checkpoints until the run is done.
#
#   sbatch [--ntasks=N] [--time=T] [...] cluster/slurm/run.sbatch SCENE.toml OUT_DIR [--set key=value ...]
#   sbatch --array=0-K [...] cluster/slurm/run.sbatch --list LIST   # task i runs line i+1 of LIST
#                                                                   # (written by sweep.sh)
# Ranks: SLURM_NTASKS. The run gets run.wall_limit = the job's time left minus a margin, so it
# writes OUT_DIR/checkpoint.h5 and exits 0 before SLURM would kill it; if it is not done, this
# job submits its successor (same options, --dependency=afterok:<this job>, --restart) and ends.
# A job finding OUT_DIR done does nothing; one finding a checkpoint continues from it, so
# submitting the same command again resumes an unfinished run. Exit 2 (bad input) and 3
# (numerical failure) end the chain. Each job appends one line to OUT_DIR/chain.log.
#
# Environment (all optional; exported to the successors):
#   BAGNOLD_ROOT       the bagnold checkout (default: found from this script's path)
#   BAGNOLD            the binary (default: $BAGNOLD_ROOT/build/portable/bagnold, the portable
#                      preset's: it runs on any AVX2 node, with the AVX-512 pair loop where there is one)
#   BAGNOLD_LAUNCH     auto | srun | mpirun (default auto: srun when it offers the MPI plugin
#                      BAGNOLD_SRUN_MPI, default pmix, which Debian's Open MPI works with; else mpirun)
#   BAGNOLD_MARGIN_S   seconds kept back from the time limit (default 120, at most a quarter of it)
#   BAGNOLD_WALL_LIMIT HH:MM:SS, overrides the wall limit taken from the job's time limit
#   BAGNOLD_MAX_CHAIN  most jobs in one chain (default 50); the last one exits 1 if not done
#   BAGNOLD_SBATCH_ARGS extra sbatch options for the successors (e.g. "--partition=long")
# Add `--signal=B:USR1@180` to have SLURM warn the job too: the warning reaches bagnold, which
# checkpoints and exits, and the chain goes on. SIGTERM (scancel) also checkpoints, but ends the chain.
#SBATCH --job-name=bagnold
set -uo pipefail

die() { echo "run.sbatch: $*" >&2; exit "${code:-1}"; }

# --- what to run --------------------------------------------------------------------------
if [[ "${1:-}" == "--list" ]]; then
  [[ -n "${2:-}" && -n "${SLURM_ARRAY_TASK_ID:-}" ]] || die "--list LIST needs an array job (sbatch --array)"
  line=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" "$2")
  [[ -n "$line" ]] || die "$2 has no line $((SLURM_ARRAY_TASK_ID + 1))"
  eval "set -- $line"  # the list holds shell-quoted words (printf %q)
fi
(($# >= 2)) || die "usage: run.sbatch SCENE.toml OUT_DIR [--set key=value ...] | --list LIST"
scene=$(realpath -e -- "$1") || code=2 die "no scene file $1"
out=$(realpath -m -- "$2")
shift 2
sets=("$@")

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
[[ -f "$BAGNOLD_ROOT/cluster/mpi_env.sh" ]] && source "$BAGNOLD_ROOT/cluster/mpi_env.sh"
chain=${BAGNOLD_CHAIN_INDEX:-0}
max_chain=${BAGNOLD_MAX_CHAIN:-50}
ranks=${SLURM_NTASKS:-1}
job=${SLURM_JOB_ID:-local}
mkdir -p "$out" || die "cannot create $out"

log() { echo "job=$job chain=$chain ranks=$ranks $*" >>"$out/chain.log"; echo "run.sbatch: $*"; }

# --- where the run stands -----------------------------------------------------------------
resolved=$("$BAGNOLD" check "$scene" "${sets[@]}") || {
  rc=$?
  log "rc=$rc state=$( ((rc == 2)) && echo bad_input || echo check_failed) ($BAGNOLD check $scene)"
  exit "$rc"
}
where() {
  state=""
  read -r state steps target < <(python3 "$BAGNOLD_ROOT/cluster/slurm/run_state.py" "$out" <<<"$resolved")
  [[ -n "$state" ]] || die "cluster/slurm/run_state.py gave no answer (is python3 on PATH?)"
}
where
case "$state" in
  done)   log "rc=0 state=done steps=$steps/$target (nothing to do)"; exit 0 ;;
  failed) log "rc=3 state=failed steps=$steps/$target (summary.json records a failure)"; exit 3 ;;
esac
restart=()
[[ "$state" == resumable ]] && restart=(--restart "$out/checkpoint.h5")

# --- wall limit from the job's time left --------------------------------------------------
source "$BAGNOLD_ROOT/cluster/slurm/slurm_time.sh"  # to_seconds
time_limit=""
wall_limit=${BAGNOLD_WALL_LIMIT:-}
if [[ "$job" != local ]]; then
  read -r time_limit time_left < <(squeue -h -j "$job" -o "%l %L" 2>/dev/null)
  left=$(to_seconds "${time_left:-}")
  if [[ -z "$wall_limit" && -n "$left" ]]; then
    margin=${BAGNOLD_MARGIN_S:-120}
    ((margin > left / 4)) && margin=$((left / 4))
    w=$((left - margin))
    wall_limit=$(printf '%02d:%02d:%02d' $((w / 3600)) $((w % 3600 / 60)) $((w % 60)))
  fi
fi
# Both engines checkpoint at run.wall_limit and are continued by the next job.
limit_set=()
[[ -n "$wall_limit" ]] && limit_set=(--set "run.wall_limit=\"$wall_limit\"")

# --- launch -------------------------------------------------------------------------------
launch=${BAGNOLD_LAUNCH:-auto}
if [[ "$launch" == auto ]]; then
  launch=mpirun
  if [[ "$job" != local ]] && command -v srun >/dev/null &&
     srun --mpi=list 2>&1 | grep -qw "${BAGNOLD_SRUN_MPI:-pmix}"; then launch=srun; fi
fi
case "$launch" in
  srun)   launcher=(srun --mpi="${BAGNOLD_SRUN_MPI:-pmix}" --ntasks="$ranks" --kill-on-bad-exit=1) ;;
  mpirun) launcher=(mpirun -np "$ranks") ;;
  *)      die "BAGNOLD_LAUNCH is auto, srun or mpirun, not $launch" ;;
esac
echo "run.sbatch: ${launcher[*]} $BAGNOLD run $scene --out $out ${sets[*]} ${limit_set[*]} ${restart[*]}"
# Last --set wins: the wall limit goes first so that a scene's own --set run.wall_limit stands.
"${launcher[@]}" "$BAGNOLD" run "$scene" --out "$out" "${limit_set[@]}" "${sets[@]}" "${restart[@]}" &
child=$!
signalled=""
trap 'signalled=USR1; kill -USR1 "$child" 2>/dev/null' USR1
trap 'signalled=TERM; kill -USR1 "$child" 2>/dev/null' TERM
stopped_by=""
while :; do
  wait "$child"
  rc=$?
  if [[ -n "$signalled" ]]; then stopped_by=$signalled; signalled=""; continue; fi
  break
done
trap - USR1 TERM

# --- done, or the successor ---------------------------------------------------------------
first=$steps
where
summary="rc=$rc launcher=$launch steps=$first->$steps/$target wall_limit=${wall_limit:-none}"
if ((rc != 0)); then
  [[ "$stopped_by" == TERM ]] && { log "$summary state=cancelled (SIGTERM)"; exit "$rc"; }
  log "$summary state=failed"
  exit "$rc"
fi
if [[ "$state" == "done" ]]; then log "$summary state=done"; exit 0; fi
if [[ "$state" != resumable ]]; then log "$summary state=$state (exit 0 but nothing to continue from)"; exit 1; fi
if [[ "$stopped_by" == TERM ]]; then
  log "$summary state=interrupted (SIGTERM: cancelled or out of time; submit again to continue)"
  exit 0
fi
if ((chain + 1 >= max_chain)); then
  log "$summary state=interrupted (BAGNOLD_MAX_CHAIN=$max_chain jobs reached; submit again to continue)"
  exit 1
fi
[[ "$job" == local ]] && { log "$summary state=interrupted (not in SLURM: continue by running again)"; exit 0; }
opts=(--parsable --dependency="afterok:$job" --kill-on-invalid-dep=yes --job-name="${SLURM_JOB_NAME:-bagnold}"
      --ntasks="$ranks" --output="$out/slurm-%j.out" --export="ALL,BAGNOLD_CHAIN_INDEX=$((chain + 1))")
[[ -n "$time_limit" && "$time_limit" =~ ^[0-9] ]] && opts+=(--time="$time_limit")
[[ -n "${SLURM_JOB_NUM_NODES:-}" ]] && opts+=(--nodes="$SLURM_JOB_NUM_NODES")
[[ -n "${SLURM_CPUS_PER_TASK:-}" ]] && opts+=(--cpus-per-task="$SLURM_CPUS_PER_TASK")
[[ -n "${SLURM_JOB_PARTITION:-}" ]] && opts+=(--partition="$SLURM_JOB_PARTITION")
[[ -n "${SLURM_JOB_ACCOUNT:-}" && "$SLURM_JOB_ACCOUNT" != "(null)" ]] && opts+=(--account="$SLURM_JOB_ACCOUNT")
read -r -a extra <<<"${BAGNOLD_SBATCH_ARGS:-}"
next=$(sbatch "${opts[@]}" "${extra[@]}" "$BAGNOLD_ROOT/cluster/slurm/run.sbatch" "$scene" "$out" "${sets[@]}") ||
  { log "$summary state=interrupted (sbatch of the successor failed)"; exit 1; }
log "$summary state=interrupted next=$next"
exit 0

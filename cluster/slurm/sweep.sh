#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Submits a SLURM job array over scenes: one array task per scene, each a cluster/slurm/run.sbatch
# job (which continues itself from checkpoints until its run is done).
#
#   cluster/slurm/sweep.sh [--out ROOT] [--set key=value ...] [--throttle K] [--dry-run] \
#                          SCENE.toml ... [-- SBATCH_OPTION ...]
#
#   --out ROOT      output root (default out/sweep); each scene's run goes to ROOT/<its path
#                   below the scenes' common folder, without .toml>, e.g. with scenes
#                   input/table2/*/*.toml: ROOT/linear_friction/k2e5_g50_theta22/
#   --set k=v       passed to every run (after the scene's own keys)
#   --throttle K    at most K tasks running at once (--array=...%K)
#   --dry-run       write the task list and print the sbatch command, submit nothing
#   after --         options for sbatch (and, through run.sbatch, for every successor): --ntasks=N,
#                   --time=HH:MM:SS, --partition=..., --account=...
# Prints the array job id. The task list is ROOT/sweep-<date>-<id>.list (one line per task: the
# scene, its output folder and the --set words, shell-quoted); task logs go to ROOT/logs/.
# Submitting the same sweep again skips the runs that are done and continues the others.
# Then: cluster/collect.py ROOT   (one table of every summary.json: ROOT/runs.csv, ROOT/runs.h5)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=out/sweep
sets=()
scenes=()
sbatch_opts=()
throttle=""
dry=0
while (($#)); do
  case "$1" in
    --out) root=$2; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --set=*) sets+=(--set "${1#--set=}"); shift ;;
    --throttle) throttle=$2; shift 2 ;;
    --dry-run) dry=1; shift ;;
    --) shift; sbatch_opts=("$@"); break ;;
    -h|--help) sed -n '3,23p' "$0"; exit 0 ;;
    -*) echo "sweep.sh: unknown option $1 (sbatch options go after --)" >&2; exit 2 ;;
    *) s=$(realpath -e -- "$1") || { echo "sweep.sh: no scene file $1" >&2; exit 2; }; scenes+=("$s"); shift ;;
  esac
done
((${#scenes[@]})) || { echo "sweep.sh: no scenes given (see --help)" >&2; exit 2; }

# Output folder of each scene: its path below the scenes' common folder, without .toml.
common=$(dirname "${scenes[0]}")
for s in "${scenes[@]}"; do
  while [[ "$s" != "$common"/* ]]; do common=$(dirname "$common"); done
done
mkdir -p "$root/logs"
root=$(realpath -- "$root")
list=$(mktemp "$root/sweep-$(date +%Y%m%d-%H%M%S)-XXXX.list")
declare -A seen=()
for s in "${scenes[@]}"; do
  name=${s#"$common"/}
  name=${name%.toml}
  [[ -z "${seen[$name]:-}" ]] || { echo "sweep.sh: $s is given twice" >&2; rm -f "$list"; exit 2; }
  seen[$name]=1
  printf '%q ' "$s" "$root/$name" "${sets[@]}" >>"$list"
  echo >>"$list"
done
n=${#scenes[@]}
array="0-$((n - 1))${throttle:+%$throttle}"
cmd=(sbatch --parsable --array="$array" --job-name=bagnold-sweep --output="$root/logs/%A_%a.out"
     "${sbatch_opts[@]}" "$here/run.sbatch" --list "$list")
if ((dry)); then
  echo "sweep.sh: $n tasks in $list" >&2
  printf '%q ' "${cmd[@]}"
  echo
  exit 0
fi
export BAGNOLD_ROOT=${BAGNOLD_ROOT:-$(cd "$here/../.." && pwd)}
job=$("${cmd[@]}")
echo "sweep.sh: array job $job, $n tasks; logs in $root/logs/, task list $list" >&2
echo "$job"

#!/bin/bash
# SPDX-License-Identifier: MIT
# Does a stiff frictionless chute that was still accelerating after the campaign's 200 sqrt(d/g)
# relaxation cap settle, and where? Continues a campaign produce in segments of SEG sqrt(d/g),
# each a new run from the last one's checkpoint (run.initial), until TOTAL sqrt(d/g); resumable:
# a finished segment is skipped, an interrupted one continues by --restart.
#   long_relax.sh SERIES K SEG TOTAL [BAGNOLD]     e.g. linear_frictionless_e0.8_theta24 2e8 50 750
# Runs in ROOT/long_relax/<series>_k<K>/segNN (ROOT = $CAMPAIGN_ROOT or /work/campaign);
# tabulate.py turns the segments' summaries into long_relax.csv.
set -euo pipefail
series=$1 k=$2 seg=$3 total=$4
bagnold=${5:-/work/campaign/bin/bagnold-4f11153}
root=${CAMPAIGN_ROOT:-/work/campaign}
here=$(cd "$(dirname "$0")" && pwd)
checkout=$(cd "$here/../../../.." && pwd)
e=${series#*_e}; e=${e%%_theta*}; theta=${series##*_theta}
scene=$checkout/input/table2/linear_frictionless/k${k}_e${e}_theta${theta}.toml
dt=$("$bagnold" check "$scene" | sed -n 's/^dt = //p' | head -1)
sample=$(/usr/bin/python3 -c "print(round(0.05/$dt))")
steps=$(/usr/bin/python3 -c "s=$sample*4; print(round($seg/$dt/s)*s)")
sets=(--set particles.count=2000 --set box.base_x=10.0 --set box.base_z=5.0 --set run.equilibrate_steps=0
      --set "diagnostics.bulk=[5.0,31.0]" --set run.steps=$steps --set run.sample_every=$sample
      --set output.checkpoint_every=$((steps / 10)))
previous=$root/table2/$series/k${k}_produce/checkpoint.h5
dir=$root/long_relax/${series}_k$k
mkdir -p "$dir"
n=$(/usr/bin/python3 -c "import math; print(math.ceil($total/$seg - 1e-9))")
for i in $(seq -f %02g 1 "$n"); do
  out=$dir/seg$i
  state=$("$bagnold" check "$scene" "${sets[@]}" | /usr/bin/python3 "$checkout/cluster/slurm/run_state.py" "$out" | cut -d' ' -f1)
  case $state in
    done) ;;
    resumable) nice -n 5 "$bagnold" run "$scene" --out "$out" "${sets[@]}" --set "run.initial=\"$previous\"" --restart "$out/checkpoint.h5" >> "$out.log" 2>&1 ;;
    new) nice -n 5 "$bagnold" run "$scene" --out "$out" "${sets[@]}" --set "run.initial=\"$previous\"" >> "$out.log" 2>&1 ;;
    *) echo "$out: $state" >&2; exit 1 ;;
  esac
  # A segment stopped by a signal (it checkpoints and exits 0) is not a start for the next one.
  state=$("$bagnold" check "$scene" "${sets[@]}" --set "run.initial=\"$previous\"" | /usr/bin/python3 "$checkout/cluster/slurm/run_state.py" "$out" | cut -d' ' -f1)
  [[ $state == done ]] || { echo "$out: $state, stopping here" >&2; exit 0; }
  previous=$out/checkpoint.h5
done

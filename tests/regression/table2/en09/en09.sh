#!/bin/bash
# SPDX-License-Identifier: MIT
# The paper: frictionless linear spheres with e_n = 0.9 accelerate without bound at every angle
# of Table II (Sec. II). One chute at THETA (21 or 24), k_n = 2e5 (gamma_n = 42.40 gives e_n = 0.9,
# Table II's friction rows), 2000 spheres on 10 d x 5 d, from the pour (at rest: the paper starts
# from random velocities), in segments of SEGMENT steps chained by run.initial; each segment's
# summary has its drifts. Resumable.
#   en09.sh THETA [SEGMENTS=4] [SEGMENT=2500000]  (runs in ${CAMPAIGN_ROOT:-/work/campaign}/en09/theta<THETA>)
set -euo pipefail
theta=$1 segments=${2:-4} segment=${3:-2500000}
bagnold=${BAGNOLD:-/work/campaign/bin/bagnold-032505a}
checkout=$(cd "$(dirname "$0")/../../../.." && pwd)
scene=$checkout/input/table2/linear_frictionless/k2e5_e0.8_theta$theta.toml
dir=${CAMPAIGN_ROOT:-/work/campaign}/en09/theta$theta; mkdir -p "$dir"
sets=(--set particles.count=2000 --set box.base_x=10.0 --set box.base_z=5.0 --set contact.gamma_n=42.40
      --set run.equilibrate_steps=0 --set "diagnostics.bulk=[5.0,31.0]" --set run.steps=$segment
      --set run.sample_every=1000 --set output.checkpoint_every=500000)
previous=""
for i in $(seq -f %02g 1 "$segments"); do
  out=$dir/seg$i
  start=(); [[ -n $previous ]] && start=(--set "run.initial=\"$previous\"")
  state=$("$bagnold" check "$scene" "${sets[@]}" "${start[@]}" | /usr/bin/python3 "$checkout/cluster/slurm/run_state.py" "$out" | cut -d' ' -f1)
  case $state in
    done) ;;
    resumable) nice -n 5 "$bagnold" run "$scene" --out "$out" "${sets[@]}" "${start[@]}" --restart "$out/checkpoint.h5" >> "$out.log" 2>&1 ;;
    new) nice -n 5 "$bagnold" run "$scene" --out "$out" "${sets[@]}" "${start[@]}" >> "$out.log" 2>&1 ;;
    *) echo "$out: $state" >&2; exit 1 ;;
  esac
  # A segment stopped by a signal (it checkpoints and exits 0) is not a start for the next one.
  state=$("$bagnold" check "$scene" "${sets[@]}" "${start[@]}" | /usr/bin/python3 "$checkout/cluster/slurm/run_state.py" "$out" | cut -d' ' -f1)
  [[ $state == done ]] || { echo "$out: $state, stopping here" >&2; exit 0; }
  previous=$out/checkpoint.h5
done

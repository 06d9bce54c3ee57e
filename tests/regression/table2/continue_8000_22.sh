#!/bin/bash
# SPDX-License-Identifier: MIT
# One of the committed 8000-sphere 22 deg 2e5 flows continued from its produce's end for
# 100 sqrt(d/g) (4 blocks, sampled every 0.01 sqrt(d/g)) at dt = FACTOR t_c, into OUT; skipped
# when OUT is finished. What spin_dt/ and spin_balance/ measure on.
#   continue_8000_22.sh BAGNOLD ROOT E_N FACTOR OUT      (ROOT: the campaign root)
set -euo pipefail
bagnold=$1; root=$2; e=$3; factor=$4; out=$5; checkout=$(cd "$(dirname "$0")/../../.." && pwd)
[[ -f $out/summary.json ]] && exit 0
mkdir -p "$(dirname "$out")"
dt=0.00010065062703190572  # the produces' step, at 0.02 t_c
read -r steps sample < <(/usr/bin/python3 -c "
step = $dt * $factor / 0.02
s = round(0.01 / step)
print(round(100 / step / (4 * s)) * 4 * s, s)")
"$bagnold" run "$checkout/input/table2/linear_frictionless/k2e5_e${e}_theta22.toml" --out "$out" \
  $(/usr/bin/python3 "$checkout/cluster/campaign.py" sets "$checkout/cluster/campaign/table2_linear_frictionless_8000.toml" | paste -sd' ') \
  --set run.dt_factor="$factor" --set run.initial="$root/table2/linear_frictionless_8000_e${e}_theta22/k2e5_produce/checkpoint.h5" \
  --set run.steps="$steps" --set run.sample_every="$sample" --set output.checkpoint_every=$((steps / 4)) > "$out.log" 2>&1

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
mapfile -t sets < <("$checkout/cluster/campaign.py" sets "$checkout/cluster/campaign/table2_linear_frictionless.toml")
sets+=(--set run.steps=$steps --set run.sample_every=$sample --set output.checkpoint_every=$((steps / 10)))
n=$(/usr/bin/python3 -c "import math; print(math.ceil($total/$seg - 1e-9))")
source "$here/../segments.sh"
run_segments "$bagnold" "$scene" "$root/long_relax/${series}_k$k" "$n" "$root/table2/$series/k${k}_produce/checkpoint.h5" -- "${sets[@]}"

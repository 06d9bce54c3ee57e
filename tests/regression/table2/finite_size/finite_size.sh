#!/bin/bash
# SPDX-License-Identifier: MIT
# Finite size (issue 19 item 7): a steady 2000-sphere campaign chute (its kK_produce checkpoint)
# repeated 2 x 2 onto the paper's 20 d x 10 d base (8000 spheres), relaxed for the copies to part,
# then produced with the campaign's produce settings (samples every 0.01 sqrt(d/g), checkpoints
# every 5). Resumable: run it again.
#   finite_size.sh [SERIES K RELAX PRODUCE [NAME]]   (default: linear_frictionless_e0.8_theta24 2e5 100 100 produce)
# RELAX, PRODUCE in sqrt(d/g); the run's folder is ROOT/finite_size/<SERIES without its family>_k<K>,
# the production's NAME in it (own_mean.sh produces again under another name).
set -euo pipefail
checkout=$(cd "$(dirname "$0")/../../../.." && pwd)
B=${BAGNOLD:-$checkout/build/release/bagnold}
series=${1:-linear_frictionless_e0.8_theta24} K=${2:-2e5} relax=${3:-100} produce=${4:-100} name=${5:-produce}
tag=${series#linear_frictionless_}            # e0.8_theta24
e=${tag%%_*} theta=${tag##*theta}
S=$checkout/input/table2/linear_frictionless/k${K}_${e}_theta${theta}.toml
root=${CAMPAIGN_ROOT:-/work/campaign}
D=$root/finite_size/${tag}_k$K
source=$root/table2/$series/k${K}_produce
mkdir -p $D
# Steps per sqrt(d/g) at the 2000-sphere produce's time step (its 100 sqrt(d/g)).
per_unit=$(/usr/bin/python3 -c "import json; print(json.load(open('$source/summary.json'))['scene']['run']['steps'] / 100.0)")
steps() { /usr/bin/python3 -c "print(round($1 * $per_unit))"; }
mapfile -t SETS < <("$checkout/cluster/campaign.py" sets "$checkout/cluster/campaign/table2_linear_frictionless_8000.toml")
SETS+=(--set run.sample_every=$(steps 0.01) --set output.checkpoint_every=$(steps 5))
go() {  # name steps initial
  if [ -f $D/$1/summary.json ] && grep -q '"steps": '$2 $D/$1/summary.json; then return; fi
  if [ -f $D/$1/checkpoint.h5 ]; then nice $B run $S --out $D/$1 "${SETS[@]}" --set run.steps=$2 --set run.initial=\"$3\" --restart $D/$1/checkpoint.h5 >> $D/$1.log 2>&1
  else nice $B run $S --out $D/$1 "${SETS[@]}" --set run.steps=$2 --set run.initial=\"$3\" > $D/$1.log 2>&1; fi
}
go relax $(steps $relax) $source/checkpoint.h5
go $name $(steps $produce) $D/relax/checkpoint.h5

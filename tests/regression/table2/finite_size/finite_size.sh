#!/bin/bash
# SPDX-License-Identifier: MIT
# Finite size (issue 19 item 7): the steady 2000-sphere 24 deg, e_n 0.8, 2e5 chute (campaign k2e5_produce)
# repeated 2 x 2 onto the paper's 20 d x 10 d base (8000 spheres), relaxed 100 sqrt(d/g) for the copies to
# part, then produced 100 sqrt(d/g) with the campaign's produce settings. Resumable by --restart.
set -euo pipefail
checkout=$(cd "$(dirname "$0")/../../../.." && pwd)
B=${BAGNOLD:-$checkout/build/release/bagnold}
S=$checkout/input/table2/linear_frictionless/k2e5_e0.8_theta24.toml
root=${CAMPAIGN_ROOT:-/work/campaign}
D=$root/finite_size
mkdir -p $D
SETS=(--set particles.count=8000 --set box.base_x=20.0 --set box.base_z=10.0 --set run.equilibrate_steps=0
      --set "diagnostics.bulk=[5.0,31.0]" --set run.sample_every=100 --set output.checkpoint_every=50203)
go() {  # name steps initial
  if [ -f $D/$1/summary.json ] && grep -q '"steps": '$2 $D/$1/summary.json; then return; fi
  if [ -f $D/$1/checkpoint.h5 ]; then nice $B run $S --out $D/$1 "${SETS[@]}" --set run.steps=$2 --set run.initial=\"$3\" --restart $D/$1/checkpoint.h5 > $D/$1.log 2>&1
  else nice $B run $S --out $D/$1 "${SETS[@]}" --set run.steps=$2 --set run.initial=\"$3\" > $D/$1.log 2>&1; fi
}
go relax 1004000 $root/table2/linear_frictionless_e0.8_theta24/k2e5_produce/checkpoint.h5
go produce 1004000 $D/relax/checkpoint.h5

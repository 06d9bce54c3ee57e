#!/bin/bash
# SPDX-License-Identifier: MIT
# Does the free surface's fast spin feed the bulk's spin excess (docs/reproduction.md, Omega_z)?
# The 8000-sphere 22 deg 2e5 flows (e_n 0.6 and 0.8) continued from their produces for
# 100 sqrt(d/g) with a binary that writes the spin balance (profiles.h5 spin_flux, torque), then
# balance.py over them. Finished runs are skipped.
#   tests/regression/table2/spin_balance/run.sh BAGNOLD ROOT WORK > tests/regression/table2/spin_balance/spin_balance.csv
set -euo pipefail
bagnold=$1; root=$2; work=$3; here=$(cd "$(dirname "$0")" && pwd); checkout=$(cd "$here/../../../.." && pwd)
for e in 0.6 0.8; do
  series=linear_frictionless_8000_e${e}_theta22
  start=$root/table2/$series/k2e5_produce/checkpoint.h5
  out=$work/$series/k2e5_continued
  [[ -f $out/summary.json ]] && continue
  mkdir -p "$(dirname "$out")"
  "$bagnold" run "$checkout/input/table2/linear_frictionless/k2e5_e${e}_theta22.toml" --out "$out" \
    $(/usr/bin/python3 "$checkout/cluster/campaign.py" sets "$checkout/cluster/campaign/table2_linear_frictionless_8000.toml" | paste -sd' ') \
    --set run.initial="$start" --set run.steps=993564 --set run.sample_every=99 --set output.checkpoint_every=248391 > "$out.log" 2>&1
done
echo "# $(basename "$bagnold") (sha256 $(sha256sum "$bagnold" | cut -c1-12)), $(date -u +%F), from $root/table2/*/k2e5_produce; tests/regression/table2/spin_balance/run.sh"
/usr/bin/python3 "$here/balance.py" "$work"/*/k2e5_continued

#!/bin/bash
# SPDX-License-Identifier: MIT
# By hand, the campaign's k<K>_ed_long_s<seed> stages (cluster/campaign.py, [ed_run.long]) for the
# shear boxes that read `drifting` in ed_matched.csv before the campaign had them and that it has
# not run since (some from roots now lost): each at its e_n and phi (rounded to 4 digits),
# averaged over 10 times the campaign's collisions (2e4 per particle to equilibrate, 2e5 to
# average; N = 2000, e_t = 1), two seeds: does the drift end in a steady state or in inelastic
# collapse, and where the box lasts, what are its values? Laid out as a campaign root lays out its
# stages, tabulated by ed_table.py into the columns of the campaign's ed_long.csv, and merged in
# by series and stiffness, so the rows the campaign made itself stay; finished boxes are skipped.
# The 2000-sphere 22 deg boxes (2e5 at both e_n, 2e7 at e_n 0.6) were run here first, then by the
# campaign's own stage at the chute's phi to all its digits, whose rows replaced these.
#   tests/regression/table2/ed_long.sh BAGNOLD WORKDIR > ROWS.csv && cluster/campaign.py merge ROWS.csv
set -euo pipefail
bagnold=$1; work=$2; here=$(cd "$(dirname "$0")" && pwd)
# series:k:e_n:phi of the drifting boxes
boxes="linear_frictionless_8000_e0.6_theta22:2e5:0.6:0.5762 linear_frictionless_8000_e0.6_theta22:2e7:0.6:0.5788
linear_frictionless_e0.6_theta23:2e6:0.6:0.5705 linear_frictionless_e0.6_theta23:2e7:0.6:0.5713
linear_frictionless_8000_e0.8_theta22:2e6:0.8:0.5794 linear_frictionless_e0.8_theta23:2e6:0.8:0.5714"
for box in $boxes; do
  IFS=: read -r series k e phi <<< "$box"
  for seed in 1 2; do
    out=$work/$series/k${k}_ed_long_s$seed; [[ -f $out/summary.json ]] && continue
    mkdir -p "$work/$series"
    "$bagnold" run "$here/../../../input/shear_box.toml" --out "$out" --set shear_box.phi=$phi --set shear_box.e_n=$e \
      --set shear_box.e_t=1.0 --set shear_box.count=2000 --set shear_box.collisions_per_particle=200000 \
      --set shear_box.equilibrate_collisions_per_particle=20000 --set run.seed=$seed > "$out.log" 2>&1 || true
  done
done
BAGNOLD=$bagnold /usr/bin/python3 "$here/ed_table.py" "$work"

#!/bin/bash
# SPDX-License-Identifier: MIT
# ED shear boxes around the phi of the frictionless e_n = 0.8, 23 deg, 2e7 chute (0.5717): at which
# phi do the shear box's B_yy and nu* reach the chute's?
for phi in 0.5717 0.5737 0.5757 0.5777; do
  for seed in 1 2; do
    out=phi${phi}_s$seed; [[ -f $out/summary.json ]] && continue
    nice -n 5 /work/campaign/bin/bagnold-292c054 run /work/main/input/shear_box.toml --out $out --set shear_box.phi=$phi \
      --set shear_box.e_n=0.8 --set shear_box.e_t=1.0 --set shear_box.count=500 --set shear_box.collisions_per_particle=20000 \
      --set shear_box.equilibrate_collisions_per_particle=20000 --set run.seed=$seed > $out.log 2>&1
  done
done

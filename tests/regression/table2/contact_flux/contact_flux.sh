#!/bin/bash
# SPDX-License-Identifier: MIT
# States for postproc/pair_correlation.py: why does the chute collide more often per unit strain than
# the shear box at its phi? One run per case, in ${CAMPAIGN_ROOT:-/work/campaign}/contact_flux/CASE:
#   chute24k2e5, chute24k2e6, chute24k2e7  the campaign's 24 deg, e_n = 0.8 produce (k<K>_produce)
#              continued 20 sqrt(d/g) with a snapshot every 1 sqrt(d/g) (2000 spheres, 10 d x 5 d)
#   box<PHI>   the campaign's shear box (2000 spheres, e_n = 0.8, e_t = 1, 2x10^4 + 2x10^4 collisions
#              per particle) at PHI, its checkpoint every 1000 collisions per particle copied aside
#              to CASE.states/ (the averaging stage's states are those with integers/stage >= 1)
#   contact_flux.sh CASE...
set -euo pipefail
bagnold=${BAGNOLD:-$(cd "$(dirname "$0")/../../../.." && pwd)/build/release/bagnold}
checkout=$(cd "$(dirname "$0")/../../../.." && pwd)
root=${CAMPAIGN_ROOT:-/work/campaign}
mkdir -p "$root/contact_flux"
for case in "$@"; do
  out=$root/contact_flux/$case
  rm -rf "$out" "$out.states"
  case $case in
    chute24k2e5 | chute24k2e6 | chute24k2e7)
      k=${case#chute24k}
      # steps per sqrt(d/g) at dt = 0.02 t_c (the campaign's stages)
      case $k in 2e5) per=10040 ;; 2e6) per=31749 ;; 2e7) per=100400 ;; esac
      nice "$bagnold" run "$checkout/input/table2/linear_frictionless/k${k}_e0.8_theta24.toml" --out "$out" \
        --set particles.count=2000 --set box.base_x=10.0 --set box.base_z=5.0 --set run.equilibrate_steps=0 \
        --set "diagnostics.bulk=[5.0,31.0]" --set run.sample_every=$((per / 4)) --set run.steps=$((20 * per)) \
        --set output.snapshot_every=$per \
        --set "run.initial=\"$root/table2/linear_frictionless_e0.8_theta24/k${k}_produce/checkpoint.h5\"" > "$out.log" 2>&1
      ;;
    box*)
      mkdir -p "$out.states"
      nice "$bagnold" run "$checkout/input/shear_box.toml" --out "$out" --set shear_box.phi=${case#box} \
        --set shear_box.count=2000 --set shear_box.e_n=0.8 --set shear_box.collisions_per_particle=20000 \
        --set shear_box.equilibrate_collisions_per_particle=20000 --set output.checkpoint_every=2000000 > "$out.log" 2>&1 &
      pid=$! last=""
      while kill -0 $pid 2>/dev/null; do  # each checkpoint is renamed into place: a new inode
        inode=$(stat -c %i "$out/checkpoint.h5" 2>/dev/null || true)
        if [ -n "$inode" ] && [ "$inode" != "$last" ] && cp "$out/checkpoint.h5" "$out.states/$(date +%s%N).h5"; then
          last=$inode
        fi
        sleep 0.3
      done
      wait $pid
      ;;
    *) echo "contact_flux.sh: unknown case $case" >&2; exit 2 ;;
  esac
done

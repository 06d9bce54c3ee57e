#!/bin/bash
# SPDX-License-Identifier: MIT
# States for postproc/pair_correlation.py: why does the chute collide more often per unit strain than
# the shear box at its phi? One run per case, in ${CAMPAIGN_ROOT:-/work/campaign}/contact_flux/CASE:
#   chute24k<K>     the campaign's 24 deg, e_n = 0.8 row at K (k<K>_produce or _extend; K = 2e5 ... 2e8)
#                   continued 20 sqrt(d/g) with a snapshot every 1 sqrt(d/g) (2000 spheres, 10 d x 5 d)
#   chute24e06k<K>  the same at e_n = 0.6
#   wide22k<K>      the 8000-sphere list's 22 deg, e_n = 0.8 row at K (2e5, 2e6; 20 d x 10 d), continued
#                   the same way; wide22e06k<K> at e_n = 0.6
#   box<PHI>        the campaign's shear box (2000 spheres, e_n = 0.8, e_t = 1, 2x10^4 + 2x10^4 collisions
#                   per particle) at PHI, its checkpoint every 1000 collisions per particle copied aside
#                   to CASE.states/ (the averaging stage's states are those with integers/stage >= 1)
#   box<PHI>e06     the same at e_n = 0.6
#   contact_flux.sh CASE...
set -euo pipefail
bagnold=${BAGNOLD:-$(cd "$(dirname "$0")/../../../.." && pwd)/build/release/bagnold}
checkout=$(cd "$(dirname "$0")/../../../.." && pwd)
root=${CAMPAIGN_ROOT:-/work/campaign}
campaign_list=$checkout/cluster/campaign/table2_linear_frictionless.toml  # the rows' own settings
mapfile -t chute_sets < <("$checkout/cluster/campaign.py" sets "$campaign_list")
mapfile -t box_sets < <("$checkout/cluster/campaign.py" sets "$campaign_list" --ed)
mapfile -t wide_sets < <("$checkout/cluster/campaign.py" sets "${campaign_list%.toml}_8000.toml")
mkdir -p "$root/contact_flux"
for case in "$@"; do
  out=$root/contact_flux/$case
  rm -rf "$out" "$out.states"
  case $case in
    chute24k2e[5-8] | chute24e06k2e[5-8] | wide22k2e[5-6] | wide22e06k2e[5-6])
      k=${case#*k} e=0.8 theta=${case//[!0-9]/} theta=${theta:0:2}
      [[ $case == *e06* ]] && e=0.6
      series=linear_frictionless_e${e}_theta$theta sets=("${chute_sets[@]}")
      [[ $case == wide* ]] && series=linear_frictionless_8000_e${e}_theta$theta sets=("${wide_sets[@]}")
      # steps per sqrt(d/g): the row's produce's steps over its 100 sqrt(d/g) (dt = 0.02 t_c; t_c depends on e_n)
      case $e$k in
        0.82e5) per=10040 ;; 0.82e6) per=31749 ;; 0.82e7) per=100400 ;; 0.82e8) per=317500 ;;
        0.62e5) per=9936 ;; 0.62e6) per=31413 ;; 0.62e7) per=99360 ;; 0.62e8) per=314200 ;;
      esac
      scene=$checkout/input/table2/linear_frictionless/k${k}_e${e}_theta$theta.toml
      # the row's last stage: its extension where the produce's chain was too short to judge
      last_stage=$root/table2/$series/k${k}_extend
      [ -d "$last_stage" ] || last_stage=${last_stage%_extend}_produce
      nice "$bagnold" run "$scene" --out "$out" "${sets[@]}" \
        --set run.sample_every=$((per / 4)) --set run.steps=$((20 * per)) \
        --set output.snapshot_every=$per \
        --set "run.initial=\"$last_stage/checkpoint.h5\"" > "$out.log" 2>&1
      ;;
    box*)
      phi=${case#box} e=0.8
      [[ $phi == *e06 ]] && phi=${phi%e06} e=0.6
      mkdir -p "$out.states"
      nice "$bagnold" run "$checkout/input/shear_box.toml" --out "$out" "${box_sets[@]}" --set shear_box.phi=$phi \
        --set shear_box.e_n=$e --set output.checkpoint_every=2000000 > "$out.log" 2>&1 &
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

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
here=$(cd "$(dirname "$0")" && pwd)
checkout=$(cd "$here/../../../.." && pwd)
bagnold=${BAGNOLD:-$checkout/build/release/bagnold}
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
      [[ $case =~ ^(chute|wide)([0-9]+)(e06)?k(2e[5-8])$ ]]
      theta=${BASH_REMATCH[2]} k=${BASH_REMATCH[4]} e=0.8
      [[ -n ${BASH_REMATCH[3]} ]] && e=0.6
      family=linear_frictionless sets=("${chute_sets[@]}")
      [[ ${BASH_REMATCH[1]} == wide ]] && family=linear_frictionless_8000 sets=("${wide_sets[@]}")
      series=${family}_e${e}_theta$theta
      # the committed row's stage (its produce, or its extension where the produce's chain was too
      # short to judge) and its steps per sqrt(d/g)
      read -r stage per < <(/usr/bin/python3 -c "import csv, sys
r = [r for r in csv.DictReader(open(sys.argv[1])) if r['series'] == sys.argv[2] and float(r['k_n']) == float(sys.argv[3])][0]
print(r['stage'], round(int(r['steps']) / round(float(r['production_time']))))" "$here/../$family.csv" "$series" "$k")
      scene=$checkout/input/table2/linear_frictionless/k${k}_e${e}_theta$theta.toml
      last_stage=$root/table2/$series/$stage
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

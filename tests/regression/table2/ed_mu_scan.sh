#!/bin/bash
# SPDX-License-Identifier: MIT
# The hard-particle friction coefficient mu = -sigma_xy/sigma_yy of simple shear against phi (ED,
# N = 2000, e_t = 1, 2e4 collisions per particle to equilibrate, $AVERAGE (default 6e4) to
# average): a steady chute at angle theta needs
# sigma_xy/sigma_yy = -tan(theta) (Eq. 1-2), so in the hard-particle limit its bulk phi is where
# this curve crosses tan(theta). Resumable: finished boxes are skipped.
#   [BAGNOLD=bin] [AVERAGE=60000] ed_mu_scan.sh E_N PHI...   (runs in ${CAMPAIGN_ROOT:-/work/campaign}/ed_mu_scan)
set -euo pipefail
e=$1; shift
bagnold=${BAGNOLD:-/work/campaign/bin/bagnold-032505a}
checkout=$(cd "$(dirname "$0")/../../.." && pwd)
dir=${CAMPAIGN_ROOT:-/work/campaign}/ed_mu_scan; mkdir -p "$dir"
for phi in "$@"; do
  out=$dir/e${e}_phi$phi; [[ -f $out/summary.json ]] && continue
  rm -rf "$out"
  nice -n 5 "$bagnold" run "$checkout/input/shear_box.toml" --out "$out" --set shear_box.phi=$phi \
    --set shear_box.e_n=$e --set shear_box.e_t=1.0 --set shear_box.count=2000 \
    --set shear_box.collisions_per_particle=${AVERAGE:-60000} --set shear_box.equilibrate_collisions_per_particle=20000 \
    --set run.seed=1 > "$out.log" 2>&1 || echo "$out: exit $?" >&2
done

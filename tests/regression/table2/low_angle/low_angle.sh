#!/bin/bash
# SPDX-License-Identifier: MIT
# Does the frictionless e_n = 0.8 chute flow at 21-22 deg, and from which start? k_n = 2e5, 2000
# spheres on 10 d x 5 d (the campaign's settings) unless said otherwise, one run per case:
#   rest21/22  from the pour at rest, 21 or 22 deg, 200 sqrt(d/g)
#   hot21      from the pour with chute.initial_temperature = 2 g d (Sec. II: random velocities)
#   tilt21/22  from the campaign's steady 24 deg flow (k2e5_produce) tilted down, 300 sqrt(d/g)
#   big21      hot21 at the paper's size, 8000 spheres on 20 d x 10 d
#   wide21e06  e_n = 0.6: the campaign's 21 deg develop (1000 sqrt(d/g), creeping; at 2000 spheres it
#              stopped 800 sqrt(d/g) later) repeated 2 x 2 onto 20 d x 10 d, 800 sqrt(d/g)
#   [STEPS=N] low_angle.sh CASE...   (runs in ${CAMPAIGN_ROOT:-/work/campaign}/low_angle/CASE, its log appended to CASE.log;
#   resumable; STEPS extends it by --restart, a multiple of the run.steps its checkpoint was written with, so
#   that each of its 4 blocks is whole blocks of the old run: wide21e06 is at 15900000, next 31800000)
set -euo pipefail
bagnold=${BAGNOLD:-$(cd "$(dirname "$0")/../../../.." && pwd)/build/release/bagnold}
checkout=$(cd "$(dirname "$0")/../../../.." && pwd)
root=${CAMPAIGN_ROOT:-/work/campaign}
steady24=$root/table2/linear_frictionless_e0.8_theta24/k2e5_produce/checkpoint.h5
creep21e06=$root/table2/linear_frictionless_e0.6_theta21/develop/checkpoint.h5
# the campaign's chute settings, at its size (2000 spheres) or the paper's (8000: the scenes' own)
mapfile -t small < <("$checkout/cluster/campaign.py" sets "$checkout/cluster/campaign/table2_linear_frictionless.toml")
mapfile -t big < <("$checkout/cluster/campaign.py" sets "$checkout/cluster/campaign/table2_linear_frictionless_8000.toml")
common=(--set run.sample_every=1000 --set output.checkpoint_every=500000)
for case in "$@"; do
  e=0.8
  case $case in
    rest21 | rest22) theta=${case#rest} sets=("${small[@]}" --set run.steps=${STEPS:-2000000}) ;;
    hot21) theta=21 sets=("${small[@]}" --set run.steps=${STEPS:-2000000} --set chute.initial_temperature=2.0) ;;
    tilt21 | tilt22) theta=${case#tilt} sets=("${small[@]}" --set run.steps=${STEPS:-3000000} --set "run.initial=\"$steady24\"") ;;
    big21) theta=21 sets=("${big[@]}" --set run.steps=${STEPS:-2000000} --set chute.initial_temperature=2.0) ;;
    wide21e06) theta=21 e=0.6 sets=("${big[@]}" --set run.steps=${STEPS:-7950000} --set "run.initial=\"$creep21e06\"") ;;
    *) echo "low_angle.sh: unknown case $case" >&2; exit 2 ;;
  esac
  out=$root/low_angle/$case
  restart=()
  [ -f "$out/checkpoint.h5" ] && restart=(--restart "$out/checkpoint.h5")
  nice "$bagnold" run "$checkout/input/table2/linear_frictionless/k2e5_e${e}_theta$theta.toml" --out "$out" \
    "${sets[@]}" "${common[@]}" "${restart[@]}" >> "$out.log" 2>&1 || echo "low_angle.sh: $case exit $?" >&2
done

#!/bin/bash
# SPDX-License-Identifier: MIT
# The paper: frictionless linear spheres with e_n = 0.9 accelerate without bound at every angle
# of Table II (Sec. II). One chute at THETA (21 or 24), k_n = 2e5 (gamma_n = 42.40 gives e_n = 0.9,
# Table II's friction rows), 2000 spheres on 10 d x 5 d, from the pour (at rest: the paper starts
# from random velocities), in segments of SEGMENT steps chained by run.initial; each segment's
# summary has its drifts. Resumable.
#   en09.sh THETA [SEGMENTS=4] [SEGMENT=2500000]  (runs in ${CAMPAIGN_ROOT:-/work/campaign}/en09/theta<THETA>)
set -euo pipefail
theta=$1 segments=${2:-4} segment=${3:-2500000}
bagnold=${BAGNOLD:-/work/campaign/bin/bagnold-032505a}
checkout=$(cd "$(dirname "$0")/../../../.." && pwd)
scene=$checkout/input/table2/linear_frictionless/k2e5_e0.8_theta$theta.toml
dir=${CAMPAIGN_ROOT:-/work/campaign}/en09/theta$theta
mapfile -t sets < <("$checkout/cluster/campaign.py" sets "$checkout/cluster/campaign/table2_linear_frictionless.toml")
sets+=(--set contact.gamma_n=42.40 --set run.steps=$segment --set run.sample_every=1000
       --set output.checkpoint_every=500000)
source "$(dirname "$0")/../segments.sh"
run_segments "$bagnold" "$scene" "$dir" "$segments" "" -- "${sets[@]}"

#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Remakes input/default_steady.h5, the developed flow that input/default.toml starts from, the way
# the shipped file was made: pour the default chute and run it 5.3x10^6 steps at 24 deg, then
# 7x10^6 steps at 22 deg (the flow at 24 deg on this 10 d x 5 d base was still accelerating after
# 530 sqrt(d/g); at 22 deg it settles). About an hour on one core.
#   input/make_default_state.sh [BAGNOLD_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
bagnold=${1:-build/release/bagnold}
work=build/default_state
common=(--set run.equilibrate_steps=0 --set run.sample_every=1000 --set run.thermo_every=250000
        --set output.checkpoint_every=250000)
"$bagnold" run input/default.toml "${common[@]}" --set 'run.initial=""' --set chute.angle_deg=24 \
  --set run.steps=5300000 --out "$work/24"
"$bagnold" run input/default.toml "${common[@]}" --set chute.angle_deg=22 --set run.steps=7000000 \
  --set "run.initial=\"$PWD/$work/24/checkpoint.h5\"" --out "$work/22"
# A zero-step run re-saves the state alone: no statistics, no Verlet-list positions (a small file).
"$bagnold" run input/default.toml --set run.steps=0 --set "run.initial=\"$PWD/$work/22/checkpoint.h5\"" \
  --out "$work/shipped"
cp "$work/shipped/checkpoint.h5" input/default_steady.h5
echo "wrote input/default_steady.h5"

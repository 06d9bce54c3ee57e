#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Remakes input/default_steady.h5, the developed flow at 24 deg that input/default.toml starts
# from, the way the shipped file was made: pour the default chute and run it 5.3x10^6 steps at
# 24 deg, 7x10^6 at 22 deg (an earlier shipped state), then 2x10^7 at 24 deg (2000 sqrt(d/g),
# the paper's equilibration length; the kinetic energy per particle levels off at about 46 after
# some 1000 sqrt(d/g)); a zero-step run then re-saves the state alone (no statistics: a small
# file). About 3.5 hours on one core.
#   input/make_default_state.sh [BAGNOLD_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
bagnold=${1:-build/release/bagnold}
work=build/default_state
common=(--set run.equilibrate_steps=0 --set run.sample_every=1000 --set run.thermo_every=200000
        --set output.checkpoint_every=500000)
"$bagnold" run input/default.toml "${common[@]}" --set 'run.initial=""' --set chute.angle_deg=24 \
  --set run.steps=5300000 --out "$work/24a"
"$bagnold" run input/default.toml "${common[@]}" --set chute.angle_deg=22 --set run.steps=7000000 \
  --set "run.initial=\"$PWD/$work/24a/checkpoint.h5\"" --out "$work/22"
"$bagnold" run input/default.toml "${common[@]}" --set chute.angle_deg=24 --set run.steps=20000000 \
  --set "run.initial=\"$PWD/$work/22/checkpoint.h5\"" --out "$work/24"
"$bagnold" run input/default.toml --set run.steps=0 --set "run.initial=\"$PWD/$work/24/checkpoint.h5\"" \
  --out "$work/shipped"
cp "$work/shipped/checkpoint.h5" input/default_steady.h5
echo "wrote input/default_steady.h5"

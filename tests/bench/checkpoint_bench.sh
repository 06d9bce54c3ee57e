#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Checkpoint write and read time and peak memory per rank (checkpoint_bench) of a 64 000-sphere
# chute on 1, 2 and 4 ranks, `repeats` runs each, alternating; the lines of each run as printed.
# On a 2-core machine the 4-rank runs are oversubscribed (2 ranks a core).
#   tests/bench/checkpoint_bench.sh BUILD_DIR [repeats] [particles] [DIR for the file]
set -euo pipefail
build=${1:?usage: checkpoint_bench.sh BUILD_DIR [repeats] [particles] [dir]}
repeats=${2:-3}
particles=${3:-64000}
dir=${4:-${TMPDIR:-/tmp}}
source "$(dirname "$0")/../../cluster/mpi_env.sh"
for ((k = 0; k < repeats; ++k)); do
  for ranks in 1 2 4; do
    mpiexec --oversubscribe -n "$ranks" "$build/tests/bench/checkpoint_bench" --particles "$particles" --dir "$dir"
  done
done

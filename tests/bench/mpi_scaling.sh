#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Speedup from 1 to 2 ranks of the DEM chute, and bytes sent per step per rank, for 16 000 and
# 64 000 flowing particles: the best of `repeats` runs of scaling_bench for each (other load on
# the machine only ever slows a run down). Also the speedup of the compute alone (busiest rank's
# pair loop, lists and integration), which other load on the cores does not distort the way it
# distorts the waits of the exchange.
#   tests/bench/mpi_scaling.sh BUILD_DIR [repeats] [steps]
set -euo pipefail
build=${1:?usage: mpi_scaling.sh BUILD_DIR [repeats] [steps]}
repeats=${2:-3}
steps=${3:-500}
source "$(dirname "$0")/../../cluster/mpi_env.sh"
for n in 16000 64000; do
  declare -A best=() compute=()
  for ((k = 0; k < repeats; ++k)); do
    for ranks in 1 2; do
      line=$(mpiexec -n "$ranks" "$build/tests/mpi/scaling_bench" --particles "$n" --steps "$steps")
      echo "$line"
      t=$(sed -E 's/.* s_per_step ([^ ]+).*/\1/' <<<"$line")
      c=$(sed -E 's/.*compute_s_per_step ([^ ]+).*/\1/' <<<"$line")
      if [[ -z "${best[$ranks]:-}" ]] || awk "BEGIN{exit !($t < ${best[$ranks]})}"; then best[$ranks]=$t; fi
      if [[ -z "${compute[$ranks]:-}" ]] || awk "BEGIN{exit !($c < ${compute[$ranks]})}"; then compute[$ranks]=$c; fi
    done
  done
  awk -v n="$n" -v t1="${best[1]}" -v t2="${best[2]}" -v c1="${compute[1]}" -v c2="${compute[2]}" \
    'BEGIN{printf "particles %d: best s/step 1 rank %.4e, 2 ranks %.4e, speedup %.2f; compute speedup %.2f\n",
           n, t1, t2, t1 / t2, c1 / c2}'
  unset best compute
done

#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Speedup from 1 to 2 ranks of the DEM chute, and bytes sent per step per rank, for 16 000 and
# 64 000 flowing particles. The 1- and 2-rank runs alternate, `repeats` rounds of each; printed:
# every run, the speedup of each round (its 1-rank run over the 2-rank run that followed it) with
# their min-max and median, and the best of each (other load on the machine only ever slows a run
# down). Also the speedup of the compute alone (busiest rank's pair loop, lists and integration),
# which other load on the cores does not distort the way it distorts the waits of the exchange.
#   tests/bench/mpi_scaling.sh BUILD_DIR [repeats] [steps]
set -euo pipefail
build=${1:?usage: mpi_scaling.sh BUILD_DIR [repeats] [steps]}
repeats=${2:-3}
steps=${3:-500}
source "$(dirname "$0")/../../cluster/mpi_env.sh"
field() { sed -E "s/.* $1 ([^ ]+).*/\1/" <<<"$2"; }
for n in 16000 64000; do
  rounds=""
  for ((k = 0; k < repeats; ++k)); do
    for ranks in 1 2; do
      line=$(mpiexec -n "$ranks" "$build/tests/mpi/scaling_bench" --particles "$n" --steps "$steps")
      echo "$line"
      rounds+="$ranks $(field s_per_step "$line") $(field compute_s_per_step "$line")"$'\n'
    done
  done
  awk -v n="$n" '
    $1 == 1 { t1 = $2; c1 = $3; if (!b1 || t1 < b1) b1 = t1; if (!d1 || c1 < d1) d1 = c1 }
    $1 == 2 { r[++m] = t1 / $2; if (!b2 || $2 < b2) b2 = $2; if (!d2 || $3 < d2) d2 = $3 }
    END {
      for (i = 1; i <= m; ++i) for (j = i + 1; j <= m; ++j) if (r[j] < r[i]) { x = r[i]; r[i] = r[j]; r[j] = x }
      median = m % 2 ? r[(m + 1) / 2] : 0.5 * (r[m / 2] + r[m / 2 + 1])
      printf "particles %d: speedup per round %.2f-%.2f, median %.2f over %d rounds; best s/step 1 rank %.4e, 2 ranks %.4e, speedup %.2f; compute speedup %.2f\n",
             n, r[1], r[m], median, m, b1, b2, b1 / b2, d1 / d2
    }' <<<"$rounds"
done

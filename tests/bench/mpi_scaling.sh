#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Speedup from 1 to 2 ranks of the DEM chute, and bytes sent per step per rank, for 16 000 and
# 64 000 flowing particles. The 1- and 2-rank runs alternate, `repeats` rounds of each; printed:
# every run, the speedup of each round (its 1-rank run over the 2-rank run that followed it) with
# their min-max and median, and the best of each (other load on the machine only ever slows a run
# down). Also the speedup of the compute alone (busiest rank's pair loop, lists and integration),
# which other load on the cores does not distort the way it distorts the waits of the exchange.
# Each round ends with two independent 1-rank runs of half the particles at once (scaling_bench
# --independent): the 1-rank time over theirs is the most that 2 ranks can give on these two cores
# (the ceiling), and the speedup over the ceiling is what the halo costs.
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
    for ranks in 1 2 i; do
      if [[ $ranks == i ]]; then args=(-n 2 "$build/tests/mpi/scaling_bench" --independent)
      else args=(-n "$ranks" "$build/tests/mpi/scaling_bench"); fi
      line=$(mpiexec "${args[@]}" --particles "$n" --steps "$steps")
      echo "$line"
      rounds+="$ranks $(field s_per_step "$line") $(field compute_s_per_step "$line")"$'\n'
    done
  done
  awk -v n="$n" '
    $1 == 1 { t1 = $2; c1 = $3; if (!b1 || t1 < b1) b1 = t1; if (!d1 || c1 < d1) d1 = c1 }
    $1 == 2 { r[++m] = t1 / $2; t2 = $2; if (!b2 || $2 < b2) b2 = $2; if (!d2 || $3 < d2) d2 = $3 }
    $1 == "i" { c[m] = t1 / $2; e[m] = $2 / t2 }
    function sort(a, k,   i, j, x) {
      for (i = 1; i <= k; ++i) for (j = i + 1; j <= k; ++j) if (a[j] < a[i]) { x = a[i]; a[i] = a[j]; a[j] = x }
    }
    function median(a, k) { return k % 2 ? a[(k + 1) / 2] : 0.5 * (a[k / 2] + a[k / 2 + 1]) }
    END {
      sort(r, m); sort(c, m); sort(e, m)
      printf "particles %d: speedup per round %.2f-%.2f, median %.2f over %d rounds; best s/step 1 rank %.4e, 2 ranks %.4e, speedup %.2f; compute speedup %.2f\n",
             n, r[1], r[m], median(r, m), m, b1, b2, b1 / b2, d1 / d2
      printf "particles %d: ceiling (two independent half runs) %.2f-%.2f, median %.2f; speedup over ceiling %.2f-%.2f, median %.2f\n",
             n, c[1], c[m], median(c, m), e[1], e[m], median(e, m)
    }' <<<"$rounds"
done

#!/bin/bash
# SPDX-License-Identifier: MIT
# Is the bulk's spin excess over the material rotation (Omega_z + gammadot/2, docs/reproduction.md)
# the integrator's? The 8000-sphere e_n 0.6 22 deg 2e5 flow continued from its produce's end for
# 100 sqrt(d/g) at dt = 0.02 t_c (the campaign's), 0.04 and 0.08 t_c, sampled every 0.01 sqrt(d/g);
# profile_flatness.py's spin columns for each. An excess made by the time step grows with it.
#   tests/regression/table2/spin_dt/run.sh BAGNOLD ROOT WORK > tests/regression/table2/spin_dt/spin_dt.csv
set -euo pipefail
bagnold=$1; root=$2; work=$3; here=$(cd "$(dirname "$0")" && pwd)
start=$root/table2/linear_frictionless_8000_e0.6_theta22/k2e5_produce/checkpoint.h5
for factor in 0.08 0.04 0.02; do
  "$here/../continue_8000_22.sh" "$bagnold" "$root" 0.6 $factor \
    "$work/table2/linear_frictionless_8000_e0.6_theta22_dt$factor/k2e5_produce"
done
echo "# $(basename "$bagnold") (sha256 $(sha256sum "$bagnold" | cut -c1-12)), $(date -u +%F), from $start; tests/regression/table2/spin_dt/run.sh"
/usr/bin/python3 "$here/../profile_flatness.py" "$work"

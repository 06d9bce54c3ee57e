#!/bin/bash
# SPDX-License-Identifier: MIT
# Does the free surface's fast spin feed the bulk's spin excess (docs/reproduction.md, Omega_z)?
# The 8000-sphere 22 deg 2e5 flows (e_n 0.6 and 0.8) continued from their produces for
# 100 sqrt(d/g) with a binary that writes the spin balance (profiles.h5 spin_flux, torque), then
# balance.py over them. Finished runs are skipped.
#   tests/regression/table2/spin_balance/run.sh BAGNOLD ROOT WORK > tests/regression/table2/spin_balance/spin_balance.csv
set -euo pipefail
bagnold=$1; root=$2; work=$3; here=$(cd "$(dirname "$0")" && pwd)
for e in 0.6 0.8; do
  "$here/../continue_8000_22.sh" "$bagnold" "$root" $e 0.02 "$work/linear_frictionless_8000_e${e}_theta22/k2e5_continued"
done
echo "# $(basename "$bagnold") (sha256 $(sha256sum "$bagnold" | cut -c1-12)), $(date -u +%F), from $root/table2/*/k2e5_produce; tests/regression/table2/spin_balance/run.sh"
/usr/bin/python3 "$here/balance.py" "$work"/*/k2e5_continued

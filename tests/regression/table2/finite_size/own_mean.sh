#!/bin/bash
# SPDX-License-Identifier: MIT
# The own-mean temperature (T_star_own: T about each sample's own bin mean) on a finite-size pair:
# the campaign's 2000-sphere produce and finite_size.sh's 8000-sphere one, each run again with the
# binary given (one that writes T_star_own) from the state it started from, into
# ROOT/finite_size/<tag>_k<K>/own2000 (../rerun_own.sh, which checks that T*, phi and B_yy come
# back bit for bit) and own8000.
#   own_mean.sh SERIES K RELAX PRODUCE   (the lengths finite_size.sh ran the 8000-sphere pair with)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
checkout=$(cd "$here/../../../.." && pwd)
B=${BAGNOLD:-$checkout/build/release/bagnold}
series=$1 K=$2 relax=$3 produce=$4
tag=${series#linear_frictionless_}
root=${CAMPAIGN_ROOT:-/work/campaign}
D=$root/finite_size/${tag}_k$K
BAGNOLD=$B CAMPAIGN_ROOT=$root $here/../rerun_own.sh $series k${K}_produce $D/own2000
BAGNOLD=$B $here/finite_size.sh $series $K $relax $produce own8000

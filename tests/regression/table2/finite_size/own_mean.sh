#!/bin/bash
# SPDX-License-Identifier: MIT
# The own-mean temperature (T_star_own: T about each sample's own bin mean) on a finite-size pair:
# the campaign's 2000-sphere produce and finite_size.sh's 8000-sphere one, each run again with the
# binary given (one that writes T_star_own) from the state it started from, into
# ROOT/finite_size/<tag>_k<K>/own2000 and own8000. The trajectories are the ones already run, so
# every other value must come back as it was: checked here on T* and phi of the 2000-sphere run.
#   own_mean.sh SERIES K RELAX PRODUCE   (the lengths finite_size.sh ran the 8000-sphere pair with)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
checkout=$(cd "$here/../../../.." && pwd)
B=${BAGNOLD:-$checkout/build/release/bagnold}
series=$1 K=$2 relax=$3 produce=$4
tag=${series#linear_frictionless_}
root=${CAMPAIGN_ROOT:-/work/campaign}
D=$root/finite_size/${tag}_k$K
record=$here/../$series/k${K}_produce.json
if [ ! -f $D/own2000/summary.json ]; then
  mapfile -t sets < <(/usr/bin/python3 -c "import json; [print(s) for s in json.load(open('$record'))['provenance']['set']]")
  # the record names the scene in the campaign's worktree of the day: the same file of this checkout
  scene=$checkout/input/$(/usr/bin/python3 -c "import json; print(json.load(open('$record'))['provenance']['scene'].split('/input/', 1)[1])")
  args=(); for s in "${sets[@]}"; do args+=(--set "$s"); done
  nice $B run $scene --out $D/own2000 "${args[@]}" > $D/own2000.log 2>&1
fi
BAGNOLD=$B $here/finite_size.sh $series $K $relax $produce own8000
/usr/bin/python3 - "$root/table2/$series/k${K}_produce/summary.json" "$D/own2000/summary.json" <<'PY'
import json, sys
before, again = (json.load(open(p))["bulk"] for p in sys.argv[1:3])
for name in ("T_star", "phi", "B_yy"):
    if before[name] != again[name]:
        sys.exit(f"own_mean.sh: {name} {again[name]} is not the campaign's {before[name]}: not the same trajectory")
print("own_mean.sh: T*, phi, B_yy of the 2000-sphere run as the campaign's")
PY

#!/bin/bash
# SPDX-License-Identifier: MIT
# A campaign produce run again, with the binary given, from the state it started from, into
# OUT (default ROOT/own_mean/<series>/<stage>): the same trajectory, with the values the binary
# adds (e.g. T_star_own, D_star_own). Checks that T*, phi and B_yy come back bit for bit.
#   rerun_own.sh SERIES STAGE [OUT]      (BAGNOLD: the binary; CAMPAIGN_ROOT: ROOT, /work/campaign)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
checkout=$(cd "$here/../../.." && pwd)
B=${BAGNOLD:-$checkout/build/release/bagnold}
series=$1 stage=$2
root=${CAMPAIGN_ROOT:-/work/campaign}
out=${3:-$root/own_mean/$series/$stage}
record=$here/$series/$stage.json
if [ ! -f $out/summary.json ]; then
  mkdir -p "$(dirname $out)"
  mapfile -t sets < <(/usr/bin/python3 -c "import json; [print(s) for s in json.load(open('$record'))['provenance']['set']]")
  # the record names the scene in the campaign's worktree of the day: the same file of this checkout
  scene=$checkout/input/$(/usr/bin/python3 -c "import json; print(json.load(open('$record'))['provenance']['scene'].split('/input/', 1)[1])")
  args=(); for s in "${sets[@]}"; do args+=(--set "$s"); done
  nice $B run $scene --out $out "${args[@]}" > $out.log 2>&1
fi
/usr/bin/python3 - "$root/table2/$series/$stage/summary.json" "$out/summary.json" <<'PY'
import json, sys
before, again = (json.load(open(p))["bulk"] for p in sys.argv[1:3])
for name in ("T_star", "phi", "B_yy"):
    if before[name] != again[name]:
        sys.exit(f"rerun_own.sh: {name} {again[name]} is not the campaign's {before[name]}: not the same trajectory")
own = again.get("T_star_own") or {}
print(f"rerun_own.sh: {sys.argv[2]}: T*, phi, B_yy as the campaign's; T_star_own {own.get('mean')} +- {own.get('err')}")
PY

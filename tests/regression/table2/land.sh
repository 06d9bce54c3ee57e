#!/bin/bash
# SPDX-License-Identifier: MIT
# Lands a campaign's results here: its --results folder merged in (cluster/campaign.py merge), the
# CSVs made from its root (matched, profile_flatness, released, verdict_noise) merged in for the
# (series, stiffness) groups that RESULTS holds rows of, then temperature_budget.csv and the
# claims and figures (postproc/reproduce.py) made again from what is committed.
#   land.sh ROOT RESULTS [--series GLOB]... [--stiffness K]...
# A chain still running in ROOT at a stiffness RESULTS has no row for leaves that stiffness's
# committed rows as they are; verdict_noise.py ends a chain at its last landed window.
set -euo pipefail
(($# >= 2)) || { echo "usage: land.sh ROOT RESULTS [--series GLOB]... [--stiffness K]..." >&2; exit 2; }
root=$1 results=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
checkout=$(cd "$here/../../.." && pwd)
[[ -d "$root/table2" ]] || { echo "land.sh: $root has no table2/ (expected a campaign root)" >&2; exit 2; }
made=$(mktemp -d)
trap 'rm -rf "$made"' EXIT
/usr/bin/python3 "$checkout/cluster/campaign.py" merge "$results" "$@"
for script in matched profile_flatness released verdict_noise; do  # matched.py reads the json just merged
  /usr/bin/python3 "$here/$script.py" "$root" > "$made/$script.csv"
done
/usr/bin/python3 "$checkout/cluster/campaign.py" merge "$made"/*.csv --groups-of "$results" "$@"
/usr/bin/python3 "$here/temperature_budget.py" > "$made/temperature_budget.csv"
mv "$made/temperature_budget.csv" "$here/temperature_budget.csv"
/usr/bin/python3 "$checkout/postproc/reproduce.py" | tail -1

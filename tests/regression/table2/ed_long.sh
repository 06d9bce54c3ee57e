#!/bin/bash
# SPDX-License-Identifier: MIT
# The shear boxes that read `drifting` in ed_matched.csv, at their e_n and phi (rounded to 4
# digits), averaged over 10 times the campaign's collisions (2e4 per particle to equilibrate, 2e5
# to average; N = 2000, e_t = 1), two seeds: does the drift end in a steady state or in inelastic
# collapse, and where the box lasts, what are its values?
#   tests/regression/table2/ed_long.sh BAGNOLD WORKDIR > tests/regression/table2/ed_long.csv
set -euo pipefail
bagnold=$1; work=$2; here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
# e_n:phi of the drifting boxes: 22 deg e_n 0.6 (2000 spheres 2e5, 2e7; 8000 spheres 2e5, 2e7),
# 23 deg e_n 0.6 (2e6, 2e7), 22 deg e_n 0.8 (2000 spheres 2e5; 8000 spheres 2e6), 23 deg e_n 0.8 (2e6)
for box in 0.6:0.5750 0.6:0.5774 0.6:0.5762 0.6:0.5788 0.6:0.5705 0.6:0.5713 0.8:0.5756 0.8:0.5794 0.8:0.5714; do
  e=${box%:*} phi=${box#*:}
  for seed in 1 2; do
    out=$work/e${e}_phi${phi}_s$seed; [[ -f $out/summary.json ]] && continue
    "$bagnold" run "$here/../../../input/shear_box.toml" --out "$out" --set shear_box.phi=$phi --set shear_box.e_n=$e \
      --set shear_box.e_t=1.0 --set shear_box.count=2000 --set shear_box.collisions_per_particle=200000 \
      --set shear_box.equilibrate_collisions_per_particle=20000 --set run.seed=$seed > "$out.log" 2>&1 || true
  done
done
echo "# Shear boxes (N = 2000, e_t = 1, 2e4 + 2e5 collisions per particle) at the phi of the campaign's drifting boxes, two seeds;"
echo "# $(basename "$bagnold") (sha256 $(sha256sum "$bagnold" | cut -c1-12)), $(date -u +%F), tests/regression/table2/ed_long.sh."
echo "# production_strain: the production's sheared time (shear rate 1); collapse_strain: the time from the start at which the"
echo "# box collapsed inelastically. err = one standard deviation of the 4 block means; drifts relative, over the production."
/usr/bin/python3 - "$work" <<'PY'
import glob, json, os, re, sys
keys = ("T_star", "T_star_own", "B_yy", "B_xy", "nu_star", "q6")  # columns as ed_matched.csv's (bulk.*)
drifts = ("temperature", "pressure", "collision_rate")
print(",".join(["e_n", "phi", "seed", "flow_state", "production_strain", "collapse_strain", "wall_s"]
               + [f"bulk.{k}.{m}" for k in keys for m in ("mean", "err")] + [f"drift.{d}.slope" for d in drifts]))
for path in sorted(glob.glob(os.path.join(sys.argv[1], "e*_phi*_s*/summary.json"))):
    e_n, phi, seed = re.search(r"e([0-9.]+)_phi([0-9.]+)_s(\d+)", path).groups()
    s = json.load(open(path))
    failure = s.get("failure") or ""
    collapse = re.search(r"\(t = ([0-9.e+-]+)\)", failure).group(1) if failure else ""
    bulk, drift = s.get("bulk") or {}, s.get("drifts") or {}
    row = [e_n, phi, seed, s["flow_state"], "" if failure else f"{s['sim_time']:.4g}", collapse, f"{s['wall_s']:.0f}"]
    row += [f"{bulk[k][m]:.6g}" if k in bulk else "" for k in keys for m in ("mean", "err")]
    row += [f"{drift[d]['slope']:.4g}" if d in drift else "" for d in drifts]
    print(",".join(row))
PY

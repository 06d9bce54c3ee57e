#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# README's first command: install what is missing, build (Release), run input/default.toml.
set -euo pipefail
cd "$(dirname "$0")/.."
cluster/install_deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target bagnold
source cluster/mpi_env.sh
# One rank per core: the chute is shared among ranks by columns (DESIGN.md, parallel).
ranks=$(nproc)
mpirun -np "$ranks" build/release/bagnold run input/default.toml "$@"
echo
echo "summary (out/default/summary.json):"
python3 - <<'PY'
import json
s = json.load(open("out/default/summary.json"))
for key in ("engine", "ranks", "particles", "steps", "wall_s", "particle_steps_per_s", "flow_state"):
    print(f"  {key:22s} {s[key]}")
PY

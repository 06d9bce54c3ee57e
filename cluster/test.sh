#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# README's second command: install what is missing, build with warnings as errors, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
cluster/install_deps.sh
cmake --preset ci >/dev/null
cmake --build --preset ci
source cluster/mpi_env.sh
ctest --preset ci

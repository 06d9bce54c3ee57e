#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# README's second command: install what is missing, build with warnings as errors and run every
# test; then build with AddressSanitizer + UndefinedBehaviorSanitizer and run the unit and MPI
# tests again under them (leak checking off: Open MPI's own allocations are not ours).
set -euo pipefail
cd "$(dirname "$0")/.."
cluster/install_deps.sh
source cluster/mpi_env.sh
cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan

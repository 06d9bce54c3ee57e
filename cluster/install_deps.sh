#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs what bagnold needs on Debian 12 (apt), only what is missing: quick when all is there.
#   cluster/install_deps.sh          build, run and test dependencies
#   cluster/install_deps.sh --bench  also LAMMPS, for tests/bench/chute_vs_lammps.sh
set -euo pipefail

packages=(cmake g++ make pkg-config libopenmpi-dev openmpi-bin libhdf5-openmpi-dev hdf5-tools
          libeigen3-dev libmetis-dev libtomlplusplus-dev libcli11-dev libspdlog-dev libgtest-dev
          nlohmann-json3-dev python3 python3-numpy python3-h5py python3-matplotlib python3-scipy
          slurmctld slurmd slurm-client munge)  # a private single-node SLURM for tests/cluster
[[ "${1:-}" == "--bench" ]] && packages+=(lammps)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

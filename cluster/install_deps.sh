#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs what bagnold needs on Debian 12 (apt), only what is missing: quick when all is there.
#   cluster/install_deps.sh          build, run and test dependencies
#   cluster/install_deps.sh --bench  also LAMMPS for tests/bench/chute_vs_lammps.sh: Debian's binary
#                                    and, from Debian's source, builds with bagnold's flags
#                                    (cluster/build_lammps.sh, cached: quick once built)
#   cluster/install_deps.sh --viewer also ParaView (~440 MB) and a virtual display, for the
#                                    `viewer` test (tests/viewer/test_paraview.sh)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

packages=(cmake g++ make pkg-config libopenmpi-dev openmpi-bin libhdf5-openmpi-dev hdf5-tools
          libeigen3-dev libmetis-dev libtomlplusplus-dev libcli11-dev libspdlog-dev libgtest-dev
          nlohmann-json3-dev python3 python3-numpy python3-h5py python3-matplotlib python3-scipy
          slurmctld slurmd slurm-client munge)  # a private single-node SLURM for tests/cluster
bench=0
for arg in "$@"; do
  case "$arg" in
    --bench) bench=1; packages+=(lammps) ;;
    --viewer) packages+=(paraview python3-paraview xvfb xauth) ;;
    *) echo "install_deps: unknown option $arg" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install_deps: all ${#packages[@]} packages present"
else
  echo "install_deps: installing ${missing[*]}"
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
((bench == 0)) || "$here/build_lammps.sh"

# SPDX-License-Identifier: MIT
# Sourced by the scripts that call mpirun: Open MPI refuses root unless told, and a laptop or CI
# box may have fewer cores than ranks asked for.
if [[ $(id -u) -eq 0 ]]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
export OMPI_MCA_rmaps_base_oversubscribe=1

# SPDX-License-Identifier: MIT
# Sourced by the scripts that call mpirun: Open MPI refuses root unless told, and a laptop or CI
# box may have fewer cores than ranks asked for.
if [[ $(id -u) -eq 0 ]]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
export OMPI_MCA_rmaps_base_oversubscribe=1
# Intra-node messages through shared-memory buffers rather than Open MPI's single copy between
# processes (CMA: a process_vm_readv system call per message, dear on this VM, whose kernel runs
# with page-table isolation): the 2-rank step of 16 000 spheres is then 5-10 % shorter, in each
# of 5 alternated rounds (scaling_bench, 2026-12-14). A value already set is kept; on bare metal
# CMA may be the faster one, so measure there (tests/bench/mpi_scaling.sh).
export OMPI_MCA_btl_vader_single_copy_mechanism=${OMPI_MCA_btl_vader_single_copy_mechanism:-none}

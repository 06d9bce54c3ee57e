# SPDX-License-Identifier: MIT
bagnold_module(parallel communicator.cpp halo.cpp migrate.cpp ownership.cpp partition.cpp metis_partitioner.cpp)
target_link_libraries(bagnold_parallel PUBLIC bagnold_core bagnold_neighbor)

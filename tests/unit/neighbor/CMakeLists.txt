# SPDX-License-Identifier: MIT
bagnold_unit_test(neighbor_tests "bagnold_neighbor;bagnold_parallel" verlet_list_test.cpp)

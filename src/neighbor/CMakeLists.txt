# SPDX-License-Identifier: MIT
bagnold_module(neighbor cell_grid.cpp verlet_list.cpp)
target_link_libraries(bagnold_neighbor PUBLIC bagnold_core)

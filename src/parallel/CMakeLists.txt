# SPDX-License-Identifier: MIT
bagnold_module(parallel halo.cpp)
target_link_libraries(bagnold_parallel PUBLIC bagnold_core)

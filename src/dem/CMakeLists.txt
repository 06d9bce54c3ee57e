# SPDX-License-Identifier: MIT
bagnold_module(dem binary_collision.cpp engine.cpp guards.cpp)
target_link_libraries(bagnold_dem PUBLIC bagnold_core bagnold_neighbor bagnold_parallel bagnold_config)

# SPDX-License-Identifier: MIT
bagnold_module(setup chute.cpp tile.cpp)
target_link_libraries(bagnold_setup PUBLIC bagnold_dem bagnold_config)

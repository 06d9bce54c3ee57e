# SPDX-License-Identifier: MIT
bagnold_unit_test(dem_tests "bagnold_setup;bagnold_config"
                  binary_collision_test.cpp friction_test.cpp conservation_test.cpp guards_test.cpp
                  trajectory_test.cpp)

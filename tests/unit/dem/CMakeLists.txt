# SPDX-License-Identifier: MIT
bagnold_unit_test(dem_tests "bagnold_setup;bagnold_config"
                  binary_collision_test.cpp friction_test.cpp conservation_test.cpp guards_test.cpp initial_velocities_test.cpp
                  kernel_test.cpp trajectory_test.cpp)
# Only in a build whose own target lacks AVX-512 does the kernel's code stand apart.
if(BAGNOLD_KERNEL_V4)
  add_test(NAME unit.kernel_isa COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kernel_isa.py $<TARGET_FILE:bagnold>)
  set_tests_properties(unit.kernel_isa PROPERTIES LABELS unit TIMEOUT 120)
endif()

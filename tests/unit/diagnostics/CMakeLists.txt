# SPDX-License-Identifier: MIT
bagnold_unit_test(diagnostics_tests "bagnold_diagnostics;bagnold_setup;bagnold_config;bagnold_io"
                  q6_test.cpp contact_statistics_test.cpp kinematics_test.cpp static_stress_test.cpp
                  split_test.cpp flow_state_test.cpp profiles_file_test.cpp)

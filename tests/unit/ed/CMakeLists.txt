# SPDX-License-Identifier: MIT
bagnold_unit_test(ed_tests bagnold_ed test_bond_order.cpp test_cell_grid.cpp test_collision_rule.cpp test_engine.cpp
                  test_event_tree.cpp test_shear_box.cpp test_shear_box_restart.cpp test_small_box.cpp test_box_state.cpp
                  test_measurements.cpp test_wn_distribution.cpp)

# SPDX-License-Identifier: MIT
bagnold_unit_test(config_tests bagnold_config test_defaults.cpp test_resolve.cpp test_overrides.cpp
                  test_round_trip.cpp test_errors.cpp test_bad_scenes.cpp test_input_scenes.cpp test_warnings.cpp
                  test_kinds.cpp)
target_compile_definitions(config_tests PRIVATE BAGNOLD_BAD_SCENES="${PROJECT_SOURCE_DIR}/tests/data/bad_scenes"
                                                BAGNOLD_INPUT_DIR="${PROJECT_SOURCE_DIR}/input")

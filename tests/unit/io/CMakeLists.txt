# SPDX-License-Identifier: MIT
bagnold_unit_test(io_tests bagnold_io checkpoint_test.cpp snapshot_test.cpp)
target_compile_definitions(io_tests PRIVATE BAGNOLD_INPUT_DIR="${PROJECT_SOURCE_DIR}/input"
                                            BAGNOLD_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests")

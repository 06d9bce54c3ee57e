# SPDX-License-Identifier: MIT
bagnold_unit_test(io_tests bagnold_io checkpoint_test.cpp snapshot_test.cpp)

# SPDX-License-Identifier: MIT
bagnold_unit_test(io_tests bagnold_io snapshot_test.cpp)

# SPDX-License-Identifier: MIT
# postproc/ (theory curves and figures), with Debian's python3-numpy, -scipy, -h5py, -matplotlib.
foreach(suite theory figures speed_accuracy reproduce relaxation)
  add_test(NAME postproc_${suite} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(postproc_${suite} PROPERTIES LABELS postproc TIMEOUT 120)
endforeach()
# Runs a small shear box: the real Lees–Edwards state, read back with no pair closer than d.
add_test(NAME postproc_pair_correlation COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_pair_correlation.py
                                                $<TARGET_FILE:bagnold>)
set_tests_properties(postproc_pair_correlation PROPERTIES LABELS postproc TIMEOUT 120)
# tests/regression/table2's tables made from a campaign root (on synthetic roots) and from its CSVs
# (temperature_budget), and land.sh on a copy of the checkout (about 40 s: it remakes the figures).
add_test(NAME postproc_table2_tables COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_table2_tables.py)
set_tests_properties(postproc_table2_tables PROPERTIES LABELS postproc TIMEOUT 300)
# The small tabulating scripts of tests/regression/table2 (contact_flux, long_relax, low_angle,
# finite_size/parted.py, ed_table.py), each on synthetic inputs with a known answer.
add_test(NAME postproc_table2_tabulate COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_table2_tabulate.py)
set_tests_properties(postproc_table2_tabulate PROPERTIES LABELS postproc TIMEOUT 300)

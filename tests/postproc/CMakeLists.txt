# SPDX-License-Identifier: MIT
# postproc/ (theory curves and figures), with Debian's python3-numpy, -scipy, -h5py, -matplotlib.
foreach(suite theory figures speed_accuracy reproduce relaxation)
  add_test(NAME postproc_${suite} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(postproc_${suite} PROPERTIES LABELS postproc TIMEOUT 120)
endforeach()

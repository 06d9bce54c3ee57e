# SPDX-License-Identifier: MIT
# The fault suite (ctest -L faults): runs meet kills, signals, a full disk and a folder they may no
# longer write at random moments, and end as an uninterrupted run ends. About 2 minutes on 2 cores;
# BAGNOLD_FAULT_SEED=N replays the moments of a run (each run prints its seed).
add_test(NAME faults COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_faults.py $<TARGET_FILE:bagnold>
                             ${PROJECT_SOURCE_DIR}/input)
set_tests_properties(faults PROPERTIES LABELS faults TIMEOUT 900
                     ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

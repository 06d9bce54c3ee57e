# SPDX-License-Identifier: MIT
add_test(NAME cli COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py $<TARGET_FILE:bagnold>
                          ${PROJECT_SOURCE_DIR}/input)
set_tests_properties(cli PROPERTIES LABELS cli TIMEOUT 600)
add_test(NAME restart COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.py $<TARGET_FILE:bagnold>
                              ${PROJECT_SOURCE_DIR}/input)
set_tests_properties(restart PROPERTIES LABELS cli TIMEOUT 600)
add_test(NAME hardening COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_hardening.py $<TARGET_FILE:bagnold>
                                ${PROJECT_SOURCE_DIR}/input ${PROJECT_SOURCE_DIR}/tests/data/bad_scenes)
set_tests_properties(hardening PROPERTIES LABELS cli TIMEOUT 900)
add_test(NAME advise COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_advise.py $<TARGET_FILE:bagnold>
                             ${PROJECT_SOURCE_DIR}/input)
set_tests_properties(advise PROPERTIES LABELS cli TIMEOUT 300)
# Pastes the continue commands that runs print (mpiexec -n R ...): the MPI environment of
# cluster/mpi_env.sh, whoever runs the tests.
add_test(NAME safety COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_safety.py $<TARGET_FILE:bagnold>
                             ${PROJECT_SOURCE_DIR}/input)
set_tests_properties(safety PROPERTIES LABELS cli TIMEOUT 900
                     ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_test(NAME shear_box_restart COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_shear_box_restart.py
                                        $<TARGET_FILE:bagnold> ${PROJECT_SOURCE_DIR}/input)
set_tests_properties(shear_box_restart PROPERTIES LABELS cli TIMEOUT 900)

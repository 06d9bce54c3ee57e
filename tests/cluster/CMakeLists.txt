# SPDX-License-Identifier: MIT
# cluster/: the collector, run_state.py and sweep.sh --dry-run without SLURM (seconds), and the
# job scripts against a real single-node SLURM started by the test (about a minute; skipped, with
# one line "SLURM could not start: <reason>", where it cannot start).
add_test(NAME cluster_scripts
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cluster_scripts.py ${PROJECT_SOURCE_DIR}/cluster)
set_tests_properties(cluster_scripts PROPERTIES LABELS cluster TIMEOUT 120)
add_test(NAME cluster_slurm
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.py $<TARGET_FILE:bagnold> ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster_slurm PROPERTIES LABELS cluster TIMEOUT 480 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

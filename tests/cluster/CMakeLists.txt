# SPDX-License-Identifier: MIT
# cluster/: the collector, run_state.py and sweep.sh --dry-run without SLURM (seconds), and the
# job scripts (sweep.sh, run.sbatch, campaign.sbatch) against a real single-node SLURM started by
# the test (one to three minutes; skipped, with one line "SLURM could not start: <reason>", where
# it cannot start).
add_test(NAME cluster_scripts
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cluster_scripts.py ${PROJECT_SOURCE_DIR}/cluster)
set_tests_properties(cluster_scripts PROPERTIES LABELS cluster TIMEOUT 120)
add_test(NAME cluster_slurm
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.py $<TARGET_FILE:bagnold> ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster_slurm PROPERTIES LABELS cluster TIMEOUT 480 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# cluster/campaign.py on a 200-sphere campaign: run to the end, stopped and resumed (about 30 s).
add_test(NAME cluster_campaign
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.py $<TARGET_FILE:bagnold> ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster_campaign PROPERTIES LABELS cluster TIMEOUT 300)
# cluster/chain_drift.py on synthetic chains of known drift (seconds).
add_test(NAME cluster_chain_drift COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_chain_drift.py)
set_tests_properties(cluster_chain_drift PROPERTIES LABELS cluster TIMEOUT 120)
# cluster/results_merge.py and `campaign.py merge` on hand-made CSVs (under a second).
add_test(NAME cluster_results_merge
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_results_merge.py ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster_results_merge PROPERTIES LABELS cluster TIMEOUT 60)

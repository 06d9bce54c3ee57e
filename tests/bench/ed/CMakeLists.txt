# SPDX-License-Identifier: MIT
add_executable(ed_bench ed_bench.cpp)
target_link_libraries(ed_bench PRIVATE bagnold_ed)
add_test(NAME bench.ed.tiny COMMAND ed_bench --n 500 --phi 0.5 --per-particle 20)
set_tests_properties(bench.ed.tiny PROPERTIES LABELS bench TIMEOUT 120)
add_executable(memory_latency memory_latency.cpp)
add_test(NAME bench.ed.memory_latency.smoke COMMAND memory_latency --max-mb 2 --loads 100000)
set_tests_properties(bench.ed.memory_latency.smoke PROPERTIES LABELS bench TIMEOUT 60)

# SPDX-License-Identifier: MIT
# Benchmarks: their own executables, registered in CTest at a small size (label "bench") so that
# they never rot. The full runs are scripts (chute_vs_lammps.sh), not tests.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ed/CMakeLists.txt)
  add_subdirectory(ed)
endif()

# chute_bench: bagnold's side of chute_vs_lammps.sh (prepares the shared state, times steps).
add_executable(chute_bench chute_bench.cpp)
target_link_libraries(chute_bench PRIVATE bagnold_setup bagnold_config)
target_compile_definitions(chute_bench PRIVATE BAGNOLD_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Smoke: 200 flowing particles on a 5 d x 5 d base, 100 steps, one run of each code (bagnold
# alone where LAMMPS is not installed).
add_test(NAME bench.chute_vs_lammps.smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chute_vs_lammps.sh --smoke
                 --bench $<TARGET_FILE:chute_bench> --cache ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(bench.chute_vs_lammps.smoke PROPERTIES LABELS bench TIMEOUT 120)

# builds.py: one round of the default chute (200 steps) and the default shear box on this build.
add_test(NAME bench.builds.smoke
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/builds.py --runs 1 --steps 200 this=$<TARGET_FILE:bagnold>)
set_tests_properties(bench.builds.smoke PROPERTIES LABELS bench TIMEOUT 120)

# checkpoint_bench: time and peak memory per rank of writing and reading the chute's checkpoint
# (checkpoint_bench.sh: 1, 2, 4 ranks at 64 000 spheres); its smoke run is in tests/mpi, beside the
# other MPI benches' (it needs their mpiexec flags).
add_executable(checkpoint_bench checkpoint_bench.cpp ${PROJECT_SOURCE_DIR}/src/app/state_checkpoint.cpp)
target_link_libraries(checkpoint_bench PRIVATE bagnold_io bagnold_config bagnold_diagnostics bagnold_dem bagnold_parallel)

# SPDX-License-Identifier: MIT
# MPI tests: GoogleTest executables with an MPI main (mpi_main.cpp), each registered in CTest once
# per rank count, as NAME_np<N>, run under mpiexec with the label "mpi".

# Open MPI wants --oversubscribe for more ranks than cores (CI boxes have 2) and refuses root
# without --allow-run-as-root.
set(bagnold_mpiexec_flags "")
execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE mpiexec_version ERROR_QUIET)
if(mpiexec_version MATCHES "Open MPI|OpenRTE")
  list(APPEND bagnold_mpiexec_flags --oversubscribe)
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(uid STREQUAL "0")
    list(APPEND bagnold_mpiexec_flags --allow-run-as-root)
  endif()
endif()

add_library(bagnold_mpi_main OBJECT mpi_main.cpp)
target_link_libraries(bagnold_mpi_main PUBLIC GTest::gtest bagnold_base)

# bagnold_mpi_test(NAME RANKS n... LIBS lib... SOURCES file...)
function(bagnold_mpi_test name)
  cmake_parse_arguments(arg "" "" "RANKS;LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE bagnold_mpi_main ${arg_LIBS} GTest::gtest)
  foreach(ranks IN LISTS arg_RANKS)
    add_test(NAME ${name}_np${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${bagnold_mpiexec_flags}
                     ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${name}> ${MPIEXEC_POSTFLAGS})
    set_tests_properties(${name}_np${ranks} PROPERTIES LABELS mpi PROCESSORS ${ranks} TIMEOUT 300)
  endforeach()
endfunction()

bagnold_mpi_test(halo_tests RANKS 1 2 4 LIBS bagnold_parallel SOURCES halo_test.cpp migration_test.cpp)
bagnold_mpi_test(chute_tests RANKS 1 2 4 LIBS "bagnold_setup;bagnold_diagnostics;bagnold_config"
                 SOURCES chute_test.cpp)

# Not a test: speedup and traffic of 1 -> 2 ranks (tests/bench/mpi_scaling.sh); registered at a tiny size so
# that it keeps building and running.
add_executable(scaling_bench scaling_bench.cpp)
target_link_libraries(scaling_bench PRIVATE bagnold_setup bagnold_config)
add_test(NAME scaling_bench_smoke_np2
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${bagnold_mpiexec_flags} ${MPIEXEC_PREFLAGS}
                 $<TARGET_FILE:scaling_bench> --particles 2000 --steps 20 ${MPIEXEC_POSTFLAGS})
set_tests_properties(scaling_bench_smoke_np2 PROPERTIES LABELS "mpi;bench" PROCESSORS 2 TIMEOUT 120)
# The ceiling run: a chute per rank, no halo between them.
add_test(NAME scaling_bench_independent_smoke_np2
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${bagnold_mpiexec_flags} ${MPIEXEC_PREFLAGS}
                 $<TARGET_FILE:scaling_bench> --particles 2000 --steps 20 --independent --per-rank ${MPIEXEC_POSTFLAGS})
set_tests_properties(scaling_bench_independent_smoke_np2 PROPERTIES LABELS "mpi;bench" PROCESSORS 2 TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "ranks 2 independent particles 2000 .* ghosts_per_rank 0 .*rank 1 pair")
bagnold_mpi_test(checkpoint_tests RANKS 1 2 4
                 LIBS "bagnold_io;bagnold_dem;bagnold_diagnostics;bagnold_config;bagnold_parallel;bagnold_setup"
                 SOURCES checkpoint_test.cpp ${PROJECT_SOURCE_DIR}/src/app/state_checkpoint.cpp
                         ${PROJECT_SOURCE_DIR}/src/app/start_state.cpp)
# checkpoint_bench (tests/bench) at a tiny size, so that it keeps building and running.
add_test(NAME checkpoint_bench_smoke_np2
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${bagnold_mpiexec_flags} ${MPIEXEC_PREFLAGS}
                 $<TARGET_FILE:checkpoint_bench> --particles 2000 --warmup 20 --dir ${CMAKE_CURRENT_BINARY_DIR}
                 ${MPIEXEC_POSTFLAGS})
set_tests_properties(checkpoint_bench_smoke_np2 PROPERTIES LABELS "mpi;bench" PROCESSORS 2 TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "ranks 2 .* path collective")

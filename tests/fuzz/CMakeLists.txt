# SPDX-License-Identifier: MIT
# Fuzz targets (docs/testing.md). Under the fuzz preset (clang, BAGNOLD_FUZZ=ON) they are
# libFuzzer programs; in every other build they replay the seed corpus and every crash found so
# far, as tests (label unit, so the asan preset runs them under the sanitizers).
set(fuzz_main $<IF:$<BOOL:${BAGNOLD_FUZZ}>,,${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp>)

add_executable(fuzz_scene fuzz_scene.cpp ${fuzz_main})
target_link_libraries(fuzz_scene PRIVATE bagnold_config)

add_executable(fuzz_checkpoint fuzz_checkpoint.cpp ${PROJECT_SOURCE_DIR}/src/app/state_checkpoint.cpp
                               ${PROJECT_SOURCE_DIR}/src/app/shear_box_checkpoint.cpp ${fuzz_main})
target_link_libraries(fuzz_checkpoint PRIVATE bagnold_io bagnold_config bagnold_diagnostics bagnold_dem
                                              bagnold_parallel bagnold_ed)

if(BAGNOLD_FUZZ)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer)
  return()
endif()
add_test(NAME fuzz_scene_replay
         COMMAND fuzz_scene ${PROJECT_SOURCE_DIR}/input/default.toml ${PROJECT_SOURCE_DIR}/input/shear_box.toml
                 ${PROJECT_SOURCE_DIR}/input/table2 ${PROJECT_SOURCE_DIR}/input/shear_box
                 ${PROJECT_SOURCE_DIR}/tests/data/bad_scenes ${CMAKE_CURRENT_SOURCE_DIR}/crashes/scene)
add_test(NAME fuzz_checkpoint_replay
         COMMAND fuzz_checkpoint ${CMAKE_CURRENT_SOURCE_DIR}/corpus/checkpoint
                 ${CMAKE_CURRENT_SOURCE_DIR}/crashes/checkpoint)
# Findings inside HDF5 itself (crashes/checkpoint_hdf5: a valid header in front of a damaged
# body segfaults libhdf5) cannot be fixed here; replayed as they were found, without the valid
# header, they show that the header check keeps such damage away from HDF5.
add_test(NAME fuzz_checkpoint_hdf5_replay COMMAND fuzz_checkpoint ${CMAKE_CURRENT_SOURCE_DIR}/crashes/checkpoint_hdf5)
set_tests_properties(fuzz_scene_replay fuzz_checkpoint_replay fuzz_checkpoint_hdf5_replay PROPERTIES LABELS unit
                     TIMEOUT 300)
# Our own checkpoint findings were made with valid headers (see fuzz_checkpoint.cpp): replay them so.
set_tests_properties(fuzz_checkpoint_replay PROPERTIES ENVIRONMENT BAGNOLD_FUZZ_SEAL=1)

# SPDX-License-Identifier: MIT
target_sources(bagnold PRIVATE advise.cpp block_regroup.cpp escape_check.cpp launch.cpp main.cpp run_chute.cpp run_options.cpp
                               run_shear_box.cpp scene_json.cpp resources.cpp shear_box_checkpoint.cpp
                               output_dir.cpp start_state.cpp state_checkpoint.cpp stop_request.cpp thermo.cpp version.cpp
                               target_features.cpp)

# The check that the CPU has what the build targets (cpu_check.hpp), compiled for any x86-64 CPU:
# the -march given last wins over the build's. An object library, so that its constructor is linked
# in although nothing calls it.
add_library(bagnold_cpu_check OBJECT cpu_check.cpp)
target_link_libraries(bagnold_cpu_check PUBLIC bagnold_base)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(bagnold_cpu_check PRIVATE -march=x86-64 -mtune=generic)
endif()
target_link_libraries(bagnold PRIVATE bagnold_cpu_check)

# The default chute's speed-accuracy table, compiled in: `bagnold advise` works from any folder.
set(speed_accuracy_csv ${PROJECT_SOURCE_DIR}/tests/regression/speed_accuracy/default_chute.csv)
file(READ ${speed_accuracy_csv} BAGNOLD_SPEED_ACCURACY_CSV)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${speed_accuracy_csv})
configure_file(speed_accuracy_table.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/speed_accuracy_table.cpp @ONLY)
target_sources(bagnold PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/speed_accuracy_table.cpp)

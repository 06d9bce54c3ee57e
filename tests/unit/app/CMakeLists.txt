# SPDX-License-Identifier: MIT
bagnold_unit_test(app_tests bagnold_cpu_check test_cpu_check.cpp ${PROJECT_SOURCE_DIR}/src/app/target_features.cpp)
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/app)

# Two programs guarded by the check, each built for a feature list of its own (cpu_check_probe.cpp).
foreach(probe present unlikely)
  add_executable(cpu_check_probe_${probe} cpu_check_probe.cpp)
  target_link_libraries(cpu_check_probe_${probe} PRIVATE bagnold_cpu_check)
  target_include_directories(cpu_check_probe_${probe} PRIVATE ${PROJECT_SOURCE_DIR}/src/app)
endforeach()
target_compile_definitions(cpu_check_probe_unlikely PRIVATE BAGNOLD_PROBE_UNLIKELY)
target_compile_definitions(app_tests PRIVATE BAGNOLD_PROBE_PRESENT="$<TARGET_FILE:cpu_check_probe_present>"
                                             BAGNOLD_PROBE_UNLIKELY="$<TARGET_FILE:cpu_check_probe_unlikely>")
add_dependencies(app_tests cpu_check_probe_present cpu_check_probe_unlikely)

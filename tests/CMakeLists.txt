# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

# bagnold_unit_test(NAME LIBS SOURCES...): one GoogleTest executable linked against the given
# module libraries (a list), each test case registered in CTest with the label "unit".
function(bagnold_unit_test name libs)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${libs} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(regression)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/CMakeLists.txt)
  add_subdirectory(mpi)
endif()
foreach(suite cluster postproc fuzz faults viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(bagnold VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BAGNOLD_WERROR "Treat warnings as errors" OFF)
option(BAGNOLD_TESTS "Build the test suite" ON)
option(BAGNOLD_FUZZ "Link the fuzz targets with libFuzzer (clang; the fuzz preset)" OFF)

find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "bagnold needs a parallel HDF5 (Debian: libhdf5-openmpi-dev)")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)

# Every module is a static library of its own (src/<module>/CMakeLists.txt) built on bagnold_base,
# which carries the include paths, dependencies and warnings; bagnold_lib links them all.
add_library(bagnold_base INTERFACE)
target_include_directories(bagnold_base INTERFACE ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include
                           ${HDF5_INCLUDE_DIRS} ${METIS_INCLUDE_DIR})
target_link_libraries(bagnold_base INTERFACE MPI::MPI_C ${HDF5_LIBRARIES} Eigen3::Eigen
                      tomlplusplus::tomlplusplus CLI11::CLI11 spdlog::spdlog
                      nlohmann_json::nlohmann_json ${METIS_LIBRARY})
# The C API only: Open MPI's deprecated C++ bindings do not compile warning-free.
target_compile_definitions(bagnold_base INTERFACE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
# sqrt need not set errno, which would keep it out of SIMD lanes (the pair loop's contact chunks).
target_compile_options(bagnold_base INTERFACE -fno-math-errno)
target_compile_options(bagnold_base INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${BAGNOLD_WERROR}>:-Werror>)
add_library(bagnold_lib INTERFACE)

configure_file(include/bagnold/version.hpp.in ${PROJECT_BINARY_DIR}/include/bagnold/version.hpp @ONLY)

# bagnold_module(NAME SOURCES...): the library of one module, linked into bagnold_lib.
function(bagnold_module name)
  add_library(bagnold_${name} STATIC ${ARGN})
  target_link_libraries(bagnold_${name} PUBLIC bagnold_base)
  target_link_libraries(bagnold_lib INTERFACE bagnold_${name})
endfunction()

foreach(module core config contact neighbor setup dem io diagnostics parallel ed)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()

add_executable(bagnold)
add_subdirectory(src/app)
target_link_libraries(bagnold PRIVATE bagnold_lib)

if(BAGNOLD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

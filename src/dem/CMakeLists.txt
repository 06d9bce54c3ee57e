# SPDX-License-Identifier: MIT
bagnold_module(dem binary_collision.cpp engine.cpp guards.cpp kernel_choice.cpp)
target_link_libraries(bagnold_dem PUBLIC bagnold_core bagnold_neighbor bagnold_parallel bagnold_config)

# The pair loop's kernels (include/bagnold/dem/pair_loop.hpp): pair_loop.cpp compiled once per
# kernel, each into its own namespace. Neither flag changes a result.
#   -fno-trapping-math: the Coulomb cap's selects divide in one arm, which the loop may then
#     compute for every lane; with trapping math only AVX-512's masked division lets the loop
#     vectorise, and built for AVX2 it ran at half its speed.
#   -fno-devirtualize-speculatively: a guess at the sink's virtual calls would emit the guessed
#     inline function here, for the linker to pick for everyone (pair_loop.cpp).
function(bagnold_pair_loop_kernel ns)
  add_library(bagnold_pair_loop_${ns} OBJECT pair_loop.cpp)
  target_link_libraries(bagnold_pair_loop_${ns} PRIVATE bagnold_base)
  target_compile_definitions(bagnold_pair_loop_${ns} PRIVATE BAGNOLD_KERNEL_NS=${ns})
  target_compile_options(bagnold_pair_loop_${ns} PRIVATE -fno-trapping-math -fno-devirtualize-speculatively ${ARGN})
  target_sources(bagnold_dem PRIVATE $<TARGET_OBJECTS:bagnold_pair_loop_${ns}>)
endfunction()
bagnold_pair_loop_kernel(base)

# The base kernel is named after the build's target: the last -march of its flags.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
string(REGEX MATCHALL "-march=[^ ]+" marches "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}")
set(build_target "x86-64")  # GCC's and clang's default on x86-64
if(marches)
  list(POP_BACK marches build_target)
  string(REPLACE "-march=" "" build_target "${build_target}")
endif()
set_property(SOURCE kernel_choice.cpp APPEND PROPERTY COMPILE_DEFINITIONS BAGNOLD_BUILD_TARGET="${build_target}")

option(BAGNOLD_KERNEL_V4 "Also build the pair loop for x86-64-v4 (AVX-512), run where the CPU has it" OFF)
if(BAGNOLD_KERNEL_V4)
  if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    message(FATAL_ERROR "BAGNOLD_KERNEL_V4 is for x86-64 builds")
  endif()
  bagnold_pair_loop_kernel(x86_64_v4 -march=x86-64-v4)  # the -march given last wins over the build's
  set_property(SOURCE kernel_choice.cpp APPEND PROPERTY COMPILE_DEFINITIONS BAGNOLD_KERNEL_V4)
endif()

// SPDX-License-Identifier: MIT
// A binary built for instructions its CPU lacks (a -march=native build copied to another machine,
// a portable build on a CPU older than x86-64-v3) says so in one line and exits 1, instead of
// dying with SIGILL somewhere in its first loop.
//
// The features the build's code may use come from the compiler's predefined macros, captured in
// target_features.cpp, which is compiled with the flags of the rest of the code and holds only
// constant data. cpu_check.cpp asks the CPU for them and is compiled for plain x86-64, so that its
// own code runs anywhere; it runs from a constructor of high priority, before any static
// initialiser of the code it guards. It is written in C's terms (char arrays, no templates): a
// template instantiated here could be linked from another file, built for the target.
#pragma once

#include <cstddef>

namespace bagnold::app {

// The instruction-set extensions the build's code may use, named as __builtin_cpu_supports names
// them ("avx2", "avx512f"), null-terminated: data, not a function, since a function of
// target_features.cpp could hold the very instructions the check is for.
extern const char* const target_features[];

// Whether this CPU (and its operating system) offers the feature; false for a name not known here.
bool cpu_has(const char* feature);

// Writes the features of `wanted` (null-terminated) for which `has` says no into `out`, separated
// by spaces and cut to size - 1 characters; returns how many there are.
int missing_features(const char* const* wanted, bool (*has)(const char*), char* out, std::size_t size);

}  // namespace bagnold::app

// SPDX-License-Identifier: MIT
// A program guarded by the CPU check (src/app/cpu_check.hpp) and built, as far as the check knows,
// for a feature list of its own: it says which of its initialisation and main ran.
#include <cstdio>

#include "cpu_check.hpp"

namespace bagnold::app {

#ifdef BAGNOLD_PROBE_UNLIKELY
// No CPU has both: Intel never made FMA4, and AMD dropped it (Zen, 2017) before it took up
// AVX-512 (Zen 4, 2022).
constinit const char* const target_features[] = {"avx512f", "fma4", nullptr};
#else
constinit const char* const target_features[] = {"sse3", nullptr};  // every x86-64 CPU since 2005
#endif

}  // namespace bagnold::app

namespace {

struct Initialiser {
  Initialiser() { std::puts("static initialiser ran"); }
} initialiser;

}  // namespace

int main() { std::puts("main ran"); }

// SPDX-License-Identifier: MIT
// Compiled for plain x86-64 (src/app/CMakeLists.txt): this code runs on any CPU, before the code
// built for the target's extensions (cpu_check.hpp).
#include "cpu_check.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace bagnold::app {

namespace {

// Before main and before every static initialiser of default priority (101 is the first that
// programs may use): those of the guarded code may already hold its instructions.
[[gnu::constructor(101)]] void refuse_a_cpu_without_the_target_features() {
  char missing[512];
  if (missing_features(target_features, cpu_has, missing, sizeof missing) == 0) return;
  std::fprintf(stderr,
               "bagnold: this binary was built for CPU features this CPU lacks (%s); build bagnold on this "
               "machine (cmake --preset release), or for any x86-64-v3 CPU (cmake --preset portable)\n",
               missing);
  std::_Exit(1);
}

}  // namespace

bool cpu_has(const char* feature) {
#if defined(__x86_64__) || defined(__i386__)  // elsewhere target_features.cpp names none
  __builtin_cpu_init();  // needed where this runs before the other constructors
  // __builtin_cpu_supports takes a literal only: one line per name of target_features.cpp.
#define BAGNOLD_FEATURE(name) \
  if (std::strcmp(feature, name) == 0) return __builtin_cpu_supports(name) != 0;
  BAGNOLD_FEATURE("sse3")
  BAGNOLD_FEATURE("ssse3")
  BAGNOLD_FEATURE("sse4.1")
  BAGNOLD_FEATURE("sse4.2")
  BAGNOLD_FEATURE("popcnt")
  BAGNOLD_FEATURE("avx")
  BAGNOLD_FEATURE("avx2")
  BAGNOLD_FEATURE("fma")
  BAGNOLD_FEATURE("fma4")
  BAGNOLD_FEATURE("bmi")
  BAGNOLD_FEATURE("bmi2")
  BAGNOLD_FEATURE("avx512f")
  BAGNOLD_FEATURE("avx512vl")
  BAGNOLD_FEATURE("avx512bw")
  BAGNOLD_FEATURE("avx512dq")
  BAGNOLD_FEATURE("avx512cd")
  BAGNOLD_FEATURE("avx512ifma")
  BAGNOLD_FEATURE("avx512vbmi")
  BAGNOLD_FEATURE("avx512vbmi2")
  BAGNOLD_FEATURE("avx512vnni")
  BAGNOLD_FEATURE("avx512bitalg")
  BAGNOLD_FEATURE("avx512vpopcntdq")
  BAGNOLD_FEATURE("avx512bf16")
  BAGNOLD_FEATURE("avx512vp2intersect")
#if !defined(__clang__)
  BAGNOLD_FEATURE("f16c")
  BAGNOLD_FEATURE("lzcnt")
  BAGNOLD_FEATURE("movbe")
  BAGNOLD_FEATURE("avxvnni")
#endif
#undef BAGNOLD_FEATURE
#endif
  (void)feature;
  return false;
}

int missing_features(const char* const* wanted, bool (*has)(const char*), char* out, std::size_t size) {
  std::size_t used = 0;
  const auto append = [&](const char* text) {
    for (; *text != '\0' && used + 1 < size; ++text) out[used++] = *text;
  };
  int count = 0;
  for (; *wanted != nullptr; ++wanted) {
    if (has(*wanted)) continue;
    if (count++ > 0) append(" ");
    append(*wanted);
  }
  if (size > 0) out[used] = '\0';
  return count;
}

}  // namespace bagnold::app

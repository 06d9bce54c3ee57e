// SPDX-License-Identifier: MIT
// Which kernel of the pair loop runs (pair_loop.hpp). Built with the build's flags: it runs before
// any kernel is chosen, on any CPU that passed the start-up check.
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "bagnold/dem/pair_loop.hpp"

namespace bagnold::dem {

namespace {

// BAGNOLD_BUILD_TARGET: the -march of the build's flags (src/dem/CMakeLists.txt).
constexpr Kernel kKernels[] = {
    {BAGNOLD_BUILD_TARGET, &base::loops},
#ifdef BAGNOLD_KERNEL_V4
    {"x86-64-v4", &x86_64_v4::loops},
#endif
};

constexpr const char* kV4 = "AVX-512 F, BW, CD, DQ and VL";

std::string names() {
  std::string out;
  for (const Kernel& k : kKernels) out += (out.empty() ? "" : ", ") + std::string(k.name);
  return out;
}

}  // namespace

std::span<const Kernel> kernels() { return kKernels; }

bool cpu_has_x86_64_v4() {
#if defined(__x86_64__)
  __builtin_cpu_init();
  // __builtin_cpu_supports takes a literal only; it also asks the OS whether it saves the AVX-512
  // registers.
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

KernelChoice choose_kernel(const char* requested, bool cpu_has_v4) {
  const std::span<const Kernel> all = kernels();
  if (requested == nullptr || *requested == '\0') {
    if (all.size() == 1) return {&all[0], "the build's only kernel"};
    if (cpu_has_v4) return {&all[1], std::string("the CPU has ") + kV4};
    return {&all[0], std::string("the CPU lacks some of ") + kV4};
  }
  const std::string given = std::string("BAGNOLD_KERNEL=") + requested;
  for (const Kernel& k : all) {
    if (std::string_view(requested) != k.name) continue;
    if (&k != &all[0] && !cpu_has_v4) throw std::invalid_argument(given + ": this CPU lacks x86-64-v4 (" + kV4 + ")");
    return {&k, given};
  }
  throw std::invalid_argument(given + ": not a kernel of this build (" + names() + ")");
}

const KernelChoice& kernel() {
  // An environment variable, not a scene key: which instructions run is not part of the physics.
  static const KernelChoice choice = choose_kernel(std::getenv("BAGNOLD_KERNEL"), cpu_has_x86_64_v4());
  return choice;
}

}  // namespace bagnold::dem

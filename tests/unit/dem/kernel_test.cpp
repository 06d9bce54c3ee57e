// SPDX-License-Identifier: MIT
// The choice of the pair loop's kernel (dem/pair_loop.hpp). That the kernels give the same
// trajectory is tests/regression/test_kernels.py; that only the x86-64-v4 kernel holds AVX-512
// code, tests/unit/dem/kernel_isa.py.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "bagnold/dem/pair_loop.hpp"

namespace bagnold::dem {
namespace {

bool has_v4_kernel() { return kernels().size() > 1; }

TEST(KernelChoice, FastestTheCpuRunsUnlessOneIsNamed) {
  const std::string base = kernels()[0].name;
  EXPECT_EQ(choose_kernel(nullptr, false).kernel->name, base);
  EXPECT_EQ(choose_kernel("", false).kernel->name, base);
  EXPECT_EQ(choose_kernel(nullptr, true).kernel->name, has_v4_kernel() ? "x86-64-v4" : base);
  EXPECT_EQ(choose_kernel(base.c_str(), true).kernel->name, base);
  EXPECT_EQ(choose_kernel(base.c_str(), true).reason, "BAGNOLD_KERNEL=" + base);
}

TEST(KernelChoice, V4OnlyWhereTheCpuHasIt) {
  if (!has_v4_kernel()) GTEST_SKIP() << "a build without BAGNOLD_KERNEL_V4";
  EXPECT_EQ(choose_kernel("x86-64-v4", true).kernel->name, std::string("x86-64-v4"));
  try {
    choose_kernel("x86-64-v4", false);
    FAIL() << "chose x86-64-v4 for a CPU without it";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("this CPU lacks x86-64-v4"), std::string::npos) << e.what();
  }
}

TEST(KernelChoice, AnUnknownNameListsTheKernels) {
  try {
    choose_kernel("avx512", true);
    FAIL() << "accepted an unknown kernel";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("BAGNOLD_KERNEL=avx512: not a kernel of this build"), std::string::npos) << what;
    EXPECT_NE(what.find(kernels()[0].name), std::string::npos) << what;
  }
}

// This process: ctest sets no BAGNOLD_KERNEL, so the CPU decides (on an AVX-512 machine, x86-64-v4).
TEST(KernelChoice, ThisProcessRunsTheFastestKernel) {
  if (std::getenv("BAGNOLD_KERNEL")) GTEST_SKIP() << "BAGNOLD_KERNEL is set";
  const bool v4 = has_v4_kernel() && cpu_has_x86_64_v4();
  EXPECT_EQ(kernel().kernel->name, std::string(v4 ? "x86-64-v4" : kernels()[0].name));
}

}  // namespace
}  // namespace bagnold::dem

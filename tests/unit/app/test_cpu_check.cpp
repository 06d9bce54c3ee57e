// SPDX-License-Identifier: MIT
// The CPU check (src/app/cpu_check.hpp): the features it asks for are those the compiler targets,
// its answers agree with the kernel's, and a program built for a feature this CPU lacks names it in
// one line and exits 1 before any of its own code runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "cpu_check.hpp"

namespace bagnold::app {
namespace {

bool targets(const char* feature) {
  for (const char* const* f = target_features; *f != nullptr; ++f) {
    if (std::strcmp(*f, feature) == 0) return true;
  }
  return false;
}

TEST(CpuCheck, AsksForTheFeaturesTheCompilerTargets) {
  // This file is compiled with the flags of target_features.cpp.
#ifdef __AVX2__
  EXPECT_TRUE(targets("avx2"));
#else
  EXPECT_FALSE(targets("avx2"));
#endif
#ifdef __FMA__
  EXPECT_TRUE(targets("fma"));
#else
  EXPECT_FALSE(targets("fma"));
#endif
#ifdef __AVX512F__
  EXPECT_TRUE(targets("avx512f"));
#else
  EXPECT_FALSE(targets("avx512f"));
#endif
#ifdef __SSE4_2__
  EXPECT_TRUE(targets("sse4.2"));
#else
  EXPECT_FALSE(targets("sse4.2"));
#endif
  EXPECT_FALSE(targets("fma4") && targets("avx512f"));
  for (const char* const* f = target_features; *f != nullptr; ++f) {
    EXPECT_TRUE(cpu_has(*f)) << *f << ": targeted, yet this CPU lacks it or the check does not know it";
  }
}

TEST(CpuCheck, ListsTheMissingFeaturesInOrderAndCutsToTheBuffer) {
  const char* const wanted[] = {"a", "bb", "c", "dd", nullptr};
  const auto has = [](const char* f) { return std::strlen(f) == 2; };
  char out[16];
  EXPECT_EQ(missing_features(wanted, has, out, sizeof out), 2);
  EXPECT_STREQ(out, "a c");
  EXPECT_EQ(missing_features(wanted, has, out, 3), 2);
  EXPECT_STREQ(out, "a ");
  const char* const none[] = {nullptr};
  EXPECT_EQ(missing_features(none, has, out, sizeof out), 0);
  EXPECT_STREQ(out, "");
}

// The flags the kernel reads from cpuid (/proc/cpuinfo), an account independent of the compiler's.
std::set<std::string> kernel_flags() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (!line.starts_with("flags")) continue;
    std::istringstream words(line.substr(line.find(':') + 1));
    std::set<std::string> flags;
    for (std::string w; words >> w;) flags.insert(w);
    return flags;
  }
  return {};
}

TEST(CpuCheck, AgreesWithTheKernel) {
  const auto flags = kernel_flags();
  if (flags.empty()) GTEST_SKIP() << "no /proc/cpuinfo flags";
  for (const char* feature : {"avx", "avx2", "fma", "fma4", "bmi2", "avx512f", "avx512vl"}) {
    EXPECT_EQ(cpu_has(feature), flags.contains(feature)) << feature;
  }
  EXPECT_EQ(cpu_has("sse3"), flags.contains("pni"));  // the kernel's name for SSE3
  EXPECT_FALSE(cpu_has("no-such-feature"));
}

struct Outcome {
  int code = -1;
  std::string out, err;
};

Outcome run(const std::string& program) {
  // Named per process: ctest runs each test case as its own process, two at a time.
  const auto dir = std::filesystem::temp_directory_path();
  const std::string stem = "cpu_probe_" + std::to_string(::getpid());
  const std::string out = (dir / (stem + ".out")).string(), err = (dir / (stem + ".err")).string();
  const int status = std::system((program + " >" + out + " 2>" + err).c_str());
  const auto read = [](const std::string& path) {
    std::ifstream f(path);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  Outcome o{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(out), read(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return o;
}

TEST(CpuCheck, AProgramBuiltForWhatThisCpuHasRuns) {
  const Outcome o = run(BAGNOLD_PROBE_PRESENT);
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.out, "static initialiser ran\nmain ran\n");
  EXPECT_EQ(o.err, "");
}

TEST(CpuCheck, AProgramBuiltForWhatThisCpuLacksSaysSoInOneLineBeforeAnyOfItsCodeRuns) {
  const auto flags = kernel_flags();
  if (flags.empty()) GTEST_SKIP() << "no /proc/cpuinfo flags";
  std::string missing;
  for (const char* feature : {"avx512f", "fma4"}) {
    if (flags.contains(feature)) continue;
    if (!missing.empty()) missing += ' ';
    missing += feature;
  }
  ASSERT_FALSE(missing.empty()) << "a CPU with both FMA4 and AVX-512F";
  const Outcome o = run(BAGNOLD_PROBE_UNLIKELY);
  EXPECT_EQ(o.code, 1);
  EXPECT_EQ(o.out, "");  // neither its static initialiser nor main
  EXPECT_TRUE(o.err.starts_with("bagnold: this binary was built for CPU features this CPU lacks (" + missing + ")"))
      << o.err;
  EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << o.err;
}

}  // namespace
}  // namespace bagnold::app

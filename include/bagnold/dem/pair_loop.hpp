// SPDX-License-Identifier: MIT
// The pair loop (pair_forces.hpp) compiled for each instruction set this build dispatches on, and
// the choice among them, made once per process.
//
// Glossary
//   kernel  one compilation of src/dem/pair_loop.cpp: the base kernel, with the build's own flags
//           and named after the target it was configured for (x86-64-v3 for the portable preset,
//           native for release), and, in a build with BAGNOLD_KERNEL_V4, "x86-64-v4": AVX-512 F,
//           BW, CD, DQ and VL, which every AVX-512 CPU has, and nothing model-specific.
//   table   one kernel's pair loops, one per law of contact/registry.hpp.
//
// Only the pair loop is dispatched: it is where 8-wide vectors and masks pay, while the list build
// and the integration run as fast built for AVX2 (docs/performance.md). The base kernel runs on
// every CPU the binary starts on (app/cpu_check.hpp); x86-64-v4 only where the CPU has it. Both
// evaluate the same expressions in the same order for each contact, but GCC fuses a * b + c into
// an FMA where it sees one, and it sees different ones in loops vectorised 4 and 8 wide: the
// kernels agree to round-off, which the chute's chaos then grows (tests/regression/test_kernels.py).
// Without fusing they agree bit for bit, at the price of changing the trajectory of every build.
#pragma once

#include <span>
#include <string>
#include <tuple>

#include "bagnold/contact/registry.hpp"
#include "bagnold/core/particles.hpp"
#include "bagnold/dem/contact_counters.hpp"
#include "bagnold/dem/contact_sink.hpp"
#include "bagnold/neighbor/verlet_list.hpp"

namespace bagnold::dem {

// One step's contact forces for one law; sink null on steps without an observer.
template <class Law>
using PairLoop = void (*)(const Law& law, Particles& p, neighbor::VerletList& list, double dt,
                          ContactCounters& counters, ContactSink* sink);

template <class Laws>
struct PairLoopsOf;
template <class... L>
struct PairLoopsOf<std::tuple<L...>> {
  using type = std::tuple<PairLoop<L>...>;
};
using PairLoops = PairLoopsOf<contact::Laws>::type;

// The tables of src/dem/pair_loop.cpp, one per kernel compiled.
namespace base {
extern const PairLoops loops;
}
namespace x86_64_v4 {
extern const PairLoops loops;
}

struct Kernel {
  const char* name;
  const PairLoops* loops;
};

// The kernels of this build, the base kernel first.
std::span<const Kernel> kernels();

struct KernelChoice {
  const Kernel* kernel;
  std::string reason;  // for the run log
};

// The kernel for `requested` (the value of BAGNOLD_KERNEL: a kernel's name; null or empty: the
// fastest the CPU can run) on a CPU that has x86-64-v4 or not. Throws std::invalid_argument,
// naming the kernels there are, for a name not among them or a kernel the CPU cannot run.
KernelChoice choose_kernel(const char* requested, bool cpu_has_v4);

// Whether this CPU, and its operating system, offer every extension of x86-64-v4.
bool cpu_has_x86_64_v4();

// This process's choice (BAGNOLD_KERNEL, this CPU), made at the first call.
const KernelChoice& kernel();

// The chosen kernel's pair loop for Law.
template <class Law>
PairLoop<Law> pair_loop() {
  return std::get<PairLoop<Law>>(*kernel().kernel->loops);
}

}  // namespace bagnold::dem

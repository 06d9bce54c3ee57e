// SPDX-License-Identifier: MIT
// One kernel's table (pair_loop.hpp), compiled into the namespace BAGNOLD_KERNEL_NS: once with the
// build's flags (base) and, in a build with BAGNOLD_KERNEL_V4, once more with -march=x86-64-v4
// (x86_64_v4; src/dem/CMakeLists.txt).
//
// Nothing here may be shared with code built for other instruction sets: the loops are internal
// to this file and the templates of pair_forces.hpp live in the kernel's namespace. The inline
// functions of shared headers that they call (the laws, Vec3, the chunk) are inlined, and GCC
// then emits no copy of one for the linker to pick for everyone; tests/unit/dem/kernel_isa.py
// checks the binary. (`flatten`, which would force it, made the pair loop 8 % slower.)
#include "bagnold/dem/pair_loop.hpp"

#include "bagnold/dem/pair_forces.hpp"

namespace bagnold::dem::BAGNOLD_KERNEL_NS {

namespace {

template <class Law>
void loop(const Law& law, Particles& p, neighbor::VerletList& list, double dt,
                           ContactCounters& counters, ContactSink* sink) {
  if (sink) pair_forces(law, p, list, dt, counters, sink);
  else pair_forces(law, p, list, dt, counters, nullptr);
}

template <class... L>
constexpr PairLoops table(std::tuple<L...>*) {
  return {&loop<L>...};
}

}  // namespace

// Constant data: nothing of this file runs before the kernel is chosen.
constinit const PairLoops loops = table(static_cast<contact::Laws*>(nullptr));

}  // namespace bagnold::dem::BAGNOLD_KERNEL_NS

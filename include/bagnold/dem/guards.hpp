// SPDX-License-Identifier: MIT
// Numerical guards: a blow-up is detected, named (particle, step, parameter to change) and thrown
// as NumericalFailure (exit code 3) instead of running on with garbage.
#pragma once

#include <stdexcept>
#include <string>

#include "bagnold/config/scene.hpp"
#include "bagnold/dem/contact_counters.hpp"
#include "bagnold/dem/state.hpp"

namespace bagnold::dem {

class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A contact overlapping by more than this fraction of d is a blow-up, not a soft contact.
inline constexpr double kOverlapLimit = 0.05;

// Throws if the largest overlap since the counters were reset exceeds kOverlapLimit.
void check_overlap(const config::Scene& scene, const State& s, const ContactCounters& c);

// Throws if any owned particle has a non-finite position, velocity or spin.
void check_finite(const config::Scene& scene, const State& s);

}  // namespace bagnold::dem

// SPDX-License-Identifier: MIT
// Is the production steady? The test reads the whole-flow series of one point per sample: kinetic
// energy per flowing particle E(t) and mass flux Q(t).
//   drift(X) = slope of the least-squares line through X(t) x production time / mean of X;
//   its error: the standard error of the slope of the line through the block means (needs >= 3
//   blocks), in the same units.
//   "arrested"      E of the last block < 1e-4 m g d (the pour counts 1e-5 as at rest);
//   "accelerating"  drift(E) > 0.1 and drift(E) > 2 err;
//   "steady"        |drift(E)| <= 0.1 and |drift(Q)| <= 0.1;
//   "unknown"       anything else (decelerating, too noisy, fewer than 3 blocks or 8 samples).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "bagnold/diagnostics/chute_statistics.hpp"

namespace bagnold::diagnostics {

inline constexpr double kArrestedEnergy = 1e-4;
inline constexpr double kDriftTolerance = 0.1;

struct FlowStateTest {
  std::string verdict = "unknown";
  double energy_last_block = 0.0;
  double energy_drift = 0.0, energy_drift_err = 0.0;
  double flux_drift = 0.0, flux_drift_err = 0.0;
};

FlowStateTest flow_state_test(const Reduced& r);

inline std::string flow_state(const Reduced& r) { return flow_state_test(r).verdict; }

// The numbers behind the verdict, for summary.json.
nlohmann::json flow_state_json(const FlowStateTest& test);

}  // namespace bagnold::diagnostics

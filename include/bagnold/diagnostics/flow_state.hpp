// SPDX-License-Identifier: MIT
// Is the production steady? The test reads the whole-flow series of one point per sample: kinetic
// energy per flowing particle E(t) and mass flux Q(t).
//   drift(X) = slope of the least-squares line through X(t) x production time / mean of X: the
//              relative change over the production;
//   err      = its standard error, from the line through the means of M equal batches of the
//              series (M = 16, fewer where a batch would span under 5 correlation times tau of
//              the residuals, Sokal's windowed estimate; M - 2 degrees of freedom), or from
//              M/2 batches where that is larger (tau is itself noisy). Correlation
//              from sample to sample makes the plain least-squares error far too small. Where
//              fewer than 6 such batches fit, err = 2 x the residuals' standard deviation over
//              the mean: a bound whatever their correlation, which still tells a strong trend.
//   a drift is significant when |drift| > 3 err. Measured on correlated noise (flow_state_test):
//   steady noise is called drifting in under 5 % of series 100 correlation times long, 8 % at 15.
// Verdicts:
//   "arrested"      E of the last quarter < 1e-4 m g d (the pour counts 1e-5 as at rest);
//   "accelerating"  a significant rise of E (or, E not significant, of Q);
//   "decelerating"  a significant fall of E (or, E not significant, of Q);
//   "steady"        neither drift significant, and each bounded within the tolerance:
//                   |drift| + 2 err <= 0.1;
//   "unknown"       anything else: too noisy or too short to tell (also fewer than 16 samples,
//                   or a correlation time that cannot be estimated).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bagnold/diagnostics/chute_statistics.hpp"

namespace bagnold::diagnostics {

inline constexpr double kArrestedEnergy = 1e-4;
inline constexpr double kDriftTolerance = 0.1;
inline constexpr double kDriftSignificance = 3.0;

struct Drift {
  double slope = 0.0;  // relative change over the production
  double err = 0.0;    // one standard error, correlation included
  double tau = 0.0;    // integrated autocorrelation time of the residuals [samples]
  bool significant() const { return std::abs(slope) > kDriftSignificance * err; }
};

// The drift of a series x(t), as defined above; err is NaN when it cannot be estimated.
Drift drift(const std::vector<double>& t, const std::vector<double>& x);

struct FlowStateTest {
  std::string verdict = "unknown";
  double energy_last_quarter = 0.0;
  Drift energy, flux;
};

FlowStateTest flow_state_test(const Reduced& r);

inline std::string flow_state(const Reduced& r) { return flow_state_test(r).verdict; }

// summary.json "drifts": {kinetic_energy, mass_flux} each {"slope", "err", "tau_samples"}, and
// what the verdict compared them with.
nlohmann::json drifts_json(const FlowStateTest& test);

}  // namespace bagnold::diagnostics

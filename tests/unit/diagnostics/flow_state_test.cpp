// SPDX-License-Identifier: MIT
// The flow-state verdict on synthetic series of correlated noise (AR(1), correlation time tau
// samples) about a prescribed trend. A verdict is a claim, so each must fire where it should and
// not where it should not: stationary noise is steady in nearly every realisation even though
// its plain least-squares slope error is sqrt(2 tau) times too small (which would call about
// half of them drifting); a drift of 5 % over the
// production (below the tolerance, but 6 standard errors) is accelerating or decelerating; a
// 50 % rise is accelerating; 1e-6 m g d per particle is arrested; a series too short for
// independent batches still sees a strong trend.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bagnold/diagnostics/flow_state.hpp"

namespace bagnold::diagnostics {
namespace {

constexpr std::size_t kCount = 4000;

// E = energy0 (1 + rise t/T + noise), Q = 2 (1 + rise/2 t/T + noise), noise AR(1) of unit-free
// standard deviation `noise` and correlation time tau samples.
Reduced series(double energy0, double rise, double noise, double tau, std::uint64_t seed, std::size_t count = kCount) {
  Reduced r;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double a = std::exp(-1.0 / tau), kick = noise * std::sqrt(1.0 - a * a);
  double ne = noise * gauss(rng), nq = noise * gauss(rng);
  for (std::size_t k = 0; k < count; ++k) {
    const double t = 0.01 * static_cast<double>(k), s = static_cast<double>(k) / static_cast<double>(count);
    ne = a * ne + kick * gauss(rng);
    nq = a * nq + kick * gauss(rng);
    r.series.push_back({t, energy0 * (1.0 + rise * s + ne), 2.0 * (1.0 + 0.5 * rise * s + nq)});
    if ((k + 1) % (count / 4) == 0) r.block_ends.push_back(k + 1);
  }
  return r;
}

TEST(FlowState, StationaryCorrelatedNoiseIsSteady) {
  int steady = 0, not_significant = 0, tau_back = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const FlowStateTest t = flow_state_test(series(0.5, 0.0, 0.02, 40.0, seed));
    steady += t.verdict == "steady";
    not_significant += !t.energy.significant();
    // The correlation time comes back, within the estimate's noise for 100 correlation times
    // (tau = (1 + a)/(2 (1 - a)) = 40 samples for AR(1)).
    tau_back += t.energy.tau > 20.0 && t.energy.tau < 80.0;
  }
  EXPECT_GE(steady, 90);
  EXPECT_GE(not_significant, 95);
  EXPECT_GE(tau_back, 90);
}

TEST(FlowState, PlainLeastSquaresErrorWouldCallCorrelatedNoiseDrifting) {
  // The same series judged with the independent-sample error, about sqrt(2 tau) = 9 times
  // smaller: about half of them "drift".
  int significant = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const FlowStateTest t = flow_state_test(series(0.5, 0.0, 0.02, 40.0, seed));
    significant += std::abs(t.energy.slope) > 3.0 * t.energy.err / std::sqrt(2.0 * 40.0);
  }
  EXPECT_GT(significant, 30);
}

TEST(FlowState, SmallSignificantDriftIsNotSteady) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const FlowStateTest up = flow_state_test(series(0.5, 0.05, 0.005, 10.0, seed));
    EXPECT_EQ(up.verdict, "accelerating") << seed;
    EXPECT_NEAR(up.energy.slope, 0.05 / 1.025, 3.0 * up.energy.err) << seed;  // slope x duration / mean
    EXPECT_EQ(flow_state_test(series(0.5, -0.05, 0.005, 10.0, seed)).verdict, "decelerating") << seed;
  }
}

TEST(FlowState, StrongRiseAndArrest) {
  EXPECT_EQ(flow_state(series(0.5, 0.5, 0.05, 5.0, 3)), "accelerating");
  EXPECT_EQ(flow_state(series(1e-6, 0.0, 0.05, 5.0, 3)), "arrested");
}

TEST(FlowState, TooShortOrTooNoisyToTellIsUnknown) {
  EXPECT_EQ(flow_state(series(0.5, 0.0, 0.02, 5.0, 3, 10)), "unknown");  // 10 samples
  // Steady noise, but too large to bound the drift within the tolerance.
  int unknown = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) unknown += flow_state(series(0.5, 0.0, 0.2, 40.0, seed)) == "unknown";
  EXPECT_GE(unknown, 19);
}

// 600 samples of noise with tau = 40 hold 3 batches of 5 tau, not 6: the error falls back to the
// bound 2 x the residuals' spread, which still calls a rise of 30 % accelerating (the e_n = 0.9
// frictionless chute of tests/cli). Where the noisy estimate of tau comes out low, batches are
// used that are too short: steady noise of only 15 correlation times is called drifting in 8 %
// of realisations (against under 5 % at 100 correlation times, above).
TEST(FlowState, ShortSeriesStillSeeAStrongTrend) {
  int drifting = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    EXPECT_EQ(flow_state(series(0.5, 0.3, 0.02, 40.0, seed, 600)), "accelerating") << seed;
    const std::string steady = flow_state(series(0.5, 0.0, 0.02, 40.0, seed, 600));
    drifting += steady != "steady" && steady != "unknown";
  }
  EXPECT_LE(drifting, 12);  // measured 8 of 100: tau of a 15-tau series is noisy, batches too short
}

}  // namespace
}  // namespace bagnold::diagnostics

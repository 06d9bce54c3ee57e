// SPDX-License-Identifier: MIT
// The flow-state verdict on synthetic series: constant + noise is steady, a 50 % rise of the
// kinetic energy over the production is accelerating, 1e-6 m g d per particle is arrested, a
// series without blocks is unknown.
#include <gtest/gtest.h>

#include <random>

#include "bagnold/diagnostics/flow_state.hpp"

namespace bagnold::diagnostics {
namespace {

Reduced series(double energy0, double rise, double noise) {
  Reduced r;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, noise);
  const std::size_t count = 400;
  for (std::size_t k = 0; k < count; ++k) {
    const double t = static_cast<double>(k), growth = 1.0 + rise * t / count;
    r.series.push_back({t, energy0 * growth * (1.0 + n(rng)), 2.0 * std::sqrt(growth) * (1.0 + n(rng))});
    if ((k + 1) % (count / 4) == 0) r.block_ends.push_back(k + 1);
  }
  return r;
}

TEST(FlowState, Verdicts) {
  EXPECT_EQ(flow_state(series(0.5, 0.0, 0.05)), "steady");
  EXPECT_EQ(flow_state(series(0.5, 0.5, 0.05)), "accelerating");
  EXPECT_EQ(flow_state(series(1e-6, 0.0, 0.05)), "arrested");
  EXPECT_EQ(flow_state(series(0.5, -0.5, 0.05)), "unknown");
  Reduced no_blocks = series(0.5, 0.0, 0.05);
  no_blocks.block_ends.clear();
  EXPECT_EQ(flow_state(no_blocks), "unknown");
  const FlowStateTest t = flow_state_test(series(0.5, 0.5, 0.05));
  EXPECT_NEAR(t.energy_drift, 0.5 / 1.25 * 399.0 / 400.0, 0.02);  // slope x duration / mean
}

}  // namespace
}  // namespace bagnold::diagnostics

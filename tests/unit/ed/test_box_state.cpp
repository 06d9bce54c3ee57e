// SPDX-License-Identifier: MIT
// The shear-box verdict (box_state.hpp) on synthetic sub-block series where the answer is known,
// and the clock watch on a synthetic clock; engine cases are in test_shear_box.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bagnold/ed/box_state.hpp"

using namespace bagnold::ed;

namespace {

// Palindromic noise: zero least-squares slope exactly, residuals of root mean square amplitude.
std::vector<double> palindrome(double mean, double amplitude) {
  std::vector<double> v(kSubBlocks);
  for (int k = 0; k < kSubBlocks / 2; ++k) {
    const double noise = amplitude * ((k % 2 == 0) ? 1.0 : -1.0);
    v[static_cast<std::size_t>(k)] = v[static_cast<std::size_t>(kSubBlocks - 1 - k)] = mean + noise;
  }
  return v;
}

std::vector<SeriesPoint> series(const std::vector<double>& t, const std::vector<double>& p,
                                const std::vector<double>& rate) {
  std::vector<SeriesPoint> s;
  for (std::size_t k = 0; k < t.size(); ++k) s.push_back({t[k], p[k], rate[k], 1.0 / rate[k]});
  return s;
}

std::vector<double> line(double mean, double change) {  // mean + change (x − 1/2), x the fraction done
  std::vector<double> v;
  for (int k = 0; k < kSubBlocks; ++k) v.push_back(mean + change * ((k + 0.5) / kSubBlocks - 0.5));
  return v;
}

}  // namespace

TEST(RelativeDrift, AStraightLineHasItsSlopeOverTheMeanAndNoError) {
  const Drift d = relative_drift(line(2.0, 0.3));
  EXPECT_NEAR(d.slope, 0.15, 1e-12);
  EXPECT_NEAR(d.err, 0.0, 1e-12);
}

// The standard error of a least-squares slope: σ / (Σ (x − x̄)²)^(1/2), with σ² the residual
// variance over K − 2; for the palindrome σ² = K a²/(K − 2) and Σ (x − x̄)² = (K² − 1)/(12 K).
TEST(RelativeDrift, ErrorIsTheStandardErrorOfTheSlope) {
  const double a = 0.02, k = kSubBlocks;
  const Drift d = relative_drift(palindrome(1.0, a));
  EXPECT_NEAR(d.slope, 0.0, 1e-12);
  EXPECT_NEAR(d.err, std::sqrt(k * a * a / (k - 2.0) / ((k * k - 1.0) / (12.0 * k))), 1e-12);
}

TEST(BoxVerdict, QuietFlatSeriesAreSteady) {
  const auto flat = palindrome(1.0, 0.005);  // err 0.005: a 10% drift would stand out at 20σ
  const BoxVerdict v = box_verdict(series(flat, palindrome(3.0, 0.01), palindrome(50.0, 0.2)));
  EXPECT_EQ(v.flow_state, "steady");
}

// A 2% change over the production under 0.2% noise: small, but 11σ.
TEST(BoxVerdict, ASignificantDriftOfAnyOneQuantityIsDrifting) {
  const auto flat = palindrome(1.0, 0.002);
  std::vector<double> drifting = line(1.0, 0.02);
  for (std::size_t k = 0; k < drifting.size(); ++k) drifting[k] += flat[k] - 1.0;
  EXPECT_EQ(box_verdict(series(drifting, flat, flat)).flow_state, "drifting");
  EXPECT_EQ(box_verdict(series(flat, drifting, flat)).flow_state, "drifting");
  const BoxVerdict rate = box_verdict(series(flat, flat, drifting));
  EXPECT_EQ(rate.flow_state, "drifting");
  EXPECT_NEAR(rate.collision_rate.slope, 0.02, 1e-12);
  EXPECT_GT(std::abs(rate.time_per_collision.slope), 3.0 * rate.time_per_collision.err);
}

// 4% noise (err 0.037): no drift, but one of 10% could hide in it.
TEST(BoxVerdict, NoisySeriesAreUnknown) {
  const auto flat = palindrome(1.0, 0.002);
  const BoxVerdict v = box_verdict(series(flat, palindrome(1.0, 0.04), flat));
  EXPECT_GT(3.0 * v.pressure.err, kDriftTolerance);
  EXPECT_EQ(v.flow_state, "unknown");
}

// The clock slows a hundredfold in the last sub-block: no line fits, so the drift is not
// significant by its error, but it is far too large to call steady.
TEST(BoxVerdict, AClockThatSlowsAtTheEndIsNeverSteady) {
  const auto flat = palindrome(1.0, 0.002);
  std::vector<double> rate = palindrome(100.0, 0.2);
  rate.back() *= 100.0;
  const BoxVerdict v = box_verdict(series(flat, flat, rate));
  EXPECT_LT(std::abs(v.collision_rate.slope), 3.0 * v.collision_rate.err);
  EXPECT_GT(v.collision_rate.slope, kDriftTolerance);
  EXPECT_EQ(v.flow_state, "drifting");
}

TEST(BoxVerdict, ANonFiniteValueIsDrifting) {
  const auto flat = palindrome(1.0, 0.002);
  std::vector<double> rate = flat;
  rate.back() = std::numeric_limits<double>::infinity();  // a sub-block without duration
  EXPECT_EQ(box_verdict(series(flat, flat, rate)).flow_state, "drifting");
}

// A clock at 1e-6 per collision, then from collision 55000 at 1e-10: the window that closes at
// 60000 is the first one below 1e-3 of the reference (the first window).
TEST(ClockWatch, AStalledWindowIsFoundAndARunningOneIsNot) {
  ClockWatch watch(0, 0.0, 10000, 1e-3);
  double t = 0.0;
  std::uint64_t c = 0;
  bool stalled = false;
  while (!stalled && c < 200000) {
    const std::uint64_t next = watch.next_check();
    for (; c < next; ++c) t += c < 55000 ? 1e-6 : 1e-10;
    stalled = watch.stalled(c, t);
  }
  EXPECT_TRUE(stalled);
  EXPECT_EQ(c, 70000u);  // 60000 closes a window half stalled (τ = 5e-7), 70000 the first one all stalled
  EXPECT_NEAR(watch.reference(), 1e-6, 1e-15);
  EXPECT_NEAR(watch.last(), 1e-10, 1e-16);

  // Slowing tenfold (a dense steady state reached from the hot start) is no stall.
  ClockWatch slowing(0, 0.0, 10000, 1e-3);
  t = 0.0;
  for (c = 0; c < 200000;) {
    const std::uint64_t next = slowing.next_check();
    for (; c < next; ++c) t += c < 50000 ? 1e-6 : 1e-7;
    ASSERT_FALSE(slowing.stalled(c, t)) << c;
  }
  slowing.rebase();
  EXPECT_NEAR(slowing.reference(), 1e-7, 1e-16);
}

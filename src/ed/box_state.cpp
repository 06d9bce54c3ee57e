// SPDX-License-Identifier: MIT
#include "bagnold/ed/box_state.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace bagnold::ed {

Drift relative_drift(const std::vector<double>& values) {
  const std::size_t k = values.size();
  if (k < 3) throw std::invalid_argument("relative_drift: needs at least 3 values");
  const double n = static_cast<double>(k);
  double mean = 0.0;
  for (double v : values) mean += v / n;
  // x_k = (k + 1/2)/K has mean 1/2; least squares: b = Σ (x − 1/2)(X − mean) / Σ (x − 1/2)².
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const double x = (static_cast<double>(i) + 0.5) / n - 0.5;
    sxx += x * x;
    sxy += x * (values[i] - mean);
  }
  const double b = sxy / sxx;
  double ss = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const double x = (static_cast<double>(i) + 0.5) / n - 0.5;
    const double residual = values[i] - mean - b * x;
    ss += residual * residual;
  }
  const double b_err = std::sqrt(ss / (n - 2.0) / sxx);
  if (!(std::abs(mean) > 0.0)) return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  return {b / std::abs(mean), b_err / std::abs(mean)};
}

BoxVerdict box_verdict(const std::vector<SeriesPoint>& series) {
  BoxVerdict v;
  std::vector<double> t, p, rate, tau;
  for (const SeriesPoint& s : series) {
    t.push_back(s.temperature);
    p.push_back(s.pressure);
    rate.push_back(s.collision_rate);
    tau.push_back(s.time_per_collision);
  }
  v.temperature = relative_drift(t);
  v.pressure = relative_drift(p);
  v.collision_rate = relative_drift(rate);
  v.time_per_collision = relative_drift(tau);
  bool drifting = false, noisy = false;
  for (const Drift& d : {v.temperature, v.pressure, v.collision_rate, v.time_per_collision}) {
    const double size = std::abs(d.slope);
    if (!std::isfinite(d.slope) || !std::isfinite(d.err) || size > kSignificance * d.err || size > kDriftTolerance)
      drifting = true;
    if (kSignificance * d.err > kDriftTolerance) noisy = true;
  }
  v.flow_state = drifting ? "drifting" : (noisy ? "unknown" : "steady");
  return v;
}

bool ClockWatch::stalled(std::uint64_t collisions, double time) {
  const double tau = (time - start_time_) / static_cast<double>(collisions - start_);
  start_ = collisions;
  start_time_ = time;
  last_ = tau;
  if (reference_ <= 0.0) {
    reference_ = tau;
    return false;
  }
  return tau < fraction_ * reference_;
}

}  // namespace bagnold::ed

// SPDX-License-Identifier: MIT
#include "bagnold/ed/wn_distribution.hpp"

#include <cmath>
#include <numbers>

namespace bagnold::ed {

WnDistribution::WnDistribution(double unit, int bins, double bin_width)
    : unit_(unit), bin_width_(bin_width), counts_(static_cast<std::size_t>(bins), 0) {}

void WnDistribution::add(double w_n) {
  const double x = w_n / (unit_ * bin_width_);
  if (x >= 0.0 && x < static_cast<double>(counts_.size())) ++counts_[static_cast<std::size_t>(x)];
  ++count_;
  sum_w2_ += w_n * w_n;
}

void WnDistribution::merge(const WnDistribution& other) {
  for (std::size_t k = 0; k < counts_.size(); ++k) counts_[k] += other.counts_[k];
  count_ += other.count_;
  sum_w2_ += other.sum_w2_;
}

std::vector<double> WnDistribution::edges(double temperature) const {
  const double scale = unit_ * bin_width_ / std::sqrt(temperature);
  std::vector<double> e(counts_.size() + 1);
  for (std::size_t k = 0; k < e.size(); ++k) e[k] = static_cast<double>(k) * scale;
  return e;
}

std::vector<double> WnDistribution::density(double temperature) const {
  const double width = unit_ * bin_width_ / std::sqrt(temperature);
  std::vector<double> f(counts_.size(), 0.0);
  double area = 0.0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    f[k] = static_cast<double>(counts_[k]) / ((static_cast<double>(k) + 0.5) * width);  // f ∝ h/w
    area += f[k] * width;
  }
  if (area > 0.0)
    for (double& v : f) v /= area;
  return f;
}

WnFit WnDistribution::fit(double temperature) const {
  WnFit out;
  if (count_ == 0 || sum_w2_ <= 0.0) return out;
  const double mean_w2 = sum_w2_ / (static_cast<double>(count_) * temperature);  // ⟨w*²⟩, w* = w/√T
  out.alpha = 1.0 / std::sqrt(mean_w2 / 6.0);                                     // Eq. 8
  out.t_wn = 3.0 / (out.alpha * out.alpha);                                       // Eq. 9
  const std::vector<double> e = edges(temperature);
  const std::vector<double> f = density(temperature);
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double w = 0.5 * (e[k] + e[k + 1]);
    const double exponential = out.alpha * std::exp(-out.alpha * w);
    const double gaussian = std::sqrt(2.0 / (std::numbers::pi * out.t_wn)) * std::exp(-w * w / (2.0 * out.t_wn));
    num += (f[k] - gaussian) * (exponential - gaussian);  // Eq. 7 is linear in C
    den += (exponential - gaussian) * (exponential - gaussian);
  }
  out.c = den > 0.0 ? num / den : 0.0;
  return out;
}

}  // namespace bagnold::ed

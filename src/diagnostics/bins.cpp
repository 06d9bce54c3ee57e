// SPDX-License-Identifier: MIT
#include "bagnold/diagnostics/bins.hpp"

#include <limits>
#include <numbers>
#include <stdexcept>

namespace bagnold::diagnostics {

namespace {
constexpr double kSizingPhi = 0.5;      // the layer height is estimated at this volume fraction
constexpr double kHeadroom = 1.25;      // bins above that estimate, as a factor
constexpr double kSaltation = 10.0;     // and in d
}  // namespace

double base_top(const Particles& p) {
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.n_owned; ++i)
    if (p.frozen[i]) top = std::max(top, p.position[i].y + 0.5 * kDiameter);
  return top;
}

BinSpec chute_bins(const config::Scene& scene, double y_base) {
  if (!std::isfinite(y_base)) throw std::invalid_argument("diagnostics: the chute has no frozen base");
  BinSpec bins;
  bins.y_base = y_base;
  bins.width = scene.diagnostics.bin_width;
  bins.lx = scene.box.base_x;
  bins.lz = scene.box.base_z;
  const double number_density = kSizingPhi * 6.0 / std::numbers::pi;
  const double height = static_cast<double>(scene.particles.count) / (bins.lx * bins.lz * number_density);
  bins.count = static_cast<std::size_t>(std::ceil((kHeadroom * height + kSaltation) / bins.width));
  return bins;
}

}  // namespace bagnold::diagnostics

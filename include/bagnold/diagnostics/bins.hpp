// SPDX-License-Identifier: MIT
// Height bins of the chute. y is measured from the top of the frozen base: y = 0 at the highest
// base-particle centre plus d/2, so no base material lies in any bin. Bin b covers
// [b w, (b + 1) w). A sphere is shared among the bins it cuts in proportion to the volume of
// each slab (exact sphere-slab intersection); a contact's branch vector is shared in proportion
// to the length of it inside each bin. Material below y = 0 or above the last bin is not binned.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "bagnold/config/scene.hpp"
#include "bagnold/core/particles.hpp"

namespace bagnold::diagnostics {

struct BinSpec {
  double y_base = 0.0;  // absolute height of y = 0
  double width = 1.0;   // [d]
  std::size_t count = 0;
  double lx = 20.0, lz = 10.0;  // periodic lengths: bin volume = lx lz width

  double volume() const { return lx * lz * width; }
  double centre(std::size_t b) const { return (static_cast<double>(b) + 0.5) * width; }
  double top() const { return static_cast<double>(count) * width; }
};

// This rank's highest frozen-particle centre + d/2, or -infinity without base particles. Under
// MPI, the app takes the maximum over ranks (every rank must bin from the same origin).
double base_top(const Particles& p);

// Bins for a chute scene above y_base: enough for the flowing layer at phi = 0.5, a quarter more,
// and 10 d of saltating particles above it. Throws std::invalid_argument if y_base is not finite.
BinSpec chute_bins(const config::Scene& scene, double y_base);

// Fraction of a sphere of diameter d that lies below the plane at height h above its centre:
// the integral of pi (a^2 - t^2) dt from -a to h over 4 pi a^3 / 3, a = d/2.
inline double sphere_fraction_below(double h) {
  constexpr double a = 0.5 * kDiameter;
  const double t = std::clamp(h, -a, a);
  return (a * a * t - t * t * t / 3.0 + 2.0 * a * a * a / 3.0) / (4.0 * a * a * a / 3.0);
}

// Calls add(bin, fraction) for each bin that sphere centred at yc cuts.
template <class Add>
void for_each_sphere_bin(const BinSpec& bins, double yc, Add&& add) {
  constexpr double a = 0.5 * kDiameter;
  const double lo = std::max(0.0, yc - a), hi = std::min(bins.top(), yc + a);
  if (lo >= hi) return;
  const auto first = static_cast<std::size_t>(lo / bins.width);
  for (std::size_t b = first; b < bins.count && static_cast<double>(b) * bins.width < hi; ++b) {
    const double y0 = static_cast<double>(b) * bins.width;
    const double fraction = sphere_fraction_below(y0 + bins.width - yc) - sphere_fraction_below(y0 - yc);
    if (fraction > 0.0) add(b, fraction);
  }
}

// Calls add(bin, fraction) for each bin that the segment from height y1 to y2 crosses, fraction
// = the part of its length inside the bin. A horizontal segment lies in one bin.
template <class Add>
void for_each_segment_bin(const BinSpec& bins, double y1, double y2, Add&& add) {
  const double lo = std::min(y1, y2), hi = std::max(y1, y2), length = hi - lo;
  if (length < 1e-12 * kDiameter) {
    if (lo >= 0.0 && lo < bins.top()) add(static_cast<std::size_t>(lo / bins.width), 1.0);
    return;
  }
  const double clo = std::max(lo, 0.0), chi = std::min(hi, bins.top());
  if (clo >= chi) return;
  const auto first = static_cast<std::size_t>(clo / bins.width);
  for (std::size_t b = first; b < bins.count && static_cast<double>(b) * bins.width < chi; ++b) {
    const double y0 = static_cast<double>(b) * bins.width;
    const double inside = std::min(chi, y0 + bins.width) - std::max(clo, y0);
    if (inside > 0.0) add(b, inside / length);
  }
}

// The bin holding height y, or count when y is outside [0, top).
inline std::size_t bin_of(const BinSpec& bins, double y) {
  if (!(y >= 0.0) || y >= bins.top()) return bins.count;
  return std::min(bins.count - 1, static_cast<std::size_t>(y / bins.width));
}

}  // namespace bagnold::diagnostics

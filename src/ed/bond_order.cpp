// SPDX-License-Identifier: MIT
#include "bagnold/ed/bond_order.hpp"

#include <cmath>
#include <numbers>

namespace bagnold::ed {

namespace {

// Y_6m (Eq. 4) with P_6^m(cos θ) e^{imφ} = d^m P_6/dz^m (x + i y)^m for a unit vector (x, y, z), up
// to the Condon–Shortley sign, which |Y_6m| does not see; P_6 = (231 z⁶ − 315 z⁴ + 105 z² − 5)/16.
std::array<double, 7> legendre_derivatives(double z) {
  const double z2 = z * z;
  return {(((231.0 * z2 - 315.0) * z2 + 105.0) * z2 - 5.0) / 16.0,
          ((1386.0 * z2 - 1260.0) * z2 + 210.0) * z / 16.0,
          ((6930.0 * z2 - 3780.0) * z2 + 210.0) / 16.0,
          (27720.0 * z2 - 7560.0) * z / 16.0,
          (83160.0 * z2 - 7560.0) / 16.0,
          166320.0 * z / 16.0,
          166320.0 / 16.0};
}

// sqrt((2l + 1)/(4π) (l − m)!/(l + m)!) for l = 6.
const std::array<double, 7>& normalisation() {
  static const std::array<double, 7> table = [] {
    std::array<double, 7> t{};
    for (int m = 0; m <= 6; ++m) {
      double ratio = 1.0;
      for (int k = 6 - m + 1; k <= 6 + m; ++k) ratio /= k;
      t[m] = std::sqrt(13.0 / (4.0 * std::numbers::pi) * ratio);
    }
    return t;
  }();
  return table;
}

}  // namespace

void BondOrder::add(const Vec3& n) {
  const auto p = legendre_derivatives(n.z);
  const auto& norm = normalisation();
  const std::complex<double> xy(n.x, n.y);
  std::complex<double> power(1.0, 0.0);
  for (int m = 0; m <= 6; ++m) {
    sum_[m] += norm[m] * p[m] * power;
    power *= xy;
  }
  ++bonds_;
}

void BondOrder::merge(const BondOrder& other) {
  for (int m = 0; m <= 6; ++m) sum_[m] += other.sum_[m];
  bonds_ += other.bonds_;
}

double BondOrder::q6() const {
  if (bonds_ == 0) return 0.0;
  const double count = static_cast<double>(bonds_);
  double s = std::norm(sum_[0] / count);
  for (int m = 1; m <= 6; ++m) s += 2.0 * std::norm(sum_[m] / count);  // |Y_6,−m| = |Y_6m|
  return std::sqrt(4.0 * std::numbers::pi / 13.0 * s);
}

}  // namespace bagnold::ed

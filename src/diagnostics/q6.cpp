// SPDX-License-Identifier: MIT
#include "bagnold/diagnostics/q6.hpp"

#include <cmath>
#include <numbers>

namespace bagnold::diagnostics {

namespace {

// d^m P_6(z) / dz^m, P_6(z) = (231 z^6 - 315 z^4 + 105 z^2 - 5) / 16.
double legendre6_derivative(int m, double z) {
  const double z2 = z * z;
  switch (m) {
    case 0: return (((231.0 * z2 - 315.0) * z2 + 105.0) * z2 - 5.0) / 16.0;
    case 1: return (((1386.0 * z2 - 1260.0) * z2 + 210.0) * z) / 16.0;
    case 2: return ((6930.0 * z2 - 3780.0) * z2 + 210.0) / 16.0;
    case 3: return ((27720.0 * z2 - 7560.0) * z) / 16.0;
    case 4: return (83160.0 * z2 - 7560.0) / 16.0;
    case 5: return 166320.0 * z / 16.0;
    default: return 166320.0 / 16.0;
  }
}

// sqrt(13/4pi (6-m)!/(6+m)!), the orthonormal Y_6m's prefactor (Eq. 4).
const std::array<double, 7>& normalisation6() {
  static const std::array<double, 7> n = [] {
    std::array<double, 7> out{};
    for (int m = 0; m <= 6; ++m) {
      double ratio = 1.0;
      for (int k = 6 - m + 1; k <= 6 + m; ++k) ratio /= k;
      out[m] = std::sqrt(13.0 / (4.0 * std::numbers::pi) * ratio);
    }
    return out;
  }();
  return n;
}

}  // namespace

Harmonics6 harmonics6(const Vec3& n) {
  // P_6^m(cos theta) e^{i m phi} = (-1)^m d^m P_6/dz^m (sin theta e^{i phi})^m, and
  // sin theta e^{i phi} = x + i y for a unit vector.
  const auto& norm = normalisation6();
  Harmonics6 out{};
  double re = 1.0, im = 0.0;  // (x + i y)^m
  for (int m = 0; m <= 6; ++m) {
    const double a = norm[m] * legendre6_derivative(m, n.z);
    out[2 * m] = a * re;
    out[2 * m + 1] = a * im;
    const double next_re = re * n.x - im * n.y;
    im = re * n.y + im * n.x;
    re = next_re;
  }
  return out;
}

double q6_from_mean(const Harmonics6& mean) {
  double sum = mean[0] * mean[0] + mean[1] * mean[1];
  for (int m = 1; m <= 6; ++m) sum += 2.0 * (mean[2 * m] * mean[2 * m] + mean[2 * m + 1] * mean[2 * m + 1]);
  return std::sqrt(4.0 * std::numbers::pi / 13.0 * sum);  // Eq. 3
}

}  // namespace bagnold::diagnostics

// SPDX-License-Identifier: MIT
// The derived quantities of Appendix A, in units d = m = g = 1.
#include <cmath>
#include <numbers>

#include "bagnold/config/load.hpp"

namespace bagnold::config {

namespace {

// A6 for the relative coordinate of two unit masses (m_eff = 1/2): t_c = pi [2 k_n / m - gamma_n^2 / 4]^(-1/2).
double contact_time(double k_n, double gamma_n) {
  return std::numbers::pi / std::sqrt(2.0 * k_n - gamma_n * gamma_n / 4.0);
}

}  // namespace

void resolve(Scene& scene) {
  // Hertz (A8): A6 and A7 with k'_n d^1/2 and gamma'_n d^1/2, the same numbers for d = 1. Its e_n is
  // nominal: the Hertzian restitution depends on the impact velocity.
  const auto& contact = scene.contact;
  auto& resolved = scene.resolved;
  if (contact.gamma_n) {
    resolved.gamma_n = *contact.gamma_n;
    resolved.t_c = contact_time(contact.k_n, resolved.gamma_n);
    resolved.e_n = std::exp(-resolved.gamma_n * resolved.t_c / 2.0);  // A7
  } else {
    // A shear_box scene has no soft contact; it resolves the linear contact of its own restitution.
    resolved.e_n = contact.e_n.value_or(scene.shear_box.e_n);
    // A7, gamma_n = -2 ln(e_n) / t_c, with t_c from A6, solved for gamma_n.
    const double log_e = std::log(resolved.e_n);
    resolved.gamma_n =
        2.0 * std::sqrt(2.0 * contact.k_n) * -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
    resolved.t_c = contact_time(contact.k_n, resolved.gamma_n);
  }
  resolved.dt = scene.run.dt_factor * resolved.t_c;
  resolved.k_t = contact.kt_over_kn * contact.k_n;
}

}  // namespace bagnold::config

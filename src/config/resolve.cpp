// SPDX-License-Identifier: MIT
// The derived quantities of a scene's kind: Appendix A for the chute, in units d = m = g = 1; the box
// of Sec. II for the shear box, in units d = m = 1 and time 1/shear rate.
#include <cmath>
#include <numbers>

#include "bagnold/config/load.hpp"

namespace bagnold::config {

namespace {

// A6 for the relative coordinate of two unit masses (m_eff = 1/2): t_c = pi [2 k_n / m - gamma_n^2 / 4]^(-1/2).
double contact_time(double k_n, double gamma_n) {
  return std::numbers::pi / std::sqrt(2.0 * k_n - gamma_n * gamma_n / 4.0);
}

void resolve_chute(Scene& scene) {
  // Hertz (A8): A6 and A7 with k'_n d^1/2 and gamma'_n d^1/2, the same numbers for d = 1. Its e_n is
  // nominal: the Hertzian restitution depends on the impact velocity.
  const auto& contact = scene.contact;
  auto& resolved = scene.resolved;
  if (contact.gamma_n) {
    resolved.gamma_n = *contact.gamma_n;
    resolved.t_c = contact_time(contact.k_n, resolved.gamma_n);
    resolved.e_n = std::exp(-resolved.gamma_n * resolved.t_c / 2.0);  // A7
  } else {
    resolved.e_n = contact.e_n.value();  // validation asks for one of the two
    // A7, gamma_n = -2 ln(e_n) / t_c, with t_c from A6, solved for gamma_n.
    const double log_e = std::log(resolved.e_n);
    resolved.gamma_n =
        2.0 * std::sqrt(2.0 * contact.k_n) * -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
    resolved.t_c = contact_time(contact.k_n, resolved.gamma_n);
  }
  resolved.dt = scene.run.dt_factor * resolved.t_c;
  resolved.k_t = contact.kt_over_kn * contact.k_n;
}

void resolve_shear_box(Scene& scene) {
  const auto& box = scene.shear_box;
  auto& resolved = scene.resolved;
  const auto count = static_cast<double>(box.count);
  resolved.side = std::cbrt(count * std::numbers::pi / (6.0 * box.phi));  // N spheres of volume pi d^3/6 at phi
  resolved.image_speed = box.shear_rate * resolved.side;
  resolved.equilibrate_collisions = std::llround(box.equilibrate_collisions_per_particle * count);
  resolved.collisions = std::llround(box.collisions_per_particle * count);
}

}  // namespace

void resolve(Scene& scene) {
  scene.resolved = {};
  if (scene.kind == SceneKind::shear_box) resolve_shear_box(scene);
  else resolve_chute(scene);
}

}  // namespace bagnold::config

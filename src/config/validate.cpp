// SPDX-License-Identifier: MIT
// Checks that involve several keys. Each message names every key involved and where it was given.
#include <cmath>

#include "schema.hpp"
#include "text.hpp"

namespace bagnold::config::detail {

namespace {

void check_damping(const Scene& scene, const Origins& origins) {
  const auto& contact = scene.contact;
  if (contact.e_n && contact.gamma_n) {
    fail(origins, "contact.gamma_n",
         "give exactly one of contact.e_n and contact.gamma_n, not both (contact.e_n is at " +
             origins.where("contact.e_n") + ")");
  }
  if (scene.kind == SceneKind::chute && !contact.e_n && !contact.gamma_n) {
    fail(origins, "contact.e_n",
         "give exactly one of contact.e_n and contact.gamma_n (the normal damping of a chute contact), got neither");
  }
  if (contact.gamma_n) {
    // A6 needs 2 k_n / m > gamma_n^2 / 4 (m = 1) for a real contact time.
    const double gamma_n = *contact.gamma_n;
    const double limit = 2.0 * std::sqrt(2.0 * contact.k_n);
    if (gamma_n >= limit) {
      fail(origins, "contact.gamma_n",
           "overdamped: expected gamma_n < 2 sqrt(2 k_n) = " + format_number(limit) +
               " with contact.k_n = " + format_number(contact.k_n) + " (" + origins.source_of("contact.k_n") +
               "), got " + format_number(gamma_n) + "; A6 has no real contact time");
    }
  }
}

void check_shear_box(const Scene& scene, const Origins& origins) {
  const auto& box = scene.shear_box;
  if (box.shear_rate == 0.0 && box.e_n != 1.0) {
    fail(origins, "shear_box.shear_rate",
         "0 (equilibrium) needs elastic particles, shear_box.e_n = 1, got shear_box.e_n = " + format_number(box.e_n) +
             " (" + origins.source_of("shear_box.e_n") + "): without shear inelastic particles cool to rest");
  }
}

void check_bulk(const Scene& scene, const Origins& origins) {
  const auto& bulk = scene.diagnostics.bulk;
  if (!(bulk[0] < bulk[1])) {
    fail(origins, "diagnostics.bulk",
         "expected [lower, upper] with lower < upper, got [" + toml_float(bulk[0]) + ", " + toml_float(bulk[1]) + "]");
  }
  // Bulk values are means over the bins whose centre lies in the bulk: a bin wider than the bulk
  // may have none there, and every bulk value would be null.
  const double width = scene.diagnostics.bin_width;
  if (width > bulk[1] - bulk[0]) {
    fail(origins, "diagnostics.bin_width",
         "expected at most the height of diagnostics.bulk (" + format_number(bulk[1] - bulk[0]) + " d, " +
             origins.source_of("diagnostics.bulk") + "), got " + format_number(width) +
             ": no bin would lie inside the bulk");
  }
}

void check_tangential_damping(const Scene& scene, const Origins& origins) {
  // The same bound as the normal dashpot's (A6 with k_n): beyond it the tangential dashpot alone
  // would be overdamped at the stiffness of the contact.
  const double limit = 2.0 * std::sqrt(2.0 * scene.contact.k_n);
  if (scene.contact.gamma_t >= limit) {
    fail(origins, "contact.gamma_t",
         "overdamped: expected gamma_t < 2 sqrt(2 k_n) = " + format_number(limit) + " with contact.k_n = " +
             format_number(scene.contact.k_n) + " (" + origins.source_of("contact.k_n") + "), got " +
             format_number(scene.contact.gamma_t));
  }
}

}  // namespace

void validate(const Scene& scene, const Origins& origins) {
  check_damping(scene, origins);
  check_shear_box(scene, origins);
  check_bulk(scene, origins);
  check_tangential_damping(scene, origins);
}

}  // namespace bagnold::config::detail

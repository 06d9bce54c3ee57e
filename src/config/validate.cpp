// SPDX-License-Identifier: MIT
// Checks that involve several keys. Each message names every key involved and where it was given.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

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
  if (!contact.e_n && !contact.gamma_n) {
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
  // The side L = (N π d³/(6 φ))^(1/3) must hold 4 cells of width d (src/ed/cell_grid.hpp).
  const auto side = [&](std::int64_t count) { return std::cbrt(static_cast<double>(count) * std::numbers::pi / (6.0 * box.phi)); };
  constexpr double smallest = 4.0 * (1.0 + 1e-6);
  if (side(box.count) < smallest) {
    std::int64_t enough = box.count;
    while (side(enough) < smallest) ++enough;
    fail(origins, "shear_box.count",
         std::to_string(box.count) + " spheres at shear_box.phi = " + format_number(box.phi) + " (" +
             origins.source_of("shear_box.phi") + ") make a box of side " + format_number(std::round(side(box.count) * 100.0) / 100.0) +
             " d, below the 4 d (4 cells) the event-driven engine needs: use shear_box.count >= " +
             std::to_string(enough) + " or a lower shear_box.phi");
  }
  if (box.start == ShearBoxStart::fcc) {
    const auto cells = static_cast<std::int64_t>(std::llround(std::cbrt(static_cast<double>(box.count) / 4.0)));
    if (4 * cells * cells * cells != box.count) {
      const auto below = static_cast<std::int64_t>(std::floor(std::cbrt(static_cast<double>(box.count) / 4.0)));
      const auto above = below + 1;
      fail(origins, "shear_box.count",
           "shear_box.start = \"fcc\" (" + origins.source_of("shear_box.start") + ") needs 4 n^3 spheres, got " +
               std::to_string(box.count) + ": use " +
               (below > 0 ? std::to_string(4 * below * below * below) + " or " : std::string()) +
               std::to_string(4 * above * above * above));
    }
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

// The random velocities are given to a poured packing; a saved state keeps its own.
void check_initial_velocities(const Scene& scene, const Origins& origins) {
  if (scene.chute.initial_temperature > 0.0 && !scene.run.initial.empty()) {
    fail(origins, "chute.initial_temperature",
         "applies to a pour, but run.initial (" + origins.source_of("run.initial") +
             ") starts from a saved state with its own velocities: expected 0, got " +
             format_number(scene.chute.initial_temperature));
  }
}

}  // namespace

void validate(const Scene& scene, const Origins& origins) {
  if (scene.kind == SceneKind::shear_box) {
    check_shear_box(scene, origins);
    return;
  }
  check_damping(scene, origins);
  check_bulk(scene, origins);
  check_tangential_damping(scene, origins);
  check_initial_velocities(scene, origins);
}

}  // namespace bagnold::config::detail

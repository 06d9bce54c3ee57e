// SPDX-License-Identifier: MIT
#include "bagnold/dem/binary_collision.hpp"

#include <cmath>

#include "bagnold/config/load.hpp"
#include "bagnold/dem/engine.hpp"

namespace bagnold::dem {

BinaryCollision collide(const config::Scene& scene, double v0, double b, Vec3 w0) {
  State s;
  s.box.lx = s.box.lz = 50.0;
  s.gravity = {};
  // Half a step short of contact: the first step overlaps, and no time goes into the approach
  // (a reference step at 2e8 is 10^-7 sqrt(d/g)).
  const double gap = 0.5 * v0 * scene.resolved.dt;
  s.particles.add_owned(0, {20.0, 20.0, 20.0}, {}, w0);
  s.particles.add_owned(1, {20.0 + std::sqrt(1.0 - b * b) + gap, 20.0 + b, 20.0}, {-v0, 0, 0});
  Engine engine(scene, s);
  const double dt = engine.dt();
  auto overlap = [&] { return 1.0 - norm(s.particles.position[1] - s.particles.position[0]); };
  auto normal_velocity = [&] {
    const Vec3 r = s.particles.position[1] - s.particles.position[0];
    return dot(s.particles.velocity[1] - s.particles.velocity[0], (1.0 / norm(r)) * r);
  };
  // Particles are reordered at rebuilds: find them by id.
  auto by_id = [&](std::uint64_t id) { return s.particles.id[0] == id ? 0u : 1u; };
  // Ten contact times at most: a collision that has not ended by then never will (a law that
  // traps the pair, a step so large it tunnels).
  const auto max_steps = static_cast<long>(10.0 * scene.resolved.t_c / dt) + 10;
  double prev = overlap(), t_start = -1, t_end = -1;
  const double vn_before = normal_velocity();
  for (long n = 0; n < max_steps && t_end < 0; ++n) {
    engine.step();
    const double now = overlap();
    if (prev <= 0 && now > 0) t_start = s.time - dt * now / (now - prev);
    if (prev > 0 && now <= 0) t_end = s.time - dt * now / (now - prev);
    prev = now;
  }
  BinaryCollision c;
  c.contact_time = t_end >= 0 ? t_end - t_start : NAN;
  const double vn_after = by_id(1) == 1 ? normal_velocity() : -normal_velocity();
  c.restitution = -vn_after / vn_before;
  c.v_after_i = s.particles.velocity[by_id(0)];
  c.w_after_i = s.particles.spin[by_id(0)];
  return c;
}

BinaryCollision reference_collision(const config::Scene& scene) {
  config::Scene fine = scene;
  fine.run.dt_factor = IntegrationCheck::kReferenceFactor;
  config::resolve(fine);
  return collide(fine, 1.0);
}

IntegrationCheck integration_check(const config::Scene& scene, const BinaryCollision& reference) {
  const BinaryCollision at_dt = collide(scene, 1.0);
  IntegrationCheck check;
  check.dt_factor = scene.run.dt_factor;
  check.restitution = at_dt.restitution;
  check.restitution_reference = reference.restitution;
  check.contact_time = at_dt.contact_time;
  check.contact_time_reference = reference.contact_time;
  return check;
}

IntegrationCheck integration_check(const config::Scene& scene) {
  return integration_check(scene, reference_collision(scene));
}

nlohmann::json integration_json(const IntegrationCheck& check) {
  return {{"dt_factor", check.dt_factor},
          {"restitution", check.restitution},
          {"restitution_reference", check.restitution_reference},
          {"restitution_error", check.restitution_error()},
          {"contact_time", check.contact_time},
          {"contact_time_reference", check.contact_time_reference},
          {"contact_time_error", check.contact_time_error()},
          {"reference_dt_factor", IntegrationCheck::kReferenceFactor}};
}

}  // namespace bagnold::dem

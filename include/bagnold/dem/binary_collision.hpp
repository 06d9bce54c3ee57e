// SPDX-License-Identifier: MIT
// One binary collision in free space, integrated by the engine itself: what its time step makes
// of the contact law. The linear law's exact answer is A6-A7 (t_c, e_n independent of the impact
// velocity); for any law the same collision at a far smaller step is the reference. A step that
// returns more normal velocity than the reference adds energy at every collision.
#pragma once

#include <nlohmann/json.hpp>

#include "bagnold/config/scene.hpp"
#include "bagnold/core/vec3.hpp"

namespace bagnold::dem {

struct BinaryCollision {
  double contact_time = 0;  // from first to last overlap, crossings interpolated linearly
  double restitution = 0;   // -v_n after / v_n before
  Vec3 v_after_i, w_after_i;
};

// Sphere i at rest (spin w0), sphere j approaching along -x with speed v0 at impact parameter b,
// starting just short of contact; integrated with the scene's contact law and time step.
BinaryCollision collide(const config::Scene& scene, double v0, double b = 0.0, Vec3 w0 = {});

// The scene's head-on collision at impact speed 1 sqrt(g d) against the same at a step of
// kReferenceFactor t_c.
struct IntegrationCheck {
  static constexpr double kReferenceFactor = 1e-3;
  double dt_factor = 0;
  double restitution = 0, restitution_reference = 0;
  double contact_time = 0, contact_time_reference = 0;

  double restitution_error() const { return restitution / restitution_reference - 1.0; }
  double contact_time_error() const { return contact_time / contact_time_reference - 1.0; }
};

// The reference collision alone: it depends on the law, not on the step, so a caller that checks
// several steps of one scene computes it once.
BinaryCollision reference_collision(const config::Scene& scene);
IntegrationCheck integration_check(const config::Scene& scene, const BinaryCollision& reference);
IntegrationCheck integration_check(const config::Scene& scene);
nlohmann::json integration_json(const IntegrationCheck& check);

}  // namespace bagnold::dem

// SPDX-License-Identifier: MIT
// Everything that defines a DEM run at one instant: particles, box, gravity, clock, contact
// history. A checkpoint is exactly this.
#pragma once

#include <cstdint>

#include "bagnold/core/box.hpp"
#include "bagnold/core/particles.hpp"
#include "bagnold/neighbor/verlet_list.hpp"

namespace bagnold::dem {

struct State {
  Particles particles;
  Box box;
  Vec3 gravity{0.0, -1.0, 0.0};  // g = (sin theta, -cos theta, 0) once tilted
  std::int64_t step = 0;
  double time = 0.0;
  neighbor::ContactBook contacts;  // history of touching pairs, by owned particle
  bool forces_current = false;     // particles.force/torque belong to this state
  std::vector<Vec3> position_at_build;  // owned positions at the last Verlet build (resume)
};

// Gravity tilted by theta: x down the slope, y normal to the base.
inline Vec3 tilted_gravity(double angle_deg) {
  const double theta = angle_deg * 3.14159265358979323846 / 180.0;
  return {std::sin(theta), -std::cos(theta), 0.0};
}

}  // namespace bagnold::dem

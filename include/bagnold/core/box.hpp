// SPDX-License-Identifier: MIT
// The chute box: periodic in x (flow) and z (vorticity), open in y (gradient).
#pragma once

#include <cmath>

#include "bagnold/core/vec3.hpp"

namespace bagnold {

struct Box {
  double lx = 20.0;  // periodic length in x [d]
  double lz = 10.0;  // periodic length in z [d]
  double y_lo = 0.0; // floor of the pour; y is unbounded above

  // Wraps a position into [0, lx) x [y_lo, inf) x [0, lz).
  void wrap(Vec3& r) const {
    r.x -= lx * std::floor(r.x / lx);
    r.z -= lz * std::floor(r.z / lz);
  }
};

}  // namespace bagnold

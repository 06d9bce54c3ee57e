// SPDX-License-Identifier: MIT
#include "bagnold/parallel/halo.hpp"

namespace bagnold::parallel {

void build_periodic_ghosts(Particles& p, const Box& box, double width, Halo& halo, Wrap wrap) {
  p.clear_ghosts();
  halo.shift.clear();
  if (wrap == Wrap::yes)
    for (std::size_t i = 0; i < p.n_owned; ++i) box.wrap(p.position[i]);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const Vec3 r = p.position[i];
    const int sx = r.x < width ? 1 : (r.x >= box.lx - width ? -1 : 0);
    const int sz = r.z < width ? 1 : (r.z >= box.lz - width ? -1 : 0);
    for (int ax = 0; ax <= (sx != 0); ++ax) {
      for (int az = 0; az <= (sz != 0); ++az) {
        if (ax == 0 && az == 0) continue;
        const Vec3 shift{ax * sx * box.lx, 0.0, az * sz * box.lz};
        p.add_ghost(i, shift);
        halo.shift.push_back(shift);
      }
    }
  }
}

void update_ghosts(Particles& p, const Halo& halo) {
  for (std::size_t g = p.n_owned; g < p.size(); ++g) {
    const auto s = static_cast<std::size_t>(p.ghost_source[g]);
    p.position[g] = p.position[s] + halo.shift[g - p.n_owned];
    p.velocity[g] = p.velocity[s];
    p.spin[g] = p.spin[s];
    p.kick[g] = p.kick[s];
    p.spin_kick[g] = p.spin_kick[s];
  }
}

void reverse_accumulate(Particles& p) {
  for (std::size_t g = p.n_owned; g < p.size(); ++g) {
    const auto s = static_cast<std::size_t>(p.ghost_source[g]);
    p.force[s] += p.force[g];
    p.torque[s] += p.torque[g];
  }
}

}  // namespace bagnold::parallel

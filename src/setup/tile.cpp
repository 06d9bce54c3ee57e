// SPDX-License-Identifier: MIT
#include "bagnold/setup/tile.hpp"

#include <random>

namespace bagnold::setup {

void tile(dem::State& state, int nx, int nz, std::uint64_t id_stride, double kick, std::uint64_t seed) {
  Particles& p = state.particles;
  p.clear_ghosts();
  const std::size_t n = p.n_owned;
  const Box small = state.box;
  for (int iz = 0; iz < nz; ++iz) {
    for (int ix = 0; ix < nx; ++ix) {
      const auto copy = static_cast<std::uint64_t>(ix + nx * iz);
      if (copy == 0) continue;
      const Vec3 shift{ix * small.lx, 0.0, iz * small.lz};
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t id = p.id[i] + copy * id_stride;
        Vec3 v = p.velocity[i];
        if (!p.frozen[i]) {
          std::mt19937_64 rng(seed ^ (id * 0x9E3779B97F4A7C15ULL));  // by id: rank-independent
          std::normal_distribution<double> normal(0.0, kick);
          v += Vec3{normal(rng), normal(rng), normal(rng)};
        }
        p.add_owned(id, p.position[i] + shift, v, p.spin[i], p.frozen[i] != 0);
      }
    }
  }
  state.box.lx = nx * small.lx;
  state.box.lz = nz * small.lz;
  state.contacts = {};
  state.position_at_build.clear();
  state.forces_current = false;
}

}  // namespace bagnold::setup

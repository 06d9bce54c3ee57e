// SPDX-License-Identifier: MIT
// A chute built without a pour, for the benchmarks (a pour of 64 000 spheres takes hours): a
// simple cubic lattice of touching spheres (jittered by 1e-4 d in x and z), two frozen layers,
// gravity at the scene's angle and a shear u_x = 0.5 (y - y_base) that makes the layers collide
// and the lattice break up into a dense flow within a few hundred steps.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "bagnold/config/load.hpp"
#include "bagnold/config/scene.hpp"
#include "bagnold/dem/engine.hpp"

namespace bagnold::bench {

// A base 2:1 in x:z sized for a 40 d layer of `flowing` particles.
inline void size_base_for(config::Scene& scene, std::size_t flowing) {
  scene.particles.count = static_cast<std::int64_t>(flowing);
  scene.box.base_z = std::max(3.0, std::round(std::sqrt(flowing / (2.0 * 40.0 * 0.5 * 6.0 / 3.14159265))));
  scene.box.base_x = 2.0 * scene.box.base_z;
}

// The benchmarks' scene: the default chute (linear, 24 deg) with e_n = 0.8 and mu = 0.5, on a
// base sized for `flowing` particles, resolved.
inline config::Scene lattice_scene(std::size_t flowing) {
  config::Scene scene;
  size_base_for(scene, flowing);
  scene.contact.e_n = 0.8;
  scene.contact.mu = 0.5;
  config::resolve(scene);
  return scene;
}

inline dem::State lattice_chute(const config::Scene& scene, std::size_t flowing) {
  dem::State s;
  s.box.lx = scene.box.base_x;
  s.box.lz = scene.box.base_z;
  constexpr double a = 1.0;
  const int nx = static_cast<int>(s.box.lx / a), nz = static_cast<int>(s.box.lz / a);
  const std::size_t per_layer = static_cast<std::size_t>(nx) * nz, base = 2 * per_layer;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
  for (std::size_t k = 0; k < flowing + base; ++k) {
    const auto layer = static_cast<int>(k / per_layer), in = static_cast<int>(k % per_layer);
    const Vec3 r{(in % nx + 0.5) * s.box.lx / nx + jitter(rng), 0.5 + layer * a, (in / nx + 0.5) * s.box.lz / nz + jitter(rng)};
    const bool frozen = k < base;
    s.particles.add_owned(k, r, frozen ? Vec3{} : Vec3{0.5 * (r.y - 2 * a), 0.0, 0.0}, {}, frozen);
  }
  s.gravity = dem::tilted_gravity(scene.chute.angle_deg);
  return s;
}

// Keeps the rank's equal block of the particles, for the engine's first list build to distribute.
inline void keep_block(dem::State& s, int rank, int ranks) {
  Particles& p = s.particles;
  const std::size_t n = p.n_owned;
  std::vector<std::uint32_t> block;
  for (std::size_t i = n * rank / ranks; i < n * (rank + 1) / ranks; ++i) block.push_back(static_cast<std::uint32_t>(i));
  neighbor::permute_owned(p, block);
  p.n_owned = block.size();
  p.ghost_source.assign(p.n_owned, -1);
  s.contacts = {};
}

}  // namespace bagnold::bench

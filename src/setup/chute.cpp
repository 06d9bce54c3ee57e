// SPDX-License-Identifier: MIT
#include "bagnold/setup/chute.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <spdlog/fmt/fmt.h>

#include "bagnold/config/load.hpp"
#include "bagnold/dem/engine.hpp"
#include "bagnold/dem/guards.hpp"
#include "bagnold/neighbor/cell_grid.hpp"

namespace bagnold::setup {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kPourPhi = 0.35;          // loose enough for random insertion to be quick
constexpr double kSettledEnergy = 1e-5;    // [m g d] per particle: at rest
}  // namespace

void insert_random(dem::State& state, std::size_t n, double phi, std::uint64_t seed) {
  const Box& box = state.box;
  const double height = n / (box.lx * box.lz * phi * 6.0 / kPi);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, box.lx), uy(0.5, 0.5 + height), uz(0.0, box.lz);
  // Unit cells in x, z (periodic) and y hold at most a few spheres: check the 27 around a trial.
  const int nx = std::max(1, static_cast<int>(box.lx)), nz = std::max(1, static_cast<int>(box.lz));
  const int ny = static_cast<int>(height) + 2;
  const double cx = box.lx / nx, cz = box.lz / nz;
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nx) * ny * nz);
  auto cell = [&](int ix, int iy, int iz) -> auto& {
    return cells[(static_cast<std::size_t>(iz) * ny + iy) * nx + ix];
  };
  Particles& p = state.particles;
  std::uint64_t next_id = p.size();
  while (p.n_owned < n) {
    const Vec3 r{ux(rng), uy(rng), uz(rng)};
    const int ix = std::min(nx - 1, static_cast<int>(r.x / cx));
    const int iy = std::min(ny - 1, static_cast<int>(r.y));
    const int iz = std::min(nz - 1, static_cast<int>(r.z / cz));
    bool free = true;
    for (int dz = -1; dz <= 1 && free; ++dz)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dx = -1; dx <= 1 && free; ++dx) {
          const int jy = iy + dy;
          if (jy < 0 || jy >= ny) continue;
          for (std::uint32_t k : cell((ix + dx + nx) % nx, jy, (iz + dz + nz) % nz)) {
            Vec3 d = r - p.position[k];
            d.x -= box.lx * std::round(d.x / box.lx);
            d.z -= box.lz * std::round(d.z / box.lz);
            if (norm2(d) < kDiameter * kDiameter) { free = false; break; }
          }
        }
    if (!free) continue;
    cell(ix, iy, iz).push_back(static_cast<std::uint32_t>(p.n_owned));
    p.add_owned(next_id++, r);
  }
}

double kinetic_energy_per_particle(const Particles& p) {
  double e = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.frozen[i]) continue;
    e += 0.5 * kMass * norm2(p.velocity[i]) + 0.5 * kInertia * norm2(p.spin[i]);
    ++n;
  }
  return n ? e / n : 0.0;
}

void give_random_velocities(Particles& p, double temperature, std::uint64_t seed) {
  // A stream of its own, so that the packing of a seed is the same with and without velocities.
  std::mt19937_64 rng(seed ^ 0x76656c6f63697479ULL);  // 'velocity' in ASCII
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::size_t> flowing;
  Vec3 mean{};
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.frozen[i]) continue;
    p.velocity[i] = {normal(rng), normal(rng), normal(rng)};
    mean += p.velocity[i];
    flowing.push_back(i);
  }
  if (flowing.size() < 2) return;
  // No net momentum, and exactly the temperature asked for: (1/3N) sum |v - <v>|^2 = T.
  mean *= 1.0 / static_cast<double>(flowing.size());
  double sum2 = 0.0;
  for (std::size_t i : flowing) {
    p.velocity[i] -= mean;
    sum2 += norm2(p.velocity[i]);
  }
  const double scale = std::sqrt(temperature * 3.0 * static_cast<double>(flowing.size()) / sum2);
  for (std::size_t i : flowing) p.velocity[i] *= scale;
}

dem::State pour_chute(const config::Scene& scene, const Log& log, const ShouldStop& should_stop) {
  dem::State state;
  state.box.lx = scene.box.base_x;
  state.box.lz = scene.box.base_z;
  const auto n_base = static_cast<std::size_t>(std::lround(base_particles(scene)));
  const std::size_t n_total = static_cast<std::size_t>(scene.particles.count) + n_base;
  insert_random(state, n_total, kPourPhi, scene.run.seed);
  state.gravity = {0.0, -1.0, 0.0};

  // Settle: the fall from the top of the loose column takes about sqrt(2 h / g).
  double top = 0.0;
  for (const Vec3& r : state.particles.position) top = std::max(top, r.y);
  const auto fall_steps =
      static_cast<std::int64_t>(std::sqrt(2.0 * top) / std::min(scene.resolved.dt, 0.02 * scene.resolved.t_c));
  const std::int64_t max_steps = 20 * fall_steps;
  {
    // The pour is preparation, not physics under study: it runs at a safe step even when the
    // scene asks for a large one (stability studies).
    config::Scene pour_scene = scene;
    pour_scene.run.dt_factor = std::min(scene.run.dt_factor, 0.02);
    config::resolve(pour_scene);
    dem::Engine engine(pour_scene, state);
    engine.set_floor(0.0);
    const std::int64_t check = std::max<std::int64_t>(1, fall_steps / 20);
    double energy = 0.0;
    for (std::int64_t s = 1; s <= max_steps; ++s) {
      engine.step();
      dem::check_overlap(pour_scene, state, engine.counters());
      if (should_stop && s % 100 == 0 && should_stop())
        throw PourStopped(fmt::format("the pour was stopped at its step {} of at most {}", s, max_steps));
      if (s % check) continue;
      dem::check_finite(pour_scene, state);
      energy = kinetic_energy_per_particle(state.particles);
      if (s >= fall_steps && energy < kSettledEnergy) break;
    }
    log(fmt::format("pour: {} particles settled in {} steps (kinetic energy {:.2e} m g d per particle)",
                    n_total, state.step, energy));
    engine.store();
  }

  // Freeze the lowest n_base particles as the rough base.
  Particles& p = state.particles;
  std::vector<std::size_t> by_height(p.n_owned);
  std::iota(by_height.begin(), by_height.end(), 0);
  std::sort(by_height.begin(), by_height.end(),
            [&](std::size_t a, std::size_t b) { return p.position[a].y < p.position[b].y; });
  for (std::size_t k = 0; k < n_base; ++k) {
    const std::size_t i = by_height[k];
    p.frozen[i] = 1;
    p.velocity[i] = p.spin[i] = {};
  }
  if (scene.chute.initial_temperature > 0.0) give_random_velocities(p, scene.chute.initial_temperature, scene.run.seed);
  state.gravity = dem::tilted_gravity(scene.chute.angle_deg);
  state.step = 0;
  state.time = 0.0;
  state.forces_current = false;
  return state;
}

}  // namespace bagnold::setup

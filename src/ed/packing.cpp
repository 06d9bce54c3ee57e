// SPDX-License-Identifier: MIT
#include "bagnold/ed/packing.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bagnold/core/particles.hpp"
#include "bagnold/ed/cell_grid.hpp"
#include "bagnold/ed/engine.hpp"

namespace bagnold::ed {

namespace {

// Random sequential addition of count points at mutual distance ≥ sigma.
std::vector<Vec3> sequential_addition(std::size_t count, double length, double sigma, std::mt19937_64& rng) {
  CellGrid grid(length, sigma, sigma, count);
  const int n = grid.cells_per_side();
  std::uniform_real_distribution<double> uniform(0.0, length);
  std::vector<Vec3> points;
  points.reserve(count);
  const std::uint64_t max_attempts = 1000 * static_cast<std::uint64_t>(count) + 1000;
  for (std::uint64_t attempt = 0; points.size() < count; ++attempt) {
    if (attempt == max_attempts)
      throw std::runtime_error("ed packing: random sequential addition stalled");
    const Vec3 p{uniform(rng), uniform(rng), uniform(rng)};
    const int cell = grid.cell_of(p);
    const auto c = grid.coords(cell);
    bool free = true;
    for (int dz = -1; dz <= 1 && free; ++dz)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dx = -1; dx <= 1 && free; ++dx) {
          const int k = grid.index((c[0] + dx + n) % n, (c[1] + dy + n) % n, (c[2] + dz + n) % n);
          for (const std::int32_t j : grid.members(k)) {
            Vec3 d = p - points[j];
            d.x -= length * std::nearbyint(d.x / length);
            d.y -= length * std::nearbyint(d.y / length);
            d.z -= length * std::nearbyint(d.z / length);
            if (norm2(d) < sigma * sigma) free = false;
          }
        }
    if (!free) continue;
    grid.insert(cell, static_cast<std::int32_t>(points.size()));
    points.push_back(p);
  }
  return points;
}

double temperature(const Engine& engine) {
  double sum = 0.0;
  for (std::size_t i = 0; i < engine.size(); ++i) sum += norm2(engine.peculiar_velocity(i));
  return kMass * sum / (3.0 * static_cast<double>(engine.size()));
}

}  // namespace

double box_length(std::size_t count, double phi) {
  return std::cbrt(static_cast<double>(count) * std::numbers::pi * kDiameter * kDiameter * kDiameter /
                   (6.0 * phi));
}

Packing random_packing(std::size_t count, double phi, std::uint64_t seed, const PackingOptions& options,
                       const std::function<void(const std::string&)>& progress) {
  Packing packing;
  packing.length = box_length(count, phi);
  std::mt19937_64 rng(seed);
  const double sigma_final = kDiameter * (1.0 + options.margin);
  const double sigma_start = std::min(sigma_final, kDiameter * std::cbrt(options.rsa_fraction / phi));
  packing.positions = sequential_addition(count, packing.length, sigma_start, rng);
  if (sigma_start >= sigma_final) return packing;

  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Vec3> velocities(count);
  for (Vec3& v : velocities) v = {gauss(rng), gauss(rng), gauss(rng)};
  EngineParams params;
  params.length = packing.length;
  params.diameter = sigma_start;
  params.growth_rate = options.growth_rate;
  params.final_diameter = sigma_final;
  Engine engine(params, std::move(packing.positions), std::move(velocities), std::vector<Vec3>(count));
  engine.rescale_fluctuations(1.0 / std::sqrt(temperature(engine)));

  const double t_final = (sigma_final - sigma_start) / options.growth_rate;
  const auto chunk = static_cast<std::uint64_t>(5 * count);
  const auto limit = static_cast<std::uint64_t>(options.max_collisions_per_particle * count);
  std::uint64_t next_sort = 0;
  while (engine.time() < t_final) {
    if (engine.collisions() >= limit) {
      std::ostringstream msg;
      msg << "ed packing: jammed at volume fraction " << engine.volume_fraction() << " before reaching " << phi;
      throw std::runtime_error(msg.str());
    }
    if (engine.run(engine.collisions() + chunk, t_final) != RunStatus::ok)
      throw std::runtime_error("ed packing: " + engine.failure_message());
    if (engine.collisions() >= next_sort) {
      engine.sort_by_cell();
      next_sort = engine.collisions() + 20 * count;
      if (progress) {
        std::ostringstream msg;
        msg << "packing: phi = " << engine.volume_fraction() << " of " << phi << " after "
            << engine.collisions() / count << " collisions per particle";
        progress(msg.str());
      }
    }
    engine.rescale_fluctuations(1.0 / std::sqrt(temperature(engine)));
  }
  packing.collisions = engine.collisions();
  packing.positions.resize(count);
  for (std::size_t i = 0; i < count; ++i) packing.positions[engine.id(i)] = engine.position(i);
  return packing;
}

std::size_t fcc_cells(std::size_t count) {
  const auto n = static_cast<std::size_t>(std::llround(std::cbrt(static_cast<double>(count) / 4.0)));
  return n > 0 && 4 * n * n * n == count ? n : 0;
}

Packing fcc_lattice(std::size_t count, double phi) {
  const std::size_t n = fcc_cells(count);
  if (n == 0) throw std::invalid_argument("ed fcc lattice: count " + std::to_string(count) + " is not 4 n^3");
  Packing packing;
  packing.length = box_length(count, phi);
  const double a = packing.length / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < n; ++k)
        for (const Vec3 b : {Vec3{0, 0, 0}, Vec3{0.5, 0.5, 0}, Vec3{0.5, 0, 0.5}, Vec3{0, 0.5, 0.5}})
          packing.positions.push_back(a * Vec3{static_cast<double>(i) + b.x + 0.25, static_cast<double>(j) + b.y + 0.25,
                                               static_cast<double>(k) + b.z + 0.25});
  return packing;
}

}  // namespace bagnold::ed

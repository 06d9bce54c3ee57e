// SPDX-License-Identifier: MIT
// The random start of a shear-box run: N non-overlapping spheres of diameter d at volume fraction φ
// in a periodic cube. Random sequential addition places them at a reduced diameter (volume fraction
// at most rsa_fraction, where addition is quick); Lubachevsky–Stillinger growth then compresses them:
// elastic smooth spheres whose diameter grows at dσ/dt = growth_rate (in d √(T/m)) at temperature
// T held at 1, until σ = d (1 + margin), so the packing starts production with a gap. Checked up to
// φ = 0.62 (about 130 collisions per particle there; random close packing is near 0.64).
// Or an ordered start on an fcc lattice (fcc_lattice).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bagnold/core/vec3.hpp"

namespace bagnold::ed {

struct PackingOptions {
  double rsa_fraction = 0.3;
  double growth_rate = 0.05;
  double margin = 1e-8;
  double max_collisions_per_particle = 5e4;  // gives up (throws) beyond this: the packing jammed
};

struct Packing {
  double length = 0.0;           // box side L = (N π d³ / 6 φ)^(1/3)
  std::vector<Vec3> positions;   // in [0, L)³
  std::uint64_t collisions = 0;  // spent in the growth stage
};

double box_length(std::size_t count, double phi);

Packing random_packing(std::size_t count, double phi, std::uint64_t seed, const PackingOptions& options = {},
                       const std::function<void(const std::string&)>& progress = {});

// The fcc lattice start: count = 4 n³ spheres on n³ cubic cells of side a = L/n, four per cell at
// (0,0,0), (½,½,0), (½,0,½), (0,½,½) a, offset by a/4 from the box faces. Nearest neighbours are
// a/√2 apart, (π/(3√2 φ))^(1/3) d: above d for any φ below close packing, 0.7405.
Packing fcc_lattice(std::size_t count, double phi);
// n with 4 n³ = count, or 0 if count is not of that form.
std::size_t fcc_cells(std::size_t count);

}  // namespace bagnold::ed

// SPDX-License-Identifier: MIT
#include "resources.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "bagnold/config/load.hpp"
#include "bagnold/setup/chute.hpp"

namespace bagnold::app {

namespace {

// Measured peak RSS (tests/bench, docs/performance.md): a process with MPI and HDF5 loaded is
// about 25 MB; the chute engine holds about 1.5 kB per sphere at 8400 spheres (the rest is the
// statistics, fixed per bin), the event-driven engine about 0.4 kB. Rounded up: an estimate must
// not refuse a run that fits.
constexpr double kFixedPerRank = 48.0 * (1 << 20);
constexpr double kChutePerParticle = 2048.0;
constexpr double kShearBoxPerParticle = 512.0;

std::string gigabytes(double bytes) {
  std::ostringstream text;
  text.precision(bytes < 1e10 ? 2 : 3);
  text << bytes / 1e9 << " GB";
  return text.str();
}

}  // namespace

std::uint64_t memory_estimate(const config::Scene& scene, int ranks, int local_ranks) {
  const double fixed = kFixedPerRank * local_ranks;
  // The event-driven engine is serial: rank 0 holds the whole box.
  if (scene.kind == config::SceneKind::shear_box)
    return static_cast<std::uint64_t>(fixed + static_cast<double>(scene.shear_box.count) * kShearBoxPerParticle);
  const double particles = static_cast<double>(scene.particles.count) + setup::base_particles(scene);
  return static_cast<std::uint64_t>(fixed + particles * kChutePerParticle * local_ranks / ranks);
}

std::uint64_t available_memory() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kilobytes = 0;
  std::string unit;
  while (meminfo >> key >> kilobytes >> unit)
    if (key == "MemAvailable:") return kilobytes * 1024;
  return 0;
}

void refuse_if_too_big(const config::Scene& scene, int ranks, int local_ranks, std::uint64_t available) {
  const std::uint64_t need = memory_estimate(scene, ranks, local_ranks);
  if (available == 0 || need <= available) return;
  // Name the key that makes the run big: the count, or a base so wide that its frozen layers are.
  const double base = setup::base_particles(scene);
  const char* key = scene.kind == config::SceneKind::shear_box           ? "shear_box.count"
                    : base > static_cast<double>(scene.particles.count) ? "box.base_x, box.base_z"
                                                                        : "particles.count";
  throw config::InputError(scene.source + ": " + key +
                           ": the run needs about " + gigabytes(static_cast<double>(need)) + " of memory on this node (" +
                           std::to_string(local_ranks) + " rank" + (local_ranks > 1 ? "s" : "") +
                           "), which has " + gigabytes(static_cast<double>(available)) +
                           " available; use fewer particles or more nodes");
}

}  // namespace bagnold::app

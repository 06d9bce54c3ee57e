// SPDX-License-Identifier: MIT
#include "start_state.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "bagnold/config/load.hpp"
#include "bagnold/core/reorder.hpp"
#include "bagnold/setup/chute.hpp"
#include "bagnold/setup/tile.hpp"
#include "state_checkpoint.hpp"

namespace bagnold::app {

namespace {

// The velocity perturbation that parts the copies of a repeated state: far below the thermal
// speeds (0.1-1 sqrt(g d)), which chaos amplifies to independence within tens of sqrt(d/g).
constexpr double kTileKick = 1e-6;

std::size_t flowing(const Particles& p) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) n += !p.frozen[i];
  return n;
}

}  // namespace

StartState start_state(const config::Scene& scene, const std::string& restart, const io::CheckpointReader* restart_file,
                       const parallel::Communicator& comm, const setup::ShouldStop& should_stop) {
  StartState start;
  if (!restart.empty()) {
    std::optional<io::CheckpointReader> opened;
    if (restart_file == nullptr) restart_file = &opened.emplace(restart, MPI_COMM_WORLD);  // BadCheckpoint: exit 2
    io::CheckpointData head;
    head.attributes = restart_file->attributes();
    refuse_other_scene(scene, head, restart);
    RankShare share = read_rank_share(*restart_file, comm.rank(), comm.size());
    const io::CheckpointData& data = share.data;
    start.state = state_from_checkpoint(data, restart);
    start.layout = layout_from_checkpoint(data, share.particles, restart);
    start.whole = false;
    if (!share.own) {
      start.layout.ownership.reset();
      start.state.position_at_build.clear();
    }
    start.record.attributes = data.attributes;
    for (const char* key : {"statistics", "statistics_by_rank"})
      if (const auto it = data.reals.find(key); it != data.reals.end()) start.record.reals[key] = it->second;
    for (const char* key : {"statistics_ranks", "block_steps", "rebuilds"})
      if (const auto it = data.integers.find(key); it != data.integers.end()) start.record.integers[key] = it->second;
    if (!start.record.reals.contains("statistics")) throw io::BadCheckpoint(restart + ": damaged checkpoint (no statistics)");
    start.origin = "restart " + restart;
    const auto origin = data.attributes.find("origin");
    start.run_origin = origin == data.attributes.end() ? start.origin : origin->second;
    return start;
  }
  if (!scene.run.initial.empty()) {
    const std::string& path = scene.run.initial;
    // Each rank reads the equal block that keep_rank_share would cut from the whole state, so
    // that no rank holds the whole of it; the engine's first list build sends them to their owners.
    const io::CheckpointReader file(path, MPI_COMM_WORLD);  // BadCheckpoint: exit 2
    start.state = state_from_checkpoint(read_rank_share(file, comm.rank(), comm.size(), true).data, path);
    start.whole = false;
    dem::State& s = start.state;
    // A base that is a whole multiple of the saved one repeats the saved flow (setup/tile.hpp).
    const auto multiple = [](double big, double small) {
      const double q = big / small;
      return std::abs(q - std::round(q)) < 1e-9 * q && q >= 1.0 ? static_cast<int>(std::lround(q)) : 0;
    };
    const int nx = multiple(scene.box.base_x, s.box.lx), nz = multiple(scene.box.base_z, s.box.lz);
    if (nx == 0 || nz == 0)
      throw config::InputError(scene.source + ": run.initial: " + path + " holds a " + fmt::format("{:g}", s.box.lx) +
                               " d x " + fmt::format("{:g}", s.box.lz) + " d base, the scene asks for " +
                               fmt::format("{:g}", scene.box.base_x) + " d x " + fmt::format("{:g}", scene.box.base_z) +
                               " d: expected the same base or a whole multiple of it in x and in z");
    if (nx * nz > 1) {
      std::uint64_t top = 0;
      for (std::size_t i = 0; i < s.particles.n_owned; ++i) top = std::max(top, s.particles.id[i]);
      setup::tile(s, nx, nz, comm.max(top) + 1, kTileKick, scene.run.seed);
      if (comm.rank() == 0)
        spdlog::info("run.initial: the saved {:g} d x {:g} d flow repeated {} x {} onto the scene's base; contact "
                     "history dropped, copies parted by velocity kicks of {:g} sqrt(g d)",
                     scene.box.base_x / nx, scene.box.base_z / nz, nx, nz, kTileKick);
    }
    const std::uint64_t moving = comm.sum(static_cast<std::uint64_t>(flowing(s.particles)));
    if (moving != static_cast<std::uint64_t>(scene.particles.count))
      throw config::InputError(scene.source + ": run.initial: " + path + " holds " + std::to_string(moving) +
                               " flowing particles, particles.count is " + std::to_string(scene.particles.count));
    // A new run: clock and statistics from zero, this scene's angle and contact law.
    s.step = 0;
    s.time = 0.0;
    s.gravity = dem::tilted_gravity(scene.chute.angle_deg);
    s.forces_current = false;
    s.position_at_build.clear();
    start.origin = start.run_origin = "initial " + path;
    return start;
  }
  start.state = setup::pour_chute(scene, [](const std::string& line) { spdlog::info("{}", line); }, should_stop);
  start.origin = start.run_origin = "pour";
  return start;
}

void keep_rank_share(StartState& start, const parallel::Communicator& comm) {
  if (!start.whole) return;
  dem::State& s = start.state;
  const std::size_t n = s.particles.n_owned;
  const auto ranks = static_cast<std::size_t>(comm.size()), rank = static_cast<std::size_t>(comm.rank());
  const std::size_t begin = n * rank / ranks, end = n * (rank + 1) / ranks;
  start.whole = false;
  s.position_at_build.clear();
  if (begin == 0 && end == n) return;
  std::vector<std::uint32_t> share(end - begin);
  for (std::size_t k = 0; k < share.size(); ++k) share[k] = static_cast<std::uint32_t>(begin + k);
  if (s.contacts.offset.size() == n + 1) s.contacts.permute(share);
  else s.contacts = {};
  neighbor::permute_owned(s.particles, share);
  s.particles.n_owned = share.size();
  s.particles.ghost_source.assign(share.size(), -1);
}

}  // namespace bagnold::app

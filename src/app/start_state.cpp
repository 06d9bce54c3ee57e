// SPDX-License-Identifier: MIT
#include "start_state.hpp"

#include <algorithm>
#include <optional>

#include <spdlog/spdlog.h>

#include "bagnold/config/load.hpp"
#include "bagnold/core/reorder.hpp"
#include "bagnold/setup/chute.hpp"
#include "state_checkpoint.hpp"

namespace bagnold::app {

namespace {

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
    if (s.box.lx != scene.box.base_x || s.box.lz != scene.box.base_z)
      throw config::InputError(scene.source + ": run.initial: " + path + " holds a " + std::to_string(s.box.lx) +
                               " d x " + std::to_string(s.box.lz) + " d base, the scene asks for " +
                               std::to_string(scene.box.base_x) + " d x " + std::to_string(scene.box.base_z) + " d");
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

// SPDX-License-Identifier: MIT
#include "state_checkpoint.hpp"

#include <algorithm>
#include <cmath>

#include "bagnold/config/load.hpp"
#include "checkpoint_entries.hpp"

namespace bagnold::app {

namespace {

std::vector<double> flatten(const std::vector<Vec3>& v, std::size_t n) {
  std::vector<double> out;
  out.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) out.insert(out.end(), {v[i].x, v[i].y, v[i].z});
  return out;
}

std::vector<Vec3> unflatten(const std::vector<double>& v) {
  std::vector<Vec3> out(v.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
  return out;
}

}  // namespace

std::string scene_kind_name(config::SceneKind kind) { return kind == config::SceneKind::shear_box ? "shear_box" : "chute"; }

std::string checkpoint_kind(const io::CheckpointData& data) {
  const auto it = data.attributes.find("kind");
  return it == data.attributes.end() ? "chute" : it->second;  // written before the shear box had checkpoints
}

void refuse_other_kind(const config::Scene& scene, const io::CheckpointData& data, const std::string& path) {
  const std::string kind = checkpoint_kind(data), wanted = scene_kind_name(scene.kind);
  if (kind != wanted)
    throw config::InputError(path + ": a " + kind + " checkpoint, but " + scene.source + " is a " + wanted +
                             " scene (scene.kind): continue it with the scene it was written for");
}

void refuse_other_scene(const config::Scene& scene, const io::CheckpointData& data, const std::string& path) {
  // Older chute checkpoints also hold a default [shear_box] table, which no chute trajectory
  // depends on: the comparison runs over the keys this scene's kind reads.
  const auto it = data.attributes.find("fingerprint");
  const std::string stored = it == data.attributes.end() ? "" : it->second;
  if (const auto difference = config::first_difference(stored, trajectory_fingerprint(scene), scene.kind))
    throw config::InputError(path + ": written for another scene than " + scene.source + " (" + difference->path +
                             ": the checkpoint has " + difference->a + ", the scene " + difference->b +
                             "); only run.steps, run.wall_limit, run.thermo_every and output.* may change");
}

std::string trajectory_fingerprint(const config::Scene& scene) {
  config::Scene s = scene;
  s.run.steps = 0;
  s.run.thermo_every = 1;
  s.run.wall_limit.clear();
  s.run.initial.clear();
  s.output = {};
  s.diagnostics.stop_at_rel_error = 0.0;
  return config::to_toml(s);
}

namespace {

// This rank's part of the checkpoint, as the file holds it for one rank.
io::CheckpointData local_checkpoint(const config::Scene& scene, const dem::State& state,
                                    const std::vector<double>& statistics) {
  const Particles& p = state.particles;
  const std::size_t n = p.n_owned;
  io::CheckpointData d;
  d.attributes["scene"] = config::to_toml(scene);
  d.attributes["fingerprint"] = trajectory_fingerprint(scene);
  d.attributes["kind"] = "chute";
  d.attributes["units"] = "d = m = g = 1: lengths in d, masses in m, times in sqrt(d/g)";
  d.attributes["frame"] = "x flow (down the incline), y normal to the base, z vorticity (across the flow); box = "
                          "(periodic length in x, in z, lowest y); gravity tilted by the chute angle";
  d.integers["id"].assign(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(n));
  d.integers["frozen"].assign(p.frozen.begin(), p.frozen.begin() + static_cast<std::ptrdiff_t>(n));
  d.reals["position"] = flatten(p.position, n);
  d.reals["velocity"] = flatten(p.velocity, n);
  d.reals["spin"] = flatten(p.spin, n);
  d.reals["force"] = flatten(p.force, n);
  d.reals["torque"] = flatten(p.torque, n);
  d.reals["position_at_build"] = flatten(state.position_at_build, state.position_at_build.size());
  d.integers["contacts_offset"].assign(state.contacts.offset.begin(), state.contacts.offset.end());
  d.integers["contacts_partner"] = state.contacts.partner_id;
  d.reals["contacts_u_t"] = flatten(state.contacts.u_t, state.contacts.size());
  d.reals["gravity"] = {state.gravity.x, state.gravity.y, state.gravity.z};
  d.reals["box"] = {state.box.lx, state.box.lz, state.box.y_lo};
  d.reals["time"] = {state.time};
  d.integers["step"] = {static_cast<std::uint64_t>(state.step)};
  d.integers["forces_current"] = {state.forces_current ? 1u : 0u};
  d.reals["statistics"] = statistics;
  return d;
}

// Which entries of ChuteStatistics::pack() are sums over a rank's particles and contacts:
// [blocks, samples, block ends..., (block sums..., sample count) per block and the open block,
// (time, ke, flux, flowing) per sample]; the counts and times are the same on every rank.
std::vector<bool> summed_entries(const std::vector<double>& packed, std::size_t block) {
  std::vector<bool> summed(packed.size(), false);
  if (packed.size() < 2) return summed;
  const auto blocks = static_cast<std::size_t>(packed[0]);
  std::size_t at = 2 + blocks;
  for (std::size_t b = 0; b <= blocks && at + block <= packed.size(); ++b, at += block)
    std::fill(summed.begin() + static_cast<std::ptrdiff_t>(at), summed.begin() + static_cast<std::ptrdiff_t>(at + block - 1), true);
  for (; at + 4 <= packed.size(); at += 4) summed[at + 1] = summed[at + 2] = summed[at + 3] = true;
  return summed;
}

const char* const kPerParticleReals[] = {"position", "velocity", "spin", "force", "torque", "position_at_build",
                                         "contacts_u_t"};
const char* const kPerParticleIntegers[] = {"id", "frozen", "contacts_partner"};

}  // namespace

std::vector<double> restored_statistics(const io::CheckpointData& d, std::size_t statistics_block, int rank,
                                        int ranks) {
  const auto summed = d.reals.find("statistics");
  if (summed == d.reals.end()) return {};
  const auto mine = d.reals.find("statistics_by_rank");
  const auto stored = d.integers.find("statistics_ranks");
  if (ranks > 1 && mine != d.reals.end() && stored != d.integers.end() && stored->second.size() == 1 &&
      stored->second[0] == static_cast<std::uint64_t>(ranks))
    return mine->second;
  return statistics_share(summed->second, statistics_block, rank);
}

std::vector<double> statistics_share(std::vector<double> packed, std::size_t statistics_block, int rank) {
  if (rank == 0) return packed;
  const auto summed = summed_entries(packed, statistics_block);
  for (std::size_t k = 0; k < packed.size(); ++k)
    if (summed[k]) packed[k] = 0.0;
  return packed;
}

io::CheckpointData rank_checkpoint(const config::Scene& scene, const dem::State& state,
                                   const std::vector<double>& statistics, std::size_t statistics_block,
                                   const parallel::OwnershipMap* ownership, const parallel::Communicator& comm) {
  // Rank 0 gives the counts and times, every rank its sums.
  std::vector<double> sums = statistics;
  if (comm.rank() != 0) {
    const auto summed = summed_entries(sums, statistics_block);
    for (std::size_t k = 0; k < sums.size(); ++k)
      if (!summed[k]) sums[k] = 0.0;
  }
  comm.sum(sums);
  io::CheckpointData d = local_checkpoint(scene, state, sums);
  for (const char* key : kPerParticleReals) d.distributed.insert(key), d.columns[key] = 3;  // (N, 3) in h5py
  for (const char* key : kPerParticleIntegers) d.distributed.insert(key);
  // The file's contacts_offset is that of all particles: each rank's offsets (from 0) shifted by
  // the contacts of the ranks before; the leading 0 is rank 0's.
  auto& offset = d.integers["contacts_offset"];
  const std::uint64_t before = comm.exclusive_sum(state.contacts.size());
  for (std::uint64_t& o : offset) o += before;
  if (comm.rank() != 0 && !offset.empty()) offset.erase(offset.begin());
  d.distributed.insert("contacts_offset");
  d.integers["rank_counts"] = {static_cast<std::uint64_t>(state.particles.n_owned)};
  d.distributed.insert("rank_counts");
  if (comm.size() > 1) {
    // Each rank's own sums too (all of the same length): a restart on as many ranks gives each
    // its own back, so that the statistics, like the particles, continue bit for bit.
    d.reals["statistics_by_rank"] = statistics;
    d.distributed.insert("statistics_by_rank");
    d.integers["statistics_ranks"] = {static_cast<std::uint64_t>(comm.size())};
  }
  if (ownership) {
    d.integers["ownership_nx"] = {static_cast<std::uint64_t>(ownership->nx)};
    d.reals["ownership_lx"] = {ownership->lx};
    d.reals["ownership_y_edges"] = ownership->y_edges;
    d.integers["ownership_owner"].assign(ownership->owner.begin(), ownership->owner.end());
  }
  return d;
}

namespace {

// The one-rank arrays: a few values, or O(ranks + bins + columns).
const char* const kOneRankReals[] = {"gravity", "box", "time", "statistics", "ownership_lx", "ownership_y_edges"};
const char* const kOneRankIntegers[] = {"step",      "forces_current", "rank_counts", "statistics_ranks",
                                        "block_steps", "rebuilds",     "ownership_nx", "ownership_owner"};

}  // namespace

RankShare read_rank_share(const io::CheckpointReader& file, int rank, int ranks, bool equal_blocks) {
  const std::string& path = file.path();
  RankShare share;
  io::CheckpointData& d = share.data;
  d.attributes = file.attributes();
  for (const char* key : kOneRankReals)
    if (file.real_count(key)) d.reals[key] = file.reals(key);
  for (const char* key : kOneRankIntegers)
    if (file.integer_count(key)) d.integers[key] = file.integers(key);
  const auto n = file.integer_count("id");
  if (!n) throw io::BadCheckpoint(path + ": damaged checkpoint (no id)");
  share.particles = *n;
  const auto counts = d.integers.find("rank_counts");
  const std::vector<std::uint64_t> by_rank = counts == d.integers.end() ? std::vector<std::uint64_t>{*n} : counts->second;
  std::uint64_t total = 0, first = 0;
  for (std::size_t r = 0; r < by_rank.size(); ++r) {
    if (by_rank[r] > *n - total) throw io::BadCheckpoint(path + ": damaged checkpoint (rank_counts do not add up)");
    if (static_cast<int>(r) < rank) first += by_rank[r];
    total += by_rank[r];
  }
  if (total != *n) throw io::BadCheckpoint(path + ": damaged checkpoint (rank_counts do not add up)");
  share.own = !equal_blocks && by_rank.size() == static_cast<std::size_t>(ranks);
  const auto r = static_cast<std::uint64_t>(rank), p = static_cast<std::uint64_t>(ranks);
  const std::uint64_t a = share.own ? first : *n * r / p, m = share.own ? by_rank[r] : *n * (r + 1) / p - a;
  for (const char* key : {"id", "frozen"}) d.integers[key] = file.integers(key, a, m);
  for (const char* key : {"position", "velocity", "spin", "force", "torque"}) d.reals[key] = file.reals(key, 3 * a, 3 * m);
  // Positions at the last build only serve a restart on as many ranks (elsewhere the lists are rebuilt).
  const std::uint64_t at_build = file.real_count("position_at_build").value_or(0);
  if (at_build != 0 && at_build != 3 * *n) throw io::BadCheckpoint(path + ": damaged checkpoint (array sizes disagree)");
  d.reals["position_at_build"] = share.own && at_build != 0 ? file.reals("position_at_build", 3 * a, 3 * m)
                                                            : std::vector<double>{};
  if (file.integer_count("contacts_offset") != *n + 1)
    throw io::BadCheckpoint(path + ": damaged checkpoint (array sizes disagree)");
  auto& offset = d.integers["contacts_offset"] = file.integers("contacts_offset", a, m + 1);
  const std::uint64_t from = offset.front(), to = offset.back();
  if (to < from) throw io::BadCheckpoint(path + ": damaged checkpoint (contact offsets)");
  for (std::uint64_t& o : offset) o -= from;  // a wrong order shows as wrapped, unsorted offsets
  d.integers["contacts_partner"] = file.integers("contacts_partner", from, to - from);
  d.reals["contacts_u_t"] = file.reals("contacts_u_t", 3 * from, 3 * (to - from));
  const auto stored = d.integers.find("statistics_ranks");
  const auto mine = file.real_count("statistics_by_rank");
  if (share.own && ranks > 1 && mine && stored != d.integers.end() && stored->second == std::vector<std::uint64_t>{p}) {
    if (*mine % p != 0) throw io::BadCheckpoint(path + ": damaged checkpoint (statistics_by_rank)");
    d.reals["statistics_by_rank"] = file.reals("statistics_by_rank", *mine / p * r, *mine / p);
  }
  return share;
}

StoredLayout layout_from_checkpoint(const io::CheckpointData& d, std::size_t particles, const std::string& path) {
  StoredLayout layout;
  const auto counts = d.integers.find("rank_counts");
  layout.rank_counts = counts == d.integers.end() ? std::vector<std::uint64_t>{particles} : counts->second;
  std::uint64_t total = 0;
  for (const std::uint64_t n : layout.rank_counts) total += n;
  if (total != particles) throw io::BadCheckpoint(path + ": damaged checkpoint (rank_counts do not add up)");
  const auto owner = d.integers.find("ownership_owner");
  if (owner == d.integers.end()) return layout;
  parallel::OwnershipMap map;
  const std::uint64_t nx = scalar_entry(d.integers, "ownership_nx", path);
  if (nx < 1 || nx > owner->second.size()) throw io::BadCheckpoint(path + ": damaged checkpoint (ownership map)");
  map.nx = static_cast<int>(nx);
  map.lx = scalar_entry(d.reals, "ownership_lx", path);
  map.y_edges = need_entry(d.reals, "ownership_y_edges", path);
  map.owner.assign(owner->second.begin(), owner->second.end());
  const auto ranks = layout.rank_counts.size();
  const bool edges_ok = std::all_of(map.y_edges.begin(), map.y_edges.end(), [](double y) { return std::isfinite(y); }) &&
                        std::is_sorted(map.y_edges.begin(), map.y_edges.end());
  if (!edges_ok || !(map.lx > 0.0) || map.owner.size() != static_cast<std::size_t>(map.nx) * map.rows() ||
      std::any_of(map.owner.begin(), map.owner.end(), [&](auto r) { return static_cast<std::size_t>(r) >= ranks; }))
    throw io::BadCheckpoint(path + ": damaged checkpoint (ownership map sizes disagree)");
  layout.ownership = std::move(map);
  return layout;
}

dem::State state_from_checkpoint(const io::CheckpointData& d, const std::string& path) {
  if (const std::string kind = checkpoint_kind(d); kind != "chute")
    throw io::BadCheckpoint(path + ": holds a " + kind + " state, not a chute's");
  dem::State s;
  const auto& id = need_entry(d.integers, "id", path);
  const std::size_t n = id.size();
  const auto position = unflatten(need_entry(d.reals, "position", path));
  const auto velocity = unflatten(need_entry(d.reals, "velocity", path));
  const auto spin = unflatten(need_entry(d.reals, "spin", path));
  const auto force = unflatten(need_entry(d.reals, "force", path));
  const auto torque = unflatten(need_entry(d.reals, "torque", path));
  const auto& frozen = need_entry(d.integers, "frozen", path);
  const auto& offset = need_entry(d.integers, "contacts_offset", path);
  const auto& partner = need_entry(d.integers, "contacts_partner", path);
  const auto u_t = unflatten(need_entry(d.reals, "contacts_u_t", path));
  const auto& gravity = need_entry(d.reals, "gravity", path);
  const auto& box = need_entry(d.reals, "box", path);
  const bool consistent = position.size() == n && velocity.size() == n && spin.size() == n &&
                          force.size() == n && torque.size() == n && frozen.size() == n &&
                          offset.size() == n + 1 && partner.size() == u_t.size() &&
                          offset.back() == partner.size() && gravity.size() == 3 && box.size() == 3;
  if (!consistent) throw io::BadCheckpoint(path + ": damaged checkpoint (array sizes disagree)");
  if (offset.front() != 0 || !std::is_sorted(offset.begin(), offset.end()))
    throw io::BadCheckpoint(path + ": damaged checkpoint (contact offsets)");
  std::vector<std::uint64_t> sorted_id = id;
  std::sort(sorted_id.begin(), sorted_id.end());
  if (std::adjacent_find(sorted_id.begin(), sorted_id.end()) != sorted_id.end() ||
      std::any_of(frozen.begin(), frozen.end(), [](std::uint64_t f) { return f > 1; }))
    throw io::BadCheckpoint(path + ": damaged checkpoint (particle ids or frozen flags)");
  for (const char* key : {"position", "velocity", "spin", "force", "torque", "position_at_build", "contacts_u_t",
                          "gravity", "box", "time"}) {
    const auto& values = need_entry(d.reals, key, path);
    if (!std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); }))
      throw io::BadCheckpoint(path + ": damaged checkpoint (" + key + " is not finite)");
  }
  if (!(box[0] > 0.0 && box[1] > 0.0 && std::isfinite(box[2])))
    throw io::BadCheckpoint(path + ": damaged checkpoint (box)");
  s.particles.resize_owned(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.particles.id[i] = id[i];
    s.particles.position[i] = position[i];
    s.particles.velocity[i] = velocity[i];
    s.particles.spin[i] = spin[i];
    s.particles.force[i] = force[i];
    s.particles.torque[i] = torque[i];
    s.particles.frozen[i] = static_cast<std::uint8_t>(frozen[i]);
  }
  s.contacts.offset.assign(offset.begin(), offset.end());
  s.contacts.partner_id = partner;
  s.contacts.u_t = u_t;
  s.position_at_build = unflatten(need_entry(d.reals, "position_at_build", path));
  if (!s.position_at_build.empty() && s.position_at_build.size() != n)
    throw io::BadCheckpoint(path + ": damaged checkpoint (array sizes disagree)");
  s.gravity = {gravity[0], gravity[1], gravity[2]};
  s.box = {box[0], box[1], box[2]};
  s.time = scalar_entry(d.reals, "time", path);
  const std::uint64_t step = scalar_entry(d.integers, "step", path);
  if (step > static_cast<std::uint64_t>(INT64_MAX)) throw io::BadCheckpoint(path + ": damaged checkpoint (step)");
  s.step = static_cast<std::int64_t>(step);
  s.forces_current = scalar_entry(d.integers, "forces_current", path) != 0;
  return s;
}

}  // namespace bagnold::app

// SPDX-License-Identifier: MIT
#include "shear_box_checkpoint.hpp"

#include <cstdint>
#include <limits>
#include <stdexcept>

#include "bagnold/config/load.hpp"
#include "bagnold/ed/packing.hpp"
#include "checkpoint_entries.hpp"
#include "state_checkpoint.hpp"

namespace bagnold::app {

namespace {

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x, x.y, x.z});
  return out;
}

template <class T>
std::vector<std::uint64_t> widened(const std::vector<T>& v, std::int64_t shift = 0) {
  std::vector<std::uint64_t> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<std::uint64_t>(static_cast<std::int64_t>(v[i]) + shift);
  return out;
}

// The file's arrays, read back: an entry that does not fit its type is damage.
class Reader {
 public:
  Reader(const io::CheckpointData& data, const std::string& path) : d_(data), path_(path) {}

  double real(const std::string& key) const { return scalar_entry(d_.reals, key, path_); }
  std::uint64_t integer(const std::string& key) const { return scalar_entry(d_.integers, key, path_); }
  const std::vector<double>& reals(const std::string& key, std::size_t size) const {
    const auto& v = need_entry(d_.reals, key, path_);
    if (v.size() != size) damaged(key + " has the wrong length");
    return v;
  }
  std::vector<Vec3> vectors(const std::string& key, std::size_t n) const {
    const auto& v = reals(key, 3 * n);
    std::vector<Vec3> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    return out;
  }
  // Integers of type T, stored shifted up by `shift` (a partner −1 is stored as 0).
  template <class T>
  std::vector<T> integers(const std::string& key, std::size_t size, std::int64_t shift = 0) const {
    const auto& v = need_entry(d_.integers, key, path_);
    if (v.size() != size) damaged(key + " has the wrong length");
    std::vector<T> out(size);
    for (std::size_t i = 0; i < size; ++i) {
      const auto value = static_cast<std::int64_t>(v[i]) - shift;
      if (v[i] > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) ||
          value < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
          value > static_cast<std::int64_t>(std::numeric_limits<T>::max()))
        damaged(key + " out of range");
      out[i] = static_cast<T>(value);
    }
    return out;
  }
  [[noreturn]] void damaged(const std::string& what) const {
    throw io::BadCheckpoint(path_ + ": damaged checkpoint (" + what + ")");
  }

 private:
  const io::CheckpointData& d_;
  const std::string& path_;
};

}  // namespace

io::CheckpointData shear_box_checkpoint(const config::Scene& scene, const ed::ShearBoxState& s) {
  const ed::EngineState& e = s.engine;
  io::CheckpointData d;
  d.attributes["scene"] = config::to_toml(scene);
  d.attributes["fingerprint"] = trajectory_fingerprint(scene);
  d.attributes["kind"] = "shear_box";
  d.attributes["collapse_reference"] = s.reference;
  d.attributes["units"] = "d = m = 1, time 1/shear rate";
  d.attributes["frame"] = kShearBoxFrame;
  d.reals["box_length"] = {ed::box_length(e.id.size(), scene.shear_box.phi)};
  d.integers["id"] = widened(e.id);
  d.reals["position"] = flat(e.position);
  d.reals["own_time"] = e.own_time;
  d.reals["velocity"] = flat(e.velocity);
  d.reals["spin"] = flat(e.spin);
  for (const char* key : {"position", "velocity", "spin"}) d.columns[key] = 3;  // (N, 3)
  d.integers["collision_count"] = widened(e.collision_count);
  d.integers["cell"] = widened(e.cell);
  d.integers["slot"] = widened(e.slot);
  d.reals["collision_time"] = e.collision_time;
  d.reals["crossing_time"] = e.crossing_time;
  d.integers["partner"] = widened(e.partner, 1);
  d.integers["partner_count"] = widened(e.partner_count);
  d.integers["crossing"] = widened(e.crossing);
  d.reals["last_collision"] = e.last_collision;
  d.integers["burst"] = widened(e.burst);
  d.reals["time"] = {e.time};
  d.reals["mean_free_time"] = {e.mean_free_time};
  d.reals["largest_contact_error"] = {e.stats.largest_contact_error};
  d.integers["collisions"] = {e.stats.collisions};
  d.integers["crossings"] = {e.stats.crossings};
  d.integers["stale_events"] = {e.stats.stale_events};
  d.integers["window_events"] = {e.stats.window_events};
  d.integers["time_reversals"] = {e.stats.time_reversals};
  d.integers["tc_elastic"] = {e.stats.tc_elastic};
  d.integers["lees_edwards_interval"] = {static_cast<std::uint64_t>(e.window_interval)};  // two's complement
  d.reals["lees_edwards_interval_begin"] = {e.window_interval_begin};
  d.integers["stage"] = {static_cast<std::uint64_t>(s.stage)};
  d.integers["next_sort"] = {s.next_sort};
  d.integers["watch_start"] = {s.watch.start};
  d.reals["watch_start_time"] = {s.watch.start_time};
  d.reals["watch_reference"] = {s.watch.reference};
  d.reals["watch_last"] = {s.watch.last};
  d.integers["average_start_collisions"] = {s.first};
  if (s.tc_elastic_first) d.integers["average_start_tc_elastic"] = {*s.tc_elastic_first};
  d.reals["average_start_time"] = {s.t_average};
  d.reals["sample_interval"] = {s.dt_sample};
  d.reals["next_sample_time"] = {s.next_sample};
  d.reals["wn_unit"] = {s.wn_unit};
  const ed::PackedBlocks blocks = ed::pack_blocks(s.blocks);
  d.reals["blocks"] = blocks.reals;
  d.integers["block_integers"] = blocks.integers;
  d.reals["blocks_own"] = blocks.own;
  return d;
}

ed::ShearBoxState shear_box_state_from_checkpoint(const io::CheckpointData& d, const std::string& path) {
  if (const std::string kind = checkpoint_kind(d); kind != "shear_box")
    throw io::BadCheckpoint(path + ": holds a " + kind + " state, not a shear box's");
  const Reader read(d, path);
  const std::size_t n = need_entry(d.integers, "id", path).size();
  ed::ShearBoxState s;
  ed::EngineState& e = s.engine;
  e.id = read.integers<std::int32_t>("id", n);
  e.position = read.vectors("position", n);
  e.own_time = read.reals("own_time", n);
  e.velocity = read.vectors("velocity", n);
  e.spin = read.vectors("spin", n);
  e.collision_count = read.integers<std::uint32_t>("collision_count", n);
  e.cell = read.integers<std::int32_t>("cell", n);
  e.slot = read.integers<std::int32_t>("slot", n);
  e.collision_time = read.reals("collision_time", n);
  e.crossing_time = read.reals("crossing_time", n);
  e.partner = read.integers<std::int32_t>("partner", n, 1);
  e.partner_count = read.integers<std::uint32_t>("partner_count", n);
  e.crossing = read.integers<std::int32_t>("crossing", n);
  e.last_collision = read.reals("last_collision", n);
  e.burst = read.integers<std::uint32_t>("burst", n);
  e.time = read.real("time");
  e.mean_free_time = read.real("mean_free_time");
  e.stats.largest_contact_error = read.real("largest_contact_error");
  e.stats.collisions = read.integer("collisions");
  e.stats.crossings = read.integer("crossings");
  e.stats.stale_events = read.integer("stale_events");
  e.stats.window_events = read.integer("window_events");
  e.stats.time_reversals = read.integer("time_reversals");
  // The TC count is written since 2026-12-24. An older file continues counting from 0: exact for
  // an averaging that starts after the restart, unknown for one begun before it.
  e.stats.tc_elastic = d.integers.count("tc_elastic") ? read.integer("tc_elastic") : 0;
  e.window_interval = static_cast<std::int64_t>(read.integer("lees_edwards_interval"));
  e.window_interval_begin = read.real("lees_edwards_interval_begin");
  const std::uint64_t stage = read.integer("stage");
  if (stage > static_cast<std::uint64_t>(ed::ShearBoxStage::done)) read.damaged("stage");
  s.stage = static_cast<ed::ShearBoxStage>(stage);
  s.next_sort = read.integer("next_sort");
  s.watch = {read.integer("watch_start"), read.real("watch_start_time"), read.real("watch_reference"),
             read.real("watch_last")};
  s.reference = need_entry(d.attributes, "collapse_reference", path);
  s.first = read.integer("average_start_collisions");
  if (d.integers.count("average_start_tc_elastic")) s.tc_elastic_first = read.integer("average_start_tc_elastic");
  else if (s.stage != ed::ShearBoxStage::equilibrate) s.tc_elastic_first = std::nullopt;
  s.t_average = read.real("average_start_time");
  s.dt_sample = read.real("sample_interval");
  s.next_sample = read.real("next_sample_time");
  s.wn_unit = read.real("wn_unit");
  try {
    const auto own = d.reals.find("blocks_own");  // since 2026-12-24
    s.blocks = ed::unpack_blocks({need_entry(d.reals, "blocks", path), need_entry(d.integers, "block_integers", path),
                                  own == d.reals.end() ? std::vector<double>{} : own->second});
  } catch (const std::invalid_argument& error) {
    read.damaged(error.what());
  }
  return s;
}

}  // namespace bagnold::app

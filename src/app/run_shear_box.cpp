// SPDX-License-Identifier: MIT
#include "run_shear_box.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <spdlog/spdlog.h>

#include "bagnold/config/load.hpp"
#include "bagnold/ed/packing.hpp"
#include "bagnold/ed/shear_box.hpp"
#include "bagnold/io/checkpoint_file.hpp"
#include "bagnold/io/json_file.hpp"
#include "bagnold/io/profiles.hpp"
#include "scene_json.hpp"
#include "shear_box_checkpoint.hpp"
#include "state_checkpoint.hpp"
#include "stop_request.hpp"
#include "warnings.hpp"

namespace bagnold::app {

namespace {

// The event-driven engine's names for the anisotropy ratios (Fig. 15) -> the chute's.
std::string anisotropy_key(const std::string& name) {
  static const std::pair<const char*, const char*> names[] = {
      {"anisotropy_xx", "u_x"},          {"anisotropy_yy", "u_y"},          {"anisotropy_zz", "u_z"},
      {"anisotropy_rot_x", "omega_x"},   {"anisotropy_rot_y", "omega_y"},   {"anisotropy_rot_z", "omega_z"},
      {"anisotropy_rot", "omega"}};
  for (const auto& [from, to] : names)
    if (name == from) return to;
  return "";
}

}  // namespace

int run_shear_box(const config::Scene& scene, const RunOptions& options) {
  const StopRequest stop_request(scene.run.wall_limit);  // the wall limit counts from here
  print_warnings(scene, 0);  // rank 0 alone runs the box
  const int ranks = options.ranks;
  if (ranks > 1) spdlog::warn("warning: the event-driven engine is serial; rank 0 runs the box, {} ranks idle", ranks - 1);
  const auto& spec = scene.shear_box;
  const std::string& out_dir = options.out_dir;
  spdlog::info("shear box: {} rough inelastic hard spheres, phi = {}, e_n = {}, e_t = {}, shear rate {}",
               spec.count, spec.phi, spec.e_n, spec.e_t, spec.shear_rate);
  // Every input is checked before anything is written.
  std::optional<ed::ShearBoxState> resume;
  std::string origin = "packing";
  if (options.restart_file) {
    const io::CheckpointData data = options.restart_file->read_all();  // the box is small: rank 0 holds it whole
    refuse_other_kind(scene, data, options.restart);
    refuse_other_scene(scene, data, options.restart);
    resume = shear_box_state_from_checkpoint(data, options.restart);
    const auto it = data.attributes.find("origin");
    origin = it == data.attributes.end() ? "restart " + options.restart : it->second;
    spdlog::info("start: restart {} at collision {}", options.restart, resume->engine.stats.collisions);
  }
  std::filesystem::create_directories(out_dir);  // fail now, not after the run

  const auto per_particle = [&](double c) {
    return static_cast<std::uint64_t>(std::llround(c * static_cast<double>(spec.count)));
  };
  const std::uint64_t planned =
      per_particle(spec.equilibrate_collisions_per_particle) + per_particle(spec.collisions_per_particle);
  auto write_checkpoint = [&](const ed::ShearBoxState& state, bool finished) {
    io::CheckpointData data = shear_box_checkpoint(scene, state);
    data.attributes["overrides"] = overrides_text(options.overrides);
    data.attributes["launch"] = options.launch;
    data.attributes["continue"] = continue_command(scene, options);
    data.attributes["origin"] = origin;
    data.attributes["progress"] =
        "collision " + std::to_string(state.engine.stats.collisions) + " of about " + std::to_string(planned);
    data.attributes["finished"] = finished ? "1" : "0";
    io::write_checkpoint(out_dir + "/checkpoint.h5", data, MPI_COMM_SELF);  // rank 0 alone runs the box
  };
  // output.checkpoint_every counts collisions (equilibration included), from the run's start.
  const auto every = static_cast<std::uint64_t>(std::max<std::int64_t>(scene.output.checkpoint_every, 0));
  std::uint64_t next_checkpoint = every;
  if (resume && every > 0) next_checkpoint = (resume->engine.stats.collisions / every + 1) * every;
  std::uint64_t checkpoint_collisions = ~0ull;  // of the last checkpoint this run wrote
  ed::ShearBoxHooks hooks;
  hooks.progress = [](const std::string& line) { spdlog::info("{}", line); };
  hooks.pause = [&](std::uint64_t collisions, const ed::StateMaker& state) {
    const std::string reason = stop_request.poll([](bool flag) { return flag; });
    if (!reason.empty()) {
      if (checkpoint_collisions != collisions) write_checkpoint(state(), false);
      spdlog::info("stopped at collision {} of about {} ({}); checkpoint in {}/checkpoint.h5, with the run's {} --set "
                   "override{}. Continue with:\n  {}",
                   collisions, planned, reason, out_dir, options.overrides.size(),
                   options.overrides.size() == 1 ? "" : "s", continue_command(scene, options));
      return true;
    }
    if (every > 0 && collisions >= next_checkpoint) {
      write_checkpoint(state(), false);
      checkpoint_collisions = collisions;
      next_checkpoint = (collisions / every + 1) * every;
    }
    return false;
  };
  hooks.finished = [&](const ed::StateMaker& state) { write_checkpoint(state(), true); };
  ed::ShearBoxResult r;
  try {
    r = ed::run_shear_box(spec, scene.run.seed, hooks, resume ? &*resume : nullptr);
  } catch (const std::invalid_argument& e) {
    if (resume) throw io::BadCheckpoint(options.restart + ": " + e.what());
    throw config::InputError(scene.source + ": " + e.what());
  }
  if (r.stopped) return 0;

  nlohmann::json summary;
  summary["scene"] = scene_json(scene);
  summary["engine"] = "event_driven";
  summary["ranks"] = ranks;
  summary["particles"] = spec.count;
  summary["collisions"] = r.collisions;
  summary["collisions_per_s"] = r.collisions_per_s;
  summary["wall_s"] = r.wall_s;
  summary["sim_time"] = r.sim_time;
  if (r.tc_elastic_fraction) summary["tc_elastic_fraction"] = *r.tc_elastic_fraction;
  summary["flow_state"] = r.flow_state;
  if (!r.drifts.empty()) {
    nlohmann::json drifts;
    for (const auto& [name, d] : r.drifts) drifts[name] = {{"slope", d.slope}, {"err", d.err}};
    summary["drifts"] = drifts;
  }
  summary["error_convention"] = ed::kErrorConvention;
  summary["order"] = r.order;
  if (!r.failure_message.empty()) summary["failure"] = r.failure_message;
  nlohmann::json bulk, anisotropy;
  for (const auto& [name, value] : r.bulk) {
    const nlohmann::json entry = {{"mean", value.mean}, {"err", value.err}};
    const std::string key = anisotropy_key(name);
    if (key.empty()) bulk[name] = entry;
    else anisotropy[key] = entry;
  }
  if (!anisotropy.empty()) bulk["anisotropy"] = anisotropy;
  summary["bulk"] = bulk;
  io::write_json_atomic(out_dir + "/summary.json", summary);

  io::ProfileFile profiles;
  if (!r.wn_histogram.empty()) {
    profiles.datasets.push_back({"collisions/wn_histogram", {r.wn_histogram.size()}, r.wn_histogram,
                                 "f(w_n) of Eq. 7, w_n in units of sqrt(T/m), area 1"});
    profiles.datasets.push_back({"collisions/wn_edges", {r.wn_edges.size()}, r.wn_edges, "bin edges of w_n/sqrt(T/m)"});
  }
  profiles.attributes = {{"scene", config::to_toml(scene)}, {"units", "d = m = 1, time 1/shear rate"},
                         {"engine", "event_driven"}, {"frame", kShearBoxFrame}};
  profiles.numbers = {{"box_length", {ed::box_length(static_cast<std::size_t>(spec.count), spec.phi)}},
                      {"shear_rate", {spec.shear_rate}}};
  if (!profiles.datasets.empty()) io::write_profiles(out_dir + "/profiles.h5", profiles);

  if (!r.failure_message.empty()) {
    spdlog::error("bagnold: {}", r.failure_message);
    return 3;
  }
  spdlog::info("done: {} collisions ({:.3e} per second), state {}, {}; results in {}/", r.collisions,
               r.collisions_per_s, r.flow_state, r.order, out_dir);
  return 0;
}

}  // namespace bagnold::app

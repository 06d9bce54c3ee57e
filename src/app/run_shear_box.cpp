// SPDX-License-Identifier: MIT
#include "run_shear_box.hpp"

#include <filesystem>
#include <spdlog/spdlog.h>

#include "bagnold/config/load.hpp"
#include "bagnold/ed/shear_box.hpp"
#include "bagnold/io/json_file.hpp"
#include "bagnold/io/profiles.hpp"
#include "scene_json.hpp"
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

int run_shear_box(const config::Scene& scene, const std::string& out_dir, int ranks) {
  print_warnings(scene, 0);  // rank 0 alone runs the box
  if (ranks > 1) spdlog::warn("warning: the event-driven engine is serial; rank 0 runs the box, {} ranks idle", ranks - 1);
  const auto& spec = scene.shear_box;
  spdlog::info("shear box: {} rough inelastic hard spheres, phi = {}, e_n = {}, e_t = {}, shear rate {}",
               spec.count, spec.phi, spec.e_n, spec.e_t, spec.shear_rate);
  std::filesystem::create_directories(out_dir);  // fail now, not after the run
  ed::ShearBoxResult r;
  try {
    r = ed::run_shear_box(spec, scene.run.seed, [](const std::string& line) { spdlog::info("{}", line); });
  } catch (const std::invalid_argument& e) {
    throw config::InputError(scene.source + ": " + e.what());
  }

  nlohmann::json summary;
  summary["scene"] = scene_json(scene);
  summary["engine"] = "event_driven";
  summary["ranks"] = ranks;
  summary["particles"] = spec.count;
  summary["collisions"] = r.collisions;
  summary["collisions_per_s"] = r.collisions_per_s;
  summary["wall_s"] = r.wall_s;
  summary["sim_time"] = r.sim_time;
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
                         {"engine", "event_driven"}};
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

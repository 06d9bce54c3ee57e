// SPDX-License-Identifier: MIT
#include "state_checkpoint.hpp"

#include "bagnold/config/load.hpp"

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

template <class Map>
const auto& need(const Map& map, const std::string& key, const std::string& path) {
  const auto it = map.find(key);
  if (it == map.end()) throw io::BadCheckpoint(path + ": damaged checkpoint (no " + key + ")");
  return it->second;
}

}  // namespace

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

io::CheckpointData to_checkpoint(const config::Scene& scene, const dem::State& state,
                                 const std::vector<double>& statistics) {
  const Particles& p = state.particles;
  const std::size_t n = p.n_owned;
  io::CheckpointData d;
  d.attributes["scene"] = config::to_toml(scene);
  d.attributes["fingerprint"] = trajectory_fingerprint(scene);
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

dem::State state_from_checkpoint(const io::CheckpointData& d, const std::string& path) {
  dem::State s;
  const auto& id = need(d.integers, "id", path);
  const std::size_t n = id.size();
  const auto position = unflatten(need(d.reals, "position", path));
  const auto velocity = unflatten(need(d.reals, "velocity", path));
  const auto spin = unflatten(need(d.reals, "spin", path));
  const auto force = unflatten(need(d.reals, "force", path));
  const auto torque = unflatten(need(d.reals, "torque", path));
  const auto& frozen = need(d.integers, "frozen", path);
  const auto& offset = need(d.integers, "contacts_offset", path);
  const auto& partner = need(d.integers, "contacts_partner", path);
  const auto u_t = unflatten(need(d.reals, "contacts_u_t", path));
  const auto& gravity = need(d.reals, "gravity", path);
  const auto& box = need(d.reals, "box", path);
  const bool consistent = position.size() == n && velocity.size() == n && spin.size() == n &&
                          force.size() == n && torque.size() == n && frozen.size() == n &&
                          offset.size() == n + 1 && partner.size() == u_t.size() &&
                          offset.back() == partner.size() && gravity.size() == 3 && box.size() == 3;
  if (!consistent) throw io::BadCheckpoint(path + ": damaged checkpoint (array sizes disagree)");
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
  s.position_at_build = unflatten(need(d.reals, "position_at_build", path));
  s.gravity = {gravity[0], gravity[1], gravity[2]};
  s.box = {box[0], box[1], box[2]};
  s.time = need(d.reals, "time", path).at(0);
  s.step = static_cast<std::int64_t>(need(d.integers, "step", path).at(0));
  s.forces_current = need(d.integers, "forces_current", path).at(0) != 0;
  return s;
}

}  // namespace bagnold::app

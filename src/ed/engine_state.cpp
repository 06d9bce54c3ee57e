// SPDX-License-Identifier: MIT
// Engine <-> EngineState (engine_state.hpp): the saved state and the engine continued from it.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "bagnold/ed/engine.hpp"

namespace bagnold::ed {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Everything a restart reads that could make the engine index out of bounds or compute garbage.
void check_sizes_and_values(const EngineState& s, double length) {
  const std::size_t n = s.id.size();
  auto bad = [](const std::string& what) { throw std::invalid_argument("ed::Engine: saved state: " + what); };
  for (const std::size_t size :
       {s.position.size(), s.own_time.size(), s.velocity.size(), s.spin.size(), s.collision_count.size(),
        s.cell.size(), s.slot.size(), s.collision_time.size(), s.crossing_time.size(), s.partner.size(),
        s.partner_count.size(), s.crossing.size(), s.last_collision.size(), s.burst.size()})
    if (size != n) bad("per-particle arrays differ in length");
  std::vector<bool> seen(n, false);
  for (const std::int32_t id : s.id) {
    if (id < 0 || static_cast<std::size_t>(id) >= n || seen[static_cast<std::size_t>(id)]) bad("particle ids");
    seen[static_cast<std::size_t>(id)] = true;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& r = s.position[i];
    if (!finite(r) || !finite(s.velocity[i]) || !finite(s.spin[i]) || !std::isfinite(s.own_time[i]))
      bad("a position, velocity, spin or time is not finite");
    if (r.x < 0.0 || r.x > length || r.y < 0.0 || r.y > length || r.z < 0.0 || r.z > length)
      bad("a particle outside the box");
    if (std::isnan(s.collision_time[i]) || std::isnan(s.crossing_time[i]) || std::isnan(s.last_collision[i]))
      bad("an event time is not a number");
    if (s.partner[i] < -1 || s.partner[i] >= static_cast<std::int32_t>(n) || s.partner[i] == static_cast<std::int32_t>(i))
      bad("a collision partner");
    if (s.crossing[i] < 0 || s.crossing[i] > 5) bad("a crossing face");
  }
  if (!std::isfinite(s.time) || std::isnan(s.mean_free_time) || !(s.mean_free_time > 0.0) ||
      !std::isfinite(s.window_interval_begin))
    bad("the clock");
}

}  // namespace

EngineState Engine::state() const {
  EngineState s;
  s.time = t_;
  s.mean_free_time = mean_free_time_;
  s.stats = stats_;
  s.window_interval = le_.interval();
  s.window_interval_begin = le_.interval_begin();
  s.id = id_;
  s.spin = spin_;
  s.last_collision = last_collision_;
  s.burst = burst_;
  for (std::size_t i = 0; i < size(); ++i) {
    const Kinematics& k = kin_[i];
    const Event& e = event_[i];
    s.position.push_back(k.r);
    s.own_time.push_back(k.t);
    s.velocity.push_back(k.v);
    s.collision_count.push_back(k.count);
    s.cell.push_back(k.cell);
    s.slot.push_back(grid_.slot_of(static_cast<std::int32_t>(i)));
    s.collision_time.push_back(e.collision_time);
    s.crossing_time.push_back(e.crossing_time);
    s.partner.push_back(e.partner);
    s.partner_count.push_back(e.partner_count);
    s.crossing.push_back(e.crossing);
  }
  return s;
}

Engine::Engine(const EngineParams& params, const EngineState& s)
    : params_(params),
      grid_(params.length, params.final_diameter * (1.0 + 1e-9), params.diameter, s.id.size()),
      le_(params.length, grid_.cells_per_side(), params.shear_rate),
      tree_(s.id.size()) {
  check_sizes_and_values(s, params.length);
  const std::size_t n = s.id.size();
  const int cells = grid_.cells_per_side();
  // Each cell's members must be slots 0, 1, … of it, as many as the geometry allows.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  for (const std::int32_t cell : s.cell) {
    const auto [cx, cy, cz] = grid_.coords(cell >= 0 ? cell : 0);
    if (cell < 0 || cell >= grid_.cell_count() || cx < 0 || cx >= cells || cz < 0 || cz >= cells ||
        grid_.index(cx, cy, cz) != cell)
      throw std::invalid_argument("ed::Engine: saved state: a cell outside the box");
  }
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::pair(s.cell[a], s.slot[a]) < std::pair(s.cell[b], s.slot[b]); });
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    const bool first_of_cell = k == 0 || s.cell[order[k - 1]] != s.cell[i];
    const std::int32_t expected = first_of_cell ? 0 : s.slot[order[k - 1]] + 1;
    if (s.slot[i] != expected || s.slot[i] >= grid_.capacity())
      throw std::invalid_argument("ed::Engine: saved state: the members of a cell");
  }
  kin_.resize(n);
  coords_.resize(n);
  event_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    kin_[i] = {s.position[i], s.own_time[i], s.velocity[i], s.collision_count[i], s.cell[i]};
    coords_[i] = grid_.coords(s.cell[i]);
    event_[i] = {s.collision_time[i], s.crossing_time[i], s.partner[i], s.partner_count[i], s.crossing[i]};
  }
  spin_ = s.spin;
  last_collision_ = s.last_collision;
  burst_ = s.burst;
  id_ = s.id;
  allocate_scratch();
  t_ = s.time;
  mean_free_time_ = s.mean_free_time;
  stats_ = s.stats;
  le_.restore(s.window_interval, s.window_interval_begin);
  grid_.clear();
  for (const std::size_t i : order) grid_.insert(s.cell[i], static_cast<std::int32_t>(i));
  for (std::size_t i = 0; i < n; ++i) schedule(static_cast<std::int32_t>(i));
}

}  // namespace bagnold::ed

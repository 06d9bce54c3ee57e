// SPDX-License-Identifier: MIT
// The DEM time step, velocity Verlet for translation and rotation:
//   predict x(t+dt), v(t+dt) -> [rebuild: migrate, ghosts, Verlet list] or update ghosts
//   -> contact forces -> reverse-accumulate ghost forces -> gravity (+ floor) -> correct v, w.
// The contact law is chosen once, from the scene, and compiled into the pair loop.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "bagnold/config/scene.hpp"
#include "bagnold/dem/contact_sink.hpp"
#include "bagnold/dem/pair_forces.hpp"
#include "bagnold/dem/state.hpp"
#include "bagnold/neighbor/cell_grid.hpp"
#include "bagnold/parallel/halo.hpp"

namespace bagnold::dem {

struct Timers {
  double pair = 0, neighbor = 0, integrate = 0, ghosts = 0, sampling = 0;
};

class Engine {
 public:
  Engine(const config::Scene& scene, State& state);

  // One time step; with a sink attached, every touching pair is reported to it.
  void step(ContactSink* sink = nullptr);

  // A flat frictionless floor at y = height (the pour's support), normal spring-dashpot of the
  // scene's law; std::nullopt removes it.
  void set_floor(std::optional<double> height) { floor_ = height; }
  // Stores what the engine holds beyond the particles (contact history, positions at the last
  // list build) into the state, before a checkpoint or a hand-over; an engine built on a state
  // stored this way, with forces current, continues it bit for bit.
  void store();

  const ContactCounters& counters() const { return counters_; }
  void reset_counters() { counters_ = {}; }
  std::uint64_t rebuilds() const { return rebuilds_; }
  const Timers& timers() const { return timers_; }
  const neighbor::VerletList& list() const { return list_; }
  double dt() const { return dt_; }
  bool has_tangential() const { return has_tangential_; }

 private:
  void start();
  void resume();
  void predict();
  void correct();
  bool rebuild_needed() const;
  void rebuild();
  void forces(ContactSink* sink);

  const config::Scene& scene_;
  State& s_;
  double dt_;
  double skin_;
  double cutoff_;  // d + skin
  double k_floor_, gamma_floor_;
  bool has_tangential_;
  std::optional<double> floor_;
  bool list_built_ = false;
  std::uint64_t rebuilds_ = 0;
  std::vector<Vec3> position_at_build_;
  neighbor::CellGrid grid_;
  neighbor::VerletList list_;
  parallel::Halo halo_;
  ContactCounters counters_;
  Timers timers_;
  std::function<void(ContactSink*)> pair_loop_;  // the scene's law, compiled in
};

}  // namespace bagnold::dem

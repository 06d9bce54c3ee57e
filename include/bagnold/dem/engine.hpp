// SPDX-License-Identifier: MIT
// The DEM time step, velocity Verlet for translation and rotation:
//   predict x(t+dt), v(t+dt) -> [rebuild: migrate, ghosts, Verlet list] or update ghosts
//   -> contact forces -> reverse-accumulate ghost forces -> gravity (+ floor) -> correct v, w.
// The contact law is chosen once, from the scene, and compiled into the pair loop; the pair loop's
// kernel (the instruction set it was built for) once per process (pair_loop.hpp).
//
// Under MPI (a Communicator of several ranks) each rank steps its own particles; the ranks agree
// on every rebuild (one of them needing it is enough), and at a rebuild particles migrate to the
// owners of their columns with their contact history and integrator state; the ownership map is
// recomputed when the particle counts drift apart by more than parallel.rebalance_threshold.
// A pair is evaluated once, on the owner of its lower-id particle (neighbor/verlet_list.hpp).
// On sampling steps a pair whose second is another rank's particle is also reported to the sink
// on that particle's owner: the evaluating rank sends it the contact as it computed it (force,
// geometry, is_new), which that rank reports seen from its side (diagnostics contract,
// chute_statistics.hpp). On one rank the code path is the same. Periodic images of a rank's own
// particles are ghosts only while the list is built; the list then pairs the particles
// themselves, shifted (neighbor::build_verlet_list), so on one rank no ghost is left.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "bagnold/config/scene.hpp"
#include "bagnold/dem/contact_counters.hpp"
#include "bagnold/dem/contact_sink.hpp"
#include "bagnold/dem/state.hpp"
#include "bagnold/neighbor/cell_grid.hpp"
#include "bagnold/parallel/communicator.hpp"
#include "bagnold/parallel/partition.hpp"

namespace bagnold::dem {

struct Timers {
  double pair = 0, neighbor = 0, integrate = 0, ghosts = 0, sampling = 0;
};

class Engine {
 public:
  // The state holds this rank's owned particles (any of them: the first list build migrates
  // them to their owners).
  Engine(const config::Scene& scene, State& state,
         parallel::Communicator comm = parallel::Communicator::serial());
  ~Engine();

  // One time step; with a sink attached, every touching pair is reported to it.
  void step(ContactSink* sink = nullptr);

  // A flat frictionless floor at y = height (the pour's support), normal spring-dashpot of the
  // scene's law; std::nullopt removes it.
  void set_floor(std::optional<double> height) { floor_ = height; }
  // Stores what the engine holds beyond the particles (contact history, positions at the last
  // list build) into the state, before a checkpoint or a hand-over; an engine built on a state
  // stored this way, with forces current, continues it bit for bit (on several ranks: on the
  // same ranks, each with its own particles in the same order, given the same ownership map).
  void store();

  // The ownership map of the last list build, and the map to continue a stored state with
  // (before the first step; without one, a state on several ranks is distributed afresh).
  bool has_ownership() const { return map_ready_; }
  const parallel::OwnershipMap& ownership() const { return map_; }
  void adopt_ownership(parallel::OwnershipMap map);
  // Owned particles on the busiest rank over the mean, at the last list build.
  double imbalance() const { return imbalance_; }
  std::uint64_t rebalances() const { return rebalances_; }
  const parallel::Communicator& communicator() const { return comm_; }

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
  void build_list(double cutoff);  // ghosts built: Verlet list with the images as shifts, history
  void balance(const std::vector<parallel::Link>& links);
  void forces(ContactSink* sink);
  parallel::Fields fields() const { return has_tangential_ ? parallel::Fields::tangential : parallel::Fields::normal; }
  class CopyRelay;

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
  parallel::Communicator comm_;
  std::unique_ptr<parallel::Partitioner> partitioner_;
  parallel::OwnershipMap map_;
  bool map_ready_;
  double imbalance_ = 1.0;
  std::uint64_t rebalances_ = 0;
  parallel::Halo halo_;
  std::unique_ptr<CopyRelay> relay_;
  ContactCounters counters_;
  Timers timers_;
  std::function<void(ContactSink*)> pair_loop_;  // the scene's law, compiled in
};

}  // namespace bagnold::dem

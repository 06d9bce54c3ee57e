// SPDX-License-Identifier: MIT
// The event-driven engine: N hard spheres (diameter σ, mass m = 1, I = m σ²/10) in a cubic periodic
// box of side L under homogeneous simple shear (Lees–Edwards, lees_edwards.hpp), flying in straight
// lines between instantaneous binary collisions (collision_rule.hpp).
//
// Glossary
//   own time t_i      each particle's position is stored at the time it was last touched (delayed
//                     update): r_i(t) = r_i + v_i (t − t_i). An event touches only its own particles.
//   event             the next thing that happens to one particle: a collision with a partner, or its
//                     crossing of a cell face. Each particle keeps its best of each; the event tree
//                     (event_tree.hpp) keys it by the earlier of the two.
//   collision count   per particle, bumped whenever its velocity changes. A collision predicted with
//                     partner j remembers j's count and is stale once that count has moved on.
//   window event      the Lees–Edwards image sliding by one cell (lees_edwards.hpp).
//
// Algorithm: run() repeats
//   1. t = min(root of the event tree, next window event).
//   2. Collision of i with j, j's count unchanged: advance i and j to t, apply the collision rule,
//      bump both counts, predict both afresh (scan the nine windows around each, cell_grid.hpp; two
//      cells off the y faces share one scan of the union of their blocks, CellGrid::pair_stencil).
//      Collision gone stale: predict i afresh at t.
//   3. Crossing: advance i to the face, move it to the next cell (through a sliding y face: x − δ',
//      v_x − γ̇L), scan only the cells that just became neighbours, keep the earlier of the old and
//      new collision. Crossings through a sliding face rescan everything (the frame jumps).
//   4. Window event: every top-row particle scans the column of image cells that slid in.
//   Correctness: the earliest true collision is always the key of one of its two particles, because
//   whichever of them was predicted last saw the other in its present state, in a neighbour cell.
//   Cost per event: O(1) particles and O(log N) in the tree; window events cost O(N^(2/3)) at a rate
//   of γ̇ n, i.e. O(1) per collision.
//   A scan (the bulk of the work: ~2.4 full scans of ~26 candidates per collision at φ = 0.5) runs in
//   passes, so that each is a simple loop: collect member indices, one cache line per cell (cells
//   off the y faces take a fixed 27-cell stencil through ghost cells, the rest the windows); copy
//   each candidate, moved to now, into contiguous arrays (loads independent of each other); compute
//   every contact time, bringing each candidate to the image its cell was reached through where the
//   cells reach through a box face, then the earliest, both in branch-free loops that vectorise
//   (contact_scan.hpp).
//
// Failure: a collision found at a distance that is not σ (beyond overlap_tolerance, relative) stops
// the run as an overlap; a particle colliding collapse_collisions times in a row, each within
// collapse_window mean free times of the last, stops it as inelastic collapse. (A collapse spread
// over a cluster, which this test may see late, shows as a stopped clock: the shear-box driver
// watches the time per collision, box_state.hpp.) The TC model of Luding
// & McNamara (Granular Matter 1, 113, 1998) is on when tc_duration > 0: a collision is elastic in its
// normal part (e_n → 1) if either particle collided less than tc_duration before; the tangential rule
// is unchanged.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bagnold/core/particles.hpp"
#include "bagnold/core/vec3.hpp"
#include "bagnold/ed/cell_grid.hpp"
#include "bagnold/ed/collision_rule.hpp"
#include "bagnold/ed/contact_scan.hpp"
#include "bagnold/ed/engine_state.hpp"
#include "bagnold/ed/event_tree.hpp"
#include "bagnold/ed/lees_edwards.hpp"

namespace bagnold::ed {

struct EngineParams {
  double length = 10.0;       // box side L [d]
  double e_n = 1.0;           // normal restitution
  double e_t = -1.0;          // tangential restitution: 1 perfectly rough, −1 smooth
  double shear_rate = 0.0;    // γ̇; u_x = γ̇ y
  double diameter = kDiameter;        // σ at t = 0
  double growth_rate = 0.0;           // dσ/dt while packing (Lubachevsky–Stillinger); 0 otherwise
  double final_diameter = kDiameter;  // the largest σ the run reaches: sets the cell width
  double tc_duration = 0.0;           // TC model; 0 = off
  double overlap_tolerance = 1e-9;    // allowed |r_ij/σ − 1| at a collision
  double collapse_window = 1e-9;      // in mean free times
  std::uint32_t collapse_collisions = 200;
};

enum class RunStatus { ok, overlap, inelastic_collapse };

struct CollisionRecord {
  std::int32_t i = 0, j = 0;
  double time = 0.0;
  Vec3 separation;  // r_i − r_j at contact (nearest image)
  CollisionOutcome outcome;
};

// A particle leaving through a sliding y face (direction +1: through y = L, −1: through y = 0).
struct BoundaryCrossing {
  std::int32_t particle = 0;
  int direction = 0;
  double time = 0.0, shift = 0.0;  // shift: δ' at that time
  Vec3 position_before, velocity_before, position_after, velocity_after;
};

class CollisionObserver {
 public:
  virtual ~CollisionObserver() = default;
  virtual void on_collision(const CollisionRecord& record) = 0;
  virtual void on_boundary_crossing(const BoundaryCrossing&) {}
};

class Engine {
 public:
  // Positions are wrapped into the box; velocities are lab-frame (streaming included); spins ω.
  Engine(const EngineParams& params, std::vector<Vec3> positions, std::vector<Vec3> velocities,
         std::vector<Vec3> spins);
  // Continues from a saved state (engine_state.hpp) under the same params; throws
  // std::invalid_argument naming what does not fit together.
  Engine(const EngineParams& params, const EngineState& saved);
  // The state between two calls of run(), to continue from.
  EngineState state() const;

  // Processes events until the total collision count reaches until_collisions or the next event lies
  // beyond until_time (the clock then stops at until_time), or a failure.
  RunStatus run(std::uint64_t until_collisions, double until_time, CollisionObserver* observer = nullptr);

  std::size_t size() const { return kin_.size(); }
  double time() const { return t_; }
  double length() const { return params_.length; }
  double shear_rate() const { return params_.shear_rate; }
  double diameter() const { return params_.diameter + params_.growth_rate * t_; }
  double volume_fraction() const;
  std::uint64_t collisions() const { return stats_.collisions; }
  const EngineStats& stats() const { return stats_; }
  const std::string& failure_message() const { return failure_; }
  const LeesEdwards& lees_edwards() const { return le_; }
  int cells_per_side() const { return grid_.cells_per_side(); }

  // State at the present time. id(i) is the index particle i had at construction (sort_by_cell()
  // renumbers particles).
  Vec3 position(std::size_t i) const { return kin_[i].r + (t_ - kin_[i].t) * kin_[i].v; }
  Vec3 velocity(std::size_t i) const { return kin_[i].v; }
  Vec3 spin(std::size_t i) const { return spin_[i]; }
  std::int32_t id(std::size_t i) const { return id_[i]; }
  // Velocity relative to the streaming flow γ̇ (y − L/2) e_x.
  Vec3 peculiar_velocity(std::size_t i) const;

  // A description of the first pair found closer than σ (1 − overlap_tolerance), "" if none.
  std::string find_overlap();

  // Multiplies every peculiar velocity and spin by factor (packing keeps its temperature this way).
  void rescale_fluctuations(double factor);
  // Renumbers particles in cell order so that neighbours are close in memory; the predictions are
  // kept, so the trajectory is that of an unsorted run.
  void sort_by_cell();

 private:
  struct alignas(64) Kinematics {
    Vec3 r;
    double t;
    Vec3 v;
    std::uint32_t count;
    std::int32_t cell;
  };
  struct Event {
    double collision_time, crossing_time;
    std::int32_t partner;
    std::uint32_t partner_count;
    int crossing;  // 2 × axis + (1 if towards +)
  };

  void advance(std::int32_t i);
  void predict(std::int32_t i);  // afresh: collision and crossing
  // A scan gathers the members of the cells to search into one flat list (collect: one cache line
  // per cell), then copies them, moved to the present time, into contiguous arrays (four at a
  // time: two vector loads per candidate, transposed), then tests them all in one loop that
  // vectorises (contact_scan.hpp). Scans of one list by several particles (window events) copy
  // once. Cells reached through a box face leave the candidates as they are: the test brings them
  // to the nearest image.
  void begin_scan() { candidates_.count = 0, candidates_.current = false; }
  void collect(const CellWindow& w, int x_lo, int x_hi);
  // Cells around an interior cell (CellGrid::stencil and face_stencil): no images, fixed offsets.
  void collect_block(int cell, std::span<const int> offsets);
  void bring_candidates_to_now();
  // Candidates [begin, end) against i; true if i found an earlier collision. reach: the box faces
  // the cells collected reach through.
  bool test_candidates(std::int32_t i, int begin, int end, Images reach);
  template <Images Reach, bool Growing>
  bool test_candidates_with(std::int32_t i, int begin, int end);
  // The faces the 27-cell block of a cell off the y faces reaches through.
  Images block_reach(const std::array<int, 3>& c) const {
    return grid_.interior(c[0], c[1], c[2]) ? Images::none : Images::x_z;
  }
  void predict_crossing(std::int32_t i);
  void predict_pair(std::int32_t i, std::int32_t j);  // both afresh, after their collision
  // Keyed by the earlier event, tagged with the partner if that is a collision (−1: a crossing).
  void schedule(std::int32_t i) {
    const Event& e = event_[i];
    const bool collision = e.collision_time <= e.crossing_time;
    tree_.update(i, collision ? e.collision_time : e.crossing_time, collision ? e.partner : -1);
  }
  void rebuild();  // cells, predictions and tree from the present state
  void allocate_scratch();
  RunStatus collide(std::int32_t i, std::int32_t j, CollisionObserver* observer);
  void cross(std::int32_t i, CollisionObserver* observer);
  void pass_window_event();
  bool collapsing(std::int32_t i);

  EngineParams params_;
  std::vector<Kinematics> kin_;
  std::vector<std::array<int, 3>> coords_;  // cell of each particle as (cx, cy, cz)
  std::vector<Vec3> spin_;
  std::vector<Event> event_;
  std::vector<double> last_collision_;
  std::vector<std::uint32_t> burst_;  // consecutive collisions within the collapse window
  std::vector<std::int32_t> id_;
  CellGrid grid_;
  LeesEdwards le_;
  EventTree tree_;
  static constexpr std::size_t kMostCells = 27 + 19;  // in one scan: a pair stencil (9 windows: 36)
  struct Candidates {  // structure of arrays, for the vector loop
    std::vector<std::int32_t> index;
    std::vector<double> x, y, z, vx, vy, vz;  // at the present time
    int count = 0;
    bool current = false;  // x … vz filled in
    void reserve(std::size_t most) {
      for (auto* a : {&x, &y, &z, &vx, &vy, &vz}) a->resize(most + kLanes - 1);
      index.resize(most + kLanes - 1);
    }
  } candidates_;
  std::vector<double> contact_time_;  // per candidate, from now
  double t_ = 0.0;
  double mean_free_time_;  // Enskog's estimate until N collisions, then measured
  EngineStats stats_;
  std::string failure_;
};

}  // namespace bagnold::ed

// SPDX-License-Identifier: MIT
// The event-driven engine's complete state between two calls of Engine::run(): what a checkpoint
// keeps so that a restart continues the trajectory to the last bit (engine.hpp for the terms).
//
// The calendar is kept, not rebuilt. Predicting afresh would move every particle to the present
// time (r + v (t − t_i) rounds differently from the particle's own time) and compute every contact
// time from there: the events would fall at times a few ulps apart from the uninterrupted run's,
// and equal-time events could change order. So each particle's own time, its predicted collision
// (time, partner, the partner's collision count then) and crossing are stored as they are, and so
// is the order of the members of each cell, which decides the order of candidates in a scan and so
// which of two equal contact times wins. The event tree is a function of its leaves (every node holds
// the winner of its children, ties to the lowest index), so it is rebuilt from the predictions.
#pragma once

#include <cstdint>
#include <vector>

#include "bagnold/core/vec3.hpp"

namespace bagnold::ed {

struct EngineStats {
  std::uint64_t collisions = 0, crossings = 0, stale_events = 0, window_events = 0;
  std::uint64_t time_reversals = 0;    // events found earlier than the clock: must stay 0
  std::uint64_t tc_elastic = 0;        // collisions the TC model made elastic (tc_duration > 0)
  double largest_contact_error = 0.0;  // max |r_ij/σ − 1| over collisions
};

struct EngineState {
  double time = 0.0;
  double mean_free_time = 0.0;  // the collapse test's time scale
  EngineStats stats;
  // Lees–Edwards: the window interval k (lees_edwards.hpp) and the time it began.
  std::int64_t window_interval = 0;
  double window_interval_begin = 0.0;
  // Per particle, in the engine's present order (sort_by_cell() renumbers; id is the index at start).
  std::vector<std::int32_t> id;
  std::vector<Vec3> position;  // at own_time
  std::vector<double> own_time;
  std::vector<Vec3> velocity, spin;
  std::vector<std::uint32_t> collision_count;
  std::vector<std::int32_t> cell;  // the cell's name (cell_grid.hpp)
  std::vector<std::int32_t> slot;  // place among the cell's members
  std::vector<double> collision_time, crossing_time;
  std::vector<std::int32_t> partner;  // −1: no collision predicted
  std::vector<std::uint32_t> partner_count;
  std::vector<std::int32_t> crossing;  // face: 2 × axis + (1 if towards +)
  std::vector<double> last_collision;  // −∞ before the first
  std::vector<std::uint32_t> burst;
};

}  // namespace bagnold::ed

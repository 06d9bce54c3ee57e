// SPDX-License-Identifier: MIT
// Continuing from a saved state is the same as never stopping, to the last bit: the engine from its
// EngineState, and a whole shear-box run stopped at many pauses in a chain (equilibration, every
// averaging sub-block, the boundary between them) against the same run without a stop.
#include <cmath>
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/packing.hpp"
#include "bagnold/ed/shear_box.hpp"

using namespace bagnold;
using namespace bagnold::ed;

namespace {

constexpr double kForever = std::numeric_limits<double>::infinity();

// Bit patterns, so that −0 and 0 differ and infinities compare.
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same(const EngineState& a, const EngineState& b) {
  EXPECT_TRUE(same_bits(std::vector<double>{a.time, a.mean_free_time, a.window_interval_begin,
                                            a.stats.largest_contact_error},
                        {b.time, b.mean_free_time, b.window_interval_begin, b.stats.largest_contact_error}));
  EXPECT_EQ(a.stats.collisions, b.stats.collisions);
  EXPECT_EQ(a.stats.crossings, b.stats.crossings);
  EXPECT_EQ(a.stats.stale_events, b.stats.stale_events);
  EXPECT_EQ(a.stats.window_events, b.stats.window_events);
  EXPECT_EQ(a.stats.tc_elastic, b.stats.tc_elastic);
  EXPECT_EQ(a.window_interval, b.window_interval);
  EXPECT_TRUE(same_bits(a.id, b.id));
  EXPECT_TRUE(same_bits(a.position, b.position));
  EXPECT_TRUE(same_bits(a.own_time, b.own_time));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.spin, b.spin));
  EXPECT_TRUE(same_bits(a.collision_count, b.collision_count));
  EXPECT_TRUE(same_bits(a.cell, b.cell));
  EXPECT_TRUE(same_bits(a.slot, b.slot));
  EXPECT_TRUE(same_bits(a.collision_time, b.collision_time));
  EXPECT_TRUE(same_bits(a.crossing_time, b.crossing_time));
  EXPECT_TRUE(same_bits(a.partner, b.partner));
  EXPECT_TRUE(same_bits(a.partner_count, b.partner_count));
  EXPECT_TRUE(same_bits(a.crossing, b.crossing));
  EXPECT_TRUE(same_bits(a.last_collision, b.last_collision));
  EXPECT_TRUE(same_bits(a.burst, b.burst));
}

EngineParams sheared(double length) {
  EngineParams params;
  params.length = length;
  params.e_n = 0.8;
  params.e_t = 1.0;
  params.shear_rate = 1.0;
  params.tc_duration = 1e-4;
  return params;
}

Engine make_engine(std::size_t n, double phi, std::uint64_t seed) {
  const Packing packing = random_packing(n, phi, seed);
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> v(n), w(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = {g(rng) + packing.positions[i].y - 0.5 * packing.length, g(rng), g(rng)};
    w[i] = Vec3{g(rng), g(rng), g(rng)};
  }
  return Engine(sheared(packing.length), packing.positions, v, w);
}

config::ShearBoxSpec small_box() {
  config::ShearBoxSpec spec;
  spec.count = 200;
  spec.phi = 0.5;
  spec.e_n = 0.8;
  spec.e_t = 1.0;
  spec.shear_rate = 1.0;
  spec.equilibrate_collisions_per_particle = 60;
  spec.collisions_per_particle = 240;
  return spec;
}

void expect_same(const ShearBoxResult& a, const ShearBoxResult& b) {
  EXPECT_EQ(a.flow_state, b.flow_state);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.sim_time, b.sim_time);
  ASSERT_EQ(a.bulk.size(), b.bulk.size());
  for (std::size_t k = 0; k < a.bulk.size(); ++k) {
    EXPECT_EQ(a.bulk[k].first, b.bulk[k].first);
    EXPECT_EQ(a.bulk[k].second.mean, b.bulk[k].second.mean) << a.bulk[k].first;
    EXPECT_EQ(a.bulk[k].second.err, b.bulk[k].second.err) << a.bulk[k].first;
  }
  ASSERT_EQ(a.drifts.size(), b.drifts.size());
  for (std::size_t k = 0; k < a.drifts.size(); ++k) {
    EXPECT_EQ(a.drifts[k].second.slope, b.drifts[k].second.slope) << a.drifts[k].first;
    EXPECT_EQ(a.drifts[k].second.err, b.drifts[k].second.err) << a.drifts[k].first;
  }
  EXPECT_TRUE(same_bits(a.wn_histogram, b.wn_histogram));
  EXPECT_TRUE(same_bits(a.wn_edges, b.wn_edges));
}

}  // namespace

TEST(EngineState, ContinuedEngineFollowsTheSameTrajectoryToTheBit) {
  Engine a = make_engine(300, 0.5, 4);
  ASSERT_EQ(a.run(4000, kForever), RunStatus::ok);
  a.sort_by_cell();  // renumbered, with its predictions kept
  ASSERT_EQ(a.run(6000, kForever), RunStatus::ok);
  ASSERT_EQ(a.run(~0ull, a.time() + 0.013), RunStatus::ok);  // stopped by the clock, between events
  Engine b(sheared(a.length()), a.state());
  expect_same(a.state(), b.state());
  for (std::uint64_t until : {20000ull, 60000ull}) {
    ASSERT_EQ(a.run(until, kForever), RunStatus::ok);
    ASSERT_EQ(b.run(until, kForever), RunStatus::ok);
    expect_same(a.state(), b.state());
  }
  EXPECT_GT(a.stats().window_events, 0u);
}

TEST(EngineState, DamagedStatesAreRefused) {
  Engine a = make_engine(300, 0.5, 5);
  ASSERT_EQ(a.run(2000, kForever), RunStatus::ok);
  const EngineState good = a.state();
  const auto refused = [&](auto change) {
    EngineState s = good;
    change(s);
    EXPECT_THROW(Engine(sheared(a.length()), s), std::invalid_argument);
  };
  refused([](EngineState& s) { s.spin.pop_back(); });
  refused([](EngineState& s) { s.id[3] = s.id[4]; });
  refused([](EngineState& s) { s.cell[0] = -5; });
  refused([](EngineState& s) { s.slot[0] += 7; });
  refused([](EngineState& s) { s.partner[1] = 300; });
  refused([](EngineState& s) { s.crossing[2] = 6; });
  refused([](EngineState& s) { s.position[0].y = std::nan(""); });
  refused([](EngineState& s) { s.position[0].x = -1.0; });
}

TEST(ShearBoxState, AChainOfStopsEndsAsTheRunWithoutOne) {
  const config::ShearBoxSpec spec = small_box();
  EngineState whole_final, cut_final;
  ShearBoxHooks hooks;
  hooks.finished = [&](const StateMaker& state) { whole_final = state().engine; };
  const ShearBoxResult whole = run_shear_box(spec, 3, hooks);
  ASSERT_TRUE(whole.failure_message.empty()) << whole.failure_message;

  // Stops at the first pause past each mark: before the first event, inside equilibration, at its
  // last pause, and across the averaging sub-blocks.
  const std::uint64_t n = spec.count, equilibrated = 60 * n;
  std::vector<std::uint64_t> marks = {0, 5 * n, equilibrated};
  for (std::uint64_t c = equilibrated + 7 * n; c < equilibrated + 240 * n; c += 23 * n) marks.push_back(c);
  std::optional<ShearBoxState> saved;
  std::size_t stops = 0;
  ShearBoxResult cut;
  for (std::size_t mark = 0;; ++mark) {
    ShearBoxHooks part;
    part.pause = [&](std::uint64_t collisions, const StateMaker& state) {
      if (mark >= marks.size() || collisions < marks[mark]) return false;
      saved = state();
      return true;
    };
    part.finished = [&](const StateMaker& state) { cut_final = state().engine; };
    const std::optional<ShearBoxState> from = saved;
    cut = run_shear_box(spec, 3, part, from ? &*from : nullptr);
    if (!cut.stopped) break;
    ++stops;
  }
  EXPECT_EQ(stops, marks.size());
  expect_same(whole, cut);
  expect_same(whole_final, cut_final);
}

TEST(ShearBoxState, AStateOfAnotherSpecIsRefused) {
  config::ShearBoxSpec spec = small_box();
  std::optional<ShearBoxState> saved;
  ShearBoxHooks hooks;
  hooks.pause = [&](std::uint64_t collisions, const StateMaker& state) {
    if (collisions < 1000) return false;
    saved = state();
    return true;
  };
  ASSERT_TRUE(run_shear_box(spec, 3, hooks).stopped);
  spec.count = 300;
  EXPECT_THROW(run_shear_box(spec, 3, {}, &*saved), std::invalid_argument);
  spec.count = 200;
  saved->blocks.emplace_back(1.0);  // blocks in equilibration
  EXPECT_THROW(run_shear_box(spec, 3, {}, &*saved), std::invalid_argument);
}

TEST(ShearBoxState, BlocksSurviveTheFlatArrays) {
  Block b(0.7);
  b.t_begin = 1.5;
  b.t_end = 2.5;
  b.collisions = 12;
  b.virial[4] = -3.25;
  b.dissipated = 0.125;
  b.bonds.add({0.0, 0.6, 0.8});
  b.wn.add(0.3);
  b.wn.add(2.0);
  b.samples = 3;
  b.kinetic[8] = 4.0;
  b.spin_mean = {1.0, -2.0, 3.0};
  b.spin_variance = {0.5, 0.25, 0.125};
  b.kinetic_own[4] = 3.5;
  b.spin_variance_own = {0.25, 0.125, 0.0625};
  const std::vector<Block> back = unpack_blocks(pack_blocks({b, b}));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(same_bits(pack_blocks(back).reals, pack_blocks({b, b}).reals));
  EXPECT_TRUE(same_bits(pack_blocks(back).integers, pack_blocks({b, b}).integers));
  EXPECT_TRUE(same_bits(pack_blocks(back).own, pack_blocks({b, b}).own));
  EXPECT_EQ(back[1].bonds.q6(), b.bonds.q6());
  PackedBlocks cut = pack_blocks({b});
  cut.integers.pop_back();
  EXPECT_THROW(unpack_blocks(cut), std::invalid_argument);
  // A file from before the own-mean sums: the blocks come back, those sums unknown.
  PackedBlocks old = pack_blocks({b});
  old.own.clear();
  const std::vector<Block> older = unpack_blocks(old);
  EXPECT_EQ(older[0].kinetic[8], 4.0);
  EXPECT_TRUE(std::isnan(older[0].kinetic_own[4]) && std::isnan(older[0].spin_variance_own.z));
  old.own.assign(5, 0.0);
  EXPECT_THROW(unpack_blocks(old), std::invalid_argument);
}

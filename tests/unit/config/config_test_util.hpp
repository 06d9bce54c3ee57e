// SPDX-License-Identifier: MIT
// Helpers shared by the config tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "bagnold/config/load.hpp"

namespace bagnold::config::testing {

// The message of the InputError that f throws; a test failure where it throws none.
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

// The message of parse_scene(text, "scene.toml", overrides) failing.
inline std::string scene_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return input_error([&] { parse_scene(text, "scene.toml", overrides); });
}

// Every key and every resolved quantity equal (exactly: equal inputs resolve to equal doubles).
inline void expect_same_scene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.particles.count, b.particles.count);
  EXPECT_EQ(a.box.base_x, b.box.base_x);
  EXPECT_EQ(a.box.base_z, b.box.base_z);
  EXPECT_EQ(a.contact.law, b.contact.law);
  EXPECT_EQ(a.contact.k_n, b.contact.k_n);
  EXPECT_EQ(a.contact.e_n, b.contact.e_n);
  EXPECT_EQ(a.contact.gamma_n, b.contact.gamma_n);
  EXPECT_EQ(a.contact.kt_over_kn, b.contact.kt_over_kn);
  EXPECT_EQ(a.contact.gamma_t, b.contact.gamma_t);
  EXPECT_EQ(a.contact.mu, b.contact.mu);
  EXPECT_EQ(a.chute.angle_deg, b.chute.angle_deg);
  EXPECT_EQ(a.chute.base_layers, b.chute.base_layers);
  EXPECT_EQ(a.chute.initial_temperature, b.chute.initial_temperature);
  EXPECT_EQ(a.run.dt_factor, b.run.dt_factor);
  EXPECT_EQ(a.run.equilibrate_steps, b.run.equilibrate_steps);
  EXPECT_EQ(a.run.steps, b.run.steps);
  EXPECT_EQ(a.run.sample_every, b.run.sample_every);
  EXPECT_EQ(a.run.thermo_every, b.run.thermo_every);
  EXPECT_EQ(a.run.seed, b.run.seed);
  EXPECT_EQ(a.run.initial, b.run.initial);
  EXPECT_EQ(a.run.wall_limit, b.run.wall_limit);
  EXPECT_EQ(a.neighbor.skin, b.neighbor.skin);
  EXPECT_EQ(a.output.dir, b.output.dir);
  EXPECT_EQ(a.output.snapshot_every, b.output.snapshot_every);
  EXPECT_EQ(a.output.checkpoint_every, b.output.checkpoint_every);
  EXPECT_EQ(a.diagnostics.bin_width, b.diagnostics.bin_width);
  EXPECT_EQ(a.diagnostics.bulk, b.diagnostics.bulk);
  EXPECT_EQ(a.diagnostics.stop_at_rel_error, b.diagnostics.stop_at_rel_error);
  EXPECT_EQ(a.parallel.partitioner, b.parallel.partitioner);
  EXPECT_EQ(a.parallel.grid, b.parallel.grid);
  EXPECT_EQ(a.parallel.rebalance_threshold, b.parallel.rebalance_threshold);
  EXPECT_EQ(a.shear_box.phi, b.shear_box.phi);
  EXPECT_EQ(a.shear_box.count, b.shear_box.count);
  EXPECT_EQ(a.shear_box.e_n, b.shear_box.e_n);
  EXPECT_EQ(a.shear_box.e_t, b.shear_box.e_t);
  EXPECT_EQ(a.shear_box.shear_rate, b.shear_box.shear_rate);
  EXPECT_EQ(a.shear_box.collisions_per_particle, b.shear_box.collisions_per_particle);
  EXPECT_EQ(a.shear_box.equilibrate_collisions_per_particle, b.shear_box.equilibrate_collisions_per_particle);
  EXPECT_EQ(a.shear_box.tc_duration, b.shear_box.tc_duration);
  EXPECT_EQ(a.resolved.gamma_n, b.resolved.gamma_n);
  EXPECT_EQ(a.resolved.e_n, b.resolved.e_n);
  EXPECT_EQ(a.resolved.t_c, b.resolved.t_c);
  EXPECT_EQ(a.resolved.dt, b.resolved.dt);
  EXPECT_EQ(a.resolved.k_t, b.resolved.k_t);
  EXPECT_EQ(a.resolved.side, b.resolved.side);
  EXPECT_EQ(a.resolved.image_speed, b.resolved.image_speed);
  EXPECT_EQ(a.resolved.equilibrate_collisions, b.resolved.equilibrate_collisions);
  EXPECT_EQ(a.resolved.collisions, b.resolved.collisions);
}

}  // namespace bagnold::config::testing

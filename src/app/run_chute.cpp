// SPDX-License-Identifier: MIT
#include "run_chute.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "bagnold/contact/registry.hpp"
#include "bagnold/dem/engine.hpp"
#include "bagnold/io/json_file.hpp"
#include "bagnold/setup/chute.hpp"
#include "failure.hpp"
#include "scene_json.hpp"
#include "thermo.hpp"

namespace bagnold::app {

namespace {

// A contact overlapping by more than this fraction of d is a blow-up, not a soft contact.
constexpr double kOverlapLimit = 0.05;

std::size_t flowing_count(const Particles& p) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) n += !p.frozen[i];
  return n;
}

std::string overlap_failure(const config::Scene& scene, const dem::State& s, const dem::Engine& e) {
  const auto& c = e.counters();
  return fmt::format(
      "step {}: particles {} and {} overlap by {:.3f} d (limit {:.2f} d): the time step is too "
      "large or the contact too soft for this flow; reduce run.dt_factor (now {}) or raise "
      "contact.k_n (now {:g})",
      s.step, s.particles.id[c.max_overlap_first], s.particles.id[c.max_overlap_second],
      c.max_overlap, kOverlapLimit, scene.run.dt_factor, scene.contact.k_n);
}

// The first particle whose state is not finite, or -1.
std::int64_t first_non_finite(const Particles& p) {
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double sum = p.position[i].x + p.position[i].y + p.position[i].z + p.velocity[i].x +
                       p.velocity[i].y + p.velocity[i].z + p.spin[i].x + p.spin[i].y + p.spin[i].z;
    if (!std::isfinite(sum)) return static_cast<std::int64_t>(i);
  }
  return -1;
}

}  // namespace

void run_chute(const config::Scene& scene, const std::string& out_dir, int ranks) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(out_dir);
  auto log = [](const std::string& line) { spdlog::info("{}", line); };

  spdlog::info("chute: {} flowing particles, base {} d x {} d, theta = {} deg, {}",
               scene.particles.count, scene.box.base_x, scene.box.base_z, scene.chute.angle_deg,
               contact::law_name(scene));
  dem::State state = setup::pour_chute(scene, log);
  dem::Engine engine(scene, state);
  const std::int64_t total = scene.run.equilibrate_steps + scene.run.steps;
  const std::size_t moving = flowing_count(state.particles);
  const std::int64_t check_every = std::min<std::int64_t>(100, scene.run.thermo_every);

  nlohmann::json summary;
  summary["scene"] = scene_json(scene);
  summary["engine"] = "dem";
  summary["ranks"] = ranks;
  summary["particles"] = moving;
  summary["base_particles"] = state.particles.n_owned - moving;
  summary["flow_state"] = "unknown";

  summary["particle_steps_per_s"] = 0.0;
  auto finish = [&](std::int64_t steps_done) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    summary["steps"] = steps_done;
    summary["wall_s"] = wall;
    const auto& t = engine.timers();
    summary["timers_s"] = {{"pair", t.pair}, {"neighbor", t.neighbor}, {"integrate", t.integrate},
                           {"ghosts", t.ghosts}, {"sampling", t.sampling}};
    summary["rebuilds"] = engine.rebuilds();
    io::write_json_atomic(out_dir + "/summary.json", summary);
  };

  Thermo thermo(total, moving);
  spdlog::info("{}", Thermo::header());
  const auto run_start = std::chrono::steady_clock::now();
  while (state.step < total) {
    engine.step();
    if (engine.counters().max_overlap > kOverlapLimit) {
      const std::string why = overlap_failure(scene, state, engine);
      summary["failure"] = why;
      finish(state.step);
      throw NumericalFailure(why);
    }
    if (state.step % check_every == 0) {
      const std::int64_t bad = first_non_finite(state.particles);
      if (bad >= 0) {
        const std::string why = fmt::format(
            "step {}: particle {} has a non-finite position or velocity: the integration blew up; "
            "reduce run.dt_factor (now {})",
            state.step, state.particles.id[static_cast<std::size_t>(bad)], scene.run.dt_factor);
        summary["failure"] = why;
        finish(state.step);
        throw NumericalFailure(why);
      }
    }
    if (state.step % scene.run.thermo_every == 0 || state.step == total) {
      spdlog::info("{}", thermo.line(state.step, state.time, state.particles, engine.counters().max_overlap));
      engine.reset_counters();
    }
  }
  const double loop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
  // Throughput of the time stepping itself (the pour and the output are in wall_s).
  summary["particle_steps_per_s"] = loop_s > 0 ? total * static_cast<double>(moving) / loop_s : 0.0;
  finish(state.step);
  spdlog::info("done: {} steps of {} particles in {:.1f} s of stepping ({:.3e} particle-steps/s); "
               "{} Verlet rebuilds; summary in {}/summary.json",
               total, moving, loop_s, summary["particle_steps_per_s"].get<double>(),
               engine.rebuilds(), out_dir);
}

}  // namespace bagnold::app

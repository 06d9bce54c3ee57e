// SPDX-License-Identifier: MIT
// A chute run: start state -> [equilibrate] -> production sampled every sample_every steps in
// equal blocks -> summary.json, profiles.h5, checkpoint.h5. Checkpoints at output.checkpoint_every
// and whenever the run is told to stop (signal, wall limit) so that --restart continues it.
#include "run_chute.hpp"

#include <mpi.h>

#include <chrono>
#include <filesystem>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "bagnold/config/load.hpp"
#include "bagnold/contact/registry.hpp"
#include "bagnold/dem/engine.hpp"
#include "bagnold/dem/guards.hpp"
#include "bagnold/diagnostics/bins.hpp"
#include "bagnold/diagnostics/bulk.hpp"
#include "bagnold/diagnostics/chute_statistics.hpp"
#include "bagnold/diagnostics/flow_state.hpp"
#include "bagnold/diagnostics/profile_file.hpp"
#include "bagnold/io/json_file.hpp"
#include "scene_json.hpp"
#include "start_state.hpp"
#include "state_checkpoint.hpp"
#include "stop_request.hpp"
#include "thermo.hpp"

namespace bagnold::app {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::size_t flowing_count(const Particles& p) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) n += !p.frozen[i];
  return n;
}

void sum_all(std::vector<double>& v) {
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

bool any_rank(bool flag) {
  int local = flag ? 1 : 0, global = 0;
  MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return global != 0;
}

}  // namespace

void run_chute(const config::Scene& scene, const RunOptions& options) {
  const auto wall_start = Clock::now();
  spdlog::info("chute: {} flowing particles, base {} d x {} d, theta = {} deg, {}", scene.particles.count,
               scene.box.base_x, scene.box.base_z, scene.chute.angle_deg, contact::law_name(scene));
  StartState start = start_state(scene, options.restart);  // checks every input: nothing written yet
  dem::State& state = start.state;
  const std::string& out = options.out_dir;
  std::filesystem::create_directories(out);
  spdlog::info("start: {} at step {}", start.origin, state.step);

  dem::Engine engine(scene, state);
  diagnostics::ChuteStatistics stats(scene, diagnostics::chute_bins(scene, diagnostics::base_top(state.particles)));
  if (!start.statistics.empty() && !stats.unpack(start.statistics))
    throw config::InputError(options.restart + ": its statistics do not fit this scene's bins");

  const std::int64_t total = scene.run.equilibrate_steps + scene.run.steps;
  const std::size_t moving = flowing_count(state.particles);
  const std::int64_t check_every = std::min<std::int64_t>(100, scene.run.thermo_every);
  // Production blocks for the error bars: 4 (the paper); 16 when the run may stop early on
  // converged statistics, checked at each block end from the 4th on.
  const double stop_rel = scene.diagnostics.stop_at_rel_error;
  const std::int64_t block_steps = std::max<std::int64_t>(1, scene.run.steps / (stop_rel > 0 ? 16 : 4));

  nlohmann::json summary;
  summary["scene"] = scene_json(scene);
  summary["engine"] = "dem";
  summary["ranks"] = options.ranks;
  summary["particles"] = moving;
  summary["base_particles"] = state.particles.n_owned - moving;
  summary["start"] = start.origin;
  summary["flow_state"] = "unknown";
  summary["particle_steps_per_s"] = 0.0;

  const std::int64_t first_step = state.step;
  const auto loop_start = Clock::now();
  auto write_summary = [&] {
    const double loop_s = seconds_since(loop_start);
    summary["steps"] = state.step;
    summary["wall_s"] = seconds_since(wall_start);
    // Throughput of the stepping itself; the pour and the output are in wall_s.
    summary["particle_steps_per_s"] = loop_s > 0 ? (state.step - first_step) * static_cast<double>(moving) / loop_s : 0.0;
    const auto& t = engine.timers();
    summary["timers_s"] = {{"pair", t.pair},     {"neighbor", t.neighbor}, {"integrate", t.integrate},
                           {"ghosts", t.ghosts}, {"sampling", t.sampling}};
    summary["rebuilds"] = engine.rebuilds();
    if (stats.samples() > 0) {
      const diagnostics::Reduced reduced = stats.reduce(sum_all);
      summary["bulk"] = diagnostics::bulk_json(reduced);
      summary["diagnostics"] = diagnostics::sampling_json(reduced);
      const auto verdict = diagnostics::flow_state_test(reduced);
      summary["flow_state"] = verdict.verdict;
      summary["flow_state_test"] = diagnostics::flow_state_json(verdict);
      io::write_profiles(out + "/profiles.h5", diagnostics::profile_file(reduced, config::to_toml(scene)));
    }
    io::write_json_atomic(out + "/summary.json", summary);
  };
  auto write_checkpoint = [&] {
    engine.store();
    io::write_checkpoint(out + "/checkpoint.h5", to_checkpoint(scene, state, stats.pack()));
  };

  const StopRequest stop_request(scene.run.wall_limit);
  Thermo thermo(total, moving);
  spdlog::info("{}", Thermo::header());
  while (state.step < total) {
    const std::int64_t production_step = state.step + 1 - scene.run.equilibrate_steps;
    const bool sample = production_step > 0 && production_step % scene.run.sample_every == 0;
    try {
      if (sample) {
        stats.begin_sample(state);
        engine.step(&stats);
        stats.end_sample(state);
      } else {
        engine.step();
      }
      dem::check_overlap(scene, state, engine.counters());
      if (state.step % check_every == 0) dem::check_finite(scene, state);
    } catch (const dem::NumericalFailure& e) {
      // The diagnosis and the state before the blow-up can no longer be told apart from what
      // follows; what the run has so far is the summary up to here.
      summary["failure"] = e.what();
      write_summary();
      throw;
    }
    if (production_step > 0 && production_step % block_steps == 0 && stats.samples() > 0) {
      stats.close_block();
      if (stop_rel > 0 && stats.closed_blocks() >= 4 && diagnostics::converged(stats.reduce(sum_all), stop_rel)) {
        spdlog::info("statistics converged to {} relative error after {} production steps", stop_rel, production_step);
        summary["stopped_converged"] = true;
        break;
      }
    }
    if (state.step % scene.run.thermo_every == 0 || state.step == total) {
      spdlog::info("{}", thermo.line(state.step, state.time, state.particles, engine.counters().max_overlap));
      engine.reset_counters();
    }
    if (scene.output.checkpoint_every > 0 && state.step % scene.output.checkpoint_every == 0) write_checkpoint();
    if (state.step % check_every == 0) {
      const std::string reason = stop_request.poll(any_rank);
      if (!reason.empty()) {
        write_checkpoint();
        write_summary();
        spdlog::info("stopped at step {} of {} ({}); checkpoint in {}/checkpoint.h5. Continue with:\n"
                     "  bagnold run {} --out {} --restart {}/checkpoint.h5",
                     state.step, total, reason, out, scene.source, out, out);
        return;
      }
    }
  }
  write_checkpoint();
  write_summary();
  spdlog::info("done: {} steps of {} particles ({:.3e} particle-steps/s), {} Verlet rebuilds, flow {}; "
               "results in {}/",
               state.step, moving, summary["particle_steps_per_s"].get<double>(), engine.rebuilds(),
               summary["flow_state"].get<std::string>(), out);
}

}  // namespace bagnold::app

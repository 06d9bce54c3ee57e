// SPDX-License-Identifier: MIT
// A chute run: start state -> [equilibrate] -> production sampled every sample_every steps in
// equal blocks -> summary.json, profiles.h5, checkpoint.h5. Checkpoints at output.checkpoint_every
// and whenever the run is told to stop (signal, wall limit) so that --restart continues it.
// Every rank runs this with its own particles; rank 0 writes the files, and every decision to
// stop (failure, convergence, a signal) is taken by all ranks together.
#include "run_chute.hpp"

#include <chrono>
#include <filesystem>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "bagnold/config/load.hpp"
#include "bagnold/contact/registry.hpp"
#include "bagnold/dem/engine.hpp"
#include "bagnold/dem/guards.hpp"
#include "bagnold/dem/pair_loop.hpp"
#include "bagnold/diagnostics/bins.hpp"
#include "bagnold/diagnostics/bulk.hpp"
#include "bagnold/diagnostics/chute_statistics.hpp"
#include "bagnold/diagnostics/energy_balance.hpp"
#include "bagnold/diagnostics/flow_state.hpp"
#include "bagnold/diagnostics/profile_file.hpp"
#include "bagnold/io/json_file.hpp"
#include "bagnold/io/snapshot_file.hpp"
#include "bagnold/parallel/communicator.hpp"
#include "bagnold/setup/chute.hpp"
#include "block_regroup.hpp"
#include "escape_check.hpp"
#include "scene_json.hpp"
#include "start_state.hpp"
#include "state_checkpoint.hpp"
#include "stop_request.hpp"
#include "warnings.hpp"
#include "thermo.hpp"

namespace bagnold::app {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::uint64_t flowing_count(const Particles& p) {
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) n += !p.frozen[i];
  return n;
}

// Runs a numerical check on every rank; if it fails on any, all throw the first rank's message.
template <class Check>
void check_on_all(const parallel::Communicator& comm, Check&& check) {
  std::string failure;
  try {
    check();
  } catch (const dem::NumericalFailure& e) {
    failure = e.what();
  }
  failure = comm.first_message(failure);
  if (!failure.empty()) throw dem::NumericalFailure(failure);
}

}  // namespace

void run_chute(const config::Scene& scene, const RunOptions& options) {
  const auto wall_start = Clock::now();
  const StopRequest stop_request(scene.run.wall_limit);  // the wall limit counts from here
  spdlog::info("chute: {} flowing particles, base {} d x {} d, theta = {} deg, {}", scene.particles.count,
               scene.box.base_x, scene.box.base_z, scene.chute.angle_deg, contact::law_name(scene));
  const dem::KernelChoice& kernel = dem::kernel();  // a BAGNOLD_KERNEL it cannot run stops it here
  spdlog::info("pair loop: the {} kernel ({})", kernel.kernel->name, kernel.reason);
  parallel::Communicator comm = parallel::Communicator::world();
  const auto grid = scene.parallel.grid;
  if (scene.parallel.partitioner == config::Partitioner::grid && grid[0] * grid[1] > 0 &&
      grid[0] * grid[1] != comm.size())
    throw config::InputError(scene.source + ": parallel.grid = [" + std::to_string(grid[0]) + ", " +
                             std::to_string(grid[1]) + "] needs " + std::to_string(grid[0] * grid[1]) +
                             " ranks, the run has " + std::to_string(comm.size()));
  // Every input is checked before anything is written. A signal during the pour gives it up: the
  // run has no state yet, and the same command starts it again.
  const setup::ShouldStop should_stop = [&comm] { return comm.any(stop_signal() != 0); };
  StartState start;
  try {
    start = start_state(scene, options.restart, options.restart_file, comm, should_stop);
  } catch (const setup::PourStopped& e) {
    spdlog::info("stopped during the pour ({}; {}): there is no state to save yet, nothing was written; "
                 "run the same command again to start anew",
                 signal_name(stop_signal()), e.what());
    return;
  }
  print_warnings(scene, comm.rank());
  const dem::IntegrationCheck integration = dem::integration_check(scene);
  print_integration_warning(integration, comm.rank());
  keep_rank_share(start, comm);
  dem::State& state = start.state;
  const std::string& out = options.out_dir;
  if (comm.rank() == 0) std::filesystem::create_directories(out);
  spdlog::info("start: {} at step {} on {} rank{}", start.origin, state.step, comm.size(), comm.size() > 1 ? "s" : "");

  dem::Engine engine(scene, state, comm);
  if (start.layout.ownership) engine.adopt_ownership(*start.layout.ownership);
  // Every rank bins from the same origin: the top of the whole base.
  const double base_top = comm.max(diagnostics::base_top(state.particles));
  diagnostics::ChuteStatistics stats(scene, diagnostics::chute_bins(scene, base_top));
  const std::size_t statistics_block = diagnostics::BinSums(stats.bins().count).values().size();
  const diagnostics::SumAll sum_all = [&comm](std::vector<double>& v) { comm.sum(v); };

  const std::int64_t total = scene.run.equilibrate_steps + scene.run.steps;
  const std::uint64_t moving = comm.sum(flowing_count(state.particles));
  const std::uint64_t all_particles = comm.sum(static_cast<std::uint64_t>(state.particles.n_owned));
  const std::int64_t check_every = std::min<std::int64_t>(100, scene.run.thermo_every);
  // Production blocks for the error bars: 4 (the paper); 16 when the run may stop early on
  // converged statistics, checked at each block end from the 4th on.
  const double stop_rel = scene.diagnostics.stop_at_rel_error;
  const std::int64_t block_steps = std::max<std::int64_t>(1, scene.run.steps / (stop_rel > 0 ? 16 : 4));
  if (!start.record.reals.empty()) {
    std::size_t widened = 0;  // the older layout's sums per bin
    for (const char* key : {"statistics", "statistics_by_rank"}) {
      const auto sums = start.record.reals.find(key);
      if (sums != start.record.reals.end())
        widened = std::max(widened, diagnostics::widen_packed_statistics(sums->second, stats.bins().count));
    }
    if (widened == diagnostics::field::own_mean)
      spdlog::warn("{}: written before the own-mean temperature sums; T_own and T_star_own stay null for this run, "
                   "and the spin_flux and torque profiles NaN", options.restart);
    else if (widened)
      spdlog::warn("{}: written before the spin balance sums; the spin_flux and torque profiles stay NaN for this run",
                   options.restart);
    std::vector<double> mine = restored_statistics(start.record, statistics_block, comm.rank(), comm.size());
    // A restart whose run.steps changed regroups the blocks closed so far (block_regroup.hpp).
    const auto stored_block = start.record.integers.find("block_steps");
    if (stored_block != start.record.integers.end() && stored_block->second.size() == 1) {
      const auto old_block = static_cast<std::int64_t>(stored_block->second[0]);
      const std::string problem = regroup_blocks(mine, statistics_block, old_block, block_steps,
                                                 state.step - scene.run.equilibrate_steps, scene.run.sample_every);
      if (!problem.empty())
        throw config::InputError(scene.source + ": run.steps: " + std::to_string(scene.run.steps) +
                                 " does not continue " + options.restart + ": " + problem +
                                 "; choose a multiple of the run.steps the checkpoint was written with");
    }
    if (!stats.unpack(mine)) throw config::InputError(options.restart + ": its statistics do not fit this scene's bins");
  }
  const EscapeBounds escape = escape_bounds(scene, base_top);
  check_on_all(comm, [&] { check_escape(scene, state, escape, true); });

  nlohmann::json summary;
  summary["scene"] = scene_json(scene);
  summary["engine"] = "dem";
  summary["kernel"] = kernel.kernel->name;
  summary["ranks"] = options.ranks;
  summary["particles"] = moving;
  summary["base_particles"] = all_particles - moving;
  summary["start"] = start.run_origin;  // a restart continues the run: it began as its first part did
  summary["integration"] = dem::integration_json(integration);
  summary["flow_state"] = "unknown";
  summary["particle_steps_per_s"] = 0.0;

  const std::int64_t first_step = state.step;
  const auto stored_rebuilds = start.record.integers.find("rebuilds");
  const std::uint64_t rebuilds_before =
      stored_rebuilds != start.record.integers.end() && stored_rebuilds->second.size() == 1 ? stored_rebuilds->second[0] : 0;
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
    summary["rebuilds"] = rebuilds_before + engine.rebuilds();
    if (stats.samples() > 0) {
      const diagnostics::Reduced reduced = stats.reduce(sum_all);
      summary["error_convention"] = diagnostics::kErrorConvention;
      summary["bulk"] = diagnostics::bulk_json(reduced);
      summary["energy_balance"] = diagnostics::energy_balance_json(reduced);
      summary["force_variants"] = diagnostics::force_variants_json(reduced);
      summary["diagnostics"] = diagnostics::sampling_json(reduced);
      const auto verdict = diagnostics::flow_state_test(reduced);
      summary["flow_state"] = verdict.verdict;
      summary["drifts"] = diagnostics::drifts_json(verdict);
      // Collective (MPI-IO): every rank passes the same reduced profiles.
      io::write_profiles(out + "/profiles.h5", diagnostics::profile_file(reduced, config::to_toml(scene)));
    }
    if (comm.rank() == 0) io::write_json_atomic(out + "/summary.json", summary);
  };
  std::int64_t checkpoint_step = -1;  // the step of the last checkpoint this run wrote
  // finished: the run has done all it was asked; a new run into this folder then replaces
  // results, not unfinished work (output_dir.hpp).
  auto write_checkpoint = [&](bool finished) {
    checkpoint_step = state.step;
    engine.store();
    io::CheckpointData data = rank_checkpoint(scene, state, stats.pack(), statistics_block,
                                              engine.has_ownership() ? &engine.ownership() : nullptr, comm);
    data.attributes["overrides"] = overrides_text(options.overrides);
    data.attributes["launch"] = options.launch;
    data.attributes["continue"] = continue_command(scene, options);
    data.attributes["origin"] = start.run_origin;
    data.attributes["progress"] = "step " + std::to_string(state.step) + " of " + std::to_string(total);
    data.attributes["finished"] = finished ? "1" : "0";
    data.integers["block_steps"] = {static_cast<std::uint64_t>(block_steps)};
    data.integers["rebuilds"] = {rebuilds_before + engine.rebuilds()};
    io::write_checkpoint(out + "/checkpoint.h5", data, MPI_COMM_WORLD);  // collective
  };
  // A signal or the wall limit: checkpoint, summary, and the command that continues.
  auto stop_here = [&](const std::string& reason) {
    if (checkpoint_step != state.step) write_checkpoint(false);
    write_summary();
    spdlog::info("stopped at step {} of {} ({}); checkpoint in {}/checkpoint.h5, with the run's {} --set "
                 "override{}. Continue with:\n  {}",
                 state.step, total, reason, out, options.overrides.size(), options.overrides.size() == 1 ? "" : "s",
                 continue_command(scene, options));
  };
  // Snapshots: every rank writes its own particles' rows (row = id) into one file, collectively.
  auto write_snapshot = [&] {
    const Particles& p = state.particles;
    io::SnapshotFrame frame;
    frame.step = state.step;
    frame.time = state.time;
    std::uint64_t rows = 0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      frame.id.push_back(p.id[i]);
      frame.position.insert(frame.position.end(), {p.position[i].x, p.position[i].y, p.position[i].z});
      frame.velocity.insert(frame.velocity.end(), {p.velocity[i].x, p.velocity[i].y, p.velocity[i].z});
      frame.spin.insert(frame.spin.end(), {p.spin[i].x, p.spin[i].y, p.spin[i].z});
      frame.frozen.push_back(p.frozen[i]);
      rows = std::max<std::uint64_t>(rows, p.id[i] + 1);
    }
    frame.total = comm.max(rows);
    frame.diameter = kDiameter;
    frame.attributes = {{"units", "d = m = g = 1: lengths in d, masses in m, times in sqrt(d/g); box_x, box_z "
                                  "the periodic lengths"},
                        {"frame", "x flow (down the incline), y normal to the base, z vorticity (across the flow); "
                                  "periodic in x and z"},
                        {"base_top_is", "highest frozen-particle centre + d/2: where profiles.h5's y starts"}};
    frame.numbers = {{"box_x", {state.box.lx}}, {"box_z", {state.box.lz}}, {"base_top", {base_top}}};
    io::append_snapshot(out + "/snapshots.h5", out + "/snapshots.xmf", frame);
  };
  const std::int64_t snapshot_every = scene.output.snapshot_every;
  if (snapshot_every > 0 && state.step % snapshot_every == 0) write_snapshot();
  Thermo thermo(total, moving, state.step);
  // Progress line values over all ranks.
  auto progress = [&] {
    const Particles& p = state.particles;
    const auto local = static_cast<double>(flowing_count(p));
    const double n = std::max(1.0, static_cast<double>(moving));
    const double ke = comm.sum(setup::kinetic_energy_per_particle(p) * local) / n;
    const double u = comm.sum(mean_flow_velocity(p) * local) / n;
    return thermo.line(state.step, state.time, ke, u, comm.max(engine.counters().max_overlap));
  };

  // A signal during start-up: the start state is a state of the run, saved as step 0 would be.
  if (const std::string reason = stop_request.poll([&comm](bool flag) { return comm.any(flag); }); !reason.empty()) {
    stop_here(reason);
    return;
  }
  spdlog::info("{}", Thermo::header());
  while (state.step < total) {
    const std::int64_t production_step = state.step + 1 - scene.run.equilibrate_steps;
    const bool sample = production_step > 0 && production_step % scene.run.sample_every == 0;
    try {
      if (sample) {
        stats.begin_sample(state);
        engine.step(&stats);
        stats.end_sample(state);
        stats.merge_sample(sum_all);
      } else {
        engine.step();
      }
      check_on_all(comm, [&] {
        dem::check_overlap(scene, state, engine.counters());
        check_escape(scene, state, escape, false);
      });
      if (state.step % check_every == 0) check_on_all(comm, [&] { dem::check_finite(scene, state); });
    } catch (const dem::NumericalFailure& e) {
      // The diagnosis and the state before the blow-up can no longer be told apart from what
      // follows; what the run has so far is the summary up to here, and its last checkpoint.
      std::string failure = e.what();
      if (checkpoint_step >= 0)
        failure += "; the state at step " + std::to_string(checkpoint_step) + " is in " + out +
                   "/checkpoint.h5: go on from it with --set run.initial=\"" + out + "/checkpoint.h5\"";
      summary["failure"] = failure;
      write_summary();
      throw dem::NumericalFailure(failure);
    }
    if (production_step > 0 && production_step % block_steps == 0 && stats.samples() > 0) {
      stats.close_block();
      if (stop_rel > 0 && stats.closed_blocks() >= 4 &&
          comm.any(diagnostics::converged(stats.reduce(sum_all), stop_rel))) {
        spdlog::info("statistics converged to {} relative error after {} production steps", stop_rel, production_step);
        summary["stopped_converged"] = true;
        break;
      }
    }
    if (state.step % scene.run.thermo_every == 0 || state.step == total) {
      spdlog::info("{}", progress());
      engine.reset_counters();
    }
    if (scene.output.checkpoint_every > 0 && state.step % scene.output.checkpoint_every == 0 && state.step < total)
      write_checkpoint(false);
    if (snapshot_every > 0 && state.step % snapshot_every == 0) write_snapshot();
    if (state.step % check_every == 0) {
      const std::string reason = stop_request.poll([&comm](bool flag) { return comm.any(flag); });
      if (!reason.empty() && state.step < total) {
        stop_here(reason);
        return;
      }
    }
  }
  write_checkpoint(true);
  write_summary();
  spdlog::info("done: {} steps of {} particles ({:.3e} particle-steps/s), {} Verlet rebuilds, flow {}; "
               "results in {}/",
               state.step, moving, summary["particle_steps_per_s"].get<double>(), engine.rebuilds(),
               summary["flow_state"].get<std::string>(), out);
}

}  // namespace bagnold::app

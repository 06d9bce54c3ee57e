// SPDX-License-Identifier: MIT
// bagnold: command line (DESIGN.md "Command line"). Exit codes: 0 success, 2 bad input (nothing
// written), 3 numerical failure detected (state and diagnosis saved), 1 anything else.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <mpi.h>
#include <spdlog/spdlog.h>

#include "bagnold/config/load.hpp"
#include "bagnold/dem/guards.hpp"
#include "bagnold/io/checkpoint_file.hpp"
#include "bagnold/parallel/communicator.hpp"
#include "advise.hpp"
#include "launch.hpp"
#include "output_dir.hpp"
#include "resources.hpp"
#include "run_chute.hpp"
#include "run_shear_box.hpp"
#include "state_checkpoint.hpp"
#include "stop_request.hpp"
#include "version.hpp"
#include "warnings.hpp"

namespace {

struct MpiSession {
  MpiSession(int& argc, char**& argv) { MPI_Init(&argc, &argv); }
  ~MpiSession() { MPI_Finalize(); }
  int rank() const { int r = 0; MPI_Comm_rank(MPI_COMM_WORLD, &r); return r; }
  int size() const { int s = 0; MPI_Comm_size(MPI_COMM_WORLD, &s); return s; }
};

// Input and numerical errors are found by every rank alike (each reads the same scene and
// checkpoint; numerical checks agree across ranks): rank 0 reports them.
int fail(const MpiSession& mpi, int code, const std::string& line) {
  if (mpi.rank() == 0) std::cerr << "bagnold: " << line << '\n';
  return code;
}

// The --set overrides a checkpoint's run was given, one per line.
std::vector<std::string> stored_overrides(const bagnold::io::CheckpointData& data) {
  std::vector<std::string> out;
  const auto it = data.attributes.find("overrides");
  if (it == data.attributes.end()) return out;
  std::size_t at = 0;
  while (at < it->second.size()) {
    const std::size_t end = std::min(it->second.find('\n', at), it->second.size());
    if (end > at) out.push_back(it->second.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

// Ranks on this node: Open MPI says so; without it, assume all of them.
int local_ranks(const MpiSession& mpi) {
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  const int n = local ? std::atoi(local) : 0;
  return n > 0 ? n : mpi.size();
}

}  // namespace

int main(int argc, char** argv) {
  // First of all: a signal during start-up must not kill the run (stop_request.hpp).
  bagnold::app::install_stop_signals();
  const std::string launcher = bagnold::app::detect_launcher();
  MpiSession mpi(argc, argv);
  if (mpi.rank() != 0) spdlog::set_level(spdlog::level::err);
  spdlog::set_pattern("%v");

  CLI::App app{"bagnold: DEM chute flow and event-driven hard-sphere shear"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "print the versions of bagnold and its libraries");

  std::string scene_path, out_dir, restart;
  std::vector<std::string> overrides;
  bool overwrite = false;
  auto* run = app.add_subcommand("run", "run a scene");
  run->add_option("scene", scene_path, "scene file (TOML)")->required();
  run->add_option("--set", overrides, "override a scene key: key.path=value")->take_all();
  run->add_option("--out", out_dir, "output directory (default: output.dir of the scene)");
  run->add_option("--restart", restart, "continue from DIR/checkpoint.h5 (its --set overrides apply first)");
  run->add_flag("--overwrite", overwrite, "start anew in an output folder that holds another run's files");
  auto* check = app.add_subcommand("check", "validate a scene and print it resolved");
  check->add_option("scene", scene_path, "scene file (TOML)")->required();
  check->add_option("--set", overrides, "override a scene key: key.path=value")->take_all();
  double tolerance = 0.05;
  std::string table_path;
  auto* advise = app.add_subcommand("advise", "cheapest stiffness and time step for each observable of a chute scene");
  advise->add_option("scene", scene_path, "scene file (TOML)")->required();
  advise->add_option("--set", overrides, "override a scene key: key.path=value")->take_all();
  advise->add_option("--tolerance", tolerance, "largest relative deviation from the hard-particle limit (default 0.05)")
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            // CLI::Range lets NaN through (every comparison with it is false).
            double v = 0.0;
            std::size_t used = 0;
            try {
              v = std::stod(text, &used);
            } catch (const std::exception&) {
              used = 0;
            }
            if (used == text.size() && v >= 1e-4 && v < 1.0) return {};
            return "expected a relative deviation in [0.0001, 1), got " + text;
          },
          "in [0.0001, 1)"));
  advise->add_option("--table", table_path, "speed-accuracy table (postproc/speed_accuracy.py; default: the shipped one)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(mpi, 2, e.what());
  }
  if (show_version) {
    if (mpi.rank() == 0) std::cout << bagnold::app::version_text();
    return 0;
  }
  if (!*run && !*check && !*advise) {
    std::cout << app.help();
    return 2;
  }

  try {
    // A restart takes the overrides its run was given, then those of this command line.
    // Opened and verified by all ranks together (each its share of the file), once.
    std::optional<bagnold::io::CheckpointReader> checkpoint;
    if (*run && !restart.empty()) {
      checkpoint.emplace(restart, MPI_COMM_WORLD);  // BadCheckpoint: exit 2
      bagnold::io::CheckpointData head;
      head.attributes = checkpoint->attributes();
      // The kinds first: the stored overrides of another kind's run name keys this scene does not read.
      bagnold::app::refuse_other_kind(bagnold::config::load_scene(scene_path, overrides), head, restart);
      overrides = bagnold::app::merge_overrides(stored_overrides(head), overrides);
    }
    const auto scene = bagnold::config::load_scene(scene_path, overrides);
    if (*advise) {
      const auto table = bagnold::app::read_speed_accuracy(table_path);
      if (mpi.rank() == 0) bagnold::app::advise(scene, table, tolerance, std::cout);
      return 0;
    }
    bagnold::app::refuse_if_too_big(scene, mpi.size(), local_ranks(mpi), bagnold::app::available_memory());
    if (*check) {
      bagnold::app::print_warnings(scene, mpi.rank());
      if (mpi.rank() == 0) std::cout << bagnold::config::to_toml(scene);
      return 0;
    }
    const std::string out = out_dir.empty() ? scene.output.dir : out_dir;
    const bagnold::app::OutputClaim claim(out, {!restart.empty(), overwrite}, bagnold::parallel::Communicator::world());
    bagnold::app::RunOptions options;
    options.out_dir = out;
    options.restart = restart;
    options.ranks = mpi.size();
    options.restart_file = checkpoint ? &*checkpoint : nullptr;
    options.overrides = overrides;
    options.scene_path = scene_path;
    options.launch = bagnold::app::launch_command(launcher, mpi.size());
    options.binary = argc > 0 ? argv[0] : "bagnold";
    if (scene.kind == bagnold::config::SceneKind::shear_box) {
      // The event-driven engine is serial: rank 0 runs the box, the other ranks have nothing to do.
      if (mpi.rank() != 0) return 0;
      return bagnold::app::run_shear_box(scene, options);
    }
    bagnold::app::run_chute(scene, options);
    return 0;
  } catch (const bagnold::config::InputError& e) {
    return fail(mpi, 2, e.what());
  } catch (const bagnold::io::BadCheckpoint& e) {
    return fail(mpi, 2, e.what());
  } catch (const bagnold::dem::NumericalFailure& e) {
    return fail(mpi, 3, e.what());
  } catch (const std::exception& e) {
    // Possibly this rank's alone (a file rank 0 could not write): the others cannot be told
    // and would wait for it, so the whole job ends.
    std::cerr << "bagnold: " << e.what() << '\n';
    if (mpi.size() > 1) MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
}

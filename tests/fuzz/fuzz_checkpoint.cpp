// SPDX-License-Identifier: MIT
// Fuzz target: any bytes as a checkpoint file, taken as far as a run takes it before stepping:
// the file, each rank's share of it on one and two ranks, the particle state, the rank layout,
// the scene it carries and its statistics; for a shear box's, its state and the engine continued
// from it.
// Everything must be accepted or refused with BadCheckpoint / InputError; nothing may crash.
// With BAGNOLD_FUZZ_SEAL=1 in the environment each input is given a valid header first, so that
// mutations get past the checksum into HDF5 and into the validation behind it.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>

#include "../../src/app/shear_box_checkpoint.hpp"
#include "../../src/app/state_checkpoint.hpp"
#include "bagnold/ed/shear_box.hpp"
#include "bagnold/config/load.hpp"
#include "bagnold/diagnostics/bins.hpp"
#include "bagnold/diagnostics/chute_statistics.hpp"
#include "bagnold/io/checkpoint_file.hpp"

namespace {

// A shear box's: the state, and the engine built from it under the scene it carries.
void load_shear_box_as_a_run_would(const bagnold::io::CheckpointData& data, const std::string& path) {
  using namespace bagnold;
  const ed::ShearBoxState state = app::shear_box_state_from_checkpoint(data, path);
  const auto scene_text = data.attributes.find("scene");
  if (scene_text == data.attributes.end()) return;
  const config::Scene scene = config::parse_scene(scene_text->second, path);
  try {
    (void)ed::continued_engine(scene.shear_box, state);
  } catch (const std::invalid_argument&) {  // a run refuses it as a BadCheckpoint
  }
}

void load_as_a_run_would(const std::string& path) {
  using namespace bagnold;
  const io::CheckpointReader file(path, MPI_COMM_SELF);
  io::CheckpointData head;
  head.attributes = file.attributes();
  if (app::checkpoint_kind(head) == "shear_box") return load_shear_box_as_a_run_would(file.read_all(), path);
  // A restart's shares: on one rank, and on two (slabs of the arrays and of the contact book).
  for (const auto& [rank, ranks] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
    const app::RankShare share = app::read_rank_share(file, rank, ranks);
    (void)app::state_from_checkpoint(share.data, path);
    (void)app::layout_from_checkpoint(share.data, share.particles, path);
  }
  // run.initial reads it whole; the statistics as a restart's scene bins them.
  const io::CheckpointData data = file.read_all();
  const dem::State state = app::state_from_checkpoint(data, path);
  const auto scene_text = data.attributes.find("scene");
  const auto statistics = data.reals.find("statistics");
  if (scene_text == data.attributes.end() || statistics == data.reals.end()) return;
  const config::Scene scene = config::parse_scene(scene_text->second, path);
  if (scene.kind != config::SceneKind::chute || state.particles.n_owned == 0) return;
  diagnostics::ChuteStatistics stats(scene, diagnostics::chute_bins(scene, diagnostics::base_top(state.particles)));
  (void)stats.unpack(statistics->second);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One scratch file per process, removed at exit.
  static const struct Scratch {
    std::string path = "/tmp/bagnold_fuzz_checkpoint_" + std::to_string(::getpid()) + ".h5";
    ~Scratch() { std::remove(path.c_str()); }
  } scratch;
  const std::string& path = scratch.path;
  static const bool seal = std::getenv("BAGNOLD_FUZZ_SEAL") != nullptr;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  if (seal) bagnold::io::seal_checkpoint(path);
  try {
    load_as_a_run_would(path);
  } catch (const bagnold::io::BadCheckpoint&) {
  } catch (const bagnold::config::InputError&) {
  }
  return 0;
}

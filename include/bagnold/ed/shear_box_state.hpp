// SPDX-License-Identifier: MIT
// Where a shear-box run stands at a pause of the engine (shear_box.hpp): the engine's state, the
// driver's place in its stages and the averaging blocks so far. Saved in a checkpoint, it lets the
// run continue as if it had not stopped, to the last bit. The random numbers are drawn at the start
// only (packing, initial velocities): nothing after depends on the generator, so it is not part of
// the state.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bagnold/ed/box_state.hpp"
#include "bagnold/ed/engine_state.hpp"
#include "bagnold/ed/measurements.hpp"

namespace bagnold::ed {

enum class ShearBoxStage : std::uint32_t { equilibrate = 0, average = 1, done = 2 };

struct ShearBoxState {
  EngineState engine;
  ShearBoxStage stage = ShearBoxStage::equilibrate;
  std::uint64_t next_sort = 0;  // collision count of the next renumbering (sort_by_cell)
  ClockWatch::Reading watch;
  std::string reference;        // which window the watch compares with, for the collapse message
  // Averaging (stage average and done):
  std::uint64_t first = 0;      // collision count at its start
  // EngineStats::tc_elastic at its start; unknown in a checkpoint written before it was counted
  std::optional<std::uint64_t> tc_elastic_first = 0;
  double t_average = 0.0;       // time at its start
  double dt_sample = 0.0, next_sample = 0.0;
  double wn_unit = 0.0;         // velocity unit of the f(w_n) bins
  std::vector<Block> blocks;    // the sub-blocks begun; the last is open while averaging
};

// The blocks as two flat arrays, for a file that holds arrays of numbers: per block
//   reals    t_begin, t_end, virial (9), dissipated, Σ Y_6m (14), w_n unit, w_n bin width, Σ w_n²,
//            kinetic (9), spin mean (3), spin variance (3)    (kBlockReals)
//   integers collisions, bonds, w_n count, samples, w_n bins b, then the b bin counts
//   own      kinetic_own (9), spin_variance_own (3)    (kBlockOwnReals; kept since 2026-12-24:
//            empty in an older file, and its blocks' own-mean sums are NaN)
inline constexpr std::size_t kBlockReals = 44;
inline constexpr std::size_t kBlockOwnReals = 12;
struct PackedBlocks {
  std::vector<double> reals;
  std::vector<std::uint64_t> integers;
  std::vector<double> own;
};
PackedBlocks pack_blocks(const std::vector<Block>& blocks);
// Throws std::invalid_argument when the arrays do not make whole blocks.
std::vector<Block> unpack_blocks(const PackedBlocks& packed);

}  // namespace bagnold::ed

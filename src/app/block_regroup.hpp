// SPDX-License-Identifier: MIT
// Error-bar blocks of a restarted run whose run.steps changed. The blocks are the 4 (16 with
// diagnostics.stop_at_rel_error) equal ranges of production steps of the final run.steps, as in
// an uninterrupted run of that length. Closed blocks hold sums, not samples, so they can be
// merged but not split: the checkpoint's blocks (every old_block_steps) are regrouped into this
// run's (every new_block_steps) where each new block end up to the checkpoint falls on an old
// one (always so when the new run.steps is a multiple of the old), and old blocks after the last
// such end go back into the open block. Otherwise the restart is refused, naming the values of
// run.steps that work.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bagnold::app {

// `packed` is diagnostics::ChuteStatistics::pack() of one rank: [blocks, samples, block ends
// (sample index one past each block)..., each block's sums (block values each)..., the open
// block's sums, 4 values per sample]. A sample is taken every sample_every production steps;
// the checkpoint is at `production_step`. Returns "" and rewrites packed, or why it cannot.
std::string regroup_blocks(std::vector<double>& packed, std::size_t block, std::int64_t old_block_steps,
                           std::int64_t new_block_steps, std::int64_t production_step, std::int64_t sample_every);

}  // namespace bagnold::app

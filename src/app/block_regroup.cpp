// SPDX-License-Identifier: MIT
#include "block_regroup.hpp"

#include <algorithm>

namespace bagnold::app {

std::string regroup_blocks(std::vector<double>& packed, std::size_t block, std::int64_t old_block_steps,
                           std::int64_t new_block_steps, std::int64_t production_step, std::int64_t sample_every) {
  if (old_block_steps == new_block_steps || packed.size() < 2 || production_step <= 0) return "";
  const auto old_blocks = static_cast<std::size_t>(packed[0]);
  const auto samples = static_cast<std::size_t>(packed[1]);
  if (packed.size() != 2 + old_blocks + block * (old_blocks + 1) + 4 * samples) return "the statistics do not fit";
  // Old segments in sample indices: block i is (end[i-1], end[i]], the open block (end[last], samples].
  std::vector<std::size_t> end(old_blocks + 1);
  for (std::size_t i = 0; i < old_blocks; ++i) end[i] = static_cast<std::size_t>(packed[2 + i]);
  end[old_blocks] = samples;
  const auto sums = [&](std::size_t i) { return packed.begin() + static_cast<std::ptrdiff_t>(2 + old_blocks + i * block); };

  // The new block ends up to the checkpoint, as an uninterrupted run closes them (not before the
  // first sample).
  std::vector<std::size_t> cut;
  for (std::int64_t at = new_block_steps; at <= production_step; at += new_block_steps) {
    const auto c = static_cast<std::size_t>(at / sample_every);
    if (c > 0) cut.push_back(c);
  }
  std::vector<double> blocks(cut.size() * block, 0.0), open(block, 0.0);
  std::size_t k = 0;  // the new block that takes the next old segment
  for (std::size_t i = 0; i <= old_blocks; ++i) {
    const std::size_t begin = i == 0 ? 0 : end[i - 1];
    while (k < cut.size() && end[i] > cut[k]) ++k;
    const std::size_t lower = k == 0 ? 0 : cut[k - 1];
    if (begin < lower) {  // the segment straddles the new end cut[k - 1]
      const auto skipped = production_step / new_block_steps - static_cast<std::int64_t>(cut.size());  // before any sample
      const std::int64_t at = (skipped + static_cast<std::int64_t>(k)) * new_block_steps;
      return "its statistics blocks ended every " + std::to_string(old_block_steps) +
             " production steps, this run's would end every " + std::to_string(new_block_steps) +
             ", and a closed block cannot be split at production step " + std::to_string(at);
    }
    double* into = k < cut.size() ? &blocks[k * block] : open.data();
    const auto from = sums(i);
    for (std::size_t v = 0; v < block; ++v) into[v] += from[static_cast<std::ptrdiff_t>(v)];
  }
  std::vector<double> out{static_cast<double>(cut.size()), static_cast<double>(samples)};
  for (const std::size_t c : cut) out.push_back(static_cast<double>(c));
  out.insert(out.end(), blocks.begin(), blocks.end());
  out.insert(out.end(), open.begin(), open.end());
  out.insert(out.end(), sums(old_blocks + 1), packed.end());
  packed = std::move(out);
  return "";
}

}  // namespace bagnold::app

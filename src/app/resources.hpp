// SPDX-License-Identifier: MIT
// What a scene will cost in memory, checked before anything is allocated.
#pragma once

#include <cstdint>
#include <string>

#include "bagnold/config/scene.hpp"

namespace bagnold::app {

// Peak resident memory the run will need on this node [bytes], for `ranks` ranks of which
// `local_ranks` share this node.
std::uint64_t memory_estimate(const config::Scene& scene, int ranks, int local_ranks);

// Memory this node can give [bytes]: MemAvailable of /proc/meminfo, or 0 where it cannot be read.
std::uint64_t available_memory();

// Throws config::InputError naming the count key and the estimate when the run cannot fit.
void refuse_if_too_big(const config::Scene& scene, int ranks, int local_ranks, std::uint64_t available);

}  // namespace bagnold::app

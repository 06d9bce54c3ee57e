// SPDX-License-Identifier: MIT
// What the pair loop counts over the steps since the counters were reset.
#pragma once

#include <cstddef>
#include <cstdint>

namespace bagnold::dem {

struct ContactCounters {
  std::uint64_t new_contacts = 0;  // pairs overlapping now and not at the previous step
  double max_overlap = 0.0;
  std::size_t max_overlap_first = 0, max_overlap_second = 0;
};

}  // namespace bagnold::dem

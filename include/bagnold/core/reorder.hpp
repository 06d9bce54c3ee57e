// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

namespace bagnold {

// v becomes {v[order[0]], v[order[1]], ...}: slot k receives what slot order[k] held.
// The result is built in a scratch that then trades buffers with v, so buffers keep their
// capacity from one call to the next: every list build reorders every particle array, and an
// array allocated afresh each time costs a page fault per 4 kB touched (and the ghosts appended
// after it a second allocation).
template <class T>
void reorder(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  static thread_local std::vector<T> out;
  out.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}

}  // namespace bagnold

// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

namespace bagnold {

// v becomes {v[order[0]], v[order[1]], ...}: slot k receives what slot order[k] held.
template <class T>
void reorder(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v = std::move(out);
}

}  // namespace bagnold

// SPDX-License-Identifier: MIT
// Event queue of the engine: a complete binary tournament tree over one key per particle (the time
// of its next event). Every internal node holds the smaller of its children, so the root is the
// earliest event; changing one key replays the matches on its way to the root, O(log N), and stops
// as soon as a match result is unchanged.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace bagnold::ed {

class EventTree {
 public:
  explicit EventTree(std::size_t keys) {
    while (leaves_ < keys) leaves_ *= 2;
    nodes_.assign(2 * leaves_, Node{});
    for (std::size_t i = 0; i < leaves_; ++i) nodes_[leaves_ + i].index = static_cast<std::uint32_t>(i);
    for (std::size_t node = leaves_ - 1; node > 0; --node) nodes_[node] = winner(node);
  }

  std::uint32_t top() const { return nodes_[1].index; }
  double top_key() const { return nodes_[1].key; }
  double key(std::size_t i) const { return nodes_[leaves_ + i].key; }

  void update(std::size_t i, double key) {
    std::size_t node = leaves_ + i;
    nodes_[node].key = key;
    for (node /= 2; node > 0; node /= 2) {
      const Node best = winner(node);
      if (best.index == nodes_[node].index && best.key == nodes_[node].key) break;
      nodes_[node] = best;
    }
  }

 private:
  struct Node {
    double key = std::numeric_limits<double>::infinity();
    std::uint32_t index = 0;
  };
  Node winner(std::size_t node) const {
    const Node& a = nodes_[2 * node];
    const Node& b = nodes_[2 * node + 1];
    return b.key < a.key ? b : a;
  }

  std::size_t leaves_ = 1;
  std::vector<Node> nodes_;  // [1, leaves_) internal, [leaves_, 2 leaves_) one per key
};

}  // namespace bagnold::ed

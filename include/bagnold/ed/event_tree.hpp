// SPDX-License-Identifier: MIT
// Event queue of the engine: a complete 4-ary tournament tree over one key per particle (the time
// of its next event). Every internal node holds the smallest of its four children, so the root is
// the earliest event; changing one key replays the matches on its way to the root, O(log₄ N), and
// stops as soon as a match result is unchanged. Four children of 16 bytes fill one cache line (the
// nodes are stored in aligned groups of four), so a replay reads one line per level, half the levels
// of a binary tree. Ties go to the lowest index, as in a binary tree that prefers its left child.
// Each key carries a tag, copied with it up the tree.
//
// Layout: group g holds nodes 4g … 4g+3; the children of node p are group p + 1. The root is node 0
// (its group-mates are unused), level l starts at first(l) = 4 (first(l−1) + 1) and holds 4^l nodes.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace bagnold::ed {

class EventTree {
 public:
  explicit EventTree(std::size_t keys) {
    std::size_t width = 1;
    while (width < keys) width *= 4, first_leaf_ = 4 * (first_leaf_ + 1);
    groups_.resize((first_leaf_ + width + 3) / 4);
    for (std::size_t i = 0; i < width; ++i) node(first_leaf_ + i).index = static_cast<std::uint32_t>(i);
    for (std::size_t p = first_leaf_; p-- > 0;)
      if (first_child(p) < first_leaf_ + width) node(p) = winner(p);
  }

  std::uint32_t top() const { return node(0).index; }
  double top_key() const { return node(0).key; }
  // A value that travels with the key (the engine's partner of a collision): read with top(), it
  // lets the loads that depend on both start together.
  std::int32_t top_tag() const { return node(0).tag; }
  double key(std::size_t i) const { return node(first_leaf_ + i).key; }

  // Brings the leaf group of index i towards the cache: an update starts there, and at large N the
  // leaves are out of cache.
  void prefetch(std::size_t i) const { __builtin_prefetch(&groups_[(first_leaf_ + i) / 4]); }

  void update(std::size_t i, double key, std::int32_t tag = -1) {
    std::size_t c = first_leaf_ + i;
    node(c).key = key;
    node(c).tag = tag;
    while (c > 0) {
      c = c / 4 - 1;
      const Node best = winner(c);
      Node& parent = node(c);
      if (best.index == parent.index && best.key == parent.key && best.tag == parent.tag) break;
      parent = best;
    }
  }

 private:
  struct Node {
    double key = std::numeric_limits<double>::infinity();
    std::uint32_t index = 0;
    std::int32_t tag = -1;  // fills the padding: a node stays 16 bytes
  };
  struct alignas(64) Group {
    Node node[4];
  };
  static std::size_t first_child(std::size_t p) { return 4 * (p + 1); }
  Node& node(std::size_t k) { return groups_[k / 4].node[k % 4]; }
  const Node& node(std::size_t k) const { return groups_[k / 4].node[k % 4]; }
  // Selected by index arithmetic rather than branches: which child wins is unpredictable.
  Node winner(std::size_t p) const {
    const Node* c = groups_[p + 1].node;
    const int a = c[1].key < c[0].key;
    const int b = 2 + (c[3].key < c[2].key);
    return c[c[b].key < c[a].key ? b : a];
  }

  std::size_t first_leaf_ = 0;
  std::vector<Group> groups_;
};

}  // namespace bagnold::ed

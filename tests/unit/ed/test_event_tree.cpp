// SPDX-License-Identifier: MIT
// The tournament tree against a brute-force minimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "bagnold/ed/event_tree.hpp"

using bagnold::ed::EventTree;

// The root carries the tag of its key's latest update.
TEST(EventTree, RootIsTheMinimumAfterRandomUpdates) {
  for (const std::size_t n : {1u, 2u, 3u, 7u, 64u, 1000u}) {
    EventTree tree(n);
    std::vector<double> keys(n, std::numeric_limits<double>::infinity());
    std::vector<std::int32_t> tags(n, -1);
    std::mt19937_64 rng(n);
    std::uniform_real_distribution<double> uniform(0.0, 100.0);
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    for (int step = 0; step < 20000; ++step) {
      const std::size_t i = pick(rng);
      keys[i] = step % 7 == 0 ? keys[i] : uniform(rng);  // also re-set a key to its own value
      tags[i] = step % 5 == 0 ? -1 : step;               // with a new tag
      tree.update(i, keys[i], tags[i]);
      const auto best = std::min_element(keys.begin(), keys.end());
      ASSERT_EQ(tree.top_key(), *best);
      ASSERT_EQ(keys[tree.top()], *best);
      ASSERT_EQ(tree.top_tag(), tags[tree.top()]);
    }
  }
}

// Equal keys: the lowest index wins, so the engine processes simultaneous events in a fixed order.
TEST(EventTree, TiesGoToTheLowestIndex) {
  for (const std::size_t n : {5u, 17u, 300u}) {
    EventTree tree(n);
    std::mt19937_64 rng(n);
    std::uniform_int_distribution<int> coarse(0, 3);
    std::vector<double> keys(n);
    for (int round = 0; round < 200; ++round) {
      for (std::size_t i = 0; i < n; ++i) tree.update(i, keys[i] = coarse(rng));
      const auto best = std::min_element(keys.begin(), keys.end());
      ASSERT_EQ(tree.top(), static_cast<std::size_t>(best - keys.begin()));
    }
  }
}

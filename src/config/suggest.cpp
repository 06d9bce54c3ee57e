// SPDX-License-Identifier: MIT
#include "suggest.hpp"

#include <algorithm>
#include <cctype>

namespace bagnold::config::detail {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment: Levenshtein plus adjacent transpositions, on three rolling rows.
  const auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1])) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::optional<std::string> closest(std::string_view given, const std::vector<std::string_view>& candidates) {
  const std::size_t allowed = std::clamp<std::size_t>(given.size() / 3, 1, 3);
  std::optional<std::string> best;
  std::size_t best_distance = allowed + 1;
  const auto starts_with = [](std::string_view text, std::string_view prefix) {
    return prefix.size() >= 3 && prefix.size() <= text.size() &&
           edit_distance(text.substr(0, prefix.size()), prefix) == 0;
  };
  for (const auto candidate : candidates) {
    // A truncated or extended name ("angle", "hertzian") counts as one edit away.
    const bool extends = starts_with(given, candidate) || starts_with(candidate, given);
    const std::size_t distance =
        extends ? std::min<std::size_t>(1, edit_distance(given, candidate)) : edit_distance(given, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = std::string(candidate);
    }
  }
  return best;
}

}  // namespace bagnold::config::detail

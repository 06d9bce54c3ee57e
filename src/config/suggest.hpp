// SPDX-License-Identifier: MIT
// "did you mean ...?" for misspelled keys and choices.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bagnold::config::detail {

// Edits (insert, delete, substitute, swap two neighbours) between a and b, ignoring case.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to what was given, if it is close enough to be a likely misspelling.
std::optional<std::string> closest(std::string_view given, const std::vector<std::string_view>& candidates);

}  // namespace bagnold::config::detail

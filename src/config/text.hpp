// SPDX-License-Identifier: MIT
// Writing values as TOML text, for to_toml() and for the "got ..." part of messages.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <string_view>

namespace bagnold::config::detail {

// Shortest text that reads back to the same double: "200000", "0.02", "1e+12", "2e-05".
std::string format_number(double value);

// A TOML float literal: format_number with ".0" added where it would read back as an integer.
std::string toml_float(double value);

// A TOML basic string, quoted and escaped.
std::string toml_string(std::string_view text);

// How a value given in a scene is shown after "got": 5, 2.5, "text", [1, 2], a table.
std::string describe(const toml::node& node);

}  // namespace bagnold::config::detail

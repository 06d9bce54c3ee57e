// SPDX-License-Identifier: MIT
// Two scene texts compared key by key, over the keys the scene's kind reads: a restart compares the
// scene it is given with the one its checkpoint was written for, and a checkpoint written when
// every scene showed every key (a chute with a default [shear_box] table) still compares alike.
#include <sstream>
#include <toml++/toml.h>

#include "bagnold/config/load.hpp"
#include "schema.hpp"

namespace bagnold::config {

namespace {

std::string value_at(const toml::table& table, const std::string& path) {
  const auto node = table.at_path(path);
  if (!node) return "no value";
  std::ostringstream out;
  out << node;
  return out.str();
}

toml::table parse_or_empty(const std::string& text) {
  try {
    return toml::parse(text);
  } catch (const toml::parse_error&) {
    return {};  // every key then differs, and the first one is named
  }
}

}  // namespace

std::optional<KeyDifference> first_difference(const std::string& a, const std::string& b, SceneKind kind) {
  const toml::table ta = parse_or_empty(a), tb = parse_or_empty(b);
  std::vector<std::string> paths;
  for (const auto& key : detail::scene_keys()) {
    if (detail::read_by(key.path, kind)) paths.emplace_back(key.path);
  }
  for (const auto& value : detail::resolved_values()) {
    if (value.kind == kind) paths.push_back("resolved." + std::string(value.name));
  }
  for (const auto& path : paths) {
    std::string in_a = value_at(ta, path), in_b = value_at(tb, path);
    if (in_a != in_b) return KeyDifference{path, std::move(in_a), std::move(in_b)};
  }
  return std::nullopt;
}

}  // namespace bagnold::config

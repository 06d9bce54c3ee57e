// SPDX-License-Identifier: MIT
// Two scene texts compared key by key, over the keys the scene's kind reads: a restart compares the
// scene it is given with the one its checkpoint was written for, and a checkpoint written when
// every scene showed every key (a chute with a default [shear_box] table) still compares alike. A
// key one text lacks compares as its default: a checkpoint written before the key existed ran at
// the default, which is the behaviour from before the key (chute.initial_temperature).
#include <optional>
#include <sstream>
#include <string_view>
#include <toml++/toml.h>

#include "bagnold/config/load.hpp"
#include "schema.hpp"

namespace bagnold::config {

namespace {

std::optional<std::string> value_at(const toml::table& table, std::string_view path) {
  const auto node = table.at_path(path);
  if (!node) return std::nullopt;
  std::ostringstream out;
  out << node;
  return out.str();
}

std::optional<toml::table> parse(const std::string& text) {
  try {
    return toml::parse(text);
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

// The default of a key as value_at shows it; "no value" for an optional key (absent by default).
std::string default_text(std::string_view path) {
  const detail::Key* key = detail::find_key(path);
  const auto written = key ? key->write(Scene{}) : std::nullopt;
  const auto table = written ? parse("v = " + *written) : std::nullopt;
  return table ? value_at(*table, "v").value_or("no value") : "no value";
}

}  // namespace

std::optional<KeyDifference> first_difference(const std::string& a, const std::string& b, SceneKind kind) {
  const auto ta = parse(a), tb = parse(b);
  std::vector<std::string> paths;
  for (const auto& key : detail::scene_keys()) {
    if (detail::read_by(key.path, kind)) paths.emplace_back(key.path);
  }
  for (const auto& value : detail::resolved_values()) {
    if (value.kind == kind) paths.push_back("resolved." + std::string(value.name));
  }
  // An unreadable text differs at the first key; in a readable one a scene key it lacks is its default.
  const auto value = [&](const std::optional<toml::table>& t, const std::string& path) -> std::string {
    if (!t) return "no value";
    if (auto v = value_at(*t, path)) return *v;
    return path.starts_with("resolved.") ? "no value" : default_text(path);
  };
  for (const auto& path : paths) {
    std::string in_a = value(ta, path), in_b = value(tb, path);
    if (in_a != in_b) return KeyDifference{path, std::move(in_a), std::move(in_b)};
  }
  return std::nullopt;
}

}  // namespace bagnold::config

// SPDX-License-Identifier: MIT
#include "bagnold/config/load.hpp"
#include "schema.hpp"
#include "text.hpp"

namespace bagnold::config {

std::string to_toml(const Scene& scene) {
  std::string out = "# bagnold scene: every key, defaults included.\n";
  if (!scene.source.empty()) out += "# read from " + detail::toml_string(scene.source) + "\n";
  out += "# [resolved] follows from the keys (A6, A7); on input it is accepted and recomputed, never read.\n";
  std::string_view section;
  for (const auto& key : detail::scene_keys()) {
    const auto dot = key.path.find('.');
    if (key.path.substr(0, dot) != section) {
      section = key.path.substr(0, dot);
      out += "\n[" + std::string(section) + "]\n";
    }
    const std::string leaf(key.path.substr(dot + 1));
    if (const auto value = key.write(scene)) {
      out += leaf + " = " + *value + (key.note.empty() ? "" : "  # " + std::string(key.note)) + "\n";
    } else {
      out += "# " + std::string(key.absent_note) + "\n";
    }
  }
  const auto& resolved = scene.resolved;
  out += "\n[resolved]\n";
  out += "t_c = " + detail::toml_float(resolved.t_c) + "\n";
  out += "dt = " + detail::toml_float(resolved.dt) + "\n";
  out += "e_n = " + detail::toml_float(resolved.e_n) + "\n";
  out += "gamma_n = " + detail::toml_float(resolved.gamma_n) + "\n";
  out += "k_t = " + detail::toml_float(resolved.k_t) + "\n";
  return out;
}

}  // namespace bagnold::config

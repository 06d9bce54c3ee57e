// SPDX-License-Identifier: MIT
#include "bagnold/config/load.hpp"
#include "schema.hpp"
#include "text.hpp"

namespace bagnold::config {

std::string to_toml(const Scene& scene) {
  const std::string kind(detail::kind_name(scene.kind));
  std::string out = "# bagnold " + kind + " scene: every key it reads, defaults included.\n";
  if (!scene.source.empty()) out += "# read from " + detail::toml_string(scene.source) + "\n";
  out += "# [resolved] follows from the keys; on input it is accepted and recomputed, never read.\n";
  std::string_view section;
  for (const auto& key : detail::scene_keys()) {
    if (!detail::read_by(key.path, scene.kind)) continue;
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
  out += "\n[resolved]\n";
  for (const auto& value : detail::resolved_values()) {
    if (value.kind == scene.kind) out += std::string(value.name) + " = " + value.write(scene) + "\n";
  }
  return out;
}

}  // namespace bagnold::config

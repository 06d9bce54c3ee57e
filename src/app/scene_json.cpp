// SPDX-License-Identifier: MIT
#include "scene_json.hpp"

#include <sstream>
#include <toml++/toml.h>

#include "bagnold/config/load.hpp"

namespace bagnold::app {

nlohmann::json scene_json(const config::Scene& scene) {
  std::ostringstream out;
  out << toml::json_formatter{toml::parse(config::to_toml(scene))};
  return nlohmann::json::parse(out.str());
}

}  // namespace bagnold::app

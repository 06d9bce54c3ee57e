// SPDX-License-Identifier: MIT
#pragma once
#include <nlohmann/json.hpp>
#include "bagnold/config/scene.hpp"
namespace bagnold::app {
// The resolved scene as JSON, the same tree as config::to_toml (summary.json's "scene").
nlohmann::json scene_json(const config::Scene& scene);
}  // namespace bagnold::app

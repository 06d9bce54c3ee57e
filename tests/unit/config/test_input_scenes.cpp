// SPDX-License-Identifier: MIT
// Every scene shipped in input/ is valid: none holds a key its kind does not read.
#include <gtest/gtest.h>

#include <filesystem>

#include "config_test_util.hpp"

namespace bagnold::config {
namespace {

TEST(InputScenes, AllLoad) {
  std::vector<std::filesystem::path> scenes;
  if (std::filesystem::is_directory(BAGNOLD_INPUT_DIR)) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(BAGNOLD_INPUT_DIR)) {
      if (entry.is_regular_file() && entry.path().extension() == ".toml") scenes.push_back(entry.path());
    }
  }
  if (scenes.empty()) GTEST_SKIP() << "no scenes in " << BAGNOLD_INPUT_DIR;
  for (const auto& path : scenes) {
    try {
      const Scene scene = load_scene(path.string());
      if (scene.kind == SceneKind::chute) EXPECT_GT(scene.resolved.dt, 0.0) << path;
      else EXPECT_GT(scene.resolved.side, 0.0) << path;
    } catch (const InputError& error) {
      ADD_FAILURE() << error.what();
    }
  }
}

}  // namespace
}  // namespace bagnold::config

// SPDX-License-Identifier: MIT
// scene_warnings(): allowed settings that are likely to waste a run.
#include <gtest/gtest.h>

#include "config_test_util.hpp"

namespace bagnold::config {
namespace {

std::vector<std::string> warnings_for(const std::string& text) {
  return scene_warnings(parse_scene(text, "scene.toml"));
}

bool has_warning(const std::vector<std::string>& warnings, const std::string& part) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

TEST(ConfigWarnings, DefaultSceneHasNone) {
  EXPECT_TRUE(warnings_for("[contact]\ne_n = 0.8\n").empty());
  EXPECT_TRUE(warnings_for("[contact]\ne_n = 0.9\nmu = 0.5\n[chute]\nangle_deg = 25.0\n").empty());
  EXPECT_TRUE(warnings_for("[scene]\nkind = \"shear_box\"\n").empty());
}

TEST(ConfigWarnings, LargeDtFactorIsAllowedWithAWarning) {
  const auto warnings = warnings_for("[contact]\ne_n = 0.8\n[run]\ndt_factor = 0.2\n");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "run.dt_factor: 0.2 > 0.1 is allowed for stability studies; the integration may fail");
}

TEST(ConfigWarnings, FlowsThePaperFoundUnsteady) {
  EXPECT_TRUE(has_warning(warnings_for("[contact]\ne_n = 0.9\n"), "contact.e_n: frictionless"));
  EXPECT_TRUE(has_warning(warnings_for("[contact]\nlaw = \"hertz\"\ngamma_n = 275\n"), "contact.mu: Hertzian"));
  EXPECT_TRUE(has_warning(warnings_for("[contact]\ne_n = 0.8\n[chute]\nangle_deg = 30\n"), "chute.angle_deg: 30"));
  EXPECT_TRUE(has_warning(warnings_for("[contact]\ne_n = 0.8\n[chute]\nangle_deg = 20\n"), "outside 21-24"));
}

TEST(ConfigWarnings, OutputAboveTheSetSize) {
  // 8000 + 2 x 20 x 10 base particles x 81 bytes x 1001 frames = 0.68 GB.
  const std::string scene = "[contact]\ne_n = 0.8\n[run]\nsteps = 100000\n[output]\nsnapshot_every = 100\n";
  EXPECT_FALSE(has_warning(warnings_for(scene), "output.snapshot_every"));
  const auto warnings = warnings_for(scene + "size_warning_gb = 0.5\n");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "output.snapshot_every: 1001 snapshots of 8400 particles make about 1 GB, above output.size_warning_gb = 0.5");
}

TEST(ConfigWarnings, SettingsWithoutEffect) {
  EXPECT_TRUE(has_warning(warnings_for("[contact]\ne_n = 0.8\n[run]\nsteps = 50\n"), "run.sample_every"));
  EXPECT_TRUE(
      has_warning(warnings_for("[contact]\ne_n = 0.8\nmu = 0.5\nkt_over_kn = 0\n"), "contact.mu: has no effect"));
  EXPECT_TRUE(has_warning(warnings_for("[contact]\ne_n = 0.8\n[parallel]\npartitioner = \"metis\"\ngrid = [2, 2]\n"),
                          "parallel.grid"));
  EXPECT_TRUE(has_warning(warnings_for("[contact]\ne_n = 0.8\n[particles]\ncount = 2000\n"),
                          "diagnostics.bulk: the upper end 35 lies above the free surface"));
}

}  // namespace
}  // namespace bagnold::config

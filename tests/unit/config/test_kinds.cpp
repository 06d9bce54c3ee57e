// SPDX-License-Identifier: MIT
// A scene reads the keys of its kind and no other: a key of the other kind is refused, naming the
// kind; two scene texts compare over the keys their kind reads.
#include <gtest/gtest.h>

#include "config_test_util.hpp"

namespace bagnold::config {
namespace {

using testing::scene_error;

const std::string box = "[scene]\nkind = \"shear_box\"\n";

TEST(SceneKinds, AChuteKeyInAShearBoxIsRefusedNamingTheKind) {
  EXPECT_EQ(scene_error(box + "[contact]\nk_n = 2e6\n"),
            "scene.toml:4: contact.k_n: not read by a shear_box scene (scene.kind = \"shear_box\", scene.toml:2); "
            "a shear_box scene reads [shear_box], run.seed, run.wall_limit, output.dir and output.checkpoint_every");
  EXPECT_EQ(scene_error(box, {"run.steps=1000"}),
            "--set run.steps: not read by a shear_box scene (scene.kind = \"shear_box\", scene.toml:2); "
            "a shear_box scene reads [shear_box], run.seed, run.wall_limit, output.dir and output.checkpoint_every");
}

TEST(SceneKinds, AShearBoxKeyInAChuteIsRefusedNamingTheKind) {
  EXPECT_EQ(scene_error("[contact]\ne_n = 0.8\n", {"shear_box.phi=0.5"}),
            "--set shear_box.phi: not read by a chute scene (scene.kind = \"chute\", default); "
            "[shear_box] is read by a shear_box scene alone");
  EXPECT_EQ(scene_error("[contact]\ne_n = 0.8\n", {"scene.kind=\"chute\"", "shear_box.count=100"}),
            "--set shear_box.count: not read by a chute scene (scene.kind = \"chute\", --set scene.kind); "
            "[shear_box] is read by a shear_box scene alone");
}

TEST(SceneKinds, TheKeysBothKindsReadAreAcceptedByBoth) {
  const Scene b = parse_scene(box + "[run]\nseed = 7\n[output]\ndir = \"x\"\n", "scene.toml");
  EXPECT_EQ(b.run.seed, 7u);
  EXPECT_EQ(b.output.dir, "x");
}

// A chute checkpoint of before this change holds a default [shear_box] table in its fingerprint.
const std::string chute = "[contact]\ne_n = 0.8\n";

TEST(SceneKinds, TextsCompareOverTheKeysOfTheirKind) {
  const std::string now = to_toml(parse_scene(chute, "a.toml"));
  const std::string before = now + "\n[shear_box]\nphi = 0.5\ncount = 500\n";
  EXPECT_FALSE(first_difference(before, now, SceneKind::chute));
  EXPECT_FALSE(first_difference(to_toml(parse_scene(chute, "elsewhere/b.toml")), now, SceneKind::chute));

  const std::string stiff = to_toml(parse_scene(chute, "a.toml", {"contact.k_n=2e6"}));
  const auto stiffer = first_difference(now, stiff, SceneKind::chute);
  ASSERT_TRUE(stiffer);
  EXPECT_EQ(stiffer->path, "contact.k_n");
  EXPECT_EQ(stiffer->a, "200000.0");
  EXPECT_EQ(stiffer->b, "2000000.0");

  const auto capped = first_difference(now, to_toml(parse_scene(chute + "mu = 0.5\n", "a.toml")), SceneKind::chute);
  ASSERT_TRUE(capped);
  EXPECT_EQ(capped->path, "contact.mu");
  EXPECT_EQ(capped->a, "no value");

  // A checkpoint from before chute.initial_temperature ran at its default, 0: alike, but not
  // alike a scene that gives the flow initial velocities.
  const std::string line = "initial_temperature = 0.0\n";
  ASSERT_NE(now.find(line), std::string::npos);
  std::string older = now;
  older.erase(older.find(line), line.size());
  EXPECT_FALSE(first_difference(older, now, SceneKind::chute));
  const auto agitated = first_difference(older, to_toml(parse_scene(chute, "a.toml", {"chute.initial_temperature=2"})),
                                         SceneKind::chute);
  ASSERT_TRUE(agitated);
  EXPECT_EQ(agitated->path, "chute.initial_temperature");
  EXPECT_EQ(agitated->a, "0.0");

  const auto unreadable = first_difference("not toml [", now, SceneKind::chute);
  ASSERT_TRUE(unreadable);
  EXPECT_EQ(unreadable->path, "scene.kind");
}

}  // namespace
}  // namespace bagnold::config

// SPDX-License-Identifier: MIT
// Each class of bad input: one InputError line "<file>:<line>: <key>: <what was expected>".
#include <gtest/gtest.h>

#include <filesystem>

#include "config_test_util.hpp"

namespace bagnold::config {
namespace {

using testing::input_error;
using testing::scene_error;

::testing::AssertionResult contains(const std::string& message, const std::string& part) {
  if (message.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << message << "\" lacks \"" << part << "\"";
}

TEST(ConfigErrors, SyntaxErrorsGiveTheLineOfTheParser) {
  const std::string message = scene_error("[contact]\ne_n = 0.8\nk_n = \n");
  EXPECT_TRUE(contains(message, "scene.toml:3: TOML syntax error: ")) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_TRUE(contains(scene_error("[contact]\ne_n = 0.8\ne_n = 0.9\n"), "scene.toml:3: TOML syntax error"));
  EXPECT_TRUE(contains(scene_error("[contact\n"), "scene.toml:1: TOML syntax error"));
}

TEST(ConfigErrors, MissingOrUnreadableFileSaysWhy) {
  EXPECT_EQ(input_error([] { load_scene("no/such/scene.toml"); }),
            "no/such/scene.toml: cannot read scene file (No such file or directory)");
  const std::string directory = std::filesystem::temp_directory_path().string();
  EXPECT_EQ(input_error([&] { load_scene(directory); }), directory + ": cannot read scene file (Is a directory)");
}

TEST(ConfigErrors, OutOfRangeNamesFileLineKeyAndValue) {
  EXPECT_EQ(scene_error("[scene]\nkind = \"chute\"\n[contact]\nk_n = -5\ne_n = 0.8\n"),
            "scene.toml:4: contact.k_n: expected a positive number, got -5");
  EXPECT_EQ(scene_error("[contact]\ne_n = 1.2\n"), "scene.toml:2: contact.e_n: expected a number in (0, 1], got 1.2");
  EXPECT_EQ(scene_error("[contact]\ne_n = 0\n"), "scene.toml:2: contact.e_n: expected a number in (0, 1], got 0");
  EXPECT_EQ(scene_error("[contact]\ngamma_n = -1.0\n"),
            "scene.toml:2: contact.gamma_n: expected a non-negative number, got -1.0");
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\n[chute]\nangle_deg = 90\n"),
                       "scene.toml:3: chute.angle_deg: expected a number in (0, 90), got 90"));
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\n[run]\ndt_factor = 0.6\n"),
                       "scene.toml:3: run.dt_factor: expected a number in (0, 0.5], got 0.6"));
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\n[run]\nsample_every = 0\n"),
                       "scene.toml:3: run.sample_every: expected a positive integer, got 0"));
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\n[neighbor]\nskin = 1.0\n"),
                       "scene.toml:3: neighbor.skin: expected a number in (0, 1), got 1.0"));
  EXPECT_TRUE(contains(scene_error("scene.kind = \"shear_box\"\n[shear_box]\ne_t = -1.5\n"),
                       "scene.toml:3: shear_box.e_t: expected a number in [-1, 1], got -1.5"));
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\ncontact.mu = -0.1\n"), "scene.toml:2: contact.mu:"));
}

TEST(ConfigErrors, WrongTypesNameWhatWasExpected) {
  EXPECT_EQ(scene_error("[contact]\ne_n = 0.8\nk_n = \"big\"\n"),
            "scene.toml:3: contact.k_n: expected a positive number, got \"big\"");
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\n[particles]\ncount = 8000.0\n"),
                       "scene.toml:3: particles.count: expected an integer in [1, 1000000000], got 8000.0"));
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\nrun.steps = true\n"),
                       "scene.toml:2: run.steps: expected a non-negative integer, got true"));
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\noutput.dir = 3\n"),
                       "scene.toml:2: output.dir: expected a string, got 3"));
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\ndiagnostics.bulk = [5.0]\n"),
                       "scene.toml:2: diagnostics.bulk: expected [x, y] with x and y each a non-negative number"));
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\ncontact.law = { kind = \"linear\" }\n"),
                       "scene.toml:2: contact.law: expected one of \"linear\", \"hertz\", got a table"));
  EXPECT_TRUE(contains(scene_error("contact = 1\n"), "scene.toml:1: contact: expected a table [contact], got 1"));
}

TEST(ConfigErrors, UnknownKeysSuggestTheClosestKnownKey) {
  EXPECT_EQ(scene_error("[scene]\nkind = \"chute\"\n\n[contact]\nlaw = \"linear\"\ne_n = 0.8\nkn = 2e5\n"),
            "scene.toml:7: contact.kn: unknown key (did you mean contact.k_n?)");
  EXPECT_EQ(scene_error("[contcat]\ne_n = 0.8\n"), "scene.toml:1: contcat: unknown table (did you mean [contact]?)");
  EXPECT_EQ(scene_error("[contact]\ne_n = 0.8\nangle_deg = 22.0\n"),
            "scene.toml:3: contact.angle_deg: unknown key (did you mean chute.angle_deg?)");
  EXPECT_EQ(scene_error("count = 8000\n"), "scene.toml:1: count: unknown key (did you mean particles.count?)");
  EXPECT_EQ(scene_error("[contact]\ne_n = 0.8\nsqueak = 1\n"), "scene.toml:3: contact.squeak: unknown key");
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\n[parallel]\npartitioner = \"metsi\"\n"),
                       "scene.toml:3: parallel.partitioner: expected one of \"grid\", \"metis\", got \"metsi\" "
                       "(did you mean \"metis\"?)"));
}

TEST(ConfigErrors, TheFirstErrorOfTheFileIsReported) {
  EXPECT_TRUE(contains(scene_error("[run]\nsteps = -1\n[contact]\nk_n = -5\ne_n = 0.8\n"), "scene.toml:2: run.steps"));
  EXPECT_TRUE(contains(scene_error("[contact]\nzzz = 1\n[box]\nbase_x = 1.0\n"), "scene.toml:2: contact.zzz"));
}

TEST(ConfigErrors, DampingMustBeGivenExactlyOnceForAChute) {
  const std::string both = scene_error("[contact]\ne_n = 0.8\ngamma_n = 89.62\n");
  EXPECT_TRUE(contains(both, "scene.toml:3: contact.gamma_n: give exactly one of contact.e_n and contact.gamma_n"));
  EXPECT_TRUE(contains(both, "contact.e_n is at scene.toml:2"));
  const std::string neither = scene_error("[contact]\nk_n = 2e5\n");
  EXPECT_TRUE(contains(neither, "scene.toml:1: contact.e_n: give exactly one of contact.e_n and contact.gamma_n"));
  EXPECT_TRUE(contains(neither, "got neither"));
  EXPECT_TRUE(contains(scene_error(""), "scene.toml: contact.e_n: give exactly one"));
}

TEST(ConfigErrors, OverdampedContactIsRefusedNamingTheDamping) {
  // gamma_n^2 / 4 >= 2 k_n: 2 sqrt(2 * 2e5) = 1264.9
  const std::string message = scene_error("[contact]\nk_n = 2e5\ngamma_n = 1300.0\n");
  EXPECT_TRUE(contains(message, "scene.toml:3: contact.gamma_n: overdamped"));
  EXPECT_TRUE(contains(message, "contact.k_n = 200000 (scene.toml:2)"));
}

TEST(ConfigErrors, ContradictoryShearBoxValuesNameBothKeys) {
  const std::string message = scene_error("[scene]\nkind = \"shear_box\"\n[shear_box]\ne_n = 0.8\nshear_rate = 0.0\n");
  EXPECT_TRUE(contains(message, "scene.toml:5: shear_box.shear_rate: 0 (equilibrium) needs"));
  EXPECT_TRUE(contains(message, "shear_box.e_n = 0.8 (scene.toml:4)"));
  EXPECT_NO_THROW(parse_scene("[scene]\nkind = \"shear_box\"\n[shear_box]\ne_n = 1\nshear_rate = 0\n", "eq.toml"));
}

TEST(ConfigErrors, BulkRangeMustBeIncreasing) {
  EXPECT_EQ(scene_error("contact.e_n = 0.8\n[diagnostics]\nbulk = [35, 5]\n"),
            "scene.toml:3: diagnostics.bulk: expected [lower, upper] with lower < upper, got [35.0, 5.0]");
}

TEST(ConfigErrors, BoxSmallerThanTheInteractionRangeSaysWhy) {
  const std::string message = scene_error("contact.e_n = 0.8\n[box]\nbase_x = 0.5\n");
  EXPECT_TRUE(contains(message, "scene.toml:3: box.base_x: expected a number >= 3, got 0.5"));
  EXPECT_TRUE(contains(message, "interaction range plus skin"));
}

TEST(ConfigErrors, AbsurdSizesAreRefused) {
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\n[particles]\ncount = 1000000000000\n"),
                       "scene.toml:3: particles.count: expected an integer in [1, 1000000000], got 1000000000000 "
                       "(at most 10^9"));
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\n[particles]\ncount = 1e12\n"),
                       "particles.count: expected an integer in [1, 1000000000], got 1e+12"));
  EXPECT_NO_THROW(parse_scene("contact.e_n = 0.8\nparticles.count = 1_000_000_000\n", "big.toml"));
}

TEST(ConfigErrors, WallLimitIsHoursMinutesSeconds) {
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\nrun.wall_limit = \"23:50\"\n"),
                       "scene.toml:2: run.wall_limit: expected \"\" or HH:MM:SS"));
  EXPECT_TRUE(contains(scene_error("contact.e_n = 0.8\nrun.wall_limit = \"23:60:00\"\n"), "run.wall_limit"));
  EXPECT_NO_THROW(parse_scene("contact.e_n = 0.8\nrun.wall_limit = \"120:00:00\"\n", "long.toml"));
}

}  // namespace
}  // namespace bagnold::config

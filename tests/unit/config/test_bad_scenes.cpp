// SPDX-License-Identifier: MIT
// The corpus tests/data/bad_scenes/*.toml: each file opens with "# expect: <part of the message>"
// and must be refused with one InputError line that names the file and contains that part.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "config_test_util.hpp"

namespace bagnold::config {
namespace {

std::vector<std::string> corpus() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(BAGNOLD_BAD_SCENES)) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class BadScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BadScene, IsRefusedWithTheExpectedMessage) {
  const std::string& path = GetParam();
  std::ifstream file(path);
  std::string first_line;
  std::getline(file, first_line);
  const std::string tag = "# expect: ";
  ASSERT_TRUE(first_line.starts_with(tag)) << path << " must open with \"" << tag << "...\"";
  const std::string expected = first_line.substr(tag.size());

  const std::string message = testing::input_error([&] { load_scene(path); });
  EXPECT_TRUE(message.starts_with(path + ":")) << message;
  EXPECT_NE(message.find(expected), std::string::npos) << "message: " << message << "\nexpected: " << expected;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScene, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = std::filesystem::path(info.param).stem().string();
                           std::replace_if(
                               name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
                           return name;
                         });

TEST(BadSceneCorpus, HoldsAtLeastThirtyScenes) { EXPECT_GE(corpus().size(), 30u); }

}  // namespace
}  // namespace bagnold::config

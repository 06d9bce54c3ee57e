// SPDX-License-Identifier: MIT
#include "run_options.hpp"

#include "launch.hpp"

namespace bagnold::app {

std::string continue_command(const config::Scene& scene, const RunOptions& options) {
  std::string command = options.launch.empty() ? "" : options.launch + " ";
  const std::string scene_path = options.scene_path.empty() ? scene.source : options.scene_path;
  command += shell_quote(options.binary) + " run " + shell_quote(scene_path) + " --out " + shell_quote(options.out_dir) +
             " --restart " + shell_quote(options.out_dir + "/checkpoint.h5");
  return command;
}

std::string overrides_text(const std::vector<std::string>& overrides) {
  std::string text;
  for (const auto& line : overrides) text += line + "\n";
  return text;
}

}  // namespace bagnold::app

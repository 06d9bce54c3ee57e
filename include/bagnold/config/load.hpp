// SPDX-License-Identifier: MIT
// Reading a scene: TOML file + `--set key.path=value` overrides -> validated, resolved Scene.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bagnold/config/scene.hpp"

namespace bagnold::config {

// Bad input. what() is the one line shown to the user:
//   "<file>:<line>: <key>: <what was expected>"   (line omitted where there is none)
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses, applies overrides ("contact.k_n=2e6"), validates and resolves. Throws InputError.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// Parses a scene from text (path is used only in messages). Throws InputError.
Scene parse_scene(const std::string& text, const std::string& path,
                  const std::vector<std::string>& overrides = {});

// Warnings that do not stop a run (for example dt_factor > 0.1), one line each.
std::vector<std::string> scene_warnings(const Scene& scene);

// Fills scene.resolved from the keys of the scene's kind (A6, A7; the box of Sec. II). Exposed for tests.
void resolve(Scene& scene);

// The resolved scene as TOML text (what `bagnold check` prints and summary.json embeds): the keys
// its kind reads, and the resolved quantities of that kind.
std::string to_toml(const Scene& scene);

struct KeyDifference {
  std::string path;  // "contact.k_n"
  std::string a, b;  // its values in the two texts ("no value" where absent)
};

// The first key a scene of `kind` reads (resolved quantities included) whose value differs between
// two texts of to_toml; keys the kind does not read are passed over. None where all agree.
std::optional<KeyDifference> first_difference(const std::string& a, const std::string& b, SceneKind kind);

}  // namespace bagnold::config

// SPDX-License-Identifier: MIT
// The scene schema: every key with its type and admissible range, in the order of DESIGN.md, and
// the reading of a parsed TOML table into a Scene. Range checks of single keys live here; checks
// that involve several keys live in validate.cpp.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "bagnold/config/scene.hpp"

namespace bagnold::config::detail {

// Where each key came from, for messages: a line of the scene file, a `--set` override, or
// nowhere (a default), in which case the line of its table is used where there is one.
class Origins {
 public:
  explicit Origins(std::string file) : file_(std::move(file)) {}

  void mark_line(std::string_view path, std::int64_t line) { lines_.insert_or_assign(std::string(path), line); }
  void mark_override(std::string_view path) { overrides_.emplace(path); }

  bool overridden(std::string_view path) const { return overrides_.contains(path); }

  // "scene.toml:7", "--set contact.k_n", or "scene.toml" where neither key nor table has a line.
  std::string where(std::string_view path) const;

  // Where the value of a key came from, for messages about other keys: where(path), or "default".
  std::string source_of(std::string_view path) const {
    return overridden(path) || lines_.contains(path) ? where(path) : "default";
  }

 private:
  std::string file_;
  std::map<std::string, std::int64_t, std::less<>> lines_;
  std::set<std::string, std::less<>> overrides_;
};

// Throws InputError "scene.toml:7: contact.k_n: <what>" ("--set contact.k_n: <what>" for an override).
[[noreturn]] void fail(const Origins& origins, std::string_view path, std::string_view what);

struct Key {
  std::string_view path;  // "contact.k_n"
  std::function<void(const toml::node&, Scene&, const Origins&)> read;
  std::function<std::optional<std::string>(const Scene&)> write;  // TOML value; none if absent
  std::string_view absent_note;                                   // for to_toml, where an optional key is absent
  std::string_view note = {};  // for to_toml: a comment after the value (what the choices mean)
};

const std::vector<Key>& scene_keys();
const Key* find_key(std::string_view path);

// The sections of a scene file, in order: "scene", "particles", ... "shear_box".
const std::vector<std::string_view>& section_names();

// Whether a scene of this kind reads the key: each kind shows and accepts only the keys it reads.
bool read_by(std::string_view path, SceneKind kind);

// "chute", "shear_box": the value of scene.kind.
std::string_view kind_name(SceneKind kind);

// Output-only keys of the [resolved] table, each of one kind: accepted on input and recomputed,
// never read.
struct ResolvedValue {
  std::string_view name;  // "t_c"
  SceneKind kind;
  std::string (*write)(const Scene&);  // TOML value
};
const std::vector<ResolvedValue>& resolved_values();

// "unknown key (did you mean contact.k_n?)"; "unknown table (did you mean [contact]?)" for a table.
// With the scene's kind, the guess is one of the keys that kind reads, or, if only a key of the
// other kind is close, that key named as such.
std::string unknown_key_message(std::string_view path, bool is_table,
                                std::optional<SceneKind> kind = std::nullopt);

// Reads every key of root into scene (which holds the defaults), recording origins; throws
// InputError for unknown keys, keys the scene's kind does not read, wrong types and values out of
// range, in the order of the file.
void read_scene_table(const toml::table& root, Scene& scene, Origins& origins);

// The checks that involve several keys (validate.cpp); throws InputError naming every key involved.
void validate(const Scene& scene, const Origins& origins);

}  // namespace bagnold::config::detail

// SPDX-License-Identifier: MIT
// Reading a scene: file -> TOML table -> `--set` overrides -> Scene -> validation -> resolution.
//
// Overrides replace or add single keys before anything is read, so they are checked exactly like
// keys of the file; their messages name `--set key`. An override of contact.e_n drops a
// contact.gamma_n given in the file, and the other way round: the override chooses the damping.
#include "bagnold/config/load.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "schema.hpp"
#include "text.hpp"

namespace bagnold::config {

namespace {

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::string_view exclusive_partner(std::string_view path) {
  if (path == "contact.e_n") return "contact.gamma_n";
  if (path == "contact.gamma_n") return "contact.e_n";
  return {};
}

// The value of an override as TOML, where it is one; otherwise (and for dates and times, which no
// key takes: `--set run.wall_limit=23:50:00`) the text itself as a string.
void insert_value(toml::table& section, std::string_view leaf, std::string_view text) {
  try {
    auto parsed = toml::parse("v = " + std::string(text));
    auto* value = parsed.get("v");
    if (parsed.size() == 1 && value != nullptr && !value->is_date() && !value->is_time() && !value->is_date_time()) {
      value->visit([&](auto&& node) { section.insert_or_assign(leaf, std::move(node)); });
      return;
    }
  } catch (const toml::parse_error&) {
  }
  section.insert_or_assign(leaf, std::string(trim(text)));
}

void apply_override(toml::table& root, std::string_view assignment, const std::string& path, detail::Origins& origins) {
  const auto equals = assignment.find('=');
  const auto key = trim(assignment.substr(0, equals));
  if (equals == std::string_view::npos || key.empty()) {
    throw InputError("--set " + std::string(assignment) + ": expected key.path=value");
  }
  origins.mark_override(key);
  if (key == "resolved" || key.starts_with("resolved.")) {
    detail::fail(origins, key, "is computed from the other keys (A6, A7), not set; set those instead");
  }
  const auto& sections = detail::section_names();
  if (std::find(sections.begin(), sections.end(), key) != sections.end()) {
    detail::fail(origins, key, "is a table; set one of its keys (--set " + std::string(key) + ".<key>=value)");
  }
  if (detail::find_key(key) == nullptr) detail::fail(origins, key, detail::unknown_key_message(key, false));

  const auto dot = key.find('.');
  const std::string section_name(key.substr(0, dot));
  auto* section = root.get(section_name);
  if (section == nullptr) {
    section = root.insert(section_name, toml::table{}).first->second.as_table();
  } else if (!section->is_table()) {
    detail::Origins file(path);
    file.mark_line(section_name, static_cast<std::int64_t>(section->source().begin.line));
    detail::fail(file, section_name,
                 "expected a table [" + section_name + "], got " + detail::describe(*section) + " (needed by --set " +
                     std::string(key) + ")");
  }
  auto& table = *section->as_table();
  const auto partner = exclusive_partner(key);
  if (!partner.empty() && !origins.overridden(partner)) table.erase(partner.substr(partner.find('.') + 1));
  insert_value(table, key.substr(dot + 1), assignment.substr(equals + 1));
}

std::string read_file(const std::string& path) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw InputError(path + ": cannot read scene file (" + std::strerror(errno) + ")");
  std::string text;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, n);
  if (std::ferror(file.get()) != 0) throw InputError(path + ": cannot read scene file (" + std::strerror(errno) + ")");
  return text;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& path, const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(path));
  } catch (const toml::parse_error& error) {
    std::string description(error.description());
    for (auto& c : description) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    const auto line = error.source().begin.line;
    throw InputError(path + (line > 0 ? ":" + std::to_string(line) : "") + ": TOML syntax error: " + description);
  }
  detail::Origins origins(path);
  for (const auto& assignment : overrides) apply_override(root, assignment, path, origins);

  Scene scene;
  scene.source = path;
  detail::read_scene_table(root, scene, origins);
  detail::validate(scene, origins);
  resolve(scene);
  return scene;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  Scene scene = parse_scene(read_file(path), path, overrides);
  // A relative run.initial names a file beside the scene (input/default.toml ships its steady
  // state that way); one that is not there is taken from the working directory.
  if (!scene.run.initial.empty() && std::filesystem::path(scene.run.initial).is_relative()) {
    const auto beside = std::filesystem::path(path).parent_path() / scene.run.initial;
    if (std::filesystem::exists(beside)) scene.run.initial = beside.string();
  }
  return scene;
}

}  // namespace bagnold::config

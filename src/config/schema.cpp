// SPDX-License-Identifier: MIT
#include "schema.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "bagnold/config/load.hpp"
#include "suggest.hpp"
#include "text.hpp"

namespace bagnold::config::detail {

std::string Origins::where(std::string_view path) const {
  if (overridden(path)) return "--set " + std::string(path);
  auto line = lines_.find(path);
  if (line == lines_.end()) line = lines_.find(path.substr(0, path.find('.')));
  if (line == lines_.end()) return file_;
  return file_ + ":" + std::to_string(line->second);
}

void fail(const Origins& origins, std::string_view path, std::string_view what) {
  const std::string key = origins.overridden(path) ? "" : std::string(path) + ": ";
  throw InputError(origins.where(path) + ": " + key + std::string(what));
}

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// An interval of admissible values; infinite ends are open. An upper end with a cap reason is a
// sanity bound (a typo guard, far beyond any physical scene): it is named only to values above it.
struct Range {
  double lo = -inf;
  double hi = inf;
  bool lo_open = false;
  bool hi_open = false;
  std::string_view cap = {};

  bool contains(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  bool above(double v) const { return !cap.empty() && std::isfinite(v) && v > hi; }
  Range uncapped() const { return cap.empty() ? *this : Range{lo, inf, lo_open, false}; }

  std::string describe(std::string_view noun) const {
    const std::string article = noun == "integer" ? "an " : "a ";
    const bool positive_integer = noun == "integer" && lo == 1.0 && !lo_open;
    if (hi == inf && (lo == 0.0 || positive_integer)) {
      return (lo_open || positive_integer ? "a positive " : "a non-negative ") + std::string(noun);
    }
    if (hi == inf) return article + std::string(noun) + (lo_open ? " > " : " >= ") + format_number(lo);
    return article + std::string(noun) + " in " + (lo_open ? "(" : "[") + format_number(lo) + ", " +
           format_number(hi) + (hi_open ? ")" : "]");
  }
};

constexpr Range positive{0.0, inf, true, false};
constexpr Range non_negative{0.0, inf, false, false};
constexpr Range at_least_one{1.0, inf, false, false};
constexpr Range fraction{0.0, 1.0, true, false};
constexpr double max_count = 1e9;
constexpr double max_steps = 1e15;
constexpr std::string_view steps_cap = "larger counts are typos, and would overflow the step counter";
constexpr Range step_count{0.0, max_steps, false, false, steps_cap};
constexpr Range step_interval{1.0, max_steps, false, false, steps_cap};

std::string expected(const Range& range, std::string_view noun, const toml::node& got, std::string_view why) {
  std::optional<double> value;
  if (const auto* f = got.as_floating_point()) value = f->get();
  if (const auto* i = got.as_integer()) value = static_cast<double>(i->get());
  if (value && range.above(*value)) {
    const std::string article = noun == "integer" ? "an " : "a ";
    return "expected " + article + std::string(noun) + " at most " + format_number(range.hi) + ", got " +
           describe(got) + " (" + std::string(range.cap) + ")";
  }
  std::string message = "expected " + range.uncapped().describe(noun) + ", got " + describe(got);
  if (!why.empty()) message += " (" + std::string(why) + ")";
  return message;
}

std::optional<double> as_number(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

double read_number(const toml::node& node, const Range& range, std::string_view why, std::string_view path,
                   const Origins& origins) {
  const auto value = as_number(node);
  if (!value || !range.contains(*value)) fail(origins, path, expected(range, "number", node, why));
  return *value;
}

std::int64_t read_integer(const toml::node& node, const Range& range, std::string_view why, std::string_view path,
                          const Origins& origins) {
  const auto* value = node.as_integer();
  if (value == nullptr || !range.contains(static_cast<double>(value->get()))) {
    fail(origins, path, expected(range, "integer", node, why));
  }
  return value->get();
}

template <class Access>
Key number(std::string_view path, Access access, Range range, std::string_view why = {}) {
  return {path,
          [=](const toml::node& node, Scene& scene, const Origins& origins) {
            access(scene) = read_number(node, range, why, path, origins);
          },
          [=](const Scene& scene) -> std::optional<std::string> { return toml_float(access(scene)); },
          {}};
}

template <class Access>
Key optional_number(std::string_view path, Access access, Range range, std::string_view absent_note) {
  return {path,
          [=](const toml::node& node, Scene& scene, const Origins& origins) {
            access(scene) = read_number(node, range, {}, path, origins);
          },
          [=](const Scene& scene) -> std::optional<std::string> {
            const auto& value = access(scene);
            if (!value) return std::nullopt;
            return toml_float(*value);
          },
          absent_note};
}

template <class Access>
Key integer(std::string_view path, Access access, Range range, std::string_view why = {}) {
  return {path,
          [=](const toml::node& node, Scene& scene, const Origins& origins) {
            using Field = std::remove_reference_t<decltype(access(scene))>;
            access(scene) = static_cast<Field>(read_integer(node, range, why, path, origins));
          },
          [=](const Scene& scene) -> std::optional<std::string> { return std::to_string(access(scene)); },
          {}};
}

template <class Access>
Key number_pair(std::string_view path, Access access, Range range) {
  return {path,
          [=](const toml::node& node, Scene& scene, const Origins& origins) {
            const auto* array = node.as_array();
            const std::string what = "expected [x, y] with x and y each " + range.uncapped().describe("number") +
                                     (range.cap.empty() ? "" : " at most " + format_number(range.hi)) +
                                     ", got " + describe(node);
            if (array == nullptr || array->size() != 2) fail(origins, path, what);
            for (std::size_t i = 0; i < 2; ++i) {
              const auto value = as_number(*array->get(i));
              if (!value || !range.contains(*value)) fail(origins, path, what);
              access(scene)[i] = *value;
            }
          },
          [=](const Scene& scene) -> std::optional<std::string> {
            return "[" + toml_float(access(scene)[0]) + ", " + toml_float(access(scene)[1]) + "]";
          },
          {}};
}

template <class Access>
Key integer_pair(std::string_view path, Access access, Range range) {
  return {path,
          [=](const toml::node& node, Scene& scene, const Origins& origins) {
            const auto* array = node.as_array();
            const std::string what = "expected [x, y] with x and y each " + range.uncapped().describe("integer") +
                                     (range.cap.empty() ? "" : " at most " + format_number(range.hi)) +
                                     ", got " + describe(node);
            if (array == nullptr || array->size() != 2) fail(origins, path, what);
            for (std::size_t i = 0; i < 2; ++i) {
              const auto* value = array->get(i)->as_integer();
              if (value == nullptr || !range.contains(static_cast<double>(value->get()))) fail(origins, path, what);
              access(scene)[i] = value->get();
            }
          },
          [=](const Scene& scene) -> std::optional<std::string> {
            return "[" + std::to_string(access(scene)[0]) + ", " + std::to_string(access(scene)[1]) + "]";
          },
          {}};
}

// check returns what was expected where the text is not acceptable, "" where it is.
using TextCheck = std::string (*)(std::string_view);

template <class Access>
Key text(std::string_view path, Access access, TextCheck check = nullptr) {
  return {path,
          [=](const toml::node& node, Scene& scene, const Origins& origins) {
            const auto* value = node.as_string();
            if (value == nullptr) fail(origins, path, "expected a string, got " + describe(node));
            if (check != nullptr) {
              const std::string problem = check(value->get());
              if (!problem.empty()) fail(origins, path, problem + ", got " + describe(node));
            }
            access(scene) = value->get();
          },
          [=](const Scene& scene) -> std::optional<std::string> { return toml_string(access(scene)); },
          {}};
}

template <class E, class Access>
Key choice(std::string_view path, Access access, std::vector<std::pair<std::string_view, E>> names) {
  return {path,
          [=](const toml::node& node, Scene& scene, const Origins& origins) {
            const auto* value = node.as_string();
            std::vector<std::string_view> spelled;
            for (const auto& [name, kind] : names) {
              if (value != nullptr && value->get() == name) {
                access(scene) = kind;
                return;
              }
              spelled.push_back(name);
            }
            std::string what = "expected one of";
            for (const auto name : spelled) what += (name == spelled.front() ? " " : ", ") + toml_string(name);
            what += ", got " + describe(node);
            if (value != nullptr) {
              if (const auto guess = closest(value->get(), spelled)) {
                what += " (did you mean " + toml_string(*guess) + "?)";
              }
            }
            fail(origins, path, what);
          },
          [=](const Scene& scene) -> std::optional<std::string> {
            for (const auto& [name, kind] : names) {
              if (kind == access(scene)) return toml_string(name);
            }
            return std::nullopt;
          },
          {}};
}

Key with_note(Key key, std::string_view note) {
  key.note = note;
  return key;
}

std::string wall_clock_check(std::string_view text) {
  // "" or H...H:MM:SS with at least two hour digits; minutes and seconds below 60.
  const auto digits = [&](std::size_t from, std::size_t count) {
    return std::all_of(text.begin() + static_cast<std::ptrdiff_t>(from),
                       text.begin() + static_cast<std::ptrdiff_t>(from + count),
                       [](char c) { return c >= '0' && c <= '9'; });
  };
  if (text.empty()) return {};
  const std::size_t n = text.size();
  const bool shaped = n >= 8 && text[n - 3] == ':' && text[n - 6] == ':' && digits(0, n - 6) &&
                      digits(n - 5, 2) && digits(n - 2, 2) && text[n - 5] < '6' && text[n - 2] < '6';
  return shaped ? std::string{} : R"(expected "" or HH:MM:SS (e.g. "23:50:00"))";
}

std::string path_check(std::string_view text) { return text.empty() ? "expected a directory path" : ""; }

constexpr std::string_view count_limit = "at most 10^9: larger sizes are refused as typos";
constexpr std::string_view box_limit =
    "a periodic length below 3 d is smaller than the interaction range plus skin on both sides of a particle";
constexpr Range box_length{3.0, 1e4, false, false, "a base longer than 10^4 d would hold more than 10^8 particles"};

}  // namespace

const std::vector<Key>& scene_keys() {
  static const std::vector<Key> keys = {
      choice("scene.kind", [](auto& s) -> auto& { return s.kind; },
             std::vector<std::pair<std::string_view, SceneKind>>{{"chute", SceneKind::chute},
                                                                  {"shear_box", SceneKind::shear_box}}),
      integer("particles.count", [](auto& s) -> auto& { return s.particles.count; }, {1.0, max_count},
              count_limit),
      number("box.base_x", [](auto& s) -> auto& { return s.box.base_x; }, box_length, box_limit),
      number("box.base_z", [](auto& s) -> auto& { return s.box.base_z; }, box_length, box_limit),
      choice("contact.law", [](auto& s) -> auto& { return s.contact.law; },
             std::vector<std::pair<std::string_view, LawKind>>{{"linear", LawKind::linear},
                                                                {"hertz", LawKind::hertz}}),
      number("contact.k_n", [](auto& s) -> auto& { return s.contact.k_n; }, {0.0, 1e12, true, false,
              "in m g / d or m g / d^1.5: a stiffer contact makes dt smaller than 10^-7 sqrt(d/g)"}),
      optional_number("contact.e_n", [](auto& s) -> auto& { return s.contact.e_n; }, fraction,
                      "e_n not given: it follows from gamma_n (A7)"),
      optional_number("contact.gamma_n", [](auto& s) -> auto& { return s.contact.gamma_n; }, non_negative,
                      "gamma_n not given: it follows from e_n (A6, A7)"),
      number("contact.kt_over_kn", [](auto& s) -> auto& { return s.contact.kt_over_kn; }, {0.0, 1.0},
             "k_t above k_n means a negative Poisson ratio, and dt, set by the normal contact, would not "
             "resolve the tangential oscillation"),
      number("contact.gamma_t", [](auto& s) -> auto& { return s.contact.gamma_t; }, non_negative),
      optional_number("contact.mu", [](auto& s) -> auto& { return s.contact.mu; }, {0.0, 10.0},
                      "mu not given: no Coulomb cap"),
      number("chute.angle_deg", [](auto& s) -> auto& { return s.chute.angle_deg; }, {0.0, 90.0, true, true}),
      integer("chute.base_layers", [](auto& s) -> auto& { return s.chute.base_layers; }, {1.0, 1000.0}),
      number("chute.initial_temperature", [](auto& s) -> auto& { return s.chute.initial_temperature; },
             non_negative, "in g d: the mean square of each velocity component given after the pour"),
      number("run.dt_factor", [](auto& s) -> auto& { return s.run.dt_factor; }, {0.0, 0.5, true, false},
             "dt = dt_factor * t_c; above 0.5 a contact lasts fewer than two steps"),
      integer("run.equilibrate_steps", [](auto& s) -> auto& { return s.run.equilibrate_steps; }, step_count),
      integer("run.steps", [](auto& s) -> auto& { return s.run.steps; }, step_count),
      integer("run.sample_every", [](auto& s) -> auto& { return s.run.sample_every; }, step_interval),
      integer("run.thermo_every", [](auto& s) -> auto& { return s.run.thermo_every; }, step_interval),
      integer("run.seed", [](auto& s) -> auto& { return s.run.seed; }, non_negative),
      text("run.initial", [](auto& s) -> auto& { return s.run.initial; }),
      text("run.wall_limit", [](auto& s) -> auto& { return s.run.wall_limit; }, wall_clock_check),
      number("neighbor.skin", [](auto& s) -> auto& { return s.neighbor.skin; }, {0.0, 1.0, true, true},
             "Verlet skin in d"),
      text("output.dir", [](auto& s) -> auto& { return s.output.dir; }, path_check),
      integer("output.snapshot_every", [](auto& s) -> auto& { return s.output.snapshot_every; }, step_count),
      integer("output.checkpoint_every", [](auto& s) -> auto& { return s.output.checkpoint_every; },
              step_count),
      number("output.size_warning_gb", [](auto& s) -> auto& { return s.output.size_warning_gb; }, {0.0, 1e6, true, false, "a typo guard"},
             "a run whose output would be larger is warned about before it starts"),
      number("diagnostics.bin_width", [](auto& s) -> auto& { return s.diagnostics.bin_width; }, {0.05, 10.0},
             "in d: a profile resolves the layering of spheres with bins of about 1 d; narrower than 0.05 d "
             "a bin holds almost no particle centre, wider than 10 d there is no profile left"),
      number_pair("diagnostics.bulk", [](auto& s) -> auto& { return s.diagnostics.bulk; }, {0.0, 1e4, false, false, "the bulk lies within 10^4 d of the base"}),
      number("diagnostics.stop_at_rel_error", [](auto& s) -> auto& { return s.diagnostics.stop_at_rel_error; },
             {0.0, 1.0, false, true}, "0 = run all steps; otherwise a relative error, below 1"),
      choice("parallel.partitioner", [](auto& s) -> auto& { return s.parallel.partitioner; },
             std::vector<std::pair<std::string_view, Partitioner>>{{"grid", Partitioner::grid},
                                                                    {"metis", Partitioner::metis}}),
      integer_pair("parallel.grid", [](auto& s) -> auto& { return s.parallel.grid; }, {0.0, 1e6}),
      number("parallel.rebalance_threshold", [](auto& s) -> auto& { return s.parallel.rebalance_threshold; },
             {1.0, 100.0}, "the ratio of the largest rank load to the mean"),
      number("shear_box.phi", [](auto& s) -> auto& { return s.shear_box.phi; }, {0.0, 0.64, true, true},
             "random close packing is about 0.64"),
      integer("shear_box.count", [](auto& s) -> auto& { return s.shear_box.count; }, {1.0, max_count},
              count_limit),
      number("shear_box.e_n", [](auto& s) -> auto& { return s.shear_box.e_n; }, fraction),
      number("shear_box.e_t", [](auto& s) -> auto& { return s.shear_box.e_t; }, {-1.0, 1.0},
             "1 perfectly rough, -1 smooth"),
      number("shear_box.shear_rate", [](auto& s) -> auto& { return s.shear_box.shear_rate; }, non_negative),
      number("shear_box.collisions_per_particle",
             [](auto& s) -> auto& { return s.shear_box.collisions_per_particle; }, non_negative),
      number("shear_box.equilibrate_collisions_per_particle",
             [](auto& s) -> auto& { return s.shear_box.equilibrate_collisions_per_particle; }, non_negative),
      number("shear_box.tc_duration", [](auto& s) -> auto& { return s.shear_box.tc_duration; }, non_negative),
      with_note(choice("shear_box.start", [](auto& s) -> auto& { return s.shear_box.start; },
                       std::vector<std::pair<std::string_view, ShearBoxStart>>{{"random", ShearBoxStart::random},
                                                                               {"fcc", ShearBoxStart::fcc}}),
                "\"random\": compressed random packing; \"fcc\": lattice at phi, count = 4 n^3"),
  };
  return keys;
}

const Key* find_key(std::string_view path) {
  const auto& keys = scene_keys();
  const auto key = std::find_if(keys.begin(), keys.end(), [&](const Key& k) { return k.path == path; });
  return key == keys.end() ? nullptr : &*key;
}

const std::vector<std::string_view>& section_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> sections;
    for (const auto& key : scene_keys()) {
      const auto section = key.path.substr(0, key.path.find('.'));
      if (std::find(sections.begin(), sections.end(), section) == sections.end()) sections.push_back(section);
    }
    return sections;
  }();
  return names;
}

bool read_by(std::string_view path, SceneKind kind) {
  // The shear box reads its own table, the seed of its packing, where its results go and when to
  // checkpoint (output.checkpoint_every in collisions, run.wall_limit); the chute reads everything
  // but the shear box's table.
  if (path == "scene.kind" || path == "run.seed" || path == "output.dir" || path == "output.checkpoint_every" ||
      path == "run.wall_limit")
    return true;
  return path.starts_with("shear_box.") == (kind == SceneKind::shear_box);
}

std::string_view kind_name(SceneKind kind) { return kind == SceneKind::chute ? "chute" : "shear_box"; }

const std::vector<ResolvedValue>& resolved_values() {
  using S = const Scene&;
  static const std::vector<ResolvedValue> values = {
      {"t_c", SceneKind::chute, [](S s) { return toml_float(s.resolved.t_c); }},
      {"dt", SceneKind::chute, [](S s) { return toml_float(s.resolved.dt); }},
      {"e_n", SceneKind::chute, [](S s) { return toml_float(s.resolved.e_n); }},
      {"gamma_n", SceneKind::chute, [](S s) { return toml_float(s.resolved.gamma_n); }},
      {"k_t", SceneKind::chute, [](S s) { return toml_float(s.resolved.k_t); }},
      {"side", SceneKind::shear_box, [](S s) { return toml_float(s.resolved.side); }},
      {"image_speed", SceneKind::shear_box, [](S s) { return toml_float(s.resolved.image_speed); }},
      {"equilibrate_collisions", SceneKind::shear_box,
       [](S s) { return std::to_string(s.resolved.equilibrate_collisions); }},
      {"collisions", SceneKind::shear_box, [](S s) { return std::to_string(s.resolved.collisions); }},
  };
  return values;
}

namespace {

std::optional<std::string> guess_key(std::string_view path, bool is_table, const std::vector<std::string_view>& keys) {
  const auto dot = path.find('.');
  const auto section = path.substr(0, dot);
  const auto leaf = dot == std::string_view::npos ? path : path.substr(dot + 1);
  std::vector<std::string_view> same_section, elsewhere;
  for (const auto key : keys) {
    const auto key_section = key.substr(0, key.find('.'));
    (key_section == section ? same_section : elsewhere).push_back(key);
  }
  const auto leaf_of = [](std::string_view p) { return p.substr(p.find('.') + 1); };
  const auto closest_by_leaf = [&](const std::vector<std::string_view>& paths) -> std::optional<std::string> {
    std::vector<std::string_view> leaves;
    for (const auto p : paths) leaves.push_back(leaf_of(p));
    const auto guess = closest(leaf, leaves);
    if (!guess) return std::nullopt;
    return std::string(*std::find_if(paths.begin(), paths.end(), [&](auto p) { return leaf_of(p) == *guess; }));
  };

  const auto& sections = section_names();
  std::optional<std::string> guess;
  const bool known_section =
      std::find(sections.begin(), sections.end(), section) != sections.end();
  if (dot == std::string_view::npos && is_table) {
    if (auto s = closest(path, sections)) guess = "[" + *s + "]";
  } else if (dot == std::string_view::npos || known_section) {
    guess = closest_by_leaf(same_section);
    if (!guess) guess = closest_by_leaf(elsewhere);
  } else {
    guess = closest(path, keys);
  }
  return guess;
}

}  // namespace

std::string unknown_key_message(std::string_view path, bool is_table, std::optional<SceneKind> kind) {
  const auto dot = path.find('.');
  const auto leaf = dot == std::string_view::npos ? path : path.substr(dot + 1);
  const auto& sections = section_names();
  if (dot != std::string_view::npos && std::find(sections.begin(), sections.end(), leaf) != sections.end()) {
    return "unknown key ([" + std::string(leaf) + "] is a table of its own)";
  }
  std::vector<std::string_view> all, of_kind;
  for (const auto& key : scene_keys()) {
    all.push_back(key.path);
    if (kind && read_by(key.path, *kind)) of_kind.push_back(key.path);
  }
  std::string message = is_table ? "unknown table" : "unknown key";
  if (const auto guess = guess_key(path, is_table, kind ? of_kind : all)) return message + " (did you mean " + *guess + "?)";
  if (!kind) return message;
  // Only a key the scene's kind does not read is close: naming it bare would lead to the next refusal.
  const SceneKind other = *kind == SceneKind::chute ? SceneKind::shear_box : SceneKind::chute;
  if (const auto guess = guess_key(path, is_table, all); guess && !is_table && read_by(*guess, other)) {
    return message + " (" + *guess + " is close, but a " + std::string(kind_name(other)) + " key: a " +
           std::string(kind_name(*kind)) + " scene does not read it)";
  }
  return message;
}

void read_scene_table(const toml::table& root, Scene& scene, Origins& origins) {
  struct Item {
    std::string path;
    const toml::node* node;
    std::int64_t order;
  };
  std::vector<Item> items;
  const auto add = [&](std::string path, const toml::node& node) {
    const auto line = static_cast<std::int64_t>(node.source().begin.line);
    if (!origins.overridden(path) && line > 0) origins.mark_line(path, line);
    const auto order = origins.overridden(path) ? std::numeric_limits<std::int64_t>::max() : line;
    items.push_back({std::move(path), &node, order});
  };
  const auto is_section = [](std::string_view name) {
    return name == "resolved" ||
           std::find(section_names().begin(), section_names().end(), name) != section_names().end();
  };
  for (auto&& [name, node] : root) {
    const std::string section(name.str());
    if (is_section(section) && node.is_table()) {
      const auto line = static_cast<std::int64_t>(node.source().begin.line);
      if (line > 0) origins.mark_line(section, line);
      for (auto&& [key, value] : *node.as_table()) add(section + "." + std::string(key.str()), value);
    } else {
      add(section, node);
    }
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.order < b.order; });

  // The kind decides which keys are read, wherever in the file it is given.
  const auto kind =
      std::find_if(items.begin(), items.end(), [](const Item& item) { return item.path == "scene.kind"; });
  if (kind != items.end()) find_key("scene.kind")->read(*kind->node, scene, origins);
  const auto not_read = [&](const std::string& path) {
    const std::string name(kind_name(scene.kind));
    const std::string hint = scene.kind == SceneKind::shear_box
                                 ? "; a shear_box scene reads [shear_box], run.seed, run.wall_limit, output.dir and output.checkpoint_every"
                                 : "; [shear_box] is read by a shear_box scene alone";
    fail(origins, path,
         "not read by a " + name + " scene (scene.kind = " + toml_string(name) + ", " +
             origins.source_of("scene.kind") + ")" + hint);
  };

  for (const auto& item : items) {
    if (is_section(item.path)) {
      fail(origins, item.path, "expected a table [" + item.path + "], got " + describe(*item.node));
    }
    if (item.path.starts_with("resolved.")) {
      const auto leaf = std::string_view(item.path).substr(9);
      const auto& values = resolved_values();
      const auto value = std::find_if(values.begin(), values.end(), [&](const auto& v) { return v.name == leaf; });
      if (value == values.end()) {
        std::string names;
        for (const auto& v : values) {
          if (v.kind == scene.kind) names += (names.empty() ? "" : ", ") + std::string(v.name);
        }
        fail(origins, item.path, "unknown key ([resolved] of a " + std::string(kind_name(scene.kind)) +
                                     " scene holds only " + names + ")");
      }
      if (value->kind != scene.kind) not_read(item.path);
      if (!as_number(*item.node)) fail(origins, item.path, "expected a number, got " + describe(*item.node));
      continue;
    }
    const Key* key = find_key(item.path);
    if (key == nullptr) fail(origins, item.path, unknown_key_message(item.path, item.node->is_table(), scene.kind));
    if (!read_by(key->path, scene.kind)) not_read(item.path);
    key->read(*item.node, scene, origins);
  }
}

}  // namespace bagnold::config::detail

// SPDX-License-Identifier: MIT
#include "advise.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <ostream>
#include <spdlog/fmt/fmt.h>
#include <sstream>

#include "bagnold/config/load.hpp"
#include "bagnold/contact/registry.hpp"
#include "bagnold/dem/binary_collision.hpp"

namespace bagnold::app {

extern const char* const kShippedSpeedAccuracy;

namespace {

using config::InputError;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

std::string trim(std::string s) {
  const auto first = s.find_first_not_of(" \t\r");
  const auto last = s.find_last_not_of(" \t\r");
  return first == std::string::npos ? "" : s.substr(first, last - first + 1);
}

// The observables the campaign charts, in the order advise prints them.
const std::vector<std::pair<std::string, std::string>> kObservables = {
    {"phi", "phi"}, {"coordination", "coordination"}, {"T_star", "T*"}, {"D_star", "D*"},
    {"nu_star", "nu/gammadot"}, {"B_xx", "B_xx"}, {"B_yy", "B_yy"}, {"B_xy", "B_xy"},
    {"tan_theta_measured", "-sigma_xy/sigma_yy"}, {"omega_ratio", "Omega_z/gammadot"},
    {"force_ratio", "force ratio"}, {"q6", "Q6"}};

// The paper's line between binary and multibody contact (Sec. III, on Z_n): more than a tenth of
// the particles touching three or more others at once.
constexpr double kMultibodyZ3 = 0.1;

// Steps the integration check tries (the range the campaign scans).
const double kDtFactors[] = {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5};

std::string model_of(const config::Scene& scene) {
  return std::string(scene.contact.law == config::LawKind::hertz ? "hertz" : "linear") +
         (scene.contact.mu ? "_mu" : "_frictionless");
}

// The campaign's rows a recommendation may use: finished steady, with a step that keeps a
// binary collision's e_n within the tolerance (postproc/speed_accuracy.py, usable()).
bool usable(const SpeedAccuracyTable& t, std::size_t r, double tolerance) {
  return t.rows[r][t.column("status")] == "steady" && std::abs(t.number(r, "restitution_error")) <= tolerance &&
         std::isfinite(t.number(r, "cost"));
}

void integration_part(const config::Scene& scene, double tolerance, std::ostream& out) {
  out << fmt::format("One binary collision at this scene's law (k_n = {:g}, impact 1 sqrt(g d)), integrated by the "
                     "engine, against dt = {:g} t_c:\n",
                     scene.contact.k_n, dem::IntegrationCheck::kReferenceFactor);
  out << "  dt_factor   e_n error   t_c error\n";
  double largest = 0.0;  // below the first step that fails
  bool failed = false;
  const dem::BinaryCollision reference = dem::reference_collision(scene);
  for (const double f : kDtFactors) {
    config::Scene at = scene;
    at.run.dt_factor = f;
    config::resolve(at);
    const dem::IntegrationCheck c = dem::integration_check(at, reference);
    const bool ok = std::abs(c.restitution_error()) <= tolerance;
    failed = failed || !ok;
    if (!failed) largest = f;
    out << fmt::format("  {:<9g} {:>+8.2f} %  {:>+8.2f} %{}\n", f, 100 * c.restitution_error(),
                       100 * c.contact_time_error(), ok ? "" : "   outside the tolerance");
  }
  out << fmt::format("  largest dt_factor keeping e_n within {:g} %: {:g} (this scene: {:g})\n\n", 100 * tolerance,
                     largest, scene.run.dt_factor);
}

void campaign_part(const config::Scene& scene, const SpeedAccuracyTable& t, double tolerance, std::ostream& out) {
  auto about = [&](const std::string& key) {
    const auto it = t.about.find(key);
    return it == t.about.end() ? std::string("?") : it->second;
  };
  out << fmt::format("Campaign table {}: {}, e_n {}, {} deg, {} flowing spheres; reference (the hard-particle "
                     "limit): {}\n",
                     t.source, about("law"), about("e_n"), about("angle_deg"), about("particles"), about("reference"));
  // A short run measures a stiff flow early in its relaxation: say how short the table's were.
  const auto lengths = t.about.find("run lengths (sqrt(d/g), equilibration included)");
  if (lengths != t.about.end())
    out << "  note: the table's runs are " << lengths->second
        << " sqrt(d/g) long, start-up included; a stiff frictionless chute of the Table II campaign keeps "
           "relaxing at 2e8 for hundreds of sqrt(d/g) (docs/speed-accuracy.md), so the stiff rows and the limit "
           "may describe an early state\n";
  std::vector<std::string> differences;
  if (about("law") != model_of(scene)) differences.push_back("law " + model_of(scene));
  auto differs = [&](const std::string& key, double value) {
    const double table_value = std::strtod(about(key).c_str(), nullptr);
    return std::abs(table_value - value) > 1e-6 * std::max(1.0, std::abs(value));
  };
  if (differs("e_n", scene.resolved.e_n)) differences.push_back(fmt::format("e_n {:g}", scene.resolved.e_n));
  if (differs("angle_deg", scene.chute.angle_deg))
    differences.push_back(fmt::format("angle {:g} deg", scene.chute.angle_deg));
  if (!differences.empty()) {
    std::string list;
    for (const auto& d : differences) list += (list.empty() ? "" : ", ") + d;
    out << "  note: this scene differs from the campaign's (" << list
        << "): the choices below are the campaign's, indicative only; run cluster/speed_accuracy.py on this scene "
           "and pass its table with --table\n";
  }
  const double particles = static_cast<double>(scene.particles.count);
  out << fmt::format("  cheapest setting within {:g} % of the limit, cost for this scene's {:g} spheres:\n",
                     100 * tolerance, particles);
  out << "  observable            k_n     dt_factor   core-h per 1000 sqrt(d/g)   deviation\n";
  for (const auto& [key, label] : kObservables) {
    std::size_t best = t.rows.size();
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (!usable(t, r, tolerance) || !(std::abs(t.number(r, key + "_dev")) <= tolerance)) continue;
      if (best == t.rows.size() || t.number(r, "cost") < t.number(best, "cost")) best = r;
    }
    if (best == t.rows.size()) {
      out << fmt::format("  {:<21} none within the tolerance\n", label);
      continue;
    }
    const double dev = t.number(best, key + "_dev"), err = t.number(best, key + "_dev_err");
    // Where the limit is zero (the coordination number) the table's deviation is x - x_inf, not a fraction.
    const bool absolute = about("limit " + key).ends_with("deviation absolute");
    const std::string deviation = absolute ? fmt::format("{:+7.3f} ± {:5.3f} (absolute)", dev, err)
                                           : fmt::format("{:+6.1f} ± {:4.1f} %", 100 * dev, 100 * err);
    out << fmt::format("  {:<21} {:<7g} {:<11g} {:<27.3g} {}{}\n", label, t.number(best, "k_n"),
                       t.number(best, "dt_factor"), t.number(best, "cost") * particles * 1000.0 / 3600.0, deviation,
                       dev == 0.0 ? "  (the reference itself)" : err > tolerance ? "  unresolved" : "");
  }
  out << "  (unresolved: the campaign's error bar is wider than the tolerance; longer runs would decide)\n";
  out << "  where the campaign's integration failed, or its contacts were not binary:\n";
  std::vector<double> ks;
  for (std::size_t r = 0; r < t.rows.size(); ++r) ks.push_back(t.number(r, "k_n"));
  std::sort(ks.begin(), ks.end());
  ks.erase(std::unique(ks.begin(), ks.end()), ks.end());
  for (const double k : ks) {
    std::string line;
    double z3_min = 1e300, z3_max = -1e300;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (t.number(r, "k_n") != k) continue;
      const std::string& status = t.rows[r][t.column("status")];
      const double f = t.number(r, "dt_factor"), e_error = t.number(r, "restitution_error");
      if (status == "blow_up") line += fmt::format("; {:g}: blew up (exit 3)", f);
      else if (status != "steady") line += fmt::format("; {:g}: not steady ({})", f, status);
      else if (std::abs(e_error) > tolerance) line += fmt::format("; {:g}: e_n {:+.1f} %", f, 100 * e_error);
      else if (const double z3 = t.number(r, "z3plus"); z3 > kMultibodyZ3) {
        z3_min = std::min(z3_min, z3);
        z3_max = std::max(z3_max, z3);
      }
    }
    if (z3_max > kMultibodyZ3)
      line += fmt::format("; multibody at the other steps (Z_3+ = {:.2f}-{:.2f} > {:g})", z3_min, z3_max, kMultibodyZ3);
    if (!line.empty()) out << fmt::format("    k_n = {:g}: dt_factor {}\n", k, line.substr(2));
  }
}

}  // namespace

std::size_t SpeedAccuracyTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw InputError(source + ": the table has no column '" + name + "'");
  return static_cast<std::size_t>(it - columns.begin());
}

double SpeedAccuracyTable::number(std::size_t row, const std::string& name) const {
  const std::string& cell = rows[row][column(name)];
  if (cell == "nan") return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0')
    throw InputError(fmt::format("{}:{}: column '{}': expected a number, got '{}'", source, lines[row], name, cell));
  return v;
}

SpeedAccuracyTable parse_speed_accuracy(const std::string& text, const std::string& source) {
  SpeedAccuracyTable t;
  t.source = source;
  std::stringstream in(text);
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (trim(line).empty()) continue;
    if (line[0] == '#') {
      const auto colon = line.find(':');
      if (colon != std::string::npos) t.about[trim(line.substr(1, colon - 1))] = trim(line.substr(colon + 1));
      continue;
    }
    auto cells = split(line);
    for (auto& c : cells) c = trim(c);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw InputError(fmt::format("{}:{}: expected {} comma-separated values, found {}", source, line_no,
                                   t.columns.size(), cells.size()));
    t.rows.push_back(std::move(cells));
    t.lines.push_back(line_no);
  }
  if (t.rows.empty()) throw InputError(source + ": expected a header line and at least one row of settings");
  // Every column advise reads, and every value in them, checked now: one error line, before output.
  for (const char* name : {"k_n", "dt_factor", "cost", "restitution_error", "z3plus"})
    for (std::size_t r = 0; r < t.rows.size(); ++r) t.number(r, name);
  t.column("status");
  for (const auto& [key, label] : kObservables) {
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      t.number(r, key + "_dev");
      t.number(r, key + "_dev_err");
    }
  }
  return t;
}

SpeedAccuracyTable read_speed_accuracy(const std::string& path) {
  if (path.empty()) return parse_speed_accuracy(kShippedSpeedAccuracy, "the shipped table (default chute)");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the speed-accuracy table");
  std::stringstream text;
  text << in.rdbuf();
  return parse_speed_accuracy(text.str(), path);
}

void advise(const config::Scene& scene, const SpeedAccuracyTable& table, double tolerance, std::ostream& out) {
  if (scene.kind != config::SceneKind::chute)
    throw InputError(scene.source + ": scene.kind = \"shear_box\": advise is for soft-sphere (chute) scenes; the "
                                    "event-driven engine has no stiffness or time step to choose");
  out << fmt::format("advise: {}: {}, k_n = {:g}, e_n = {:g}, theta = {:g} deg, {} flowing spheres, dt_factor = {:g}; "
                     "tolerance {:g} %\n\n",
                     scene.source, contact::law_name(scene), scene.contact.k_n, scene.resolved.e_n,
                     scene.chute.angle_deg, scene.particles.count, scene.run.dt_factor, 100 * tolerance);
  integration_part(scene, tolerance, out);
  campaign_part(scene, table, tolerance, out);
}

}  // namespace bagnold::app

// SPDX-License-Identifier: MIT
#include "bagnold/ed/shear_box.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "bagnold/core/particles.hpp"
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/measurements.hpp"
#include "bagnold/ed/packing.hpp"

namespace bagnold::ed {

namespace {

constexpr int kBlocks = 4;
constexpr double kForever = std::numeric_limits<double>::infinity();
constexpr double kSortEvery = 20.0;  // collisions per particle between renumberings (memory locality)

void validate(const config::ShearBoxSpec& s) {
  auto bad = [](const std::string& key, const std::string& why) {
    throw std::invalid_argument("shear_box." + key + ": " + why);
  };
  if (!(s.phi > 0.0 && s.phi <= 0.62)) bad("phi", "must lie in (0, 0.62]");
  if (s.count < 2) bad("count", "needs at least 2 particles");
  if (box_length(static_cast<std::size_t>(s.count), s.phi) < 4.0 * kDiameter * (1.0 + 1e-6))
    bad("count", "box side below 4 d: use more particles or a lower phi");
  if (!(s.e_n >= 0.0 && s.e_n <= 1.0)) bad("e_n", "must lie in [0, 1]");
  if (!(s.e_t >= -1.0 && s.e_t <= 1.0)) bad("e_t", "must lie in [-1, 1]");
  if (!std::isfinite(s.shear_rate)) bad("shear_rate", "must be finite");
  if (s.shear_rate == 0.0 && (s.e_n != 1.0 || std::abs(s.e_t) != 1.0))
    bad("shear_rate", "0 (equilibrium) needs elastic particles: e_n = 1 and e_t = 1 or -1");
  if (!(s.collisions_per_particle > 0.0)) bad("collisions_per_particle", "must be positive");
  if (!(s.equilibrate_collisions_per_particle >= 0.0)) bad("equilibrate_collisions_per_particle", "must be >= 0");
  if (!(s.tc_duration >= 0.0)) bad("tc_duration", "must be >= 0");
}

// Initial fluctuations at temperature T about the streaming flow, spins about −γ̇/2 (Fig. 16).
Engine start_engine(const config::ShearBoxSpec& spec, const Packing& packing, std::mt19937_64& rng) {
  const std::size_t n = packing.positions.size();
  const double gamma = spec.shear_rate;
  const double temperature = gamma == 0.0 ? 1.0 : 4.0 * gamma * gamma;
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Vec3> velocities(n), spins(n);
  Vec3 mean;
  for (std::size_t i = 0; i < n; ++i) {
    velocities[i] = std::sqrt(temperature / kMass) * Vec3{gauss(rng), gauss(rng), gauss(rng)};
    spins[i] = std::sqrt(temperature / kInertia) * Vec3{gauss(rng), gauss(rng), gauss(rng)};
    spins[i].z -= 0.5 * gamma;
    mean += velocities[i];
  }
  mean *= 1.0 / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    velocities[i] -= mean;
    velocities[i].x += gamma * (packing.positions[i].y - 0.5 * packing.length);
  }
  EngineParams params;
  params.length = packing.length;
  params.e_n = spec.e_n;
  params.e_t = spec.e_t;
  params.shear_rate = gamma;
  params.tc_duration = spec.tc_duration;
  return Engine(params, packing.positions, std::move(velocities), std::move(spins));
}

double instantaneous_temperature(const Engine& engine) {
  ShearBoxRecorder probe(1.0);
  probe.begin_block(0.0);
  probe.sample(engine);
  return block_temperature(probe.blocks().back());
}

MeanErr mean_err(const std::vector<double>& values) {
  MeanErr m;
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  double ss = 0.0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.err = values.size() > 1 ? 2.0 * std::sqrt(ss / static_cast<double>(values.size() - 1)) : 0.0;
  return m;
}

class Stage {
 public:
  Stage(std::string name, const Progress& progress, std::uint64_t begin, std::uint64_t end)
      : name_(std::move(name)), progress_(progress), begin_(begin), end_(end) {}
  void report(const Engine& engine, double collisions_per_s) {
    if (!progress_ || end_ == begin_) return;
    const double done = static_cast<double>(engine.collisions() - begin_) / static_cast<double>(end_ - begin_);
    if (done < next_) return;
    std::ostringstream line;
    line << "shear_box " << name_ << ": " << static_cast<int>(100.0 * done + 0.5) << "% (t = " << engine.time()
         << ", " << collisions_per_s << " collisions/s)";
    progress_(line.str());
    next_ += 0.1;
  }

 private:
  std::string name_;
  const Progress& progress_;
  std::uint64_t begin_, end_;
  double next_ = 0.1;
};

}  // namespace

ShearBoxResult run_shear_box(const config::ShearBoxSpec& spec, std::uint64_t seed, const Progress& progress) {
  validate(spec);
  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  const auto n = static_cast<std::size_t>(spec.count);
  ShearBoxResult result;

  const Packing packing = random_packing(n, spec.phi, seed, {}, progress);
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  Engine engine = start_engine(spec, packing, rng);
  const auto run_start = clock::now();
  auto rate = [&] {
    const double s = std::chrono::duration<double>(clock::now() - run_start).count();
    return s > 0.0 ? static_cast<double>(engine.collisions()) / s : 0.0;
  };
  auto fail = [&](RunStatus status) {
    result.flow_state = status == RunStatus::overlap ? "overlap" : "inelastic_collapse";
    result.failure_message = engine.failure_message();
    result.wall_s = std::chrono::duration<double>(clock::now() - wall_start).count();
    result.collisions_per_s = rate();
    return result;
  };
  const auto per_particle = [&](double c) { return static_cast<std::uint64_t>(std::llround(c * static_cast<double>(n))); };
  const std::uint64_t sort_interval = std::max<std::uint64_t>(per_particle(kSortEvery), 1);

  // Equilibration.
  const std::uint64_t equilibrated = per_particle(spec.equilibrate_collisions_per_particle);
  Stage equilibrate("equilibrate", progress, 0, equilibrated);
  while (engine.collisions() < equilibrated) {
    const RunStatus status = engine.run(std::min(equilibrated, engine.collisions() + sort_interval), kForever);
    if (status != RunStatus::ok) return fail(status);
    engine.sort_by_cell();
    equilibrate.report(engine, rate());
  }

  // Averaging: kBlocks blocks of equal collision count, snapshots every dt_sample (about one per N
  // collisions, i.e. two mean free times).
  double dt_sample;
  if (equilibrated > 0) {
    dt_sample = engine.time() * static_cast<double>(n) / static_cast<double>(equilibrated);
  } else {
    const double t0 = engine.time();
    const RunStatus status = engine.run(engine.collisions() + n, kForever);
    if (status != RunStatus::ok) return fail(status);
    dt_sample = engine.time() - t0;
  }
  ShearBoxRecorder recorder(std::sqrt(instantaneous_temperature(engine)));
  const std::uint64_t first = engine.collisions();
  const std::uint64_t total = std::max<std::uint64_t>(per_particle(spec.collisions_per_particle), kBlocks);
  Stage averaging("average", progress, first, first + total);
  const double t_average = engine.time();
  double next_sample = engine.time();
  std::uint64_t next_sort = first + sort_interval;
  for (int block = 0; block < kBlocks; ++block) {
    const std::uint64_t end = first + total * (block + 1) / kBlocks;
    recorder.begin_block(engine.time());
    while (engine.collisions() < end) {
      const RunStatus status = engine.run(std::min(end, next_sort), next_sample, &recorder);
      if (status != RunStatus::ok) return fail(status);
      if (engine.time() >= next_sample) {
        recorder.sample(engine);
        next_sample += dt_sample;
      }
      if (engine.collisions() >= next_sort) {
        engine.sort_by_cell();
        next_sort += sort_interval;
      }
      averaging.report(engine, rate());
    }
    if (recorder.blocks().back().samples == 0) recorder.sample(engine);
    recorder.end_block(engine.time());
  }
  const std::string overlap = engine.find_overlap();
  if (!overlap.empty()) {
    result.flow_state = "overlap";
    result.failure_message = overlap;
    return result;
  }

  // Summary.
  const BoxDescription box{n, engine.length(), spec.shear_rate};
  std::vector<std::vector<std::pair<std::string, double>>> values;
  double temperature = 0.0;
  WnDistribution wn = recorder.blocks().front().wn;
  for (std::size_t b = 0; b < recorder.blocks().size(); ++b) {
    values.push_back(block_values(recorder.blocks()[b], box));
    temperature += block_temperature(recorder.blocks()[b]) / kBlocks;
    if (b > 0) wn.merge(recorder.blocks()[b].wn);
  }
  for (std::size_t k = 0; k < values.front().size(); ++k) {
    std::vector<double> per_block;
    for (const auto& v : values) per_block.push_back(v[k].second);
    result.bulk.emplace_back(values.front()[k].first, mean_err(per_block));
  }
  result.wn_edges = wn.edges(temperature);
  result.wn_histogram = wn.density(temperature);
  result.flow_state = "steady";
  double q6 = 0.0;
  for (const auto& [name, value] : result.bulk)
    if (name == "q6") q6 = value.mean;
  result.order = q6 > kOrderedQ6 ? "ordered" : "random";
  result.collisions = engine.collisions() - first;
  result.sim_time = engine.time() - t_average;
  result.wall_s = std::chrono::duration<double>(clock::now() - wall_start).count();
  result.collisions_per_s = rate();
  return result;
}

}  // namespace bagnold::ed

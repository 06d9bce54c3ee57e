// SPDX-License-Identifier: MIT
#include "bagnold/ed/shear_box.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include "bagnold/core/particles.hpp"
#include "bagnold/ed/box_state.hpp"
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/measurements.hpp"
#include "bagnold/ed/packing.hpp"

namespace bagnold::ed {

namespace {

constexpr int kBlocks = 4;                          // the paper's production intervals
constexpr int kPerBlock = kSubBlocks / kBlocks;     // sub-blocks (box_state.hpp) in each
constexpr double kForever = std::numeric_limits<double>::infinity();
constexpr double kSortEvery = 20.0;  // collisions per particle between renumberings (memory locality)
constexpr double kSmallestSide = 4.0 * kDiameter * (1.0 + 1e-6);  // 4 cells (cell_grid.hpp)

// The fewest spheres at volume fraction phi whose box has the smallest side the engine takes.
std::uint64_t smallest_count(double phi) {
  auto count = static_cast<std::uint64_t>(std::ceil(6.0 * phi * std::pow(kSmallestSide, 3) / std::numbers::pi));
  while (box_length(static_cast<std::size_t>(count), phi) < kSmallestSide) ++count;
  return count;
}

void validate(const config::ShearBoxSpec& s) {
  auto bad = [](const std::string& key, const std::string& why) {
    throw std::invalid_argument("shear_box." + key + ": " + why);
  };
  if (!(s.phi > 0.0 && s.phi <= 0.62)) bad("phi", "must lie in (0, 0.62]");
  if (s.count < 2) bad("count", "needs at least 2 particles");
  if (box_length(static_cast<std::size_t>(s.count), s.phi) < kSmallestSide) {
    std::ostringstream why;
    why << "box side below 4 d at shear_box.phi = " << s.phi << ": use shear_box.count >= " << smallest_count(s.phi)
        << " or a lower shear_box.phi";
    bad("count", why.str());
  }
  if (s.start == config::ShearBoxStart::fcc && fcc_cells(static_cast<std::size_t>(s.count)) == 0) {
    const auto below = static_cast<std::int64_t>(std::floor(std::cbrt(static_cast<double>(s.count) / 4.0)));
    std::ostringstream why;
    why << "an fcc start (shear_box.start = \"fcc\") needs 4 n^3 spheres, got " << s.count << ": use "
        << 4 * below * below * below << " or " << 4 * (below + 1) * (below + 1) * (below + 1);
    bad("count", why.str());
  }
  if (!(s.e_n >= 0.0 && s.e_n <= 1.0)) bad("e_n", "must lie in [0, 1]");
  if (!(s.e_t >= -1.0 && s.e_t <= 1.0)) bad("e_t", "must lie in [-1, 1]");
  if (!std::isfinite(s.shear_rate)) bad("shear_rate", "must be finite");
  if (s.shear_rate == 0.0 && (s.e_n != 1.0 || std::abs(s.e_t) != 1.0))
    bad("shear_rate", "0 (equilibrium) needs elastic particles: e_n = 1 and e_t = 1 or -1");
  if (!(s.collisions_per_particle > 0.0)) bad("collisions_per_particle", "must be positive");
  if (!(s.equilibrate_collisions_per_particle >= 0.0)) bad("equilibrate_collisions_per_particle", "must be >= 0");
  if (!(s.tc_duration >= 0.0)) bad("tc_duration", "must be >= 0");
}

// What to change after an inelastic collapse, named with the scene's values.
std::string collapse_advice(const config::ShearBoxSpec& s) {
  std::ostringstream advice;
  advice << "at shear_box.phi = " << s.phi << " and shear_box.e_n = " << s.e_n
         << " lower shear_box.phi, raise shear_box.e_n or turn on the TC model (shear_box.tc_duration > 0)";
  return advice.str();
}

EngineParams engine_params(const config::ShearBoxSpec& spec, double length) {
  EngineParams params;
  params.length = length;
  params.e_n = spec.e_n;
  params.e_t = spec.e_t;
  params.shear_rate = spec.shear_rate;
  params.tc_duration = spec.tc_duration;
  return params;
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
  // No mean motion: a box moving in y would drift through the shear profile (d⟨u'_x⟩/dt = −γ̇ ⟨v_y⟩).
  mean *= 1.0 / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    velocities[i] -= mean;
    velocities[i].x += gamma * (packing.positions[i].y - 0.5 * packing.length);
  }
  return Engine(engine_params(spec, packing.length), packing.positions, std::move(velocities), std::move(spins));
}

// A saved state that this spec can continue: as many particles, and the blocks its stage has.
void check_saved(const ShearBoxState& s, std::size_t n) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("saved shear-box state: " + what); };
  if (s.engine.id.size() != n)
    bad("holds " + std::to_string(s.engine.id.size()) + " particles, shear_box.count is " + std::to_string(n));
  const std::size_t begun = s.blocks.size();
  const bool averaged = s.stage != ShearBoxStage::equilibrate;
  const std::size_t closed = s.stage == ShearBoxStage::done ? begun : (begun > 0 ? begun - 1 : 0);
  const bool blocks_fit = s.stage == ShearBoxStage::equilibrate ? begun == 0
                          : s.stage == ShearBoxStage::average   ? begun >= 1 && begun <= kSubBlocks
                                                                : begun == kSubBlocks;
  if (!blocks_fit) bad("its averaging blocks do not fit its stage");
  for (std::size_t b = 0; b < closed; ++b)
    if (s.blocks[b].samples == 0) bad("a closed averaging block without snapshots");
  if (averaged && !(std::isfinite(s.dt_sample) && s.dt_sample > 0.0 && std::isfinite(s.next_sample) &&
                    std::isfinite(s.t_average) && s.wn_unit > 0.0 && std::isfinite(s.wn_unit)))
    bad("its sampling interval");
}

double instantaneous_temperature(const Engine& engine) {
  ShearBoxRecorder probe(1.0);
  probe.begin_block(0.0);
  probe.sample(engine);
  return block_temperature(probe.blocks().back());
}

class Stage {
 public:
  // now: the collision count it is entered at (later than begin in a continued run).
  Stage(std::string name, const Progress& progress, std::uint64_t begin, std::uint64_t end, std::uint64_t now)
      : name_(std::move(name)), progress_(progress), begin_(begin), end_(end) {
    if (end_ > begin_ && now > begin_)
      next_ = 0.1 * (std::floor(10.0 * static_cast<double>(now - begin_) / static_cast<double>(end_ - begin_)) + 1.0);
  }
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

MeanErr mean_err(const std::vector<double>& values) {
  MeanErr m;
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  double ss = 0.0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.err = values.size() > 1 ? std::sqrt(ss / static_cast<double>(values.size() - 1)) : 0.0;  // one σ
  return m;
}

Engine continued_engine(const config::ShearBoxSpec& spec, const ShearBoxState& saved) {
  validate(spec);
  const auto n = static_cast<std::size_t>(spec.count);
  check_saved(saved, n);
  return Engine(engine_params(spec, box_length(n, spec.phi)), saved.engine);
}

ShearBoxResult run_shear_box(const config::ShearBoxSpec& spec, std::uint64_t seed, const ShearBoxHooks& hooks,
                             const ShearBoxState* resume) {
  validate(spec);
  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  const auto n = static_cast<std::size_t>(spec.count);
  const Progress& progress = hooks.progress;
  ShearBoxResult result;

  auto start = [&] {
    const Packing packing = spec.start == config::ShearBoxStart::fcc ? fcc_lattice(n, spec.phi)
                                                                     : random_packing(n, spec.phi, seed, {}, progress);
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
    return start_engine(spec, packing, rng);
  };
  Engine engine = resume ? continued_engine(spec, *resume) : start();
  const std::uint64_t collisions_before = engine.collisions();
  const auto run_start = clock::now();
  auto rate = [&] {
    const double s = std::chrono::duration<double>(clock::now() - run_start).count();
    return s > 0.0 ? static_cast<double>(engine.collisions() - collisions_before) / s : 0.0;
  };
  auto finish = [&](const std::string& state, const std::string& message) {
    result.flow_state = state;
    result.failure_message = message;
    result.wall_s = std::chrono::duration<double>(clock::now() - wall_start).count();
    result.collisions_per_s = rate();
    return result;
  };
  ClockWatch watch = resume ? ClockWatch(resume->watch) : ClockWatch(0, 0.0);
  std::string reference = resume ? resume->reference : "at the start of the run";
  // One call of the engine, stopping at the end of a clock window to look at it; false on a failure.
  RunStatus failed = RunStatus::ok;
  std::string stall;
  auto step = [&](std::uint64_t until, double until_time, CollisionObserver* observer) {
    failed = engine.run(std::min(until, watch.next_check()), until_time, observer);
    if (failed != RunStatus::ok) return false;
    if (engine.collisions() == watch.next_check() && watch.stalled(engine.collisions(), engine.time())) {
      std::ostringstream msg;
      msg << "inelastic collapse: the clock advanced " << watch.last() << " per collision over collisions "
          << engine.collisions() - watch.window() << "-" << engine.collisions() << " (t = " << engine.time()
          << "), below " << watch.fraction() << " of its " << watch.reference() << " per collision " << reference << "; "
          << collapse_advice(spec);
      stall = msg.str();
      failed = RunStatus::inelastic_collapse;
      return false;
    }
    return true;
  };
  auto fail = [&] {
    if (!stall.empty()) return finish("inelastic_collapse", stall);
    if (failed == RunStatus::overlap) return finish("overlap", engine.failure_message());
    return finish("inelastic_collapse", engine.failure_message() + "; " + collapse_advice(spec));
  };
  const auto per_particle = [&](double c) { return static_cast<std::uint64_t>(std::llround(c * static_cast<double>(n))); };
  const std::uint64_t sort_interval = std::max<std::uint64_t>(per_particle(kSortEvery), 1);
  std::uint64_t next_sort = resume ? resume->next_sort : sort_interval;
  auto keep_sorted = [&] {
    if (engine.collisions() < next_sort) return;
    engine.sort_by_cell();
    next_sort = engine.collisions() + sort_interval;
  };

  // Everything the run depends on from here, for ShearBoxHooks::pause.
  ShearBoxStage stage = resume ? resume->stage : ShearBoxStage::equilibrate;
  std::uint64_t first = resume ? resume->first : 0;
  std::optional<std::uint64_t> tc_first = resume ? resume->tc_elastic_first : 0;
  double t_average = resume ? resume->t_average : 0.0;
  double dt_sample = resume ? resume->dt_sample : 0.0;
  double next_sample = resume ? resume->next_sample : 0.0;
  ShearBoxRecorder recorder = resume ? ShearBoxRecorder(resume->wn_unit, resume->blocks) : ShearBoxRecorder(1.0);
  const StateMaker state = [&] {
    ShearBoxState s;
    s.engine = engine.state();
    s.stage = stage;
    s.next_sort = next_sort;
    s.watch = watch.reading();
    s.reference = reference;
    s.first = first;
    s.tc_elastic_first = tc_first;
    s.t_average = t_average;
    s.dt_sample = dt_sample;
    s.next_sample = next_sample;
    s.wn_unit = recorder.wn_unit();
    s.blocks = recorder.blocks();
    return s;
  };
  auto stop_asked = [&] { return hooks.pause && hooks.pause(engine.collisions(), state); };
  auto stopped = [&] {
    result.stopped = true;
    result.wall_s = std::chrono::duration<double>(clock::now() - wall_start).count();
    result.collisions_per_s = rate();
    return result;
  };

  const std::uint64_t equilibrated = per_particle(spec.equilibrate_collisions_per_particle);
  if (stage == ShearBoxStage::equilibrate) {
    Stage equilibrate("equilibrate", progress, 0, equilibrated, engine.collisions());
    if (stop_asked()) return stopped();
    while (engine.collisions() < equilibrated) {
      if (!step(std::min(equilibrated, next_sort), kForever, nullptr)) return fail();
      keep_sorted();
      equilibrate.report(engine, rate());
      if (stop_asked()) return stopped();
    }
    // Snapshots every dt_sample in the averaging: about one per N collisions, two mean free times.
    if (equilibrated > 0) {
      dt_sample = engine.time() * static_cast<double>(n) / static_cast<double>(equilibrated);
    } else {
      const double t0 = engine.time();
      while (engine.collisions() < n)
        if (!step(n, kForever, nullptr)) return fail();
      dt_sample = engine.time() - t0;
    }
    reference = watch.last() > 0.0 ? "just before production" : "at the start of production";
    watch.rebase();
    recorder = ShearBoxRecorder(std::sqrt(instantaneous_temperature(engine)));
    first = engine.collisions();
    tc_first = engine.stats().tc_elastic;
    t_average = next_sample = engine.time();
    stage = ShearBoxStage::average;
  }

  // Averaging: kSubBlocks sub-blocks of equal collision count, kPerBlock of them to each of the
  // kBlocks blocks. A continued run goes on in the sub-block it stopped in.
  const std::uint64_t total = std::max<std::uint64_t>(per_particle(spec.collisions_per_particle), kSubBlocks);
  if (stage == ShearBoxStage::average) {
    Stage averaging("average", progress, first, first + total, engine.collisions());
    const int begun = static_cast<int>(recorder.blocks().size());
    for (int sub = std::max(begun - 1, 0); sub < kSubBlocks; ++sub) {
      const std::uint64_t end = first + total * static_cast<std::uint64_t>(sub + 1) / kSubBlocks;
      if (sub >= begun) recorder.begin_block(engine.time());
      while (engine.collisions() < end) {
        if (!step(std::min(end, next_sort), next_sample, &recorder)) return fail();
        if (engine.time() >= next_sample) {
          recorder.sample(engine);
          next_sample += dt_sample;
        }
        keep_sorted();
        averaging.report(engine, rate());
        if (stop_asked()) return stopped();
      }
      if (recorder.blocks().back().samples == 0) recorder.sample(engine);
      recorder.end_block(engine.time());
    }
    stage = ShearBoxStage::done;
  }
  const std::string overlap = engine.find_overlap();
  if (!overlap.empty()) return finish("overlap", overlap);
  if (hooks.finished) hooks.finished(state);

  // Summary: the verdict from the sub-blocks, the bulk values from the blocks.
  const BoxDescription box{n, engine.length(), spec.shear_rate};
  std::vector<SeriesPoint> series;
  std::vector<Block> blocks;
  for (int sub = 0; sub < kSubBlocks; ++sub) {
    const Block& b = recorder.blocks()[static_cast<std::size_t>(sub)];
    series.push_back(series_point(b, box));
    if (sub % kPerBlock == 0) blocks.push_back(b);
    else blocks.back().merge(b);
  }
  const BoxVerdict verdict = box_verdict(series);
  result.drifts = {{"temperature", verdict.temperature},
                   {"pressure", verdict.pressure},
                   {"collision_rate", verdict.collision_rate},
                   {"time_per_collision", verdict.time_per_collision}};
  std::vector<std::vector<std::pair<std::string, double>>> values;
  double temperature = 0.0;
  WnDistribution wn = blocks.front().wn;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    values.push_back(block_values(blocks[b], box));
    temperature += block_temperature(blocks[b]) / kBlocks;
    if (b > 0) wn.merge(blocks[b].wn);
  }
  for (std::size_t k = 0; k < values.front().size(); ++k) {
    std::vector<double> per_block;
    for (const auto& v : values) per_block.push_back(v[k].second);
    result.bulk.emplace_back(values.front()[k].first, mean_err(per_block));
  }
  result.wn_edges = wn.edges(temperature);
  result.wn_histogram = wn.density(temperature);
  result.flow_state = verdict.flow_state;
  double q6 = 0.0;
  for (const auto& [name, value] : result.bulk)
    if (name == "q6") q6 = value.mean;
  result.order = q6 > kOrderedQ6 ? "ordered" : "random";
  result.collisions = engine.collisions() - first;
  if (spec.tc_duration > 0.0 && tc_first && result.collisions > 0)
    result.tc_elastic_fraction = static_cast<double>(engine.stats().tc_elastic - *tc_first) /
                                 static_cast<double>(result.collisions);
  result.sim_time = engine.time() - t_average;
  result.wall_s = std::chrono::duration<double>(clock::now() - wall_start).count();
  result.collisions_per_s = rate();
  return result;
}

}  // namespace bagnold::ed

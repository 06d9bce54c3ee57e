// SPDX-License-Identifier: MIT
#include "bagnold/ed/engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace bagnold::ed {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

double& component(Vec3& v, int axis) { return axis == 0 ? v.x : (axis == 1 ? v.y : v.z); }

double wrap(double x, double length) {
  x -= length * std::floor(x / length);
  return x >= length ? x - length : x;
}

// 1/ν_E with Enskog's per-particle collision rate ν_E = 24 φ g0 √(T/πm)/σ, g0 = (1 − φ/2)/(1 − φ)³
// (Carnahan–Starling contact value): the time scale of the collapse test before any collision.
double enskog_mean_free_time(double phi, double temperature, double sigma) {
  const double g0 = (1.0 - 0.5 * phi) / std::pow(1.0 - phi, 3);
  const double rate = 24.0 * phi * g0 * std::sqrt(temperature / (std::numbers::pi * kMass)) / sigma;
  return rate > 0.0 ? 1.0 / rate : kNever;
}

// Appends a cell block's members (block[0] = count, then the indices) at members[count]; returns
// the new count. Fixed-width copies: a cell rarely holds more than kCopyWidth, and the tail is
// overwritten by the next cell.
inline int append_members(const std::int32_t* block, std::int32_t* members, int count) {
  constexpr int width = CellGrid::kCopyWidth;
  const int size = block[0];
  std::memcpy(members + count, block + 1, width * sizeof(std::int32_t));
  if (size > width) [[unlikely]]
    std::memcpy(members + count + width, block + 1 + width, (size - width) * sizeof(std::int32_t));
  return count + size;
}

using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));

struct Columns {
  Lanes a, b, c, d;
};

// Four rows of four into their columns: column k holds element k of each row.
inline Columns transpose(Lanes a, Lanes b, Lanes c, Lanes d) {
  const Lanes even_ab = __builtin_shufflevector(a, b, 0, 4, 2, 6);
  const Lanes odd_ab = __builtin_shufflevector(a, b, 1, 5, 3, 7);
  const Lanes even_cd = __builtin_shufflevector(c, d, 0, 4, 2, 6);
  const Lanes odd_cd = __builtin_shufflevector(c, d, 1, 5, 3, 7);
  return {__builtin_shufflevector(even_ab, even_cd, 0, 1, 4, 5), __builtin_shufflevector(odd_ab, odd_cd, 0, 1, 4, 5),
          __builtin_shufflevector(even_ab, even_cd, 2, 3, 6, 7), __builtin_shufflevector(odd_ab, odd_cd, 2, 3, 6, 7)};
}

inline void store(double* out, Lanes v) { std::memcpy(out, &v, sizeof v); }

}  // namespace

Engine::Engine(const EngineParams& params, std::vector<Vec3> positions, std::vector<Vec3> velocities,
               std::vector<Vec3> spins)
    : params_(params),
      grid_(params.length, params.final_diameter * (1.0 + 1e-9), params.diameter, positions.size()),
      le_(params.length, grid_.cells_per_side(), params.shear_rate),
      tree_(positions.size()) {
  const std::size_t n = positions.size();
  if (velocities.size() != n || spins.size() != n)
    throw std::invalid_argument("ed::Engine: positions, velocities and spins differ in length");
  if (params.growth_rate < 0.0 || params.final_diameter < params.diameter)
    throw std::invalid_argument("ed::Engine: spheres may only grow");
  const double length = params.length;
  kin_.resize(n);
  coords_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 r = positions[i];
    Vec3 v = velocities[i];
    const double images_up = std::floor(r.y / length);
    v.x -= images_up * le_.image_velocity();  // δ = 0 at t = 0: a plain wrap in x
    r = {wrap(r.x, length), wrap(r.y, length), wrap(r.z, length)};
    kin_[i] = {r, 0.0, v, 0, -1};
  }
  spin_ = std::move(spins);
  allocate_scratch();
  event_.resize(n);
  last_collision_.assign(n, -kNever);
  burst_.assign(n, 0);
  id_.resize(n);
  std::iota(id_.begin(), id_.end(), 0);
  double sum_u2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum_u2 += norm2(peculiar_velocity(i));
  mean_free_time_ = enskog_mean_free_time(volume_fraction(), n ? kMass * sum_u2 / (3.0 * n) : 0.0, diameter());
  rebuild();
}

void Engine::allocate_scratch() {
  const std::size_t most = kMostCells * static_cast<std::size_t>(grid_.capacity()) + CellGrid::kCopyWidth;
  candidates_.reserve(most);
  contact_time_.resize(most + kLanes - 1);
}

double Engine::volume_fraction() const {
  const double sigma = diameter();
  return static_cast<double>(size()) * std::numbers::pi / 6.0 * sigma * sigma * sigma /
         std::pow(params_.length, 3);
}

Vec3 Engine::peculiar_velocity(std::size_t i) const {
  Vec3 u = kin_[i].v;
  u.x -= params_.shear_rate * (position(i).y - 0.5 * params_.length);
  return u;
}

void Engine::advance(std::int32_t i) {
  Kinematics& k = kin_[i];
  k.r += (t_ - k.t) * k.v;
  k.t = t_;
}

void Engine::rebuild() {
  grid_.clear();
  for (std::size_t i = 0; i < size(); ++i) {
    advance(static_cast<std::int32_t>(i));
    kin_[i].cell = grid_.cell_of(kin_[i].r);
    coords_[i] = grid_.coords(kin_[i].cell);
    grid_.insert(kin_[i].cell, static_cast<std::int32_t>(i));
  }
  for (std::size_t i = 0; i < size(); ++i) {
    predict(static_cast<std::int32_t>(i));
    schedule(static_cast<std::int32_t>(i));
  }
}

void Engine::collect(const CellWindow& w, int x_lo, int x_hi) {
  // Everything read in the loop is local first: the stores into the candidate list could otherwise
  // alias it and force reloads.
  const int n = grid_.cells_per_side();
  const int stride = grid_.stride();
  const std::int32_t* row = grid_.block(grid_.index(0, w.cy, w.cz));
  std::int32_t* members = candidates_.index.data();
  int count = candidates_.count;
  // The window's cells are consecutive columns, wrapping at most once through x = L.
  int cx = wrap_x(x_lo, n);
  for (int raw = x_lo; raw <= x_hi; ++raw, ++cx) {
    if (cx == n) cx = 0;
    count = append_members(row + cx * stride, members, count);
  }
  candidates_.count = count;
}

void Engine::collect_block(int cell, std::span<const int> offsets) {
  const std::int32_t* centre = grid_.block(cell);
  std::int32_t* members = candidates_.index.data();
  int count = candidates_.count;
  for (const int offset : offsets) count = append_members(centre + offset, members, count);
  candidates_.count = count;
}

void Engine::bring_candidates_to_now() {
  static_assert(kLanes == 4 && offsetof(Kinematics, t) == 3 * sizeof(double) &&
                offsetof(Kinematics, v) == 4 * sizeof(double));
  const Lanes now = t_ + Lanes{};
  const Kinematics* kin = kin_.data();
  Candidates& c = candidates_;
  // Local pointers: the stores below could otherwise alias them and force reloads.
  double *x = c.x.data(), *y = c.y.data(), *z = c.z.data(), *vx = c.vx.data(), *vy = c.vy.data(),
         *vz = c.vz.data();
  const std::int32_t* index = c.index.data();
  const int count = c.count;
  // Whole chunks: the slots past count hold particle indices too (the list starts zeroed and cell
  // blocks hold nothing else).
  // Each candidate is two aligned vector loads, (x, y, z, t) and (vx, vy, vz, ·), turned into columns.
  for (int m = 0; m < count; m += kLanes) {
    const auto row = [&](int k, std::size_t offset) {
      Lanes v;
      std::memcpy(&v, __builtin_assume_aligned(reinterpret_cast<const char*>(&kin[index[m + k]]) + offset, 32), sizeof v);
      return v;
    };
    const auto [rx, ry, rz, t] = transpose(row(0, 0), row(1, 0), row(2, 0), row(3, 0));
    constexpr std::size_t at_v = offsetof(Kinematics, v);
    const auto [ux, uy, uz, unused] = transpose(row(0, at_v), row(1, at_v), row(2, at_v), row(3, at_v));
    const Lanes age = now - t;
    store(x + m, rx + age * ux);
    store(y + m, ry + age * uy);
    store(z + m, rz + age * uz);
    store(vx + m, ux);
    store(vy + m, uy);
    store(vz + m, uz);
  }
  c.current = true;
}

bool Engine::test_candidates(std::int32_t i, int begin, int end, Images reach) {
  const bool growing = params_.growth_rate > 0.0;
  switch (reach) {
    case Images::none:
      return growing ? test_candidates_with<Images::none, true>(i, begin, end)
                     : test_candidates_with<Images::none, false>(i, begin, end);
    case Images::x_z:
      return growing ? test_candidates_with<Images::x_z, true>(i, begin, end)
                     : test_candidates_with<Images::x_z, false>(i, begin, end);
    case Images::all:
      break;
  }
  return growing ? test_candidates_with<Images::all, true>(i, begin, end)
                 : test_candidates_with<Images::all, false>(i, begin, end);
}

template <Images Reach, bool Growing>
bool Engine::test_candidates_with(std::int32_t i, int begin, int end) {
  if (!candidates_.current) bring_candidates_to_now();
  const Candidates& c = candidates_;
  const CandidateArrays arrays{c.index.data(), c.x.data(), c.y.data(), c.z.data(), c.vx.data(), c.vy.data(), c.vz.data()};
  const double w = grid_.width();
  const auto& cell = coords_[i];
  const double shift = le_.shift(t_);
  const ImageFrame frame{params_.length, shift, le_.image_velocity(),
                         w * Vec3{cell[0] + 0.5, cell[1] + 0.5, cell[2] + 0.5},
                         shift - le_.window_offset() * w - 0.5 * w};
  Event& e = event_[i];
  contact_times<Reach, Growing>(i, position(i), kin_[i].v, arrays, begin, end, diameter(), params_.growth_rate,
                                 frame, contact_time_.data());
  const EarliestContact best = earliest(contact_time_.data(), begin, end, e.collision_time - t_);
  if (best.slot < 0) return false;
  const std::int32_t partner = c.index[best.slot];
  e.collision_time = t_ + best.time;
  e.partner = partner;
  e.partner_count = kin_[partner].count;
  return true;
}

void Engine::predict_crossing(std::int32_t i) {
  const Kinematics& k = kin_[i];
  const auto& c = coords_[i];
  const int n = grid_.cells_per_side();
  const double w = grid_.width();
  double best = kNever;
  int face = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double v = k.v[axis];
    if (v > 0.0) {
      const double bound = c[axis] == n - 1 ? params_.length : (c[axis] + 1) * w;
      const double tau = (bound - k.r[axis]) / v;
      if (tau < best) best = tau, face = 2 * axis + 1;
    } else if (v < 0.0) {
      const double tau = (c[axis] * w - k.r[axis]) / v;
      if (tau < best) best = tau, face = 2 * axis;
    }
  }
  event_[i].crossing_time = std::max(t_, k.t + best);
  event_[i].crossing = face;
}

void Engine::predict(std::int32_t i) {
  Event& e = event_[i];
  e.collision_time = kNever;
  e.partner = -1;
  const auto& c = coords_[i];
  begin_scan();
  if (grid_.ghosted(c[1])) {
    collect_block(kin_[i].cell, grid_.stencil());
  } else {
    for (const CellWindow& w :
         neighbour_windows(c[0], c[1], c[2], grid_.cells_per_side(), le_.sliding(), le_.window_offset()))
      collect(w, w.x_lo, w.x_hi);
  }
  test_candidates(i, 0, candidates_.count, grid_.ghosted(c[1]) ? block_reach(c) : Images::all);
  predict_crossing(i);
}

bool Engine::collapsing(std::int32_t i) {
  if (t_ - last_collision_[i] < params_.collapse_window * mean_free_time_)
    ++burst_[i];
  else
    burst_[i] = 0;
  return burst_[i] >= params_.collapse_collisions;
}

RunStatus Engine::collide(std::int32_t i, std::int32_t j, CollisionObserver* observer) {
  advance(i);
  advance(j);
  Kinematics& a = kin_[i];
  Kinematics& b = kin_[j];
  Vec3 dr = a.r - b.r;
  Vec3 dv = a.v - b.v;
  le_.minimum_image(dr, dv, t_);
  const double distance = norm(dr);
  const double sigma = diameter();
  const double error = std::abs(distance / sigma - 1.0);
  stats_.largest_contact_error = std::max(stats_.largest_contact_error, error);
  if (error > params_.overlap_tolerance) {
    std::ostringstream msg;
    msg << "particles " << id_[i] << " and " << id_[j] << " collide at t = " << t_ << " at distance "
        << distance << " (diameter " << sigma << "): overlap beyond round-off after " << stats_.collisions
        << " collisions";
    failure_ = msg.str();
    return RunStatus::overlap;
  }
  const bool collapse_i = collapsing(i);
  if (collapse_i || collapsing(j)) {
    std::ostringstream msg;
    msg << "inelastic collapse at t = " << t_ << ": particle " << id_[collapse_i ? i : j] << " collided "
        << params_.collapse_collisions << " times in a row within " << params_.collapse_window
        << " mean free times of each other (after " << stats_.collisions << " collisions)";
    failure_ = msg.str();
    return RunStatus::inelastic_collapse;
  }
  const double tc = params_.tc_duration;
  const bool elastic = tc > 0.0 && (t_ - last_collision_[i] < tc || t_ - last_collision_[j] < tc);
  stats_.tc_elastic += elastic;
  last_collision_[i] = last_collision_[j] = t_;

  const Vec3 normal = (1.0 / distance) * dr;
  const CollisionOutcome out = collide_rough_spheres(normal, dv, spin_[i] + spin_[j], sigma,
                                                     elastic ? 1.0 : params_.e_n, params_.e_t,
                                                     params_.growth_rate);
  a.v += (1.0 / kMass) * out.impulse;
  b.v -= (1.0 / kMass) * out.impulse;
  spin_[i] += out.spin_change;
  spin_[j] += out.spin_change;
  ++a.count;
  ++b.count;
  ++stats_.collisions;
  if (observer) observer->on_collision({i, j, t_, dr, out});

  if (stats_.collisions % size() == 0)  // measured from now on: N t / (2 collisions)
    mean_free_time_ = static_cast<double>(size()) * t_ / (2.0 * static_cast<double>(stats_.collisions));

  predict_pair(i, j);
  return RunStatus::ok;
}

void Engine::predict_pair(std::int32_t i, std::int32_t j) {
  const auto& a = coords_[i];
  const auto& b = coords_[j];
  if (!grid_.ghosted(a[1]) || !grid_.ghosted(b[1])) {
    predict(i);
    schedule(i);
    predict(j);
    schedule(j);
    return;
  }
  // Two spheres in contact lie in the same or adjacent cells (adjacent through a periodic face too):
  // their blocks share 8 to 27 cells, whose members are gathered and brought to now once for both.
  const int n = grid_.cells_per_side();
  const auto step = [n](int d) { return d > 1 ? d - n : (d < -1 ? d + n : d); };
  const CellGrid::PairStencil& s = grid_.pair_stencil(step(b[0] - a[0]), b[1] - a[1], step(b[2] - a[2]));
  const Images reach = std::max(block_reach(a), block_reach(b));
  const std::span<const int> offsets(s.offsets);
  begin_scan();
  collect_block(kin_[i].cell, offsets.first(s.first_only));
  const int shared_begin = candidates_.count;
  collect_block(kin_[i].cell, offsets.subspan(s.first_only, s.shared));
  const int shared_end = candidates_.count;
  collect_block(kin_[i].cell, offsets.subspan(s.first_only + s.shared, s.second_only));
  for (const std::int32_t k : {i, j}) {
    event_[k].collision_time = kNever;
    event_[k].partner = -1;
  }
  test_candidates(i, 0, shared_end, reach);
  test_candidates(j, shared_begin, candidates_.count, reach);
  for (const std::int32_t k : {i, j}) {
    predict_crossing(k);
    schedule(k);
  }
}

void Engine::cross(std::int32_t i, CollisionObserver* observer) {
  advance(i);
  Kinematics& k = kin_[i];
  const int axis = event_[i].crossing / 2;
  const bool up = (event_[i].crossing & 1) != 0;
  auto c = coords_[i];
  const int n = grid_.cells_per_side();
  const double w = grid_.width();
  const double length = params_.length;
  const bool through_sliding_face = axis == 1 && (up ? c[1] == n - 1 : c[1] == 0);
  if (through_sliding_face) {
    const int direction = up ? 1 : -1;
    BoundaryCrossing record{i, direction, t_, le_.shift(t_), k.r, k.v, {}, {}};
    k.r.y = up ? 0.0 : length;
    k.r.x = wrap(k.r.x - direction * record.shift, length);
    k.v.x -= direction * le_.image_velocity();
    c[0] = std::min(static_cast<int>(k.r.x / w), n - 1);
    c[1] = up ? 0 : n - 1;
    record.position_after = k.r;
    record.velocity_after = k.v;
    if (observer) observer->on_boundary_crossing(record);
  } else {
    double& x = component(k.r, axis);
    if (up) {
      ++c[axis];
      x = c[axis] * w;
      if (c[axis] == n) c[axis] = 0, x = 0.0;
    } else {
      x = c[axis] * w;
      if (--c[axis] < 0) c[axis] = n - 1, x = length;
    }
  }
  const int cell = grid_.index(c[0], c[1], c[2]);
  grid_.remove(k.cell, i);
  grid_.insert(cell, i);
  k.cell = cell;
  coords_[i] = c;
  ++stats_.crossings;

  if (through_sliding_face) {
    predict(i);
  } else {
    begin_scan();
    if (grid_.ghosted(c[1])) {
      collect_block(cell, grid_.face_stencil(event_[i].crossing));
    } else {
      const auto windows = neighbour_windows(c[0], c[1], c[2], n, le_.sliding(), le_.window_offset());
      const int lead = up ? 1 : -1;
      for (int index = 0; index < 9; ++index) {
        const CellWindow& win = windows[index];
        if (axis == 0)
          collect(win, up ? win.x_hi : win.x_lo, up ? win.x_hi : win.x_lo);
        else if ((axis == 1 ? index / 3 : index % 3) - 1 == lead)
          collect(win, win.x_lo, win.x_hi);
      }
    }
    test_candidates(i, 0, candidates_.count, grid_.ghosted(c[1]) ? block_reach(c) : Images::all);
    predict_crossing(i);
  }
  schedule(i);
}

void Engine::pass_window_event() {
  le_.pass_event();
  ++stats_.window_events;
  const int n = grid_.cells_per_side();
  const int f = le_.window_offset();
  const bool forward = params_.shear_rate > 0.0;
  for (int cz = 0; cz < n; ++cz)
    for (int cx = 0; cx < n; ++cx) {
      const auto windows = neighbour_windows(cx, n - 1, cz, n, true, f);
      const int raw = forward ? cx - 2 - f : cx + 1 - f;  // the column that slid in
      begin_scan();
      for (int index = 6; index < 9; ++index) collect(windows[index], raw, raw);
      for (const std::int32_t i : grid_.members(grid_.index(cx, n - 1, cz)))
        if (test_candidates(i, 0, candidates_.count, Images::all)) schedule(i);
    }
}

RunStatus Engine::run(std::uint64_t until_collisions, double until_time, CollisionObserver* observer) {
  while (stats_.collisions < until_collisions) {
    const double t_event = tree_.top_key();
    const double t_window = le_.next_event_time();
    const double t_next = std::min(t_event, t_window);
    if (t_next > until_time || t_next == kNever) {
      if (until_time < kNever) t_ = std::max(t_, until_time);
      return RunStatus::ok;
    }
    if (t_next < t_) ++stats_.time_reversals;
    t_ = std::max(t_, t_next);
    if (t_window <= t_event) {
      pass_window_event();
      continue;
    }
    // i and its partner j come from the root together, so that the loads of event_[i] and kin_[j]
    // (the staleness test) overlap; at large N both miss the cache.
    const std::int32_t i = static_cast<std::int32_t>(tree_.top());
    const std::int32_t j = tree_.top_tag();
    tree_.prefetch(i);  // every event ends with an update of i (and of j): start those loads now
    const Event& e = event_[i];
    if (j >= 0) {
      tree_.prefetch(j);
      if (kin_[j].count != e.partner_count) {
        ++stats_.stale_events;
        predict(i);
        schedule(i);
        continue;
      }
      const RunStatus status = collide(i, j, observer);
      if (status != RunStatus::ok) return status;
    } else {
      cross(i, observer);
    }
  }
  return RunStatus::ok;
}

std::string Engine::find_overlap() {
  const double sigma = diameter();
  const double closest = sigma * (1.0 - params_.overlap_tolerance);
  for (std::size_t i = 0; i < size(); ++i) {
    const auto& c = coords_[i];
    begin_scan();
    for (const CellWindow& w :
         neighbour_windows(c[0], c[1], c[2], grid_.cells_per_side(), le_.sliding(), le_.window_offset()))
      collect(w, w.x_lo, w.x_hi);
    const Vec3 r_i = position(i);
    bring_candidates_to_now();
    const Candidates& cand = candidates_;
    for (int m = 0; m < cand.count; ++m) {
      const auto j = static_cast<std::size_t>(cand.index[m]);
      Vec3 dr = r_i - Vec3{cand.x[m], cand.y[m], cand.z[m]};
      Vec3 dv;
      le_.minimum_image(dr, dv, t_);
      const double distance = norm(dr);
      if (j != i && distance < closest) {
        std::ostringstream msg;
        msg << "particles " << id_[i] << " and " << id_[j] << " overlap at t = " << t_ << ": distance "
            << distance << ", diameter " << sigma;
        return msg.str();
      }
    }
  }
  return {};
}

void Engine::rescale_fluctuations(double factor) {
  for (std::size_t i = 0; i < size(); ++i) {
    advance(static_cast<std::int32_t>(i));
    const Vec3 u = peculiar_velocity(i);
    kin_[i].v += (factor - 1.0) * u;
    spin_[i] *= factor;
  }
  rebuild();
}

void Engine::sort_by_cell() {
  // A counting sort by cell, stable: particles of one cell keep their order.
  std::vector<std::int32_t> first(static_cast<std::size_t>(grid_.cell_count()) + 1, 0);
  for (const Kinematics& k : kin_) ++first[k.cell + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  std::vector<std::int32_t> order(size()), renamed(size());
  for (std::size_t i = 0; i < size(); ++i) {
    const std::int32_t k = first[kin_[i].cell]++;
    order[k] = static_cast<std::int32_t>(i);
    renamed[i] = k;
  }
  auto permute = [&](auto& values) {
    auto copy = values;
    for (std::size_t k = 0; k < order.size(); ++k) values[k] = copy[order[k]];
  };
  permute(kin_);
  permute(coords_);
  permute(spin_);
  permute(event_);
  permute(last_collision_);
  permute(burst_);
  permute(id_);
  // The predictions stay valid under new names (predicting afresh would cost a scan per particle),
  // so the trajectory is the one an unsorted run follows.
  for (Event& e : event_)
    if (e.partner >= 0) e.partner = renamed[e.partner];
  grid_.clear();
  for (std::size_t i = 0; i < size(); ++i) {
    grid_.insert(kin_[i].cell, static_cast<std::int32_t>(i));
    schedule(static_cast<std::int32_t>(i));
  }
}

}  // namespace bagnold::ed

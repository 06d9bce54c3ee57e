// SPDX-License-Identifier: MIT
#include "bagnold/dem/engine.hpp"

#include <algorithm>
#include <bit>
#include <chrono>

#include "bagnold/contact/registry.hpp"
#include "bagnold/dem/guards.hpp"
#include "bagnold/dem/pair_loop.hpp"

namespace bagnold::dem {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

// On sampling steps, between the pair loop and the sink: passes every contact on, and keeps
// those whose second is a copy of another rank's particle, to be reported on that rank too.
class Engine::CopyRelay final : public ContactSink {
 public:
  // Record: first's id, r_ij, n, distance, overlap, v_n, v_t, slip, f_n, f_t, three powers,
  // sliding, is_new.
  static constexpr std::size_t kWidth = 25;

  void begin(ContactSink* target, const Particles& p) {
    target_ = target;
    p_ = &p;
    ghosts_.clear();
    payload_.clear();
  }

  void contact(std::size_t i, std::size_t j, const Vec3& r_ij, const contact::PairGeometry& g,
               const contact::PairForce& f, bool is_new) override {
    target_->contact(i, j, r_ij, g, f, is_new);
    if (j < p_->n_owned || p_->ghost_source[j] >= 0) return;
    ghosts_.push_back(static_cast<std::uint32_t>(j));
    const double record[kWidth] = {std::bit_cast<double>(p_->id[i]),
                                   r_ij.x, r_ij.y, r_ij.z, g.n.x, g.n.y, g.n.z, g.distance, g.overlap, g.v_n,
                                   g.v_t.x, g.v_t.y, g.v_t.z, g.slip.x, g.slip.y, g.slip.z,
                                   f.f_n, f.f_t.x, f.f_t.y, f.f_t.z,
                                   f.power_normal, f.power_tangential, f.power_slip,
                                   f.sliding ? 1.0 : 0.0, is_new ? 1.0 : 0.0};
    payload_.insert(payload_.end(), record, record + kWidth);
  }

  // Sends the kept contacts to the owners of their seconds, and reports those sent here as the
  // second sees them: r_ji = -r_ij, n -> -n, v_t, slip and f_t change sign; f_n, v_n, the powers
  // and is_new are the pair's own.
  void finish(parallel::Communicator& comm, const parallel::Halo& halo) {
    comm.reverse_send(halo, ghosts_, payload_, kWidth, arrived_, arrived_payload_);
    if (arrived_.empty()) return;
    const Particles& p = *p_;
    if (copies_.empty()) {
      for (std::size_t g = p.n_owned; g < p.size(); ++g)
        if (p.ghost_source[g] < 0) copies_.push_back({p.id[g], static_cast<std::uint32_t>(g)});
      std::sort(copies_.begin(), copies_.end());
    }
    for (std::size_t k = 0; k < arrived_.size(); ++k) {
      const double* r = arrived_payload_.data() + k * kWidth;
      const std::uint32_t s = arrived_[k];
      const Vec3 r_ij{r[1], r[2], r[3]};
      contact::PairGeometry g;
      g.n = {-r[4], -r[5], -r[6]};
      g.distance = r[7];
      g.overlap = r[8];
      g.v_n = r[9];
      g.v_t = {-r[10], -r[11], -r[12]};
      g.slip = {-r[13], -r[14], -r[15]};
      contact::PairForce f;
      f.f_n = r[16];
      f.f_t = {-r[17], -r[18], -r[19]};
      f.power_normal = r[20];
      f.power_tangential = r[21];
      f.power_slip = r[22];
      f.sliding = r[23] != 0.0;
      target_->contact(s, copy_of(std::bit_cast<std::uint64_t>(r[0]), p.position[s] + r_ij), -1.0 * r_ij, g, f,
                       r[24] != 0.0);
    }
  }

  // Copies change at every list build.
  void forget_copies() { copies_.clear(); }

 private:
  // The copy of particle `id` nearest to `where` (a small box may hold it twice, shifted).
  std::uint32_t copy_of(std::uint64_t id, const Vec3& where) const {
    auto it = std::lower_bound(copies_.begin(), copies_.end(), std::pair<std::uint64_t, std::uint32_t>{id, 0});
    std::uint32_t best = it->second;
    for (double best2 = 1e300; it != copies_.end() && it->first == id; ++it) {
      const double d2 = norm2(p_->position[it->second] - where);
      if (d2 < best2) {
        best2 = d2;
        best = it->second;
      }
    }
    return best;
  }

  ContactSink* target_ = nullptr;
  const Particles* p_ = nullptr;
  std::vector<std::uint32_t> ghosts_, arrived_;
  std::vector<double> payload_, arrived_payload_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> copies_;  // (id, ghost slot), sorted
};

Engine::Engine(const config::Scene& scene, State& state, parallel::Communicator comm)
    : scene_(scene),
      s_(state),
      dt_(scene.resolved.dt),
      skin_(scene.neighbor.skin),
      cutoff_(kDiameter + scene.neighbor.skin),
      k_floor_(scene.contact.k_n),
      gamma_floor_(scene.resolved.gamma_n),
      has_tangential_(contact::tangential_kind(scene) != contact::Tangential::none),
      comm_(std::move(comm)),
      partitioner_(parallel::make_partitioner(scene.parallel, state.box, cutoff_)),
      map_(parallel::OwnershipMap::single(state.box.lx)),
      map_ready_(comm_.size() == 1),
      relay_(std::make_unique<CopyRelay>()) {
  contact::with_law(scene, [this](auto law) {
    const PairLoop<decltype(law)> loop = pair_loop<decltype(law)>();
    pair_loop_ = [this, law, loop](ContactSink* sink) { loop(law, s_.particles, list_, dt_, counters_, sink); };
  });
}

Engine::~Engine() = default;

void Engine::adopt_ownership(parallel::OwnershipMap map) {
  map_ = std::move(map);
  map_ready_ = true;
}

void Engine::predict() {
  // x(t+dt) = x + dt (v + kick), kick = dt/2 a(t) (velocity Verlet). The forces at t+dt see the
  // predicted v(t+dt) = v + dt a, so that the dashpots act on the velocity of the same instant as
  // the overlap (with the half-step velocity the restitution is only first order in dt); the
  // tangential spring follows the displacement v + kick that the particles actually made.
  // Plain pointers and locals: a store through one Vec3 array could otherwise alias the others'
  // data pointers and dt_, and force them to be loaded again for every particle.
  Particles& p = s_.particles;
  constexpr double inv_m = 1.0 / kMass, inv_i = 1.0 / kInertia;
  const double dt = dt_, half_dt = 0.5 * dt_;
  const bool spins = has_tangential_;
  const std::uint8_t* const frozen = p.frozen.data();
  const Vec3 *const force = p.force.data(), *const torque = p.torque.data();
  Vec3 *const x = p.position.data(), *const v = p.velocity.data(), *const w = p.spin.data();
  Vec3 *const kick = p.kick.data(), *const spin_kick = p.spin_kick.data();
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (frozen[i]) {
      kick[i] = spin_kick[i] = {};  // a particle frozen after moving (the pour) must not slip
      continue;
    }
    kick[i] = (half_dt * inv_m) * force[i];
    x[i] += dt * (v[i] + kick[i]);
    v[i] += 2.0 * kick[i];
    if (spins) {
      spin_kick[i] = (half_dt * inv_i) * torque[i];
      w[i] += 2.0 * spin_kick[i];
    }
  }
}

void Engine::correct() {
  // v(t+dt) = v + dt/2 (a(t) + a(t+dt)) = predicted - kick + dt/2 a(t+dt). Pointers as in predict.
  Particles& p = s_.particles;
  constexpr double inv_m = 1.0 / kMass, inv_i = 1.0 / kInertia;
  const double half_dt = 0.5 * dt_;
  const bool spins = has_tangential_;
  const std::uint8_t* const frozen = p.frozen.data();
  const Vec3 *const force = p.force.data(), *const torque = p.torque.data();
  const Vec3 *const kick = p.kick.data(), *const spin_kick = p.spin_kick.data();
  Vec3 *const v = p.velocity.data(), *const w = p.spin.data();
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (frozen[i]) continue;
    v[i] += (half_dt * inv_m) * force[i] - kick[i];
    if (spins) w[i] += (half_dt * inv_i) * torque[i] - spin_kick[i];
  }
}

bool Engine::rebuild_needed() const {
  // Counts every particle that moved more than skin/2 since the build: a sum that vectorises,
  // cheaper than stopping at the first.
  const Particles& p = s_.particles;
  const double limit2 = 0.25 * skin_ * skin_;
  std::size_t far = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) far += norm2(p.position[i] - position_at_build_[i]) > limit2;
  return far > 0;
}

void Engine::store() {
  if (!list_built_) return;
  neighbor::pack_contacts(s_.particles, list_, s_.contacts);
  s_.position_at_build = position_at_build_;
}

void Engine::balance(const std::vector<parallel::Link>& links) {
  Particles& p = s_.particles;
  if (map_ready_) {
    comm_.migrate(p, s_.contacts, map_, s_.box);
    imbalance_ = parallel::imbalance(p.n_owned, comm_);
    if (imbalance_ <= scene_.parallel.rebalance_threshold) return;
  }
  map_ = partitioner_->partition(p, links, comm_);
  map_ready_ = true;
  ++rebalances_;
  comm_.migrate(p, s_.contacts, map_, s_.box);
  imbalance_ = parallel::imbalance(p.n_owned, comm_);
}

void Engine::rebuild() {
  Particles& p = s_.particles;
  // A non-finite position would make the cell grid meaningless; every rank stops with the
  // message of the first that sees one.
  std::string failure;
  try {
    check_finite(scene_, s_);
  } catch (const NumericalFailure& e) {
    failure = e.what();
  }
  failure = comm_.first_message(failure);
  if (!failure.empty()) throw NumericalFailure(failure);
  std::vector<parallel::Link> links;  // touching pairs, for a partitioner that weighs them
  if (comm_.size() > 1 && list_built_ && partitioner_->wants_links()) {
    for (std::size_t k = 0; k < list_.pairs(); ++k) {
      if (!list_.touching[k]) continue;
      Vec3 r_j = p.position[list_.second[k]];
      if (k >= list_.direct) r_j += list_.image_shift[k - list_.direct];
      links.push_back({p.position[list_.first[k]], r_j});
    }
  }
  store();
  if (s_.contacts.offset.size() != p.n_owned + 1) s_.contacts.offset.assign(p.n_owned + 1, 0);
  p.clear_ghosts();
  if (comm_.size() > 1) balance(links);
  const auto order = neighbor::spatial_order(p, cutoff_);
  neighbor::permute_owned(p, order);
  s_.contacts.permute(order);
  comm_.build_ghosts(p, s_.box, cutoff_, map_, halo_);
  relay_->forget_copies();
  build_list(cutoff_);
  position_at_build_.assign(p.position.begin(), p.position.begin() + p.n_owned);
  list_built_ = true;
  ++rebuilds_;
}

void Engine::build_list(double cutoff) {
  // The periodic images live in the list as shifts of their particles, not in ghost slots:
  // nothing to copy to them before the forces, nothing to fold back after.
  Particles& p = s_.particles;
  const neighbor::ImageSlots images{halo_.receives[0].first, halo_.sends[0].source, halo_.sends[0].shift};
  neighbor::build_verlet_list(p, cutoff, has_tangential_, grid_, list_, images);
  parallel::drop_images(p, halo_);
  neighbor::unpack_contacts(s_.contacts, p, list_);
}

void Engine::forces(ContactSink* sink) {
  Particles& p = s_.particles;
  std::fill(p.force.begin(), p.force.end(), Vec3{});
  if (has_tangential_) std::fill(p.torque.begin(), p.torque.end(), Vec3{});
  auto t0 = Clock::now();
  if (sink && comm_.size() > 1) {
    relay_->begin(sink, p);
    pair_loop_(relay_.get());
    relay_->finish(comm_, halo_);
  } else {
    pair_loop_(sink);
  }
  (sink ? timers_.sampling : timers_.pair) += seconds_since(t0);
  t0 = Clock::now();
  comm_.reverse_accumulate(p, halo_, fields());
  timers_.ghosts += seconds_since(t0);
  const Vec3 weight = kMass * s_.gravity;
  for (std::size_t i = 0; i < p.n_owned; ++i) p.force[i] += weight;
  if (floor_) {
    // Floor: the particle meets its mirror image, so m_eff = m (normal law of A4 only).
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      const double overlap = *floor_ + 0.5 * kDiameter - p.position[i].y;
      if (overlap > 0.0) p.force[i].y += k_floor_ * overlap - gamma_floor_ * kMass * p.velocity[i].y;
    }
  }
}

void Engine::resume() {
  // Continue a stored state exactly where it stood: no reordering, no wrapping, the stored
  // positions of the last build (so the rebuild schedule goes on unchanged). Particles may have
  // moved up to skin/2 since that build, so pairs approach by up to a skin before the next one:
  // ghosts and list take a double skin now. The extra pairs are not touching and contribute
  // nothing; the touching ones come in the same order, so the forces are bit for bit the same.
  Particles& p = s_.particles;
  p.clear_ghosts();
  const double wide = cutoff_ + skin_;
  comm_.build_ghosts(p, s_.box, wide, map_, halo_, parallel::Wrap::no);
  relay_->forget_copies();
  build_list(wide);
  position_at_build_ = s_.position_at_build;
  list_built_ = true;
}

void Engine::start() {
  // Every rank takes the same path (a rebuild is collective); on several ranks only a state
  // stored on these ranks, whose ownership map was adopted, can be resumed as it stands.
  const bool resumable =
      comm_.all(map_ready_ && s_.forces_current && s_.position_at_build.size() == s_.particles.n_owned &&
                s_.contacts.offset.size() == s_.particles.n_owned + 1);
  if (resumable) return resume();
  rebuild();
  if (s_.forces_current) return;
  // Forces of the starting state for the first half kick, evaluated without advancing the
  // contact history or counting contacts: the state stays exactly as it was given.
  const auto u_t = list_.u_t;
  const auto touching = list_.touching;
  forces(nullptr);
  list_.u_t = u_t;
  list_.touching = touching;
  counters_ = {};
  s_.forces_current = true;
}

void Engine::step(ContactSink* sink) {
  auto t0 = Clock::now();
  if (!list_built_) start();
  predict();
  timers_.integrate += seconds_since(t0);

  t0 = Clock::now();
  if (comm_.any(rebuild_needed())) {
    rebuild();
    timers_.neighbor += seconds_since(t0);
  } else {
    comm_.update_ghosts(s_.particles, halo_, fields());
    timers_.ghosts += seconds_since(t0);
  }
  forces(sink);

  t0 = Clock::now();
  correct();
  timers_.integrate += seconds_since(t0);
  ++s_.step;
  s_.time += dt_;
  s_.forces_current = true;
}

}  // namespace bagnold::dem

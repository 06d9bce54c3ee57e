// SPDX-License-Identifier: MIT
#include "bagnold/dem/engine.hpp"

#include <chrono>

#include "bagnold/contact/registry.hpp"
#include "bagnold/dem/guards.hpp"

namespace bagnold::dem {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

Engine::Engine(const config::Scene& scene, State& state)
    : scene_(scene),
      s_(state),
      dt_(scene.resolved.dt),
      skin_(scene.neighbor.skin),
      cutoff_(kDiameter + scene.neighbor.skin),
      k_floor_(scene.contact.k_n),
      gamma_floor_(scene.resolved.gamma_n),
      has_tangential_(contact::tangential_kind(scene) != contact::Tangential::none) {
  contact::with_law(scene, [this](auto law) {
    pair_loop_ = [this, law](ContactSink* sink) {
      if (sink) pair_forces(law, s_.particles, list_, dt_, counters_, sink);
      else pair_forces(law, s_.particles, list_, dt_, counters_, nullptr);
    };
  });
}

void Engine::predict() {
  // x(t+dt) = x + dt (v + kick), kick = dt/2 a(t) (velocity Verlet). The forces at t+dt see the
  // predicted v(t+dt) = v + dt a, so that the dashpots act on the velocity of the same instant as
  // the overlap (with the half-step velocity the restitution is only first order in dt); the
  // tangential spring follows the displacement v + kick that the particles actually made.
  Particles& p = s_.particles;
  constexpr double inv_m = 1.0 / kMass, inv_i = 1.0 / kInertia;
  const double half_dt = 0.5 * dt_;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.frozen[i]) {
      p.kick[i] = p.spin_kick[i] = {};  // a particle frozen after moving (the pour) must not slip
      continue;
    }
    p.kick[i] = (half_dt * inv_m) * p.force[i];
    p.position[i] += dt_ * (p.velocity[i] + p.kick[i]);
    p.velocity[i] += 2.0 * p.kick[i];
    if (has_tangential_) {
      p.spin_kick[i] = (half_dt * inv_i) * p.torque[i];
      p.spin[i] += 2.0 * p.spin_kick[i];
    }
  }
}

void Engine::correct() {
  // v(t+dt) = v + dt/2 (a(t) + a(t+dt)) = predicted - kick + dt/2 a(t+dt).
  Particles& p = s_.particles;
  constexpr double inv_m = 1.0 / kMass, inv_i = 1.0 / kInertia;
  const double half_dt = 0.5 * dt_;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.frozen[i]) continue;
    p.velocity[i] += (half_dt * inv_m) * p.force[i] - p.kick[i];
    if (has_tangential_) p.spin[i] += (half_dt * inv_i) * p.torque[i] - p.spin_kick[i];
  }
}

bool Engine::rebuild_needed() const {
  const Particles& p = s_.particles;
  const double limit2 = 0.25 * skin_ * skin_;  // moved more than skin/2
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (norm2(p.position[i] - position_at_build_[i]) > limit2) return true;
  }
  return false;
}

void Engine::store() {
  if (!list_built_) return;
  s_.contacts = neighbor::pack_contacts(s_.particles, list_);
  s_.position_at_build = position_at_build_;
}

void Engine::rebuild() {
  Particles& p = s_.particles;
  check_finite(scene_, s_);  // a non-finite position would make the cell grid meaningless
  store();
  if (s_.contacts.offset.size() != p.n_owned + 1) s_.contacts.offset.assign(p.n_owned + 1, 0);
  p.clear_ghosts();
  const auto order = neighbor::spatial_order(p, cutoff_);
  neighbor::permute_owned(p, order);
  s_.contacts.permute(order);
  parallel::build_periodic_ghosts(p, s_.box, cutoff_, halo_);
  neighbor::build_verlet_list(p, cutoff_, has_tangential_, grid_, list_);
  neighbor::unpack_contacts(s_.contacts, p, list_);
  position_at_build_.assign(p.position.begin(), p.position.begin() + p.n_owned);
  list_built_ = true;
  ++rebuilds_;
}

void Engine::forces(ContactSink* sink) {
  Particles& p = s_.particles;
  std::fill(p.force.begin(), p.force.end(), Vec3{});
  if (has_tangential_) std::fill(p.torque.begin(), p.torque.end(), Vec3{});
  auto t0 = Clock::now();
  pair_loop_(sink);
  (sink ? timers_.sampling : timers_.pair) += seconds_since(t0);
  t0 = Clock::now();
  parallel::reverse_accumulate(p);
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
  parallel::build_periodic_ghosts(p, s_.box, wide, halo_, parallel::Wrap::no);
  neighbor::build_verlet_list(p, wide, has_tangential_, grid_, list_);
  neighbor::unpack_contacts(s_.contacts, p, list_);
  position_at_build_ = s_.position_at_build;
  list_built_ = true;
}

void Engine::start() {
  const bool resumable = s_.forces_current && s_.position_at_build.size() == s_.particles.n_owned &&
                         s_.contacts.offset.size() == s_.particles.n_owned + 1;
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
  if (rebuild_needed()) {
    rebuild();
    timers_.neighbor += seconds_since(t0);
  } else {
    parallel::update_ghosts(s_.particles, halo_);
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

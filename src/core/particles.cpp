// SPDX-License-Identifier: MIT
#include "bagnold/core/particles.hpp"

namespace bagnold {

void Particles::add_owned(std::uint64_t gid, Vec3 r, Vec3 v, Vec3 w, bool is_frozen) {
  clear_ghosts();
  id.push_back(gid);
  position.push_back(r);
  velocity.push_back(v);
  spin.push_back(w);
  force.push_back({});
  torque.push_back({});
  kick.push_back({});
  spin_kick.push_back({});
  frozen.push_back(is_frozen ? 1 : 0);
  ghost_source.push_back(-1);
  n_owned = id.size();
}

void Particles::resize_owned(std::size_t n) {
  n_owned = n;
  resize_ghosts(0);
  ghost_source.assign(n, -1);
}

void Particles::clear_ghosts() { resize_owned(n_owned); }

void Particles::add_ghost(std::size_t source, const Vec3& shift) {
  id.push_back(id[source]);
  position.push_back(position[source] + shift);
  velocity.push_back(velocity[source]);
  spin.push_back(spin[source]);
  force.push_back({});
  torque.push_back({});
  kick.push_back(kick[source]);
  spin_kick.push_back(spin_kick[source]);
  frozen.push_back(frozen[source]);
  ghost_source.push_back(static_cast<std::int32_t>(source));
}

void Particles::resize_ghosts(std::size_t n_ghost) {
  const std::size_t n = n_owned + n_ghost;
  for (auto* field : {&position, &velocity, &spin, &force, &torque, &kick, &spin_kick}) field->resize(n);
  id.resize(n);
  frozen.resize(n);
  ghost_source.resize(n);
}

}  // namespace bagnold

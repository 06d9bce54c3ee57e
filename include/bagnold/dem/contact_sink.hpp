// SPDX-License-Identifier: MIT
// What the force loop tells an observer about each contact on a sampling step. The loop calls a
// sink only when one is attached (sampling steps); other steps compile the calls away.
#pragma once

#include <cstddef>

#include "bagnold/contact/pair.hpp"

namespace bagnold::dem {

class ContactSink {
 public:
  virtual ~ContactSink() = default;
  // A touching pair: first i (owned), second j (owned or ghost), r_ij = r_i - r_j, force on i.
  // is_new: the pair did not overlap at the previous step (a collision, Sec. V); v_n is then the
  // precollisional normal relative velocity (no force of this pair has acted yet).
  virtual void contact(std::size_t i, std::size_t j, const Vec3& r_ij,
                       const contact::PairGeometry& g, const contact::PairForce& f, bool is_new) = 0;
  // A pair that touched at the previous step and has parted: its tangential spring still held
  // `released` (energy), which is lost with its history (the law's released_energy).
  virtual void contact_ended(std::size_t /*i*/, std::size_t /*j*/, const Vec3& /*r_ij*/, double /*released*/) {}
};

}  // namespace bagnold::dem

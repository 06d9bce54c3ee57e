// SPDX-License-Identifier: MIT
// The bond-orientational order parameter Q6 of Eqs. 3–4, over bond directions: in the event-driven
// engine a bond is the line of centres of a collision (Sec. III). Q6 = 1 for one bond direction,
// 0.5745 for the twelve bonds of fcc, ≈ 0 for isotropically distributed bonds.
#pragma once

#include <cstdint>

#include "bagnold/core/vec3.hpp"
#include "bagnold/diagnostics/q6.hpp"

namespace bagnold::ed {

class BondOrder {
 public:
  // Adds one bond along the unit vector n (its sign does not matter: l = 6 is even).
  void add(const Vec3& n);
  void merge(const BondOrder& other);
  std::uint64_t bonds() const { return bonds_; }
  // The running sums, to save and restore (shear_box_state.hpp).
  const diagnostics::Harmonics6& sum() const { return sum_; }
  static BondOrder restored(const diagnostics::Harmonics6& sum, std::uint64_t bonds) {
    BondOrder b;
    b.sum_ = sum;
    b.bonds_ = bonds;
    return b;
  }
  // Q6 = [4π/13 Σ_m |⟨Y_6m⟩|²]^(1/2), ⟨·⟩ the mean over the bonds added (Eq. 3).
  double q6() const;

 private:
  diagnostics::Harmonics6 sum_{};  // Σ Y_6m over the bonds, the chute diagnostics' definition
  std::uint64_t bonds_ = 0;
};

}  // namespace bagnold::ed

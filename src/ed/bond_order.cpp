// SPDX-License-Identifier: MIT
#include "bagnold/ed/bond_order.hpp"

namespace bagnold::ed {

void BondOrder::add(const Vec3& n) {
  const diagnostics::Harmonics6 y = diagnostics::harmonics6(n);  // Eq. 4, shared with the chute
  for (std::size_t k = 0; k < y.size(); ++k) sum_[k] += y[k];
  ++bonds_;
}

void BondOrder::merge(const BondOrder& other) {
  for (std::size_t k = 0; k < sum_.size(); ++k) sum_[k] += other.sum_[k];
  bonds_ += other.bonds_;
}

double BondOrder::q6() const {
  if (bonds_ == 0) return 0.0;
  diagnostics::Harmonics6 mean = sum_;
  for (double& v : mean) v /= static_cast<double>(bonds_);
  return diagnostics::q6_from_mean(mean);  // Eq. 3
}

}  // namespace bagnold::ed

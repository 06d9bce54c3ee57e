// SPDX-License-Identifier: MIT
#include "bagnold/ed/shear_box_state.hpp"

#include <limits>
#include <stdexcept>

namespace bagnold::ed {

namespace {

constexpr std::size_t kBlockIntegers = 5;  // before the bin counts
constexpr std::uint64_t kMostBins = 1u << 20;

}  // namespace

PackedBlocks pack_blocks(const std::vector<Block>& blocks) {
  PackedBlocks p;
  for (const Block& b : blocks) {
    auto& r = p.reals;
    r.insert(r.end(), {b.t_begin, b.t_end});
    r.insert(r.end(), b.virial.begin(), b.virial.end());
    r.push_back(b.dissipated);
    r.insert(r.end(), b.bonds.sum().begin(), b.bonds.sum().end());
    r.insert(r.end(), {b.wn.unit(), b.wn.bin_width(), b.wn.sum_w2()});
    r.insert(r.end(), b.kinetic.begin(), b.kinetic.end());
    r.insert(r.end(), {b.spin_mean.x, b.spin_mean.y, b.spin_mean.z, b.spin_variance.x, b.spin_variance.y,
                       b.spin_variance.z});
    auto& n = p.integers;
    n.insert(n.end(), {b.collisions, b.bonds.bonds(), b.wn.count(), b.samples, b.wn.counts().size()});
    n.insert(n.end(), b.wn.counts().begin(), b.wn.counts().end());
    p.own.insert(p.own.end(), b.kinetic_own.begin(), b.kinetic_own.end());
    p.own.insert(p.own.end(), {b.spin_variance_own.x, b.spin_variance_own.y, b.spin_variance_own.z});
  }
  return p;
}

std::vector<Block> unpack_blocks(const PackedBlocks& p) {
  if (p.reals.size() % kBlockReals != 0) throw std::invalid_argument("saved blocks: reals do not make whole blocks");
  if (!p.own.empty() && p.own.size() != p.reals.size() / kBlockReals * kBlockOwnReals)
    throw std::invalid_argument("saved blocks: the own-mean sums do not match the blocks");
  std::vector<Block> blocks;
  std::size_t at = 0;
  for (std::size_t k = 0; k < p.reals.size() / kBlockReals; ++k) {
    const double* r = p.reals.data() + k * kBlockReals;
    if (at + kBlockIntegers > p.integers.size() || p.integers[at + 4] > kMostBins ||
        at + kBlockIntegers + p.integers[at + 4] > p.integers.size())
      throw std::invalid_argument("saved blocks: integers do not make whole blocks");
    const std::uint64_t* n = p.integers.data() + at;
    Block b(r[26]);
    b.t_begin = r[0];
    b.t_end = r[1];
    std::copy(r + 2, r + 11, b.virial.begin());
    b.dissipated = r[11];
    diagnostics::Harmonics6 sum;
    std::copy(r + 12, r + 26, sum.begin());
    b.bonds = BondOrder::restored(sum, n[1]);
    b.wn = WnDistribution::restored(r[26], r[27], {n + kBlockIntegers, n + kBlockIntegers + n[4]}, n[2], r[28]);
    std::copy(r + 29, r + 38, b.kinetic.begin());
    b.spin_mean = {r[38], r[39], r[40]};
    b.spin_variance = {r[41], r[42], r[43]};
    if (p.own.empty()) {
      b.kinetic_own.fill(std::numeric_limits<double>::quiet_NaN());
      const double nan = std::numeric_limits<double>::quiet_NaN();
      b.spin_variance_own = {nan, nan, nan};
    } else {
      const double* o = p.own.data() + k * kBlockOwnReals;
      std::copy(o, o + 9, b.kinetic_own.begin());
      b.spin_variance_own = {o[9], o[10], o[11]};
    }
    b.collisions = n[0];
    b.samples = n[3];
    blocks.push_back(std::move(b));
    at += kBlockIntegers + n[4];
  }
  if (at != p.integers.size()) throw std::invalid_argument("saved blocks: integers do not make whole blocks");
  return blocks;
}

}  // namespace bagnold::ed

// SPDX-License-Identifier: MIT
// f(w_n) of Sec. V: the distribution of the normal relative velocity w_n of pairs at contact just
// before they collide, and its composite fit, Eqs. 7–10.
//
// Collisions sample w_n with weight w_n (a faster pair meets sooner), so the pair distribution is
// f(w) ∝ h(w)/w with h the histogram of w_n over collisions, and ∫ wᵏ⁺¹ f dw / ∫ w f dw = ⟨wᵏ⟩ over
// collisions. With that reading Eqs. 8–9 (garbled in print) are the forms consistent with
// T_wn = 3/α² and with elastic spheres at equilibrium, whose f is the Gaussian of variance 2T/m
// (α = (3/2)^(1/2), T_wn = 2, C = 0 as Eq. 10 gives for e_n = 1):
//   Eq. 8:  α    = [∫ w³ f dw / (6 ∫ w f dw)]^(−1/2) = [⟨w²⟩/6]^(−1/2)
//   Eq. 9:  T_wn = ∫ w³ f dw / (2 ∫ w f dw)          = ⟨w²⟩/2 = 3/α²
//   Eq. 7:  f(w) = C α e^{−α w} + (1 − C) (2/(π T_wn))^(1/2) e^{−w²/(2 T_wn)},  w > 0,
// both parts normalised to 1 on w > 0 like the measured f (Fig. 18: "area under the curve is 1"), so
// the paper's common factor 1/(1 + e_n^{-1}) is left out. C is fitted by least squares over the bins
// ("minimizing the mean square of the deviation"), with α and T_wn from the moment.
// w is in units of √(T/m), T of Eq. 5 (the paper's w_n* = w_n/T^(1/2), Sec. V).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace bagnold::ed {

struct WnFit {
  double alpha = 0.0, t_wn = 0.0, c = 0.0;
};

class WnDistribution {
 public:
  // Bins of width bin_width × unit over [0, bins × bin_width × unit); unit is a velocity scale fixed
  // before the data arrive (√T of the equilibrated state). The moment is kept exactly.
  WnDistribution(double unit, int bins = 100, double bin_width = 0.1);

  void add(double w_n);
  void merge(const WnDistribution& other);
  std::uint64_t count() const { return count_; }
  // The histogram as it stands, to save and restore (shear_box_state.hpp).
  double unit() const { return unit_; }
  double bin_width() const { return bin_width_; }
  const std::vector<std::uint64_t>& counts() const { return counts_; }
  double sum_w2() const { return sum_w2_; }
  static WnDistribution restored(double unit, double bin_width, std::vector<std::uint64_t> counts,
                                 std::uint64_t count, double sum_w2) {
    WnDistribution w(unit, 0, bin_width);
    w.counts_ = std::move(counts);
    w.count_ = count;
    w.sum_w2_ = sum_w2;
    return w;
  }

  // Bin edges, in units of √(T/m), and f (area 1 over the bins).
  std::vector<double> edges(double temperature) const;
  std::vector<double> density(double temperature) const;
  WnFit fit(double temperature) const;

 private:
  double unit_, bin_width_;
  std::vector<std::uint64_t> counts_;  // collisions per bin: h
  std::uint64_t count_ = 0;
  double sum_w2_ = 0.0;
};

}  // namespace bagnold::ed

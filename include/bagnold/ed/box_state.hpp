// SPDX-License-Identifier: MIT
// The verdict of a shear-box run (summary.json flow_state) and the watch for inelastic collapse.
//
// Drifts. The production is cut into kSubBlocks sub-blocks of equal collision count; each gives a
// series point: the translational temperature T, the pressure p, the collision rate and the
// simulated time per collision τ (measurements.hpp). For each quantity X
//   drift(X) = b / mean(X), b the slope of the least-squares line through X_k against the fraction
//              of the production done, x_k = (k + 1/2)/K: the relative change over the production;
//   err      = the standard error of b (K − 2 degrees of freedom) / |mean(X)|.
// Verdict:
//   "drifting"  some |drift| > 3 err (a significant drift) or |drift| > kDriftTolerance (too large to
//               call steady however noisy the series), or a value that is not finite;
//   "unknown"   none drifting, but some 3 err > kDriftTolerance: a drift that large could hide in the
//               noise (too noisy to tell);
//   "steady"    otherwise: every drift below 3 err, and 3 err below kDriftTolerance.
// The failures "overlap" and "inelastic_collapse" are named where they are found (shear_box.cpp).
//
// Collapse. Inelastic collapse shows as a clock that stops: collisions pile up in a cluster while
// the simulated time hardly advances. ClockWatch measures τ over consecutive windows of a fixed
// number of collisions and compares each with a reference window (the first of equilibration, then
// the last before production): a window whose τ is below kStallFraction of the reference is a stall,
// found at most two windows after the clock stops. A steady state changes τ by far less: from the
// hot start (T = 4 γ̇² d²) to the densest steady states of the paper (φ = 0.56, e_n = 0.6) the
// collision rate rises about tenfold.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bagnold::ed {

inline constexpr int kSubBlocks = 16;
inline constexpr double kDriftTolerance = 0.1;
inline constexpr double kSignificance = 3.0;
inline constexpr std::uint64_t kClockWindow = 10000;
inline constexpr double kStallFraction = 1e-3;

struct Drift {
  double slope = 0.0, err = 0.0;  // relative change over the production, its one-sigma error
};

struct SeriesPoint {
  double temperature = 0.0, pressure = 0.0, collision_rate = 0.0, time_per_collision = 0.0;
};

struct BoxVerdict {
  std::string flow_state = "unknown";
  Drift temperature, pressure, collision_rate, time_per_collision;
};

// Relative drift of equally spaced values (at least 3).
Drift relative_drift(const std::vector<double>& values);

BoxVerdict box_verdict(const std::vector<SeriesPoint>& series);

class ClockWatch {
 public:
  ClockWatch(std::uint64_t first_collision, double first_time, std::uint64_t window = kClockWindow,
             double stall_fraction = kStallFraction)
      : window_(window), fraction_(stall_fraction), start_(first_collision), start_time_(first_time) {}

  std::uint64_t next_check() const { return start_ + window_; }
  // Call when the collision count reaches next_check(): closes the window; true if it stalled.
  bool stalled(std::uint64_t collisions, double time);
  // The last window closed becomes the reference (the start of production).
  void rebase() {
    if (last_ > 0.0) reference_ = last_;
  }
  double reference() const { return reference_; }  // τ of the reference window, 0 until one closed
  double last() const { return last_; }            // τ of the last window closed
  std::uint64_t window() const { return window_; }
  double fraction() const { return fraction_; }

  // The open window and the τ's so far, to save and restore (shear_box_state.hpp).
  struct Reading {
    std::uint64_t start = 0;
    double start_time = 0.0, reference = 0.0, last = 0.0;
  };
  Reading reading() const { return {start_, start_time_, reference_, last_}; }
  explicit ClockWatch(const Reading& r) : ClockWatch(r.start, r.start_time) {
    reference_ = r.reference;
    last_ = r.last;
  }

 private:
  std::uint64_t window_;
  double fraction_;
  std::uint64_t start_;
  double start_time_;
  double reference_ = 0.0, last_ = 0.0;
};

}  // namespace bagnold::ed

// SPDX-License-Identifier: MIT
// Lees–Edwards boundaries for homogeneous simple shear u_x = γ̇ y (x flow, y gradient, z vorticity)
// in a cubic periodic box of side L cut into n cells of width w = L/n per side.
//
// Glossary
//   shift δ(t)       x displacement of the periodic image above the box (y + L); it moves at +γ̇L, so
//                    δ = γ̇ L t. The image below is displaced by −δ and moves at −γ̇L.
//   wrapped shift δ' the same displacement reduced modulo L, kept in [f w, (f+1) w].
//   window offset f  the integer part of δ'/w: which cells of the bottom row face a cell of the top row.
//   window event     the moment f changes (every 1/(|γ̇| n)): a column of image cells slides into the
//                    neighbour window of every top-row cell (cell_grid.hpp).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "bagnold/core/vec3.hpp"

namespace bagnold::ed {

class LeesEdwards {
 public:
  LeesEdwards(double length, int cells, double shear_rate)
      : length_(length), width_(length / cells), shear_rate_(shear_rate), cells_(cells) {
    if (shear_rate_ < 0.0) set_interval(-1, 0.0);
  }

  double shear_rate() const { return shear_rate_; }
  bool sliding() const { return shear_rate_ != 0.0; }
  // Velocity of the image above relative to the box: the jump of u_x = γ̇ y across y = L.
  double image_velocity() const { return shear_rate_ * length_; }
  int window_offset() const { return offset_; }

  // δ'(t), valid between the last and the next window event. Written as base + γ̇L (t − t_event) so
  // that successive evaluations differ by exactly the straight-line motion, whatever the size of t.
  double shift(double t) const { return base_ + shear_rate_ * length_ * (t - t_event_); }

  double next_event_time() const {
    if (shear_rate_ > 0.0) return static_cast<double>(k_ + 1) / (shear_rate_ * cells_);
    if (shear_rate_ < 0.0) return static_cast<double>(k_) / (shear_rate_ * cells_);
    return std::numeric_limits<double>::infinity();
  }

  void pass_event() {
    const double t = next_event_time();
    set_interval(shear_rate_ > 0.0 ? k_ + 1 : k_ - 1, t);
  }

  // The interval k and the time it began: with them a restart is in the same interval, to the bit.
  std::int64_t interval() const { return k_; }
  double interval_begin() const { return t_event_; }
  void restore(std::int64_t k, double begin) { set_interval(k, begin); }

  // Brings a pair separation dr = r_i − r_j and relative velocity dv = v_i − v_j at time t to the
  // nearest image: first through the sliding y faces, then the plain periodic x and z faces.
  void minimum_image(Vec3& dr, Vec3& dv, double t) const {
    const double half = 0.5 * length_;
    if (dr.y > half) {
      dr.y -= length_;
      dr.x -= shift(t);
      dv.x -= image_velocity();
    } else if (dr.y < -half) {
      dr.y += length_;
      dr.x += shift(t);
      dv.x += image_velocity();
    }
    dr.x -= length_ * std::nearbyint(dr.x / length_);
    dr.z -= length_ * std::nearbyint(dr.z / length_);
  }

 private:
  // Enters the interval k ≤ γ̇ n t < k + 1 at time t.
  void set_interval(std::int64_t k, double t) {
    k_ = k;
    offset_ = static_cast<int>(((k % cells_) + cells_) % cells_);
    base_ = (shear_rate_ > 0.0 ? offset_ : offset_ + 1) * width_;
    t_event_ = t;
  }

  double length_, width_, shear_rate_;
  int cells_;
  std::int64_t k_ = 0;  // floor(γ̇ n t)
  int offset_ = 0;      // f = k mod n
  double base_ = 0.0;   // δ' at t_event_
  double t_event_ = 0.0;
};

}  // namespace bagnold::ed

// SPDX-License-Identifier: MIT
// The inner loop of the event-driven engine: the earliest contact of one sphere with a list of
// candidates, held as a structure of arrays at the present time (engine.hpp, "A scan").
//
// Two loops over chunks of kLanes candidates, neither with a branch on the data: every contact time
// (the compiler turns a chunk into vector instructions; the arrays have kLanes − 1 readable slots
// past the end, so there is no remainder to peel), then the earliest, each lane keeping its own and
// the lanes merged at the end. Ties go to the lowest slot, as in a plain scan.
//
// Images. Candidates are stored as they are in the box. A scan whose cells reach through the x or z
// faces brings each candidate to the image nearest an anchor, by the nearest multiple of L in x and
// z (Images::x_z); one that reaches through the y faces too takes the Lees–Edwards image there first
// (lees_edwards.hpp, Images::all): with s = round(Δy/L) ∈ {−1, 0, 1} the candidate is displaced by
// s δ' in x and s L in y and moves s γ̇L faster in x. The x displacement is summed first and added
// once, so that a candidate's image is the same to the last bit whichever way its cell was reached.
// The anchor is the centre of the scanning sphere's cell, and for a candidate across a sliding face
// the centre of the four-cell window it was found in (cell_grid.hpp): the window spans 4 w, its
// cells lie within 2 w of that centre, so the image chosen is the one the window names for any box
// of n ≥ 4 cells. (The image nearest the sphere itself can be another one once 3 w ≥ L/2, n ≤ 6: a
// collision in the window's image was then missed, issue 18.) For n ≥ 7 both rules agree.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "bagnold/core/vec3.hpp"
#include "bagnold/ed/collision_rule.hpp"

namespace bagnold::ed {

inline constexpr int kLanes = 4;

enum class Images { none, x_z, all };  // the box faces a scan's cells reach through

struct CandidateArrays {
  const std::int32_t* index;                // particle of each slot
  const double *x, *y, *z, *vx, *vy, *vz;  // [begin, end + kLanes − 1) readable
};

struct ImageFrame {
  double length = 0.0;
  double shift = 0.0;           // δ' now
  double image_velocity = 0.0;  // γ̇ L
  Vec3 anchor;                  // centre of the scanning sphere's cell
  // x of the window centre across the face y = L, less anchor.x: ε − w/2 with ε = δ' − f w; across
  // y = 0 it is the opposite (cell_grid.hpp: windows cx−2−f … cx+1−f above, cx−1+f … cx+2+f below).
  double window_slide = 0.0;
};

struct EarliestContact {
  double time;  // from now; the bound passed in when no candidate beats it
  int slot;     // −1 when none does
};

// Contact times from now of particle self, at r with velocity v, with candidates [begin, end) into
// times[begin, end), and +∞ into the kLanes − 1 slots after (earliest() reads whole chunks).
template <Images Reach, bool Growing>
void contact_times(std::int32_t self, const Vec3& r, const Vec3& v, const CandidateArrays& c, int begin,
                   int end, double sigma, double growth, const ImageFrame& frame, double* __restrict times) {
  constexpr double never = std::numeric_limits<double>::infinity();
  const double length = frame.length, inverse = 1.0 / frame.length;
  const Vec3 anchor = frame.anchor;
  const double* __restrict cx = c.x + begin;
  const double* __restrict cy = c.y + begin;
  const double* __restrict cz = c.z + begin;
  const double* __restrict cvx = c.vx + begin;
  const double* __restrict cvy = c.vy + begin;
  const double* __restrict cvz = c.vz + begin;
  double* __restrict out = times + begin;
  const int chunks = (end - begin + kLanes - 1) / kLanes;
  for (int q = 0; q < chunks; ++q)
    for (int k = 0; k < kLanes; ++k) {
      const int m = q * kLanes + k;
      double x = cx[m], y = cy[m], z = cz[m], vx = cvx[m];
      if constexpr (Reach == Images::all) {
        const double sy = std::nearbyint((anchor.y - y) * inverse);
        const double sx = std::nearbyint((anchor.x + sy * (frame.window_slide - frame.shift) - x) * inverse);
        x += sy * frame.shift + sx * length;
        y += sy * length;
        vx += sy * frame.image_velocity;
      } else if constexpr (Reach == Images::x_z) {
        x += std::nearbyint((anchor.x - x) * inverse) * length;
      }
      if constexpr (Reach != Images::none) z += std::nearbyint((anchor.z - z) * inverse) * length;
      const Vec3 dr{r.x - x, r.y - y, r.z - z};
      const Vec3 dv{v.x - vx, v.y - cvy[m], v.z - cvz[m]};
      if constexpr (Growing)  // growing spheres would meet themselves at once
        out[m] = c.index[begin + m] == self ? never : time_to_contact(dr, dv, sigma, growth);
      else  // at fixed σ a sphere meets itself never (dv = 0 exactly, so b = 0)
        out[m] = time_to_contact(dr, dv, sigma);
    }
  for (int k = 0; k < kLanes - 1; ++k) times[end + k] = never;
}

// The earliest of times[begin, end) if before bound, lowest slot first; slot −1 if none. The lanes
// are a vector type (GCC and Clang): compilers vectorise no arg-min loop written in scalars.
inline EarliestContact earliest(const double* times, int begin, int end, double bound) {
  using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));
  static_assert(kLanes == 4);
  Lanes best = bound - Lanes{}, slot = -1.0 - Lanes{}, here = Lanes{0, 1, 2, 3} + begin;
  for (int m0 = begin; m0 < end; m0 += kLanes, here += kLanes) {
    Lanes t;
    std::memcpy(&t, times + m0, sizeof t);
    const auto earlier = t < best;
    best = earlier ? t : best;
    slot = earlier ? here : slot;
  }
  EarliestContact out{bound, -1};
  double out_slot = -1.0;
  for (int k = 0; k < kLanes; ++k)
    if (best[k] < out.time || (best[k] == out.time && slot[k] < out_slot)) out.time = best[k], out_slot = slot[k];
  out.slot = static_cast<int>(out_slot);
  return out;
}

}  // namespace bagnold::ed

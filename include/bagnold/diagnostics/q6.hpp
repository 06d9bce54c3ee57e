// SPDX-License-Identifier: MIT
// Bond-orientational order Q6 (Eq. 3-4) of the bonds (contact normals) around a particle.
// Eq. 3 is printed with (2l+1)/4pi and Eq. 4 without the factorial ratio of the orthonormal
// Y_lm; what is computed is Steinhardt's Q6 = [4pi/13 sum_m |<Y_6m>|^2]^(1/2) with orthonormal
// Y_6m, the definition for which fcc gives 0.5745 and a single bond gives 1. Y_6,-m = (-1)^m
// conj(Y_6m), so only m = 0..6 are kept.
#pragma once

#include <array>

#include "bagnold/core/vec3.hpp"

namespace bagnold::diagnostics {

// (Re, Im) of Y_6m(n) for m = 0..6, each up to an m-dependent phase that |.|^2 does not see.
using Harmonics6 = std::array<double, 14>;

// Y_6m of the unit vector n (Eq. 4).
Harmonics6 harmonics6(const Vec3& n);

// Q6 from the mean of Y_6m over the bonds (Eq. 3).
double q6_from_mean(const Harmonics6& mean);

}  // namespace bagnold::diagnostics

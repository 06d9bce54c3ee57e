// SPDX-License-Identifier: MIT
// Energy balance of a chute (summary.json "energy_balance"): the work of gravity against the
// energy the contacts dissipate, both per unit base area and time [m g^3/2 d^-1/2].
//
// Dissipation channels: normal and tangential dashpots, Coulomb slip, and the tangential spring
// energy a contact still holds when it ends (its history is dropped: without a Coulomb cap that
// is most of the frictionless linear model's dissipation in a dense flow).
// Whole bed: every flowing particle and every contact, the base's included. The base is frozen,
// so it does no work, and in a steady flow the kinetic and elastic energy do not drift:
// dissipation / work of gravity = 1 (what a correct dissipation estimator must give).
// Over a finite window the bed also stores or releases kinetic energy: the storage term
// dE/dt = (E_last - E_first)/(t_last - t_first) from the whole-flow series, and
// ratio_with_storage = dissipation / (work of gravity - dE/dt), which is 1 in any flow (steady
// or not) up to the sampling noise of the powers, and is the sharper test of the estimator.
// Bulk (diagnostics.bulk): the same sums over its bins, plus the shear work sigma_yx gammadot.
// Gravity's work on the bulk need not equal the bulk's dissipation: with Eq. 1,
//   int rho g sin(theta) U dy = -[sigma_yx U] + int sigma_yx gammadot dy,
// the stress carries energy down through the bulk's faces, and the fluctuation energy flux
// carries some out; dissipation / shear work = 1 up to that flux's divergence.
//
// Each value is {"mean", "err"} with err from the closed blocks (bulk.hpp's convention).
#pragma once

#include <nlohmann/json.hpp>

#include "bagnold/diagnostics/chute_statistics.hpp"

namespace bagnold::diagnostics {

// The balance's numbers for one set of samples whose kinetic energy changes at `storage` per
// unit base area and time, in this order:
// bed: gravity, the 4 channels (bin_sums.hpp), dissipation, ratio, storage, ratio with storage;
// bulk: gravity, shear, the 4 channels, dissipation, ratio, ratio to the shear work.
std::vector<double> energy_balance_values(const BinSums& sums, const BinSpec& bins, double dt,
                                          const std::array<double, 2>& bulk, double storage);

nlohmann::json energy_balance_json(const Reduced& r);

}  // namespace bagnold::diagnostics

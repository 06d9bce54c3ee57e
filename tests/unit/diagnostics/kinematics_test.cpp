// SPDX-License-Identifier: MIT
// A synthetic flow with prescribed U(y) = gammadot y, Omega_z = -gammadot/2 and Gaussian velocity
// and spin spreads, u'_x correlated with u'_y, gives them back: phi, U, gammadot,
// Omega_z/gammadot, T (Eq. 5), the anisotropy ratios (Fig. 15) and the kinetic stress
// (sigma_yx/sigma_yy = c, so tan_theta_measured = -c).
//
// Within a bin the mean flow itself varies: fluctuations are taken about the mean flow at each
// particle's own height, so T does not depend on the bin width (0.25 to 2 d, within 0.5 %), while
// fluctuations about the bin's mean would add gammadot^2 Var(y) = gammadot^2 (w^2/12 + d^2/20).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bagnold/diagnostics/bulk.hpp"
#include "feed.hpp"
#include "../support/test_scene.hpp"

namespace bagnold::diagnostics {
namespace {

constexpr double kGammadot = 0.5, kSpreadU = 0.3, kSpreadW = 0.6;
constexpr double kCorrelation = -0.4;  // u'_x = s_u (a + c b) with u'_y = s_u b: <u'_x u'_y> = c s_u^2
constexpr double kLx = 10.0, kLz = 5.0, kHeight = 40.0;
constexpr std::size_t kCount = 2000;  // number density 1 per d^3

void fill_sample(dem::State& s, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> ux(0.0, kLx), uy(0.0, kHeight), uz(0.0, kLz);
  std::normal_distribution<double> du(0.0, kSpreadU), dw(0.0, kSpreadW);
  Particles& p = s.particles;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.position[i] = {ux(rng), uy(rng), uz(rng)};
    const double uy = du(rng);
    p.velocity[i] = {kGammadot * p.position[i].y + du(rng) + kCorrelation * uy, uy, du(rng)};
    p.spin[i] = {dw(rng), dw(rng), -0.5 * kGammadot + dw(rng)};
  }
}

TEST(Kinematics, PrescribedShearFlowComesBack) {
  config::Scene scene = test::linear_scene(2e5, 0.8);
  scene.diagnostics.bulk = {3.0, 37.0};
  dem::State s = test::state_with(std::vector<Vec3>(kCount), kLx, kLz);
  ChuteStatistics stats(scene, BinSpec{0.0, 1.0, 40, kLx, kLz});
  std::mt19937_64 rng(7);
  for (int block = 0; block < 4; ++block) {
    for (int k = 0; k < 25; ++k) {
      fill_sample(s, rng);
      stats.begin_sample(s);
      stats.end_sample(s);
      stats.merge_sample([](std::vector<double>&) {});  // one rank
    }
    stats.close_block();
  }
  const Reduced r = stats.reduce([](std::vector<double>&) {});
  const auto v = bulk_values(r.total(), r.bins, r.dt, r.bulk);

  const double ux2 = kSpreadU * kSpreadU * (1.0 + kCorrelation * kCorrelation);
  const double uy2 = kSpreadU * kSpreadU, w2 = kInertia * kSpreadW * kSpreadW;
  const double temperature = (ux2 + 2.0 * uy2 + 3.0 * w2) / 6.0;  // Eq. 5

  EXPECT_NEAR(v[bulk_index("phi")], M_PI / 6.0, 0.01 * M_PI / 6.0);
  EXPECT_NEAR(v[bulk_index("omega_ratio")], -0.5, 0.01);
  EXPECT_NEAR(v[bulk_index("T_star")], temperature / (kGammadot * kGammadot), 0.02 * temperature / 0.25);
  EXPECT_NEAR(v[bulk_index("aniso_u_x")], ux2 / temperature, 0.02 * ux2 / temperature);
  EXPECT_NEAR(v[bulk_index("aniso_u_y")], uy2 / temperature, 0.02 * uy2 / temperature);
  EXPECT_NEAR(v[bulk_index("aniso_omega_z")], w2 / temperature, 0.02 * w2 / temperature);
  // No contacts: sigma_yy = -rho <u'_y^2>, so B_yy = n s_u^2 / gammadot^2 with n = 1.
  EXPECT_NEAR(v[bulk_index("B_yy")], uy2 / (kGammadot * kGammadot), 0.02 * uy2 / 0.25);
  // B_xy = -sigma_xy/gammadot^2 = rho <u'_x u'_y>/gammadot^2 (pressure-tensor sign, as the ED engine).
  EXPECT_NEAR(v[bulk_index("B_xy")], kCorrelation * uy2 / (kGammadot * kGammadot), 0.03 * 0.4 * uy2 / 0.25);
  EXPECT_NEAR(v[bulk_index("tan_theta_measured")], -kCorrelation, 0.03 * 0.4);
  EXPECT_NEAR(v[bulk_index("coordination")], 0.0, 1e-12);

  const Profiles p = compute_profiles(r.total(), r.bins, r.dt);
  for (std::size_t b = 3; b < 37; ++b) {
    EXPECT_NEAR(p.velocity[b][0], kGammadot * p.y[b], 0.01) << "bin " << b;
    EXPECT_NEAR(p.gammadot[b], kGammadot, 0.03 * kGammadot) << "bin " << b;
  }

  // Block errors: one standard deviation of the block values, of the size of the sampling noise;
  // converged() follows them.
  const auto stats4 = bulk_statistics(r);
  EXPECT_GT(stats4[bulk_index("T_star")].err, 0.0);
  EXPECT_LT(stats4[bulk_index("T_star")].err, 0.03 * stats4[bulk_index("T_star")].mean);
  EXPECT_TRUE(converged(r, 0.1));
  EXPECT_FALSE(converged(r, 1e-6));
}

// The same flow binned at widths from 0.25 to 2 d: T (Eq. 5) and its anisotropy are the thermal
// ones within 0.5 % at every width. About the bins' means T would read 3 % (0.25 d) to 15 % (2 d) high.
TEST(Kinematics, TemperatureDoesNotDependOnTheBinWidth) {
  const double ux2 = kSpreadU * kSpreadU * (1.0 + kCorrelation * kCorrelation);
  const double uy2 = kSpreadU * kSpreadU, w2 = kInertia * kSpreadW * kSpreadW;
  const double temperature = (ux2 + 2.0 * uy2 + 3.0 * w2) / 6.0;
  for (const double width : {0.25, 0.5, 1.0, 2.0}) {
    config::Scene scene = test::linear_scene(2e5, 0.8);
    scene.diagnostics.bulk = {3.0, 37.0};
    dem::State s = test::state_with(std::vector<Vec3>(kCount), kLx, kLz);
    ChuteStatistics stats(scene, BinSpec{0.0, width, static_cast<std::size_t>(kHeight / width), kLx, kLz});
    std::mt19937_64 rng(11);
    for (int k = 0; k < 200; ++k) {
      fill_sample(s, rng);
      stats.begin_sample(s);
      stats.end_sample(s);
      stats.merge_sample([](std::vector<double>&) {});  // one rank
    }
    const Reduced r = stats.reduce([](std::vector<double>&) {});
    const auto v = bulk_values(r.total(), r.bins, r.dt, r.bulk);
    const Profiles p = compute_profiles(r.total(), r.bins, r.dt);
    const auto [first, last] = bulk_bins(r.bins, r.bulk);
    double t = 0.0;
    for (std::size_t b = first; b < last; ++b) t += p.temperature[b] / static_cast<double>(last - first);
    EXPECT_NEAR(t, temperature, 0.005 * temperature) << "width " << width;
    EXPECT_NEAR(v[bulk_index("aniso_u_x")], ux2 / temperature, 0.005 * ux2 / temperature) << "width " << width;
    EXPECT_NEAR(v[bulk_index("aniso_u_y")], uy2 / temperature, 0.005 * uy2 / temperature) << "width " << width;
  }
}

// The spin balance's two profiles: a flow whose spin fluctuation follows u'_y (omega'_z = s_w (a +
// c b), u'_y = s_u b) carries I n c s_w s_u of spin up per area and time, whatever the mean
// spin and shear (taken about the local means), and a torque tau on every particle is n tau per
// volume; spin uncorrelated with u'_y carries none.
TEST(Kinematics, SpinCarriedAcrossPlanesAndTheTorqueOnTheParticles) {
  constexpr double kSpinCorrelation = 0.5, kTorque = -0.02;
  config::Scene scene = test::linear_scene(2e5, 0.8);
  dem::State s = test::state_with(std::vector<Vec3>(kCount), kLx, kLz);
  ChuteStatistics stats(scene, BinSpec{0.0, 1.0, 40, kLx, kLz});
  std::mt19937_64 rng(13);
  std::normal_distribution<double> unit(0.0, 1.0);
  Particles& p = s.particles;
  for (int k = 0; k < 200; ++k) {
    fill_sample(s, rng);
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      const double b = p.velocity[i].y / kSpreadU;
      p.spin[i].z = -0.5 * kGammadot + 0.1 * p.position[i].y + kSpreadW * (unit(rng) + kSpinCorrelation * b);
      p.torque[i] = {0.0, 0.0, kTorque};
    }
    stats.begin_sample(s);
    stats.end_sample(s);
    stats.merge_sample([](std::vector<double>&) {});  // one rank
  }
  const Reduced r = stats.reduce([](std::vector<double>&) {});
  const Profiles prof = compute_profiles(r.total(), r.bins, r.dt);
  const double carried = kInertia * kSpinCorrelation * kSpreadW * kSpreadU;  // n = 1 per d^3
  double flux_z = 0.0, flux_x = 0.0;
  for (std::size_t b = 3; b < 37; ++b) {
    flux_z += prof.spin_flux[b][2] / 34.0;
    flux_x += prof.spin_flux[b][0] / 34.0;
    // n = 1 per d^3: about 50 spheres a bin, drawn anew in each of 200 samples, 1 % in the mean; 5 %: 5 sigma.
    EXPECT_NEAR(prof.torque[b][2], kTorque, 0.05 * std::abs(kTorque)) << "bin " << b;
  }
  // Over 34 x 200 samples of about 50 spheres: 0.3 % of the flux's spread; 2 % allows 6 of them.
  EXPECT_NEAR(flux_z, carried, 0.02 * carried);
  EXPECT_NEAR(flux_x, 0.0, 0.02 * carried);
}

}  // namespace
}  // namespace bagnold::diagnostics

namespace bagnold::diagnostics {
namespace {

// Sec. V: 30 collisions at w_n = 0.5275 in a bin with T = 0.25 and 12 particles, over 10 samples
// of dt = 0.01: f(w_n/sqrt T) is all in [1.0, 1.1) (density 10), nu = 30 / (12 x 10 x 0.01).
TEST(Collisions, FrequencyAndScaledHistogram) {
  BinSums sums(1);
  sums.samples() = 10.0;
  sums.at(0, field::mass) = 12.0 * 10.0;
  sums.at(0, field::velocity2 + xx) = sums.at(0, field::velocity2 + yy) = sums.at(0, field::velocity2 + zz) =
      120.0 * 0.25 * 2.0;  // 6T = 3 x 0.5 = 1.5 per particle, no spin
  sums.at(0, field::collisions) = 30.0;
  sums.at(0, field::wn + static_cast<std::size_t>(0.5275 / kRawWidth)) = 30.0;
  const BinSpec bins{0.0, 1.0, 1, 20.0, 10.0};
  const Profiles p = compute_profiles(sums, bins, 0.01);
  EXPECT_NEAR(p.temperature[0], 0.25, 1e-12);
  EXPECT_NEAR(p.collision_frequency[0], 30.0 / (12.0 * 10.0 * 0.01), 1e-12);
  const std::vector<double> f = scaled_wn_density(sums, p, 0, 1);
  EXPECT_NEAR(f[10], 1.0 / (kScaledMax / kScaledBins), 1e-9);
  EXPECT_NEAR(f[9] + f[11], 0.0, 1e-12);
}

// As many collisions at w_n* = 1.0125 as at 2.0125: twice as many pairs approach at the slower
// speed (collisions sample w_n f), so f is twice as high there.
TEST(Collisions, HistogramIsThePairDistribution) {
  BinSums sums(1);
  sums.samples() = 1.0;
  sums.at(0, field::mass) = 1.0;
  sums.at(0, field::velocity2 + xx) = sums.at(0, field::velocity2 + yy) = sums.at(0, field::velocity2 + zz) = 2.0;
  sums.at(0, field::wn + 202) = sums.at(0, field::wn + 402) = 50.0;  // slots of width 0.005, T = 1
  const Profiles p = compute_profiles(sums, BinSpec{0.0, 1.0, 1, 20.0, 10.0}, 0.01);
  ASSERT_NEAR(p.temperature[0], 1.0, 1e-12);
  const std::vector<double> f = scaled_wn_density(sums, p, 0, 1);
  EXPECT_NEAR(f[10] / f[20], 2.0125 / 1.0125, 1e-9);
  EXPECT_NEAR((f[10] + f[20]) * (kScaledMax / kScaledBins), 1.0, 1e-9);
}

}  // namespace
}  // namespace bagnold::diagnostics

namespace bagnold::diagnostics {
namespace {

// The whole flow moving as one from sample to sample (an offset a_s of the velocity, the same at
// every height, as a small box's collective motion): T about the production's mean profile (Eq. 5)
// counts it, m <a^2>/6 more per particle; T about each sample's own bin mean (T_own) does not, and
// reads the thermal T within 0.5 % at every bin width. Over 4 ranks (particles dealt round-robin,
// merge_sample's collective played by hand) the own-mean sums are those of one rank.
TEST(Kinematics, OwnMeanTemperatureLeavesOutTheBinsMotionAsAWhole) {
  const double ux2 = kSpreadU * kSpreadU * (1.0 + kCorrelation * kCorrelation);
  const double uy2 = kSpreadU * kSpreadU, w2 = kInertia * kSpreadW * kSpreadW;
  const double thermal = (ux2 + 2.0 * uy2 + 3.0 * w2) / 6.0;
  constexpr double kCollectiveX = 0.3, kCollectiveZ = 0.2;
  const double collective = kMass * (kCollectiveX * kCollectiveX + kCollectiveZ * kCollectiveZ) / 6.0;
  for (const double width : {0.5, 1.0, 2.0}) {
    config::Scene scene = test::linear_scene(2e5, 0.8);
    scene.diagnostics.bulk = {3.0, 37.0};
    const BinSpec bins{0.0, width, static_cast<std::size_t>(kHeight / width), kLx, kLz};
    constexpr int kRanks = 4;
    std::vector<ChuteStatistics> rank(kRanks, ChuteStatistics(scene, bins));
    ChuteStatistics one(scene, bins);
    dem::State s = test::state_with(std::vector<Vec3>(kCount), kLx, kLz);
    std::vector<dem::State> part(kRanks, test::state_with(std::vector<Vec3>(kCount / kRanks), kLx, kLz));
    std::mt19937_64 rng(13);
    std::normal_distribution<double> offset(0.0, 1.0);
    for (int k = 0; k < 400; ++k) {
      fill_sample(s, rng);
      const Vec3 a{kCollectiveX * offset(rng), 0.0, kCollectiveZ * offset(rng)};
      for (std::size_t i = 0; i < kCount; ++i) {
        s.particles.velocity[i] = s.particles.velocity[i] + a;
        Particles& q = part[i % kRanks].particles;
        q.position[i / kRanks] = s.particles.position[i];
        q.velocity[i / kRanks] = s.particles.velocity[i];
        q.spin[i / kRanks] = s.particles.spin[i];
      }
      one.begin_sample(s);
      one.end_sample(s);
      one.merge_sample([](std::vector<double>&) {});  // one rank
      std::vector<double> sums;
      for (int r = 0; r < kRanks; ++r) {
        rank[r].begin_sample(part[r]);
        rank[r].end_sample(part[r]);
        ChuteStatistics copy = rank[r];
        copy.merge_sample([&](std::vector<double>& v) {
          if (sums.empty()) sums.assign(v.size(), 0.0);
          for (std::size_t j = 0; j < v.size(); ++j) sums[j] += v[j];
        });
      }
      for (int r = 0; r < kRanks; ++r) rank[r].merge_sample([&](std::vector<double>& v) { v = sums; });
    }
    const Reduced r = one.reduce([](std::vector<double>&) {});
    const Profiles p = compute_profiles(r.total(), r.bins, r.dt);
    const auto [first, last] = bulk_bins(r.bins, r.bulk);
    double t = 0.0, t_own = 0.0;
    for (std::size_t b = first; b < last; ++b) {
      t += p.temperature[b] / static_cast<double>(last - first);
      t_own += p.temperature_own[b] / static_cast<double>(last - first);
    }
    EXPECT_NEAR(t_own, thermal, 0.005 * thermal) << "width " << width;
    EXPECT_NEAR(t, thermal + collective, 0.02 * (thermal + collective)) << "width " << width;
    const auto v = bulk_values(r.total(), r.bins, r.dt, r.bulk);
    EXPECT_NEAR(v[bulk_index("T_star_own")], thermal / (kGammadot * kGammadot), 0.005 * thermal / 0.25) << width;

    // The same sums over 4 ranks: each own-mean entry of every bin within rounding of one rank's.
    std::vector<double> from[kRanks];
    for (int k = 1; k < kRanks; ++k) rank[k].reduce([&](std::vector<double>& x) { from[k] = x; });
    const Reduced split = rank[0].reduce([&](std::vector<double>& x) {
      for (int k = 1; k < kRanks; ++k)
        for (std::size_t j = 0; j < x.size(); ++j) x[j] += from[k][j];
    });
    const BinSums whole = r.total(), parts = split.total();
    for (std::size_t b = 0; b < bins.count; ++b)
      for (std::size_t f = field::own_mean; f < field::count; ++f)
        EXPECT_NEAR(parts.at(b, f), whole.at(b, f), 1e-9 * (1.0 + std::abs(whole.at(b, f)))) << b << " " << f;
  }
}

// A checkpoint's statistics written before the spin balance's sums, or before the own-mean sums
// too, continue: widened, they unpack, every older sum kept and the missing sums NaN (so T_own
// reads null and the spin flux NaN, not a wrong number); the layout of today is left as it is.
TEST(Kinematics, OlderPackedStatisticsWidenWithTheMissingSumsNaN) {
  config::Scene scene = test::linear_scene(2e5, 0.8);
  const BinSpec bins{0.0, 1.0, 40, kLx, kLz};
  ChuteStatistics stats(scene, bins);
  dem::State s = test::state_with(std::vector<Vec3>(kCount), kLx, kLz);
  std::mt19937_64 rng(5);
  for (int k = 0; k < 6; ++k) {
    fill_sample(s, rng);
    stats.begin_sample(s);
    stats.end_sample(s);
    stats.merge_sample([](std::vector<double>&) {});  // one rank
    if (k == 2) stats.close_block();
  }
  const std::vector<double> now = stats.pack();
  std::vector<double> same = now;
  EXPECT_EQ(widen_packed_statistics(same, bins.count), 0u);
  EXPECT_EQ(same, now);
  for (const std::size_t fields : {field::spin_flux, field::own_mean}) {
    // The older layout: each bin's sums cut after `fields`.
    const std::size_t block = BinSums(bins.count).values().size(), blocks = 1;
    std::vector<double> old(now.begin(), now.begin() + 2 + blocks);
    for (std::size_t k = 0; k <= blocks; ++k) {
      const auto at = now.begin() + static_cast<std::ptrdiff_t>(2 + blocks + k * block);
      for (std::size_t b = 0; b < bins.count; ++b)
        old.insert(old.end(), at + static_cast<std::ptrdiff_t>(b * field::count),
                   at + static_cast<std::ptrdiff_t>(b * field::count + fields));
      old.insert(old.end(), at + static_cast<std::ptrdiff_t>(bins.count * field::count), at + static_cast<std::ptrdiff_t>(block));
    }
    old.insert(old.end(), now.begin() + static_cast<std::ptrdiff_t>(2 + blocks + (blocks + 1) * block), now.end());
    ChuteStatistics restored(scene, bins);
    EXPECT_FALSE(restored.unpack(old));
    ASSERT_EQ(widen_packed_statistics(old, bins.count), fields);
    ASSERT_TRUE(restored.unpack(old));
    const std::vector<double> again = restored.pack();
    ASSERT_EQ(again.size(), now.size());
    std::size_t nan = 0;
    for (std::size_t k = 0; k < now.size(); ++k) {
      if (std::isnan(again[k])) ++nan;
      else EXPECT_EQ(again[k], now[k]) << "entry " << k;
    }
    EXPECT_EQ(nan, (blocks + 1) * bins.count * (field::count - fields));
    const Reduced r = restored.reduce([](std::vector<double>&) {});
    const auto v = bulk_values(r.total(), r.bins, r.dt, r.bulk);
    EXPECT_EQ(std::isnan(v[bulk_index("T_star_own")]), fields == field::own_mean);
    EXPECT_EQ(std::isnan(v[bulk_index("D_star_own")]), fields == field::own_mean);
    EXPECT_TRUE(std::isfinite(v[bulk_index("T_star")]));
    const Profiles p = compute_profiles(r.total(), r.bins, r.dt);
    EXPECT_TRUE(std::isnan(p.spin_flux[10][2]));
    EXPECT_TRUE(std::isnan(p.torque[10][2]));
    EXPECT_TRUE(std::isfinite(p.spin[10][2]));
  }
}

}  // namespace
}  // namespace bagnold::diagnostics

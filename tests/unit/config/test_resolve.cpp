// SPDX-License-Identifier: MIT
// resolve() against Appendix A and every row of Table II (reference/PARAMETERS.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "config_test_util.hpp"

namespace bagnold::config {
namespace {

// A row of Table II as printed: k_n, gamma_n, e_n, t_c, dt = 0.02 t_c.
struct TableRow {
  const char* k_n;
  const char* gamma_n;
  const char* e_n;
  const char* t_c;
  const char* dt;
};

constexpr TableRow table_ii[] = {
    {"2e5", "89.62", "0.8", "4.980e-3", "9.96e-5"},   {"2e6", "283.40", "0.8", "1.575e-3", "3.15e-5"},
    {"2e7", "896.19", "0.8", "4.980e-4", "9.96e-6"},  {"2e8", "2834.01", "0.8", "1.575e-4", "3.15e-6"},
    {"2e5", "203.01", "0.6", "5.033e-3", "1.01e-4"},  {"2e6", "641.97", "0.6", "1.591e-3", "3.18e-5"},
    {"2e7", "2030.09", "0.6", "5.033e-4", "1.01e-5"}, {"2e8", "6419.72", "0.6", "1.591e-4", "3.18e-6"},
    {"2e5", "42.40", "0.9", "4.970e-3", "9.94e-5"},   {"2e6", "134.07", "0.9", "1.572e-3", "3.14e-5"},
    {"2e7", "423.98", "0.9", "4.970e-4", "9.94e-6"},  {"2e8", "1340.74", "0.9", "1.572e-4", "3.14e-6"},
    {"2e5", "272.53", "0.5", "5.087e-3", "1.02e-4"},  {"2e6", "861.82", "0.5", "1.609e-3", "3.22e-5"},
    {"2e7", "2725.30", "0.5", "5.087e-4", "1.02e-5"}, {"2e8", "8618.15", "0.5", "1.609e-4", "3.22e-6"},
};

// Half a unit in the last printed digit of a number: "4.980e-3" -> 0.0005e-3.
double half_unit(const std::string& printed) {
  const auto e = printed.find('e');
  const std::string mantissa = printed.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::stoi(printed.substr(e + 1));
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  return 0.5 * std::pow(10.0, exponent - decimals);
}

Scene resolved_scene(double k_n, std::optional<double> gamma_n, std::optional<double> e_n) {
  Scene s;
  s.contact.k_n = k_n;
  s.contact.gamma_n = gamma_n;
  s.contact.e_n = e_n;
  resolve(s);
  return s;
}

class TableII : public ::testing::TestWithParam<TableRow> {};

TEST_P(TableII, DampingGivesThePrintedRestitutionContactTimeAndStep) {
  const TableRow row = GetParam();
  const Scene s = resolved_scene(std::stod(row.k_n), std::stod(row.gamma_n), std::nullopt);
  // t_c and dt to half a unit of their last printed digit; e_n (printed with one digit) to 1e-5,
  // the change that rounding gamma_n to its printed 2 decimals can make.
  EXPECT_NEAR(s.resolved.t_c, std::stod(row.t_c), half_unit(row.t_c));
  EXPECT_NEAR(s.resolved.dt, std::stod(row.dt), half_unit(row.dt));
  EXPECT_NEAR(s.resolved.e_n, std::stod(row.e_n), 1e-5);
  EXPECT_EQ(s.resolved.gamma_n, std::stod(row.gamma_n));
  EXPECT_DOUBLE_EQ(s.resolved.k_t, std::stod(row.k_n) * 2.0 / 7.0);
}

TEST_P(TableII, RestitutionGivesThePrintedDampingAndContactTime) {
  const TableRow row = GetParam();
  const Scene s = resolved_scene(std::stod(row.k_n), std::nullopt, std::stod(row.e_n));
  EXPECT_NEAR(s.resolved.gamma_n, std::stod(row.gamma_n), half_unit(row.gamma_n));
  EXPECT_NEAR(s.resolved.t_c, std::stod(row.t_c), half_unit(row.t_c));
  EXPECT_NEAR(s.resolved.dt, std::stod(row.dt), half_unit(row.dt));
  EXPECT_EQ(s.resolved.e_n, std::stod(row.e_n));
}

INSTANTIATE_TEST_SUITE_P(Rows, TableII, ::testing::ValuesIn(table_ii));

TEST(ConfigResolve, RestitutionAndDampingAreInverse) {
  for (const double k_n : {1e3, 2e5, 3.82e9}) {
    for (const double e_n : {0.05, 0.5, 0.7, 0.99}) {
      const Scene from_e = resolved_scene(k_n, std::nullopt, e_n);
      const Scene from_gamma = resolved_scene(k_n, from_e.resolved.gamma_n, std::nullopt);
      EXPECT_NEAR(from_gamma.resolved.e_n, e_n, 1e-12) << "k_n " << k_n;
      EXPECT_NEAR(from_gamma.resolved.t_c / from_e.resolved.t_c, 1.0, 1e-12) << "k_n " << k_n;
    }
  }
}

TEST(ConfigResolve, ElasticContactHasNoDampingAndTheUndampedContactTime) {
  const Scene s = resolved_scene(2e5, std::nullopt, 1.0);
  EXPECT_EQ(s.resolved.gamma_n, 0.0);
  EXPECT_NEAR(s.resolved.t_c, std::numbers::pi / std::sqrt(4e5), 1e-15);  // A6 with gamma_n = 0
}

TEST(ConfigResolve, StepFollowsDtFactorAndTangentialStiffnessFollowsItsRatio) {
  const Scene s = parse_scene("[contact]\ne_n = 0.8\nkt_over_kn = 0.5\n[run]\ndt_factor = 0.01\n", "scene.toml");
  EXPECT_DOUBLE_EQ(s.resolved.dt, 0.01 * s.resolved.t_c);
  EXPECT_DOUBLE_EQ(s.resolved.k_t, 1e5);
}

// Hertz (Table II, lower block): A6 and A7 with k'_n d^1/2 and gamma'_n d^1/2, d = 1; e_n nominal.
TEST(ConfigResolve, HertzUsesA6WithTheUnitDiameterCoefficients) {
  for (const auto& [k_n, gamma_n] :
       {std::pair{2e5, 275.0}, {2e6, 890.0}, {2e8, 8900.0}, {2e5, 55.0}, {2e6, 185.0}, {2e8, 1850.0}}) {
    const Scene s = parse_scene("[contact]\nlaw = \"hertz\"\nmu = 0.5\nk_n = " + std::to_string(k_n) +
                                    "\ngamma_n = " + std::to_string(gamma_n) + "\n",
                                "hertz.toml");
    const double t_c = std::numbers::pi / std::sqrt(2.0 * k_n - gamma_n * gamma_n / 4.0);
    EXPECT_NEAR(s.resolved.t_c / t_c, 1.0, 1e-12);
    EXPECT_NEAR(s.resolved.e_n, std::exp(-gamma_n * t_c / 2.0), 1e-12);
  }
  // The "higher dissipation" Hertz set sits near e_n = 0.5 and the "lower" near 0.87 (nominal).
  const Scene high = resolved_scene(2e5, 275.0, std::nullopt);
  const Scene low = resolved_scene(2e5, 55.0, std::nullopt);
  EXPECT_NEAR(high.resolved.e_n, 0.497, 1e-3);
  EXPECT_NEAR(low.resolved.e_n, 0.872, 1e-3);
}

}  // namespace
}  // namespace bagnold::config

// SPDX-License-Identifier: MIT
#include "bagnold/diagnostics/flow_state.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace bagnold::diagnostics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Line {
  double slope = kNaN, slope_err = kNaN, mean = kNaN;
};

// Least-squares line through (t_k, x_k); slope_err from the residuals (NaN for < 3 points).
Line fit(const std::vector<double>& t, const std::vector<double>& x) {
  const double n = static_cast<double>(t.size());
  if (t.size() < 2) return {};
  double tm = 0.0, xm = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) tm += t[k] / n, xm += x[k] / n;
  double stt = 0.0, stx = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    stt += (t[k] - tm) * (t[k] - tm);
    stx += (t[k] - tm) * (x[k] - xm);
  }
  Line line;
  line.mean = xm;
  line.slope = stt > 0.0 ? stx / stt : kNaN;
  if (t.size() >= 3 && stt > 0.0) {
    double ss = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double res = x[k] - (xm + line.slope * (t[k] - tm));
      ss += res * res;
    }
    line.slope_err = std::sqrt(ss / (n - 2.0) / stt);
  }
  return line;
}

// drift and its error for one member of the series.
template <class Get>
std::array<double, 2> drift(const Reduced& r, Get get) {
  std::vector<double> t, x, bt, bx;
  for (const SeriesPoint& p : r.series) t.push_back(p.time), x.push_back(get(p));
  std::size_t start = 0;
  for (std::size_t end : r.block_ends) {
    double tsum = 0.0, xsum = 0.0;
    for (std::size_t k = start; k < end; ++k) tsum += t[k], xsum += x[k];
    if (end > start) bt.push_back(tsum / (end - start)), bx.push_back(xsum / (end - start));
    start = end;
  }
  const double duration = t.back() - t.front();
  const Line all = fit(t, x), blocks = fit(bt, bx);
  const double scale = duration / std::abs(all.mean);
  return {all.slope * scale, blocks.slope_err * scale};
}

}  // namespace

FlowStateTest flow_state_test(const Reduced& r) {
  FlowStateTest test;
  const std::size_t nb = r.block_ends.size();
  if (nb < 3 || r.series.size() < 8) return test;
  double e = 0.0;
  const std::size_t first = r.block_ends[nb - 2], last = r.block_ends[nb - 1];
  for (std::size_t k = first; k < last; ++k) e += r.series[k].kinetic_energy;
  test.energy_last_block = last > first ? e / (last - first) : kNaN;
  const auto [ed, ed_err] = drift(r, [](const SeriesPoint& p) { return p.kinetic_energy; });
  const auto [qd, qd_err] = drift(r, [](const SeriesPoint& p) { return p.mass_flux; });
  test.energy_drift = ed, test.energy_drift_err = ed_err;
  test.flux_drift = qd, test.flux_drift_err = qd_err;
  if (test.energy_last_block < kArrestedEnergy)
    test.verdict = "arrested";
  else if (ed > kDriftTolerance && ed > 2.0 * ed_err)
    test.verdict = "accelerating";
  else if (std::abs(ed) <= kDriftTolerance && std::abs(qd) <= kDriftTolerance)
    test.verdict = "steady";
  return test;
}

nlohmann::json flow_state_json(const FlowStateTest& t) {
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"verdict", t.verdict},
          {"kinetic_energy_last_block", number(t.energy_last_block)},
          {"kinetic_energy_drift", {{"mean", number(t.energy_drift)}, {"err", number(t.energy_drift_err)}}},
          {"mass_flux_drift", {{"mean", number(t.flux_drift)}, {"err", number(t.flux_drift_err)}}},
          {"tolerance", kDriftTolerance},
          {"arrested_energy", kArrestedEnergy}};
}

}  // namespace bagnold::diagnostics

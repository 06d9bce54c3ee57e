// SPDX-License-Identifier: MIT
#include "bagnold/diagnostics/flow_state.hpp"

#include <cmath>
#include <limits>

namespace bagnold::diagnostics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMinSamples = 16;
constexpr std::size_t kMaxBatches = 16, kMinBatches = 6, kMinCoarseBatches = 4;
constexpr double kBatchOverTau = 5.0;  // a batch spans at least 5 correlation times
constexpr double kSokalWindow = 5.0;   // sum the autocorrelation out to 5 tau

// Integrated autocorrelation time of r (mean zero), in samples: 1/2 + sum_k rho_k, summed out to
// the first window M >= 5 tau(M) (Sokal); NaN when that window passes a fifth of the series.
double autocorrelation_time(const std::vector<double>& r) {
  const std::size_t n = r.size();
  double c0 = 0.0;
  for (double v : r) c0 += v * v;
  if (!(c0 > 0.0)) return 0.5;
  double tau = 0.5;
  for (std::size_t m = 1; m < n; ++m) {
    double c = 0.0;
    for (std::size_t k = 0; k + m < n; ++k) c += r[k] * r[k + m];
    tau += c / c0;
    if (static_cast<double>(m) >= kSokalWindow * tau) break;
    if (static_cast<double>(5 * m) > static_cast<double>(n)) return kNaN;
  }
  return std::max(tau, 0.5);
}

struct Line {
  double slope = kNaN, slope_err = kNaN, mean = kNaN;
};

// Least-squares line through (t_k, x_k); slope_err from the residuals.
Line fit(const std::vector<double>& t, const std::vector<double>& x) {
  const double n = static_cast<double>(t.size());
  double tm = 0.0, xm = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) tm += t[k] / n, xm += x[k] / n;
  double stt = 0.0, stx = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    stt += (t[k] - tm) * (t[k] - tm);
    stx += (t[k] - tm) * (x[k] - xm);
  }
  Line line;
  line.mean = xm;
  if (!(stt > 0.0) || t.size() < 3) return line;
  line.slope = stx / stt;
  double ss = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double res = x[k] - (xm + line.slope * (t[k] - tm));
    ss += res * res;
  }
  line.slope_err = std::sqrt(ss / (n - 2.0) / stt);
  return line;
}

}  // namespace

Drift drift(const std::vector<double>& t, const std::vector<double>& x) {
  const std::size_t n = t.size();
  if (n < kMinSamples) return {kNaN, kNaN, kNaN};
  const Line all = fit(t, x);
  if (!std::isfinite(all.slope) || all.mean == 0.0) return {kNaN, kNaN, kNaN};
  std::vector<double> residual(n);
  double tm = 0.0;
  for (double v : t) tm += v / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) residual[k] = x[k] - (all.mean + all.slope * (t[k] - tm));
  Drift d;
  d.tau = autocorrelation_time(residual);
  const double scale = (t.back() - t.front()) / std::abs(all.mean);
  d.slope = all.slope * scale;
  // Batch means: equal batches of >= 5 tau are nearly independent, and the line through their
  // means has an honest slope error (M - 2 degrees of freedom).
  const std::size_t batches = std::isfinite(d.tau)
      ? std::min(kMaxBatches, static_cast<std::size_t>(static_cast<double>(n) / (kBatchOverTau * d.tau)))
      : 0;
  if (batches < kMinBatches) {
    // Too short for independent batches: the bound that holds however the residuals are
    // correlated, twice their standard deviation (one slow excursion tilts the line by at most
    // about that much over the window). It still tells a strong trend from noise.
    double ss = 0.0;
    for (double r : residual) ss += r * r;
    d.err = 2.0 * std::sqrt(ss / static_cast<double>(n)) / std::abs(all.mean);
    return d;
  }
  // The larger of the errors from M batches and from M/2: where tau is underestimated (it is
  // noisy for a series of few correlation times) the coarser batches still hold the correlation.
  const auto batch_error = [&](std::size_t m) {
    std::vector<double> bt, bx;
    for (std::size_t b = 0; b < m; ++b) {
      const std::size_t lo = n * b / m, hi = n * (b + 1) / m;
      double ts = 0.0, xs = 0.0;
      for (std::size_t k = lo; k < hi; ++k) ts += t[k], xs += x[k];
      bt.push_back(ts / static_cast<double>(hi - lo));
      bx.push_back(xs / static_cast<double>(hi - lo));
    }
    return fit(bt, bx).slope_err * scale;
  };
  d.err = batch_error(batches);
  if (batches / 2 >= kMinCoarseBatches) d.err = std::max(d.err, batch_error(batches / 2));
  return d;
}

FlowStateTest flow_state_test(const Reduced& r) {
  FlowStateTest test;
  const std::size_t n = r.series.size();
  if (n < kMinSamples) return test;
  std::vector<double> t, e, q;
  for (const SeriesPoint& p : r.series) t.push_back(p.time), e.push_back(p.kinetic_energy), q.push_back(p.mass_flux);
  double last = 0.0;
  for (std::size_t k = n - n / 4; k < n; ++k) last += e[k] / static_cast<double>(n / 4);
  test.energy_last_quarter = last;
  test.energy = drift(t, e);
  test.flux = drift(t, q);
  const bool known = std::isfinite(test.energy.err) && std::isfinite(test.flux.err);
  const auto bounded = [](const Drift& d) { return std::abs(d.slope) + 2.0 * d.err <= kDriftTolerance; };
  const Drift& leading = test.energy.significant() ? test.energy : test.flux;
  if (last < kArrestedEnergy)
    test.verdict = "arrested";
  else if (known && leading.significant())
    test.verdict = leading.slope > 0.0 ? "accelerating" : "decelerating";
  else if (known && bounded(test.energy) && bounded(test.flux))
    test.verdict = "steady";
  return test;
}

nlohmann::json drifts_json(const FlowStateTest& t) {
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  auto entry = [&](const Drift& d) {
    return nlohmann::json{{"slope", number(d.slope)}, {"err", number(d.err)}, {"tau_samples", number(d.tau)}};
  };
  return {{"kinetic_energy", entry(t.energy)},
          {"mass_flux", entry(t.flux)},
          {"kinetic_energy_last_quarter", number(t.energy_last_quarter)},
          {"definition", "slope = relative change over the production (least squares); err = its standard "
                         "error from the means of up to 16 batches of >= 5 autocorrelation times tau; significant "
                         "when |slope| > 3 err; steady when neither is and |slope| + 2 err <= tolerance"},
          {"tolerance", kDriftTolerance},
          {"arrested_energy", kArrestedEnergy}};
}

}  // namespace bagnold::diagnostics

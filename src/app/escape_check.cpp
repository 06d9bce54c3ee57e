// SPDX-License-Identifier: MIT
#include "escape_check.hpp"

#include <cmath>
#include <spdlog/fmt/fmt.h>

#include "bagnold/dem/guards.hpp"

namespace bagnold::app {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kLoosePhi = 0.35;  // setup's pour packing
// A particle within this many rms fluctuation speeds of the mean velocity moves with the flow: of
// 10^4 Maxwellian particles the fastest is at about 2.7 times the rms |v - <v>|.
constexpr double kWithTheFlow = 5.0;

// Mean velocity and rms |v - <v>| of the owned flowing particles but `skip`: this rank's share of
// the flow, enough to tell a particle carried by the flow from one shot out of it.
struct FlowSpeeds {
  Vec3 mean{};
  double rms = 0.0;
};

FlowSpeeds flow_speeds(const Particles& p, std::size_t skip) {
  const auto counted = [&](std::size_t i) { return i != skip && !p.frozen[i] && std::isfinite(norm2(p.velocity[i])); };
  FlowSpeeds f;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (!counted(i)) continue;
    f.mean += p.velocity[i];
    ++n;
  }
  if (n == 0) return f;
  f.mean *= 1.0 / static_cast<double>(n);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    if (counted(i)) f.rms += norm2(p.velocity[i] - f.mean);
  f.rms = std::sqrt(f.rms / static_cast<double>(n));
  return f;
}
}  // namespace

EscapeBounds escape_bounds(const config::Scene& scene, double base_top) {
  EscapeBounds b;
  const double number_density = kLoosePhi * 6.0 / kPi;  // spheres per d^3
  b.loose_height = static_cast<double>(scene.particles.count) / (scene.box.base_x * scene.box.base_z * number_density);
  b.y_max = base_top + 2.0 * b.loose_height + 10.0;
  b.free_fall = std::sqrt(2.0 * b.loose_height);  // |g| = 1 in these units
  return b;
}

void check_escape(const config::Scene& scene, const dem::State& state, const EscapeBounds& bounds, bool start) {
  const Particles& p = state.particles;
  const double g = norm(state.gravity);
  const double v_max = 10.0 * bounds.free_fall + g * std::max(0.0, state.time);
  const double v_max2 = v_max * v_max;
  std::size_t bad = p.n_owned;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    // One test per particle, branch-free in the common case; NaN counts as out.
    const bool out = !(p.position[i].y <= bounds.y_max) || !(norm2(p.velocity[i]) <= v_max2);
    if (out && !p.frozen[i]) {
      bad = i;
      break;
    }
  }
  if (bad == p.n_owned) return;
  const Vec3 r = p.position[bad], v = p.velocity[bad];
  const std::string what =
      !(r.y <= bounds.y_max)
          ? fmt::format("is at height {:.4g} d, above the limit {:.4g} d (2 H + 10 d over the base, H = {:.3g} d "
                        "the bed's height at its loosest)",
                        r.y, bounds.y_max, bounds.loose_height)
          : fmt::format("moves at {:.4g} sqrt(g d), above the limit {:.4g} = 10 sqrt(2 g H) + g t (H = {:.3g} d the "
                        "bed's height at its loosest, t = {:.4g} sqrt(d/g))",
                        norm(v), v_max, bounds.loose_height, state.time);
  if (start)
    throw dem::NumericalFailure(fmt::format(
        "step {}: particle {} of the start state {}: no flow of this scene gets there, so the state is "
        "damaged or from a blown-up run; start from an earlier checkpoint (run.initial) or a pour",
        state.step, p.id[bad], what));
  // Above the bed, a particle the flow carries there means the flow itself has dilated past any
  // steady bed of the scene; one far faster than the flow around it was shot out by the integration.
  // (Too fast is always a blow-up: the speed bound grows with the time an accelerating flow has had.)
  const FlowSpeeds flow = flow_speeds(p, bad);
  const double relative = norm(v - flow.mean);
  if (!(r.y <= bounds.y_max) && relative <= kWithTheFlow * flow.rms)
    throw dem::NumericalFailure(fmt::format(
        "step {}: particle {} has left the bed: it {}, carried by the flow ({:.3g} sqrt(g d) from the mean "
        "velocity of the other flowing particles, whose rms is {:.3g}): the flow has accelerated and dilated past any "
        "bed of this scene, a result, not an integration error (the mean downslope speed is {:.3g} sqrt(g d)); "
        "a steady flow needs a lower chute.angle_deg (now {:g}) or more dissipation",
        state.step, p.id[bad], what, relative, flow.rms, flow.mean.x, scene.chute.angle_deg));
  throw dem::NumericalFailure(fmt::format(
      "step {}: particle {} has left the bed: it {}, {:.3g} sqrt(g d) from the mean velocity of the other flowing "
      "particles (their rms {:.3g}): the integration blew up: reduce run.dt_factor (now {}) or raise contact.k_n "
      "(now {:g})",
      state.step, p.id[bad], what, relative, flow.rms, scene.run.dt_factor, scene.contact.k_n));
}

}  // namespace bagnold::app

// SPDX-License-Identifier: MIT
// Settings that are allowed but likely to waste a run, one line each, naming the key.
#include <cmath>
#include <numbers>

#include "bagnold/config/load.hpp"
#include "text.hpp"

namespace bagnold::config {

namespace {

// The angles at which the paper found steady chute flow (Sec. III): frictionless linear 21-24 deg,
// linear and Hertz with mu = 0.5 21-25 deg.
void chute_flow_warnings(const Scene& scene, std::vector<std::string>& warnings) {
  const auto& contact = scene.contact;
  const double angle = scene.chute.angle_deg;
  if (!contact.mu && contact.law == LawKind::hertz) {
    warnings.push_back("contact.mu: Hertzian contacts without friction gave no steady flow in the paper");
  } else if (!contact.mu && scene.resolved.e_n >= 0.9) {
    warnings.push_back("contact.e_n: frictionless contacts with e_n >= 0.9 accelerated without bound in the paper");
  }
  const double steepest = contact.mu ? 25.0 : 24.0;
  if ((contact.mu || contact.law == LawKind::linear) && (angle < 21.0 || angle > steepest)) {
    warnings.push_back("chute.angle_deg: " + detail::format_number(angle) + " is outside 21-" +
                       detail::format_number(steepest) +
                       ", where the paper found steady flow; expect acceleration above, arrest below");
  }
  // Flowing layer height N (pi/6) / (L_x L_z phi) at a dense-flow volume fraction phi of about 0.55.
  const double height = static_cast<double>(scene.particles.count) * (std::numbers::pi / 6.0) /
                        (scene.box.base_x * scene.box.base_z * 0.55);
  if (scene.diagnostics.bulk[1] > height) {
    warnings.push_back("diagnostics.bulk: the upper end " + detail::format_number(scene.diagnostics.bulk[1]) +
                       " lies above the free surface, about " + detail::format_number(std::round(height)) +
                       " d for particles.count and the box");
  }
}

// Snapshots are the output that grows with the run: a frame holds id, position, velocity, spin and
// the frozen flag of every particle (81 bytes), at step 0 and every snapshot_every steps.
void output_size_warning(const Scene& scene, std::vector<std::string>& warnings) {
  const auto& output = scene.output;
  if (output.snapshot_every <= 0) return;
  const double frames = 1.0 + std::floor(static_cast<double>(scene.run.equilibrate_steps + scene.run.steps) /
                                         static_cast<double>(output.snapshot_every));
  const double particles =
      static_cast<double>(scene.particles.count) + scene.chute.base_layers * scene.box.base_x * scene.box.base_z;
  const double gigabytes = frames * particles * 81.0 / 1e9;
  if (gigabytes > output.size_warning_gb) {
    warnings.push_back("output.snapshot_every: " + detail::format_number(frames) + " snapshots of " +
                       detail::format_number(std::round(particles)) + " particles make about " +
                       detail::format_number(std::round(gigabytes)) + " GB, above output.size_warning_gb = " +
                       detail::format_number(output.size_warning_gb));
  }
}

}  // namespace

std::vector<std::string> scene_warnings(const Scene& scene) {
  std::vector<std::string> warnings;
  if (scene.kind != SceneKind::chute) return warnings;  // every key warned about here is the chute's
  const auto& run = scene.run;
  if (run.dt_factor > 0.1) {
    warnings.push_back("run.dt_factor: " + detail::format_number(run.dt_factor) +
                       " > 0.1 is allowed for stability studies; the integration may fail");
  }
  if (run.steps > 0 && run.sample_every > run.steps) {
    warnings.push_back("run.sample_every: " + std::to_string(run.sample_every) +
                       " exceeds run.steps = " + std::to_string(run.steps) + ", so no sample will be taken");
  }
  if (scene.contact.mu && scene.contact.kt_over_kn == 0.0 && scene.contact.gamma_t == 0.0) {
    warnings.push_back("contact.mu: has no effect without a tangential force (kt_over_kn = 0 and gamma_t = 0)");
  }
  if (scene.parallel.partitioner == Partitioner::metis &&
      (scene.parallel.grid[0] != 0 || scene.parallel.grid[1] != 0)) {
    warnings.push_back("parallel.grid: ignored by the metis partitioner");
  }
  chute_flow_warnings(scene, warnings);
  output_size_warning(scene, warnings);
  return warnings;
}

}  // namespace bagnold::config

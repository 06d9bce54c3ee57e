// SPDX-License-Identifier: MIT
// The scene: every key of a TOML scene file (DESIGN.md "Scene keys"), with its default, and the
// resolved quantities (t_c, dt, gamma_n) that the other modules read. Nothing here knows TOML.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace bagnold::config {

enum class SceneKind { chute, shear_box };
enum class LawKind { linear, hertz };
enum class Partitioner { grid, metis };
// Start of a shear box: a random packing (Lubachevsky–Stillinger compression), or an fcc lattice at
// the scene's φ, as the paper's ordered starts (count = 4 n³, n cubic cells of 4 spheres per side).
enum class ShearBoxStart { random, fcc };

struct ParticlesSpec {
  std::int64_t count = 8000;  // flowing particles; the frozen base is extra
};

struct BoxSpec {
  double base_x = 20.0;  // periodic length in x [d]
  double base_z = 10.0;  // periodic length in z [d]
};

struct ContactSpec {
  LawKind law = LawKind::linear;
  double k_n = 2e5;                     // [mg/d] linear (A4), [mg/d^1.5] Hertz (A8)
  std::optional<double> e_n;            // exactly one of e_n and gamma_n is given
  std::optional<double> gamma_n;
  double kt_over_kn = 2.0 / 7.0;
  double gamma_t = 0.0;
  std::optional<double> mu;             // absent: no Coulomb cap
};

struct ChuteSpec {
  double angle_deg = 24.0;
  std::int64_t base_layers = 2;
  // [g d] The paper starts its chutes "with random initial velocities" (Sec. II): after the pour,
  // each flowing particle gets a Maxwellian velocity of this temperature. 0 = start at rest.
  double initial_temperature = 0.0;
};

struct RunSpec {
  double dt_factor = 0.02;  // dt = dt_factor * t_c (A6)
  std::int64_t equilibrate_steps = 0;
  std::int64_t steps = 100000;
  std::int64_t sample_every = 100;
  std::int64_t thermo_every = 1000;
  std::uint64_t seed = 1;
  std::string initial;     // checkpoint to start from; "" = pour
  std::string wall_limit;  // "HH:MM:SS"; "" = none
};

struct NeighborSpec {
  double skin = 0.2;  // Verlet skin [d]
};

struct OutputSpec {
  std::string dir = "out";
  std::int64_t snapshot_every = 0;
  std::int64_t checkpoint_every = 0;
  double size_warning_gb = 10.0;  // warn before a run whose output would be larger [GB]
};

struct DiagnosticsSpec {
  double bin_width = 1.0;
  std::array<double, 2> bulk = {5.0, 35.0};
  double stop_at_rel_error = 0.0;
};

struct ParallelSpec {
  Partitioner partitioner = Partitioner::grid;
  std::array<std::int64_t, 2> grid = {0, 0};
  double rebalance_threshold = 1.1;
};

struct ShearBoxSpec {
  double phi = 0.5;
  std::int64_t count = 500;
  double e_n = 0.8;
  double e_t = 1.0;
  double shear_rate = 1.0;
  double collisions_per_particle = 20000;
  double equilibrate_collisions_per_particle = 20000;
  double tc_duration = 0.0;  // TC model (Luding & McNamara) contact duration; 0 = off
  ShearBoxStart start = ShearBoxStart::random;  // "random" or "fcc" (count = 4 n³)
};

// Quantities derived from the keys once, at load time: those of the scene's kind; the other
// kind's stay zero.
struct Resolved {
  // chute (Appendix A)
  double gamma_n = 0.0;  // normal damping, A4 (A8 for Hertz)
  double e_n = 0.0;      // binary restitution, A7 (nominal for Hertz)
  double t_c = 0.0;      // binary contact time, A6 (Hertz: k'_n d^1/2, gamma'_n d^1/2)
  double dt = 0.0;       // dt_factor * t_c
  double k_t = 0.0;      // kt_over_kn * k_n
  // shear box (Sec. II)
  double side = 0.0;                         // box side L = (N pi d^3 / (6 phi))^(1/3) [d]
  double image_speed = 0.0;                  // shear_rate * L: how fast the Lees-Edwards images slide [d/time]
  std::int64_t equilibrate_collisions = 0;   // count * equilibrate_collisions_per_particle
  std::int64_t collisions = 0;               // count * collisions_per_particle, averaged over
};

struct Scene {
  std::string source;  // path of the TOML file
  SceneKind kind = SceneKind::chute;
  ParticlesSpec particles;
  BoxSpec box;
  ContactSpec contact;
  ChuteSpec chute;
  RunSpec run;
  NeighborSpec neighbor;
  OutputSpec output;
  DiagnosticsSpec diagnostics;
  ParallelSpec parallel;
  ShearBoxSpec shear_box;
  Resolved resolved;
};

}  // namespace bagnold::config

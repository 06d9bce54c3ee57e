// SPDX-License-Identifier: MIT
// chute_bench: bagnold's side of tests/bench/chute_vs_lammps.sh.
//
//   chute_bench prepare --out DIR [--scene S] [--set k=v ...] [--dt DT] [--develop-steps N]
//       pours the scene (setup::pour_chute), runs N steps tilted so that the flow has started
//       (default 20000 steps = 2 sqrt(d/g) at dt = 1e-4), and writes DIR/state.bin (this
//       program's own format), DIR/lammps.data (LAMMPS read_data, atom_style sphere) and
//       DIR/params.txt (the resolved contact parameters, "key value" lines, for the LAMMPS input).
//   chute_bench time --state DIR [--scene S] [--set k=v ...] [--dt DT] [--steps N] [--no-coulomb]
//       loads DIR/state.bin without contact history (LAMMPS cannot read it either), times N steps
//       and prints "key value" lines: particle_steps_per_s (per wall second), particle_steps_per_cpu_s
//       (per user CPU second), peak_rss_bytes, bytes_per_particle, mean_vx, ke_per_particle, ...
//
// Counting: particles = every particle the force loop handles, flowing + frozen base (as LAMMPS's
// atom-steps/s counts all atoms). Timed: the N calls of Engine::step, the first of which includes
// the initial neighbor build and force evaluation (LAMMPS's "Loop time" leaves its setup out; the
// difference is one step in N). Memory: ru_maxrss at the end (peak resident set of the process),
// and the same minus ru_maxrss at the start of main (the program's own data only).
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "bagnold/config/load.hpp"
#include "bagnold/dem/engine.hpp"
#include "bagnold/dem/pair_loop.hpp"
#include "bagnold/setup/chute.hpp"

namespace {

using namespace bagnold;
constexpr double kPi = 3.14159265358979323846;
constexpr char kMagic[8] = {'B', 'G', 'N', 'S', 'T', 'A', 'T', '1'};

long peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss * 1024L;  // Linux: KiB
}

// User CPU seconds of the process, as LAMMPS's Timer counts them (its "% CPU use" of the loop): on a
// shared machine the rate per CPU second is less disturbed by the other jobs than the rate per wall second.
double user_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec);
}

struct Options {
  std::string scene_path;
  std::vector<std::string> overrides;
  double dt = 0.0;  // > 0: run.dt_factor = dt / t_c
  bool no_coulomb = false;
};

config::Scene load(const Options& o) {
  config::Scene scene = config::load_scene(o.scene_path, o.overrides);
  if (o.no_coulomb) scene.contact.mu.reset();
  if (o.dt > 0.0) {
    scene.run.dt_factor = o.dt / scene.resolved.t_c;
    config::resolve(scene);
    scene.resolved.dt = o.dt;  // exactly, not dt_factor * t_c rounded
  }
  return scene;
}

// ---- the state file: header, then one record per particle in id order --------------------------

struct Header {
  char magic[8];
  std::uint64_t n;
  double lx, lz, y_lo;
  double gravity[3];
};

void write_state(const std::string& path, const dem::State& s, const std::vector<std::size_t>& order) {
  std::ofstream f(path, std::ios::binary);
  Header h{};
  std::copy(std::begin(kMagic), std::end(kMagic), h.magic);
  h.n = order.size();
  h.lx = s.box.lx;
  h.lz = s.box.lz;
  h.y_lo = s.box.y_lo;
  h.gravity[0] = s.gravity.x, h.gravity[1] = s.gravity.y, h.gravity[2] = s.gravity.z;
  f.write(reinterpret_cast<const char*>(&h), sizeof h);
  const Particles& p = s.particles;
  for (std::size_t i : order) {
    Vec3 r = p.position[i];
    s.box.wrap(r);
    const double rec[9] = {r.x, r.y, r.z, p.velocity[i].x, p.velocity[i].y, p.velocity[i].z,
                           p.spin[i].x, p.spin[i].y, p.spin[i].z};
    const std::uint8_t frozen = p.frozen[i];
    f.write(reinterpret_cast<const char*>(&p.id[i]), sizeof(std::uint64_t));
    f.write(reinterpret_cast<const char*>(rec), sizeof rec);
    f.write(reinterpret_cast<const char*>(&frozen), 1);
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

dem::State read_state(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  Header h{};
  f.read(reinterpret_cast<char*>(&h), sizeof h);
  if (!f || !std::equal(std::begin(kMagic), std::end(kMagic), h.magic))
    throw std::runtime_error(path + ": not a chute_bench state file");
  dem::State s;
  s.box.lx = h.lx;
  s.box.lz = h.lz;
  s.box.y_lo = h.y_lo;
  s.gravity = {h.gravity[0], h.gravity[1], h.gravity[2]};
  for (std::uint64_t k = 0; k < h.n; ++k) {
    std::uint64_t id = 0;
    double rec[9];
    std::uint8_t frozen = 0;
    f.read(reinterpret_cast<char*>(&id), sizeof id);
    f.read(reinterpret_cast<char*>(rec), sizeof rec);
    f.read(reinterpret_cast<char*>(&frozen), 1);
    if (!f) throw std::runtime_error(path + ": truncated");
    s.particles.add_owned(id, {rec[0], rec[1], rec[2]}, {rec[3], rec[4], rec[5]},
                          {rec[6], rec[7], rec[8]}, frozen != 0);
  }
  return s;
}

// LAMMPS read_data, atom_style sphere: "id type diameter density x y z", Velocities "id vx vy vz
// wx wy wz". Type 1 flows, type 2 is the frozen base. density 6/pi gives m = 1 for d = 1, and
// LAMMPS's I = 2/5 m r^2 = 0.1 m d^2 is bagnold's kInertia. ids are bagnold's + 1.
void write_lammps_data(const std::string& path, const dem::State& s, const std::vector<std::size_t>& order) {
  const Particles& p = s.particles;
  double y_min = 1e300, y_max = -1e300;
  for (std::size_t i : order) y_min = std::min(y_min, p.position[i].y), y_max = std::max(y_max, p.position[i].y);
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "LAMMPS data file: bagnold chute_bench state, %zu particles\n\n", order.size());
  std::fprintf(f, "%zu atoms\n2 atom types\n\n", order.size());
  // y: shrink-wrapped in the input (boundary p m p); these bounds are its starting extent.
  std::fprintf(f, "0 %.17g xlo xhi\n%.17g %.17g ylo yhi\n0 %.17g zlo zhi\n\n", s.box.lx, y_min - 1.0,
               y_max + 1.0, s.box.lz);
  std::fprintf(f, "Atoms # sphere\n\n");
  const double density = 6.0 / kPi;
  for (std::size_t i : order) {
    Vec3 r = p.position[i];
    s.box.wrap(r);
    std::fprintf(f, "%llu %d %.17g %.17g %.17g %.17g %.17g\n", static_cast<unsigned long long>(p.id[i] + 1),
                 p.frozen[i] ? 2 : 1, kDiameter, density, r.x, r.y, r.z);
  }
  std::fprintf(f, "\nVelocities\n\n");
  for (std::size_t i : order) {
    const Vec3 &v = p.velocity[i], &w = p.spin[i];
    std::fprintf(f, "%llu %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<unsigned long long>(p.id[i] + 1),
                 v.x, v.y, v.z, w.x, w.y, w.z);
  }
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

struct Flow {
  double mean_vx = 0.0, ke = 0.0, ke_rot = 0.0;  // per flowing particle
  std::size_t flowing = 0;
};

Flow flow_of(const Particles& p) {
  Flow out;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.frozen[i]) continue;
    out.mean_vx += p.velocity[i].x;
    out.ke += 0.5 * kMass * norm2(p.velocity[i]);
    out.ke_rot += 0.5 * kInertia * norm2(p.spin[i]);
    ++out.flowing;
  }
  if (out.flowing) out.mean_vx /= out.flowing, out.ke /= out.flowing, out.ke_rot /= out.flowing;
  return out;
}

std::vector<std::size_t> id_order(const Particles& p) {
  std::vector<std::size_t> order(p.n_owned);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  return order;
}

void print_flow(const char* prefix, const Flow& f) {
  std::printf("%smean_vx %.10g\n%ske_per_particle %.10g\n%ske_rot_per_particle %.10g\n", prefix, f.mean_vx,
              prefix, f.ke, prefix, f.ke_rot);
}

int prepare(const Options& o, const std::string& out, std::int64_t develop_steps) {
  const config::Scene scene = load(o);
  std::filesystem::create_directories(out);
  auto t0 = std::chrono::steady_clock::now();
  dem::State state =
      setup::pour_chute(scene, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
  const double pour_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  {
    dem::Engine engine(scene, state);
    for (std::int64_t s = 1; s <= develop_steps; ++s) {
      engine.step();
      if (s % 5000 == 0)
        std::fprintf(stderr, "develop: step %lld, mean vx %.4f\n", static_cast<long long>(s),
                     flow_of(state.particles).mean_vx);
    }
  }
  const double develop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto order = id_order(state.particles);
  write_state(out + "/state.bin", state, order);
  write_lammps_data(out + "/lammps.data", state, order);

  const Flow flow = flow_of(state.particles);
  std::ofstream params(out + "/params.txt");
  params.precision(17);
  params << "particles " << state.particles.n_owned << "\nflowing " << flow.flowing << "\ndt " << scene.resolved.dt
         << "\nk_n " << scene.contact.k_n << "\nk_t " << scene.resolved.k_t << "\ngamma_n " << scene.resolved.gamma_n
         << "\ngamma_t " << scene.contact.gamma_t << "\nmu " << scene.contact.mu.value_or(0.0) << "\nskin "
         << scene.neighbor.skin << "\ngravity_x " << state.gravity.x << "\ngravity_y " << state.gravity.y
         << "\ngravity_z " << state.gravity.z << "\nlx " << state.box.lx << "\nlz " << state.box.lz
         << "\ndevelop_steps " << develop_steps << "\nmean_vx " << flow.mean_vx << "\n";
  std::printf("prepared %s: %zu particles (%zu flowing), pour %.1f s, %lld develop steps %.1f s, mean vx %.4f\n",
              out.c_str(), state.particles.n_owned, flow.flowing, pour_s, static_cast<long long>(develop_steps),
              develop_s, flow.mean_vx);
  return 0;
}

int time_steps(const Options& o, const std::string& dir, std::int64_t steps, long rss_at_start) {
  const config::Scene scene = load(o);
  dem::State state = read_state(dir + "/state.bin");
  if (state.box.lx != scene.box.base_x || state.box.lz != scene.box.base_z)
    throw std::runtime_error(dir + "/state.bin: its box is not the scene's (prepare it with the same --set)");
  const std::size_t n = state.particles.n_owned;
  print_flow("start_", flow_of(state.particles));
  dem::Engine engine(scene, state);
  const double cpu0 = user_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t s = 0; s < steps; ++s) engine.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = user_cpu_seconds() - cpu0;
  const long rss = peak_rss_bytes();
  const auto& t = engine.timers();
  std::printf("code bagnold\nparticles %zu\nsteps %lld\ndt %.17g\nlaw %s\nkernel %s\nseconds %.6f\n", n,
              static_cast<long long>(steps), engine.dt(), scene.contact.mu ? "coulomb" : "no_coulomb",
              dem::kernel().kernel->name, wall);
  std::printf("particle_steps_per_s %.6e\n", static_cast<double>(n) * steps / wall);
  std::printf("cpu_seconds %.6f\nparticle_steps_per_cpu_s %.6e\n", cpu, static_cast<double>(n) * steps / cpu);
  std::printf("rebuilds %llu\npairs %zu\n", static_cast<unsigned long long>(engine.rebuilds()), engine.list().pairs());
  std::printf("time_pair %.4f\ntime_neighbor %.4f\ntime_integrate %.4f\ntime_ghosts %.4f\n", t.pair, t.neighbor,
              t.integrate, t.ghosts);
  std::printf("peak_rss_bytes %ld\nbytes_per_particle %.1f\nnet_bytes_per_particle %.1f\n", rss,
              static_cast<double>(rss) / n, static_cast<double>(rss - rss_at_start) / n);
  print_flow("", flow_of(state.particles));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const long rss_at_start = peak_rss_bytes();
  CLI::App app{"chute_bench: bagnold's side of tests/bench/chute_vs_lammps.sh"};
  app.require_subcommand(1);
  Options o;
  o.scene_path = std::string(BAGNOLD_BENCH_DIR) + "/chute.toml";
  std::string out, state_dir;
  std::int64_t develop_steps = 20000, steps = 2000;
  for (CLI::App* sub : {app.add_subcommand("prepare", "pour, develop the flow, write the states"),
                        app.add_subcommand("time", "time steps from a prepared state")}) {
    sub->add_option("--scene", o.scene_path, "scene file");
    sub->add_option("--set", o.overrides, "key.path=value override")->take_all();
    sub->add_option("--dt", o.dt, "time step; sets run.dt_factor = dt / t_c");
    sub->add_flag("--no-coulomb", o.no_coulomb, "drop contact.mu: tangential spring without the cap");
  }
  app.get_subcommand("prepare")->add_option("--out", out, "output directory")->required();
  app.get_subcommand("prepare")->add_option("--develop-steps", develop_steps, "tilted steps before the state is saved");
  app.get_subcommand("time")->add_option("--state", state_dir, "directory written by prepare")->required();
  app.get_subcommand("time")->add_option("--steps", steps, "steps to time");
  CLI11_PARSE(app, argc, argv);
  try {
    if (app.got_subcommand("prepare")) return prepare(o, out, develop_steps);
    return time_steps(o, state_dir, steps, rss_at_start);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chute_bench: %s\n", e.what());
    return 1;
  }
}

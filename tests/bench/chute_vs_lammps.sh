#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# bagnold against LAMMPS on the same chute, one core each.
#
#   tests/bench/chute_vs_lammps.sh [--steps N] [--runs K] [--no-coulomb] [--newton on|off|auto]
#                                  [--develop-steps N] [--cache DIR] [--bench PATH] [--lammps PATH]
#                                  [--reprepare] [--smoke]
#
# Scene (tests/bench/chute.toml, both codes): 8000 flowing + 400 frozen base particles, base
# 20 d x 10 d periodic in x and z, linear spring-dashpot k_n = 2e5, gamma_n = 50 (e_n = 0.883),
# k_t = 2/7 k_n, gamma_t = 0, mu = 0.5 (--no-coulomb: no cap), theta = 24 deg, g = (sin, -cos, 0),
# dt = 1e-4 (= 0.0201 t_c, A6), Verlet skin 0.2 d, rebuild when a particle moved more than skin/2.
#
# Parameter mapping (tests/bench/chute.lmp, pair_style gran/hooke/history, units lj, d = m = 1):
#   bagnold A4  F_n = k_n delta - gamma_n m_eff v_n, m_eff = 1/2  <->  LAMMPS Kn = k_n,
#               gamma_n = gamma_n (LAMMPS also multiplies gamma_n by meff = mi mj/(mi+mj) = 1/2);
#   bagnold A5  F_t = -k_t u_t, |F_t| <= mu F_n  <->  Kt = k_t, gamma_t = 0, dampflag 0, xmu = mu
#               (--no-coulomb: xmu = 1e4, the largest LAMMPS accepts; the cap then never acts);
#   mass 1: density 6/pi for diameter 1; I = 2/5 m r^2 = 0.1 in both; base = type 2, excluded
#   from integration (fix nve/sphere and fix gravity on the flowing group only) and from the
#   neighbor list (neigh_modify exclude group frozen frozen), no fix freeze (which would change
#   meff of base contacts to m); neighbor 0.2 bin, neigh_modify delay 0 every 1 check yes.
# What differs, by design of each code: LAMMPS evaluates the dashpots on the half-step velocity,
# bagnold on the predicted full-step one; LAMMPS projects u_t into the contact plane (shortening
# it), bagnold rotates it at fixed length; lever arms are the radius (LAMMPS) or half the branch
# (bagnold). The flows agree closely, not bitwise: the script prints both.
#
# Steps: prepare once (cached in --cache, default build/bench/chute_state): setup::pour_chute,
# then --develop-steps (default 20000 = 2 sqrt(d/g)) tilted steps at dt = 1e-4 so that the flow
# has started (mean v_x ~ 0.3 sqrt(gd), accelerating: not steady); the state (ids, positions,
# velocities, spins, frozen; no contact history, which LAMMPS cannot read) is written for both
# codes. Then --runs (default 5) alternating timed runs of --steps (default 20000) steps each,
# pinned to core 0.
#
# Reported: particle-steps/s per core counting every particle the force loop handles (flowing +
# base; LAMMPS's atom-steps likewise), LAMMPS from its "Loop time" (setup excluded), bagnold from
# its step loop (the first step includes its neighbor build); the median and min-max of the runs,
# and the ratio of each bagnold run to the LAMMPS run after it.
# Memory per particle: peak RSS (GNU time %M, else bagnold's getrusage) / particles, and "net":
# bagnold peak RSS minus its RSS at the start of main, LAMMPS peak RSS minus that of an lmp that
# reads no data (MPI and libraries only); LAMMPS's own "Per MPI rank memory allocation" too.
# The last line is exactly: ratio_vs_lammps <median(bagnold) / median(LAMMPS)> (nan without LAMMPS).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
steps=20000 runs=5 coulomb=1 newton=auto develop=20000 smoke=0 reprepare=0
cache="$root/build/bench/chute_state" bench="" lammps=$(command -v lmp || true)
scene_args=(--dt 1e-4)

while [[ $# -gt 0 ]]; do
  case "$1" in
    --steps) steps=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --no-coulomb) coulomb=0; shift ;;
    --newton) newton=$2; shift 2 ;;
    --develop-steps) develop=$2; shift 2 ;;
    --cache) cache=$2; shift 2 ;;
    --bench) bench=$2; shift 2 ;;
    --lammps) lammps=$2; shift 2 ;;
    --reprepare) reprepare=1; shift ;;
    --smoke) smoke=1; shift ;;
    -h|--help) sed -n '3,8p' "$0"; exit 0 ;;
    *) echo "chute_vs_lammps.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [[ $smoke == 1 ]]; then
  # CTest: the same physics on 200 flowing particles, 5 d x 5 d, 100 steps, one run each.
  scene_args+=(--set particles.count=200 --set box.base_x=5 --set box.base_z=5)
  steps=100 runs=1 develop=200
  [[ $newton == auto ]] && newton=off
fi

# ---- tools ---------------------------------------------------------------------------------------
if [[ -z $bench ]]; then
  bench="$root/build/bench/tests/bench/chute_bench"
  if [[ ! -f $root/build/bench/CMakeCache.txt ]]; then
    cmake -S "$root" -B "$root/build/bench" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_FLAGS_RELEASE="-O3 -march=native -DNDEBUG" >/dev/null
  fi
  if ! cmake --build "$root/build/bench" --target chute_bench -j2 >"$root/build/bench/chute_bench_build.log" 2>&1; then
    [[ -x $bench ]] || { cat "$root/build/bench/chute_bench_build.log" >&2; exit 1; }
    echo "note: building chute_bench failed (see build/bench/chute_bench_build.log); using the existing binary"
  fi
fi
[[ -x $bench ]] || { echo "chute_vs_lammps.sh: no chute_bench at $bench" >&2; exit 1; }
if [[ -z $lammps || ! -x $lammps ]]; then
  if [[ $smoke == 1 ]]; then
    echo "LAMMPS not found: bagnold only"; lammps=""
  else
    echo "chute_vs_lammps.sh: LAMMPS (lmp) not found; install Debian's lammps or pass --lammps" >&2; exit 1
  fi
fi
pin=()
if command -v taskset >/dev/null && taskset -c 0 true 2>/dev/null; then pin=(taskset -c 0); fi
gnu_time=()
if [[ -x /usr/bin/time ]] && /usr/bin/time -f %M true >/dev/null 2>&1; then
  gnu_time=(/usr/bin/time -f "maxrss_kb %M")
else
  echo "note: GNU time not found (apt-get install time): LAMMPS peak RSS not measured"
fi
export OMP_NUM_THREADS=1

# ---- prepare once ----------------------------------------------------------------------------------
stamp="${scene_args[*]} develop=$develop bench_scene=$(cksum <"$here/chute.toml")"
if [[ $reprepare == 1 || ! -f $cache/state.bin || ! -f $cache/stamp || "$(cat "$cache/stamp")" != "$stamp" ]]; then
  mkdir -p "$cache"
  echo "preparing $cache (pour + $develop develop steps; done once)"
  "${pin[@]}" "$bench" prepare --out "$cache" "${scene_args[@]}" --develop-steps "$develop" \
    2>"$cache/prepare.log"
  echo "$stamp" >"$cache/stamp"
fi
param() { awk -v k="$1" '$1 == k { print $2 }' "$cache/params.txt"; }
n_particles=$(param particles)
xmu=$(param mu)
nc_flag=()
if [[ $coulomb == 0 ]]; then xmu=1e4; nc_flag=(--no-coulomb); fi

# ---- one run of each code ----------------------------------------------------------------------
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
get() { awk -v k="$1" '$1 == k { print $2; exit }' "$2"; }

run_bagnold() {  # -> $work/bagnold.out
  "${pin[@]}" "${gnu_time[@]}" "$bench" time --state "$cache" "${scene_args[@]}" "${nc_flag[@]}" --steps "$1" \
    >"$work/bagnold.out" 2>&1
}
run_lammps() {  # $1 steps, $2 newton -> $work/lammps.out with "key value" lines appended
  (cd "$cache" && "${pin[@]}" "${gnu_time[@]}" "$lammps" -nocite -log none -in "$here/chute.lmp" \
    -var data lammps.data -var steps "$1" -var newton "$2" -var kn "$(param k_n)" -var kt "$(param k_t)" \
    -var gamman "$(param gamma_n)" -var xmu "$xmu" -var dt "$(param dt)" -var skin "$(param skin)" \
    -var gx "$(param gravity_x)" -var gy "$(param gravity_y)" -var gz "$(param gravity_z)") >"$work/lammps.out" 2>&1 \
    || { cat "$work/lammps.out" >&2; echo "chute_vs_lammps.sh: LAMMPS failed" >&2; exit 1; }
  awk '/^Loop time of/ && $9 > 0 { printf "particle_steps_per_s %.6e\n", $12 * $9 / $4 }
       /^Per MPI rank memory allocation/ { print "lammps_mbytes", $(NF-1) }
       /^Neighbor list builds/ { print "rebuilds", $NF }
       /^bench mean_vx/ { print "mean_vx", $3; print "ke_per_particle", $5; print "ke_rot_per_particle", $7 }' \
    "$work/lammps.out" >>"$work/lammps.out"
}
median() { sort -g | awk '{ a[NR] = $1 } END { if (NR % 2) print a[(NR + 1) / 2]; else print (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
minmax() { sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%.4g-%.4g", lo, hi }'; }
mps() { awk '{ printf "%.3f", $1 / 1e6 }'; }
mps_lines() { awk '{ printf "%.3f\n", $1 / 1e6 }'; }

echo "chute: $n_particles particles (flowing + base), $steps steps per run, $runs runs per code," \
  "$([[ $coulomb == 1 ]] && echo "Coulomb cap mu = $xmu" || echo "no Coulomb cap")," \
  "pinned: ${pin[*]:-no}, OMP_NUM_THREADS=1"

# LAMMPS's newton setting: the faster of on and off, from two short alternating trials each.
if [[ -n $lammps && $newton == auto ]]; then
  trial=$(( steps < 2000 ? steps : 2000 ))
  declare -A trial_rates=([on]="" [off]="")
  for _ in 1 2; do
    for nw in off on; do
      run_lammps "$trial" "$nw"
      trial_rates[$nw]+="$(get particle_steps_per_s "$work/lammps.out") "
    done
  done
  on=$(tr ' ' '\n' <<<"${trial_rates[on]}" | grep . | median)
  off=$(tr ' ' '\n' <<<"${trial_rates[off]}" | grep . | median)
  newton=$(awk -v a="$on" -v b="$off" 'BEGIN { print (a > b) ? "on" : "off" }')
  echo "LAMMPS newton trial ($trial steps, 2 runs each): on $(mps <<<"$on") M, off $(mps <<<"$off") M particle-steps/s -> newton $newton"
fi

b_rates=() l_rates=()
for ((r = 1; r <= runs; r++)); do
  run_bagnold "$steps"
  b_rates+=("$(get particle_steps_per_s "$work/bagnold.out")")
  [[ $r == 1 ]] && cp "$work/bagnold.out" "$work/bagnold.first"
  line="run $r: bagnold $(mps <<<"${b_rates[-1]}") M particle-steps/s"
  if [[ -n $lammps ]]; then
    run_lammps "$steps" "$newton"
    l_rates+=("$(get particle_steps_per_s "$work/lammps.out")")
    [[ $r == 1 ]] && cp "$work/lammps.out" "$work/lammps.first"
    line+=", LAMMPS $(mps <<<"${l_rates[-1]}") M particle-steps/s (newton $newton)"
  fi
  echo "$line"
done

# ---- summary ---------------------------------------------------------------------------------------
b_med=$(printf '%s\n' "${b_rates[@]}" | median)
echo "bagnold: median $(mps <<<"$b_med") M particle-steps/s per core, spread" \
  "$(printf '%s\n' "${b_rates[@]}" | mps_lines | minmax) M;" \
  "rebuilds $(get rebuilds "$work/bagnold.first") in $steps steps"
bf=$work/bagnold.first
b_rss=$(get maxrss_kb "$bf")
b_bpp=$(get bytes_per_particle "$bf")
[[ -n $b_rss ]] && b_bpp=$(awk -v k="$b_rss" -v n="$n_particles" 'BEGIN { printf "%.0f", k * 1024 / n }')
echo "bagnold memory: peak RSS $b_bpp bytes/particle, net $(get net_bytes_per_particle "$bf") bytes/particle" \
  "(peak - RSS at start of main); pair $(get time_pair "$bf") s, neighbor $(get time_neighbor "$bf") s," \
  "integrate $(get time_integrate "$bf") s, ghosts $(get time_ghosts "$bf") s"
if [[ -z $lammps ]]; then
  echo "ratio_vs_lammps nan"
  exit 0
fi
l_med=$(printf '%s\n' "${l_rates[@]}" | median)
echo "LAMMPS: median $(mps <<<"$l_med") M particle-steps/s per core, spread" \
  "$(printf '%s\n' "${l_rates[@]}" | mps_lines | minmax) M;" \
  "rebuilds $(get rebuilds "$work/lammps.first") in $steps steps"
lf=$work/lammps.first
l_rss=$(get maxrss_kb "$lf")
l_own=$(awk -v m="$(get lammps_mbytes "$lf")" -v n="$n_particles" 'BEGIN { printf "%.0f", m * 1048576 / n }')
if [[ -n $l_rss ]]; then
  base_kb=$("${gnu_time[@]}" "$lammps" -nocite -log none -screen none -in /dev/null 2>&1 | awk '$1 == "maxrss_kb" { print $2 }')
  echo "LAMMPS memory: peak RSS $(awk -v k="$l_rss" -v n="$n_particles" 'BEGIN { printf "%.0f", k * 1024 / n }')" \
    "bytes/particle, net $(awk -v k="$l_rss" -v b="$base_kb" -v n="$n_particles" 'BEGIN { printf "%.0f", (k - b) * 1024 / n }')" \
    "bytes/particle (peak - RSS of an lmp without data), own accounting $l_own bytes/particle"
else
  echo "LAMMPS memory: own accounting (Per MPI rank memory allocation) $l_own bytes/particle"
fi
# Same state, same steps: the flows should agree closely (not bitwise).
for k in mean_vx ke_per_particle ke_rot_per_particle; do
  awk -v k="$k" -v s="$(get "start_$k" "$bf")" -v b="$(get "$k" "$bf")" -v l="$(get "$k" "$lf")" \
    'BEGIN { printf "physics after the same steps: %s start %.6g, bagnold %.6g, LAMMPS %.6g, relative difference %.2e\n",
             k, s, b, l, (b - l) / (l != 0 ? l : 1) }'
done
# Each run of bagnold against the LAMMPS run that followed it: the spread of the ratio itself.
pairs=$(for ((r = 0; r < ${#b_rates[@]}; r++)); do awk -v b="${b_rates[r]}" -v l="${l_rates[r]}" 'BEGIN { printf "%.3f\n", b / l }'; done)
echo "ratio run by run: $(tr '\n' ' ' <<<"$pairs")(min-max $(minmax <<<"$pairs"), median $(median <<<"$pairs"))"
awk -v b="$b_med" -v l="$l_med" 'BEGIN { printf "ratio_vs_lammps %.4f\n", b / l }'

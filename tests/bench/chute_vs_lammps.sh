#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# bagnold against LAMMPS on the same chute, one core each.
#
#   tests/bench/chute_vs_lammps.sh [--steps N] [--runs K] [--no-coulomb] [--newton on|off|auto]
#                                  [--develop-steps N] [--cache DIR] [--bench PATH] [--bench-v3 PATH]
#                                  [--lammps PATH ...] [--reprepare] [--smoke]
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
# codes. Then --runs (default 5) rounds of timed runs of --steps (default 20000) steps, every code
# once per round in the same order, pinned to core 0.
#
# Codes: bagnold built -O3 -march=native (build/bench); LAMMPS built from Debian's source package with
# the same flags (cluster/build_lammps.sh, under ~/.cache/bagnold/lammps) and Debian's binary package
# (lmp in PATH: -O2, generic x86-64); where build_lammps.sh also made its -march=x86-64-v3 build,
# that LAMMPS and bagnold built as the portable preset builds it (build/bench-v3: x86-64-v3 with the
# x86-64-v4 kernel of the pair loop), run on each of its kernels this CPU runs (BAGNOLD_KERNEL).
# --lammps PATH (repeatable) replaces the list of LAMMPS builds.
#
# Reported: particle-steps per user CPU second and per wall second, counting every particle the
# force loop handles (flowing + base; LAMMPS's atom-steps likewise), LAMMPS over its "Loop time"
# (setup excluded; CPU time = Loop time x its "% CPU use", the user time its Timer reads), bagnold
# over its step loop (getrusage user time; the first step includes its neighbor build); the median
# and min-max of the runs per code. Ratios are per CPU second, which the other jobs of a shared
# machine disturb less than wall time: each bagnold run over each LAMMPS run of the same round, and
# of the medians.
# Memory per particle: peak RSS (GNU time %M, else bagnold's getrusage) / particles, and "net":
# bagnold peak RSS minus its RSS at the start of main, LAMMPS peak RSS minus that of an lmp that
# reads no data (MPI and libraries only); LAMMPS's own "Per MPI rank memory allocation" too.
# The last line is exactly: ratio_vs_lammps <median(bagnold) / median(LAMMPS)>, bagnold's native
# build against the first LAMMPS listed (the same-flags build where there is one; nan without LAMMPS).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
steps=20000 runs=5 coulomb=1 newton=auto develop=20000 smoke=0 reprepare=0
cache="$root/build/bench/chute_state" bench="" bench_v3="" lammps_given=()
lammps_root=${BAGNOLD_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/bagnold}/lammps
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
    --bench-v3) bench_v3=$2; shift 2 ;;
    --lammps) lammps_given+=("$2"); shift 2 ;;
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
build_bench() {  # $1 build dir, $2 -march target, $3... more cmake options -> path of chute_bench there
  local dir=$root/build/$1 march=$2
  shift 2
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O3 -march=$march -DNDEBUG" \
    "$@" >/dev/null
  if ! cmake --build "$dir" --target chute_bench -j2 >"$dir/chute_bench_build.log" 2>&1; then
    [[ -x $dir/tests/bench/chute_bench ]] || { cat "$dir/chute_bench_build.log" >&2; exit 1; }
    echo "note: building chute_bench failed (see $dir/chute_bench_build.log); using the existing binary" >&2
  fi
  echo "$dir/tests/bench/chute_bench"
}
[[ -n $bench ]] || bench=$(build_bench bench native)
[[ -x $bench ]] || { echo "chute_vs_lammps.sh: no chute_bench at $bench" >&2; exit 1; }

# The codes, run in this order in every round: "label|kind|path|BAGNOLD_KERNEL". LAMMPS: --lammps
# PATH (each one given), else every build found: Debian's package (lmp in PATH) and
# cluster/build_lammps.sh's.
codes=("bagnold -O3 -march=native|bagnold|$bench|")
if ((${#lammps_given[@]})); then
  for l in "${lammps_given[@]}"; do codes+=("LAMMPS $l|lammps|$l"); done
else
  src_build() { ls -d "$lammps_root"/*/"$1"/lmp 2>/dev/null | tail -1 || true; }
  l=$(src_build native)
  [[ -x $l ]] && codes+=("LAMMPS -O3 -march=native (Debian source)|lammps|$l")
  l=$(command -v lmp || true)
  [[ -n $l ]] && codes+=("LAMMPS Debian binary|lammps|$l")
  l=$(src_build x86-64-v3)
  if [[ -x $l && ( -n $bench_v3 || $smoke == 0 ) ]]; then
    [[ -n $bench_v3 ]] || bench_v3=$(build_bench bench-v3 x86-64-v3 -DBAGNOLD_KERNEL_V4=ON)
    codes+=("LAMMPS -O3 -march=x86-64-v3 (Debian source)|lammps|$l")
  fi
fi
[[ -z $bench_v3 ]] || codes+=("bagnold portable (x86-64-v3), x86-64-v3 kernel|bagnold|$bench_v3|x86-64-v3")
n_lammps=$(printf '%s\n' "${codes[@]}" | grep -c '|lammps|' || true)
if ((n_lammps == 0)); then
  if [[ $smoke == 1 ]]; then
    echo "LAMMPS not found: bagnold only"
  else
    echo "chute_vs_lammps.sh: LAMMPS not found; run cluster/install_deps.sh --bench or pass --lammps" >&2; exit 1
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
# The portable build's AVX-512 kernel, where it has one and this CPU runs it (src/dem/pair_loop.hpp).
if [[ -n $bench_v3 ]] && BAGNOLD_KERNEL=x86-64-v4 "$bench_v3" time --state "$cache" "${scene_args[@]}" --steps 1 \
  >/dev/null 2>&1; then
  codes+=("bagnold portable (x86-64-v3), x86-64-v4 kernel|bagnold|$bench_v3|x86-64-v4")
fi
n_particles=$(param particles)
xmu=$(param mu)
nc_flag=()
if [[ $coulomb == 0 ]]; then xmu=1e4; nc_flag=(--no-coulomb); fi

# ---- one run of a code -----------------------------------------------------------------------------
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
get() { awk -v k="$1" '$1 == k { print $2; exit }' "$2"; }

run_bagnold() {  # $1 binary, $2 steps, $3 BAGNOLD_KERNEL (empty: the binary's choice) -> $work/run.out
  env ${3:+BAGNOLD_KERNEL=$3} "${pin[@]}" "${gnu_time[@]}" "$1" time --state "$cache" "${scene_args[@]}" \
    "${nc_flag[@]}" --steps "$2" >"$work/run.out" 2>&1
}
run_lammps() {  # $1 binary, $2 steps, $3 newton -> $work/run.out with "key value" lines appended
  (cd "$cache" && "${pin[@]}" "${gnu_time[@]}" "$1" -nocite -log none -in "$here/chute.lmp" \
    -var data lammps.data -var steps "$2" -var newton "$3" -var kn "$(param k_n)" -var kt "$(param k_t)" \
    -var gamman "$(param gamma_n)" -var xmu "$xmu" -var dt "$(param dt)" -var skin "$(param skin)" \
    -var gx "$(param gravity_x)" -var gy "$(param gravity_y)" -var gz "$(param gravity_z)") >"$work/run.out" 2>&1 \
    || { cat "$work/run.out" >&2; echo "chute_vs_lammps.sh: LAMMPS ($1) failed" >&2; exit 1; }
  # Loop time is wall; "% CPU use" is the loop's user CPU time over it (LAMMPS's Timer).
  awk '/^Loop time of/ && $9 > 0 { wall = $4; rate = $12 * $9 / $4; printf "particle_steps_per_s %.6e\n", rate }
       /% CPU use with/ { pct = $1; sub("%", "", pct) }
       /^Per MPI rank memory allocation/ { print "lammps_mbytes", $(NF-1) }
       /^Neighbor list builds/ { print "rebuilds", $NF }
       /^bench mean_vx/ { print "mean_vx", $3; print "ke_per_particle", $5; print "ke_rot_per_particle", $7 }
       END { if (pct > 0) printf "particle_steps_per_cpu_s %.6e\n", rate * 100 / pct }' \
    "$work/run.out" >>"$work/run.out"
}
run_code() {  # $1 "label|kind|path|kernel", $2 steps, $3 newton
  local kind path kernel
  IFS='|' read -r _ kind path kernel <<<"$1"
  if [[ $kind == bagnold ]]; then run_bagnold "$path" "$2" "$kernel"; else run_lammps "$path" "$2" "$3"; fi
}
median() { sort -g | awk '{ a[NR] = $1 } END { if (NR % 2) print a[(NR + 1) / 2]; else print (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
minmax() { sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%.4g-%.4g", lo, hi }'; }
mps() { awk '{ printf "%.3f", $1 / 1e6 }'; }
mps_lines() { awk '{ printf "%.3f\n", $1 / 1e6 }'; }
label() { cut -d'|' -f1 <<<"$1"; }

echo "chute: $n_particles particles (flowing + base), $steps steps per run, $runs runs per code," \
  "$([[ $coulomb == 1 ]] && echo "Coulomb cap mu = $xmu" || echo "no Coulomb cap")," \
  "pinned: ${pin[*]:-no}, OMP_NUM_THREADS=1; load average $(cut -d' ' -f1-3 /proc/loadavg)"
for c in "${codes[@]}"; do echo "code: $(label "$c"): $(cut -d'|' -f3 <<<"$c")"; done

# LAMMPS's newton setting: the faster of on and off for the first LAMMPS, from two short alternating
# trials each (per CPU second), used for every LAMMPS build.
first_lammps=$(printf '%s\n' "${codes[@]}" | grep -m1 '|lammps|' || true)
if [[ -n $first_lammps && $newton == auto ]]; then
  trial=$(( steps < 2000 ? steps : 2000 ))
  declare -A trial_rates=([on]="" [off]="")
  for _ in 1 2; do
    for nw in off on; do
      run_code "$first_lammps" "$trial" "$nw"
      trial_rates[$nw]+="$(get particle_steps_per_cpu_s "$work/run.out") "
    done
  done
  on=$(tr ' ' '\n' <<<"${trial_rates[on]}" | grep . | median)
  off=$(tr ' ' '\n' <<<"${trial_rates[off]}" | grep . | median)
  newton=$(awk -v a="$on" -v b="$off" 'BEGIN { print (a > b) ? "on" : "off" }')
  echo "LAMMPS newton trial ($(label "$first_lammps"), $trial steps, 2 runs each): on $(mps <<<"$on") M," \
    "off $(mps <<<"$off") M particle-steps per CPU s -> newton $newton"
fi

# Rounds: every code once per round, in the same order; $work/<code index>.{cpu,wall} hold the rates.
for ((r = 1; r <= runs; r++)); do
  line="run $r:"
  for i in "${!codes[@]}"; do
    run_code "${codes[i]}" "$steps" "$newton"
    get particle_steps_per_cpu_s "$work/run.out" >>"$work/$i.cpu"
    get particle_steps_per_s "$work/run.out" >>"$work/$i.wall"
    [[ $r == 1 ]] && cp "$work/run.out" "$work/$i.first"
    line+=" $(label "${codes[i]}") $(tail -1 "$work/$i.cpu" | mps) M/CPU s ($(tail -1 "$work/$i.wall" | mps) M/wall s);"
  done
  echo "$line"
done

# ---- summary ---------------------------------------------------------------------------------------
echo "particle-steps per user CPU second (per wall second), median and min-max of $runs runs; load average" \
  "now $(cut -d' ' -f1-3 /proc/loadavg):"
for i in "${!codes[@]}"; do
  IFS='|' read -r name kind path <<<"${codes[i]}"
  f=$work/$i.first
  echo "  $name: $(median <"$work/$i.cpu" | mps) M ($(mps_lines <"$work/$i.cpu" | minmax)) per CPU s," \
    "$(median <"$work/$i.wall" | mps) M ($(mps_lines <"$work/$i.wall" | minmax)) per wall s;" \
    "rebuilds $(get rebuilds "$f") in $steps steps"
  rss=$(get maxrss_kb "$f")
  if [[ $kind == bagnold ]]; then
    bpp=$(get bytes_per_particle "$f")
    [[ -n $rss ]] && bpp=$(awk -v k="$rss" -v n="$n_particles" 'BEGIN { printf "%.0f", k * 1024 / n }')
    echo "    memory: peak RSS $bpp bytes/particle, net $(get net_bytes_per_particle "$f") bytes/particle" \
      "(peak - RSS at start of main); pair $(get time_pair "$f") s, neighbor $(get time_neighbor "$f") s," \
      "integrate $(get time_integrate "$f") s, ghosts $(get time_ghosts "$f") s"
  else
    own=$(awk -v m="$(get lammps_mbytes "$f")" -v n="$n_particles" 'BEGIN { printf "%.0f", m * 1048576 / n }')
    if [[ -n $rss ]]; then
      base_kb=$("${gnu_time[@]}" "$path" -nocite -log none -screen none -in /dev/null 2>&1 | awk '$1 == "maxrss_kb" { print $2 }')
      echo "    memory: peak RSS $(awk -v k="$rss" -v n="$n_particles" 'BEGIN { printf "%.0f", k * 1024 / n }')" \
        "bytes/particle, net $(awk -v k="$rss" -v b="$base_kb" -v n="$n_particles" 'BEGIN { printf "%.0f", (k - b) * 1024 / n }')" \
        "bytes/particle (peak - RSS of an lmp without data), own accounting $own bytes/particle"
    else
      echo "    memory: own accounting (Per MPI rank memory allocation) $own bytes/particle"
    fi
  fi
done
if ((n_lammps == 0)); then
  echo "ratio_vs_lammps nan"
  exit 0
fi
# Same state, same steps: the flows should agree closely (not bitwise).
for k in mean_vx ke_per_particle ke_rot_per_particle; do
  line="physics after the same steps: $k start $(get "start_$k" "$work/0.first"), bagnold $(get "$k" "$work/0.first")"
  for i in "${!codes[@]}"; do
    [[ ${codes[i]} == *'|lammps|'* ]] || continue
    line+=", $(label "${codes[i]}") $(awk -v b="$(get "$k" "$work/0.first")" -v l="$(get "$k" "$work/$i.first")" \
      'BEGIN { printf "%.6g (relative difference %.2e)", l, (b - l) / (l != 0 ? l : 1) }')"
  done
  echo "$line"
done
# Each bagnold run over each LAMMPS run of the same round: the spread of the ratio itself, per CPU
# second; the medians' ratio last.
ratio_of() {  # $1 bagnold index, $2 LAMMPS index
  local pairs
  pairs=$(paste "$work/$1.cpu" "$work/$2.cpu" | awk '{ printf "%.3f\n", $1 / $2 }')
  echo "ratio $(label "${codes[$1]}") / $(label "${codes[$2]}"), run by run: $(tr '\n' ' ' <<<"$pairs")(min-max" \
    "$(minmax <<<"$pairs"), median $(median <<<"$pairs")); of the medians $(awk -v b="$(median <"$work/$1.cpu")" \
    -v l="$(median <"$work/$2.cpu")" 'BEGIN { printf "%.3f", b / l }')"
}
for b in "${!codes[@]}"; do
  [[ ${codes[b]} == *'|bagnold|'* ]] || continue
  for i in "${!codes[@]}"; do [[ ${codes[i]} == *'|lammps|'* ]] && ratio_of "$b" "$i"; done
done
# The last line: bagnold's release build against the first LAMMPS found (the same-flags build where
# cluster/build_lammps.sh made one), medians per CPU second.
l=$(( $(printf '%s\n' "${codes[@]}" | grep -n -m1 '|lammps|' | cut -d: -f1) - 1 ))
awk -v b="$(median <"$work/0.cpu")" -v l="$(median <"$work/$l.cpu")" 'BEGIN { printf "ratio_vs_lammps %.4f\n", b / l }'

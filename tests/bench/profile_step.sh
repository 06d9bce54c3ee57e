#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Where a chute step's time goes: the default chute (2000 flowing + 100 base spheres, from the
# shipped developed flow, linear with mu = 0.5) at k_n = 2e5 and 2e8, dt = 0.02 t_c, sampled
# every 100 steps, one rank. Wall time per phase from bagnold's own timers (summary.json
# timers_s); with --callgrind also the instructions per particle-step of each phase (valgrind
# counts instructions, repeatable whatever else the machine does; valgrind 3.19 cannot run
# AVX-512 code, so give it a binary built with -march=x86-64-v3 in CALLGRIND_BINARY).
#   tests/bench/profile_step.sh [--callgrind] [BAGNOLD_BINARY]
set -euo pipefail
cd "$(dirname "$0")/../.."
callgrind=0
[[ "${1:-}" == "--callgrind" ]] && { callgrind=1; shift; }
bagnold=${1:-build/release/bagnold}
callgrind_binary=${CALLGRIND_BINARY:-$bagnold}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for k in 2e5 2e8; do
  # The stiff run first relaxes the soft run's overlaps: time it after 4000 steps.
  "$bagnold" run input/default.toml --set contact.k_n=$k --set run.steps=4000 --out "$work/relax$k" >/dev/null
  "$bagnold" run input/default.toml --set contact.k_n=$k --set run.steps=20000 --set run.thermo_every=20000 \
    --set "run.initial=\"$work/relax$k/checkpoint.h5\"" --out "$work/k$k" >/dev/null
  if ((callgrind)); then
    valgrind --tool=callgrind --callgrind-out-file="$work/cg$k" "$callgrind_binary" run input/default.toml \
      --set contact.k_n=$k --set run.steps=1000 --set "run.initial=\"$work/relax$k/checkpoint.h5\"" \
      --out "$work/cgrun$k" >/dev/null 2>&1
    callgrind_annotate --inclusive=yes "$work/cg$k" > "$work/cg$k.txt"
  fi
done
/usr/bin/python3 - "$work" "$callgrind" <<'PY'
import json, re, sys
work, callgrind = sys.argv[1], sys.argv[2] == "1"
# The engine's phases as the timers split them, and the functions that hold each (inclusive
# instruction counts of callgrind_annotate; the functions of one phase do not call each other).
phases = {"pair": r"_Function_handler<void \(bagnold::dem::ContactSink\*\), bagnold::dem::Engine::Engine",
          "neighbor": r"bagnold::dem::Engine::rebuild\(\)",
          "integrate": r"bagnold::dem::Engine::(predict|correct)\(\)",
          "ghosts": r"bagnold::parallel::Communicator::(update_ghosts|reverse_accumulate)\(",
          # The pair loop's sampling steps are inside "pair" (one function per law, src/dem/pair_loop.cpp).
          "sampling": r"ChuteStatistics::(begin|end)_sample"}


def inclusive(text, pattern):
    total = 0
    for line in text.splitlines():
        m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+(.*)", line)
        if m and re.search(pattern, m.group(2)):
            total += int(m.group(1).replace(",", ""))
    return total


for k in ("2e5", "2e8"):
    s = json.load(open(f"{work}/k{k}/summary.json"))
    n, steps, t = s["particles"] + s["base_particles"], s["steps"], s["timers_s"]
    total = sum(t.values())
    print(f"k_n = {k}: {steps} steps of {n} spheres, {s['particle_steps_per_s']:.3g} particle-steps/s, "
          f"{s['rebuilds']} Verlet rebuilds, wall {s['wall_s']:.1f} s")
    print(f"  {'phase':10s} {'s':>7s} {'share':>6s} {'ns/particle-step':>17s}")
    for phase in phases:
        print(f"  {phase:10s} {t[phase]:7.2f} {100 * t[phase] / total:5.1f}% {1e9 * t[phase] / (n * steps):17.1f}")
    if callgrind:
        text = open(f"{work}/cg{k}.txt").read()
        step = inclusive(text, r"bagnold::dem::Engine::step\(")
        print(f"  callgrind, 1000 steps: {step / (n * 1000):.0f} instructions per particle-step in Engine::step")
        for phase, pattern in phases.items():
            print(f"    {phase:10s} {inclusive(text, pattern) / (n * 1000):8.0f}")
PY

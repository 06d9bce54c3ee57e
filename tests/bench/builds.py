#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""bagnold built several ways (e.g. the release, portable and a generic x86-64 build), compared on
the default chute and the default shear box: runs alternate between the builds, each pinned to one
core, and the medians are printed.

Speeds are per CPU second of the run: the summary's rate (particle-steps/s over the step loop,
collisions/s over equilibration and averaging, both per wall second) times the run's wall time over
the CPU time the kernel gave it. On a shared machine a run that waited for its core then counts as
fast as one that did not; `share` (CPU time over wall time) says how much it waited.

A build is NAME=BINARY, or NAME=BINARY@KERNEL to run BINARY with BAGNOLD_KERNEL=KERNEL (one kernel
of its pair loop, include/bagnold/dem/pair_loop.hpp); without @ the binary chooses.

Usage: builds.py [--runs 5] [--steps 40000] [--core 0] NAME=BINARY[@KERNEL] [...]"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

INPUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "input")


def timed(argv, kernel):
    """(wall seconds, CPU seconds) of one child process; exits where it fails."""
    env = {k: v for k, v in os.environ.items() if k != "BAGNOLD_KERNEL"}
    if kernel:
        env["BAGNOLD_KERNEL"] = kernel
    with tempfile.TemporaryFile() as err:
        start = time.monotonic()
        proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=err, env=env)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.monotonic() - start
        proc.returncode = os.waitstatus_to_exitcode(status)
        if proc.returncode != 0:
            err.seek(0)
            sys.exit(f"{' '.join(argv)}: exit {proc.returncode}\n{err.read().decode()}")
    return wall, usage.ru_utime + usage.ru_stime


def run(binary, kernel, scene, sets, core):
    with tempfile.TemporaryDirectory() as out:
        wall, cpu = timed(["taskset", "-c", str(core), binary, "run", scene, "--out", out, *sets], kernel)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    rate = summary.get("particle_steps_per_s") or summary["collisions_per_s"]
    return rate * wall / cpu, cpu / wall


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--steps", type=int, default=40000, help="chute steps per run")
    parser.add_argument("--core", type=int, default=0)
    parser.add_argument("builds", nargs="+", metavar="NAME=BINARY[@KERNEL]")
    args = parser.parse_args()
    builds = [(name, *(spec.split("@", 1) + [None])[:2]) for name, spec in (b.split("=", 1) for b in args.builds)]
    cases = {
        "chute": (os.path.join(INPUT, "default.toml"), ["--set", f"run.steps={args.steps}",
                                                        "--set", f"run.thermo_every={args.steps}"]),
        "shear_box": (os.path.join(INPUT, "shear_box.toml"), []),
    }
    results = {(case, name): [] for case in cases for name, _, _ in builds}
    for r in range(args.runs):
        for case, (scene, sets) in cases.items():
            for name, binary, kernel in builds:
                rate, share = run(binary, kernel, scene, sets, args.core)
                results[case, name].append((rate, share))
                print(f"run {r + 1} {case:9s} {name:10s} {rate:.4g} per CPU s  share {share:.2f}", flush=True)
    print("\ncase       build      median per CPU s   min-max              median share")
    for (case, name), values in results.items():
        rates = [v[0] for v in values]
        print(f"{case:10s} {name:10s} {statistics.median(rates):.4g}          {min(rates):.4g}-{max(rates):.4g}"
              f"      {statistics.median(v[1] for v in values):.2f}")


if __name__ == "__main__":
    main()

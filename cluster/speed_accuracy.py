#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Runs the speed-accuracy scan of a chute scene on this machine, one run after another.

    cluster/speed_accuracy.py ROOT [--scene input/default.toml] [--k 2e5,2e6] [--f 0.1,0.3]
                              [--eq-time 3] [--time 14] [--cost-probe] [--bagnold PATH]
                              [--set key=value ...]

For every stiffness k_n and time-step factor dt_factor (dt = dt_factor t_c, Eq. A6) it runs the
scene from its own start state, equilibrating --eq-time and averaging --time in units of
sqrt(d/g), into ROOT/k<k>_f<f>/. Lengths are given in time, not steps, so that every point
averages the same stretch of flow whatever its dt; dt itself comes from `bagnold check`, the
engine's own resolution of the scene.

Every run writes cost.json beside its summary: CPU seconds of the process (user + system, which
another job on the machine inflates far less than wall time), wall seconds, the load average at
the start, the commit and the command.

--cost-probe instead runs a short stretch (--time, e.g. 1, and at least 20 000 steps) into
ROOT/cost/k<k>_f<f>/ and keeps only cost.json: the cost of points whose averaging runs were timed
under load. A probe also times a zero-step run of the same setting (start-up: reading the state,
the first neighbour list, writing the outputs) and records it as cpu_startup_s, which the chart
subtracts: at dt = 0.4 t_c a sqrt(d/g) is only 500 steps.

--set passes a scene override to every run (after k_n and dt_factor), e.g.
run.initial="/abs/path/checkpoint.h5" to start stiff runs from a state already relaxed at their
k_n.

A run that fails numerically (exit 3) is a result, not an error: its summary says why, and the
scan goes on. Runs already done (cost.json present) are skipped, so the scan can be resumed.
Then: postproc/speed_accuracy.py ROOT.
"""
import argparse
import hashlib
import json
import os
import resource
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)


def resolved_dt(bagnold, scene, sets):
    out = subprocess.run([bagnold, "check", scene, *sets], check=True, capture_output=True, text=True).stdout
    section = out[out.index("\n[resolved]\n"):]
    for line in section.splitlines():
        if line.startswith("dt ="):
            return float(line.split("=")[1])
    raise RuntimeError("bagnold check printed no resolved dt")


def commit():
    """The checkout this script runs in (the binary may be older: its checksum is kept too)."""
    r = subprocess.run(["git", "-C", REPO, "describe", "--always", "--dirty"], capture_output=True, text=True)
    return r.stdout.strip() or "unknown"


def checksum(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def timed(command, log_path):
    """Exit code, CPU seconds (user + system) and wall seconds of one run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    with open(log_path, "w") as log:
        rc = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT).returncode
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return rc, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), wall


def run_point(args, k, f, out):
    sets = ["--set", f"contact.k_n={k}", "--set", f"run.dt_factor={f}"]
    for extra in args.set:
        sets += ["--set", extra]
    dt = resolved_dt(args.bagnold, args.scene, sets)
    eq = 0 if args.cost_probe else round(args.eq_time / dt)
    steps = max(round(args.time / dt), 20000) if args.cost_probe else round(args.time / dt)
    sets += ["--set", f"run.equilibrate_steps={eq}", "--set", f"run.steps={steps}",
             "--set", f"run.sample_every={max(1, round(0.01 / dt))}",
             # Kinetic energy every 0.25 sqrt(d/g): the re-equilibration after a change of k_n.
             "--set", f"run.thermo_every={max(1, round(0.25 / dt))}"]
    command = [args.bagnold, "run", args.scene, *sets, "--out", out]
    os.makedirs(out, exist_ok=True)
    load = os.getloadavg()[0]
    rc, cpu, wall = timed(command, os.path.join(out, "log.txt"))
    cost = {"k_n": k, "dt_factor": f, "dt": dt, "equilibrate_steps": eq, "steps": steps, "exit_code": rc,
            "cpu_s": cpu, "wall_s": wall, "load_at_start": load, "commit": commit(),
            "binary_sha256": checksum(args.bagnold),
            "host": os.uname().nodename, "command": command}
    if args.cost_probe:
        start_only = [*command[:-2], "--set", "run.steps=0", "--out", os.path.join(out, "start_only")]
        cost["cpu_startup_s"] = timed(start_only, os.path.join(out, "start_only.txt"))[1]
    with open(os.path.join(out, "cost.json"), "w") as fh:
        json.dump(cost, fh, indent=2)
    if args.cost_probe:  # keep the cost alone: the probe's statistics are too short to use
        for name in os.listdir(out):
            if name != "cost.json":
                path = os.path.join(out, name)
                shutil.rmtree(path) if os.path.isdir(path) else os.remove(path)
    return rc, cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root")
    ap.add_argument("--scene", default=os.path.join(REPO, "input", "default.toml"))
    ap.add_argument("--k", default="2e5,2e6,2e7,2e8")
    ap.add_argument("--f", default="0.5,0.4,0.3,0.2,0.1,0.05,0.02,0.01")
    ap.add_argument("--eq-time", type=float, default=3.0)
    ap.add_argument("--time", type=float, default=14.0)
    ap.add_argument("--cost-probe", action="store_true")
    ap.add_argument("--bagnold", default=os.path.join(REPO, "build", "release", "bagnold"))
    ap.add_argument("--set", action="append", default=[])
    args = ap.parse_args()
    for k in args.k.split(","):
        for f in args.f.split(","):
            out = os.path.join(args.root, "cost" if args.cost_probe else "", f"k{k}_f{f}")
            if os.path.exists(os.path.join(out, "cost.json")):
                continue
            rc, cpu = run_point(args, k, f, out)
            print(f"k_n={k} dt_factor={f}: exit {rc}, {cpu:.1f} CPU s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The measurements behind issue 18's estimator checks: energy balance and D* against the time
step, T* against the bin width, and the force-ratio readings on Table II scenes. Each run's
summary (bulk, energy_balance, drifts, force_variants, provenance) lands in OUT/<label>.json;
README.md beside this file gives the results and how they were read.

  measure.py BAGNOLD OUT --frictionless-23 STATE [--only LABEL ...]

STATE: a developed k_n = 2e5 frictionless e_n = 0.8 flow of 2000 spheres on the 10 d x 5 d base
at 23 deg (the campaign's develop stage, cluster/campaign.py). Runs already in OUT are kept."""
import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
DEFAULT = os.path.join(ROOT, "input", "default.toml")
TABLE2 = os.path.join(ROOT, "input", "table2", "linear_frictionless")
SMALL = ["particles.count=2000", "box.base_x=10.0", "box.base_z=5.0", "diagnostics.bulk=[5.0,31.0]"]


def dt_of(binary, scene, sets):
    args = [binary, "check", scene] + [w for s in sets for w in ("--set", s)]
    text = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    return float(text.split("\n[resolved]\n")[1].split("dt =")[1].split()[0])


def runs(a):
    """label -> (scene, --set words, relax time, production time, sample interval) in sqrt(d/g)."""
    out = {}
    for f in (0.01, 0.02, 0.1):  # energy balance and D* against the step, mu = 0.5, k_n = 2e5
        out[f"mu0.5_k2e5_f{f}"] = (DEFAULT, [f"run.dt_factor={f}"], 2.0, 40.0, 0.01)
    for w in (0.5, 1.0, 2.0):  # the same trajectory, three bin widths
        out[f"mu0.5_k2e5_bin{w}"] = (DEFAULT, [f"diagnostics.bin_width={w}"], 0.0, 20.0, 0.01)
    out["mu0.5_k2e8_f0.02"] = (DEFAULT, ["contact.k_n=2e8"], 10.0, 10.0, 0.01)
    # Frictionless, from the developed flow at 2e5 (the Table II campaign's k-series carry the same
    # summaries at every stiffness).
    out["frictionless_e0.8_23_k2e5"] = (os.path.join(TABLE2, "k2e5_e0.8_theta23.toml"),
                                        SMALL + [f'run.initial="{a.frictionless_23}"'], 2.0, 40.0, 0.01)
    for f in (0.01, 0.1):
        out[f"frictionless_e0.8_23_k2e5_f{f}"] = (os.path.join(TABLE2, "k2e5_e0.8_theta23.toml"),
                                                  SMALL + [f'run.initial="{a.frictionless_23}"', f"run.dt_factor={f}"],
                                                  2.0, 40.0, 0.01)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("binary")
    p.add_argument("out")
    p.add_argument("--frictionless-23", required=True)
    p.add_argument("--only", nargs="*")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    version = subprocess.run([a.binary, "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    for label, (scene, sets, relax, produce, sample) in runs(a).items():
        target = os.path.join(a.out, label + ".json")
        if (a.only and label not in a.only) or os.path.exists(target):
            continue
        dt = dt_of(a.binary, scene, sets)
        sets = sets + [f"run.equilibrate_steps={round(relax / dt)}", f"run.steps={round(produce / dt)}",
                       f"run.sample_every={max(1, round(sample / dt))}", f"run.thermo_every={round(produce / dt)}"]
        with tempfile.TemporaryDirectory() as tmp:
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            t0 = time.time()
            args = [a.binary, "run", scene, "--out", tmp] + [w for s in sets for w in ("--set", s)]
            r = subprocess.run(args, capture_output=True, text=True)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            if r.returncode != 0:
                print(f"{label}: exit {r.returncode}: {r.stderr.strip().splitlines()[-1:]}", file=sys.stderr)
                continue
            with open(os.path.join(tmp, "summary.json")) as f:
                s = json.load(f)
        keep = {k: s[k] for k in ("flow_state", "drifts", "energy_balance", "force_variants", "bulk", "diagnostics",
                                  "error_convention", "integration", "steps", "particles") if k in s}
        keep["provenance"] = {"binary": version, "binary_path": os.path.abspath(a.binary), "scene": os.path.relpath(scene, ROOT), "set": sets,
                              "relax_time": relax, "production_time": produce, "dt": dt,
                              "cpu_s": after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime,
                              "wall_s": time.time() - t0, "host": platform.node(),
                              "date": time.strftime("%Y-%m-%d")}
        with open(target, "w") as f:
            json.dump(keep, f, indent=1)
        eb = s["energy_balance"]["bed"]
        print(f"{label}: {s['flow_state']}, balance {eb['ratio']['mean']:.4f} ± {eb['ratio']['err']:.4f}, "
              f"with storage {eb['ratio_with_storage']['mean']:.4f} ± {eb['ratio_with_storage']['err']:.4f}, "
              f"D* {s['bulk']['D_star']['mean']:.4g} ± {s['bulk']['D_star']['err']:.2g}, "
              f"T* {s['bulk']['T_star']['mean']:.4g} ± {s['bulk']['T_star']['err']:.2g}", flush=True)


if __name__ == "__main__":
    main()

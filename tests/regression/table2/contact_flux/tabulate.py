#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""One row per contact_flux.sh case: postproc/pair_correlation.py's near-contact pair counts N(ε)
and flux through contact, beside the collision rate the run itself counted (per particle, one
for each partner, per unit strain) and its T*, with provenance.
  tabulate.py CASE... [--root ROOT]  > contact_flux.csv   (CASE as contact_flux.sh names it)
  tabulate.py --profile OUT.csv CASE...                    also g(r) of every shell"""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
POSTPROC = os.path.join(HERE, "..", "..", "..", "..", "postproc")
sys.path.insert(0, POSTPROC)
import pair_correlation as pc  # noqa: E402


def box_states(states_dir):
    """The averaging stage's saved checkpoints (integers/stage >= 1), in the order written."""
    paths = []
    for path in sorted(glob.glob(os.path.join(states_dir, "*.h5"))):
        with h5py.File(path, "r") as f:
            if f["integers/stage"][0] >= 1:
                paths.append(path)
    return paths


def case_row(root, case):
    out = os.path.join(root, "contact_flux", case)
    summary = json.load(open(os.path.join(out, "summary.json")))
    bulk = summary["bulk"]
    if case.startswith("box"):
        files = box_states(out + ".states")
        states = [pc.read_box(p) for p in files]
        shear_rate = summary["scene"]["shear_box"]["shear_rate"]  # collision_rate is per unit time
        rate = bulk["collision_rate"]["mean"] / shear_rate, bulk["collision_rate"]["err"] / shear_rate
    else:
        files = [os.path.join(out, "snapshots.h5")]
        states = pc.read_chute(files[0], tuple(summary["scene"]["diagnostics"]["bulk"]))
        rate = 2.0 * bulk["nu_star"]["mean"], 2.0 * bulk["nu_star"]["err"]  # ν* counts a collision once
    row = pc.summary(case, "box" if case.startswith("box") else "chute", states)
    row["counted_rate"], row["counted_rate.err"] = rate
    row["T_star"], row["T_star.err"] = bulk["T_star"]["mean"], bulk["T_star"]["err"]
    row["wall_s"] = summary["wall_s"]
    return row, states


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--root", default=os.environ.get("CAMPAIGN_ROOT", "/work/campaign"))
    ap.add_argument("--profile")
    a = ap.parse_args()
    commit = subprocess.run(["git", "-C", HERE, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    rows, profiles = [], []
    for case in a.cases:
        row, states = case_row(a.root, case)
        row["checkout_commit"] = commit
        rows.append(row)
        profiles.append((case, states))
    w = csv.DictWriter(sys.stdout, fieldnames=list(rows[0]), lineterminator="\n")
    w.writeheader()
    for row in rows:
        w.writerow({k: (f"{v:.5g}" if isinstance(v, float) else v) for k, v in row.items()})
    if a.profile:
        with open(a.profile, "w", newline="") as f:
            out = csv.writer(f, lineterminator="\n")
            out.writerow(["case", "r_lo", "r_hi", "g", "g.err"])
            for case, states in profiles:
                for lo, hi, g, e in pc.g_profile(states):
                    out.writerow([case, f"{lo:.5f}", f"{hi:.5f}", f"{g:.5g}", f"{e:.3g}"])


if __name__ == "__main__":
    main()

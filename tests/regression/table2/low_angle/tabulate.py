#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""One row per low_angle.sh case (or any run folder given): how it started, how long it ran, its
verdict and drift, and the bulk state at the end. The kinetic energy per particle and the mean
velocity come from the run's progress lines (every 10^5 steps) at the start and at the end.
  tabulate.py RUN_DIR... > low_angle.csv"""
import csv
import json
import os
import re
import sys


def progress(log):
    rows = []
    with open(log) as f:
        for line in f:
            m = re.match(r"^\s+(\d+)\s+([\d.]+)\s+([\d.e+-]+)\s+([\d.e+-]+)\s", line)
            if m:
                rows.append((float(m[2]), float(m[3]), float(m[4])))
    return rows


def num(v, spec):
    return "" if v is None else format(v, spec)


def main():
    rows = [["case", "theta_deg", "e_n", "particles", "start", "initial_temperature", "time", "flow_state",
             "drift.kinetic_energy.slope", "drift.kinetic_energy.err", "KE_first", "KE_last", "U_mean_last",
             "phi", "phi.err", "coordination", "B_yy", "q6"]]
    for d in sys.argv[1:]:
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        log = d.rstrip("/") + ".log"
        lines = progress(log)
        if not lines:  # every row is made before any is written: a bad case leaves no partial table
            print(f"tabulate.py: {log}: no progress lines (expected the run's log: step, time, KE, U every 10^5 steps)",
                  file=sys.stderr)
            sys.exit(2)
        b, scene = s["bulk"], s["scene"]
        drift = s["drifts"]["kinetic_energy"]
        start = s["start"] if s["start"] == "pour" else "initial " + "/".join(s["start"].split("/")[-3:-1])
        rows.append([os.path.basename(d.rstrip("/")), scene["chute"]["angle_deg"],
                     f"{s['integration']['restitution_reference']:.2f}", scene["particles"]["count"], start,
                     scene["chute"].get("initial_temperature", 0.0), f"{lines[-1][0]:.1f}", s["flow_state"],
                     num(drift["slope"], ".3f"), num(drift["err"], ".3f"), f"{lines[0][1]:.4g}", f"{lines[-1][1]:.4g}",
                     f"{lines[-1][2]:.4g}", num(b["phi"]["mean"], ".4f"), num(b["phi"]["err"], ".4f"),
                     num(b["coordination"]["mean"], ".3f"), num(b["B_yy"]["mean"], ".4g"), num(b["q6"]["mean"], ".4f")])
    csv.writer(sys.stdout).writerows(rows)


if __name__ == "__main__":
    main()

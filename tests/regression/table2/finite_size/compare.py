#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Finite size (issue 19, item 7): the bulk of two chutes side by side, each value with its 4-block
error, their difference and its significance (difference / combined error).
  compare.py SMALL_RUN_DIR LARGE_RUN_DIR > finite_size.csv"""
import csv
import json
import math
import os
import sys

OBSERVABLES = ("phi", "B_xx", "B_yy", "B_zz", "B_xy", "T_star", "T_star_own", "D_star", "D_star_own", "coordination",
               "nu_star", "q6", "tan_theta_measured", "omega_ratio")  # *_own: from binaries that have them


def main():
    runs = []
    for d in sys.argv[1:3]:
        with open(os.path.join(d, "summary.json")) as f:
            runs.append(json.load(f))
    w = csv.writer(sys.stdout)
    labels = [f"N{r['scene']['particles']['count']}" for r in runs]
    w.writerow(["observable"] + [f"{l}.{c}" for l in labels for c in ("mean", "err")] + ["difference", "sigma"])
    w.writerow(["flow_state"] + [v for r in runs for v in (r["flow_state"], "")] + ["", ""])
    for name in OBSERVABLES:
        a, b = (r["bulk"].get(name) or {} for r in runs)
        if not a or not b or a.get("mean") is None or b.get("mean") is None:
            continue
        diff = b["mean"] - a["mean"]
        err = math.hypot(a.get("err") or 0.0, b.get("err") or 0.0)
        w.writerow([name, a["mean"], a.get("err"), b["mean"], b.get("err"), diff, diff / err if err > 0 else ""])


if __name__ == "__main__":
    main()

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""ed_mu_scan.sh's boxes as one CSV row each (stdout), in the columns of ed_matched.csv that
postproc/reproduce.py reads (series, stage, e_n, phi, flow_state, bulk.<name>.mean/err, ...),
plus mu = -sigma_xy/sigma_yy: the summary's per-block bulk.mu, or for older summaries -B_xy/B_yy
with its error propagated as if the two were independent (an upper bound: they move together).
  ed_mu_scan_table.py [ROOT/ed_mu_scan] [--e-n E] > ed_mu_scan.csv
--e-n: only the boxes of that e_n (each e_n's scan was made with its own binary: e_n = 0.8 with
032505a > ed_mu_scan.csv, 0.6 with 4c2ebbc > ed_mu_scan_e0.6.csv). The binary named in the
provenance columns is $BAGNOLD, as for ed_mu_scan.sh."""
import argparse
import csv
import glob
import hashlib
import json
import math
import os
import socket
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "cluster"))
import collect  # noqa: E402  (flatten)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("root", nargs="?", default="/work/campaign/ed_mu_scan")
    p.add_argument("--e-n", type=float, help="only the boxes of this e_n")
    a = p.parse_args()
    root, only = a.root, a.e_n
    binary = os.environ.get("BAGNOLD", "/work/campaign/bin/bagnold-032505a")
    with open(binary, "rb") as f:
        provenance = {"host": socket.gethostname(), "bagnold": binary, "bagnold_sha256": hashlib.sha256(f.read()).hexdigest()}
    rows = []
    for path in sorted(glob.glob(os.path.join(root, "*", "summary.json"))):
        with open(path) as f:
            s = json.load(f)
        name = os.path.basename(os.path.dirname(path))
        e_n = s["scene"]["shear_box"]["e_n"]
        if only is not None and abs(e_n - only) > 1e-9:
            continue
        row = {"series": f"ed_mu_scan_e{e_n:g}", "stage": name, "family": "event_driven", "e_n": e_n,
               "phi": s["scene"]["shear_box"]["phi"], "seed": s["scene"]["run"]["seed"],
               "flow_state": s["flow_state"], "order": s.get("order"), "collisions": s["collisions"],
               "particles": s["particles"], "wall_s": s["wall_s"]}
        b = s["bulk"]
        if b is None:  # a numerical failure (e.g. inelastic collapse): the row says so, no values
            row["failure"] = s.get("failure", "")
            row.update(provenance)
            rows.append(row)
            continue
        if "mu" in b:  # per block (binaries from 032505a on)
            row["mu.mean"], row["mu.err"] = b["mu"]["mean"], b["mu"]["err"]
        else:
            mu = -b["B_xy"]["mean"] / b["B_yy"]["mean"]
            row["mu.mean"] = mu
            row["mu.err"] = abs(mu) * math.hypot(b["B_xy"]["err"] / b["B_xy"]["mean"], b["B_yy"]["err"] / b["B_yy"]["mean"])
        collect.flatten({"bulk": b, "drifts": s["drifts"]}, "", row)
        row.update(provenance)
        rows.append(row)
    columns = []
    for r in rows:
        columns += [c for c in r if c not in columns]
    w = csv.DictWriter(sys.stdout, fieldnames=columns, restval="")
    w.writeheader()
    for r in sorted(rows, key=lambda r: (r["e_n"], r["phi"])):
        w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})


if __name__ == "__main__":
    main()

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Shear boxes run by hand (ed_mu_scan.sh, ed_long.sh) as one CSV row each (stdout), in the
columns the campaign's own boxes have (cluster/box_row.py: flow_state, failure,
production_strain, collapse_strain, drift.*, bulk.*), so that postproc/reproduce.py reads both
alike, plus seed and mu = -sigma_xy/sigma_yy: the summary's per-block bulk.mu, or for older
summaries -B_xy/B_yy with its error propagated as if the two were independent (an upper bound:
they move together).
  ed_table.py [ROOT] [--e-n E] > TABLE.csv
ROOT/<box>/summary.json (ed_mu_scan.sh's layout) is a row of series ed_mu_scan_e<e_n>, stage
<box>; ROOT/<series>/k<K>_<stage>/summary.json (ed_long.sh's, as a campaign root lays out its
stages) a row of that series and stage, at that k_n. --e-n: only the boxes of that e_n (each e_n's
mu scan was made with its own binary: e_n = 0.8 with 032505a > ed_mu_scan.csv, 0.6 with 4c2ebbc >
ed_mu_scan_e0.6.csv). The binary named in the provenance columns is $BAGNOLD."""
import argparse
import csv
import glob
import hashlib
import json
import math
import os
import re
import socket
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "cluster"))
import box_row  # noqa: E402  (a shear box's columns)

STAGE_K = re.compile(r"k([0-9.]+e[0-9]+)_")


def identity(root, path, s):
    """series, stage (and k_n) of the box at path, from where it lies below root."""
    parts = os.path.relpath(os.path.dirname(path), root).split(os.sep)
    if len(parts) == 1:
        return {"series": f"ed_mu_scan_e{s['scene']['shear_box']['e_n']:g}", "stage": parts[0], "family": "event_driven"}
    k = STAGE_K.match(parts[1])
    if not k:
        raise ValueError(f"{path}: expected ROOT/<series>/k<K>_<stage>/summary.json")
    return {"series": parts[0], "stage": parts[1], "k_n": float(k[1])}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("root", nargs="?", default="/work/campaign/ed_mu_scan")
    p.add_argument("--e-n", type=float, help="only the boxes of this e_n")
    a = p.parse_args()
    binary = os.environ.get("BAGNOLD", "/work/campaign/bin/bagnold-032505a")
    with open(binary, "rb") as f:
        provenance = {"host": socket.gethostname(), "bagnold": binary, "bagnold_sha256": hashlib.sha256(f.read()).hexdigest()}
    rows = []
    for path in sorted(glob.glob(os.path.join(a.root, "*", "summary.json")) +
                       glob.glob(os.path.join(a.root, "*", "*", "summary.json"))):
        with open(path) as f:
            s = json.load(f)
        box = s["scene"]["shear_box"]
        if a.e_n is not None and abs(box["e_n"] - a.e_n) > 1e-9:
            continue
        row = {**identity(a.root, path, s), "e_n": box["e_n"], "phi": box["phi"], "seed": s["scene"]["run"]["seed"]}
        b = s["bulk"]
        if b and "mu" in b:  # per block (binaries from 032505a on)
            row["mu.mean"], row["mu.err"] = b["mu"]["mean"], b["mu"]["err"]
        elif b:
            mu = -b["B_xy"]["mean"] / b["B_yy"]["mean"]
            row["mu.mean"] = mu
            row["mu.err"] = abs(mu) * math.hypot(b["B_xy"]["err"] / b["B_xy"]["mean"], b["B_yy"]["err"] / b["B_yy"]["mean"])
        row.update(box_row.row(s))  # a numerical failure (e.g. inelastic collapse): its line, no values
        row.update(provenance)
        rows.append(row)
    columns = []
    for r in rows:
        columns += [c for c in r if c not in columns]
    w = csv.DictWriter(sys.stdout, fieldnames=columns, restval="")
    w.writeheader()
    for r in sorted(rows, key=lambda r: (r["e_n"], r["phi"], r["series"], r["stage"])):
        w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})


if __name__ == "__main__":
    main()

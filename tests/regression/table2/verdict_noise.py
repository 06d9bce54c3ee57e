#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Are the flow-state verdicts' drift errors honest over a chain of consecutive windows?
For each (series, k_n) of the raw campaign: the relax segments after the first (which holds the
relaxation) and the produce, through cluster/chain_drift.py (the windows' kinetic-energy drifts
z = slope/err, their sign changes, and the chain's drift per 100 sqrt(d/g) from chunk means).
One CSV row per chain of at least two windows, on stdout.
  verdict_noise.py [ROOT] [--chunk 25] [--aside SUFFIX ...] > verdict_noise.csv   (ROOT: /work/campaign)
--aside: also the chains moved aside as <stage>SUFFIX (e.g. .cap200: made under an older list),
reported with k_n = <K>SUFFIX."""
import argparse
import csv
import glob
import json
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "cluster"))
import chain_drift  # noqa: E402


def windows(series_dir, k, suffix=""):
    """The chain at stiffness k in order: relax01, 02, ..., produce, up to the first not finished
    (chain_drift.window: None)."""
    names = sorted(glob.glob(os.path.join(series_dir, f"k{k}_relax[0-9][0-9]{suffix}"))) + \
        [os.path.join(series_dir, f"k{k}_produce{suffix}")]
    out = []
    for d in names:
        w = chain_drift.window(d)
        if w is None:
            break
        with open(os.path.join(d, "summary.json")) as f:
            out.append((json.load(f).get("flow_state", ""), w))
    return out


def main():
    p = argparse.ArgumentParser()
    p.add_argument("root", nargs="?", default="/work/campaign")
    p.add_argument("--chunk", type=float, default=25.0)
    p.add_argument("--aside", nargs="*", default=[])
    a = p.parse_args()
    w = csv.writer(sys.stdout)
    w.writerow(["series", "k_n", "windows", "verdicts", "z", "rms_z", "sign_changes", "chain_time", "chunks",
                "chunk_scatter", "chunk_rho", "drift_per_100", "drift_per_100.err"])
    for series_dir in sorted(glob.glob(os.path.join(a.root, "table2", "*"))):
        for suffix in [""] + a.aside:
            ks = {re.match(r"k(.+?)_", os.path.basename(d))[1]
                  for d in glob.glob(os.path.join(series_dir, f"k*_relax01{suffix}"))}
            for k in sorted(ks, key=float):
                chain = windows(series_dir, k, suffix)[1:]  # the first window after the switch holds the relaxation
                c = chain_drift.chain_stats([w for _, w in chain], a.chunk)
                if c is None:
                    continue
                w.writerow([os.path.basename(series_dir), k + suffix, c["windows"], " ".join(v for v, _ in chain),
                            " ".join("-" if v is None else f"{v:+.1f}" for v in c["z"]),
                            "" if c["rms_z"] is None else f"{c['rms_z']:.2f}", c["sign_changes"],
                            f"{c['time']:.0f}", c["chunks"], f"{c['chunk_scatter']:.4f}", f"{c['chunk_rho']:.2f}",
                            f"{c['drift_per_100']:+.4f}", f"{c['drift_per_100_err']:.4f}"])

if __name__ == "__main__":
    main()

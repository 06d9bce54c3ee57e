#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Are the flow-state verdicts' drift errors honest over a chain of consecutive windows?
For each (series, k_n) of the raw campaign, the chain campaign.py judges a produce by: the relax
segments (less the first after a stiffness switch, which holds the relaxation), the produce and
its extension (k<K>_extend, the second production after an `unknown` chain), up to its last
finished window that landed a row, through cluster/chain_drift.py (the windows' kinetic-energy drifts
z = slope/err, their sign changes, the chain's drift per 100 sqrt(d/g) from chunk means, and its
verdict against the list's tolerance of 0.1 per 100; and whether the windows' 4-block errors of
phi, B_yy and T* hold across windows: error_ratio). One CSV row per chain of at least two
windows, on stdout.
  verdict_noise.py [ROOT] [--chunk 12.5] [--aside SUFFIX ...] > verdict_noise.csv   (ROOT: /work/campaign)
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
import numpy as np  # noqa: E402


def windows(series_dir, k, suffix=""):
    """The chain at stiffness k in time order, up to its last window that landed a row (a
    produce, an extension, or a segment that arrested) before the first window not finished
    (chain_drift.window: None), so that a chain still running reports what its row was judged
    on, not a part of what comes next: from relax01, each next window the one started from the last
    one's checkpoint (relax segments, a produce, and after a produce whose chain was not bounded
    campaign.py's relax segments and produce of the next try, or after a last try's `unknown`
    chain its extension)."""
    stages = {}
    own = re.compile(rf"k{re.escape(k)}_(relax[0-9][0-9]|produce([0-9][0-9])?|extend){re.escape(suffix)}$")
    for d in glob.glob(os.path.join(series_dir, f"k{k}_*")):
        if own.match(os.path.basename(d)) and os.path.isfile(os.path.join(d, "summary.json")):
            with open(os.path.join(d, "summary.json")) as f:
                summary = json.load(f)
            # the folder it started from, by its name when it was made (aside folders took a suffix later)
            parent = os.path.basename(os.path.dirname(summary.get("start", "").removeprefix("initial ")))
            stages[parent] = (d, summary)
    out, landed = [], 0
    name = os.path.basename(next((d for d, _ in stages.values() if d.endswith(f"_relax01{suffix}")), ""))
    step = next(((d, s) for d, s in stages.values() if os.path.basename(d) == name), None)
    while step:
        d, summary = step
        w = chain_drift.window(d)
        if w is None:
            break
        out.append((summary.get("flow_state", ""), w, summary["bulk"], d))
        if not own.match(os.path.basename(d))[1].startswith("relax") or summary.get("flow_state") == "arrested":
            landed = len(out)
        step = stages.get(os.path.basename(d)[: len(os.path.basename(d)) - len(suffix)])
    return out[:landed]


def judged(series_dir, k, suffix=""):
    """windows(), less the first after a stiffness switch (it holds the relaxation): the chain as
    the campaign judges a produce by, at the develop's stiffness every window; empty without the
    develop's summary (which says where the switch is)."""
    try:
        with open(os.path.join(series_dir, "develop", "summary.json")) as f:
            first = float(json.load(f)["scene"]["contact"]["k_n"])
    except FileNotFoundError:
        return []
    chain = windows(series_dir, k, suffix)
    return chain if float(k) == first else chain[1:]


def error_ratio(bulks, name):
    """Do the windows' 4-block errors hold across windows? The rms successive difference of the
    windows' means over sqrt(2), over their rms error: about 1 if they do, less where neighbouring
    windows correlate, more where a trend adds its step per window. None under three windows."""
    m = np.array([b[name]["mean"] for b in bulks])
    e = np.array([b[name]["err"] for b in bulks])
    if len(m) < 3:
        return None
    return float(np.sqrt(np.mean(np.diff(m) ** 2) / 2) / np.sqrt(np.mean(e ** 2)))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("root", nargs="?", default="/work/campaign")
    p.add_argument("--chunk", type=float, default=12.5)
    p.add_argument("--aside", nargs="*", default=[])
    a = p.parse_args()
    w = csv.writer(sys.stdout)
    w.writerow(["series", "k_n", "windows", "verdicts", "z", "rms_z", "sign_changes", "chain_time", "chunk", "chunks",
                "chunk_scatter", "chunk_rho", "drift_per_100", "drift_per_100.err", "chain_verdict",
                "phi.err_ratio", "B_yy.err_ratio", "T_star.err_ratio"])
    for series_dir in sorted(glob.glob(os.path.join(a.root, "table2", "*"))):
        for suffix in [""] + a.aside:
            ks = {re.match(r"k(.+?)_", os.path.basename(d))[1]
                  for d in glob.glob(os.path.join(series_dir, f"k*_relax01{suffix}"))}
            if not ks:
                continue
            for k in sorted(ks, key=float):
                chain = judged(series_dir, k, suffix)
                c = chain_drift.chain_stats([w for _, w, _, _ in chain], a.chunk)
                if c is None or len(chain) < 2:
                    continue
                w.writerow([os.path.basename(series_dir), k + suffix, c["windows"], " ".join(v for v, _, _, _ in chain),
                            " ".join("-" if v is None else f"{v:+.1f}" for v in c["z"]),
                            "" if c["rms_z"] is None else f"{c['rms_z']:.2f}", c["sign_changes"],
                            f"{c['time']:.0f}", f"{c['chunk']:g}", c["chunks"], f"{c['chunk_scatter']:.4f}",
                            f"{c['chunk_rho']:.2f}", f"{c['drift_per_100']:+.4f}", f"{c['drift_per_100_err']:.4f}",
                            chain_drift.verdict(c, 0.1)] +
                           ["" if r is None else f"{r:.2f}"
                            for r in (error_ratio([b for _, _, b, _ in chain], n) for n in ("phi", "B_yy", "T_star"))])

if __name__ == "__main__":
    main()

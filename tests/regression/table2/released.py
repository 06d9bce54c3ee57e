#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Where the soft chute's extra stress comes from: the energy a contact's tangential spring still
holds when the contact parts (lost with the contact's history; bulk dissipation "released"),
against the chute-to-shear-box ratio of B_yy at the chute's phi. In a binary collision with
k_t/k_n = 2/7 the spring returns its energy (its period matches the contact time), so the
released share measures the enduring and multibody contacts that the shear box (e_t = 1) lacks.
For each (series, k_n) of the raw campaign: the produce, and after it the relax segments at 2e8
(none of which is produced yet); then the 24 deg 2e8 continuation of long_relax/ (ROOT/long_relax/
<series>_k2e8/segNN). One CSV row each, on stdout.
  released.py [ROOT] > released.csv   (ROOT: /work/campaign)"""
import csv
import glob
import json
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "cluster"))
from chain_drift import finished  # noqa: E402  (the campaign's own rule: a run that reached its steps)


def read(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def shear_box(series, stage_dir):
    """The summary of the shear box run at this produce's phi, if any: the campaign's record of
    k<K>_ed names the produce (the last try's) it took phi from."""
    k = re.match(r"k(.+?)_(produce|extend)", os.path.basename(stage_dir))
    record = read(os.path.join(HERE, series, f"k{k[1]}_ed.json")) if k else None
    if not record or record["chute"]["stage"] != os.path.basename(stage_dir):
        return None
    return read(os.path.join(os.path.dirname(stage_dir), f"k{k[1]}_ed", "summary.json"))


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "/work/campaign"
    w = csv.writer(sys.stdout)
    w.writerow(["series", "stage", "k_n", "phi", "phi.err", "coordination", "released_share", "released_share.err",
                "B_yy", "B_yy.err", "ed.B_yy", "ed.B_yy.err", "B_yy.de_over_ed"])
    for series_dir in sorted(glob.glob(os.path.join(root, "table2", "*"))):
        stages = sorted(d for d in glob.glob(os.path.join(series_dir, "k*_*"))
                        if re.search(r"_(produce([0-9][0-9])?|extend)$", d)) + \
            sorted(glob.glob(os.path.join(series_dir, "k2e8_relax[0-9][0-9]")))
        rows(w, os.path.basename(series_dir), series_dir, stages)
    for folder in sorted(glob.glob(os.path.join(root, "long_relax", "*_k2e8"))):
        rows(w, "long_relax/" + os.path.basename(folder)[:-5], folder, sorted(glob.glob(os.path.join(folder, "seg[0-9][0-9]"))))


def rows(w, series, series_dir, stages):
    for d in stages:
        if not finished(d):
            continue
        s = read(os.path.join(d, "summary.json"))
        dis = s["energy_balance"]["bulk"]["dissipation"]
        share = dis["released"]["mean"] / dis["total"]["mean"]
        share_err = share * math.hypot(dis["released"]["err"] / dis["released"]["mean"],
                                       dis["total"]["err"] / dis["total"]["mean"])
        b = s["bulk"]
        ed = shear_box(series, d)
        ed_b = (ed["bulk"] or {}).get("B_yy") if ed else None  # none after an inelastic collapse
        w.writerow([series, os.path.basename(d), f"{float(s['scene']['contact']['k_n']):.0e}".replace("e+0", "e"),
                    f"{b['phi']['mean']:.4f}", f"{b['phi']['err']:.4f}", f"{b['coordination']['mean']:.3f}",
                    f"{share:.3f}", f"{share_err:.3f}", f"{b['B_yy']['mean']:.1f}", f"{b['B_yy']['err']:.1f}"] +
                   ([f"{ed_b['mean']:.1f}", f"{ed_b['err']:.1f}", f"{b['B_yy']['mean'] / ed_b['mean']:.2f}"]
                    if ed_b else ["", "", ""]))


if __name__ == "__main__":
    main()

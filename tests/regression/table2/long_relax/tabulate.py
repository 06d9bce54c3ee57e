#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""One row per segment of a chute's history, in time order, with the time since its first
segment began: the segments are run folders holding summary.json, given in order, or found for a
campaign stiffness (--campaign SERIES K: ROOT/table2/SERIES/k<K>_relaxNN, then k<K>_produce, then
long_relax.sh's ROOT/long_relax/SERIES_k<K>/seg*; --suffix S: the campaign's stages moved aside as
<stage>S, e.g. .cap200, which the continuation was started from).
  tabulate.py [--header] --campaign SERIES K [--suffix S] [--root ROOT]    >> long_relax.csv
  tabulate.py [--header] --label SERIES,K DIR...              (e.g. en09.sh's segments)"""
import argparse
import glob
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "..", "cluster"))
from chain_drift import finished  # noqa: E402  (the campaign's rule: its steps reached, no failure)

COLUMNS = ["series", "k_n", "segment", "t_start", "t_end", "flow_state", "drift.kinetic_energy.slope",
           "drift.kinetic_energy.err", "drift.mass_flux.slope", "drift.mass_flux.err", "phi", "phi.err",
           "T_star", "T_star.err", "B_yy", "B_yy.err", "B_xy", "B_xy.err", "tan_theta_measured",
           "tan_theta_measured.err", "coordination", "coordination.err", "energy_balance.bed.ratio", "energy_balance.bed.ratio.err",
           "energy_balance.bed.ratio_with_storage", "energy_balance.bed.ratio_with_storage.err", "wall_s"]


def row(series, k, name, s):
    b, d = s["bulk"], s["drifts"]
    out = {"series": series, "k_n": k, "segment": name, "flow_state": s["flow_state"]}
    for key in ("kinetic_energy", "mass_flux"):
        out[f"drift.{key}.slope"], out[f"drift.{key}.err"] = d[key]["slope"], d[key]["err"]
    for key in ("phi", "T_star", "B_yy", "B_xy", "tan_theta_measured", "coordination"):
        out[key], out[f"{key}.err"] = b[key]["mean"], b[key]["err"]
    bed = s.get("energy_balance", {}).get("bed", {})
    for key in ("ratio", "ratio_with_storage"):
        if key in bed:
            out[f"energy_balance.bed.{key}"], out[f"energy_balance.bed.{key}.err"] = bed[key]["mean"], bed[key]["err"]
    out["wall_s"] = s.get("wall_s")
    return out


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--campaign", nargs=2, metavar=("SERIES", "K"))
    p.add_argument("--label", help="SERIES,K for the rows of explicit folders")
    p.add_argument("dirs", nargs="*")
    p.add_argument("--suffix", default="", help="the campaign stages' suffix, moved aside (e.g. .cap200)")
    p.add_argument("--root", default="/work/campaign")
    p.add_argument("--header", action="store_true")
    a = p.parse_args()
    if a.campaign:
        series, k = a.campaign
        dirs = sorted(glob.glob(f"{a.root}/table2/{series}/k{k}_relax[0-9][0-9]{a.suffix}")) + \
            [f"{a.root}/table2/{series}/k{k}_produce{a.suffix}"]
        dirs += sorted(glob.glob(f"{a.root}/long_relax/{series}_k{k}/seg*[0-9]"))
    else:
        series, k = (a.label or ",").split(",")
        dirs = a.dirs
    if a.header:
        print(",".join(COLUMNS))
    t = 0.0
    for d in dirs:
        if not finished(d):  # not run, stopped before its end (it continues by --restart) or failed:
            break            # the history ends there, its clock would miss the segment's length
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        out = row(series, k, os.path.basename(d), s)
        length = s["steps"] * float(s["scene"]["resolved"]["dt"])
        out["t_start"], out["t_end"] = round(t, 3), round(t + length, 3)
        t += length
        print(",".join("" if out.get(c) is None else str(out[c]) for c in COLUMNS))


if __name__ == "__main__":
    main()

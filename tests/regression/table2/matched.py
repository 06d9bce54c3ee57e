#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""DE and ED side by side at matched phi (issue 19, item 3): for every shear box the campaign ran
(ROOT/table2/<series>/k<K>_ed) and the chute produce whose bulk phi it took, the bulk values of
both engines: B_xx, B_yy, B_zz, B_xy, T*, nu* (collisions per particle per unit strain, each
counted once) and the w_n distribution's alpha (Eq. 8), T_wn (Eq. 9) and C (Eq. 7). The shear box
reports alpha, T_wn and C from its collisions; the chute's come from its bulk histogram of
f(w_n / sqrt(T)) (profiles.h5 collisions/wn_histogram) by postproc/theory.py, which on the shear
box's own histogram returns its alpha within 0.03 %. Errors: 4 blocks (the chute's alpha, T_wn, C
from the whole production have none). de.T_star_own is the chute's temperature about each
sample's own bin mean, ed.T_star_own the box's about each sample's own mean in layers of 1 d
(docs/outputs.md): from the run's summary or, for a run made before it existed, from its rerun
with rerun_own.sh (ROOT/own_mean/<series>/<stage>) where that is the same trajectory bit for bit
(T* equal), else none. A box with no
sheared state at that phi (inelastic collapse) has its ed_flow_state and no ED values. One CSV
row per box, on stdout.
  matched.py [ROOT] > matched.csv   (ROOT: /work/campaign)"""
import csv
import glob
import json
import os
import re
import sys

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "postproc"))
import theory  # noqa: E402

BULK = ("B_xx", "B_yy", "B_zz", "B_xy", "T_star", "nu_star")
WN = ("alpha", "T_wn", "C")


def read(path):
    with open(path) as f:
        return json.load(f)


def wn_fit(run_dir):
    """(alpha, T_wn, C) from a run's bulk f(w_n / sqrt(T))."""
    with h5py.File(os.path.join(run_dir, "profiles.h5"), "r") as f:
        edges, density = f["collisions/wn_edges"][()], f["collisions/wn_histogram"][()]
    alpha = theory.alpha_from_distribution(edges, density)
    return alpha, float(theory.t_wn(alpha)), theory.composite_weight_from_distribution(edges, density)


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "/work/campaign"
    w = csv.writer(sys.stdout)
    w.writerow(["series", "e_n", "theta_deg", "particles", "k_n", "phi", "chain_verdict", "ed_flow_state"] +
               [f"{engine}.{n}{part}" for n in BULK + WN for engine in ("de", "ed") for part in ("", ".err")] +
               ["de.T_star_own", "de.T_star_own.err", "ed.T_star_own", "ed.T_star_own.err"])
    for ed_dir in sorted(glob.glob(os.path.join(root, "table2", "*", "k*_ed"))):
        series = os.path.basename(os.path.dirname(ed_dir))
        k = os.path.basename(ed_dir)[1:-3]
        # The campaign's records: the box's names the produce whose phi it took (a later try's,
        # after a produce whose chain was not bounded), the produce's its chain verdict.
        record = os.path.join(HERE, series, f"k{k}_ed.json")
        chute = (read(record) if os.path.isfile(record) else {}).get("chute") or {}
        chute_dir = os.path.join(os.path.dirname(ed_dir), chute.get("stage", f"k{k}_produce"))
        if not (os.path.isfile(os.path.join(ed_dir, "summary.json")) and os.path.isfile(os.path.join(chute_dir, "summary.json"))):
            continue
        ed, de = read(os.path.join(ed_dir, "summary.json")), read(os.path.join(chute_dir, "summary.json"))
        produced = read(os.path.join(HERE, series, os.path.basename(chute_dir) + ".json"))
        verdict = (produced.get("chain_drift") or {}).get("verdict", "")
        e_n, theta = re.search(r"_e([0-9.]+)_theta([0-9.]+)$", series).groups()
        row = [series, e_n, theta, de["particles"], k, f"{de['bulk']['phi']['mean']:.4f}", verdict, ed.get("flow_state", "")]
        de_wn = dict(zip(WN, wn_fit(chute_dir)))
        for n in BULK + WN:
            for summary, fitted in ((de, de_wn), (ed, None)):
                v = (summary["bulk"] or {}).get(n) or {}
                if fitted is not None and n in WN:
                    row += [f"{fitted[n]:.4g}", ""]
                else:
                    row += [f"{v['mean']:.4g}" if v.get("mean") is not None else "",
                            f"{v['err']:.2g}" if v.get("err") is not None else ""]
        for summary, run_dir in ((de, chute_dir), (ed, ed_dir)):
            rerun = os.path.join(root, "own_mean", series, os.path.basename(run_dir), "summary.json")
            own = (summary["bulk"] or {}).get("T_star_own") or {}
            if own.get("mean") is None and os.path.isfile(rerun):  # none, or null: resumed from an older checkpoint
                again = read(rerun)["bulk"]
                # Only a rerun of the same trajectory (rerun_own.sh checks it; boxes made before
                # 342976a's event calendar do not come back bit for bit)
                own = (again.get("T_star_own") or {}) if again.get("T_star") == summary["bulk"].get("T_star") else {}
            row += [f"{own['mean']:.4g}", f"{own['err']:.2g}"] if own.get("mean") is not None else ["", ""]
        w.writerow(row)


if __name__ == "__main__":
    main()

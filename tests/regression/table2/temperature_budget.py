#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Why the chute's temperature differs from the shear box's at the same phi: its energy budget.
In a steady simple shear the shear work goes into dissipation, -B_xy = D* T*^(3/2) in Bagnold
units (D* = D d^4/(m (T/m)^(3/2)), docs/outputs.md). The box has one channel, its collisions; the
chute has two in its bulk, the contacts' normal damping and the tangential spring energy lost
when a loaded contact parts ("released"), and a little heat conducted in or out (r = bulk
dissipation / bulk shear work). So
    T_chute / T_box = [ (B_xy ratio) x r x f_n / (D*_n ratio) ]^(2/3)
with f_n = normal / total bulk dissipation of the chute and D*_n = f_n D*, the chute's normal
dissipation per T^(3/2), against the box's D*. The three factors say whether the chute is hotter
or cooler because it works harder (B_xy), because half its work leaves by a channel the box lacks
(f_n), or because its contacts dissipate more or less per T^(3/2) than hard-sphere collisions
(D*_n). Taken with T_own on both sides (T about each sample's own bin or layer mean), as
matched.py gives it; with T* as well. `closure` is the measured ratio over the identity's, the
Bagnold averages' (products of means) departure from the bulk energy balance.
Errors: 4-block errors of the factors in quadrature (the blocks of one run are not independent
between factors, so this is an estimate). From the committed CSVs:
  temperature_budget.py > temperature_budget.csv"""
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def by_key(name):
    with open(os.path.join(HERE, name)) as f:
        return {(r["series"], float(r["k_n"])): r for r in csv.DictReader(f)}


def ratio(a, a_err, b, b_err):
    """a/b and its relative error."""
    return a / b, math.hypot(a_err / a, b_err / b)


def main():
    matched, boxes = by_key("matched.csv"), by_key("ed_matched.csv")
    chutes = by_key("linear_frictionless.csv") | by_key("linear_frictionless_8000.csv")  # the two sizes
    w = csv.writer(sys.stdout)
    w.writerow(["series", "k_n", "phi", "B_xy.de_over_ed", "B_xy.de_over_ed.err", "normal_share", "normal_share.err",
                "r", "T", "D_star_n.de_over_ed", "D_star_n.de_over_ed.err", "T.de_over_ed", "T.de_over_ed.err",
                "T.identity", "closure"])
    for key, m in sorted(matched.items()):
        c, b = chutes.get(key), boxes.get(key)
        if not c or not b or not m["ed.T_star"]:
            continue
        num = lambda row, name: (float(row[name + ".mean"]), float(row[name + ".err"]))  # noqa: E731
        bulk = "energy_balance.bulk."
        normal, total = num(c, bulk + "dissipation.normal"), num(c, bulk + "dissipation.total")
        f_n, f_n_rel = ratio(*normal, *total)
        r = float(c[bulk + "ratio_to_shear_work.mean"])
        b_xy, b_xy_rel = ratio(float(m["de.B_xy"]), float(m["de.B_xy.err"]), float(m["ed.B_xy"]), float(m["ed.B_xy.err"]))
        (d_c, d_c_err), (d_b, d_b_err) = num(c, "bulk.D_star"), num(b, "bulk.D_star")
        for t in ("T_star_own", "T_star"):
            if not m["de." + t] or not m["ed." + t]:
                continue
            t_c, t_b = float(m["de." + t]), float(m["ed." + t])
            t_ratio, t_rel = ratio(t_c, float(m[f"de.{t}.err"]), t_b, float(m[f"ed.{t}.err"]))
            # D* scales as T^(-3/2): D (per volume) is the same whichever T divides it.
            d_n = f_n * d_c * (float(m["de.T_star"]) / t_c) ** 1.5
            d_ratio = d_n / (d_b * (float(m["ed.T_star"]) / t_b) ** 1.5)
            d_rel = math.hypot(f_n_rel, d_c_err / d_c, d_b_err / d_b)
            identity = (b_xy * r * f_n / d_ratio) ** (2 / 3)
            w.writerow([key[0], f"{key[1]:.0e}".replace("e+0", "e"), m["phi"], f"{b_xy:.2f}", f"{b_xy * b_xy_rel:.2f}",
                        f"{f_n:.3f}", f"{f_n * f_n_rel:.3f}", f"{r:.3f}", t, f"{d_ratio:.2f}", f"{d_ratio * d_rel:.2f}",
                        f"{t_ratio:.3f}", f"{t_ratio * t_rel:.3f}", f"{identity:.3f}", f"{t_ratio / identity:.3f}"])


if __name__ == "__main__":
    main()

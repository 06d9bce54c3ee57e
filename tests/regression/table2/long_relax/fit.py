#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Where is a relaxing chute going? Fits x(t) = x_inf + (x_0 - x_inf) exp(-t/tau) to the segment
means of long_relax.csv (each at its segment's mid-time, weighted by 1/err^2, errors scaled by
sqrt(chi^2/dof) when the points scatter more than their errors), for phi and B_yy, over the
segments from --from on (the first segments after a jump of stiffness need not be exponential).
  fit.py long_relax.csv [--from T]"""
import argparse
import csv
import math

import numpy as np
from scipy.optimize import curve_fit


def relax(t, x_inf, dx, tau):
    return x_inf + dx * np.exp(-t / tau)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("table")
    p.add_argument("--from", dest="start", type=float, default=0.0)
    a = p.parse_args()
    with open(a.table) as f:
        rows = [r for r in csv.DictReader(f) if float(r["t_start"]) >= a.start]
    t = np.array([(float(r["t_start"]) + float(r["t_end"])) / 2 for r in rows])
    print(f"{len(rows)} segments, t = {t[0]:.0f} ... {t[-1]:.0f} sqrt(d/g) after the stiffness was switched on")
    for name in ("phi", "B_yy"):
        x = np.array([float(r[name]) for r in rows])
        err = np.array([float(r[f"{name}.err"]) for r in rows])
        p0 = (x[-1], x[0] - x[-1], (t[-1] - t[0]) / 2)
        (x_inf, dx, tau), cov = curve_fit(relax, t, x, p0=p0, sigma=err, absolute_sigma=True, maxfev=20000)
        chi2 = float(np.sum(((x - relax(t, x_inf, dx, tau)) / err) ** 2))
        dof = len(t) - 3
        scale = math.sqrt(max(1.0, chi2 / dof)) if dof > 0 else math.nan
        e = np.sqrt(np.diag(cov)) * scale
        print(f"{name}: x_inf = {x_inf:.5g} +- {e[0]:.2g}, tau = {tau:.3g} +- {e[2]:.2g} sqrt(d/g), "
              f"chi2/dof = {chi2 / dof if dof > 0 else math.nan:.2f}; last segment {x[-1]:.5g} +- {err[-1]:.2g}")


if __name__ == "__main__":
    main()

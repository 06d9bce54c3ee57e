# SPDX-License-Identifier: MIT
"""Where is a relaxing chute going? x(t) = x_inf + (x_0 - x_inf) exp(-t/tau) fitted to the segment
means of a continuation table (tests/regression/table2/long_relax/long_relax.csv: one row per
segment, t_start, t_end, each bulk value with its 4-block error), each at its segment's mid-time,
weighted by 1/err^2, errors scaled by sqrt(chi^2/dof) when the points scatter more than their
errors."""
import csv
import math

import numpy as np
from scipy.optimize import curve_fit


def relax(t, x_inf, dx, tau):
    return x_inf + dx * np.exp(-t / tau)


def read_segments(path, start=0.0):
    """The segments of a continuation table that start at or after `start` [sqrt(d/g)]."""
    with open(path) as f:
        return [r for r in csv.DictReader(f) if float(r["t_start"]) >= start]


def mid_times(rows):
    return np.array([(float(r["t_start"]) + float(r["t_end"])) / 2 for r in rows])


def fit(rows, name):
    """x_inf, dx = x_0 - x_inf, tau, the errors of x_inf and tau, chi^2/dof, and the last segment's
    value for column `name`."""
    t = mid_times(rows)
    x = np.array([float(r[name]) for r in rows])
    err = np.array([float(r[f"{name}.err"]) for r in rows])
    p0 = (x[-1], x[0] - x[-1], (t[-1] - t[0]) / 2)
    params, cov = curve_fit(relax, t, x, p0=p0, sigma=err, absolute_sigma=True, maxfev=20000)
    chi2 = float(np.sum(((x - relax(t, *params)) / err) ** 2))
    dof = len(t) - 3
    scale = math.sqrt(max(1.0, chi2 / dof)) if dof > 0 else math.nan
    e = np.sqrt(np.diag(cov)) * scale
    return {"x_inf": params[0], "dx": params[1], "x_inf_err": e[0], "tau": params[2], "tau_err": e[2],
            "chi2_dof": chi2 / dof if dof > 0 else math.nan, "last": x[-1], "last_err": err[-1],
            "t_first": t[0], "t_last": t[-1], "segments": len(t)}

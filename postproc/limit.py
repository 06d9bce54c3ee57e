# SPDX-License-Identifier: MIT
"""The hard-particle limit k_n -> infinity of an observable measured at several stiffnesses.

The soft-sphere corrections come with the contact time, t_c ~ k_n^-1/2 for the linear law (Eq. A6):
the fraction of time a particle spends in contact, and so the coordination number, goes as t_c
times the collision rate. The limit is the intercept of the weighted least-squares line
x(k) = x_inf + a k^-1/2, each point weighted by 1/err^2; x_inf's standard error is scaled up by
sqrt(chi^2/dof) when the points scatter more than their errors (never down). At least
MIN_STIFFNESSES points: with two, the line passes through both and nothing checks its form."""
import math

MIN_STIFFNESSES = 3


def limit_fit(ks, values, errors):
    """(x_inf, its error, chi^2/dof) of x = x_inf + a k^-1/2; nan where it cannot be fitted."""
    if len(ks) < MIN_STIFFNESSES:
        return math.nan, math.nan, math.nan
    xs = [k ** -0.5 for k in ks]
    ws = [1.0 / e ** 2 if e > 0 else 1.0 for e in errors]
    sw = sum(ws)
    sx = sum(w * x for w, x in zip(ws, xs))
    sy = sum(w * y for w, y in zip(ws, values))
    sxx = sum(w * x * x for w, x in zip(ws, xs))
    sxy = sum(w * x * y for w, x, y in zip(ws, xs, values))
    det = sw * sxx - sx * sx
    if det <= 0:
        return math.nan, math.nan, math.nan
    intercept = (sxx * sy - sx * sxy) / det
    slope = (sw * sxy - sx * sy) / det
    dof = len(ks) - 2
    chi2 = sum(w * (y - intercept - slope * x) ** 2 for w, x, y in zip(ws, xs, values))
    return intercept, math.sqrt(sxx / det * max(1.0, chi2 / dof)), chi2 / dof

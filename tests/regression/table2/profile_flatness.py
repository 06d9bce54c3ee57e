#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Are T* = T/(m gammadot^2 d^2) and D* = D d^4/(m (T/m)^(3/2)) flat in height (Sec. IV, Fig. 12),
and is phi? And how much does the coordination vary across the bulk (Sec. III A: "about 15 %"),
beside the collision frequency per particle and their ratio (the mean contact time: in binary
contacts, the coordination is the collision frequency times the contact time)?
For each finished produce's (and extension's) profiles.h5 below ROOT/table2: the bins of the
bulk, a straight line fitted to each profile against height, and its change across the bulk
relative to the profile's mean, with the least-squares standard error from the scatter of the
bins about the line (neighbouring bins are correlated a little: the error is a lower bound). Beside
it, where the root holds the stiffness's chain (verdict_noise.judged: its relax windows, produce
and extension, three or more), the scatter of the T* and D* changes from window to window (their
standard deviation): what one window's change varies by in the flow, an error of the row's change
that the bins' scatter does not see (its windows are half the produce's length or equal to it:
an upper estimate where the windows are independent). And does the spin follow the vorticity
across the bulk (Fig. 16: Omega_z = -gammadot/2)? The slope a of Omega_z = a gammadot + c fitted
over the same bins, and the spin in excess of the material rotation, Omega_z + gammadot/2, its
mean over the bins with the error of that mean (both lower bounds too): a ratio Omega_z/gammadot
away from -1/2 with a = -1/2 is an excess the same at every shear rate, which shows most in the
ratio where gammadot is smallest. And the excess's slope in height (spin.excess_per_d, per d,
least squares over the same bins): whether it comes from a boundary, the free surface above the
bulk or the rough base below it, rather than from the sheared material itself.
One CSV row per produce on stdout.
  profile_flatness.py [ROOT] [--bulk LO HI] > profile_flatness.csv      (ROOT: /work/campaign)"""
import argparse
import csv
import functools
import glob
import os
import re
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "cluster"))
from chain_drift import finished  # noqa: E402  (the campaign's own rule: a run that reached its steps)
from verdict_noise import judged  # noqa: E402

PROFILES = ("T", "D", "gammadot", "phi", "coordination", "collision_frequency")


def fit_line(y, x):
    """(mean of x, slope of the least-squares line x = mean + b (y - mean of y), b's standard
    error from the scatter about the line); NaN slope and error where y is the same everywhere."""
    dy = y - y.mean()
    syy = dy @ dy
    if not syy > 0:
        return x.mean(), np.nan, np.nan
    b = (dy @ (x - x.mean())) / syy
    resid = x - x.mean() - b * dy
    return x.mean(), b, np.sqrt(resid @ resid / (len(y) - 2) / syy)


def line_change(y, x):
    """(change of the fitted line across y's range / mean of x, its standard error)."""
    mean, b, err = fit_line(y, x)
    span = y.max() - y.min()
    return b * span / mean, err * span / abs(mean)


def spin_follows(y, gammadot, spin):
    """(a, its error) of spin = a gammadot + c by least squares (NaN where gammadot is the same
    in every bin), (mean, error of the mean) of the excess spin + gammadot/2, and (slope, its
    error) of the excess in height."""
    excess = spin + gammadot / 2
    _, a, a_err = fit_line(gammadot, spin)
    _, per_d, per_d_err = fit_line(y, excess)
    return a, a_err, excess.mean(), excess.std(ddof=1) / np.sqrt(len(excess)), per_d, per_d_err


def bulk_profiles(path, bulk):
    """(heights, T*, D* and the other profiles in the bulk) of a profiles.h5 (m = d = 1)."""
    with h5py.File(path, "r") as f:
        y = f["y"][:]
        inside = (y >= bulk[0]) & (y <= bulk[1])
        prof = {name: f[name][:][inside] for name in PROFILES}
        prof["spin_z"] = f["spin"][:, 2][inside]
    return y[inside], prof["T"] / prof["gammadot"]**2, prof["D"] / prof["T"]**1.5, prof


@functools.cache  # a produce and its extension share their chain: its windows are read once
def scatter(series_dir, k, bulk):
    """(number of windows, standard deviation of the T* change, of the D* change) over the
    stiffness's chain; None for the deviations under three windows."""
    changes = []
    for _, _, _, d in judged(series_dir, k):
        if os.path.isfile(os.path.join(d, "profiles.h5")):
            y, t_star, d_star, _ = bulk_profiles(os.path.join(d, "profiles.h5"), bulk)
            changes.append((line_change(y, t_star)[0], line_change(y, d_star)[0]))
    if len(changes) < 3:
        return len(changes), None, None
    return (len(changes), *np.std(changes, axis=0, ddof=1))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("root", nargs="?", default="/work/campaign")
    p.add_argument("--bulk", nargs=2, type=float, default=[5.0, 31.0])
    a = p.parse_args()
    w = csv.writer(sys.stdout)
    w.writerow(["series", "stage", "bins", "T_star.mean", "T_star.change", "T_star.change_err",
                "D_star.mean", "D_star.change", "D_star.change_err", "phi.mean", "phi.change", "phi.change_err",
                "coordination.mean", "coordination.change", "coordination.change_err", "collision_frequency.change",
                "collision_frequency.change_err", "contact_time.change", "contact_time.change_err",
                "chain_windows", "T_star.change_scatter", "D_star.change_scatter",
                "spin.slope", "spin.slope_err", "spin.excess", "spin.excess_err", "spin.excess_per_d",
                "spin.excess_per_d_err"])
    for path in sorted(glob.glob(os.path.join(a.root, "table2", "*", "k*_*", "profiles.h5"))):
        if not re.search(r"_(produce([0-9][0-9])?|extend)$", os.path.dirname(path)):  # not a folder moved aside
            continue
        if not finished(os.path.dirname(path)):  # a stopped run's profiles are its checkpoint's, part of a window
            continue
        y, t_star, d_star, prof = bulk_profiles(path, a.bulk)
        c, nu = prof["coordination"], prof["collision_frequency"]
        stage = os.path.basename(os.path.dirname(path))
        series_dir = os.path.dirname(os.path.dirname(path))
        windows, t_scatter, d_scatter = scatter(series_dir, re.match(r"k(.+?)_", stage)[1], tuple(a.bulk))
        w.writerow([os.path.basename(series_dir), stage, len(y), t_star.mean(), *line_change(y, t_star), d_star.mean(),
                    *line_change(y, d_star), prof["phi"].mean(), *line_change(y, prof["phi"]), c.mean(), *line_change(y, c),
                    *line_change(y, nu), *line_change(y, c / nu), windows,
                    *("" if x is None else x for x in (t_scatter, d_scatter)),
                    *spin_follows(y, prof["gammadot"], prof["spin_z"])])


if __name__ == "__main__":
    main()

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The spin balance of a chute, bin by bin, from profiles.h5 (spin_flux, torque: docs/outputs.md):
is the bulk's spin excess over the material rotation fed from the free surface?
In a steady flow the z-spin the particles carry up across y, J(y) = I n <u'_y omega'_z>, changes
only by the contacts' torque on them, dJ/dy = tau_z; above the bed J = 0, so
J(y) = -(integral of tau_z from y to the top), the flux the torques imply, which each bin's
measured J is checked against. J > 0 in the bulk carries the surface's faster (negative) spin
down into it. One CSV row per bin: series, y, phi, excess (Omega_z + gammadot/2), spin_flux
(J), torque (tau_z) and spin_flux_from_torque (per area and time, m = d = g = 1); bins without
material are left out.
  balance.py RUN_DIR... > spin_balance.csv"""
import csv
import os
import sys

import h5py
import numpy as np


def main():
    w = csv.writer(sys.stdout)
    w.writerow(["series", "y", "phi", "excess", "spin_flux", "torque", "spin_flux_from_torque"])
    for run in sys.argv[1:]:
        with h5py.File(os.path.join(run, "profiles.h5"), "r") as f:
            y, phi, number = f["y"][:], f["phi"][:], f["number"][:]
            excess = f["spin"][:, 2] + f["gammadot"][:] / 2
            flux, torque = f["spin_flux"][:, 2], f["torque"][:, 2]
        width = y[1] - y[0]
        filled = np.nan_to_num(number) > 0
        tau = np.where(filled, torque, 0.0)
        # J just above bin b's centre is -(sum of the torques above it); at the centre half of b's own.
        above = np.cumsum(tau[::-1])[::-1] * width
        from_torque = -(above - tau * width / 2)
        series = os.path.basename(os.path.dirname(os.path.abspath(run)))
        for b in np.flatnonzero(filled):
            w.writerow([series, y[b], repr(float(phi[b])), repr(float(excess[b])), repr(float(flux[b])),
                        repr(float(torque[b])), repr(float(from_torque[b]))])


if __name__ == "__main__":
    main()

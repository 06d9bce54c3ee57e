#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""How much of T (Eq. 5) is the bins' collective motion? T is the velocity fluctuation about the
production's mean profile, so when a whole 1 d bin moves off that profile its motion counts in T.
For each snapshot (a checkpoint of the flow at one moment), each bulk bin's mean velocity less
the profile's, squared, less its own sampling noise (the bin's velocity variance over its
particle count), is the bin's collective kinetic energy per particle; over 6 T (Eq. 5's six
degrees of freedom) it is the share of T that collective motion carries. A small box, whose
whole bed moves together, should carry more. Prints each snapshot's share and their mean.
  collective.py PROFILES.h5 CHECKPOINT.h5 ...   (the mean profile and T from the production's
                                                  profiles; bulk 5-31 d, as the campaign's)"""
import sys

import h5py
import numpy as np

BULK = (5.0, 31.0)


def share(profiles, checkpoint):
    with h5py.File(profiles, "r") as f:
        y, mean, temperature = f["y"][()], f["velocity"][()], f["T"][()]
    with h5py.File(checkpoint, "r") as f:
        x = f["reals/position"][()].reshape(-1, 3)  # older checkpoints store it flat
        v = f["reals/velocity"][()].reshape(-1, 3)
        frozen = f["integers/frozen"][()]
    top = x[frozen != 0, 1].max() + 0.5  # profile heights are above the base's top
    width = y[1] - y[0]
    flow = frozen == 0
    rows = np.floor((x[flow, 1] - top) / width).astype(int)
    v = v[flow]
    collective = thermal = 0.0
    for b in np.flatnonzero((y >= BULK[0]) & (y <= BULK[1])):
        u = v[rows == b]
        if len(u) < 5:
            continue
        off = u.mean(axis=0) - mean[b]
        collective += off @ off - u.var(axis=0, ddof=1).sum() / len(u)
        thermal += 6.0 * temperature[b]
    return collective / thermal


def main():
    shares = np.array([share(sys.argv[1], c) for c in sys.argv[2:]])
    print("share of T in the bins' collective motion, per snapshot:", " ".join(f"{s:.3f}" for s in shares))
    err = shares.std(ddof=1) / np.sqrt(len(shares)) if len(shares) > 1 else float("nan")
    print(f"mean {shares.mean():.3f} +- {err:.3f} over {len(shares)} snapshots")


if __name__ == "__main__":
    main()

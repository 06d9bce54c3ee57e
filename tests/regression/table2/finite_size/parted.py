#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Have the 2 x 2 copies of a tiled chute parted? For each flowing particle and its copy in the
next tile (run.initial tiling: id + copy x id_stride, id_stride = the saved run's particle count,
base included): the correlation of their fluctuating velocities (less the mean of their 1 d
height bin) per component, and the rms height difference to the copy against that to a random
particle. Independent copies: correlation 0 within about 1/sqrt(pairs); a height difference of a
few d says parted at the particle scale, not mixed through the bed (a random pair: the bed's
spread).
  parted.py CHECKPOINT.h5 [STRIDE]   (STRIDE: particles of one tile; default a quarter of all)"""
import sys

import h5py
import numpy as np


def main():
    with h5py.File(sys.argv[1], "r") as f:
        ids, x, v, frozen = (f[k][()] for k in ("integers/id", "reals/position", "reals/velocity", "integers/frozen"))
    order = np.argsort(ids)
    ids, x, v, frozen = ids[order], x[order], v[order], frozen[order]
    stride = int(sys.argv[2]) if len(sys.argv) > 2 else len(ids) // 4
    if not np.array_equal(ids, np.arange(len(ids))):
        sys.exit("parted.py: expected the ids 0 .. N-1 of a tiled run")
    flow = frozen == 0
    u = v.copy()
    height = np.floor(x[:, 1]).astype(int)
    for h in np.unique(height[flow]):
        m = flow & (height == h)
        u[m] -= v[m].mean(axis=0)
    a = np.arange(stride)
    a = a[flow[a] & flow[a + stride]]
    b = a + stride
    r = np.random.default_rng(1).permutation(a) + stride
    print(f"pairs {len(a)} (1/sqrt: {len(a) ** -0.5:.3f})")
    for c in range(3):
        print(f"velocity fluctuation correlation, {'xyz'[c]}: {np.corrcoef(u[a, c], u[b, c])[0, 1]:+.3f}")
    print(f"rms height difference: to the copy {np.sqrt(np.mean((x[b, 1] - x[a, 1]) ** 2)):.2f} d, "
          f"to a random particle {np.sqrt(np.mean((x[r, 1] - x[a, 1]) ** 2)):.2f} d")


if __name__ == "__main__":
    main()

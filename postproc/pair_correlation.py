#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Pairs near contact, of a chute's bulk and of a shear box, from saved states: how many there
are and how fast they enter contact.

Why: at the same φ the chute collides up to 1.4 times as often per unit strain as the shear box
(docs/reproduction.md). The collision rate is the flux of pairs through contact, per particle
n g(d+) 4π d² <max(−w_n, 0)>_d+ (Eq. 6 is its Enskog form, with a Maxwellian w_n and g(d) of
Table III): a surplus is either structural (more pairs just outside contact) or kinetic (the same
pairs approaching faster). This measures both factors on both engines the same way.

  g(r)  = pairs at separation in [r1, r2) per centre / (n (4π/3)(r2³ − r1³))
  N(ε)  = neighbours per centre at separations in [d, d + ε) (ordered pairs: one for each partner)
  flux  = Σ over those pairs of max(−w_n, 0) / ε per centre, w_n = (v_c − v_p)·r̂: pairs entering
          contact per particle per unit time as ε → 0 (whatever the velocity distribution), per
          unit strain divided by γ̇; to compare with a collision rate counted once for each partner

g(r) is not smooth at contact: in the shear box at φ = 0.56 it is about 140 within 10^-5 d of it
and 13 at 0.005–0.01 d, so the shells start at 10^-5 d and no fitted contact value is used. Pairs
at r < d (soft contacts) are in no shell: their number per centre is the coordination.

Chute: centres are the particles of the bulk slab [y1 + 1.5 d, y2 − 1.5 d] (so every shell lies in
the bulk), neighbours any particle, the base's included; n is the bulk's number density; x and z
are periodic; γ̇ is the slope of a line through the centres' u_x(y). Shear box: every particle is
a centre, n = N/L³, the y faces are Lees–Edwards (the image above shifted by δ = γ̇ L t and moving
at +γ̇L, lees_edwards.hpp), and each particle is first brought to the box's time (the engine moves
particles lazily: r + (t − t_own) v).

Usage: pair_correlation.py (--chute | --box) FILE... [--label L] [--bulk Y1 Y2] [--profile OUT.csv]
  FILE: a chute's checkpoint.h5 or snapshots.h5 (each saved step a state), or a shear box's
  checkpoint.h5; the states are one run, its errors the scatter between them. Prints one CSV row:
  φ, N(ε) and the flux per unit strain for each ε of NEAR, <n_x n_y> of the pairs within 10^-4 d,
  and the pairs closer than d per centre."""
import argparse
import csv
import math
import os
import sys
import tomllib

import h5py
import numpy as np
from scipy.spatial import cKDTree

DIAMETER = 1.0
# d + ε, ε from 10^-5 d to 0.5 d; the first shell starts 10^-9 d inside contact, where a hard pair
# colliding at the saved time sits by rounding
GAPS = np.array([-1e-9, 1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 0.01, 0.02, 0.03, 0.05, 0.1,
                 0.2, 0.3, 0.5])
EDGES = DIAMETER + GAPS
NEAR = (2e-5, 1e-4, 1e-3)  # the ε of the summary; by 2e-5 the flux is the counted rate in most runs, not yet
#                            where soft pairs re-collide from gaps below 1e-5 (contact_flux/README.md)
FLUX_GAPS = tuple(float(g) for g in GAPS if 0.0 < g <= 0.01)  # the shells the flux is summed over
FAR = 1.0e4  # the non-periodic y direction, as a box side no pair can reach across


class Neighbours:
    """Centres and the points around them in one box (minimum image in each periodic direction of
    box, FAR for none), their k-d trees built once for the shell counts and the approach sums."""

    def __init__(self, centres, points, box):
        shift = np.where(box >= FAR, 0.5 * FAR, 0.0)  # cKDTree wants coordinates in [0, box)
        self.box = box
        self.c, self.p = np.mod(centres + shift, box), np.mod(points + shift, box)
        self.c_tree, self.p_tree = cKDTree(self.c, boxsize=box), cKDTree(self.p, boxsize=box)

    def shell_counts(self, edges):
        """Ordered pairs (centre, point) per shell [edges[i], edges[i+1]); edges start above 0."""
        # Cumulative counts (distance <= edge); a centre's own zero distance is in each and cancels.
        return np.diff(self.c_tree.count_neighbors(self.p_tree, edges).astype(float))

    def approach(self, centre_v, point_v, gaps=FLUX_GAPS):
        """Per ε of gaps, sums over ordered pairs at separations in [d, d + ε): of the approach
        speed max(−w_n, 0), w_n = (v_c − v_p)·n, and of n_x n_y, n = (r_c − r_p)/|r_c − r_p|."""
        pairs = self.c_tree.sparse_distance_matrix(self.p_tree, DIAMETER + max(gaps), output_type="ndarray")
        i, j, r = pairs["i"], pairs["j"], pairs["v"]
        outside = r >= EDGES[0]  # not a centre with itself, nor a soft pair in contact
        i, j, r = i[outside], j[outside], r[outside]
        dr = self.c[i] - self.p[j]
        dr -= self.box * np.round(dr / self.box)
        speed = np.maximum(-np.einsum("ij,ij->i", centre_v[i] - point_v[j], dr) / r, 0.0)
        lean = dr[:, 0] * dr[:, 1] / r**2
        return ({gap: float(speed[r < DIAMETER + gap].sum()) for gap in gaps},
                {gap: float(lean[r < DIAMETER + gap].sum()) for gap in gaps})


class State:
    """The shell counts of one saved state: per centre, and the number density they are over."""

    def __init__(self, counts, centres, density, touching, approach, shear_rate):
        self.counts, self.centres, self.density, self.touching = counts, centres, density, touching
        (self.inflow, self.lean_sum), self.shear_rate = approach, shear_rate

    @property
    def phi(self):
        return self.density * math.pi / 6.0 * DIAMETER ** 3

    def g(self, edges=EDGES):
        return self.counts / (self.centres * self.density * 4.0 * math.pi / 3.0 * np.diff(edges ** 3))

    def near(self, gap, edges=EDGES):
        """N(ε): neighbours per centre at separations in [d, d + ε) (ε = gap, one of GAPS)."""
        upto = np.flatnonzero(np.isclose(edges[1:], DIAMETER + gap, rtol=0.0, atol=1e-12))
        if upto.size == 0:
            raise ValueError(f"no shell ends at d + {gap}")
        return self.counts[: upto[0] + 1].sum() / self.centres

    def collisions_per_strain(self, gap):
        """Pairs entering contact per centre per unit strain, as the flux through the shell
        [d, d + ε): Σ max(−w_n, 0) / ε (exact as ε → 0, whatever the velocity distribution; ε one
        of FLUX_GAPS)."""
        return self.inflow[float(gap)] / (gap * self.centres * self.shear_rate)

    def lean(self, gap):
        """<n_x n_y> of the pairs within ε of contact: negative along the compressive axis."""
        return self.lean_sum[float(gap)] / (self.near(gap) * self.centres)

    def below_d(self):
        """Pairs closer than d per centre: the coordination of a soft bed, 0 for hard spheres."""
        return self.touching / self.centres


def chute_state(position, velocity, box_x, box_z, bulk, edges=EDGES):
    """One chute state (positions (N, 3), y the height above the base's top), centres in the bulk; its
    shear rate is the slope of a line through the centres' u_x(y)."""
    y1, y2 = bulk
    y = position[:, 1]
    density = np.count_nonzero((y >= y1) & (y < y2)) / (box_x * box_z * (y2 - y1))
    inner = (y >= y1 + edges[-1]) & (y < y2 - edges[-1])
    if not inner.any():
        raise ValueError(f"the bulk [{y1}, {y2}] is thinner than two shells of {edges[-1]}")
    box = np.array([box_x, FAR, box_z])
    near = Neighbours(position[inner], position, box)
    counts = near.shell_counts(np.concatenate([[0.5 * DIAMETER], edges]))
    pairs = near.approach(velocity[inner], velocity)
    shear_rate = np.polyfit(y[inner], velocity[inner, 0], 1)[0]
    return State(counts[1:], inner.sum(), density, counts[0], pairs, shear_rate)


def at_time(position, own_time, velocity, time, length, shift):
    """Lazily moved particles brought to the box's time and into the box (Lees–Edwards in y)."""
    r = position + (time - own_time)[:, None] * velocity
    crossings = np.floor(r[:, 1] / length)
    r[:, 1] -= crossings * length
    r[:, 0] -= crossings * shift
    r[:, [0, 2]] = np.mod(r[:, [0, 2]], length)
    return r


def box_state(position, length, shift, velocity=None, shear_rate=1.0, edges=EDGES):
    """One shear-box state: positions in [0, L)³ at one time, the image above shifted by +shift
    in x and moving at +γ̇L, the image below by −shift at −γ̇L (lees_edwards.hpp's minimum image)."""
    if velocity is None:
        velocity = np.zeros_like(position)
    reach = edges[-1]
    top, bottom = position[:, 1] >= length - reach, position[:, 1] < reach
    slide = np.array([shift, length, 0.0])
    jump = np.array([shear_rate * length, 0.0, 0.0])
    points = np.concatenate([position, position[top] - slide, position[bottom] + slide])
    point_v = np.concatenate([velocity, velocity[top] - jump, velocity[bottom] + jump])
    points[:, [0, 2]] = np.mod(points[:, [0, 2]], length)
    box = np.array([length, FAR, length])
    near = Neighbours(position, points, box)
    counts = near.shell_counts(np.concatenate([[0.5 * DIAMETER], edges]))
    pairs = near.approach(velocity, point_v)
    return State(counts[1:], len(position), len(position) / length ** 3, counts[0], pairs, shear_rate)


def read_chute(path, bulk):
    """The states of a chute checkpoint.h5 or snapshots.h5, heights from the base's top (the
    highest frozen centre + d/2, where profiles.h5's y and diagnostics.bulk start)."""
    with h5py.File(path, "r") as f:
        if "snapshots" in f:
            box_x, box_z = f.attrs["box_x"], f.attrs["box_z"]
            groups = [f["snapshots"][s] for s in sorted(f["snapshots"], key=int)]
            if any(np.any(g["diameter"][...] != DIAMETER) for g in groups):
                raise ValueError(f"{path}: not monodisperse spheres of diameter {DIAMETER}")
            saved = [(g["position"][...], g["velocity"][...], g["frozen"][...] != 0) for g in groups]
        else:
            box_x, box_z = f["reals/box"][0], f["reals/box"][1]  # (lx, lz, y_lo)
            saved = [(f["reals/position"][...], f["reals/velocity"][...], f["integers/frozen"][...] != 0)]
    states = []
    for r, v, frozen in saved:
        r = r.copy()
        r[:, 1] -= r[frozen, 1].max() + 0.5 * DIAMETER
        states.append(chute_state(r, v, float(box_x), float(box_z), bulk))
    return states


def read_box(path):
    """The state of a shear-box checkpoint.h5."""
    with h5py.File(path, "r") as f:
        reals = f["reals"]
        length, time = float(reals["box_length"][0]), float(reals["time"][0])
        rate = shear_rate(f["attributes"].attrs["scene"])
        v = reals["velocity"][...]
        r = at_time(reals["position"][...], reals["own_time"][...], v, time, length, rate * length * time)
    return box_state(r, length, rate * length * time, v, rate)


def shear_rate(scene):
    """shear_box.shear_rate of a scene's TOML text (1, its default, where it is not given)."""
    text = scene.decode() if isinstance(scene, bytes) else str(scene)
    return float(tomllib.loads(text).get("shear_box", {}).get("shear_rate", 1.0))


def mean_err(values):
    """Mean and standard error over states (nan error for one state)."""
    v = np.asarray(values, dtype=float)
    err = v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else math.nan
    return v.mean(), err


def g_profile(states, edges=EDGES):
    """(r_lo, r_hi, g, its error) of every shell, over the states."""
    gs = np.array([s.g(edges) for s in states])
    return [(lo, hi, *mean_err(column)) for lo, hi, column in zip(edges[:-1], edges[1:], gs.T)]


def summary(label, kind, states):
    row = {"run": label, "kind": kind, "states": len(states)}
    row["phi"], row["phi.err"] = mean_err([s.phi for s in states])
    for gap in NEAR:
        row[f"near_{gap:g}"], row[f"near_{gap:g}.err"] = mean_err([s.near(gap) for s in states])
    for gap in NEAR:
        row[f"rate_{gap:g}"], row[f"rate_{gap:g}.err"] = mean_err([s.collisions_per_strain(gap) for s in states])
    row["lean_0.0001"], row["lean_0.0001.err"] = mean_err([s.lean(1e-4) for s in states])
    row["below_d"], row["below_d.err"] = mean_err([s.below_d() for s in states])
    return row


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    kind = ap.add_mutually_exclusive_group(required=True)
    kind.add_argument("--chute", nargs="+")
    kind.add_argument("--box", nargs="+")
    ap.add_argument("--bulk", nargs=2, type=float, default=[5.0, 31.0])
    ap.add_argument("--label")
    ap.add_argument("--profile", help="also write g(r) of every shell, appended to this CSV")
    args = ap.parse_args(argv)
    files = args.chute or args.box
    states = [s for path in args.chute for s in read_chute(path, args.bulk)] if args.chute else \
        [read_box(path) for path in args.box]
    label, kind = args.label or files[0], "chute" if args.chute else "box"
    row = summary(label, kind, states)
    out = csv.DictWriter(sys.stdout, fieldnames=list(row), lineterminator="\n")
    out.writeheader()
    out.writerow({k: (f"{v:.5g}" if isinstance(v, float) else v) for k, v in row.items()})
    if args.profile:
        fresh = not os.path.exists(args.profile)
        with open(args.profile, "a", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            if fresh:
                w.writerow(["run", "kind", "r_lo", "r_hi", "g", "g.err"])
            for lo, hi, g, e in g_profile(states):
                w.writerow([label, kind, f"{lo:.5f}", f"{hi:.5f}", f"{g:.5g}", f"{e:.3g}"])


if __name__ == "__main__":
    main(sys.argv[1:])

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""postproc/pair_correlation.py on cases with a known answer: a lattice's 12 nearest neighbours
(chute slab and Lees–Edwards box), g = 1 of uniform points within its Poisson error, a pair that
meets only across the sliding face, the ideal gas's collision rate as the flux of pairs through
contact, lazily moved particles brought to one time, and, given the
bagnold binary, a real hard-sphere shear box with no pair closer than d (one with the slide left
out has some: the check can fail)."""
import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "postproc"))
import pair_correlation as pc  # noqa: E402

BAGNOLD = sys.argv.pop(1) if len(sys.argv) > 1 else None
NN = 1.00005  # nearest-neighbour distance, inside the first shell [d, d + 1e-4)


def fcc(cells, a):
    """An FCC lattice of cells³ conventional cubes of side a, in [0, cells a)³."""
    basis = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    grid = np.array([[i, j, k] for i in range(cells) for j in range(cells) for k in range(cells)])
    return ((grid[:, None, :] + basis[None, :, :]).reshape(-1, 3) + 0.25) * a


class Lattice(unittest.TestCase):
    a = NN * math.sqrt(2.0)

    def test_chute_slab_counts_twelve_neighbours(self):
        r = fcc(8, self.a)
        side = 8 * self.a
        state = pc.chute_state(r, np.zeros_like(r), side, side, (2.0 * self.a, 6.0 * self.a))  # between planes
        self.assertEqual(state.near(1e-3), 12.0)
        self.assertEqual(state.below_d(), 0.0)
        self.assertAlmostEqual(state.lean(1e-3), 0.0, delta=1e-12)  # FCC's 12 neighbours: symmetric
        self.assertAlmostEqual(state.phi, math.pi / (3 * math.sqrt(2)) / NN ** 3, delta=1e-9)

    def test_box_with_a_slide_of_whole_cells_counts_twelve(self):
        r = fcc(6, self.a)
        state = pc.box_state(r, 6 * self.a, shift=2 * self.a)
        self.assertEqual(state.near(1e-3), 12.0)
        self.assertAlmostEqual(state.phi, math.pi / (3 * math.sqrt(2)) / NN ** 3, delta=1e-9)

    def test_box_with_half_a_cell_of_slide_breaks_the_faces(self):
        r = fcc(6, self.a)
        state = pc.box_state(r, 6 * self.a, shift=0.5 * self.a)
        self.assertLess(state.near(1e-3), 12.0)


class UniformPoints(unittest.TestCase):
    """An ideal gas has g = 1 everywhere: the normalisation, the slab's density and the faces."""

    def check_flat(self, state, edges=pc.EDGES):
        g = state.g()
        expected = state.centres * state.density * 4.0 * math.pi / 3.0 * np.diff(edges ** 3)
        wide = expected > 400  # the shells with enough pairs to test
        self.assertGreater(wide.sum(), 4)
        z = (g[wide] - 1.0) * np.sqrt(expected[wide])  # ordered pairs: Poisson-like in counts
        self.assertLess(np.abs(z).max(), 5.0, f"g = {g[wide]}")

    def test_box(self):
        rng = np.random.default_rng(7)
        length = 24.0
        self.check_flat(pc.box_state(rng.uniform(0, length, (15000, 3)), length, shift=3.7))

    def test_chute_slab(self):
        rng = np.random.default_rng(8)
        r = rng.uniform(0, 1, (15000, 3)) * [30.0, 20.0, 25.0]
        self.check_flat(pc.chute_state(r, np.zeros_like(r), 30.0, 25.0, (2.0, 18.0)))

    def test_flux_through_contact_is_the_ideal_gas_collision_rate(self):
        """Uncorrelated positions, Maxwellian velocities of temperature T about a shear γ̇ (the
        images moving at ±γ̇L): pairs enter contact at 24 φ √(T/π)/d per particle (Eq. 6 with
        g = 1), whatever the shell's width; the shear adds (γ̇d)²/(60 T) = 0.3 % here."""
        length, n, temperature, rate = 24.0, 15000, 0.2, 0.2
        for seed in (9, 10, 11):
            rng = np.random.default_rng(seed)
            r = rng.uniform(0, length, (n, 3))
            v = rng.normal(0.0, math.sqrt(temperature), (n, 3))
            v[:, 0] += rate * (r[:, 1] - 0.5 * length)
            state = pc.box_state(r, length, 0.0, v, shear_rate=rate)  # at t = 0: no slide yet
            expected = 24.0 * state.phi * math.sqrt(temperature / math.pi) / rate
            # 4 sigma: each unordered pair twice, its approach speed 0 half the time, half-normal
            # otherwise (relative variance of the sum 2π/pairs)
            pairs = state.near(1e-2) * n
            self.assertAlmostEqual(state.collisions_per_strain(1e-2) / expected, 1.0,
                                   delta=4.0 * math.sqrt(2.0 * math.pi / pairs))
            # Without the mean shear in the velocities the images' jump of γ̇L is unmatched: the
            # pairs across the y faces (2 % of them) approach faster, by as much as the same
            # positions tell (a paired difference, free of the positions' noise).
            v[:, 0] -= rate * (r[:, 1] - 0.5 * length)
            wrong = pc.box_state(r, length, 0.0, v, shear_rate=rate)
            self.assertGreater((wrong.collisions_per_strain(1e-2) - state.collisions_per_strain(1e-2)) / expected, 0.02)


class LeesEdwards(unittest.TestCase):
    length = 6.0

    def test_pair_across_the_sliding_face(self):
        shift = 2.5  # the image above moved +2.5 in x: the top particle's image below is at x − 2.5
        r = np.array([[1.0, 0.3, 2.0], [1.0 + shift, self.length - 0.5, 2.0]])
        self.assertEqual(pc.box_state(r, self.length, shift).below_d(), 1.0)  # 0.8 apart
        touching = np.array([[1.0, 0.3, 2.0], [1.0 + shift - 0.7072, self.length - 0.4072, 2.0]])  # 1.0001 apart, at 45°
        self.assertAlmostEqual(pc.box_state(touching, self.length, shift).lean(1e-2), 0.5, delta=1e-9)
        self.assertEqual(pc.box_state(r, self.length, 0.0).below_d(), 0.0)

    def test_particles_brought_to_the_box_time(self):
        r = np.array([[1.0, self.length - 0.1, 2.0], [3.0, 2.0, 5.9]])
        v = np.array([[0.0, 0.4, 0.0], [0.0, 0.0, 0.4]])
        moved = pc.at_time(r, np.array([9.5, 9.0]), v, 10.0, self.length, shift=2.5)
        np.testing.assert_allclose(moved[0], [1.0 - 2.5 + self.length, 0.1, 2.0], atol=1e-12)  # crossed the top
        np.testing.assert_allclose(moved[1], [3.0, 2.0, 0.3], atol=1e-12)  # crossed z's face

    def test_shear_rate_read_from_the_scene(self):
        self.assertEqual(pc.shear_rate("[shear_box]\nphi = 0.5\nshear_rate = 2.5 # 1/s\n"), 2.5)
        self.assertEqual(pc.shear_rate("[chute]\nshear_rate = 3\n[shear_box]\nphi = 0.5\n"), 1.0)


@unittest.skipIf(BAGNOLD is None, "needs the bagnold binary as the first argument")
class RealShearBox(unittest.TestCase):
    def test_hard_spheres_never_closer_than_d(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "box")
            scene = os.path.join(HERE, "..", "..", "input", "shear_box.toml")
            subprocess.run([BAGNOLD, "run", scene, "--out", out, "--set", "shear_box.phi=0.55",
                            "--set", "shear_box.collisions_per_particle=300",
                            "--set", "shear_box.equilibrate_collisions_per_particle=300"],
                           check=True, capture_output=True)
            path = os.path.join(out, "checkpoint.h5")
            state = pc.read_box(path)
            self.assertEqual(state.below_d(), 0.0)
            self.assertGreater(state.near(0.01), 0.5)  # a dense fluid: pairs near contact
            self.assertAlmostEqual(state.phi, 0.55, delta=1e-9)
            # The same state without the slide: pairs across the y faces overlap.
            import h5py
            with h5py.File(path, "r") as f:
                reals = f["reals"]
                length, time = float(reals["box_length"][0]), float(reals["time"][0])
                r = pc.at_time(reals["position"][...], reals["own_time"][...], reals["velocity"][...],
                               time, length, 0.0)
            self.assertGreater(pc.box_state(r, length, 0.0).below_d(), 0.0)


if __name__ == "__main__":
    unittest.main()

# SPDX-License-Identifier: MIT
"""postproc/theory.py against the paper's Tables I, III, IV and the properties Eqs. 7-10 state."""
import math
import os
import sys
import unittest

import numpy as np
from scipy.integrate import quad

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "postproc"))
import theory  # noqa: E402


class ReferenceLines(unittest.TestCase):
    def test_linear_reference_stiffness(self):
        # k_n = 0.5e6 N/m, rho = 2500 kg/m^3, g = 10: 3.82e7 (1 mm), 3.82e9 (100 um), to 0.1 %.
        self.assertAlmostEqual(theory.scaled_spring_constant(0.5e6, 2500, 1e-3) / 3.82e7, 1, delta=1e-3)
        self.assertAlmostEqual(theory.scaled_spring_constant(0.5e6, 2500, 1e-4) / 3.82e9, 1, delta=1e-3)

    def test_hertz_reference_modulus(self):
        self.assertAlmostEqual(theory.scaled_young_modulus(0.5e11, 2500, 1e-3) / 3.82e9, 1, delta=1e-3)
        self.assertAlmostEqual(theory.scaled_young_modulus(0.5e11, 2500, 1e-4) / 3.82e10, 1, delta=1e-3)

    def test_named_constants(self):
        self.assertEqual(sorted(theory.K_N_REFERENCE.values()), [3.82e7, 3.82e9])
        self.assertEqual(sorted(theory.E_REFERENCE.values()), [3.82e9, 3.82e10])
        self.assertEqual(theory.TABLE_I["sand"], (6.87, 9.55))


class CollisionFrequency(unittest.TestCase):
    def test_table_iii_by_hand(self):
        # nu/gamma_dot = nu0/(phi_ad - phi)^a, worked by hand, to 1e-3 relative.
        cases = [(0.8, 0.50, 0.670 / 0.085**1.65, 39.13),   # PARAMETERS.md: Eq. 6 gives 39.1
                 (0.9, 0.55, 2.188 / 0.052**1.28, 96.29),
                 (0.7, 0.56, 0.641 / 0.023**1.74, 454.4),
                 (0.6, 0.40, 0.492 / 0.182**1.88, 12.11)]
        for e_n, phi, exact, rounded in cases:
            got = float(theory.collision_frequency(phi, e_n))
            self.assertAlmostEqual(got / exact, 1.0, delta=1e-12)
            self.assertAlmostEqual(got / rounded, 1.0, delta=1e-3)

    def test_per_particle_is_twice(self):
        self.assertAlmostEqual(float(theory.collision_frequency_per_particle(0.5, 0.8)), 78.2, delta=0.1)

    def test_nan_at_and_beyond_arrest(self):
        v = theory.collision_frequency(np.array([0.585, 0.60, 0.58]), 0.8)
        self.assertTrue(np.isnan(v[0]) and np.isnan(v[1]) and np.isfinite(v[2]))

    def test_unknown_restitution(self):
        with self.assertRaises(KeyError):
            theory.collision_frequency(0.5, 0.5)


class AlphaCubic(unittest.TestCase):
    def test_end_points(self):
        # s = 0 at phi = phi_ad: alpha = C0 exactly.
        for e_n, (c0, *_), in theory.TABLE_IV.items():
            phi_ad = theory.TABLE_III[e_n][0]
            self.assertAlmostEqual(float(theory.alpha_cubic(phi_ad, e_n)), c0, delta=1e-12)
        # phi = 0.52, e_n = 0.8: s = 1 - 0.52/0.585 = 0.111111; by hand 1.44332 (1e-4).
        s = 1 - 0.52 / 0.585
        hand = 1.67016 - 1.9478 * s - 6.44372 * s**2 + 50.4024 * s**3
        self.assertAlmostEqual(float(theory.alpha_cubic(0.52, 0.8)), hand, delta=1e-12)
        self.assertAlmostEqual(hand, 1.44332, delta=1e-4)
        # e_n = 0.6 at 0.52: s = 0.106529, by hand 3.31352 (1e-4).
        self.assertAlmostEqual(float(theory.alpha_cubic(0.52, 0.6)), 3.31352, delta=1e-4)

    def test_out_of_range_raises(self):
        for phi in (0.51, 0.5831):
            with self.assertRaises(ValueError):
                theory.alpha_cubic(phi, 0.7)
        self.assertTrue(np.isfinite(theory.alpha_cubic(0.50, 0.7, extrapolate=True)))

    def test_no_e_09_row(self):
        with self.assertRaises(KeyError):
            theory.alpha_cubic(0.55, 0.9)

    def test_alpha_log(self):
        self.assertAlmostEqual(float(theory.alpha_log(0.5, -1.0, 2.0, 0.5 + math.e**-1)), 3.0, delta=1e-12)


class RelativeVelocityDistribution(unittest.TestCase):
    def test_composite_weight(self):
        self.assertAlmostEqual(float(theory.composite_weight(0.7)), 0.75, delta=1e-12)
        self.assertAlmostEqual(float(theory.composite_weight(0.8)), 0.5, delta=1e-12)
        self.assertAlmostEqual(float(theory.composite_weight(0.6)), 1.0, delta=1e-12)
        self.assertAlmostEqual(float(theory.composite_weight(0.5)), 1.0, delta=1e-12)
        self.assertAlmostEqual(float(theory.composite_weight(1.0)), 0.0, delta=1e-12)

    def test_t_wn(self):
        self.assertAlmostEqual(float(theory.t_wn(1.5)), 3 / 2.25, delta=1e-14)
        self.assertAlmostEqual(float(theory.t_wn(math.sqrt(1.5))), 2.0, delta=1e-14)  # elastic: 2T

    def test_normalisation(self):
        for e_n in (0.6, 0.7, 0.8):
            alpha = float(theory.alpha_cubic(0.56, e_n))
            half, _ = quad(lambda w: float(theory.wn_distribution(w, alpha, e_n)), 0, np.inf)
            self.assertAlmostEqual(half, 1 / (1 + 1 / e_n), delta=1e-8)
            unit, _ = quad(lambda w: float(theory.wn_distribution(w, alpha, e_n, unit_area=True)), 0, np.inf)
            self.assertAlmostEqual(unit, 1.0, delta=1e-8)
        self.assertEqual(float(theory.wn_distribution(-0.1, 1.5, 0.8)), 0.0)

    def test_moments_return_alpha_and_t_wn(self):
        # Eqs. 8, 9: for any C, int w^3 f / int w f = 6/alpha^2 = 2 T_wn (both parts share it).
        for c in (0.0, 0.3, 1.0):
            f = lambda w, k: w**k * float(theory.wn_distribution(w, 1.6, 0.8, c=c))  # noqa: E731
            ratio = quad(f, 0, np.inf, args=(3,))[0] / quad(f, 0, np.inf, args=(1,))[0]
            self.assertAlmostEqual(ratio, 6 / 1.6**2, delta=1e-8)
            self.assertAlmostEqual(ratio / 2, float(theory.t_wn(1.6)), delta=1e-8)

    def test_histogram_moments(self):
        edges = np.linspace(0, 30, 30001)
        w = 0.5 * (edges[1:] + edges[:-1])
        f = theory.wn_distribution(w, 1.8, 0.7, unit_area=True)
        self.assertAlmostEqual(theory.alpha_from_distribution(edges, f), 1.8, delta=1e-4)
        self.assertAlmostEqual(theory.t_wn_from_distribution(edges, f), 3 / 1.8**2, delta=1e-4)

    def test_composite_weight_from_a_histogram(self):
        # On the histograms the engines write (80 bins to w = 8 sqrt(T)): C comes back within
        # 0.005 (0.0016 at most, measured), for C = 0, 0.4, 1 and alpha = 1.7, 2.0.
        edges = np.linspace(0, 8, 81)
        w = 0.5 * (edges[1:] + edges[:-1])
        for alpha in (1.7, 2.0):
            for c in (0.0, 0.4, 1.0):
                f = theory.wn_distribution(w, alpha, 0.8, c=c, unit_area=True)
                self.assertAlmostEqual(theory.composite_weight_from_distribution(edges, f), c, delta=0.005)

    def test_fig18_axis(self):
        # The elastic pair f (half-Gaussian of variance 2 in w/sqrt(T)) is Fig. 18's Gaussian.
        w = np.linspace(0.05, 6, 50)
        x, fx = theory.to_fig18_axis(w, theory.wn_distribution(w, math.sqrt(1.5), 1.0, unit_area=True))
        self.assertLess(np.max(np.abs(fx - theory.elastic_gaussian_fig18(x))), 1e-12)
        self.assertAlmostEqual(quad(lambda v: float(theory.elastic_gaussian_fig18(v)), 0, np.inf)[0], 1, delta=1e-9)


class BagnoldAndScalings(unittest.TestCase):
    def test_eq12(self):
        self.assertAlmostEqual(float(theory.bagnold_coefficient(8.0, 2.0)), 2.0, delta=1e-14)
        self.assertAlmostEqual(float(theory.bagnold_coefficient(8.0, 2.0, d=2.0)), 1.0, delta=1e-14)

    def test_scalings(self):
        self.assertAlmostEqual(float(theory.scaled_temperature(0.5, 0.5)), 2.0, delta=1e-14)
        self.assertAlmostEqual(float(theory.scaled_dissipation(8.0, 4.0)), 1.0, delta=1e-14)
        self.assertAlmostEqual(theory.conduction_length(0.75), 2.0, delta=1e-14)


if __name__ == "__main__":
    unittest.main()

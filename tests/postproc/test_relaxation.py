#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""postproc/relaxation.py: the exponential fit finds a known end point and time from noisy
segment means, with an error that covers the truth, and Fig. 21 draws a continuation table."""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "postproc"))
import relaxation  # noqa: E402

PHI_INF, DPHI, TAU, NOISE = 0.535, 0.025, 400.0, 0.0008


def write_segments(path, seed, segments=14, length=50.0):
    rng = np.random.default_rng(seed)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["series", "k_n", "segment", "t_start", "t_end", "phi", "phi.err"])
        for s in range(segments):
            t0, t1 = s * length, (s + 1) * length
            phi = PHI_INF + DPHI * np.exp(-(t0 + t1) / 2 / TAU) + rng.normal(0.0, NOISE)
            w.writerow(["linear_frictionless_e0.8_theta24", "2e8", f"seg{s:02d}", t0, t1, phi, NOISE])


class Fit(unittest.TestCase):
    def test_recovers_the_end_point_and_time_within_their_errors(self):
        with tempfile.TemporaryDirectory() as tmp:
            misses = 0
            for seed in range(20):
                path = os.path.join(tmp, f"r{seed}.csv")
                write_segments(path, seed)
                f = relaxation.fit(relaxation.read_segments(path), "phi")
                self.assertLess(f["x_inf_err"], 0.01)
                misses += abs(f["x_inf"] - PHI_INF) > 2.0 * f["x_inf_err"]
                self.assertLess(abs(f["tau"] - TAU), 4.0 * f["tau_err"], seed)
            self.assertLessEqual(misses, 3)  # 2 sigma: about 1 in 20 outside

    def test_a_late_start_leaves_out_the_early_segments(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "r.csv")
            write_segments(path, 1)
            rows = relaxation.read_segments(path, start=200.0)
            self.assertEqual(len(rows), 10)
            self.assertEqual(relaxation.mid_times(rows)[0], 225.0)


class Figure(unittest.TestCase):
    def test_fig21_draws_the_continuation(self):
        with tempfile.TemporaryDirectory() as tmp:
            segments = os.path.join(tmp, "long_relax.csv")
            write_segments(segments, 2)
            table = os.path.join(tmp, "table.csv")
            with open(table, "w") as f:
                f.write("run,engine\n")
            out = os.path.join(tmp, "figs")
            r = subprocess.run([sys.executable, os.path.join(HERE, "..", "..", "postproc", "figures.py"), table,
                                "--out", out, "--relaxation", segments], capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertTrue(os.path.isfile(os.path.join(out, "fig21_phi_tan_theta.png")), r.stdout)


if __name__ == "__main__":
    unittest.main()

# SPDX-License-Identifier: MIT
"""postproc/speed_accuracy.py on a made-up scan with known answers (synthetic_scan.py)."""
import csv
import math
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "postproc"))
sys.path.insert(0, HERE)
import speed_accuracy  # noqa: E402
import synthetic_scan  # noqa: E402


class SpeedAccuracy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.root = os.path.join(cls.tmp.name, "scan")
        synthetic_scan.write(cls.root)
        cls.out = os.path.join(cls.tmp.name, "out")
        assert speed_accuracy.main([cls.root, "--out", cls.out, "--tolerance", "0.05"]) == 0
        with open(os.path.join(cls.out, "speed_accuracy.csv")) as f:
            lines = f.read().splitlines()
        cls.about = [l for l in lines if l.startswith("#")]
        cls.rows = {(float(r["k_n"]), float(r["dt_factor"])): r
                    for r in csv.DictReader(l for l in lines if not l.startswith("#"))}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_reference_is_the_stiffest_finest_steady_run(self):
        self.assertIn("# reference: k_n=2e+08 dt_factor=0.01", self.about)
        self.assertEqual(float(self.rows[(2e8, 0.01)]["phi_dev"]), 0.0)

    def test_deviation_and_its_error(self):
        x_ref = 0.57 * (1 + synthetic_scan.A / 2e8)
        x = 0.57 * (1 + synthetic_scan.A / 2e5)
        row = self.rows[(2e5, 0.1)]
        self.assertAlmostEqual(float(row["phi_dev"]), x / x_ref - 1, places=5)
        self.assertAlmostEqual(float(row["phi_dev_err"]), math.hypot(0.0057 / x_ref, x * 0.0057 / x_ref ** 2),
                               places=5)

    def test_cost_per_particle_and_time(self):
        for (k, f), row in self.rows.items():
            if row["status"] != "blow_up":
                self.assertAlmostEqual(float(row["cost"]) / synthetic_scan.cost(k, f), 1.0, places=4)
        self.assertEqual(self.rows[(2e5, 0.5)]["cost"], "nan")

    def test_status_and_markers(self):
        self.assertEqual(self.rows[(2e5, 0.5)]["status"], "blow_up")
        self.assertEqual(self.rows[(2e6, 0.3)]["status"], "unknown")
        self.assertAlmostEqual(float(self.rows[(2e6, 0.4)]["restitution_error"]), -0.09)
        self.assertAlmostEqual(float(self.rows[(2e5, 0.1)]["z3plus"]), 0.3)

    def test_cheapest_within_tolerance(self):
        rows = [{key: v if key == "status" else float(v) for key, v in r.items()} for r in self.rows.values()]
        # 2e5 is 8 % off: out. 2e6 at 0.3, 0.4 and 0.5 would be cheaper than anything else, but 0.3 is
        # not steady and 0.4 and 0.5 bias e_n beyond 5 %; its usable 0.1 costs more than 2e7 at 0.4.
        best = speed_accuracy.cheapest(rows, "phi", 0.05)
        self.assertEqual((best["k_n"], best["dt_factor"]), (2e7, 0.4))
        # At 10 % tolerance 2e5 qualifies: its cheapest usable step is 0.4 (0.5 blew up).
        best = speed_accuracy.cheapest(rows, "phi", 0.10)
        self.assertEqual((best["k_n"], best["dt_factor"]), (2e5, 0.4))
        self.assertIsNone(speed_accuracy.cheapest(rows, "phi", 1e-5))

    def test_chart_written(self):
        self.assertGreater(os.path.getsize(os.path.join(self.out, "speed_accuracy.png")), 10000)


if __name__ == "__main__":
    unittest.main()

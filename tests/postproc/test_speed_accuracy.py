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

    def test_reference_is_the_limit_of_the_finest_steady_runs(self):
        ref = next(l for l in self.about if l.startswith("# reference:"))
        self.assertIn("limit k_n -> inf", ref)
        self.assertIn("2e+08 (dt_factor 0.01)", ref)  # (2e8, 0.005) is not steady
        limits = {l.split(":")[0][len("# limit "):]: l.split(":", 1)[1] for l in self.about if l.startswith("# limit ")}
        x_inf, err = (float(v) for v in limits["phi"].split(";")[0].split(",")[0].split("±"))
        self.assertAlmostEqual(x_inf, 0.57, places=6)  # the points lie on the fitted line
        self.assertLess(err, 0.0057)
        self.assertTrue(limits["phi"].endswith("deviation relative"))
        self.assertTrue(limits["coordination"].endswith("deviation absolute"))

    def test_no_run_is_the_reference(self):
        # The stiffest run is one more point, 0.00253 from the limit.
        self.assertAlmostEqual(float(self.rows[(2e8, 0.01)]["phi_dev"]), 0.08 / math.sqrt(1000), places=5)

    def test_deviation_and_its_error(self):
        row = self.rows[(2e5, 0.1)]
        self.assertAlmostEqual(float(row["phi_dev"]), 0.08, places=5)
        x = 0.57 * 1.08
        self.assertGreater(float(row["phi_dev_err"]), 0.0057 / 0.57)
        self.assertLess(float(row["phi_dev_err"]), math.hypot(0.0057 / 0.57, x * 0.0057 / 0.57 ** 2))

    def test_absolute_deviation_where_the_limit_is_zero(self):
        self.assertAlmostEqual(float(self.rows[(2e8, 0.01)]["coordination_dev"]), 0.2, places=4)
        self.assertAlmostEqual(float(self.rows[(2e6, 0.1)]["coordination_dev"]), 2.0, places=3)

    def test_fewer_than_three_steady_stiffnesses_fall_back_to_the_stiffest_run(self):
        rows = speed_accuracy.collect(self.root, None, None)
        soft = [r for r in rows if r["k_n"] <= 2e6]
        ref = speed_accuracy.pick_reference(soft)
        self.assertIn("k_n=2e+06 dt_factor=0.005", ref["how"])
        self.assertEqual(ref["fits"], {})
        self.assertAlmostEqual(ref["values"]["phi"][0], 0.57 * (1 + 0.08 / math.sqrt(10)), places=6)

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

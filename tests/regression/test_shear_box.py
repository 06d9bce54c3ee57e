#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The event-driven shear-box campaign's stored results (shear_box/runs.csv, provenance in
shear_box/README.md) still hold: a rerun of e_n = 0.8, phi = 0.52 with a quarter of the
collisions (5000 + 5000 per particle) agrees with the stored value of each bulk observable within
3 standard errors of the difference.
Usage: test_shear_box.py BAGNOLD_BINARY INPUT_DIR"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

BINARY, INPUT = sys.argv[1], sys.argv[2]
TABLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "shear_box", "runs.csv")
OBSERVABLES = ["T_star", "nu_star", "B_xx", "B_yy", "B_xy", "D_star", "alpha", "omega_ratio"]


def stored(name):
    with open(TABLE) as f:
        return next(r for r in csv.DictReader(f) if r["run"].endswith(name))


class Rerun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        r = subprocess.run([BINARY, "run", os.path.join(INPUT, "shear_box", "e0.8_phi0.52.toml"),
                            "--set", "shear_box.collisions_per_particle=5000",
                            "--set", "shear_box.equilibrate_collisions_per_particle=5000", "--out", cls.tmp.name],
                           capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr
        with open(os.path.join(cls.tmp.name, "summary.json")) as f:
            cls.summary = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_rerun_inside_the_stored_error_bars(self):
        ref = stored("e0.8_phi0.52")
        self.assertEqual(self.summary["order"], "random")
        for key in OBSERVABLES:
            new = self.summary["bulk"][key]
            mean, err = float(ref[f"bulk.{key}.mean"]), float(ref[f"bulk.{key}.err"])
            sigma = math.hypot(new["err"], err)
            self.assertLess(abs(new["mean"] - mean), 3 * sigma,
                            f"{key}: rerun {new['mean']:.4g} ± {new['err']:.2g}, stored {mean:.4g} ± {err:.2g}")

    def test_stored_failures_are_named(self):
        self.assertEqual(stored("e0.8_phi0.58")["flow_state"], "inelastic_collapse")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])

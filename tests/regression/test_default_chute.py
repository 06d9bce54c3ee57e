#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The default chute from its shipped steady state (input/default_steady.h5, made by
input/make_default_state.sh): the bulk obeys the momentum balance of Eq. 2, -sigma_xy/sigma_yy =
tan(theta), within 3 %, the spin is half the vorticity, |Omega_z/gammadot| = 0.5 within 10 %,
the flow is judged steady, and the contacts dissipate what gravity puts in: over the whole bed,
dissipation / (work of gravity - kinetic energy stored) = 1 within 1 % (measured 0.9957 +- 0.0045
at the default dt = 0.02 t_c; before the slip dissipation was the Coulomb work it read 1.05). Reference run: input/default.toml as shipped, 200 000 steps.
Usage: test_default_chute.py BAGNOLD_BINARY INPUT_DIR"""
import json
import math
import os
import subprocess
import sys
import tempfile
import tomllib
import unittest

BINARY, INPUT = sys.argv[1], sys.argv[2]


class DefaultChute(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        r = subprocess.run([BINARY, "run", os.path.join(INPUT, "default.toml"), "--out", cls.tmp.name],
                           capture_output=True, text=True, timeout=900)
        assert r.returncode == 0, r.stderr
        with open(os.path.join(cls.tmp.name, "summary.json")) as f:
            cls.summary = json.load(f)
        with open(os.path.join(INPUT, "default.toml"), "rb") as f:
            cls.angle = tomllib.load(f)["chute"]["angle_deg"]

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_starts_from_the_shipped_state(self):
        self.assertIn("default_steady.h5", self.summary["start"])

    def test_momentum_balance_in_the_bulk(self):
        measured = self.summary["bulk"]["tan_theta_measured"]["mean"]
        expected = math.tan(math.radians(self.angle))
        self.assertLess(abs(measured / expected - 1.0), 0.03, f"{measured} against tan {self.angle} = {expected}")

    def test_spin_is_half_the_vorticity(self):
        ratio = self.summary["bulk"]["omega_ratio"]["mean"]
        self.assertLess(abs(abs(ratio) / 0.5 - 1.0), 0.10, ratio)

    def test_energy_balance_over_the_bed(self):
        bed = self.summary["energy_balance"]["bed"]
        self.assertLess(abs(bed["ratio_with_storage"]["mean"] - 1.0), 0.01, bed)
        self.assertLess(abs(bed["ratio"]["mean"] - 1.0), 3 * bed["ratio"]["err"] + 0.01, bed)
        self.assertGreater(bed["dissipation"]["slip"]["mean"], bed["dissipation"]["normal"]["mean"], bed)

    def test_steady_with_error_bars(self):
        self.assertEqual(self.summary["flow_state"], "steady", self.summary["drifts"])
        for key in ("phi", "coordination", "T_star", "B_yy", "tan_theta_measured"):
            entry = self.summary["bulk"][key]
            self.assertGreater(entry["err"], 0.0, key)
            self.assertLess(entry["err"], 0.2 * abs(entry["mean"]), key)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The speed-accuracy campaign's stored results (speed_accuracy/default_chute.csv, provenance in
speed_accuracy/README.md) still hold: a shorter rerun of one of its settings, k_n = 2e6 at
dt = 0.2 t_c from the shipped state (3 sqrt(d/g) to relax, 7 averaged, half the campaign's 14),
agrees with the stored value of each bulk observable within 3 standard errors of the difference.
Usage: test_speed_accuracy.py BAGNOLD_BINARY INPUT_DIR"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

BINARY, INPUT = sys.argv[1], sys.argv[2]
HERE = os.path.dirname(os.path.abspath(__file__))
TABLE = os.path.join(HERE, "speed_accuracy", "default_chute.csv")
sys.path.insert(0, os.path.join(HERE, "..", "..", "postproc"))
import speed_accuracy  # noqa: E402

K, F = 2e6, 0.2
OBSERVABLES = ["phi", "coordination", "T_star", "nu_star", "tan_theta_measured", "omega_ratio", "B_yy",
               "force_ratio"]


class Rerun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.rows = speed_accuracy.read_csv(TABLE)
        cls.stored = next(r for r in cls.rows if (r["k_n"], r["dt_factor"]) == (K, F))
        cls.tmp = tempfile.TemporaryDirectory()
        scene = os.path.join(INPUT, "default.toml")
        sets = ["--set", f"contact.k_n={K:g}", "--set", f"run.dt_factor={F}"]
        check = subprocess.run([BINARY, "check", scene, *sets], capture_output=True, text=True, check=True).stdout
        dt = float(check.split("\n[resolved]\n")[1].split("dt =")[1].split()[0])
        sets += ["--set", f"run.equilibrate_steps={round(3 / dt)}", "--set", f"run.steps={round(7 / dt)}",
                 "--set", f"run.sample_every={round(0.01 / dt)}", "--set", f"run.thermo_every={round(7 / dt)}"]
        r = subprocess.run([BINARY, "run", scene, *sets, "--out", cls.tmp.name], capture_output=True, text=True,
                           timeout=600)
        assert r.returncode == 0, r.stderr
        with open(os.path.join(cls.tmp.name, "summary.json")) as f:
            cls.summary = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_table_carries_its_provenance(self):
        with open(TABLE) as f:
            about = [line for line in f if line.startswith("#")]
        for key in ("law", "e_n", "angle_deg", "particles", "start", "reference", "scan"):
            self.assertTrue(any(line.startswith(f"# {key}:") for line in about), key)
        # The reference is the hard-particle limit, one fit per observable, not one of the runs.
        self.assertTrue(any(line.startswith("# reference: limit k_n -> inf") for line in about))
        for key in OBSERVABLES:
            self.assertTrue(any(line.startswith(f"# limit {key}:") for line in about), key)

    def test_rerun_inside_the_stored_error_bars(self):
        # 7 sqrt(d/g) is under 6 batches of 5 correlation times (about 0.4 sqrt(d/g)) for the drift
        # verdict, which may then honestly say "unknown"; it must not find a drift.
        self.assertIn(self.summary["flow_state"], ("steady", "unknown"), self.summary["drifts"])
        for key in OBSERVABLES:
            new = self.summary["bulk"][key]
            diff = new["mean"] - self.stored[key]
            sigma = math.hypot(new["err"], self.stored[key + "_err"])
            self.assertLess(abs(diff), 3 * sigma, f"{key}: rerun {new['mean']:.4g} ± {new['err']:.2g}, stored "
                                                  f"{self.stored[key]:.4g} ± {self.stored[key + '_err']:.2g}")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])

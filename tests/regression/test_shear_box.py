#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The event-driven shear-box campaign's stored results (shear_box/runs.csv, provenance in
shear_box/README.md) still hold: a rerun of e_n = 0.8, phi = 0.52 with a quarter of the
collisions (5000 + 5000 per particle) agrees with the stored value of each bulk observable within
3 standard errors of the difference (err is one standard deviation in both, error_convention), and
is steady. And the shear-box keys that cannot be run are refused before any work (exit 2, one line).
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

    def test_verdict_and_error_convention_follow_the_contract(self):
        self.assertEqual(self.summary["error_convention"],
                         "err = one standard deviation of the block means (the paper's bar is mean ± err)")
        self.assertEqual(self.summary["flow_state"], "steady")
        for key in ("temperature", "pressure", "collision_rate", "time_per_collision"):
            drift = self.summary["drifts"][key]
            self.assertLess(abs(drift["slope"]), 3 * drift["err"], key)


def bagnold(*args):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, timeout=60)


class Refusals(unittest.TestCase):
    SCENE = os.path.join(INPUT, "shear_box.toml")

    def assert_refused(self, r, *words):
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        for word in words:
            self.assertIn(word, lines[0])

    def test_chute_keys_are_refused_not_ignored(self):
        # run.initial among them: a shear box continues only its own run, with --restart.
        for key in ('run.initial="/no/such/state.h5"', "run.steps=1000", "contact.k_n=2e6",
                    "diagnostics.bulk=[5.0, 30.0]"):
            for command in ("check", "run"):
                with tempfile.TemporaryDirectory() as tmp:
                    out = os.path.join(tmp, "out")
                    extra = ["--out", out] if command == "run" else []
                    r = bagnold(command, self.SCENE, "--set", key, *extra)
                    self.assert_refused(r, "--set " + key.split("=")[0], "not read by a shear_box scene")
                    self.assertFalse(os.path.exists(out))

    def test_fcc_start_needs_four_n_cubed_spheres(self):
        r = bagnold("check", self.SCENE, "--set", "shear_box.start=\"fcc\"", "--set", "shear_box.count=400")
        self.assert_refused(r, "shear_box.count", "4 n^3", "256 or 500")
        r = bagnold("check", self.SCENE, "--set", "shear_box.start=\"fcc\"")  # 500 = 4 x 5^3
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stdout, r'start = "fcc"  # .*"random".*"fcc"')

    def test_box_below_four_cells_names_the_smallest_count(self):
        r = bagnold("check", self.SCENE, "--set", "shear_box.count=20", "--set", "shear_box.phi=0.2")
        self.assert_refused(r, "shear_box.count", "shear_box.phi", "shear_box.count >= 25")
        r = bagnold("check", self.SCENE, "--set", "shear_box.count=25", "--set", "shear_box.phi=0.2")
        self.assertEqual(r.returncode, 0, r.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""`bagnold advise`: its choices agree with postproc/speed_accuracy.py on a table whose answers are
known (tests/postproc/synthetic_scan.py), the shipped table is read, and bad input exits 2 with one line.
Usage: test_advise.py BAGNOLD_BINARY INPUT_DIR"""
import os
import re
import subprocess
import sys
import tempfile
import unittest

BINARY, INPUT = sys.argv[1], sys.argv[2]
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "postproc"))
sys.path.insert(0, os.path.join(REPO, "tests", "postproc"))
import speed_accuracy  # noqa: E402
import synthetic_scan  # noqa: E402

LABELS = {"phi": "phi", "coordination": "coordination", "T_star": "T*", "D_star": "D*", "nu_star": "nu/gammadot",
          "B_xx": "B_xx", "B_yy": "B_yy", "B_xy": "B_xy", "tan_theta_measured": "-sigma_xy/sigma_yy",
          "omega_ratio": "Omega_z/gammadot", "force_ratio": "force ratio", "q6": "Q6"}
DEFAULT = os.path.join(INPUT, "default.toml")


def advise(*args):
    return subprocess.run([BINARY, "advise", *args], capture_output=True, text=True, timeout=60)


def choices(stdout):
    """observable key -> (k_n, dt_factor) or None, from advise's table."""
    out = {}
    for key, label in LABELS.items():
        m = re.search(rf"^  {re.escape(label)} +(\S+) +(\S+)", stdout, re.M)
        out[key] = None if m.group(1) == "none" else (float(m.group(1)), float(m.group(2)))
    return out


class Advise(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        root = os.path.join(cls.tmp.name, "scan")
        synthetic_scan.write(root)
        out = os.path.join(cls.tmp.name, "table")
        speed_accuracy.main([root, "--out", out])
        cls.table = os.path.join(out, "speed_accuracy.csv")
        cls.rows = speed_accuracy.read_csv(cls.table)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_agrees_with_the_chart_on_a_known_table(self):
        for tolerance in (0.05, 0.10, 0.001):
            r = advise(DEFAULT, "--table", self.table, "--tolerance", str(tolerance))
            self.assertEqual(r.returncode, 0, r.stderr)
            got = choices(r.stdout)
            for key in LABELS:
                best = speed_accuracy.cheapest(self.rows, key, tolerance)
                self.assertEqual(got[key], None if best is None else (best["k_n"], best["dt_factor"]),
                                 f"{key} at tolerance {tolerance}")
        self.assertEqual(choices(advise(DEFAULT, "--table", self.table).stdout)["phi"], (2e7, 0.4))

    def test_deviation_from_a_zero_limit_is_absolute(self):
        # The coordination number's hard-particle limit is 0: its deviation is a number of contacts.
        out = advise(DEFAULT, "--table", self.table, "--tolerance", "0.5").stdout
        self.assertRegex(out, r"(?m)^  coordination +2e\+08 +0\.4 +\S+ +\+0\.2\d\d ± 0\.\d+ \(absolute\)", out)
        self.assertRegex(out, r"(?m)^  phi +\S+ +\S+ +\S+ +\+ *\d+\.\d ± +\d+\.\d %", out)

    def test_failures_listed(self):
        out = advise(DEFAULT, "--table", self.table).stdout
        self.assertRegex(out, r"k_n = 200000: dt_factor 0.5: blew up")
        self.assertRegex(out, r"k_n = 2e\+06: dt_factor 0.3: not steady \(unknown\); 0.4: e_n -9.0 %")
        self.assertIn("multibody", out)

    def test_integration_of_the_scenes_own_law(self):
        out = advise(DEFAULT).stdout
        # Linear law, velocity Verlet (tests/unit/dem IntegrationCheck): e_n is 5.0 % low at 0.2 t_c.
        self.assertIn("largest dt_factor keeping e_n within 5 %: 0.2 (this scene: 0.02)", out)
        self.assertIn("largest dt_factor keeping e_n within 1 %: 0.05", advise(DEFAULT, "--tolerance", "0.01").stdout)

    def test_shipped_table(self):
        r = advise(DEFAULT)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("the shipped table (default chute)", r.stdout)
        self.assertNotIn("differs", r.stdout)
        self.assertIn("note: the table's runs are 13.0, 17.0 sqrt(d/g) long", r.stdout)  # its header's run lengths
        self.assertEqual(len(choices(r.stdout)), len(LABELS))
        self.assertIn("note: this scene differs from the campaign's (angle 22 deg)",
                      advise(DEFAULT, "--set", "chute.angle_deg=22").stdout)

    def test_bad_input(self):
        with open(self.table) as f:
            text = f.read()
        lines = text.splitlines(keepends=True)
        first = next(i for i, line in enumerate(lines) if line.startswith("200000,"))
        ragged, number = list(lines), list(lines)
        ragged[first] = ragged[first].replace(",steady,", ",steady,,", 1)
        cells = number[first].split(",")
        cells[3] = "cheap"  # the cost column
        number[first] = ",".join(cells)
        cases = {"ragged": "".join(ragged), "number": "".join(number)}
        bad = {}
        for name, body in cases.items():
            bad[name] = os.path.join(self.tmp.name, f"{name}.csv")
            with open(bad[name], "w") as f:
                f.write(body)
        expect = [((DEFAULT, "--table", bad["ragged"]), r"ragged\.csv:\d+: expected \d+ comma-separated values"),
                  ((DEFAULT, "--table", bad["number"]), r"number\.csv:\d+: column 'cost': expected a number"),
                  ((DEFAULT, "--table", "/nonexistent.csv"), r"/nonexistent\.csv: cannot read"),
                  ((DEFAULT, "--tolerance", "2"), r"--tolerance"),
                  ((os.path.join(INPUT, "shear_box.toml"),), r"advise is for soft-sphere \(chute\) scenes")]
        for args, pattern in expect:
            r = advise(*args)
            self.assertEqual(r.returncode, 2, args)
            self.assertEqual(r.stdout, "", args)
            lines = r.stderr.strip().splitlines()
            self.assertEqual(len(lines), 1, r.stderr)
            self.assertRegex(lines[0], r"^bagnold: " + ".*" + pattern)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])

# SPDX-License-Identifier: MIT
"""Smoke test of postproc/figures.py on a synthetic table and two synthetic run directories.

The table follows the collector's flattening of summary.json (keys joined with '.', lists by index);
its numbers are made up, shaped only roughly like the paper's, so the test checks plumbing, not physics.
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

POSTPROC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "postproc")
sys.path.insert(0, POSTPROC)
import table  # noqa: E402
import theory  # noqa: E402

BULK = ["phi", "phi_spread", "coordination", "force_ratio", "force_cosine", "q6", "T_star", "D_star", "B_xx",
        "B_yy", "B_zz", "B_xy", "tan_theta_measured", "omega_ratio", "nu_star", "collision_rate_star"]


def stat(row, name, mean, rel=0.05):
    row[f"bulk.{name}.mean"] = mean
    row[f"bulk.{name}.err"] = abs(mean) * rel


def de_row(k, angle, e_n, mu="", law="linear", gamma_n="", state="steady"):
    phi = 0.60 - 0.01 * (angle - 20) - 0.05 * (1 - e_n)
    row = {"run": f"out/{law}_k{k:g}_e{e_n}_t{angle}", "engine": "dem", "flow_state": state,
           "scene.scene.kind": "chute",
           "scene.contact.law": law, "scene.contact.k_n": k, "scene.contact.mu": mu, "scene.contact.e_n": e_n,
           "scene.contact.gamma_n": gamma_n, "scene.resolved.e_n": e_n, "scene.chute.angle_deg": angle,
           "wall_s": 10.0, "steps": 1000, "particles": 8000, "particle_steps_per_s": 1e6}
    values = dict(phi=phi, phi_spread=0.004, coordination=2.0 * (k / 2e5) ** -0.5 + 0.05, force_ratio=0.5,
                  force_cosine=-0.6, q6=0.05, T_star=0.1 + 0.5 * (0.6 - phi), D_star=40.0, B_xx=900.0, B_yy=905.0,
                  B_zz=700.0, B_xy=-380.0, tan_theta_measured=math.tan(math.radians(angle)), omega_ratio=-0.5,
                  nu_star=float(theory.collision_frequency(min(phi, 0.575), 0.8)), collision_rate_star=0.0)
    values["collision_rate_star"] = 2 * values["nu_star"]
    for name, v in values.items():
        stat(row, name, v)
    for i, z in enumerate((0.1, 0.2, 0.3, 0.4)):
        stat(row, f"Z.{i}", z)
    for comp, v in zip(("u_x", "u_y", "u_z", "omega_x", "omega_y", "omega_z"), (1.2, 1.0, 0.9, 0.9, 0.9, 1.0)):
        stat(row, f"anisotropy.{comp}", v)
    return row


def ed_row(phi, e_n, shear_rate=1.0):
    row = {"run": f"out/ed_e{e_n}_phi{phi}", "engine": "event_driven", "flow_state": "steady",
           "scene.scene.kind": "shear_box", "scene.shear_box.phi": phi, "scene.shear_box.e_n": e_n,
           "scene.shear_box.shear_rate": shear_rate, "scene.contact.law": "linear"}
    for name, v in dict(phi=phi, q6=0.04, T_star=0.6 - phi, D_star=12.0, B_xx=15.0, B_yy=15.5, B_zz=13.0,
                        B_xy=-7.0, omega_ratio=-0.5, nu_star=float(theory.collision_frequency(phi, min(e_n, 0.8))),
                        alpha=float(theory.alpha_cubic(phi, min(e_n, 0.8), extrapolate=True))).items():
        stat(row, name, v)
    for comp in ("u_x", "u_y", "u_z", "omega_x", "omega_y", "omega_z"):
        stat(row, f"anisotropy.{comp}", 1.0)
    return row


def write_table(path, rows):
    keys = sorted(set().union(*rows)) if rows else ["run", "engine"]
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, keys)
        writer.writeheader()
        writer.writerows(rows)


def write_run(folder, summary, datasets, attrs):
    os.makedirs(folder)
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump(summary, f)
    with h5py.File(os.path.join(folder, "profiles.h5"), "w") as h:
        for name, value in datasets.items():
            h[name] = value
        h.attrs.update(attrs)


def chute_run(folder):
    """A 40-bin chute profile; its w_n histogram is f of Eq. 7, as both engines write."""
    y = np.arange(40) + 0.5
    phi = np.where(y < 36, 0.57, 0.0)
    edges = np.linspace(0, 8, 81)
    w = 0.5 * (edges[1:] + edges[:-1])
    h = theory.wn_distribution(w, 1.6, 0.8, unit_area=True)
    n = len(y)
    write_run(folder,
              {"engine": "dem", "flow_state": "steady", "bulk": {"phi": {"mean": 0.57, "err": 0.001}},
               "diagnostics": {"bulk_range": [5.0, 35.0]},
               "scene": {"scene": {"kind": "chute"}, "chute": {"angle_deg": 23.0},
                         "contact": {"law": "linear", "k_n": 2e8, "e_n": 0.8}}},
              {"y": y, "phi": phi, "U": 0.05 * y**1.5, "gammadot": 0.075 * np.sqrt(y), "T": 0.01 * y,
               "D": 0.2 * (0.01 * y) ** 1.5, "sigma": np.zeros((n, 3, 3)), "coordination": np.full(n, 0.3),
               "Z": np.tile([0.7, 0.2, 0.07, 0.03], (n, 1)), "collisions/wn_edges": edges,
               "collisions/wn_histogram": h / np.sum(h * np.diff(edges))},
              {"units": "d = m = g = 1"})


def shear_box_run(folder):
    """A shear-box profile: its histogram is already f of Eq. 7 (area 1)."""
    edges = np.linspace(0, 10, 101)
    w = 0.5 * (edges[1:] + edges[:-1])
    write_run(folder, {"engine": "event_driven", "flow_state": "steady",
                       "bulk": {"phi": {"mean": 0.56, "err": 0.0}},
                       "scene": {"scene": {"kind": "shear_box"}, "shear_box": {"phi": 0.56, "e_n": 0.6}}},
              {"collisions/wn_edges": edges,
               "collisions/wn_histogram": theory.wn_distribution(w, 2.0, 0.6, unit_area=True)},
              {"engine": "event_driven"})


def run_figures(*args):
    return subprocess.run([sys.executable, os.path.join(POSTPROC, "figures.py"), *args],
                          capture_output=True, text=True, timeout=120)


class TableRows(unittest.TestCase):
    def test_flatten_like_the_collector(self):
        flat = table.flatten({"bulk": {"Z": [{"mean": 0.1}, {"mean": 0.2}]}, "scene": {"contact": {"mu": None}}})
        self.assertEqual(flat, {"bulk.Z.0.mean": 0.1, "bulk.Z.1.mean": 0.2, "scene.contact.mu": None})

    def test_model_and_restitution(self):
        self.assertEqual(table.model(de_row(2e5, 22, 0.8)), "linear_frictionless")
        self.assertEqual(table.model(de_row(2e5, 22, 0.9, mu=0.5)), "linear_mu")
        self.assertEqual(table.model(ed_row(0.5, 0.7)), "event_driven")
        hertz = de_row(2e6, 22, 0.5, mu=0.5, law="hertz", gamma_n=890.0)
        hertz["scene.contact.e_n"], hertz["scene.resolved.e_n"] = "", 0.4967  # Hertz: e_n follows from gamma_n
        self.assertEqual(table.model(hertz), "hertz_mu")
        self.assertEqual(table.restitution(hertz), 0.5)
        self.assertEqual(table.hertz_dissipation(hertz), "higher dissipation")
        hertz["scene.contact.gamma_n"] = 185.0
        self.assertEqual(table.hertz_dissipation(hertz), "lower dissipation")


class FiguresSmoke(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        root = cls.tmp.name
        rows = [de_row(k, a, e) for k in (2e5, 2e6, 2e8) for a in (22, 24) for e in (0.8, 0.6)]
        rows += [de_row(2e5, 23, 0.9, mu=0.5), de_row(2e8, 21, 0.9, mu=0.5), de_row(2e5, 21, 0.8, state="arrested")]
        rows += [ed_row(p, e) for p in (0.50, 0.54, 0.56) for e in (0.8, 0.6)] + [ed_row(0.5, 1.0, shear_rate=0.0)]
        cls.csv = os.path.join(root, "table.csv")
        write_table(cls.csv, rows)
        chute_run(os.path.join(root, "chute"))
        shear_box_run(os.path.join(root, "box"))
        cls.out = os.path.join(root, "figs")
        cls.result = run_figures(cls.csv, "--out", cls.out, "--runs", os.path.join(root, "chute"),
                                 os.path.join(root, "box"), os.path.join(root, "missing"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_exit_status(self):
        self.assertEqual(self.result.returncode, 0, self.result.stdout + self.result.stderr)

    def test_expected_pngs(self):
        expected = ["fig02_coordination_linear_frictionless", "fig03_coordination_linear_mu",
                    "fig05_force_ratio_linear_frictionless", "fig08_force_cosine_linear_frictionless",
                    "fig25_Z_linear_frictionless", "fig11_q6", "fig12_T_D_profiles", "fig13_T_star", "fig14_D_star",
                    "fig15_anisotropy", "fig16_omega", "fig17_collision_frequency", "fig18_wn_distribution",
                    "fig19_bagnold", "fig20_bagnold_ed", "fig21_phi_tan_theta",
                    "fig23_coordination_profiles_linear_frictionless", "profiles_U_phi", "extra_alpha_phi"]
        for name in expected:
            path = os.path.join(self.out, f"{name}.png")
            self.assertTrue(os.path.isfile(path), f"{name}.png missing\n{self.result.stdout}")
            self.assertGreater(os.path.getsize(path), 5000, name)
            self.assertIn(f"wrote {path}", self.result.stdout)

    def test_missing_data_skipped_with_message(self):
        for name in ("fig04_coordination_hertz_mu", "fig27_Z_hertz_mu", "fig22_coordination_profiles_linear_mu"):
            self.assertIn(f"skipped {name}: ", self.result.stdout)
            self.assertFalse(os.path.exists(os.path.join(self.out, f"{name}.png")))
        self.assertIn("not steady", self.result.stdout)
        self.assertIn("missing has no summary.json", self.result.stdout)

    def test_empty_table_skips_everything(self):
        empty = os.path.join(self.tmp.name, "empty.csv")
        write_table(empty, [])
        result = run_figures(empty, "--out", os.path.join(self.tmp.name, "none"))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("figures: 0 written, 0 failed", result.stdout)
        self.assertEqual(os.listdir(os.path.join(self.tmp.name, "none")), [])


if __name__ == "__main__":
    unittest.main()

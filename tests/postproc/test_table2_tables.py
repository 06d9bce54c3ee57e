#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The tables tests/regression/table2 makes from a campaign root (profile_flatness.py, released.py,
verdict_noise.py, matched.py), each on a synthetic root with a known answer, and land.sh, which
merges them and the campaign's results into the committed folder.
- profile_flatness: a linear T* changes across the bulk by its slope times the span over its mean,
  with no error; a flat D* and phi do not change; the error of a line with scatter is the
  least-squares one (numpy's own fit); only finished produces and extensions count; the change's
  scatter over the chain's windows is their standard deviation.
- released: the released share of the bulk dissipation with its propagated error, and the chute's
  B_yy over the box's where the campaign's record says the box took this produce's phi.
- verdict_noise: a chain walked by its start links (not by folder name), the first window after a
  stiffness switch left out, an extension taken in, a known drift per 100 sqrt(d/g) found within
  its error; a chain still running ends at its last window that landed a row (a produce, an
  extension, a segment that arrested), and one that landed none gives no row.
- matched: DE and ED side by side, the chute's alpha, T_wn and C fitted from a histogram of Eq. 7
  with known ones, T*_own from a rerun only where the rerun is the same trajectory.
- temperature_budget: on tables that obey the energy balance exactly, the temperature ratio its
  three factors give closes (closure 1), with T* and with T_own.
- land.sh, on a copy of the checkout: a root's rows replace the committed ones of their (series,
  stiffness), whole, and nothing else changes, landing again changes nothing, a stiffness the
  results hold no row of keeps its committed rows though the root has tables of it, and bad
  input (exit 2) changes nothing. About 40 s (land.sh remakes the figures).
Usage: test_table2_tables.py"""
import csv
import filecmp
import io
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np
from synthetic_root import value, write_json

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TABLE2 = os.path.join("tests", "regression", "table2")
sys.path.insert(0, os.path.join(SOURCE, "postproc"))
sys.dont_write_bytecode = True
import theory  # noqa: E402

SERIES = "linear_frictionless_e0.7_theta25"  # in no committed list


def copy_checkout(source, dest):
    """The parts of a checkout that land.sh reads and writes, so that what it writes is the copy's."""
    for part in ("cluster", "postproc", TABLE2, os.path.join("docs", "figures", "table2")):
        shutil.copytree(os.path.join(source, part), os.path.join(dest, part))
    shutil.copy(os.path.join(source, "docs", "reproduction.md"), os.path.join(dest, "docs"))


def summary(k_n, steps=1000, run_steps=1000, start="", flow_state="steady", bulk=None, **extra):
    return {"steps": steps, "scene": {"run": {"steps": run_steps}, "contact": {"k_n": k_n}}, "start": start,
            "flow_state": flow_state, "particles": 2000, "bulk": bulk or {}, **extra}


def write_profiles(run_dir, y, profiles=None, series=None, wn=None):
    os.makedirs(run_dir, exist_ok=True)
    with h5py.File(os.path.join(run_dir, "profiles.h5"), "w") as f:
        f["y"] = y
        for name, x in (profiles or {}).items():
            f[name] = x
        for name, x in (series or {}).items():
            f[f"series/{name}"] = x
        if wn is not None:
            f["collisions/wn_edges"], f["collisions/wn_histogram"] = wn


def flat_bed(noise=0.0):
    """Bins 0.5 ... 39.5 (26 in the bulk 5-31, mean height 18, span 25): T = 1 + 0.004 (y - 18),
    so T* = T / 0.5^2 changes by 0.004 x 25 = 0.1 of its mean 4; D = 3 T^1.5 (D* = 3 flat);
    the coordination changes by 0.2 at a flat collision frequency (contact time: 0.2); the spin is
    the material rotation -gammadot/2."""
    y = np.arange(40) + 0.5
    t = 1.0 + 0.004 * (y - 18.0) + noise * (-1.0) ** np.arange(40)
    spin = np.zeros((40, 3))
    spin[:, 2] = -0.25
    return y, {"T": t, "D": 3.0 * t ** 1.5, "gammadot": np.full(40, 0.5), "phi": np.full(40, 0.58),
               "coordination": 0.5 * (1.0 + 0.008 * (y - 18.0)), "collision_frequency": np.full(40, 2.0), "spin": spin}


def table(script, root, *args, checkout):
    r = subprocess.run([sys.executable, os.path.join(checkout, TABLE2, script), root, *args],
                       capture_output=True, text=True)
    if r.returncode:
        raise AssertionError(f"{script}: {r.stderr}")
    return list(csv.DictReader(io.StringIO(r.stdout)))


class Tables(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.checkout = os.path.join(self.tmp.name, "checkout")
        os.makedirs(os.path.join(self.checkout, TABLE2))
        for part in ("cluster", "postproc"):  # what the scripts import, by their own path
            shutil.copytree(os.path.join(SOURCE, part), os.path.join(self.checkout, part))
        for script in ("profile_flatness.py", "released.py", "verdict_noise.py", "matched.py"):
            shutil.copy(os.path.join(SOURCE, TABLE2, script), os.path.join(self.checkout, TABLE2))
        self.root = os.path.join(self.tmp.name, "root")
        self.series = os.path.join(self.root, "table2", SERIES)
        self.records = os.path.join(self.checkout, TABLE2, SERIES)  # the campaign's committed records

    def tearDown(self):
        self.tmp.cleanup()

    def run_table(self, script, *args):
        return table(script, self.root, *args, checkout=self.checkout)

    # ------------------------------------------------------------------ profile_flatness.py
    def test_a_linear_profile_changes_by_its_slope_and_a_flat_one_not_at_all(self):
        y, profiles = flat_bed()
        for stage in ("k2e6_produce", "k2e7_extend", "k2e6_relax01", "k2e6_produce.cap200", "k2e8_produce"):
            write_profiles(os.path.join(self.series, stage), y, profiles)
            write_json(os.path.join(self.series, stage, "summary.json"),
                       summary(2e6, steps=500 if stage == "k2e8_produce" else 1000))
        rows = self.run_table("profile_flatness.py")
        # not a relax, not one aside, not a run stopped before its end (its profiles are part of a window)
        self.assertEqual([r["stage"] for r in rows], ["k2e6_produce", "k2e7_extend"])
        for r in rows:
            self.assertEqual(r["bins"], "26")
            for name, mean, change in (("T_star", 4.0, 0.1), ("D_star", 3.0, 0.0), ("phi", 0.58, 0.0),
                                       ("coordination", 0.5, 0.2)):
                self.assertAlmostEqual(float(r[f"{name}.mean"]), mean, delta=1e-12)
                self.assertAlmostEqual(float(r[f"{name}.change"]), change, delta=1e-12)
                self.assertLess(float(r[f"{name}.change_err"]), 1e-12)
            self.assertAlmostEqual(float(r["collision_frequency.change"]), 0.0, delta=1e-12)
            self.assertAlmostEqual(float(r["contact_time.change"]), 0.2, delta=1e-12)

    def test_a_spin_in_excess_of_the_material_rotation_is_an_excess_not_a_slope(self):
        y, profiles = flat_bed()
        gammadot = 0.1 + 0.004 * y  # from 0.12 to 0.22 across the bulk
        profiles["gammadot"] = gammadot
        profiles["spin"][:, 2] = -gammadot / 2 - 0.001 + 1e-4 * (-1.0) ** np.arange(40)
        write_profiles(os.path.join(self.series, "k2e6_produce"), y, profiles)
        write_json(os.path.join(self.series, "k2e6_produce", "summary.json"), summary(2e6))
        r = self.run_table("profile_flatness.py")[0]
        self.assertAlmostEqual(float(r["spin.slope"]), -0.5, delta=2 * float(r["spin.slope_err"]))
        self.assertLess(float(r["spin.slope_err"]), 0.01)
        self.assertAlmostEqual(float(r["spin.excess"]), -0.001, delta=1e-12)  # 13 + and 13 − in the bulk
        self.assertAlmostEqual(float(r["spin.excess_err"]), 1e-4 * np.sqrt(26 / 25) / np.sqrt(26), delta=1e-12)
        self.assertLess(abs(float(r["spin.excess_per_d"])), 2 * float(r["spin.excess_per_d_err"]))  # the same at every height
        # An excess fed from the free surface: growing by 2e-5 per d toward it, on the same scatter.
        profiles["spin"][:, 2] -= 2e-5 * (y - 18.0)
        write_profiles(os.path.join(self.series, "k2e6_produce"), y, profiles)
        r = self.run_table("profile_flatness.py")[0]
        self.assertAlmostEqual(float(r["spin.excess_per_d"]), -2e-5, delta=2 * float(r["spin.excess_per_d_err"]))
        self.assertLess(float(r["spin.excess_per_d_err"]), 5e-6)
        self.assertAlmostEqual(float(r["spin.slope"]), -0.5 - 2e-5 / 0.004, delta=2 * float(r["spin.slope_err"]))
        # A ratio Omega_z/gammadot of -0.48 made by a slope, not an excess: none.
        profiles["spin"][:, 2] = -0.48 * gammadot
        write_profiles(os.path.join(self.series, "k2e6_produce"), y, profiles)
        r = self.run_table("profile_flatness.py")[0]
        self.assertAlmostEqual(float(r["spin.slope"]), -0.48, delta=1e-12)
        self.assertAlmostEqual(float(r["spin.excess"]), 0.02 * gammadot[(y >= 5) & (y <= 31)].mean(), delta=1e-12)

    def test_the_change_error_is_the_least_squares_one_from_the_scatter(self):
        y, profiles = flat_bed(noise=0.01)
        write_profiles(os.path.join(self.series, "k2e6_produce"), y, profiles)
        write_json(os.path.join(self.series, "k2e6_produce", "summary.json"), summary(2e6))
        r = self.run_table("profile_flatness.py")[0]
        inside = (y >= 5) & (y <= 31)
        t_star = profiles["T"][inside] / 0.25
        (slope, _), cov = np.polyfit(y[inside], t_star, 1, cov=True)  # scaled by the residuals / (n - 2)
        self.assertAlmostEqual(float(r["T_star.change"]), slope * 25 / t_star.mean(), delta=1e-12)
        self.assertAlmostEqual(float(r["T_star.change_err"]), np.sqrt(cov[0, 0]) * 25 / t_star.mean(), delta=1e-12)
        self.assertGreater(float(r["T_star.change_err"]), 0.005)

    def test_the_change_scatter_over_the_chain_of_windows(self):
        """T = 1 + a (y - 18): T* changes by 25 a across the bulk, D* by nothing; the chain at 2e6
        without its first window (after the switch) changes by 0.10, 0.05, 0.15: deviation 0.05."""
        y, profiles = flat_bed()
        write_json(os.path.join(self.series, "develop", "summary.json"), summary(2e5, start="pour"))
        parent = "k2e5_produce"
        for stage, a in (("k2e6_relax01", 0.02), ("k2e6_relax02", 0.004), ("k2e6_relax03", 0.002), ("k2e6_produce", 0.006)):
            t = 1.0 + a * (y - 18.0)
            start = f"initial {os.path.join(self.series, parent, 'checkpoint.h5')}"
            write_profiles(os.path.join(self.series, stage), y, dict(profiles, T=t, D=3.0 * t ** 1.5),
                           series={"time": np.arange(0.0, 50.0, 0.05), "kinetic_energy": np.ones(1000)})
            write_json(os.path.join(self.series, stage, "summary.json"),
                       summary(2e6, start=start, drifts={"kinetic_energy": {"slope": 0.0, "err": 1e-3}}))
            parent = stage
        r = self.run_table("profile_flatness.py")[0]
        self.assertEqual((r["stage"], r["chain_windows"]), ("k2e6_produce", "3"))
        self.assertAlmostEqual(float(r["T_star.change"]), 0.15, delta=1e-12)
        self.assertAlmostEqual(float(r["T_star.change_scatter"]), 0.05, delta=1e-12)
        self.assertAlmostEqual(float(r["D_star.change_scatter"]), 0.0, delta=1e-12)

    # ------------------------------------------------------------------ released.py
    def chute(self, stage, k_n, released, total, b_yy, **kw):
        bulk = {"phi": value(0.58, 0.001), "coordination": value(0.5, 0.01), "B_yy": value(*b_yy)}
        s = summary(k_n, bulk=bulk, energy_balance={"bulk": {"dissipation": {"released": value(*released),
                                                                             "total": value(*total)}}}, **kw)
        write_json(os.path.join(self.series, stage, "summary.json"), s)

    def box(self, k, bulk, chute_stage, flow_state="steady"):
        write_json(os.path.join(self.series, f"k{k}_ed", "summary.json"), {"flow_state": flow_state, "bulk": bulk})
        write_json(os.path.join(self.records, f"k{k}_ed.json"), {"chute": {"stage": chute_stage}})

    def test_the_released_share_and_the_box_the_record_names(self):
        self.chute("k2e6_produce", 2e6, (0.3, 0.03), (1.0, 0.04), (200.0, 10.0))
        self.box("2e6", {"B_yy": value(160.0, 5.0)}, "k2e6_produce")
        self.chute("k2e7_produce", 2e7, (0.1, 0.01), (1.0, 0.04), (180.0, 9.0))
        self.box("2e7", {"B_yy": value(150.0, 5.0)}, "k2e7_produce02")  # took a later try's phi
        self.chute("k2e7_produce02", 2e7, (0.1, 0.01), (1.0, 0.04), (180.0, 9.0), steps=500)  # not finished
        self.chute("k2e5_produce", 2e5, (0.5, 0.05), (1.0, 0.04), (300.0, 9.0))
        self.box("2e5", None, "k2e5_produce", flow_state="inelastic_collapse")
        self.chute("k2e8_relax03", 2e8, (0.08, 0.008), (1.0, 0.04), (90.0, 9.0))
        rows = {r["stage"]: r for r in self.run_table("released.py")}
        self.assertEqual(sorted(rows), ["k2e5_produce", "k2e6_produce", "k2e7_produce", "k2e8_relax03"])
        r = rows["k2e6_produce"]
        self.assertEqual((r["k_n"], r["released_share"], r["B_yy"], r["ed.B_yy"]), ("2e6", "0.300", "200.0", "160.0"))
        self.assertEqual(r["released_share.err"], f"{0.3 * np.hypot(0.1, 0.04):.3f}")  # relative errors in quadrature
        self.assertEqual(r["B_yy.de_over_ed"], "1.25")
        for stage in ("k2e7_produce", "k2e5_produce", "k2e8_relax03"):  # another try's box, a collapse, no box
            self.assertEqual((rows[stage]["ed.B_yy"], rows[stage]["B_yy.de_over_ed"]), ("", ""), stage)

    # ------------------------------------------------------------------ verdict_noise.py
    def window(self, stage, k_n, parent, t0, flow_state, rate, rng, length=50.0, finished=True):
        """A window of `length` from absolute time t0, its kinetic energy 1 + rate t plus noise of 10^-4."""
        t = t0 + np.arange(0.0, length, 0.05)
        e = 1.0 + rate * t + 1e-4 * rng.standard_normal(len(t))
        start = f"initial {os.path.join(self.series, parent, 'checkpoint.h5')}"
        s = summary(k_n, steps=1000 if finished else 400, start=start, flow_state=flow_state,
                    bulk={n: value(1.0, 0.01) for n in ("phi", "B_yy", "T_star")},
                    drifts={"kinetic_energy": {"slope": rate, "err": rate / 3}})
        write_json(os.path.join(self.series, stage, "summary.json"), s)
        write_profiles(os.path.join(self.series, stage), np.arange(3.0), series={"time": t - t0, "kinetic_energy": e})

    def test_a_chain_in_start_order_without_the_window_after_the_switch(self):
        rng = np.random.default_rng(19)
        write_json(os.path.join(self.series, "develop", "summary.json"), summary(2e5, start="pour"))
        rate = 5e-4  # 5 % per 100 of the energy at t = 0
        # folder names sort produce < relax02 < relax01's successor: the chain is the start links'
        self.window("k2e6_relax01", 2e6, "k2e5_produce", 0.0, "decelerating", rate, rng)
        self.window("k2e6_relax02", 2e6, "k2e6_relax01", 50.0, "accelerating", rate, rng)
        self.window("k2e6_produce", 2e6, "k2e6_relax02", 100.0, "steady", rate, rng, length=100.0)
        self.window("k2e6_extend", 2e6, "k2e6_produce", 200.0, "unknown", rate, rng, length=100.0)  # the chain goes on
        # at the develop's stiffness no switch: the first window stays
        self.window("k2e5_relax01", 2e5, "develop", 0.0, "steady", 0.0, rng, length=100.0)
        self.window("k2e5_produce", 2e5, "k2e5_relax01", 100.0, "steady", 0.0, rng, length=100.0)
        # a chain still running (a second try's segments after the produce, one unfinished) ends at
        # the produce, the last window that landed a row: what the row was judged on
        self.window("k2e7_relax01", 2e7, "k2e6_produce", 0.0, "steady", 0.0, rng)
        self.window("k2e7_relax02", 2e7, "k2e7_relax01", 50.0, "decelerating", 0.0, rng)
        self.window("k2e7_produce", 2e7, "k2e7_relax02", 100.0, "steady", 0.0, rng)
        self.window("k2e7_relax03", 2e7, "k2e7_produce", 150.0, "accelerating", 0.0, rng)
        self.window("k2e7_relax04", 2e7, "k2e7_relax03", 200.0, "steady", 0.0, rng, finished=False)
        self.window("k2e7_relax05", 2e7, "k2e7_relax04", 250.0, "steady", 0.0, rng)
        # a chain that arrested is reported to the segment that did; one of relax segments alone is not
        self.window("k2e8_relax01", 2e8, "k2e7_produce", 0.0, "steady", 0.0, rng)
        self.window("k2e8_relax02", 2e8, "k2e8_relax01", 50.0, "unknown", 0.0, rng)
        self.window("k2e8_relax03", 2e8, "k2e8_relax02", 100.0, "arrested", 0.0, rng)
        self.window("k5e8_relax01", 5e8, "k2e8_relax03", 0.0, "steady", 0.0, rng)
        self.window("k5e8_relax02", 5e8, "k5e8_relax01", 50.0, "steady", 0.0, rng)
        self.window("k5e8_relax03", 5e8, "k5e8_relax02", 100.0, "steady", 0.0, rng)
        rows = {r["k_n"]: r for r in self.run_table("verdict_noise.py")}
        self.assertEqual(sorted(rows), ["2e5", "2e6", "2e7", "2e8"])
        self.assertEqual((rows["2e7"]["windows"], rows["2e7"]["verdicts"]), ("2", "decelerating steady"))
        self.assertEqual((rows["2e8"]["windows"], rows["2e8"]["verdicts"]), ("2", "unknown arrested"))
        r = rows["2e6"]
        self.assertEqual((r["windows"], r["verdicts"], r["chain_time"]), ("3", "accelerating steady unknown", "250"))
        self.assertEqual(r["z"], "+3.0 +3.0 +3.0")
        # the fit's drift over its mean: rate x 100 / (1 + rate x 175), 175 the chain's mean absolute time
        expected = rate * 100 / (1 + rate * 175)
        self.assertLess(abs(float(r["drift_per_100"]) - expected), 3 * float(r["drift_per_100.err"]) + 1e-4)
        self.assertLess(float(r["drift_per_100.err"]), 0.002)
        self.assertEqual(r["chain_verdict"], "slow drift")  # 0.046 + 2 err within the tolerance 0.1
        self.assertEqual((rows["2e5"]["windows"], rows["2e5"]["chain_verdict"]), ("2", "steady"))

    # ------------------------------------------------------------------ matched.py
    def test_de_and_ed_side_by_side_with_the_fitted_distribution_and_t_own_from_a_true_rerun(self):
        edges = np.linspace(0.0, 8.0, 401)
        mid = 0.5 * (edges[1:] + edges[:-1])
        f = theory.wn_distribution(mid, 1.8, 0.7, c=0.5, unit_area=True)
        de_bulk = {n: value(v, 0.1 * abs(v)) for n, v in (("B_xx", 210.0), ("B_yy", 200.0), ("B_zz", 190.0),
                                                          ("B_xy", -95.0), ("T_star", 1.5), ("nu_star", 300.0))}
        de_bulk["phi"] = value(0.58123, 0.0004)
        ed_bulk = {n: value(v, 0.01 * abs(v)) for n, v in (("B_xx", 161.0), ("B_yy", 160.0), ("B_zz", 150.0),
                                                           ("B_xy", -70.0), ("T_star", 1.4), ("nu_star", 250.0),
                                                           ("alpha", 1.7), ("T_wn", 1.04), ("C", 0.6),
                                                           ("T_star_own", 1.3))}
        # at 2e6 the box took the second try's phi, as its record says: the first try is not the one
        write_json(os.path.join(self.series, "k2e6_produce", "summary.json"),
                   summary(2e6, bulk={**de_bulk, "B_yy": value(999.0, 1.0)}))
        for stage, k_n, rerun_t in (("k2e6_produce02", 2e6, de_bulk["T_star"]), ("k2e7_produce", 2e7, value(1.6, 0.1))):
            write_json(os.path.join(self.series, stage, "summary.json"), summary(k_n, bulk=de_bulk))
            write_profiles(os.path.join(self.series, stage), np.arange(3.0), wn=(edges, f))
            write_json(os.path.join(self.records, f"{stage}.json"), {"chain_drift": {"verdict": "slow drift"}})
            # a rerun for T*_own: the same trajectory at 2e6 (T* equal), another at 2e7
            write_json(os.path.join(self.root, "own_mean", SERIES, stage, "summary.json"),
                       {"bulk": {"T_star": rerun_t, "T_star_own": value(1.2, 0.02)}})
        self.box("2e6", ed_bulk, "k2e6_produce02")
        self.box("2e7", None, "k2e7_produce", flow_state="inelastic_collapse")
        rows = {r["k_n"]: r for r in self.run_table("matched.py")}
        r = rows["2e6"]
        self.assertEqual([r[n] for n in ("series", "e_n", "theta_deg", "particles", "phi", "chain_verdict", "ed_flow_state")],
                         [SERIES, "0.7", "25", "2000", "0.5812", "slow drift", "steady"])
        for n, de, ed in (("B_yy", "200", "160"), ("B_xy", "-95", "-70"), ("nu_star", "300", "250"),
                          ("T_star_own", "1.2", "1.3"), ("alpha", None, "1.7"), ("C", None, "0.6")):
            self.assertEqual(r[f"ed.{n}"], ed, n)
            if de:
                self.assertEqual(r[f"de.{n}"], de, n)
        self.assertAlmostEqual(float(r["de.alpha"]), 1.8, delta=0.002)  # Eq. 8 on a 0.02-wide histogram
        self.assertAlmostEqual(float(r["de.T_wn"]), 3 / 1.8 ** 2, delta=0.003)  # Eq. 9
        self.assertAlmostEqual(float(r["de.C"]), 0.5, delta=0.005)
        self.assertEqual(r["de.alpha.err"], "")
        r = rows["2e7"]
        self.assertEqual((r["ed_flow_state"], r["ed.B_yy"], r["ed.alpha"], r["de.B_yy"]), ("inelastic_collapse", "", "", "200"))
        self.assertEqual(r["de.T_star_own"], "")  # the rerun is another trajectory


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


class TemperatureBudget(unittest.TestCase):
    """temperature_budget.py on committed CSVs made to obey the energy balance exactly: the box's
    shear work is its dissipation, -B_xy = D* T*^(3/2), the chute's r times that, with a share f_n
    of it in the normal dashpots. T_chute / T_box then follows from the three factors (closure 1),
    with T* and with T_own alike (D* is per T^(3/2): the same dissipation whichever T divides it)."""

    def test_the_identity_closes_on_a_balanced_budget(self):
        with tempfile.TemporaryDirectory() as tmp:
            shutil.copy(os.path.join(SOURCE, TABLE2, "temperature_budget.py"), tmp)
            t_box, t_box_own, d_box = 1.0, 0.9, 50.0  # the box: T*, T_own, D* (per T*^1.5)
            t_chute, t_chute_own, d_chute, r, f_n = 1.3, 1.2, 40.0, 0.95, 0.6
            b_box, b_chute = -d_box * t_box ** 1.5, -d_chute * t_chute ** 1.5 / r
            key = {"series": SERIES, "k_n": "2e6"}
            write_csv(os.path.join(tmp, "matched.csv"), [{
                **key, "phi": "0.5800", "de.B_xy": b_chute, "de.B_xy.err": 1.0, "ed.B_xy": b_box, "ed.B_xy.err": 0.5,
                "de.T_star": t_chute, "de.T_star.err": 0.01, "ed.T_star": t_box, "ed.T_star.err": 0.01,
                "de.T_star_own": t_chute_own, "de.T_star_own.err": 0.01, "ed.T_star_own": t_box_own,
                "ed.T_star_own.err": 0.01}])
            write_csv(os.path.join(tmp, "ed_matched.csv"), [{**key, "bulk.D_star.mean": d_box, "bulk.D_star.err": 1.0}])
            bulk = "energy_balance.bulk."
            write_csv(os.path.join(tmp, "linear_frictionless.csv"), [{
                **key, bulk + "dissipation.normal.mean": f_n * 2.0, bulk + "dissipation.normal.err": 0.02,
                bulk + "dissipation.total.mean": 2.0, bulk + "dissipation.total.err": 0.02,
                bulk + "ratio_to_shear_work.mean": r, "bulk.D_star.mean": d_chute, "bulk.D_star.err": 1.0}])
            write_csv(os.path.join(tmp, "linear_frictionless_8000.csv"), [{"series": "other", "k_n": "2e6"}])
            out = subprocess.run([sys.executable, os.path.join(tmp, "temperature_budget.py")],
                                 capture_output=True, text=True, check=True).stdout
        rows = {r["T"]: r for r in csv.DictReader(io.StringIO(out))}
        self.assertEqual(sorted(rows), ["T_star", "T_star_own"])
        for t, ratio in (("T_star", t_chute / t_box), ("T_star_own", t_chute_own / t_box_own)):
            row = rows[t]
            self.assertAlmostEqual(float(row["T.de_over_ed"]), ratio, delta=6e-4, msg=t)
            self.assertAlmostEqual(float(row["T.identity"]), ratio, delta=6e-4, msg=t)
            self.assertEqual(row["closure"], "1.000", t)
            self.assertEqual((row["normal_share"], row["r"], row["B_xy.de_over_ed"]),
                             ("0.600", "0.950", f"{b_chute / b_box:.2f}"), t)
        # D*_n per T*^1.5: f_n D*_chute / D*_box; per T_own^1.5 each side rescaled by (T*/T_own)^1.5
        self.assertEqual(rows["T_star"]["D_star_n.de_over_ed"], f"{f_n * d_chute / d_box:.2f}")
        own = f_n * d_chute * (t_chute / t_chute_own) ** 1.5 / (d_box * (t_box / t_box_own) ** 1.5)
        self.assertEqual(rows["T_star_own"]["D_star_n.de_over_ed"], f"{own:.2f}")


class Land(unittest.TestCase):
    """land.sh on a copy of the checkout, results holding a committed row and a root holding its
    stage, and a stage of the series' 2e7 that the results have no row of (a chain still running)."""
    ROW = ("linear_frictionless_e0.8_theta23", "k2e8_produce02")  # the committed 23 deg, 2e8 row

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.checkout = os.path.join(self.tmp.name, "checkout")
        copy_checkout(SOURCE, self.checkout)
        self.root, self.results = os.path.join(self.tmp.name, "root"), os.path.join(self.tmp.name, "results")
        os.makedirs(self.results)
        family = os.path.join(TABLE2, "linear_frictionless.csv")
        with open(os.path.join(SOURCE, family), newline="") as f:  # the row as committed: it merges unchanged
            lines = f.read().splitlines(keepends=True)
        with open(os.path.join(self.results, "linear_frictionless.csv"), "w", newline="") as f:
            f.writelines([lines[0]] + [line for line in lines if line.startswith(",".join(self.ROW) + ",")])
        bulk = {"phi": value(0.58, 0.001), "coordination": value(0.5, 0.01), "B_yy": value(200.0, 10.0)}
        released = {"bulk": {"dissipation": {"released": value(0.3, 0.03), "total": value(1.0, 0.04)}}}
        for stage, k in ((self.ROW[1], 2e8), ("k2e7_produce", 2e7)):
            write_profiles(os.path.join(self.root, "table2", self.ROW[0], stage), *flat_bed())  # T* changes by 0.1
            write_json(os.path.join(self.root, "table2", self.ROW[0], stage, "summary.json"),
                       summary(k, bulk=bulk, energy_balance=released))

    def tearDown(self):
        self.tmp.cleanup()

    def land(self, *args, root=None):
        return subprocess.run(["bash", os.path.join(self.checkout, TABLE2, "land.sh"), root or self.root, self.results,
                               *args], capture_output=True, text=True)

    def changed(self, before):
        """The files of the copy's table2 folder and docs/reproduction.md that differ from those in
        `before` (not the figures: their bytes are matplotlib's, not land.sh's)."""
        out = [os.path.join("docs", "reproduction.md")]
        for dirpath, _, files in os.walk(os.path.join(self.checkout, TABLE2)):
            out += [os.path.relpath(os.path.join(dirpath, name), self.checkout) for name in files]
        return sorted(rel for rel in out if not filecmp.cmp(os.path.join(self.checkout, rel), os.path.join(before, rel),
                                                            shallow=False))

    def flatness(self):
        with open(os.path.join(self.checkout, TABLE2, "profile_flatness.csv")) as f:
            return list(csv.DictReader(f))

    def test_a_root_row_replaces_its_own_and_landing_again_changes_nothing(self):
        committed = self.flatness()
        r = self.land("--series", self.ROW[0])  # the root's 2e7 is not landed: the results have no row of it
        self.assertEqual(r.returncode, 0, r.stderr)
        changed = self.changed(SOURCE)
        self.assertIn(os.path.join(TABLE2, "profile_flatness.csv"), changed)
        self.assertTrue(set(changed) <= {os.path.join(TABLE2, n) for n in
                                         ("profile_flatness.csv", "released.csv", "table.csv", "limit.csv")} |
                        {os.path.join("docs", "reproduction.md")}, changed)
        # the (series, stiffness) is replaced whole: the first try's row, which this root lacks, goes too
        mine = lambda r: r["series"] == self.ROW[0] and r["stage"].startswith("k2e8_")
        landed = self.flatness()
        self.assertEqual([r for r in landed if not mine(r)], [r for r in committed if not mine(r)])
        self.assertEqual([r["stage"] for r in committed if mine(r)], ["k2e8_produce", "k2e8_produce02"])
        self.assertEqual([r["stage"] for r in landed if mine(r)], ["k2e8_produce02"])
        self.assertAlmostEqual(float(next(filter(mine, landed))["T_star.change"]), 0.1, delta=1e-12)
        with open(os.path.join(self.checkout, TABLE2, "released.csv")) as f:
            released = [(r["stage"], r["released_share"]) for r in csv.DictReader(f) if mine(r)]
        self.assertEqual(released, [("k2e8_produce02", "0.300")])
        once = os.path.join(self.tmp.name, "once")
        copy_checkout(self.checkout, once)
        self.assertEqual(self.land().returncode, 0)
        self.assertEqual(self.changed(once), [])

    def test_another_series_or_stiffness_leaves_the_row(self):
        for args in (("--series", "linear_frictionless_e0.8_theta24"), ("--stiffness", "2e7")):
            r = self.land(*args)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(self.changed(SOURCE), [], args)

    def test_bad_input_exits_2_and_changes_nothing(self):
        with open(os.path.join(self.results, "other.csv"), "w") as f:
            f.write("series,stage,phi\nC,develop,0.5\n")  # no stiffness to merge by
        r = self.land()
        self.assertEqual(r.returncode, 2)
        self.assertIn("other.csv, line 2: expected a series and a stiffness", r.stderr)
        r = self.land(root=self.results)
        self.assertEqual(r.returncode, 2)
        self.assertIn("has no table2/", r.stderr)
        self.assertEqual(self.changed(SOURCE), [])


if __name__ == "__main__":
    unittest.main()

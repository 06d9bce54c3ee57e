#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The small tabulating scripts of tests/regression/table2, each on synthetic inputs with a known
answer worked out by hand, run as the campaign runs them (a subprocess, its stdout parsed).
- contact_flux/tabulate.py: a chute of two snapshots (one pair approaching along y, its gap and
  speed known) and a box of three checkpoints, one of them of the equilibration (integers/stage
  0, left out): φ, N(ε), the flux per unit strain and <n_x n_y> with their errors over the states;
  the chute's counted rate is 2 ν* (ν* counts a collision once), the box's its collision_rate
  over its shear rate (per unit strain);
  --profile writes every shell's g(r), the pair's shell at its hand-computed value.
- long_relax/tabulate.py: --campaign puts the relax segments (two digits, with --suffix only the
  suffixed ones), the produce and the continuation's seg* in time order, times from steps x dt
  (equilibration included); a segment stopped before its end, missing or failed ends the table,
  later ones are not listed; a missing energy balance or wall_s is an empty field; --label over explicit folders.
- low_angle/tabulate.py: start ("pour" or the initial's SERIES/STAGE), e_n, angle, the first and
  the last progress line of a log appended to twice, the bulk at the end, a null error empty; a
  run without progress lines is an error (one line, exit 2, nothing written), not a row of blanks.
- finite_size/parted.py: a tiled checkpoint (ids stored shuffled) whose copies repeat each
  particle's x fluctuation (+1), negate its y one (-1), are independent in z, after each 1 d
  bin's mean is taken off; pairs with a frozen copy left out; the copy 2 d higher (rms 2.00), a
  random particle of the next tile as the seed-1 permutation puts it; ids not 0 .. N-1: exit 1.
- spin_balance/balance.py: the flux the torques imply, summed from the top of the bed, bin by bin.
- ed_table.py: rows sorted by (e_n, phi) whatever the folder names, mu the per-block
  bulk.mu where there is one, else -B_xy/B_yy with the relative errors in quadrature; a failed
  box (bulk null) a row with its failure, the strain it failed at and no values; --e-n keeps one
  e_n; a folder without summary.json is no row; the provenance is $BAGNOLD's path and SHA-256;
  a box laid out as a campaign stage (ROOT/<series>/k<K>_ed_long_s<seed>) a row of that series
  and k_n, its production strain its sim_time x shear rate.
About 2 s.
Usage: test_table2_tabulate.py"""
import csv
import io
import json
import math
import os
import re
import socket
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np
from synthetic_root import value, write_json

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TABLE2 = os.path.join(SOURCE, "tests", "regression", "table2")
SERIES = "linear_frictionless_e0.7_theta25"  # in no committed list


def run(script, *args, env=None, check=True):
    r = subprocess.run([sys.executable, os.path.join(TABLE2, script), *args], capture_output=True, text=True,
                       env=None if env is None else {**os.environ, **env})
    if check and r.returncode:
        raise AssertionError(f"{script}: exit {r.returncode}: {r.stderr}")
    return r


def rows_of(text):
    return list(csv.DictReader(io.StringIO(text)))


class Case(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def close(self, row, name, expected, rel=1e-4, abs_=1e-12):
        """A value printed with 5 significant digits (%.5g): within 1e-4 of its own size."""
        self.assertLessEqual(abs(float(row[name]) - expected), rel * abs(expected) + abs_, f"{name}: {row[name]}")


# ---------------------------------------------------------------------- contact_flux/tabulate.py
GAMMADOT = 0.5  # the chute's u_x = 0.5 y


def chute_snapshot(group, gap, a):
    """A frozen base particle (raw y -0.5: the base's top at 0) and a pair along y at heights 10
    and 11 + gap, in the bulk's inner part [6.5, 29.5), moving on the line u_x = 0.5 y and
    towards each other at +-a in y: w_n = -2a for each of the two ordered pairs."""
    y0, y1 = 10.0, 11.0 + gap
    group["position"] = np.array([[3.0, -0.5, 3.0], [7.0, y0, 7.0], [7.0, y1, 7.0]])
    group["velocity"] = np.array([[0.0, 0.0, 0.0], [GAMMADOT * y0, a, 0.0], [GAMMADOT * y1, -a, 0.0]])
    group["frozen"] = np.array([1, 0, 0], dtype=np.uint8)
    group["diameter"] = np.ones(3)


def box_checkpoint(path, stage, a, lone=True):
    """A shear box of side 8 (γ̇ = 2): a pair along (1, 1, 0)/√2 at gap 1.5e-5 about (4, 4, 4),
    approaching at +-a along it, and a lone particle far from both (lone=False: two lone ones)."""
    n = np.array([1.0, 1.0, 0.0]) / math.sqrt(2.0)
    s = 1.0 + 1.5e-5
    c = np.array([4.0, 4.0, 4.0])
    if lone:
        r = np.array([c - 0.5 * s * n, c + 0.5 * s * n, [0.5, 4.0, 0.5]])
        v = np.array([a * n, -a * n, [0.0, 0.0, 0.0]])
    else:
        r, v = np.array([[0.5, 4.0, 0.5], [4.0, 4.0, 4.0]]), np.zeros((2, 3))
    with h5py.File(path, "w") as f:
        f["integers/stage"] = np.array([stage], dtype=np.uint64)
        f["reals/box_length"], f["reals/time"] = np.array([8.0]), np.array([0.0])
        f["reals/position"], f["reals/velocity"], f["reals/own_time"] = r, v, np.zeros(len(r))
        f.create_group("attributes").attrs["scene"] = "[shear_box]\nphi = 0.5\nshear_rate = 2.0\n"


class ContactFlux(Case):
    def test_the_chute_and_the_box_rows_and_the_states_they_are_over(self):
        out = os.path.join(self.root, "contact_flux")
        chute = os.path.join(out, "chute24k2e6")
        os.makedirs(chute)
        with h5py.File(os.path.join(chute, "snapshots.h5"), "w") as f:
            f.attrs["box_x"], f.attrs["box_z"] = 20.0, 20.0
            chute_snapshot(f.create_group("snapshots/0"), 1.5e-5, 1e-5)  # within 2e-5 of contact
            chute_snapshot(f.create_group("snapshots/100"), 7e-5, 2e-5)  # within 1e-4, not 2e-5
        write_json(os.path.join(chute, "summary.json"), {
            "scene": {"diagnostics": {"bulk": [5.0, 31.0]}}, "wall_s": 12.5,
            "bulk": {"nu_star": value(300.0, 10.0), "T_star": value(0.8, 0.01)}})
        box = os.path.join(out, "box0.5614")
        os.makedirs(box + ".states")
        box_checkpoint(os.path.join(box + ".states", "1000.h5"), 0, 9e-5, lone=False)  # equilibration: not a state
        box_checkpoint(os.path.join(box + ".states", "2000.h5"), 1, 1.5e-5)
        box_checkpoint(os.path.join(box + ".states", "3000.h5"), 2, 4.5e-5)
        write_json(os.path.join(box, "summary.json"), {  # collisions per particle per unit time at γ̇ = 2
            "scene": {"shear_box": {"shear_rate": 2.0}}, "wall_s": 100.0,
            "bulk": {"collision_rate": value(1000.0, 18.0), "T_star": value(0.805, 0.003)}})
        profile = os.path.join(self.root, "g_profile.csv")
        r = run(os.path.join("contact_flux", "tabulate.py"), "chute24k2e6", "box0.5614", "--root", self.root,
                "--profile", profile)
        rows = {row["run"]: row for row in rows_of(r.stdout)}
        self.assertEqual(sorted(rows), ["box0.5614", "chute24k2e6"])
        commit = subprocess.run(["git", "-C", TABLE2, "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True).stdout.strip()

        c = rows["chute24k2e6"]
        self.assertEqual((c["kind"], c["states"], c["checkout_commit"]), ("chute", "2", commit))
        # two centres in the bulk [5, 31) of a 20 x 20 base: n = 2 / (20 x 20 x 26)
        self.close(c, "phi", 2.0 / (20 * 20 * 26) * math.pi / 6.0)
        # N(ε) = 2 ordered pairs / 2 centres = 1 where the gap is below ε: (1 + 0) / 2 at 2e-5
        self.close(c, "near_2e-05", 0.5)
        self.close(c, "near_2e-05.err", 0.5)  # std (ddof 1) / sqrt 2 of 1 and 0
        for name in ("near_0.0001", "near_0.001"):
            self.close(c, name, 1.0)
            self.close(c, name + ".err", 0.0, abs_=1e-9)
        # flux per centre 2 (2a) / 2 = 2a, per unit strain / (ε γ̇): 2 and 0 at 2e-5, 0.4 and 0.8 at 1e-4
        for gap, mean, err in (("2e-05", 1.0, 1.0), ("0.0001", 0.6, 0.2), ("0.001", 0.06, 0.02)):
            self.close(c, f"rate_{gap}", mean)
            self.close(c, f"rate_{gap}.err", err)
        self.close(c, "lean_0.0001", 0.0, abs_=1e-9)  # along y: n_x n_y = 0
        self.close(c, "below_d", 0.0)
        self.close(c, "counted_rate", 600.0)  # 2 ν*
        self.close(c, "counted_rate.err", 20.0)
        self.close(c, "T_star", 0.8)
        self.close(c, "wall_s", 12.5)

        b = rows["box0.5614"]
        self.assertEqual((b["kind"], b["states"]), ("box", "2"))  # the stage-0 checkpoint is not one
        self.close(b, "phi", 3.0 / 8 ** 3 * math.pi / 6.0)  # the stage-0 state has 2 particles
        for gap in ("2e-05", "0.0001", "0.001"):
            self.close(b, f"near_{gap}", 2.0 / 3.0)  # 2 ordered pairs over 3 centres, in both states
            self.close(b, f"near_{gap}.err", 0.0, abs_=1e-9)
        # flux per centre 4a / 3 over ε γ̇ (γ̇ = 2): a = 1.5e-5 and 4.5e-5 give 0.5 and 1.5 at 2e-5
        for gap, mean, err in (("2e-05", 1.0, 0.5), ("0.0001", 0.2, 0.1), ("0.001", 0.02, 0.01)):
            self.close(b, f"rate_{gap}", mean)
            self.close(b, f"rate_{gap}.err", err)
        self.close(b, "lean_0.0001", 0.5)  # along the diagonal: n_x n_y = 1/2
        self.close(b, "lean_0.0001.err", 0.0, abs_=1e-9)
        self.close(b, "counted_rate", 500.0)  # the box's own count per unit strain
        self.close(b, "counted_rate.err", 9.0)
        self.close(b, "T_star.err", 0.003)
        self.close(b, "wall_s", 100.0)

        with open(profile) as f:
            shells = [row for row in csv.DictReader(f)]
        self.assertEqual([row["case"] for row in shells], ["chute24k2e6"] * 17 + ["box0.5614"] * 17)
        # the pair's shell [d + 1e-5, d + 2e-5) in the box: 2 pairs / (3 centres n 4π/3 (r2³ - r1³))
        shell = next(row for row in shells if row["case"] == "box0.5614" and row["r_lo"] == "1.00001")
        self.assertEqual(shell["r_hi"], "1.00002")
        g = 2.0 / (3 * (3.0 / 8 ** 3) * 4.0 * math.pi / 3.0 * (1.00002 ** 3 - 1.00001 ** 3))
        self.close(shell, "g", g)


# ---------------------------------------------------------------------- long_relax/tabulate.py
def segment(path, steps, dt, equilibrate=0, run_steps=None, flow_state="accelerating", phi=0.55, eb=True, wall=10.0):
    """A chute segment's summary.json: run_steps (default steps - equilibrate) of its scene's run,
    steps done; every bulk value's error a tenth of it."""
    bulk = {n: value(x, 0.1 * abs(x)) for n, x in (("phi", phi), ("T_star", 0.79), ("B_yy", 98.5), ("B_xy", -43.25),
                                                    ("tan_theta_measured", 0.4385), ("coordination", 0.0397))}
    s = {"steps": steps, "flow_state": flow_state, "bulk": bulk,
         "scene": {"run": {"equilibrate_steps": equilibrate, "steps": steps - equilibrate if run_steps is None else run_steps},
                   "resolved": {"dt": dt}},
         "drifts": {"kinetic_energy": {"slope": 0.0898738564984007, "err": 0.0173},
                    "mass_flux": {"slope": 0.044, "err": 0.0118}}}
    if eb:
        s["energy_balance"] = {"bed": {"ratio": value(0.9664, 0.0533), "ratio_with_storage": value(0.9887, 0.0415)}}
    if wall is not None:
        s["wall_s"] = wall
    write_json(os.path.join(path, "summary.json"), s)


class LongRelax(Case):
    def test_the_campaign_segments_in_time_order_up_to_one_stopped_before_its_end(self):
        stages = os.path.join(self.root, "table2", SERIES)
        segs = os.path.join(self.root, "long_relax", f"{SERIES}_k2e8")
        segment(os.path.join(stages, "k2e8_relax01.cap200"), 500000, 9.9996e-05, phi=0.5597306625947355)
        segment(os.path.join(stages, "k2e8_relax02.cap200"), 400000, 1.25e-4, eb=False, wall=None)
        segment(os.path.join(stages, "k2e8_produce.cap200"), 1100000, 1e-4, equilibrate=100000, flow_state="steady")
        for stage in ("k2e8_relax01", "k2e8_relax03", "k2e8_produce", "k2e8_relax3.cap200", "k2e7_relax01.cap200"):
            segment(os.path.join(stages, stage), 500000, 1e-4)  # not moved aside, one digit, another stiffness
        segment(os.path.join(segs, "seg01"), 500000, 1e-4, flow_state="unknown")
        segment(os.path.join(segs, "seg02"), 300000, 1e-4)
        segment(os.path.join(segs, "seg03"), 200000, 1e-4, run_steps=500000)  # stopped: resumes by --restart
        segment(os.path.join(segs, "seg04"), 500000, 1e-4)  # after the stop: not a segment of the table yet
        with open(os.path.join(segs, "seg01.log"), "w") as f:
            f.write("a log\n")
        r = run(os.path.join("long_relax", "tabulate.py"), "--header", "--campaign", SERIES, "2e8",
                "--suffix", ".cap200", "--root", self.root)
        rows = rows_of(r.stdout)
        self.assertEqual([row["segment"] for row in rows],
                         ["k2e8_relax01.cap200", "k2e8_relax02.cap200", "k2e8_produce.cap200", "seg01", "seg02"])
        self.assertEqual({(row["series"], row["k_n"]) for row in rows}, {(SERIES, "2e8")})
        # 500000 x 9.9996e-5 = 49.998, 400000 x 1.25e-4 = 50, (100000 + 1000000) x 1e-4 = 110, 50, 30
        self.assertEqual([(row["t_start"], row["t_end"]) for row in rows],
                         [("0.0", "49.998"), ("49.998", "99.998"), ("99.998", "209.998"), ("209.998", "259.998"),
                          ("259.998", "289.998")])
        self.assertEqual([row["flow_state"] for row in rows], ["accelerating", "accelerating", "steady", "unknown",
                                                               "accelerating"])
        first, second = rows[0], rows[1]
        self.assertEqual(float(first["phi"]), 0.5597306625947355)  # as summary.json holds it
        self.assertEqual(float(first["phi.err"]), 0.1 * 0.5597306625947355)
        self.assertEqual((float(first["B_xy"]), float(first["drift.kinetic_energy.slope"])), (-43.25, 0.0898738564984007))
        self.assertEqual((first["energy_balance.bed.ratio_with_storage"], first["wall_s"]), ("0.9887", "10.0"))
        for name in ("energy_balance.bed.ratio", "energy_balance.bed.ratio.err", "wall_s"):
            self.assertEqual(second[name], "", name)  # none in its summary
        # without --header the same rows alone (to append to the table)
        bare = run(os.path.join("long_relax", "tabulate.py"), "--campaign", SERIES, "2e8", "--suffix", ".cap200",
                   "--root", self.root)
        self.assertEqual(bare.stdout.splitlines(), r.stdout.splitlines()[1:])

    def test_explicit_folders_with_a_label(self):
        a, b = os.path.join(self.root, "en09", "seg01"), os.path.join(self.root, "en09", "seg02")
        segment(a, 250000, 2e-4)
        segment(b, 500000, 1e-4)
        r = run(os.path.join("long_relax", "tabulate.py"), "--header", "--label", "en09_theta21,2e5", a, b,
                os.path.join(self.root, "en09", "seg03"))  # not made yet: no summary, no row
        rows = rows_of(r.stdout)
        self.assertEqual([(row["series"], row["k_n"], row["segment"], row["t_start"], row["t_end"]) for row in rows],
                         [("en09_theta21", "2e5", "seg01", "0.0", "50.0"), ("en09_theta21", "2e5", "seg02", "50.0", "100.0")])

    def test_a_missing_or_failed_segment_ends_the_history(self):
        """Its length is not known (missing) or not a flow's (failed): later times would be wrong."""
        a, b, c = (os.path.join(self.root, "en09", f"seg0{i}") for i in (1, 2, 3))
        for d in (a, c):
            segment(d, 500000, 1e-4)
        label = lambda *dirs: [row["segment"] for row in rows_of(run(  # noqa: E731
            os.path.join("long_relax", "tabulate.py"), "--header", "--label", "en09_theta21,2e5", *dirs).stdout)]
        self.assertEqual(label(a, b, c), ["seg01"])  # seg02 not made
        segment(b, 500000, 1e-4)
        self.assertEqual(label(a, b, c), ["seg01", "seg02", "seg03"])
        with open(os.path.join(b, "summary.json")) as f:
            failed = dict(json.load(f), failure="overlap beyond 5 % of d")
        write_json(os.path.join(b, "summary.json"), failed)
        self.assertEqual(label(a, b, c), ["seg01"])


# ---------------------------------------------------------------------- low_angle/tabulate.py
HEADER = "      step       time  KE/particle     U_mean    overlap    p-steps/s       ETA\n"


def low_angle_run(path, start, log_lines, theta=22.0, temperature=None, phi_err=0.00071):
    chute = {"angle_deg": theta}
    if temperature is not None:
        chute["initial_temperature"] = temperature
    write_json(os.path.join(path, "summary.json"), {
        "start": start, "flow_state": "decelerating", "scene": {"chute": chute, "particles": {"count": 2000}},
        "integration": {"restitution_reference": 0.7999973575828806},
        "drifts": {"kinetic_energy": {"slope": -1.2344, "err": 0.3906}},
        "bulk": {"phi": value(0.58823, phi_err), "coordination": value(2.6314, 0.01), "B_yy": value(279201.3, 9000.0),
                 "q6": value(0.02031, 0.001)}})
    with open(path + ".log", "w") as f:
        f.writelines(log_lines)


class LowAngle(Case):
    def test_the_start_and_the_progress_lines_of_each_run(self):
        tilt, rest = os.path.join(self.root, "low_angle", "tilt22"), os.path.join(self.root, "low_angle", "rest21")
        start = "initial /work/campaign/table2/linear_frictionless_e0.8_theta24/k2e5_produce/checkpoint.h5"
        low_angle_run(tilt, start, [  # appended to by an extension: both parts' lines count
            "chute: 2000 flowing particles, base 10 d x 5 d, theta = 22 deg\n", f"start: {start} at step 0 on 1 rank\n",
            HEADER, "    100000      9.960  2.85000e+01     7.0587   5.67e-03    2.258e+07        9s\n",
            "    200000     19.919  1.50000e+01     5.2500   5.88e-03    2.333e+07        0s\n",
            "done: 200000 steps of 2000 particles, flow decelerating; results in /x/tilt22/\n",
            "start: restart at step 200000\n", HEADER,
            "    300000     29.879  5.51234e+00     2.1234   3.14e-03    1.836e+07        0s\n"])
        low_angle_run(rest, "pour", [HEADER, "    100000      9.960  1.05700e-01     0.2304   5.67e-03    2.258e+07        9s\n",
                                     "   2000000    199.200  5.99800e-02    -0.0123   5.67e-03    2.258e+07        0s\n"],
                      theta=21.0, temperature=2.0, phi_err=None)
        rows = rows_of(run(os.path.join("low_angle", "tabulate.py"), tilt, rest + "/").stdout)
        self.assertEqual([row["case"] for row in rows], ["tilt22", "rest21"])
        t, r = rows
        expected = {"theta_deg": "22.0", "e_n": "0.80", "particles": "2000",
                    "start": "initial linear_frictionless_e0.8_theta24/k2e5_produce", "initial_temperature": "0.0",
                    "time": "29.9", "flow_state": "decelerating", "drift.kinetic_energy.slope": "-1.234",
                    "drift.kinetic_energy.err": "0.391", "KE_first": "28.5", "KE_last": "5.512", "U_mean_last": "2.123",
                    "phi": "0.5882", "phi.err": "0.0007", "coordination": "2.631", "B_yy": "2.792e+05", "q6": "0.0203"}
        self.assertEqual({k: t[k] for k in expected}, expected)
        self.assertEqual((r["theta_deg"], r["start"], r["initial_temperature"], r["time"], r["KE_first"], r["KE_last"],
                          r["U_mean_last"], r["phi.err"]), ("21.0", "pour", "2.0", "199.2", "0.1057", "0.05998", "-0.0123", ""))

    def test_a_run_without_progress_lines_is_an_error(self):
        d = os.path.join(self.root, "low_angle", "rest22")
        low_angle_run(d, "pour", [HEADER, "done: 0 steps\n"])
        r = run(os.path.join("low_angle", "tabulate.py"), d, check=False)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stdout, "")  # every row is made before any is written: no partial table
        self.assertEqual(len(r.stderr.splitlines()), 1)
        self.assertIn("rest22.log: no progress lines", r.stderr)


# ---------------------------------------------------------------------- finite_size/parted.py
STRIDE = 30  # particles per tile: 6 base + 24 flowing


def tiled(path, ids=None, seed=5):
    """4 tiles of 30 (ids tile x 30 + j, stored shuffled). Tiles 0 and 1: j < 6 base (frozen);
    tile 0's j = 6 ... 28 flow in the bins 10 and 11 (by the parity of j), j = 29 alone in bin 15
    with its copy frozen (no pair); tile 1's copies 2 d higher (bins 12, 13), their velocity
    fluctuations x: the same, y: negated, z: new; each bin of tile 1 offset by its own mean
    velocity. Tiles 2 and 3 flow in bins 20-23 of their own. Returns the arrays (by id) and the
    expected correlation in z, from the bins as built."""
    rng = np.random.default_rng(seed)
    n = 4 * STRIDE
    x, v, frozen = np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(n, dtype=np.uint64)
    j = np.arange(STRIDE)
    base = j < 6
    y0 = 10.2 + (j % 2) + 0.02 * j
    y0[29] = 15.5
    x[:STRIDE] = np.column_stack([0.3 * j, y0, 0.1 * j])
    x[:STRIDE][base, 1] = 0.5
    v[:STRIDE] = rng.normal(size=(STRIDE, 3)) + np.array([2.0, 0.0, 0.0]) * y0[:, None]
    tile1 = slice(STRIDE, 2 * STRIDE)
    x[tile1] = x[:STRIDE] + np.array([10.0, 2.0, 0.0])
    offset = np.where(j % 2 == 0, 1.0, -1.0)[:, None] * np.array([3.0, 0.7, -0.4])
    v[tile1] = np.column_stack([v[:STRIDE, 0], -v[:STRIDE, 1], rng.normal(size=STRIDE)]) + offset
    frozen[:2 * STRIDE] = np.tile(base, 2)
    frozen[STRIDE + 29] = 1
    x[STRIDE + 29, 1] = 0.5
    for t in (2, 3):
        k = slice(t * STRIDE, (t + 1) * STRIDE)
        x[k] = np.column_stack([0.3 * j, 20.1 + 0.13 * j, 5.0 + 0.1 * j])
        v[k] = rng.normal(size=(STRIDE, 3))
        frozen[k] = base
    order = rng.permutation(n)
    with h5py.File(path, "w") as f:
        f["integers/id"] = (np.arange(n, dtype=np.uint64) if ids is None else ids)[order]
        f["reals/position"], f["reals/velocity"], f["integers/frozen"] = x[order], v[order], frozen[order]
    # by hand: the pairs are j = 6 ... 28; the bins hold the same j in both tiles (parity)
    pairs = np.arange(6, 29)
    uz = []
    for tile in (0, 1):
        z = v[tile * STRIDE + pairs, 2].copy()
        for parity in (0, 1):
            z[pairs % 2 == parity] -= z[pairs % 2 == parity].mean()
        uz.append(z)
    return x, np.corrcoef(uz[0], uz[1])[0, 1]


class Parted(Case):
    def test_the_copies_correlation_and_height_difference(self):
        path = os.path.join(self.root, "checkpoint.h5")
        x, corr_z = tiled(path)
        out = run(os.path.join("finite_size", "parted.py"), path).stdout
        lines = out.splitlines()
        self.assertEqual(lines[0], f"pairs 23 (1/sqrt: {23 ** -0.5:.3f})")  # j = 29's copy is frozen
        self.assertEqual(lines[1], "velocity fluctuation correlation, x: +1.000")
        self.assertEqual(lines[2], "velocity fluctuation correlation, y: -1.000")
        z = float(re.fullmatch(r"velocity fluctuation correlation, z: ([+-][\d.]+)", lines[3])[1])
        self.assertLessEqual(abs(z - corr_z), 0.0005 + 1e-12)
        self.assertLess(abs(z), 3 * 23 ** -0.5)
        a = np.arange(6, 29)
        r = np.random.default_rng(1).permutation(a) + STRIDE  # the script's random partner, in the next tile
        rand = np.sqrt(np.mean((x[r, 1] - x[a, 1]) ** 2))
        m = re.fullmatch(r"rms height difference: to the copy ([\d.]+) d, to a random particle ([\d.]+) d", lines[4])
        self.assertEqual(m[1], "2.00")
        self.assertLessEqual(abs(float(m[2]) - rand), 0.005 + 1e-12)
        self.assertGreater(float(m[2]), 2.0)
        self.assertEqual(len(lines), 5)

    def test_ids_not_those_of_a_tiled_run(self):
        path = os.path.join(self.root, "checkpoint.h5")
        ids = np.arange(4 * STRIDE, dtype=np.uint64)
        ids[7] = 1000  # one id missing
        tiled(path, ids=ids)
        r = run(os.path.join("finite_size", "parted.py"), path, check=False)
        self.assertEqual(r.returncode, 1)
        self.assertIn("expected the ids 0 .. N-1 of a tiled run", r.stderr)
        self.assertEqual(r.stdout, "")


# ---------------------------------------------------------------------- ed_table.py
def box_summary(root, name, e_n, phi, bulk, failure=None, order="random", seed=1, shear_rate=1.0):
    s = {"scene": {"shear_box": {"e_n": e_n, "phi": phi, "shear_rate": shear_rate}, "run": {"seed": seed}},
         "flow_state": "steady", "collisions": 120000000, "particles": 2000, "wall_s": 241.5, "sim_time": 40.0,
         "bulk": bulk, "drifts": {"pressure": {"slope": 0.003, "err": 0.002}}}
    if order is not None:
        s["order"] = order
    if failure is not None:
        s["failure"], s["flow_state"], s["collisions"], s["sim_time"] = failure, "inelastic_collapse", 0, 0.0
    write_json(os.path.join(root, name, "summary.json"), s)


class EdMuScan(Case):
    def setUp(self):
        super().setUp()
        self.scan = os.path.join(self.root, "ed_mu_scan")
        self.binary = os.path.join(self.root, "bagnold-abc")
        with open(self.binary, "wb") as f:
            f.write(b"abc")  # SHA-256 of "abc" (FIPS 180-2's example)
        self.sha = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        # folder names that sort otherwise than (e_n, phi)
        box_summary(self.scan, "a_e0.8_phi0.530", 0.8, 0.53, {"B_xy": value(-13.0, 0.04), "B_yy": value(29.0, 0.07),
                                                              "mu": value(0.4465, 0.0007), "phi": value(0.53, 0.0)})
        box_summary(self.scan, "b_e0.8_phi0.520", 0.8, 0.52, {"B_xy": value(-10.0, 0.5), "B_yy": value(25.0, 1.0),
                                                              "phi": value(0.52, 0.0)}, order=None)  # older: no mu
        box_summary(self.scan, "c_e0.6_phi0.580", 0.6, 0.58, None, failure="inelastic collapse at t = 12")
        box_summary(self.scan, "d_e0.6_phi0.550", 0.6, 0.55, {"B_xy": value(-24.0, 0.3), "B_yy": value(52.0, 0.5),
                                                              "mu": value(0.47, 0.0014), "phi": value(0.55, 0.0)})
        os.makedirs(os.path.join(self.scan, "e0.8_phi0.575"))  # still running: no summary yet

    def table(self, *args):
        return rows_of(run("ed_table.py", self.scan, *args, env={"BAGNOLD": self.binary}).stdout)

    def test_mu_per_block_or_from_the_bagnold_coefficients(self):
        rows = self.table()
        self.assertEqual([(r["e_n"], r["phi"], r["stage"]) for r in rows],
                         [("0.6", "0.55", "d_e0.6_phi0.550"), ("0.6", "0.58", "c_e0.6_phi0.580"),
                          ("0.8", "0.52", "b_e0.8_phi0.520"), ("0.8", "0.53", "a_e0.8_phi0.530")])
        d, c, b, a = rows
        # per block where the summary has it
        self.assertEqual((float(a["mu.mean"]), float(a["mu.err"])), (0.4465, 0.0007))
        self.assertEqual((float(d["mu.mean"]), float(d["mu.err"])), (0.47, 0.0014))
        # -B_xy/B_yy = 10/25 = 0.4, its relative errors 0.5/10 and 1/25 in quadrature
        self.assertAlmostEqual(float(b["mu.mean"]), 0.4, delta=1e-12)
        self.assertAlmostEqual(float(b["mu.err"]), 0.4 * math.hypot(0.05, 0.04), delta=1e-12)
        self.assertEqual((b["series"], b["family"], b["seed"], b["order"], b["collisions"], b["particles"]),
                         ("ed_mu_scan_e0.8", "event_driven", "1", "", "120000000", "2000"))
        self.assertEqual((a["bulk.B_yy.mean"], a["bulk.mu.err"], a["drift.pressure.slope"], a["wall_s"]),
                         ("29.0", "0.0007", "0.003", "241.5"))
        self.assertEqual((a["production_strain"], a["collapse_strain"]), ("40.0", ""))
        # the failed box: its failure, no values
        self.assertEqual((c["series"], c["flow_state"], c["failure"]),
                         ("ed_mu_scan_e0.6", "inelastic_collapse", "inelastic collapse at t = 12"))
        for name in ("mu.mean", "mu.err", "bulk.B_yy.mean", "bulk.phi.mean", "drift.pressure.slope",
                     "production_strain", "collisions"):
            self.assertEqual(c[name], "", name)
        self.assertEqual(float(c["collapse_strain"]), 12.0)
        self.assertEqual(a["failure"], "")
        for r in rows:
            self.assertEqual((r["host"], r["bagnold"], r["bagnold_sha256"]), (socket.gethostname(), self.binary, self.sha))

    def test_a_box_laid_out_as_a_campaign_stage(self):
        # ed_long.sh's layout; the engine's stalled-clock line, at shear rate 2: strain 2 t.
        series = os.path.join(self.scan, SERIES)
        box_summary(series, "k2e7_ed_long_s2", 0.6, 0.5713, {"B_xy": value(-230.0, 4.0), "B_yy": value(500.0, 9.0),
                                                          "phi": value(0.5713, 0.0)},
                    seed=2, shear_rate=2.0)
        box_summary(series, "k2e7_ed_long_s1", 0.6, 0.5713, None, shear_rate=2.0,
                    failure="inelastic collapse: the clock advanced 4.6e-09 per collision over collisions "
                            "18660000-18670000 (t = 0.883005), below 0.001 of its 4.7e-06 per collision")
        rows = [r for r in self.table("--e-n", "0.6") if r["series"] == SERIES]
        self.assertEqual([(r["stage"], r["k_n"], r["seed"]) for r in rows],
                         [("k2e7_ed_long_s1", "20000000.0", "1"), ("k2e7_ed_long_s2", "20000000.0", "2")])
        self.assertEqual((float(rows[0]["collapse_strain"]), rows[0]["production_strain"]), (2 * 0.883005, ""))
        self.assertEqual((rows[1]["production_strain"], rows[1]["collapse_strain"], rows[1]["bulk.B_yy.mean"]),
                         ("80.0", "", "500.0"))

    def test_one_e_n(self):
        rows = self.table("--e-n", "0.8")
        self.assertEqual([r["stage"] for r in rows], ["b_e0.8_phi0.520", "a_e0.8_phi0.530"])
        self.assertNotIn("failure", rows[0])  # the only failure was of the other e_n
        rows = self.table("--e-n", "0.6")
        self.assertEqual([r["stage"] for r in rows], ["d_e0.6_phi0.550", "c_e0.6_phi0.580"])


# ---------------------------------------------------------------------- spin_balance/balance.py
class SpinBalance(Case):
    def test_the_flux_the_torques_imply_is_what_they_add_up_to_from_the_top(self):
        # Ten filled bins of 1 d under two empty ones, each with the torque -0.02: the flux just
        # above bin b is 0.02 (9 - b) (J = 0 above the bed, dJ/dy = tau), at its centre half a bin
        # more; the measured flux, excess and phi are passed on as they are.
        folder = os.path.join(self.root, SERIES, "k2e5_continued")
        os.makedirs(folder)
        y = np.arange(12) + 0.5
        number = np.where(y < 10, 50.0, 0.0)
        spin = np.zeros((12, 3))
        spin[:, 2] = -0.05 - 0.001
        with h5py.File(os.path.join(folder, "profiles.h5"), "w") as f:
            for name, data in (("y", y), ("phi", np.where(y < 10, 0.58, np.nan)), ("number", number),
                               ("gammadot", np.full(12, 0.1)), ("spin", spin),
                               ("spin_flux", np.column_stack([np.zeros(12), np.zeros(12), 0.01 * y])),
                               ("torque", np.column_stack([np.zeros(12), np.zeros(12), np.where(y < 10, -0.02, np.nan)]))):
                f[name] = data
        rows = rows_of(run("spin_balance/balance.py", folder).stdout)
        self.assertEqual([float(r["y"]) for r in rows], list(y[:10]))
        for r in rows:
            b = float(r["y"]) - 0.5
            self.assertEqual(r["series"], SERIES)
            self.assertAlmostEqual(float(r["spin_flux_from_torque"]), 0.02 * (9 - b + 0.5), delta=1e-12)
            self.assertAlmostEqual(float(r["excess"]), -0.001, delta=1e-12)
            self.assertAlmostEqual(float(r["spin_flux"]), 0.01 * float(r["y"]), delta=1e-12)
            self.assertEqual(float(r["torque"]), -0.02)


if __name__ == "__main__":
    unittest.main()

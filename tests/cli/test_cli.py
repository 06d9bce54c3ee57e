#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The command line as a user meets it: exit codes, one-line errors, nothing written on bad input,
a numerical blow-up detected and named, and the output contract of a small run.
Usage: test_cli.py BAGNOLD_BINARY INPUT_DIR"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

BINARY, INPUT = sys.argv[1], sys.argv[2]
SMALL = ["--set", "particles.count=150", "--set", "box.base_x=5", "--set", "box.base_z=5",
         "--set", "run.thermo_every=100", "--set", "run.initial=\"\""]


def bagnold(*args, cwd=None):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, timeout=300, cwd=cwd)


class BadInput(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.tmp.name, "out")

    def tearDown(self):
        self.tmp.cleanup()

    def scene(self, text):
        path = os.path.join(self.tmp.name, "scene.toml")
        with open(path, "w") as f:
            f.write(text)
        return path

    def assert_refused(self, result, *fragments):
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = result.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        for fragment in fragments:
            self.assertIn(fragment, lines[0])
        self.assertFalse(os.path.exists(self.out), "bad input must write nothing")

    def test_misspelled_key_names_file_line_key_and_suggestion(self):
        path = self.scene("[contact]\nk_n = 2e5\nkn = 5\n")
        self.assert_refused(bagnold("run", path, "--out", self.out), "scene.toml:3", "contact.kn",
                            "contact.k_n")

    def test_both_restitution_and_damping(self):
        path = self.scene("[contact]\ne_n = 0.8\ngamma_n = 50.0\n")
        self.assert_refused(bagnold("run", path, "--out", self.out), "e_n", "gamma_n")

    def test_out_of_range_values(self):
        for key, value in [("contact.k_n", "-1"), ("contact.e_n", "1.5"), ("chute.angle_deg", "95"),
                           ("run.dt_factor", "0.6"), ("particles.count", "-3")]:
            with self.subTest(key=key):
                path = self.scene("")
                self.assert_refused(bagnold("run", path, "--out", self.out, "--set", f"{key}={value}"), key)

    def test_missing_file(self):
        self.assert_refused(bagnold("run", os.path.join(self.tmp.name, "nope.toml"), "--out", self.out),
                            "nope.toml")

    def test_a_key_of_the_other_kind_is_refused_naming_the_kind(self):
        box = self.scene('[scene]\nkind = "shear_box"\n\n[shear_box]\nphi = 0.5\n\n[diagnostics]\nbulk = [5.0, 30.0]\n')
        self.assert_refused(bagnold("run", box, "--out", self.out), "scene.toml:8: diagnostics.bulk:",
                            "not read by a shear_box scene")
        self.assert_refused(bagnold("run", os.path.join(INPUT, "shear_box.toml"), "--out", self.out,
                                    "--set", "contact.k_n=2e6"), "--set contact.k_n:", "not read by a shear_box scene")
        chute = self.scene('[contact]\ne_n = 0.8\n\n[shear_box]\ncount = 100\n')
        self.assert_refused(bagnold("run", chute, "--out", self.out), "scene.toml:5: shear_box.count:",
                            "not read by a chute scene")
        self.assert_refused(bagnold("check", os.path.join(INPUT, "default.toml"), "--set", "shear_box.e_n=0.7"),
                            "--set shear_box.e_n:", "not read by a chute scene")

    def test_wrong_type(self):
        path = self.scene('[particles]\ncount = "many"\n')
        self.assert_refused(bagnold("run", path, "--out", self.out), "scene.toml:2", "particles.count")


class Runs(unittest.TestCase):
    def test_check_prints_resolved_scene(self):
        r = bagnold("check", os.path.join(INPUT, "default.toml"))
        self.assertEqual(r.returncode, 0, r.stderr)
        for key in ("t_c = 0.00497", "dt = 9.95", "gamma_n = 89.6", "e_n = 0.8", "count = 2000", "base_x = 10",
                    "default_steady.h5"):
            self.assertIn(key, r.stdout)

    def test_version_names_every_library(self):
        r = bagnold("--version")
        self.assertEqual(r.returncode, 0)
        for lib in ("bagnold", "MPI", "HDF5", "METIS", "Eigen", "toml++", "CLI11", "spdlog", "compiler"):
            self.assertIn(lib, r.stdout)

    def test_small_run_writes_summary(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = bagnold("run", os.path.join(INPUT, "default.toml"), "--out", tmp, *SMALL,
                        "--set", "run.steps=500")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("KE/particle", r.stdout)
            s = json.load(open(os.path.join(tmp, "summary.json")))
            self.assertEqual(s["steps"], 500)
            self.assertEqual(s["particles"], 150)
            self.assertEqual(s["base_particles"], 50)
            self.assertGreater(s["particle_steps_per_s"], 1e5)
            self.assertGreater(s["wall_s"], 0)
            self.assertEqual(s["scene"]["contact"]["k_n"], 2e5)
            # A chute's scene holds the chute's keys alone (docs/scenes.md).
            self.assertEqual(set(s["scene"]), {"scene", "particles", "box", "contact", "chute", "run", "neighbor",
                                               "output", "diagnostics", "parallel", "resolved"})
            self.assertEqual(set(s["scene"]["resolved"]), {"t_c", "dt", "e_n", "gamma_n", "k_t"})

    def test_snapshots_xdmf_references_every_dataset(self):
        import h5py
        import xml.etree.ElementTree as ET
        with tempfile.TemporaryDirectory() as tmp:
            r = bagnold("run", os.path.join(INPUT, "default.toml"), "--out", tmp, *SMALL,
                        "--set", "run.steps=400", "--set", "output.snapshot_every=200")
            self.assertEqual(r.returncode, 0, r.stderr)
            grids = ET.parse(os.path.join(tmp, "snapshots.xmf")).getroot().findall(".//Grid[@GridType='Uniform']")
            self.assertEqual(len(grids), 3)  # steps 0, 200, 400
            with h5py.File(os.path.join(tmp, "snapshots.h5")) as f:
                for grid in grids:
                    for item in grid.iter("DataItem"):
                        name, path = item.text.strip().split(":")
                        self.assertEqual(name, "snapshots.h5")
                        data = f[path][()]
                        dims = tuple(int(n) for n in item.get("Dimensions").split())
                        self.assertEqual(data.shape, dims, path)
                ids = f["snapshots/400/id"][()]
                self.assertTrue((ids == range(len(ids))).all(), "rows sorted by id")
                self.assertEqual(int(f["snapshots/400/frozen"][()].sum()), 50)
                # Times in the XDMF file are the snapshots' own, to the last bit.
                for grid in grids:
                    step = grid.get("Name").split()[1]
                    self.assertEqual(float(grid.find("Time").get("Value")), f[f"snapshots/{step}"].attrs["time"])
                # The file says what its numbers mean.
                self.assertIn("sqrt(d/g)", f.attrs["units"].decode())
                self.assertIn("y normal to the base", f.attrs["frame"].decode())
                self.assertEqual((float(f.attrs["box_x"]), float(f.attrs["box_z"])), (5.0, 5.0))
            with h5py.File(os.path.join(tmp, "profiles.h5")) as f:
                self.assertEqual(float(f.attrs["bin_width"]), 1.0)
                self.assertEqual(int(f.attrs["blocks"]), 4)
                bulk = list(f.attrs["bulk"])  # the scene's [5, 35], the top cut at the highest bin
                self.assertEqual(len(bulk), 2)
                self.assertEqual(bulk[0], 5.0)

    def test_blow_up_exits_3_and_names_particle_step_and_parameter(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = bagnold("run", os.path.join(INPUT, "default.toml"), "--out", tmp, *SMALL,
                        "--set", "run.dt_factor=0.5", "--set", "run.steps=2000")
            self.assertEqual(r.returncode, 3, r.stderr)
            line = r.stderr.strip().splitlines()[-1]
            self.assertRegex(line, r"step \d+: particles \d+ and \d+ overlap")
            self.assertIn("run.dt_factor", line)
            s = json.load(open(os.path.join(tmp, "summary.json")))
            self.assertIn("overlap", s["failure"])


class ShearBox(unittest.TestCase):
    ARGS = ["--set", "shear_box.count=200", "--set", "shear_box.collisions_per_particle=300",
            "--set", "shear_box.equilibrate_collisions_per_particle=300"]

    def test_check_prints_the_box_and_nothing_of_the_chute(self):
        r = bagnold("check", os.path.join(INPUT, "shear_box.toml"))
        self.assertEqual(r.returncode, 0, r.stderr)
        keys = {line.split(" = ")[0] for line in r.stdout.splitlines() if " = " in line and not line.startswith("#")}
        for chute in ("t_c", "dt", "gamma_n", "k_t", "k_n", "dt_factor", "kt_over_kn", "angle_deg", "bulk",
                      "partitioner"):
            self.assertNotIn(chute, keys)
        # input/shear_box.toml: 500 spheres at phi = 0.5, shear rate 1, 2000 + 2000 collisions per particle.
        self.assertIn("side = 8.0599597700823", r.stdout)  # (500 pi / 3)^(1/3) d
        self.assertIn("image_speed = 8.0599597700823", r.stdout)
        self.assertIn("equilibrate_collisions = 1000000\n", r.stdout)
        self.assertIn("collisions = 1000000\n", r.stdout)

    def test_summary_and_profiles_follow_the_contract(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = bagnold("run", os.path.join(INPUT, "shear_box.toml"), "--out", tmp, *self.ARGS)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(tmp, "summary.json")) as f:
                s = json.load(f)
            self.assertEqual(s["engine"], "event_driven")
            # 200 spheres over 300 collisions each are too short to be shown steady (issue 18: the verdict
            # comes from the drifts, box_state.hpp); the contract is the words and the numbers behind them.
            self.assertIn(s["flow_state"], ("steady", "drifting", "unknown"))
            for key in ("temperature", "pressure", "collision_rate", "time_per_collision"):
                self.assertEqual(set(s["drifts"][key]), {"slope", "err"})
            self.assertEqual(s["error_convention"],
                             "err = one standard deviation of the block means (the paper's bar is mean ± err)")
            self.assertIn(s["order"], ("random", "ordered"))
            self.assertGreater(s["collisions"], 200 * 300 // 2)
            self.assertGreater(s["collisions_per_s"], 1e4)
            for key in ("phi", "T_star", "B_xx", "B_yy", "B_zz", "B_xy", "nu_star", "pressure", "temperature",
                        "collision_rate", "q6", "anisotropy"):
                self.assertIn(key, s["bulk"])
            # nu_star counts a collision once, collision_rate once per partner (PARAMETERS.md, Table III).
            self.assertAlmostEqual(s["bulk"]["collision_rate"]["mean"], 2 * s["bulk"]["nu_star"]["mean"], places=6)
            self.assertTrue(os.path.exists(os.path.join(tmp, "profiles.h5")))
            # A shear box's scene holds the keys it reads alone (docs/scenes.md).
            self.assertEqual(set(s["scene"]), {"scene", "run", "output", "shear_box", "resolved"})
            self.assertEqual(set(s["scene"]["run"]), {"seed", "wall_limit"})
            self.assertEqual(set(s["scene"]["output"]), {"dir", "checkpoint_every"})
            self.assertEqual(s["scene"]["resolved"]["collisions"], 200 * 300)

    def test_inelastic_collapse_exits_3_with_verdict(self):
        # Smooth, nearly perfectly inelastic spheres: collisions pile up in a vanishing time.
        with tempfile.TemporaryDirectory() as tmp:
            r = bagnold("run", os.path.join(INPUT, "shear_box.toml"), "--out", tmp, *self.ARGS,
                        "--set", "shear_box.e_n=0.01", "--set", "shear_box.e_t=-1.0", "--set", "shear_box.phi=0.55")
            self.assertEqual(r.returncode, 3, r.stderr)
            with open(os.path.join(tmp, "summary.json")) as f:
                s = json.load(f)
            self.assertEqual(s["flow_state"], "inelastic_collapse")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)

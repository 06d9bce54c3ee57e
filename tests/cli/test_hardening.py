#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Hardening through the command line: every scene of the broken-input corpus and every damaged
start file is refused with exit 2 and one line, within seconds, writing nothing, on one rank and
on two; a run too big for this machine's memory is refused before allocation with its estimate;
output above output.size_warning_gb is warned about; a blow-up names the last checkpoint to go on
from; a frictionless e_n = 0.9 chute that keeps accelerating gets the verdict "accelerating".
The shear box's checkpoints take the same damage (DamagedShearBoxCheckpoints).
Usage: test_hardening.py BAGNOLD_BINARY INPUT_DIR BAD_SCENES_DIR"""
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

BINARY, INPUT, BAD_SCENES = sys.argv[1], sys.argv[2], sys.argv[3]
STEADY = os.path.join(INPUT, "default_steady.h5")


def bagnold(*args, launcher=()):
    return subprocess.run([*launcher, BINARY, *args], capture_output=True, text=True, timeout=60)


class Refusals(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.tmp.name, "out")

    def tearDown(self):
        self.tmp.cleanup()

    def assert_refused(self, result, *fragments):
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        # Under mpirun, mpirun adds its own lines about the exit code: count bagnold's.
        lines = [line for line in result.stderr.strip().splitlines() if line.startswith("bagnold")]
        self.assertEqual(len(lines), 1, result.stderr)
        for fragment in fragments:
            self.assertIn(fragment, lines[0])
        self.assertFalse(os.path.exists(self.out), "bad input must write nothing")


class Corpus(Refusals):
    def test_corpus_is_large(self):
        self.assertGreaterEqual(len(glob.glob(os.path.join(BAD_SCENES, "*.toml"))), 50)

    def test_every_bad_scene_is_refused_by_check_and_run(self):
        for path in sorted(glob.glob(os.path.join(BAD_SCENES, "*.toml"))):
            with self.subTest(scene=os.path.basename(path)):
                self.assert_refused(bagnold("check", path), path)
                self.assert_refused(bagnold("run", path, "--out", self.out), path)

    def test_a_directory_as_scene(self):
        self.assert_refused(bagnold("run", self.tmp.name, "--out", self.out), "cannot read scene file")

    def test_refused_once_on_two_ranks(self):
        mpirun = shutil.which("mpirun")
        if mpirun is None:
            self.skipTest("no mpirun")
        path = os.path.join(BAD_SCENES, "unknown_key_kn.toml")
        self.assert_refused(bagnold("run", path, "--out", self.out, launcher=(mpirun, "--oversubscribe", "-n", "2")),
                            path, "did you mean")


class DamagedStartFiles(Refusals):
    """run.initial takes the same reader as --restart (test_restart.py covers that path)."""

    def start_from(self, path):
        return bagnold("run", os.path.join(INPUT, "default.toml"), "--out", self.out,
                       "--set", f'run.initial="{path}"', "--set", "run.steps=10")

    def damaged(self, name, change):
        path = os.path.join(self.tmp.name, name)
        with open(STEADY, "rb") as f:
            data = bytearray(f.read())
        with open(path, "wb") as f:
            f.write(change(data))
        return path

    def test_empty_file(self):
        self.assert_refused(self.start_from(self.damaged("empty.h5", lambda d: b"")), "empty.h5")

    def test_header_only(self):
        self.assert_refused(self.start_from(self.damaged("header.h5", lambda d: d[:512])), "truncated")

    def test_every_sixteenth_truncation(self):
        size = os.path.getsize(STEADY)
        for k in range(1, 16):
            path = self.damaged(f"cut{k}.h5", lambda d: d[:size * k // 16])
            self.assert_refused(self.start_from(path), path)

    def test_flipped_bytes_in_header_and_body(self):
        for at in (0, 20, 40, 600, 5000, 400000):
            def flip(d, at=at):
                d[at] ^= 0x04
                return d
            path = self.damaged(f"flip{at}.h5", flip)
            self.assert_refused(self.start_from(path), path)

    def test_format_1_file(self):
        self.assert_refused(self.start_from(self.damaged("v1.h5", lambda d: d[512:])), "format version 1")

    def test_a_scene_file_as_checkpoint(self):
        self.assert_refused(self.start_from(os.path.join(INPUT, "default.toml")), "not a bagnold checkpoint")

    def test_a_directory_as_checkpoint(self):
        self.assert_refused(self.start_from(self.tmp.name), "not a file")


class DamagedShearBoxCheckpoints(DamagedStartFiles):
    """The shear box's reader (--restart; it has no run.initial) against the same damage."""

    @classmethod
    def setUpClass(cls):
        cls.made = tempfile.TemporaryDirectory()
        cls.good = os.path.join(cls.made.name, "good", "checkpoint.h5")
        r = bagnold("run", os.path.join(INPUT, "shear_box.toml"), "--out", os.path.dirname(cls.good),
                    "--set", "shear_box.count=62", "--set", "shear_box.equilibrate_collisions_per_particle=20",
                    "--set", "shear_box.collisions_per_particle=40")
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        cls.made.cleanup()

    def start_from(self, path):
        return bagnold("run", os.path.join(INPUT, "shear_box.toml"), "--out", self.out, "--restart", path)

    def damaged(self, name, change):
        path = os.path.join(self.tmp.name, name)
        with open(self.good, "rb") as f:
            data = bytearray(f.read())
        with open(path, "wb") as f:
            f.write(change(data))
        return path

    def test_every_sixteenth_truncation(self):
        size = os.path.getsize(self.good)
        for k in range(1, 16):
            path = self.damaged(f"cut{k}.h5", lambda d: d[:size * k // 16])
            self.assert_refused(self.start_from(path), path)

    def test_flipped_bytes_in_header_and_body(self):
        for at in (0, 20, 40, 600, 5000, 30000):
            def flip(d, at=at):
                d[at] ^= 0x04
                return d
            path = self.damaged(f"flip{at}.h5", flip)
            self.assert_refused(self.start_from(path), path)


class Resources(Refusals):
    def test_chute_too_big_for_memory_is_refused_with_the_estimate(self):
        for command in (("check",), ("run", "--out", self.out)):
            r = bagnold(*command, os.path.join(INPUT, "default.toml"), "--set", "particles.count=100000000",
                        "--set", 'run.initial=""')
            self.assert_refused(r, "particles.count: the run needs about 205 GB of memory", "available")

    def test_shear_box_too_big_for_memory_is_refused(self):
        r = bagnold("run", os.path.join(INPUT, "shear_box.toml"), "--out", self.out,
                    "--set", "shear_box.count=900000000")
        self.assert_refused(r, "shear_box.count: the run needs about", "GB of memory")

    def test_output_above_the_set_size_is_warned_before_the_run(self):
        r = bagnold("check", os.path.join(INPUT, "default.toml"), "--set", "output.snapshot_every=100",
                    "--set", "output.size_warning_gb=0.1")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("warning: output.snapshot_every: 2001 snapshots of 2100 particles make about 0 GB", r.stderr)
        self.assertNotIn("warning:", r.stdout)  # stdout is the resolved scene alone


class Verdicts(unittest.TestCase):
    def test_a_blow_up_leaves_a_state_to_go_on_from(self):
        small = ["--set", "particles.count=150", "--set", "box.base_x=5", "--set", "box.base_z=5"]
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            r = subprocess.run([BINARY, "run", os.path.join(INPUT, "default.toml"), "--out", out, *small,
                                "--set", 'run.initial=""', "--set", "run.dt_factor=0.5", "--set", "run.steps=2000",
                                "--set", "output.checkpoint_every=5"], capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 3, r.stderr)
            line = r.stderr.strip().splitlines()[-1]
            self.assertRegex(line, r"the state at step \d+ is in .*checkpoint.h5: go on from it with --set run.initial=")
            checkpoint = os.path.join(out, "checkpoint.h5")
            r = subprocess.run([BINARY, "run", os.path.join(INPUT, "default.toml"), "--out", os.path.join(tmp, "again"),
                                *small, "--set", f'run.initial="{checkpoint}"', "--set", "run.steps=200"],
                               capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr)

    def test_frictionless_elastic_chute_keeps_accelerating(self):
        # The paper's frictionless e_n = 0.9 flow has no steady state; from the shipped developed
        # flow, at 28 deg, 6 sqrt(d/g) are enough for the drift test to see it.
        with tempfile.TemporaryDirectory() as tmp:
            scene = os.path.join(tmp, "scene.toml")
            with open(os.path.join(INPUT, "default.toml")) as f:
                text = f.read()
            text = text.replace("mu = 0.5\n", "").replace("e_n = 0.8", "e_n = 0.9")
            text = text.replace('initial = "default_steady.h5"', f'initial = "{STEADY}"')
            with open(scene, "w") as f:
                f.write(text)
            r = subprocess.run([BINARY, "run", scene, "--out", os.path.join(tmp, "out"), "--set", "chute.angle_deg=28",
                                "--set", "run.steps=60000", "--set", "run.thermo_every=60000"],
                               capture_output=True, text=True, timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(tmp, "out", "summary.json")) as f:
                s = json.load(f)
            self.assertEqual(s["flow_state"], "accelerating", s["drifts"])
            self.assertGreater(s["drifts"]["kinetic_energy"]["slope"], 0.1)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)

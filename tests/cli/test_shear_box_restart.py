#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Event-driven checkpoints (issue 20, item 7): a shear box stopped by SIGTERM at a random moment,
by run.wall_limit (a chain of segments, as SLURM runs it) or killed after a periodic checkpoint
(output.checkpoint_every, in collisions) continues with the printed command or --restart to the
result of an uninterrupted run: summary.json but for its timing fields (and the settings of the
segments: run.wall_limit, output.*), every dataset and attribute of profiles.h5 (the scene attribute
apart, for the same reason) and every array of the final checkpoint. A checkpoint of another kind or another scene, or one
damaged behind a valid checksum, is refused with exit 2 and one line.
Usage: test_shear_box_restart.py BAGNOLD_BINARY INPUT_DIR"""
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import continue_command, reseal  # noqa: E402

BINARY, INPUT = sys.argv[1], sys.argv[2]
SCENE = os.path.join(INPUT, "shear_box.toml")
# 300 spheres, 1.35 x 10^6 collisions: seconds (about 1.5 s of CPU), long enough to be stopped at a
# random moment and to need more than one 1 s wall limit.
SMALL = ["--set", "shear_box.count=300", "--set", "shear_box.equilibrate_collisions_per_particle=300",
         "--set", "shear_box.collisions_per_particle=4200"]
TIMING = ("wall_s", "collisions_per_s")  # the machine's, not the run's


def bagnold(*args, scene=SCENE, timeout=300):
    return subprocess.run([BINARY, "run", scene, *args], capture_output=True, text=True, timeout=timeout)


def summary_without_timing(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        s = json.load(f)
    s = {k: v for k, v in s.items() if k not in TIMING}
    # Settings of the segments, not of the trajectory.
    s["scene"]["run"].pop("wall_limit", None)
    s["scene"].pop("output", None)
    return s


def profiles(directory):
    """Every dataset of profiles.h5, and its attributes but the scene (which names the settings)."""
    with h5py.File(os.path.join(directory, "profiles.h5")) as f:
        out = {}
        f.visititems(lambda name, item: out.__setitem__(name, item[()]) if isinstance(item, h5py.Dataset) else None)
        out.update({"@" + k: v for k, v in f.attrs.items() if k != "scene"})
    return out


def arrays(directory):
    with h5py.File(os.path.join(directory, "checkpoint.h5")) as f:
        out = {f"{group}/{k}": f[group][k][()] for group in ("reals", "integers") for k in f[group]}
        out["finished"] = f["attributes"].attrs["finished"]
    return out



class ShearBoxRestart(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.whole = os.path.join(cls.tmp, "whole")
        start = time.time()
        r = bagnold(*SMALL, "--out", cls.whole)
        cls.seconds = time.time() - start
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def assert_same_as_whole(self, cut, whole=None):
        whole = whole or self.whole
        self.assertEqual(summary_without_timing(whole), summary_without_timing(cut))
        a, b = profiles(whole), profiles(cut)
        self.assertEqual(sorted(a), sorted(b))
        for key in a:
            self.assertTrue(np.array_equal(a[key], b[key]), key)
        a, b = arrays(whole), arrays(cut)
        self.assertEqual(sorted(a), sorted(b))
        self.assertEqual(b["finished"], b"1")
        for key in a:
            self.assertTrue(np.array_equal(a[key], b[key]), key)

    def test_sigterm_at_a_random_moment_continues_to_the_identical_result(self):
        for attempt in range(2):
            delay = random.uniform(0.1, 0.7) * self.seconds
            with self.subTest(delay=delay):
                cut = os.path.join(self.tmp, f"term{attempt}")
                proc = subprocess.Popen([BINARY, "run", SCENE, *SMALL, "--out", cut], stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, text=True)
                time.sleep(delay)
                proc.send_signal(signal.SIGTERM)
                stdout, stderr = proc.communicate(timeout=300)
                self.assertEqual(proc.returncode, 0, stderr)
                self.assertIn("SIGTERM", stdout)
                self.assertFalse(os.path.exists(os.path.join(cut, "summary.json")), "a stopped box has no results yet")
                self.assertEqual(arrays(cut)["finished"], b"0")
                command = continue_command(stdout)
                self.assertTrue(command.startswith(BINARY), command)
                r = subprocess.run(command, shell=True, capture_output=True, text=True, timeout=300)
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertIn("done:", r.stdout)
                self.assert_same_as_whole(cut)

    def test_a_chain_of_wall_limits_continues_to_the_identical_result(self):
        # 4.5 x 10^6 collisions: more than one 1 s wall limit on an idle core too (SMALL fits in one).
        long = [*SMALL[:-1], "shear_box.collisions_per_particle=30000"]
        whole, cut = os.path.join(self.tmp, "long_whole"), os.path.join(self.tmp, "wall")
        self.assertEqual(bagnold(*long, "--out", whole).returncode, 0)
        r = bagnold(*long, "--set", "run.wall_limit=\"00:00:01\"", "--out", cut)
        segments = 1
        while "done:" not in r.stdout:
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("run.wall_limit", r.stdout)
            # The limit travels in the checkpoint's overrides: each segment stops again.
            r = subprocess.run(continue_command(r.stdout), shell=True, capture_output=True, text=True, timeout=300)
            segments += 1
            self.assertLess(segments, 100)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertGreater(segments, 1, "the run should not fit in one wall limit")
        self.assert_same_as_whole(cut, whole)

    def test_sigkill_after_a_periodic_checkpoint_then_restart(self):
        cut = os.path.join(self.tmp, "kill")
        every = ["--set", "output.checkpoint_every=50000"]
        proc = subprocess.Popen([BINARY, "run", SCENE, *SMALL, *every, "--out", cut], stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        checkpoint = os.path.join(cut, "checkpoint.h5")
        while not os.path.exists(checkpoint):
            self.assertIsNone(proc.poll(), "ended before its first checkpoint")
            time.sleep(0.01)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        with h5py.File(checkpoint) as f:
            collisions = int(f["integers"]["collisions"][0])
            self.assertEqual(f["attributes"].attrs["finished"], b"0")
        self.assertGreaterEqual(collisions, 50000)
        self.assertLess(collisions, 50000 + 10000, "written at the first pause after the multiple")
        r = bagnold(*SMALL, *every, "--out", cut, "--restart", checkpoint)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_same_as_whole(cut)

    def refused(self, *args, scene=SCENE, fragment):
        out = os.path.join(self.tmp, "refused")
        r = bagnold(*SMALL, "--out", out, *args, scene=scene)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertIn(fragment, lines[0])
        self.assertFalse(os.path.exists(out), "a refused restart writes nothing")

    def test_sealed_but_inconsistent_states_are_refused(self):
        """Damage that passes the checksum (written by h5py, header rewritten) is found by the reader
        or by the engine it builds."""
        def value(name, v):
            def change(f):
                data = f[name][()]
                data[0] = v
                del f[name]
                f[name] = data
            return change
        changes = {"missing_cell": lambda f: f["integers"].__delitem__("cell"),
                   "short_partner": lambda f: (lambda d: (f["integers"].__delitem__("partner"),
                                                          f["integers"].create_dataset("partner", data=d[:-1])))(
                                                              f["integers"]["partner"][()]),
                   "cell_outside": value("integers/cell", 2**40),
                   "slot_out_of_sequence": value("integers/slot", 99),
                   "stage": value("integers/stage", 7),
                   "position_nan": value("reals/position", float("nan")),
                   "blocks_cut": lambda f: (lambda d: (f["reals"].__delitem__("blocks"),
                                                       f["reals"].create_dataset("blocks", data=d[:-1])))(
                                                           f["reals"]["blocks"][()])}
        for name, change in changes.items():
            with self.subTest(damage=name):
                path = os.path.join(self.tmp, name + ".h5")
                shutil.copy(os.path.join(self.whole, "checkpoint.h5"), path)
                with h5py.File(path, "r+") as f:
                    change(f)
                reseal(path)
                self.refused("--restart", path, fragment=path)

    def test_a_checkpoint_of_another_scene_is_refused(self):
        self.refused("--restart", os.path.join(self.whole, "checkpoint.h5"), "--set", "shear_box.e_n=0.7",
                     fragment="another scene")

    def test_a_chute_checkpoint_is_refused_by_a_shear_box_and_the_other_way(self):
        self.refused("--restart", os.path.join(INPUT, "default_steady.h5"), fragment="a chute checkpoint")
        out = os.path.join(self.tmp, "refused")
        r = bagnold("--out", out, "--restart", os.path.join(self.whole, "checkpoint.h5"),
                    scene=os.path.join(INPUT, "default.toml"))
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertIn("a shear_box checkpoint", r.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])

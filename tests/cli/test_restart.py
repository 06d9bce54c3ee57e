#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Checkpoints as a cluster user meets them: a run killed with SIGKILL and restarted from its last
checkpoint ends bit for bit where an uninterrupted run ends; SIGTERM and run.wall_limit checkpoint
and exit 0 with the command that continues; damaged or foreign checkpoints are refused (exit 2,
one line) without touching the output directory.
Usage: test_restart.py BAGNOLD_BINARY INPUT_DIR"""
import json
import os
import re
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
from cli_support import reseal  # noqa: E402

BINARY, INPUT = sys.argv[1], sys.argv[2]
SCENE = os.path.join(INPUT, "default.toml")
# The small pile is about 6 d deep: its bulk must lie inside it, or the statistics the tests compare
# rest on the few particles that a chaotic pour happens to leave above 5 d (or on none).
SMALL = ["--set", "particles.count=150", "--set", "box.base_x=5", "--set", "box.base_z=5",
         "--set", "diagnostics.bulk=[1.0, 5.0]",
         "--set", "run.thermo_every=200", "--set", "run.sample_every=20", "--set", "run.initial=\"\""]


def bagnold(*args, **kw):
    return subprocess.run([BINARY, "run", SCENE, *SMALL, *args], capture_output=True, text=True,
                          timeout=600, **kw)


def final_state(directory):
    with h5py.File(os.path.join(directory, "checkpoint.h5")) as f:
        return {k: f["reals"][k][()] for k in ("position", "velocity", "spin")}, int(f["integers"]["step"][0])


def wait_for(path, proc, seconds=300):
    start = time.time()
    while not os.path.exists(path):
        if proc.poll() is not None or time.time() - start > seconds:
            raise AssertionError(f"{path} never appeared")
        time.sleep(0.05)


class Restart(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_sigkill_then_restart_is_bit_for_bit(self):
        whole, cut = os.path.join(self.tmp, "whole"), os.path.join(self.tmp, "cut")
        args = ["--set", "run.steps=4000", "--set", "output.checkpoint_every=1000"]
        r = bagnold(*args, "--out", whole)
        self.assertEqual(r.returncode, 0, r.stderr)
        proc = subprocess.Popen([BINARY, "run", SCENE, *SMALL, *args, "--out", cut],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wait_for(os.path.join(cut, "checkpoint.h5"), proc)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        _, step = final_state(cut)
        self.assertLess(step, 4000, "killed before the end")
        r = bagnold(*args, "--out", cut, "--restart", os.path.join(cut, "checkpoint.h5"))
        self.assertEqual(r.returncode, 0, r.stderr)
        a, step_a = final_state(whole)
        b, step_b = final_state(cut)
        self.assertEqual(step_a, step_b)
        for key in a:
            self.assertTrue(np.array_equal(a[key], b[key]), key)
        with open(os.path.join(whole, "summary.json")) as fa, open(os.path.join(cut, "summary.json")) as fb:
            sa, sb = json.load(fa), json.load(fb)
        self.assertEqual(sa["bulk"], sb["bulk"])

    def continued_on_another_rank_count(self, written, continued):
        # The same particles (round-off apart) and statistics (within their error bars): not bit for bit.
        cut, whole = os.path.join(self.tmp, "cut"), os.path.join(self.tmp, "whole")
        launch = lambda ranks: ["mpiexec", "--oversubscribe", "-n", str(ranks)] if ranks > 1 else []
        run = lambda ranks, *args: subprocess.run([*launch(ranks), BINARY, "run", SCENE, *SMALL, *args],
                                                  capture_output=True, text=True, timeout=600)
        r = run(written, "--set", "run.steps=1000", "--out", cut)
        self.assertEqual(r.returncode, 0, r.stderr)
        r = run(continued, "--set", "run.steps=2000", "--out", cut, "--restart", os.path.join(cut, "checkpoint.h5"))
        self.assertEqual(r.returncode, 0, r.stderr)
        r = run(continued, "--set", "run.steps=2000", "--out", whole)
        self.assertEqual(r.returncode, 0, r.stderr)
        a, step_a = final_state(whole)
        b, step_b = final_state(cut)
        self.assertEqual(step_a, step_b)
        with h5py.File(os.path.join(whole, "checkpoint.h5")) as fa, h5py.File(os.path.join(cut, "checkpoint.h5")) as fb:
            order_a = np.argsort(fa["integers"]["id"][()])
            order_b = np.argsort(fb["integers"]["id"][()])
            self.assertEqual(len(fb["integers"]["rank_counts"]), continued)
        pa = a["position"].reshape(-1, 3)[order_a]
        pb = b["position"].reshape(-1, 3)[order_b]
        self.assertLess(np.abs(pa - pb).max(), 1e-6)
        with open(os.path.join(whole, "summary.json")) as fa, open(os.path.join(cut, "summary.json")) as fb:
            sa, sb = json.load(fa)["bulk"], json.load(fb)["bulk"]
        for key in ("phi", "coordination", "T_star", "tan_theta_measured"):
            self.assertLessEqual(abs(sa[key]["mean"] - sb[key]["mean"]), sa[key]["err"] + 1e-12, key)

    def test_restart_on_fewer_ranks(self):
        self.continued_on_another_rank_count(2, 1)

    def test_restart_on_more_ranks(self):
        self.continued_on_another_rank_count(1, 2)

    def test_sigterm_checkpoints_and_says_how_to_continue(self):
        out = os.path.join(self.tmp, "term")
        proc = subprocess.Popen([BINARY, "run", SCENE, *SMALL, "--set", "run.steps=2000000", "--out", out],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        # The summary is written only at the end; the thermo header means the loop has begun.
        while True:
            line = proc.stdout.readline()
            self.assertTrue(line, "run ended early")
            if "KE/particle" in line:
                break
        time.sleep(1.0)
        proc.send_signal(signal.SIGTERM)
        stdout, _ = proc.communicate(timeout=120)
        self.assertEqual(proc.returncode, 0)
        self.assertIn("SIGTERM", stdout)
        self.assertIn("--restart", stdout)
        _, step = final_state(out)
        self.assertGreater(step, 0)
        self.assertLess(step, 2000000)

    def test_wall_limit_checkpoints_and_exits_0(self):
        out = os.path.join(self.tmp, "wall")
        r = bagnold("--set", "run.steps=5000000", "--set", "run.wall_limit=\"00:00:04\"", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("run.wall_limit", r.stdout)
        self.assertTrue(os.path.exists(os.path.join(out, "checkpoint.h5")))


class Refusals(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.good = os.path.join(cls.tmp, "good")
        r = bagnold("--set", "run.steps=200", "--out", cls.good)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def refused(self, checkpoint, *args, fragment):
        out = os.path.join(self.tmp, "out")
        os.makedirs(out, exist_ok=True)
        before = sorted(os.listdir(out))
        r = bagnold("--set", "run.steps=400", "--out", out, "--restart", checkpoint, *args)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertIn(fragment, lines[0])
        self.assertEqual(sorted(os.listdir(out)), before, "a refused start writes nothing")

    def damaged_copy(self, name, change):
        path = os.path.join(self.tmp, name)
        shutil.copy(os.path.join(self.good, "checkpoint.h5"), path)
        change(path)
        return path

    def test_truncated(self):
        path = self.damaged_copy("truncated.h5", lambda p: os.truncate(p, os.path.getsize(p) // 2))
        self.refused(path, fragment="truncated.h5")

    def test_bit_flipped_data(self):
        def flip(p):  # the last bit of one position, in place: h5py writing would drop the block table
            with h5py.File(p, "r") as f:
                at = f["reals"]["position"].id.get_offset() + 8 * 7  # from the start of the file
            with open(p, "r+b") as f:
                f.seek(at)
                byte = f.read(1)[0]
                f.seek(at)
                f.write(bytes([byte ^ 1]))
        self.refused(self.damaged_copy("flipped.h5", flip), fragment="checksum mismatch in block 0")

    def test_other_format_version(self):
        def version(p):  # the header in the HDF5 user block names the format
            with open(p, "r+b") as f:
                header = f.read(512)
                f.seek(0)
                f.write(re.sub(rb"format \d+\n", b"format 9\n", header))
        self.refused(self.damaged_copy("version.h5", version), fragment="version 9,")

    def test_other_scene(self):
        self.refused(os.path.join(self.good, "checkpoint.h5"), "--set", "contact.k_n=3e5",
                     fragment="another scene")

    def test_missing(self):
        self.refused(os.path.join(self.tmp, "nope.h5"), fragment="nope.h5")


def as_written_before_issue_21(path):
    """Gives a chute checkpoint the fingerprint of an older bagnold, which showed every key in every
    scene: a default [shear_box] table beside the chute's, and stamps its header again."""
    with h5py.File(path, "r+") as f:
        attrs = f["attributes"].attrs
        text = attrs["fingerprint"].decode()
        old = text.replace("\n[resolved]\n", "\n[shear_box]\nphi = 0.5\ncount = 500\ne_n = 0.8\ne_t = 1.0\n"
                           "shear_rate = 1.0\ncollisions_per_particle = 20000.0\n"
                           "equilibrate_collisions_per_particle = 20000.0\ntc_duration = 0.0\n\n[resolved]\n")
        assert old != text
        del attrs["fingerprint"]
        attrs["fingerprint"] = np.bytes_(old.encode())
    reseal(path)


class OldCheckpoint(unittest.TestCase):
    """Checkpoints written when every scene showed every key still start and continue runs."""

    def test_the_shipped_state_starts_the_default_scene(self):
        with h5py.File(os.path.join(INPUT, "default_steady.h5")) as f:
            self.assertIn(b"\n[shear_box]\n", f["attributes"].attrs["fingerprint"])  # an old one
        with tempfile.TemporaryDirectory() as tmp:
            r = subprocess.run([BINARY, "run", SCENE, "--set", "run.steps=20", "--set", "run.sample_every=10",
                                "--set", "run.thermo_every=10", "--out", tmp], capture_output=True, text=True,
                               timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(tmp, "summary.json")) as f:
                self.assertIn("default_steady.h5", json.load(f)["start"])

    def test_a_restart_compares_the_chute_keys_alone(self):
        with tempfile.TemporaryDirectory() as tmp:
            first, old = os.path.join(tmp, "first"), os.path.join(tmp, "old.h5")
            r = bagnold("--set", "run.steps=200", "--out", first)
            self.assertEqual(r.returncode, 0, r.stderr)
            shutil.copy(os.path.join(first, "checkpoint.h5"), old)
            as_written_before_issue_21(old)
            r = bagnold("--set", "run.steps=400", "--out", os.path.join(tmp, "changed"), "--restart", old,
                        "--set", "chute.angle_deg=23")
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("(chute.angle_deg: the checkpoint has 24.0, the scene 23.0)", r.stderr)
            r = bagnold("--set", "run.steps=400", "--out", os.path.join(tmp, "continued"), "--restart", old)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(tmp, "continued", "summary.json")) as f:
                self.assertEqual(json.load(f)["steps"], 400)
            with h5py.File(os.path.join(tmp, "continued", "checkpoint.h5")) as f:
                self.assertNotIn(b"[shear_box]", f["attributes"].attrs["fingerprint"])


class RepeatedOntoALargerBase(unittest.TestCase):
    """run.initial on a base that is a whole multiple of the saved one repeats the saved flow: the
    paper's 8000 spheres on 20 d x 10 d from a developed 2000 on 10 d x 5 d (setup/tile.hpp)."""

    def test_two_by_one(self):
        with tempfile.TemporaryDirectory() as tmp:
            first, big = os.path.join(tmp, "first"), os.path.join(tmp, "big")
            self.assertEqual(bagnold("--set", "run.steps=200", "--out", first).returncode, 0)
            saved = os.path.join(first, "checkpoint.h5")
            with h5py.File(saved) as f:
                ids = f["integers"]["id"][()]
                frozen = f["integers"]["frozen"][()]
                x = f["reals"]["position"][()].reshape(-1, 3)
            r = bagnold("--set", "box.base_x=10", "--set", "particles.count=300", "--set", "run.steps=100",
                        "--set", f'run.initial="{saved}"', "--out", big)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("repeated 2 x 1 onto the scene's base", r.stdout + r.stderr)
            with h5py.File(os.path.join(big, "checkpoint.h5")) as f:
                big_ids = f["integers"]["id"][()]
                big_frozen = f["integers"]["frozen"][()]
                big_x = f["reals"]["position"][()].reshape(-1, 3)
            self.assertEqual(len(big_ids), 2 * len(ids))
            self.assertEqual(len(set(big_ids.tolist())), len(big_ids))  # every id once
            self.assertEqual(int(big_frozen.sum()), 2 * int(frozen.sum()))  # the base repeated too
            self.assertLess(big_x[:, 0].max(), 10.0)
            self.assertGreater(big_x[:, 0].max(), 5.0)
            self.assertLess(x[:, 0].max(), 5.0)
            with open(os.path.join(big, "summary.json")) as f:
                self.assertIn(saved, json.load(f)["start"])

    def test_a_base_that_is_not_a_whole_multiple_is_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            first = os.path.join(tmp, "first")
            self.assertEqual(bagnold("--set", "run.steps=20", "--out", first).returncode, 0)
            r = bagnold("--set", "box.base_x=7.5", "--set", "particles.count=225", "--set",
                        f'run.initial="{os.path.join(first, "checkpoint.h5")}"', "--out", os.path.join(tmp, "odd"))
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("holds a 5 d x 5 d base, the scene asks for 7.5 d x 5 d: expected the same base or a whole "
                          "multiple", r.stderr)
            self.assertFalse(os.path.exists(os.path.join(tmp, "odd", "summary.json")))


class FullDisk(unittest.TestCase):
    """An output directory that fills up: the failing write is named and the last good
    checkpoint stays usable. Needs root to mount a small tmpfs; skipped (and says so) otherwise."""

    def setUp(self):
        self.mount = tempfile.mkdtemp()
        r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=4m", "tmpfs", self.mount],
                           capture_output=True, text=True)
        if r.returncode != 0:
            os.rmdir(self.mount)
            self.skipTest("cannot mount a tmpfs here: " + r.stderr.strip())

    def tearDown(self):
        subprocess.run(["umount", self.mount], check=True)
        os.rmdir(self.mount)

    def test_full_disk_keeps_the_last_good_checkpoint(self):
        out = os.path.join(self.mount, "out")
        proc = subprocess.Popen([BINARY, "run", SCENE, *SMALL, "--set", "run.steps=400000",
                                 "--set", "output.checkpoint_every=2000", "--out", out],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        wait_for(os.path.join(out, "checkpoint.h5"), proc)
        _, good_step = final_state(out)
        with open(os.path.join(self.mount, "filler"), "wb", buffering=0) as f:  # fill what is left
            try:
                while True:
                    f.write(b"\0" * 65536)
                    f.flush()
            except OSError:
                pass
        _, stderr = proc.communicate(timeout=300)
        self.assertEqual(proc.returncode, 1, stderr)
        line = stderr.strip().splitlines()[-1]
        self.assertIn("disk full writing", line)
        self.assertIn("checkpoint", line)
        self.assertIn("previous checkpoint is kept", line)
        os.remove(os.path.join(self.mount, "filler"))
        _, step = final_state(out)  # still a complete, verified checkpoint
        self.assertGreaterEqual(step, good_step)
        r = bagnold("--set", "run.steps=400000", "--set", "output.checkpoint_every=2000", "--out", out,
                    "--restart", os.path.join(out, "checkpoint.h5"), "--set", "run.wall_limit=\"00:00:02\"")
        self.assertEqual(r.returncode, 0, r.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)

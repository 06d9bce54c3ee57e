#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""No run ever loses work (issue 20, items 1-6): the output folder is checked and locked before
any work; a folder holding another run's checkpoint is not overwritten unless told; the printed
continue command, pasted as printed, continues bit for bit on 1, 2 and 4 ranks (summary.json and
profiles.h5 byte for byte but for the timing fields); SIGTERM, SIGINT and SIGUSR1 at any moment
end the run with exit 0 and a message; a particle that leaves the bed ends the run with exit 3;
an extended run keeps 4 equal blocks; foreign files and bad tolerances are refused.
Usage: test_safety.py BAGNOLD_BINARY INPUT_DIR"""
import json
import os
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
SCENE = os.path.join(INPUT, "default.toml")
SMALL = ["--set", "particles.count=150", "--set", "box.base_x=5", "--set", "box.base_z=5",
         "--set", "diagnostics.bulk=[1.0, 5.0]",
         "--set", "run.thermo_every=200", "--set", "run.sample_every=20", "--set", "run.initial=\"\""]
# Fields of summary.json that measure the machine, not the run; "rebuilds" counts the forced list
# build a restart makes.
TIMING = ("wall_s", "particle_steps_per_s", "timers_s", "rebuilds")
MPIEXEC = shutil.which("mpiexec")


def bagnold(*args, launcher=(), timeout=300):
    return subprocess.run([*launcher, BINARY, "run", SCENE, *SMALL, *args], capture_output=True, text=True,
                          timeout=timeout)


def launch(ranks):
    return () if ranks == 1 else (MPIEXEC, "--oversubscribe", "-n", str(ranks))


def one_line(test, r, code, *fragments):
    test.assertEqual(r.returncode, code, r.stdout + r.stderr)
    lines = [line for line in r.stderr.strip().splitlines() if line.startswith("bagnold")]
    test.assertEqual(len(lines), 1, r.stderr)
    for fragment in fragments:
        test.assertIn(fragment, lines[0])
    return lines[0]


def summary_without_timing(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        s = json.load(f)
    return {k: v for k, v in s.items() if k not in TIMING}



class OutputFolder(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_a_file_or_a_folder_under_a_file_is_refused_before_work(self):
        path = os.path.join(self.tmp, "file")
        open(path, "w").close()
        for out, fragment in ((path, "is a file, not a folder"), (os.path.join(path, "sub"), "is a file")):
            r = bagnold("--set", "run.steps=100", "--out", out)
            one_line(self, r, 2, fragment)
            self.assertNotIn("pour:", r.stdout, "refused before the pour")

    def test_a_folder_that_cannot_be_written_is_refused_before_work(self):
        out = os.path.join(self.tmp, "ro")
        os.mkdir(out)
        mounted = False
        if os.geteuid() == 0:  # root writes anywhere: a read-only file system then
            mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=1m", "tmpfs", out],
                                     capture_output=True).returncode == 0
            if not mounted:
                self.skipTest("root, and cannot mount a read-only tmpfs here")
        else:
            os.chmod(out, 0o555)
        try:
            start = time.time()
            r = bagnold("--set", "run.steps=100000", "--out", out)
            one_line(self, r, 2, "cannot write in the output folder")
            self.assertLess(time.time() - start, 20)
            self.assertNotIn("pour:", r.stdout)
        finally:
            if mounted:
                subprocess.run(["umount", out], check=True)

    def test_a_second_run_is_refused_naming_the_holder_and_the_lock_goes_with_the_run(self):
        out = os.path.join(self.tmp, "out")
        first = subprocess.Popen([BINARY, "run", SCENE, *SMALL, "--set", "run.steps=2000000", "--out", out],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        while not os.path.exists(os.path.join(out, ".lock")):
            self.assertIsNone(first.poll(), "the first run ended early")
            time.sleep(0.02)
        time.sleep(0.3)
        r = bagnold("--set", "run.steps=200", "--out", out)
        one_line(self, r, 2, "in use by another run", f"pid {first.pid}")
        while "KE/particle" not in first.stdout.readline():  # in the step loop: a state to save
            self.assertIsNone(first.poll(), "the first run ended early")
        first.send_signal(signal.SIGTERM)
        stdout, _ = first.communicate(timeout=120)
        self.assertEqual(first.returncode, 0)
        self.assertFalse(os.path.exists(os.path.join(out, ".lock")))
        # The folder now holds an unfinished run: a new run is refused, --overwrite replaces it.
        one_line(self, bagnold("--set", "run.steps=200", "--out", out), 2, "unfinished run", "--restart")
        r = bagnold("--set", "run.steps=200", "--out", out, "--overwrite")
        self.assertEqual(r.returncode, 0, r.stderr)
        one_line(self, bagnold("--set", "run.steps=200", "--out", out), 2, "finished run", "--overwrite")

    def test_the_stale_lock_of_a_dead_run_is_taken_over(self):
        out = os.path.join(self.tmp, "stale")
        os.mkdir(out)
        with open(os.path.join(out, ".lock"), "w") as f:
            f.write(f"999999999 {os.uname().nodename}\n")
        r = bagnold("--set", "run.steps=100", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("stale lock", r.stdout)
        self.assertFalse(os.path.exists(os.path.join(out, ".lock")))

    def test_a_refused_start_leaves_no_folder_behind(self):
        out = os.path.join(self.tmp, "new", "deeper")
        one_line(self, bagnold("--set", "run.steps=100", "--out", out, "--restart",
                               os.path.join(self.tmp, "none.h5")), 2, "none.h5")
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "new")))


def wait_for_handlers(proc, sig=signal.SIGTERM, timeout=30):
    """Until the process catches sig (its SigCgt mask in /proc): before main() installs the
    handlers a signal kills any program, so delays are counted from there, not from the fork,
    which a loaded machine can put tens of milliseconds apart."""
    end = time.time() + timeout
    while time.time() < end:
        try:
            with open(f"/proc/{proc.pid}/status") as f:
                caught = next(int(line.split()[1], 16) for line in f if line.startswith("SigCgt:"))
            if caught >> (sig - 1) & 1:
                return
        except (OSError, StopIteration):
            pass
        time.sleep(0.002)
    raise AssertionError(f"pid {proc.pid} never caught {signal.Signals(sig).name}")


class Signals(unittest.TestCase):
    """A signal at any moment: exit 0, a message, and a checkpoint wherever a state exists."""

    def stop_after(self, seconds, sig, big=False, after_line=None):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            # 2000 particles on 10 d x 5 d: a pour of many seconds, so that early signals land in it.
            size = ["--set", "particles.count=2000", "--set", "box.base_x=10"] if big else []
            proc = subprocess.Popen([BINARY, "run", SCENE, *SMALL, *size, "--set", "run.steps=2000000", "--out", out],
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            wait_for_handlers(proc)
            head = ""
            while after_line is not None and after_line not in head:
                line = proc.stdout.readline()
                self.assertTrue(line, "the run ended early")
                head += line
            time.sleep(seconds)
            proc.send_signal(sig)
            stdout, stderr = proc.communicate(timeout=120)
            stdout = head + stdout
            self.assertEqual(proc.returncode, 0, stderr)
            self.assertIn(signal.Signals(sig).name, stdout)
            self.assertFalse(os.path.exists(os.path.join(out, ".lock")))
            if "stopped during the pour" in stdout:
                self.assertEqual(os.listdir(tmp), [], "no state yet: nothing written")
                return "pour"
            self.assertIn("stopped at step", stdout)
            with h5py.File(os.path.join(out, "checkpoint.h5")) as f:
                self.assertEqual(f["attributes"].attrs["finished"], b"0")
            return "loop"

    def test_sigterm_0_4_s_after_start(self):
        self.assertEqual(self.stop_after(0.4, signal.SIGTERM, big=True), "pour")

    def test_sigint_in_the_step_loop(self):
        self.assertEqual(self.stop_after(0.3, signal.SIGINT, after_line="KE/particle"), "loop")

    def test_sigusr1_at_other_moments(self):
        for seconds in (0.1, 0.8, 1.6):
            self.stop_after(seconds, signal.SIGUSR1)

    def test_sigterm_at_start_up_of_a_restart_checkpoints_the_start_state(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            self.assertEqual(bagnold("--set", "run.steps=200", "--out", out).returncode, 0)
            r = None
            for delay in (0.05, 0.2):  # after the handlers: while the checkpoint is read and the engine built
                proc = subprocess.Popen([BINARY, "run", SCENE, *SMALL, "--set", "run.steps=2000000", "--out", out,
                                         "--restart", os.path.join(out, "checkpoint.h5")],
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                wait_for_handlers(proc)
                time.sleep(delay)
                proc.send_signal(signal.SIGTERM)
                stdout, stderr = proc.communicate(timeout=120)
                self.assertEqual(proc.returncode, 0, stderr)
                self.assertIn("stopped at step", stdout)


class LeavingTheBed(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.good = os.path.join(cls.tmp, "good")
        r = bagnold("--set", "run.steps=200", "--out", cls.good)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def crafted(self, name, change):
        path = os.path.join(self.tmp, name + ".h5")
        shutil.copy(os.path.join(self.good, "checkpoint.h5"), path)
        with h5py.File(path, "r+") as f:
            change(f)
        reseal(path)
        return path

    def run_from(self, path):
        out = os.path.join(self.tmp, "out_" + os.path.basename(path))
        start = time.time()
        r = bagnold("--set", "run.steps=20000", "--out", out, "--set", f'run.initial="{path}"', timeout=120)
        self.assertLess(time.time() - start, 60, "detected at once, not after a grid as tall as the flight")
        return r

    def test_huge_velocities_in_the_start_state(self):
        for speed in (1e6, 1e300):
            def fast(f, speed=speed):
                v = f["reals"]["velocity"][()]
                moving = np.flatnonzero(f["integers"]["frozen"][()] == 0)
                v.reshape(-1)[3 * moving[7] + 1] = speed  # flat (format 2) or (N, 3) (format 3)
                f["reals"]["velocity"][...] = v
            r = self.run_from(self.crafted(f"fast{speed:g}", fast))
            line = one_line(self, r, 3, "particle", "step 0", "run.initial")

    def test_a_particle_shot_upwards_is_caught_in_flight(self):
        def shot(f):
            x = f["reals"]["position"][()].reshape(-1, 3)
            v = f["reals"]["velocity"][()].reshape(-1, 3)
            top = int(np.argmax(x[:, 1]))
            v[top] = [0.0, 30.0, 0.0]  # below the speed bound, far above any free surface soon
            f["reals"]["velocity"][...] = v.reshape(f["reals"]["velocity"].shape)
            f.attrs["top_id"] = int(f["integers"]["id"][top])
        path = self.crafted("shot", shot)
        r = self.run_from(path)
        line = one_line(self, r, 3, "has left the bed", "is at height", "the integration blew up", "run.dt_factor")
        with h5py.File(path) as f:
            self.assertIn(f"particle {f.attrs['top_id']} ", line)

    def test_a_bed_that_dilates_as_a_whole_is_named_a_flow_not_a_blow_up(self):
        # The whole bed thrown upwards at 25 sqrt(g d) with a spread of 2: its top particles pass the
        # height bound about 1.2 sqrt(d/g) later moving with the others, as an accelerating flow's do.
        def thrown(f):
            v = f["reals"]["velocity"][()].reshape(-1, 3)
            moving = np.flatnonzero(f["integers"]["frozen"][()] == 0)
            rng = np.random.default_rng(3)
            v[moving] = rng.normal(0.0, 2.0, (len(moving), 3)) + [0.0, 25.0, 0.0]
            f["reals"]["velocity"][...] = v.reshape(f["reals"]["velocity"].shape)
        line = one_line(self, self.run_from(self.crafted("thrown", thrown)), 3, "has left the bed", "is at height",
                        "carried by the flow", "not an integration error", "chute.angle_deg")
        self.assertNotIn("blew up", line)


class ContinueBitForBit(unittest.TestCase):
    """A run stopped by SIGTERM and continued with the command it printed ends in the same state,
    summary and profiles as an uninterrupted run, on the same rank count."""

    def check(self, ranks):
        if ranks > 1 and MPIEXEC is None:
            self.skipTest("no mpiexec")
        with tempfile.TemporaryDirectory() as tmp:
            whole, cut = os.path.join(tmp, "whole"), os.path.join(tmp, "cut")
            args = ["--set", "run.steps=30000", "--set", "output.checkpoint_every=2000"]
            r = bagnold(*args, "--out", whole, launcher=launch(ranks))
            self.assertEqual(r.returncode, 0, r.stderr)
            proc = subprocess.Popen([*launch(ranks), BINARY, "run", SCENE, *SMALL, *args, "--out", cut],
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            while not os.path.exists(os.path.join(cut, "checkpoint.h5")):
                self.assertIsNone(proc.poll(), "ended before its first checkpoint")
                time.sleep(0.02)
            # mpiexec forwards SIGUSR1 to its ranks (as run.sbatch uses it); SIGTERM it answers
            # with exit 1 of its own, after the ranks have saved their checkpoint.
            proc.send_signal(signal.SIGUSR1 if ranks > 1 else signal.SIGTERM)
            stdout, stderr = proc.communicate(timeout=300)
            self.assertEqual(proc.returncode, 0, stderr)
            command = continue_command(stdout)
            self.assertTrue(command.startswith("mpiexec -n %d " % ranks) if ranks > 1 else command.startswith(BINARY),
                            command)
            r = subprocess.run(command, shell=True, capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("done:", r.stdout)
            self.assertEqual(summary_without_timing(whole), summary_without_timing(cut))
            with open(os.path.join(whole, "profiles.h5"), "rb") as a, open(os.path.join(cut, "profiles.h5"), "rb") as b:
                self.assertTrue(a.read() == b.read(), "profiles.h5 differ")

    def test_one_rank(self):
        self.check(1)

    def test_two_ranks(self):
        self.check(2)

    def test_four_ranks(self):
        self.check(4)


class ExtendedRun(unittest.TestCase):
    def test_raising_run_steps_keeps_four_equal_blocks(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            self.assertEqual(bagnold("--set", "run.steps=2000", "--out", out).returncode, 0)
            restart = ["--out", out, "--restart", os.path.join(out, "checkpoint.h5")]
            one_line(self, bagnold("--set", "run.steps=3000", *restart), 2, "run.steps", "cannot be split",
                     "multiple")
            r = bagnold("--set", "run.steps=4000", *restart)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(out, "summary.json")) as f:
                s = json.load(f)
            self.assertEqual(s["diagnostics"]["blocks"], 4)
            self.assertEqual(s["steps"], 4000)
            self.assertEqual(s["diagnostics"]["samples"], 200)


class Refusals(unittest.TestCase):
    def test_a_foreign_hdf5_file_is_not_a_checkpoint(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "foreign.h5")
            with h5py.File(path, "w") as f:
                f["x"] = np.arange(3.0)
            one_line(self, bagnold("--out", os.path.join(tmp, "out"), "--set", f'run.initial="{path}"'), 2,
                     "not a bagnold checkpoint")

    def test_advise_refuses_a_tolerance_outside_0_1(self):
        for tolerance in ("nan", "0", "-0.1", "1", "inf"):
            r = subprocess.run([BINARY, "advise", SCENE, "--tolerance", tolerance], capture_output=True, text=True)
            one_line(self, r, 2, "--tolerance")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The fault suite (issue 20, item 9): a run meets the faults of a cluster at random moments and
nothing is lost. Each case runs the same small chute to the end through a sequence of faults, each
followed by the continuation a user would make (--restart from the checkpoint, or a new start
where no checkpoint was written yet), and then compares summary.json (but for the timing fields)
and profiles.h5 byte for byte with one uninterrupted run:
  - SIGKILL, SIGTERM, SIGINT, SIGUSR1 at random moments (pour, start-up, step loop, writing,
    after the end) on 1 and 2 ranks, delivered to the launcher and every process it started, as
    scancel does;
  - the disk filling up at a random moment (a small tmpfs; needs root, else skipped and said so);
  - write permission taken from the output folder at a random moment (the run as user nobody,
    so that the permission holds; needs root to switch user, else skipped).
After every fault the last checkpoint is at least as far as before it (finished work is never
lost), and the fault's own message is checked where it has one.

The moments come from a seeded generator: BAGNOLD_FAULT_SEED=N reproduces a run (the seed is
printed first). Usage: test_faults.py BAGNOLD_BINARY INPUT_DIR"""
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

BINARY, INPUT = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
SCENE = os.path.join(INPUT, "default.toml")
SEED = int(os.environ.get("BAGNOLD_FAULT_SEED", time.time_ns() % 2 ** 31))
RUN = ["--set", "particles.count=150", "--set", "box.base_x=5", "--set", "box.base_z=5",
       "--set", "diagnostics.bulk=[1.0, 5.0]", "--set", "run.thermo_every=2000", "--set", "run.sample_every=20",
       "--set", "run.initial=\"\"", "--set", "run.steps=30000", "--set", "output.checkpoint_every=2000"]
TIMING = ("wall_s", "particle_steps_per_s", "timers_s", "rebuilds")  # as tests/cli/test_safety.py
MPIEXEC = shutil.which("mpiexec")
SIGNALS = [signal.SIGKILL, signal.SIGTERM, signal.SIGINT, signal.SIGUSR1]


def launcher(ranks):
    return [] if ranks == 1 else [MPIEXEC, "--oversubscribe", "-n", str(ranks)]


def command(out, ranks=1, user=()):
    restart = ["--restart", os.path.join(out, "checkpoint.h5")] if os.path.exists(
        os.path.join(out, "checkpoint.h5")) else []
    return [*user, *launcher(ranks), BINARY, "run", SCENE, *RUN, "--out", out, *restart]


def descendants(pid):
    """Every process below pid: Open MPI starts its ranks in process groups of their own."""
    children = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(ppid, []).append(int(entry))
    out, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            out.append(child)
            todo.append(child)
    return out


def deliver(proc, sig):
    """The signal to the launcher and every process it started, as scancel sends it to a job step."""
    for pid in [proc.pid, *descendants(proc.pid)]:
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass


def checkpoint_step(out):
    path = os.path.join(out, "checkpoint.h5")
    if not os.path.exists(path):
        return -1
    with h5py.File(path) as f:
        return int(f["integers"]["step"][0])


def finished(out):
    return os.path.exists(os.path.join(out, "summary.json")) and not os.path.exists(os.path.join(out, ".lock"))


def summary_without_timing(out):
    with open(os.path.join(out, "summary.json")) as f:
        return {k: v for k, v in json.load(f).items() if k not in TIMING}


def profiles(out):
    with open(os.path.join(out, "profiles.h5"), "rb") as f:
        return f.read()


class Faults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        print(f"fault suite: BAGNOLD_FAULT_SEED={SEED}", flush=True)
        cls.rng = random.Random(SEED)
        cls.tmp = tempfile.mkdtemp(prefix="bagnold-faults-")
        os.chmod(cls.tmp, 0o777)  # the permission case runs as nobody inside it
        cls.whole, cls.wall = {}, {}
        for ranks in (1, 2):
            out = os.path.join(cls.tmp, f"whole{ranks}")
            start = time.time()
            r = subprocess.run(command(out, ranks), capture_output=True, text=True, timeout=600)
            assert r.returncode == 0, r.stderr
            cls.whole[ranks], cls.wall[ranks] = out, time.time() - start

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def moment(self, ranks):
        """A random moment of a run: from just after the start to a little past its usual end."""
        return self.rng.uniform(0.02, 1.2 * self.wall[ranks])

    def assert_same_as_uninterrupted(self, out, ranks, story):
        print("\n  " + story, flush=True)  # what happened, for the log
        self.assertTrue(finished(out), story)
        self.assertEqual(summary_without_timing(self.whole[ranks]), summary_without_timing(out), story)
        self.assertTrue(profiles(self.whole[ranks]) == profiles(out), "profiles.h5 differ: " + story)

    def finish(self, out, ranks, story, user=()):
        r = subprocess.run(command(out, ranks, user), capture_output=True, text=True, timeout=600)
        self.assertEqual(r.returncode, 0, story + r.stderr)
        self.assert_same_as_uninterrupted(out, ranks, story)

    def signalled(self, ranks, faults):
        out = os.path.join(self.tmp, f"signals{ranks}")
        story = f"seed {SEED}, {ranks} rank(s):"
        for _ in range(faults):
            if finished(out):
                break
            sig, when = self.rng.choice(SIGNALS), self.moment(ranks)
            story += f" {sig.name} at {when:.2f} s (checkpoint before: step {checkpoint_step(out)});"
            before = checkpoint_step(out)
            proc = subprocess.Popen(command(out, ranks), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                    start_new_session=True)
            try:
                proc.wait(timeout=when)
            except subprocess.TimeoutExpired:
                deliver(proc, sig)
            stdout, stderr = proc.communicate(timeout=300)
            story += f" exit {proc.returncode};"
            caught = sig.name in stdout or "done:" in stdout  # named, unless the run had ended first
            if sig != signal.SIGKILL and ranks == 1:
                self.assertEqual(proc.returncode, 0, story + stderr)
                self.assertTrue(caught, story + stdout + stderr)
            elif sig != signal.SIGKILL:
                # mpiexec answers a group signal with an exit code of its own once its ranks have
                # saved and left, and may pass SIGINT on to them as SIGTERM; one that lands before
                # it has started them leaves nothing at all.
                stopped = caught or "stopped at step" in stdout or "stopped during the pour" in stdout
                self.assertTrue(stopped or stdout == "" and not os.path.exists(out), story + stdout + stderr)
            self.assertGreaterEqual(checkpoint_step(out), before, "a checkpoint was lost: " + story)
        self.finish(out, ranks, story)

    def test_signals_on_one_rank(self):
        self.signalled(1, 5)

    def test_signals_on_two_ranks(self):
        if MPIEXEC is None:
            self.skipTest("no mpiexec")
        self.signalled(2, 4)

    def test_disk_full(self):
        mount = tempfile.mkdtemp(dir=self.tmp)
        r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=8m", "tmpfs", mount], capture_output=True, text=True)
        if r.returncode != 0:
            self.skipTest("cannot mount a tmpfs here: " + r.stderr.strip())
        try:
            out, filler = os.path.join(mount, "out"), os.path.join(mount, "filler")
            when = self.moment(1)
            story = f"seed {SEED}: disk full at {when:.2f} s;"
            proc = subprocess.Popen(command(out), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            try:
                proc.wait(timeout=when)
            except subprocess.TimeoutExpired:
                pass
            before = checkpoint_step(out)
            with open(filler, "wb", buffering=0) as f:
                try:
                    while True:
                        f.write(b"\0" * 65536)
                except OSError:
                    pass
            stdout, stderr = proc.communicate(timeout=300)
            story += f" exit {proc.returncode}: {stderr.strip().splitlines()[-1] if proc.returncode else 'done'};"
            if proc.returncode != 0:  # it met the full disk: named as such, nothing lost
                last = stderr.strip().splitlines()[-1]
                # Before any work the folder check meets it (exit 2, nothing done), else a write (exit 1).
                self.assertIn(proc.returncode, (1, 2), story + stderr)
                self.assertTrue("disk full" in last or "No space left on device" in last, story)
            self.assertGreaterEqual(checkpoint_step(out), before, "a checkpoint was lost: " + story)
            os.remove(filler)
            if not finished(out):
                self.finish(out, 1, story)
            self.assert_same_as_uninterrupted(out, 1, story)
        finally:
            subprocess.run(["umount", "-l", mount], check=True)

    def test_write_permission_taken_away(self):
        if os.geteuid() != 0 or shutil.which("setpriv") is None:
            self.skipTest("needs root and setpriv to run as another user (root ignores permissions)")
        nobody = ["setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups"]
        for path in (BINARY, SCENE, self.tmp):
            if subprocess.run([*nobody, "test", "-r", path], capture_output=True).returncode != 0:
                self.skipTest(f"user nobody cannot reach {path} (a checkout under a private home)")
        folder = os.path.join(self.tmp, "perm")
        os.mkdir(folder)
        os.chmod(folder, 0o777)
        out = os.path.join(folder, "out")
        when = self.moment(1)
        story = f"seed {SEED}: write permission removed at {when:.2f} s;"
        proc = subprocess.Popen(command(out, 1, nobody), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            proc.wait(timeout=when)
        except subprocess.TimeoutExpired:
            pass
        before = checkpoint_step(out)
        for d in (folder, out):
            if os.path.isdir(d):
                os.chmod(d, 0o555)
        stdout, stderr = proc.communicate(timeout=300)
        story += f" exit {proc.returncode}: {stderr.strip().splitlines()[-1] if proc.returncode else 'done'};"
        if proc.returncode != 0:  # it met the folder it cannot write: said in one line, nothing lost
            # Before any work the folder check meets it (exit 2, nothing done), else a write (exit 1).
            self.assertIn(proc.returncode, (1, 2), story + stderr)
            last = stderr.strip().splitlines()[-1]
            self.assertTrue(last.startswith("bagnold:"), story + stderr)
            self.assertIn(out, last, story)
        self.assertGreaterEqual(checkpoint_step(out), before, "a checkpoint was lost: " + story)
        for d in (folder, out):
            if os.path.isdir(d):
                os.chmod(d, 0o777)
        if not finished(out):
            self.finish(out, 1, story, nobody)
        self.assert_same_as_uninterrupted(out, 1, story)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)

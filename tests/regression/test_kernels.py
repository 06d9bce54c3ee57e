#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The pair loop's kernels (include/bagnold/dem/pair_loop.hpp) on 200 steps of the default chute
from its shipped state: each kernel the binary holds and this CPU runs gives the same contacts,
list builds and step (the integers of the checkpoint, exactly) and the same positions, velocities
and spins within 1e-9 (in d, sqrt(g d)): the kernels differ only in which a * b + c GCC fuses into
an FMA, 1.8e-15 after 100 steps, which the chute's chaos grows to 3.6e-9 after 2000 (x86-64-v3
against x86-64-v4, 2026-12-23). The summary and the log name the kernel that ran; without
BAGNOLD_KERNEL the binary runs x86-64-v4 where the CPU has it, and its own kernel on a CPU
without AVX-512 (valgrind's, which offers AVX2 but not AVX-512); a kernel it does not hold is
refused in one line.
Usage: test_kernels.py BAGNOLD_BINARY INPUT_DIR"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

BINARY, INPUT = sys.argv[1], sys.argv[2]
V4_FLAGS = {"avx512f", "avx512bw", "avx512cd", "avx512dq", "avx512vl"}


def cpu_has_v4():
    with open("/proc/cpuinfo") as f:
        flags = next((line.split(":", 1)[1].split() for line in f if line.startswith("flags")), [])
    return V4_FLAGS <= set(flags)


def kernels():
    """The kernels of the binary, as --version lists them, base first."""
    out = subprocess.run([BINARY, "--version"], capture_output=True, text=True, check=True).stdout
    return re.search(r"^  kernels\s+(.*?) \(", out, re.M).group(1).split(", ")


def run(out, kernel=None, steps=200, under=()):
    env = dict(os.environ)
    env.pop("BAGNOLD_KERNEL", None)
    if kernel is not None:
        env["BAGNOLD_KERNEL"] = kernel
    return subprocess.run([*under, BINARY, "run", os.path.join(INPUT, "default.toml"), "--out", out,
                           "--set", f"run.steps={steps}", "--set", "run.thermo_every=100"],
                          capture_output=True, text=True, timeout=600, env=env)


def datasets(path):
    found = {}
    with h5py.File(path) as f:
        f.visititems(lambda name, item: found.__setitem__(name, item[()]) if isinstance(item, h5py.Dataset) else None)
    return found


class Kernels(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.kernels = kernels()
        runnable = [k for k in cls.kernels if k != "x86-64-v4" or cpu_has_v4()]
        cls.runs = {}
        for k in runnable + [None]:
            out = os.path.join(cls.tmp.name, k or "default")
            r = run(out, k)
            assert r.returncode == 0, r.stderr
            with open(os.path.join(out, "summary.json")) as f:
                cls.runs[k] = (json.load(f), datasets(os.path.join(out, "checkpoint.h5")), r.stdout + r.stderr)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_summary_and_the_log_name_the_kernel(self):
        for k in self.kernels:
            if k in self.runs:
                self.assertEqual(self.runs[k][0]["kernel"], k)
                self.assertIn(f"pair loop: the {k} kernel (BAGNOLD_KERNEL={k})", self.runs[k][2])

    def test_the_cpu_chooses_without_bagnold_kernel(self):
        expected = "x86-64-v4" if "x86-64-v4" in self.kernels and cpu_has_v4() else self.kernels[0]
        self.assertEqual(self.runs[None][0]["kernel"], expected)

    def test_every_kernel_gives_the_same_trajectory(self):
        base = self.runs[self.kernels[0]][1]
        for k, (_, data, _) in self.runs.items():
            self.assertEqual(sorted(data), sorted(base), k)
            for name in (n for n in data if n.startswith("integers/")):
                self.assertTrue(np.array_equal(data[name], base[name]), f"{k}: {name}")
            for name in ("reals/position", "reals/velocity", "reals/spin"):
                difference = np.max(np.abs(data[name] - base[name]))
                self.assertLess(difference, 1e-9, f"{k}: {name}")

    @unittest.skipUnless(shutil.which("valgrind"), "no valgrind")
    def test_a_cpu_without_avx512_runs_the_base_kernel(self):
        out = os.path.join(self.tmp.name, "valgrind")
        r = run(out, steps=20, under=("valgrind", "--tool=none", "-q"))
        if "lacks" in r.stderr:
            self.skipTest("a binary built for AVX-512: " + r.stderr.strip())
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, "summary.json")) as f:
            self.assertEqual(json.load(f)["kernel"], self.kernels[0])

    def test_a_kernel_not_built_is_refused_in_one_line(self):
        r = run(os.path.join(self.tmp.name, "refused"), "x86-64-v9")
        self.assertNotEqual(r.returncode, 0)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertIn("BAGNOLD_KERNEL=x86-64-v9: not a kernel of this build", r.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])

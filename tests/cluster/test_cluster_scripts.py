#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""cluster/ without SLURM: the collector on hand-written summary.json files (flattened names,
union of columns, CSV and HDF5 values and types), run_state.py's verdicts, sweep.sh --dry-run.
Usage: test_cluster_scripts.py CLUSTER_DIR"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

CLUSTER = os.path.abspath(sys.argv.pop(1))
sys.path.insert(0, CLUSTER)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import collect  # noqa: E402

CHUTE = {
    "scene": {"chute": {"angle_deg": 22.0}, "contact": {"k_n": 200000.0, "mu": 0.5},
              "diagnostics": {"bulk": [5.0, 31.0]}, "run": {"steps": 2000, "wall_limit": ""}},
    "engine": "dem", "ranks": 2, "steps": 2000, "wall_s": 1.25, "particle_steps_per_s": 3.1e6,
    "flow_state": "steady", "particles": 2000, "stopped_converged": True, "nothing": None, "empty": [],
    "bulk": {"coordination": {"mean": 2.21, "err": 0.05},
             "Z": [{"mean": 0.1, "err": 0.01}, {"mean": 0.2, "err": 0.02}, {"mean": 0.3, "err": 0.03},
                   {"mean": 0.4, "err": 0.04}],
             "anisotropy": {"u_x": {"mean": 1.4, "err": 0.1}}},
    "timers_s": {"pair": 0.1 + 0.2},  # 0.30000000000000004: must come back exactly
    "nested": [[1, 2], [3]],
}
SHEAR = {
    "scene": {"shear_box": {"phi": 0.5}, "run": {"seed": 1}},  # a shear box reads no chute key
    "engine": "event_driven", "ranks": 1, "collisions": 20000, "wall_s": 0.5, "flow_state": "steady",
    "order": "random", "bulk": {"pressure": {"mean": 11.0, "err": 0.3}},
}


class Collector(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = os.path.join(self.tmp.name, "sweep")
        for name, summary in [("b_chute", CHUTE), ("a_shear/box", SHEAR)]:
            os.makedirs(os.path.join(self.root, name))
            with open(os.path.join(self.root, name, "summary.json"), "w") as f:
                json.dump(summary, f)
        os.makedirs(os.path.join(self.root, "no_summary"))

    def tearDown(self):
        self.tmp.cleanup()

    def collect(self, *extra):
        return subprocess.run([sys.executable, os.path.join(CLUSTER, "collect.py"), self.root, *extra],
                              capture_output=True, text=True, timeout=60)

    def test_flattened_names_and_union_of_columns(self):
        rows, columns = collect.collect([self.root])
        self.assertEqual([r["run"] for r in rows], [os.path.join(self.root, "a_shear/box"),
                                                    os.path.join(self.root, "b_chute")])
        self.assertEqual(columns[0], "run")
        chute = rows[1]
        for name, value in [("scene.chute.angle_deg", 22.0), ("scene.contact.k_n", 2e5),
                            ("scene.diagnostics.bulk.1", 31.0), ("bulk.coordination.mean", 2.21),
                            ("bulk.coordination.err", 0.05), ("bulk.Z.0.mean", 0.1), ("bulk.Z.3.err", 0.04),
                            ("bulk.anisotropy.u_x.mean", 1.4), ("flow_state", "steady"), ("wall_s", 1.25),
                            ("particle_steps_per_s", 3.1e6), ("nested.0.1", 2), ("nested.1.0", 3),
                            ("scene.run.wall_limit", ""), ("stopped_converged", True)]:
            self.assertEqual(chute[name], value, name)
        self.assertNotIn("nothing", columns)
        self.assertFalse([c for c in columns if c.startswith("empty")])
        self.assertIn("bulk.pressure.mean", columns)  # only in the shear box
        self.assertIn("bulk.Z.0.mean", columns)       # only in the chute
        self.assertEqual(len(columns), len(set(columns)))

    def test_csv_and_hdf5_hold_the_same_table(self):
        r = self.collect()
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("2 runs", r.stderr)
        with open(os.path.join(self.root, "runs.csv")) as f:
            table = list(csv.DictReader(f))
        self.assertEqual(len(table), 2)
        shear, chute = table
        self.assertEqual(float(chute["scene.chute.angle_deg"]), 22.0)
        self.assertEqual(float(chute["timers_s.pair"]), 0.1 + 0.2)
        self.assertEqual(chute["bulk.Z.2.mean"], "0.3")
        self.assertEqual(chute["steps"], "2000")
        self.assertEqual(chute["stopped_converged"], "true")
        self.assertEqual(shear["bulk.Z.2.mean"], "")  # missing: empty
        self.assertEqual(shear["engine"], "event_driven")
        self.assertEqual(shear["scene.chute.angle_deg"], "")

        import h5py
        with h5py.File(os.path.join(self.root, "runs.h5")) as f:
            t = f["table"]
            self.assertEqual(t.attrs["rows"], 2)
            columns = list(t.attrs["columns"])
            self.assertEqual(columns, list(table[0].keys()))
            self.assertEqual(sorted(t.keys()), sorted(columns))
            self.assertEqual(t["scene.chute.angle_deg"].dtype, "float64")
            shear_angle, chute_angle = t["scene.chute.angle_deg"][:]
            self.assertTrue(math.isnan(shear_angle))
            self.assertEqual(chute_angle, 22.0)
            self.assertEqual(t["timers_s.pair"][1], 0.1 + 0.2)
            self.assertTrue(math.isnan(t["bulk.Z.0.mean"][0]))
            self.assertEqual(t["bulk.Z.0.mean"][1], 0.1)
            self.assertEqual(list(t["flow_state"].asstr()[:]), ["steady", "steady"])
            self.assertEqual(list(t["order"].asstr()[:]), ["random", ""])
            self.assertEqual(list(t["run"].asstr()[:]), [row["run"] for row in table])

    def test_explicit_outputs_and_a_summary_file_as_argument(self):
        out_csv = os.path.join(self.tmp.name, "t.csv")
        out_h5 = os.path.join(self.tmp.name, "t.h5")
        self.assertEqual(collect.main([os.path.join(self.root, "b_chute", "summary.json"),
                                       "--csv", out_csv, "--h5", out_h5]), 0)
        with open(out_csv) as f:
            table = list(csv.DictReader(f))
        self.assertEqual([row["run"] for row in table], [os.path.join(self.root, "b_chute")])

    def test_unreadable_summary_skipped_and_none_found_fails(self):
        with open(os.path.join(self.root, "no_summary", "summary.json"), "w") as f:
            f.write("{ truncated")
        r = self.collect()
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("skipping", r.stderr)
        self.assertIn("2 runs", r.stderr)
        empty = os.path.join(self.tmp.name, "empty")
        os.makedirs(empty)
        r = subprocess.run([sys.executable, os.path.join(CLUSTER, "collect.py"), empty],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 1)
        self.assertIn("no summary.json", r.stderr)


RESOLVED = """warning: chute.angle_deg: 30 is outside 21-25
# bagnold scene: every key, defaults included.
[scene]
kind = "{kind}"

[run]
equilibrate_steps = 100
steps = 2000
initial = "a [b] = c"
"""


class RunState(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def state(self, kind="chute", summary=None, checkpoint=False):
        if summary is not None:
            with open(os.path.join(self.out, "summary.json"), "w") as f:
                json.dump(summary, f)
        if checkpoint:
            open(os.path.join(self.out, "checkpoint.h5"), "w").close()
        r = subprocess.run([sys.executable, os.path.join(CLUSTER, "slurm", "run_state.py"), self.out],
                           input=RESOLVED.format(kind=kind), capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r.stdout.split()

    def test_verdicts(self):
        self.assertEqual(self.state(), ["new", "0", "2100"])
        self.assertEqual(self.state(checkpoint=True), ["resumable", "0", "2100"])
        self.assertEqual(self.state(summary={"steps": 700}), ["resumable", "700", "2100"])
        self.assertEqual(self.state(summary={"steps": 2100}), ["done", "2100", "2100"])
        self.assertEqual(self.state(summary={"steps": 900, "stopped_converged": True}), ["done", "900", "2100"])
        self.assertEqual(self.state(summary={"steps": 900, "failure": "overlap"}), ["failed", "900", "2100"])

    def test_event_driven_run_is_done_once_it_has_a_summary(self):
        self.assertEqual(self.state(kind="shear_box"), ["new", "0", "0"])
        # Stopped (wall limit, signal): a checkpoint and no summary yet.
        self.assertEqual(self.state(kind="shear_box", checkpoint=True), ["resumable", "0", "0"])
        self.assertEqual(self.state(kind="shear_box", summary={"engine": "event_driven"}), ["done", "0", "0"])


class SweepDryRun(unittest.TestCase):
    def test_task_list_names_each_run_by_its_path_below_the_common_folder(self):
        with tempfile.TemporaryDirectory() as tmp:
            scenes = [os.path.join(tmp, "scenes", name) for name in ("chute/a22.toml", "chute/a 24.toml",
                                                                     "shear/box.toml")]
            for s in scenes:
                os.makedirs(os.path.dirname(s), exist_ok=True)
                open(s, "w").close()
            out = os.path.join(tmp, "out")
            r = subprocess.run([os.path.join(CLUSTER, "slurm", "sweep.sh"), "--dry-run", "--out", out,
                                "--set", 'run.wall_limit="00:10:00"', *scenes, "--", "--ntasks=2"],
                               capture_output=True, text=True, timeout=60)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("--array=0-2", r.stdout)
            self.assertIn("--ntasks=2", r.stdout)
            lists = [f for f in os.listdir(out) if f.endswith(".list")]
            self.assertEqual(len(lists), 1)
            with open(os.path.join(out, lists[0])) as f:
                lines = f.read().splitlines()
            # As run.sbatch reads its line of the list.
            words = [subprocess.run(["bash", "-c", 'eval "set -- $LINE"; printf "%s\\n" "$@"'],
                                    env={**os.environ, "LINE": line}, capture_output=True,
                                    text=True).stdout.splitlines() for line in lines]
            self.assertEqual(words[1], [scenes[1], os.path.join(out, "chute/a 24"), "--set",
                                        'run.wall_limit="00:10:00"'])
            self.assertEqual([w[1] for w in words], [os.path.join(out, n) for n in ("chute/a22", "chute/a 24",
                                                                                   "shear/box")])
            r = subprocess.run([os.path.join(CLUSTER, "slurm", "sweep.sh"), "--dry-run", "--out", out,
                                scenes[0], scenes[0]], capture_output=True, text=True, timeout=60)
            self.assertEqual(r.returncode, 2)
            self.assertIn("given twice", r.stderr)


class CampaignJob(unittest.TestCase):
    def test_options_the_job_sets_itself_are_refused(self):
        # campaign.sbatch takes --jobs from the job's CPUs and gives the successors BAGNOLD: one
        # line and exit 2, before anything runs or any folder is made.
        with tempfile.TemporaryDirectory() as tmp:
            root = os.path.join(tmp, "root")
            for option, words in (("--jobs=3", "sbatch -c"), ("--bagnold", "set BAGNOLD"), ("--background", "")):
                r = subprocess.run([os.path.join(CLUSTER, "slurm", "campaign.sbatch"), "list.toml", "--root", root,
                                    option, "x"], env={**os.environ, "BAGNOLD": "/bin/true"},
                                   capture_output=True, text=True, timeout=60)
                self.assertEqual((r.returncode, len(r.stderr.splitlines())), (2, 1), r.stderr)
                self.assertIn(option.split("=")[0], r.stderr)
                self.assertIn(words, r.stderr)
                self.assertFalse(os.path.exists(root))


if __name__ == "__main__":
    unittest.main(verbosity=2)

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""cluster/campaign.py on a tiny campaign (200 spheres on a 5 d x 5 d base, a few hundred to a
few ten thousand steps per stage, a 100-sphere shear box): one series run to completion (develop,
relax capped and "not relaxed", produce, ED at the measured phi) and run again without work;
a series relaxed and produced a second time after its first produce's chain (as if) not bounded;
a series run at its first stiffness only (--stiffness), then on; its box run again longer, once
per seed, when its verdict is one of ed_run.long.after; a series on a base 2 x 2 larger
that develops from the small series' develop (develop.from), waiting for it;
a larger shear box then makes the ED stage stale, and a longer relax cap the produce; then a series whose develop folder was made by hand (as /work/campaign/develop.sh makes them)
and interrupted, taken over by a background queue, stopped mid-produce with `campaign.py stop`
and resumed: finished stages untouched, the interrupted ones continued from their checkpoints,
a results row with provenance; what `status` says a relaxation may still cost. About 30-60 s on one
core.
Usage: test_campaign.py BAGNOLD SOURCE_DIR"""
import csv
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import tomllib
import unittest

BAGNOLD = os.path.abspath(sys.argv.pop(1))
SOURCE = os.path.abspath(sys.argv.pop(1))
CAMPAIGN = os.path.join(SOURCE, "cluster", "campaign.py")
SCENE = os.path.join(SOURCE, "input", "table2", "linear_frictionless", "k{k}_e{e}_theta{theta}.toml")
SMALL = ["particles.count=200", "box.base_x=5.0", "box.base_z=5.0", "run.equilibrate_steps=0",
         "diagnostics.bulk=[2.0,6.0]", "run.thermo_every=1000000"]
DEVELOP_SETS = ["run.sample_every=50", "output.checkpoint_every=20000"]
ED = {"set": ["shear_box.count=100", "shear_box.collisions_per_particle=20",
              "shear_box.equilibrate_collisions_per_particle=20"],
      "accept": ["steady", "slow drift", "unknown", "accelerating", "decelerating", "arrested"]}


def campaign_list(path, **changes):
    spec = {"family": "linear_frictionless", "scene": SCENE, "e_n": [0.8], "theta": [23], "stiffness": ["2e5"],
            "set": SMALL, "ed": True, "develop": {"steps": 2000, "set": DEVELOP_SETS},
            # again_after = extend_after = []: these runs are far too short for their chain verdict
            # to be known in advance, so no try after the first and no extension unless a test asks.
            "relax": {"segment": 0.05, "cap": 0.1, "sample": 0.005, "checkpoint": 0.05, "chain_chunk": 0.01,
                      "again_after": [], "extend_after": []},
            "produce": {"length": 0.1, "sample": 0.005, "checkpoint": 0.05}, "ed_run": ED}
    spec.update(changes)
    with open(path, "w") as f:
        json.dump(spec, f)
    return path


def journal(series_dir):
    with open(os.path.join(series_dir, "campaign.jsonl")) as f:
        return [json.loads(line) for line in f]


def read_json(*path):
    with open(os.path.join(*path)) as f:
        return json.load(f)


def files_of(folder):
    """{name: (mtime_ns, size)} of a stage folder's files."""
    return {n: (os.stat(os.path.join(folder, n)).st_mtime_ns, os.path.getsize(os.path.join(folder, n)))
            for n in sorted(os.listdir(folder))}


def wait_for(predicate, timeout, what):
    end = time.time() + timeout
    while not predicate():
        if time.time() > end:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.05)


class RelaxAcceptance(unittest.TestCase):
    """A relax segment's drift rates, bounded for the production (relax.drift_per_production)."""

    def test_a_segment_drifting_too_fast_for_the_production_is_not_relaxed(self):
        sys.path.insert(0, os.path.dirname(CAMPAIGN))
        import campaign  # noqa: E402
        relax, produce = {"segment": 50.0, "drift_per_production": 0.1}, {"length": 100.0}
        drifts = lambda e, q: {"drifts": {"kinetic_energy": e, "mass_flux": q}}  # noqa: E731
        calm = {"slope": 0.01, "err": 0.01}
        self.assertTrue(campaign.slow_enough(drifts(calm, calm), relax, produce))
        # 0.04 + 2 x 0.01 = 0.06 > 0.1 x 50/100: steady over its own 50, too fast for 100.
        self.assertFalse(campaign.slow_enough(drifts({"slope": 0.04, "err": 0.01}, calm), relax, produce))
        self.assertFalse(campaign.slow_enough(drifts(calm, {"slope": 0.0, "err": None}), relax, produce))
        self.assertTrue(campaign.slow_enough(drifts({"slope": 0.9, "err": 0.5}, calm), {"segment": 50.0}, produce))


class RelaxationLeft(unittest.TestCase):
    """What `status` says the current stiffness may still cost: the segments left to the cap in
    this try, at the CPU its done segments at this stiffness took, and a produce."""

    def test_segments_to_the_cap_at_the_measured_cost(self):
        sys.path.insert(0, os.path.dirname(CAMPAIGN))
        import campaign  # noqa: E402
        spec = {"relax": {"segment": 50.0, "cap": 250.0}, "produce": {"length": 100.0}}

        def stage(name, kind, k, state="done"):
            s = campaign.Stage(None, name, kind, k, 0, "", [], "")
            s.state = state
            return s
        soft = [stage("k2e5_relax01", "relax", "2e5"), stage("k2e5_produce", "produce", "2e5")]
        times = {"k2e5_relax01": 10.0, "k2e6_relax01": 100.0, "k2e6_relax02": 200.0, "k2e6_relax03": 90.0}
        at_k = [stage("k2e6_relax01", "relax", "2e6"), stage("k2e6_relax02", "relax", "2e6"),
                stage("k2e6_relax03", "relax", "2e6", "resumable")]
        # 2 of 5 done: 3 left (the running one too), 150 s each, then a produce of two segments
        self.assertEqual(campaign.relaxation_left(spec, soft + at_k, at_k[-1], times), (3, 150.0, 750.0))
        # a second try counts its own segments to the cap, at the cost of every segment at this k
        again = at_k[:2] + [stage("k2e6_produce", "produce", "2e6"), stage("k2e6_relax03", "relax", "2e6"),
                            stage("k2e6_relax04", "relax", "2e6", "running")]
        self.assertEqual(campaign.relaxation_left(spec, soft + again, again[-1], times), (4, 130.0, 780.0))
        # not in a relaxation, or none of its segments done yet: nothing to say
        self.assertIsNone(campaign.relaxation_left(spec, soft, soft[-1], times))
        first = [stage("k2e6_relax01", "relax", "2e6", "running")]
        self.assertIsNone(campaign.relaxation_left(spec, soft + first, first[0], times))


class Campaign(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = os.path.join(self.tmp.name, "root")
        self.results = os.path.join(self.tmp.name, "results")

    def tearDown(self):
        self.tmp.cleanup()

    def campaign(self, *args, timeout=120):
        r = subprocess.run([sys.executable, CAMPAIGN, *args, "--root", self.root] +
                           (["--bagnold", BAGNOLD] if args[0] != "stop" else []) +
                           (["--results", self.results] if args[0] == "run" else []),
                           capture_output=True, text=True, timeout=timeout)
        return r

    def test_one_series_to_the_end_then_nothing_to_do(self):
        lst = campaign_list(os.path.join(self.tmp.name, "list.json"))
        r = self.campaign("run", lst, "--jobs", "2")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        series = os.path.join(self.root, "table2", "linear_frictionless_e0.8_theta23")
        stages = ["develop", "k2e5_relax01", "k2e5_relax02", "k2e5_produce", "k2e5_ed"]
        self.assertEqual(sorted(n for n in os.listdir(series) if os.path.isdir(os.path.join(series, n))),
                         sorted(stages))
        events = journal(series)
        self.assertEqual([e["stage"] for e in events if e["event"] == "start"], stages)
        self.assertTrue(all(e["rc"] == 0 and e["cpu_s"] > 0 for e in events if e["event"] == "end"))
        # One `bagnold check` (an MPI start) per distinct settings: the two segments, which differ
        # only in their start, share one; the list's own settings (for dt), develop, produce and
        # the box have one each.
        self.assertEqual(len(read_json(self.root, ".campaign-check-cache.json")), 5)
        with open(os.path.join(series, "k2e5_produce", "summary.json")) as f:
            produce = json.load(f)
        self.assertTrue(produce["start"].endswith("k2e5_relax02/checkpoint.h5"))  # chained by run.initial
        with open(os.path.join(series, "k2e5_ed", "summary.json")) as f:
            ed = json.load(f)
        self.assertEqual(ed["engine"], "event_driven")
        self.assertAlmostEqual(ed["bulk"]["phi"]["mean"], produce["bulk"]["phi"]["mean"], places=9)

        # The cap: two segments without a steady verdict (far too short to be), so not relaxed.
        with open(os.path.join(self.results, "linear_frictionless.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 1)
        row = rows[0]
        self.assertEqual((row["series"], row["stage"], row["relaxed"], row["relax_segments"]),
                         ("linear_frictionless_e0.8_theta23", "k2e5_produce", "false", "2"))
        self.assertEqual(float(row["bulk.phi.mean"]), produce["bulk"]["phi"]["mean"])
        self.assertEqual(int(row["steps"]), produce["steps"])
        for column in ("cpu_s", "wall_s", "host", "date", "bagnold", "bagnold_sha256", "checkout_commit"):
            self.assertTrue(row[column], column)
        with open(os.path.join(self.results, "ed_matched.csv")) as f:
            ed_rows = list(csv.DictReader(f))
        self.assertEqual([(r["stage"], float(r["phi"])) for r in ed_rows], [("k2e5_ed", produce["bulk"]["phi"]["mean"])])
        self.assertEqual(float(ed_rows[0]["drift.pressure.slope"]), ed["drifts"]["pressure"]["slope"])  # claims' range
        with open(os.path.join(self.results, "linear_frictionless_e0.8_theta23", "k2e5_produce.json")) as f:
            record = json.load(f)
        p = record["provenance"]
        self.assertEqual(p["scene"], SCENE.format(k="2e5", e="0.8", theta="23"))
        self.assertIn("particles.count=200", p["set"])
        self.assertEqual(p["chain"]["stages"], ["k2e5_relax01", "k2e5_relax02", "k2e5_produce"])
        self.assertAlmostEqual(p["cpu_s"], sum(e["cpu_s"] for e in events
                                               if e["event"] == "end" and e["stage"] == "k2e5_produce"))
        self.assertTrue(p["bagnold_version"].startswith("bagnold"))
        self.assertEqual(record["relaxation"]["segments"], 2)
        # Steadiness over the chain: at the develop's stiffness both segments and the produce
        # (no switch to relax from).
        chain = record["chain_drift"]
        self.assertEqual(chain["windows"], 3)
        self.assertEqual(len(chain["z"]), 3)
        # About 0.2 sqrt(d/g) (steps rounded to whole blocks): chunks of 0.01 or 0.02 fill it, 8 at least.
        self.assertAlmostEqual(chain["time"], 0.2, delta=0.03)
        self.assertIn(chain["chunk"], (0.01, 0.02))
        self.assertLessEqual(abs(chain["chunks"] * chain["chunk"] - chain["time"]), chain["chunk"])
        self.assertTrue(math.isfinite(chain["drift_per_100"]) and chain["drift_per_100_err"] > 0)
        self.assertIn(chain["verdict"], ("steady", "slow drift", "accelerating", "decelerating", "unknown"))
        self.assertEqual(float(row["chain.windows"]), 3)
        self.assertEqual(row["chain.verdict"], chain["verdict"])
        self.assertFalse(record["relaxation"]["relaxed"])
        self.assertGreater(record["relaxation"]["time"], 0.09)
        self.assertIn("bulk", record["summary"])
        self.assertFalse([n for n in os.listdir(os.path.join(self.results, "linear_frictionless_e0.8_theta23"))
                          if not n.endswith(".json")])  # no raw files among the results

        before = {n: files_of(os.path.join(series, n)) for n in stages}
        r = self.campaign("run", lst)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertNotIn(" start ", r.stdout)
        self.assertEqual(len(journal(series)), len(events))
        self.assertEqual({n: files_of(os.path.join(series, n)) for n in stages}, before)
        # A dry run writes no results (and says none): with the results gone, none come back.
        shutil.rmtree(self.results)
        r = self.campaign("run", lst, "--dry-run")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertNotIn("results:", r.stdout)
        self.assertFalse(os.path.exists(self.results))
        r = self.campaign("status", lst)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stdout, r"k2e5_relax02\s+not relaxed")
        self.assertRegex(r.stdout, r"k2e5_ed\s+done")

        # A larger shear box in the list makes the ED stage made with the smaller one stale: not
        # taken as done, not run over, and the queue exits 1 until it is moved aside.
        bigger = campaign_list(os.path.join(self.tmp.name, "bigger.json"),
                               ed_run=dict(ED, set=["shear_box.count=120"] + ED["set"][1:]))
        ed_files = files_of(os.path.join(series, "k2e5_ed"))
        r = self.campaign("status", bigger)
        self.assertRegex(r.stdout, r"k2e5_ed\s+stale\s.*shear_box.count: run 100, list 120.*move the folder aside")
        self.assertRegex(r.stdout, r"k2e5_produce\s+done")
        r = self.campaign("run", bigger)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertEqual(files_of(os.path.join(series, "k2e5_ed")), ed_files)

        # A longer cap puts a third segment before the produce: the produce made from the second
        # is stale, not taken as done and not overwritten.
        lst = campaign_list(lst, relax={"segment": 0.05, "cap": 0.15, "sample": 0.005, "checkpoint": 0.05,
                                        "again_after": [], "extend_after": []})
        produce = files_of(os.path.join(series, "k2e5_produce"))
        r = self.campaign("run", lst)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("start linear_frictionless_e0.8_theta23 k2e5_relax03", r.stdout)
        self.assertEqual(files_of(os.path.join(series, "k2e5_produce")), produce)
        r = self.campaign("status", lst)
        self.assertRegex(r.stdout, r"k2e5_produce\s+stale\s.*k2e5_relax02/checkpoint.h5.*move the folder aside")

    def test_a_produce_whose_chain_is_not_bounded_is_relaxed_and_produced_again(self):
        # Every verdict counts as not bounded here, so the outcome does not hang on 0.05 sqrt(d/g)
        # runs' verdicts: one segment (the cap), the produce, then the second and last try.
        lst = campaign_list(os.path.join(self.tmp.name, "list.json"),
                            relax={"segment": 0.05, "cap": 0.05, "sample": 0.005, "checkpoint": 0.05,
                                   "chain_chunk": 0.005, "tries": 2, "extend_after": [],
                                   "again_after": ["steady", "slow drift", "accelerating", "decelerating", "unknown"]})
        r = self.campaign("run", lst, "--jobs", "2")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        series = os.path.join(self.root, "table2", "linear_frictionless_e0.8_theta23")
        stages = ["develop", "k2e5_relax01", "k2e5_produce", "k2e5_relax02", "k2e5_produce02", "k2e5_ed"]
        self.assertEqual([e["stage"] for e in journal(series) if e["event"] == "start"], stages)
        self.assertTrue(read_json(series, "k2e5_relax02", "summary.json")["start"].endswith("k2e5_produce/checkpoint.h5"))
        self.assertTrue(read_json(series, "k2e5_produce02", "summary.json")["start"].endswith("k2e5_relax02/checkpoint.h5"))
        self.assertAlmostEqual(read_json(series, "k2e5_ed", "summary.json")["bulk"]["phi"]["mean"],
                               read_json(series, "k2e5_produce02", "summary.json")["bulk"]["phi"]["mean"], places=9)
        # One row per stiffness, the last try's; the first try's record stays beside it.
        with open(os.path.join(self.results, "linear_frictionless.csv")) as f:
            self.assertEqual([r["stage"] for r in csv.DictReader(f)], ["k2e5_produce02"])
        records = os.path.join(self.results, "linear_frictionless_e0.8_theta23")
        first, second = (read_json(records, f"{n}.json") for n in ("k2e5_produce", "k2e5_produce02"))
        self.assertEqual((first["relaxation"]["try"], first["relaxation"]["stages"]), (1, ["k2e5_relax01"]))
        self.assertEqual((second["relaxation"]["try"], second["relaxation"]["stages"]), (2, ["k2e5_relax02"]))
        # Time at the stiffness before the second produce: both segments and the first produce (0.05 + 0.1 + 0.05).
        self.assertAlmostEqual(second["relaxation"]["time_at_stiffness"], 0.2, delta=0.02)
        self.assertAlmostEqual(first["relaxation"]["time_at_stiffness"], first["relaxation"]["time"], places=12)
        # The second try's chain: its own segment (it continues the produce: nothing left out) and itself.
        self.assertEqual(second["chain_drift"]["windows"], 2)
        self.assertEqual(second["provenance"]["chain"]["stages"], ["k2e5_relax02", "k2e5_produce02"])
        self.assertEqual(read_json(records, "k2e5_ed.json")["chute"]["stage"], "k2e5_produce02")
        r = self.campaign("run", lst)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertNotIn(" start ", r.stdout)  # tries = 2: no third

    def test_a_chain_too_short_to_judge_is_extended_on_a_branch(self):
        # Every verdict counts as too short to judge here: the produce at 2e5 is extended, the
        # extension judged over the chain and both productions, and 2e6 starts from the produce.
        every = ["steady", "slow drift", "accelerating", "decelerating", "unknown"]
        lst = campaign_list(os.path.join(self.tmp.name, "list.json"), stiffness=["2e5", "2e6"],
                            relax={"segment": 0.05, "cap": 0.05, "sample": 0.005, "checkpoint": 0.05,
                                   "chain_chunk": 0.005, "again_after": [], "extend_after": every},
                            ed_run=dict(ED, accept=every))
        r = self.campaign("run", lst)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        series = os.path.join(self.root, "table2", "linear_frictionless_e0.8_theta23")
        started = [e["stage"] for e in journal(series) if e["event"] == "start"]
        self.assertEqual(started, ["develop", "k2e5_relax01", "k2e5_produce", "k2e5_extend", "k2e5_ed", "k2e6_relax01",
                                   "k2e6_produce", "k2e6_extend", "k2e6_ed"])
        self.assertTrue(read_json(series, "k2e5_extend", "summary.json")["start"].endswith("k2e5_produce/checkpoint.h5"))
        self.assertTrue(read_json(series, "k2e6_relax01", "summary.json")["start"].endswith("k2e5_produce/checkpoint.h5"))
        self.assertAlmostEqual(read_json(series, "k2e5_ed", "summary.json")["bulk"]["phi"]["mean"],
                               read_json(series, "k2e5_extend", "summary.json")["bulk"]["phi"]["mean"], places=9)
        records = os.path.join(self.results, "linear_frictionless_e0.8_theta23")
        produce, extend = (read_json(records, f"{n}.json") for n in ("k2e5_produce", "k2e5_extend"))
        self.assertEqual(extend["chain_drift"]["windows"], produce["chain_drift"]["windows"] + 1)
        self.assertEqual(extend["relaxation"]["extends"], "k2e5_produce")
        self.assertAlmostEqual(extend["relaxation"]["time_at_stiffness"],
                               produce["relaxation"]["time_at_stiffness"] + 0.1, delta=0.01)
        self.assertEqual(extend["provenance"]["chain"]["stages"], ["k2e5_relax01", "k2e5_produce", "k2e5_extend"])
        self.assertEqual(read_json(records, "k2e5_ed.json")["chute"]["stage"], "k2e5_extend")
        with open(os.path.join(self.results, "linear_frictionless.csv")) as f:
            self.assertEqual([r["stage"] for r in csv.DictReader(f)], ["k2e5_extend", "k2e6_extend"])

    def test_a_drifting_box_is_run_again_longer_once_per_seed(self):
        # A box whose verdict is not among ed_run.long.after gets no longer box; named there (every
        # verdict, so that the outcome does not hang on a 100-sphere box), it gets one per seed,
        # with ed_run.long.set, beside the box that is not run again, each row in ed_long.csv.
        lst = campaign_list(os.path.join(self.tmp.name, "list.json"), ed_run=dict(ED, long={"after": [], "seeds": [2, 1]}))
        r = self.campaign("run", lst)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        series = os.path.join(self.root, "table2", "linear_frictionless_e0.8_theta23")
        self.assertNotIn("k2e5_ed_long_s1", os.listdir(series))
        self.assertFalse(os.path.exists(os.path.join(self.results, "ed_long.csv")))
        box = files_of(os.path.join(series, "k2e5_ed"))
        every = ["steady", "drifting", "unknown"]
        lst = campaign_list(lst, ed_run=dict(ED, long={"after": every, "seeds": [2, 1],
                                                       "set": ["shear_box.collisions_per_particle=40"]}))
        r = self.campaign("run", lst)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual(files_of(os.path.join(series, "k2e5_ed")), box)
        self.assertEqual([e["stage"] for e in journal(series) if e["event"] == "start"][-2:],
                         ["k2e5_ed_long_s2", "k2e5_ed_long_s1"])
        ed = read_json(series, "k2e5_ed", "summary.json")
        with open(os.path.join(self.results, "ed_long.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([(r["stage"], r["seed"]) for r in rows], [("k2e5_ed_long_s1", "1"), ("k2e5_ed_long_s2", "2")])
        for r, seed in zip(rows, (1, 2)):
            long = read_json(series, f"k2e5_ed_long_s{seed}", "summary.json")
            self.assertEqual((long["scene"]["run"]["seed"], long["scene"]["shear_box"]["phi"]),
                             (seed, ed["scene"]["shear_box"]["phi"]))
            self.assertEqual(long["collisions"], 40 * 100)  # twice the box's 20 per particle
            self.assertEqual((float(r["phi"]), float(r["k_n"]), float(r["production_strain"])),
                             (ed["scene"]["shear_box"]["phi"], 2e5, long["sim_time"]))
            self.assertEqual(float(r["bulk.B_yy.mean"]), long["bulk"]["B_yy"]["mean"])
        with open(os.path.join(self.results, "ed_matched.csv")) as f:
            self.assertEqual([r["stage"] for r in csv.DictReader(f)], ["k2e5_ed"])
        self.assertEqual(read_json(self.results, "linear_frictionless_e0.8_theta23", "k2e5_ed_long_s1.json")
                         ["chute"]["stage"], "k2e5_produce")
        r = self.campaign("status", lst)
        self.assertRegex(r.stdout, r"k2e5_ed_long_s2\s+done")

    def test_the_cheap_end_first_then_the_rest(self):
        # The frictional list's way (mu = 0.5, no shear box): --stiffness 2e5 runs every stage at
        # 2e5 (the develop with them) and none at 2e6; a run without it then goes on at 2e6 from
        # the 2e5 produce and redoes nothing. The rows carry the scene's mu (the figures' model).
        lst = campaign_list(os.path.join(self.tmp.name, "list.json"), stiffness=["2e5", "2e6"], family="linear_friction",
                            scene=SCENE.replace("linear_frictionless", "linear_friction"), e_n=[0.9], ed=False)
        r = self.campaign("run", lst, "--stiffness", "2e5")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        series = os.path.join(self.root, "table2", "linear_friction_e0.9_theta23")
        first = ["develop", "k2e5_relax01", "k2e5_relax02", "k2e5_produce"]
        self.assertEqual([e["stage"] for e in journal(series) if e["event"] == "start"], first)
        r = self.campaign("run", lst)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual([e["stage"] for e in journal(series) if e["event"] == "start"],
                         first + ["k2e6_relax01", "k2e6_relax02", "k2e6_produce"])
        self.assertTrue(read_json(series, "k2e6_relax01", "summary.json")["start"].endswith("k2e5_produce/checkpoint.h5"))
        with open(os.path.join(self.results, "linear_friction.csv")) as f:
            self.assertEqual([(r["k_n"], r["mu"]) for r in csv.DictReader(f)], [("200000.0", "0.5"), ("2000000.0", "0.5")])
        for bad in ("3e5", "soft"):
            r = self.campaign("run", lst, "--stiffness", bad)
            self.assertEqual((r.returncode, r.stderr.strip()),
                             (2, f"campaign.py: --stiffness {bad}: expected one of the lists' stiffnesses (2e5, 2e6)"))

    def test_a_larger_base_develops_from_the_smaller_series(self):
        # develop.from (the 8000-sphere list's way): the wide series' develop starts from the small
        # series' finished develop, repeated 2 x 2 by run.initial, and waits for it until then.
        small = campaign_list(os.path.join(self.tmp.name, "small.json"), ed=False)
        wide = campaign_list(os.path.join(self.tmp.name, "wide.json"), ed=False, family="linear_frictionless_wide",
                             set=["particles.count=800", "box.base_x=10.0", "box.base_z=10.0"] + SMALL[3:],
                             develop={"steps": 1000, "set": DEVELOP_SETS,
                                      "from": "table2/linear_frictionless_e{e}_theta{theta}/develop"})
        source = os.path.join(self.root, "table2", "linear_frictionless_e0.8_theta23", "develop")
        r = self.campaign("status", wide)
        self.assertRegex(r.stdout, r"linear_frictionless_wide_e0.8_theta23\s+develop\s+waiting\s.*for " + source)
        r = self.campaign("run", wide)  # nothing in this queue finishes the source: it says so, runs nothing
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("not started: linear_frictionless_wide_e0.8_theta23 develop, waiting for " + source, r.stdout)
        self.assertFalse(os.path.exists(os.path.join(self.root, "table2", "linear_frictionless_wide_e0.8_theta23")))
        r = self.campaign("run", small, wide, "--jobs", "2")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        series = os.path.join(self.root, "table2", "linear_frictionless_wide_e0.8_theta23")
        develop = read_json(series, "develop", "summary.json")
        self.assertEqual((develop["start"], develop["particles"]), (f"initial {source}/checkpoint.h5", 800))
        (source_end,) = [e for e in journal(os.path.dirname(source)) if e["event"] == "end" and e["stage"] == "develop"]
        (wide_start,) = [e for e in journal(series) if e["event"] == "start" and e["stage"] == "develop"]
        self.assertGreaterEqual(wide_start["time"], source_end["time"])
        self.assertEqual([e["stage"] for e in journal(series) if e["event"] == "start"],
                         ["develop", "k2e5_relax01", "k2e5_relax02", "k2e5_produce"])

    def test_a_collapsed_shear_box_and_an_arrested_bed_are_results(self):
        # phi = 0.60 (the last --set wins over the chute's) is beyond arrested dynamics at e_n = 0.8:
        # 500 spheres collapse within 2 s (test_shear_box.cpp, ADenseInelasticBoxCollapses...).
        lst = campaign_list(os.path.join(self.tmp.name, "list.json"),
                            ed_run=dict(ED, set=["shear_box.count=500", "shear_box.collisions_per_particle=20000",
                                                 "shear_box.equilibrate_collisions_per_particle=20000",
                                                 "shear_box.phi=0.60"]))
        r = self.campaign("run", lst)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)  # a stage failed
        name = "linear_frictionless_e0.8_theta23"
        record = read_json(self.results, name, "k2e5_ed.json")
        self.assertEqual(record["summary"]["flow_state"], "inelastic_collapse")
        self.assertIn("inelastic collapse", record["summary"]["failure"])
        with open(os.path.join(self.results, "ed_matched.csv")) as f:
            (row,) = list(csv.DictReader(f))
        self.assertEqual((row["stage"], row["flow_state"]), ("k2e5_ed", "inelastic_collapse"))
        self.assertIn("inelastic collapse", row["failure"])
        self.assertEqual(float(row["phi"]), read_json(self.root, "table2", name, "k2e5_produce", "summary.json")
                         ["bulk"]["phi"]["mean"])

        # A bed that stopped in its first segment (its verdict rewritten, as bagnold would write it)
        # ends the series there, and the stiffness's row says so, with the bulk values and Q6.
        segment = os.path.join(self.root, "table2", name, "k2e5_relax01", "summary.json")
        summary = read_json(segment)
        write = dict(summary, flow_state="arrested")
        with open(segment, "w") as f:
            json.dump(write, f)
        r = self.campaign("run", lst)
        self.assertIn(f"results: {name} k2e5_relax01", r.stdout)
        r = self.campaign("status", lst)
        self.assertRegex(r.stdout, r"k2e5_relax01\s+arrested")
        self.assertNotRegex(r.stdout, r"k2e5_produce")
        with open(os.path.join(self.results, "linear_frictionless.csv")) as f:
            (row,) = list(csv.DictReader(f))  # it replaced the produce's row at 2e5
        self.assertEqual((row["stage"], row["flow_state"]), ("k2e5_relax01", "arrested"))
        self.assertEqual(float(row["bulk.q6.mean"]), summary["bulk"]["q6"]["mean"])
        self.assertAlmostEqual(float(row["time_at_stiffness"]), summary["steps"] * float(row["dt"]))
        self.assertEqual(read_json(self.results, name, "k2e5_relax01.json")["arrested"]["stages"], ["k2e5_relax01"])

    def test_the_committed_lists_start_every_series_from_an_existing_scene(self):
        folder = os.path.join(SOURCE, "cluster", "campaign")
        for name in sorted(os.listdir(folder)):
            with self.subTest(name):
                r = self.campaign("run", os.path.join(folder, name), "--dry-run", "--jobs", "20")
                self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
                starts = [line for line in r.stdout.splitlines() if line.startswith("would start")]
                with open(os.path.join(folder, name), "rb") as f:
                    spec = tomllib.load(f)
                count = len(spec["e_n"]) * len(spec["theta"])
                if "from" in spec["develop"]:  # each develop waits for another list's, absent here
                    self.assertEqual(starts, [], r.stdout)
                    r = self.campaign("status", os.path.join(folder, name))
                    self.assertEqual(len(re.findall(r" develop +waiting +0/\d+ .* for /", r.stdout)), count, r.stdout)
                    continue
                self.assertEqual(len(starts), count, r.stdout)
                self.assertTrue(all(" develop (new" in line for line in starts), r.stdout)

    def test_the_lists_settings_for_the_scripts_that_continue_its_runs(self):
        lst = campaign_list(os.path.join(self.tmp.name, "list.json"))
        run = lambda *a: subprocess.run([sys.executable, CAMPAIGN, "sets", lst, *a],  # noqa: E731
                                        capture_output=True, text=True).stdout.splitlines()
        self.assertEqual(run(), [w for item in SMALL for w in ("--set", item)])
        self.assertEqual(run("--ed"), [w for item in ED["set"] for w in ("--set", item)])

    def test_series_chosen_by_any_of_several_globs(self):
        lst = os.path.join(SOURCE, "cluster", "campaign", "table2_linear_frictionless.toml")
        r = self.campaign("run", lst, "--dry-run", "--jobs", "20", "--series", "*_e0.8_theta23",
                          "--series", "*_e0.6_theta2[12]")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        starts = [line.split()[2] for line in r.stdout.splitlines() if line.startswith("would start")]
        self.assertEqual(sorted(starts), ["linear_frictionless_e0.6_theta21", "linear_frictionless_e0.6_theta22",
                                          "linear_frictionless_e0.8_theta23"])

    def test_a_stage_that_cannot_start_is_failed_and_the_queue_says_so(self):
        lst = campaign_list(os.path.join(self.tmp.name, "list.json"), stiffness=["9e9"])
        r = self.campaign("run", lst)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        r = self.campaign("status", lst)
        self.assertRegex(r.stdout, r"develop\s+failed\s.*k9e9_e0.8_theta23.toml")
        r = self.campaign("run", os.path.join(self.tmp.name, "no_such_list.json"))
        self.assertEqual(r.returncode, 2)

    def test_hand_made_develop_taken_over_then_stopped_and_resumed(self):
        # Whatever the verdict (a bed 7 d deep may even arrest): this test is about the chaining.
        accept = ["steady", "unknown", "accelerating", "decelerating", "arrested"]
        lst = campaign_list(os.path.join(self.tmp.name, "list.json"),
                            develop={"steps": 200000, "set": DEVELOP_SETS},
                            relax={"segment": 0.05, "cap": 0.1, "sample": 0.005, "checkpoint": 0.05, "accept": accept,
                                   "extend_after": []},
                            produce={"length": 20.0, "sample": 0.05, "checkpoint": 0.5}, ed=False)
        series = os.path.join(self.root, "table2", "linear_frictionless_e0.8_theta23")
        develop = os.path.join(series, "develop")
        os.makedirs(develop)
        # As develop.sh does it: bagnold by hand in the campaign's layout, stopped after a checkpoint.
        argv = [BAGNOLD, "run", SCENE.format(k="2e5", e="0.8", theta="23"), "--out", develop]
        for s in SMALL + ["run.steps=200000"] + DEVELOP_SETS:
            argv += ["--set", s]
        with open(os.path.join(develop, "run.log"), "w") as log:
            hand = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT)
        try:
            wait_for(lambda: os.path.exists(os.path.join(develop, "checkpoint.h5")), 60, "the first checkpoint")
            r = self.campaign("status", lst)
            self.assertRegex(r.stdout, r"develop\s+running\s.*running elsewhere \(pid %d\)" % hand.pid)
        finally:
            hand.send_signal(signal.SIGTERM)
            self.assertEqual(hand.wait(timeout=60), 0)
        self.assertNotIn("campaign.jsonl", os.listdir(series))

        r = self.campaign("run", lst, "--background")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        produce = os.path.join(series, "k2e5_produce")
        queue = os.path.join(self.root, "campaign.pid")
        wait_for(lambda: os.path.exists(os.path.join(produce, "checkpoint.h5")) or not os.path.exists(queue), 90,
                 "the produce's first checkpoint")
        self.assertTrue(os.path.exists(queue), "the queue ended before the produce's first checkpoint")
        r = self.campaign("stop")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.root, "campaign.pid")))
        with open(os.path.join(produce, "summary.json")) as f:
            stopped = json.load(f)
        with open(os.path.join(produce, "run.log")) as f:
            self.assertIn("Continue with", f.read())
        events = journal(series)
        self.assertEqual(events[-1]["stage"], "k2e5_produce")
        self.assertTrue(events[-1]["stopped"])
        self.assertEqual(events[-1]["rc"], 0)
        self.assertLess(stopped["steps"], events[-2]["target"])
        r = self.campaign("status", lst)
        self.assertRegex(r.stdout, r"k2e5_produce\s+resumable\s+%d/" % stopped["steps"])

        finished = {n: files_of(os.path.join(series, n)) for n in ("develop", "k2e5_relax01")}
        r = self.campaign("run", lst)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual({n: files_of(os.path.join(series, n)) for n in ("develop", "k2e5_relax01")}, finished)
        events = journal(series)
        starts = [e for e in events if e["event"] == "start"]
        self.assertEqual([e["stage"] for e in starts], ["develop", "k2e5_relax01", "k2e5_produce", "k2e5_produce"])
        self.assertIn("--restart", starts[0]["argv"])  # develop.sh's folder continued, not restarted
        self.assertNotIn("--restart", starts[2]["argv"])
        self.assertIn("--restart", starts[3]["argv"])
        with open(os.path.join(produce, "summary.json")) as f:
            done = json.load(f)
        self.assertEqual(done["steps"], starts[3]["target"])
        with open(os.path.join(produce, "run.log")) as f:
            self.assertIn(f"start: restart {produce}/checkpoint.h5 at step {stopped['steps']}", f.read())
        with open(os.path.join(develop, "summary.json")) as f:
            self.assertEqual(json.load(f)["steps"], 200000)

        with open(os.path.join(self.results, "linear_frictionless_e0.8_theta23", "k2e5_produce.json")) as f:
            p = json.load(f)["provenance"]
        ends = [e for e in events if e["event"] == "end" and e["stage"] == "k2e5_produce"]
        self.assertEqual(len(ends), 2)
        self.assertAlmostEqual(p["cpu_s"], sum(e["cpu_s"] for e in ends))
        self.assertAlmostEqual(p["wall_s"], sum(e["wall_s"] for e in ends))
        self.assertEqual(p["chain"]["unmeasured_launches"], [])
        self.assertEqual(p["series_so_far"]["unmeasured_launches"], ["develop"])  # its first part ran by hand
        with open(os.path.join(self.results, "linear_frictionless.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([(r["stage"], r["relaxed"], int(r["steps"])) for r in rows],
                         [("k2e5_produce", "true", done["steps"])])


if __name__ == "__main__":
    unittest.main(verbosity=2)

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""cluster/results_merge.py and `campaign.py merge` on small hand-made CSVs and a results folder:
a (series, stiffness) replaced whole, the other rows kept byte for byte, the committed header and
line ends kept, the stiffness read from k_n or the stage, --series, --stiffness and --groups-of (only the
(series, stiffness) groups a results folder holds), a second merge changing
nothing, and a bad row refused with exit 2 and nothing written. Under a second.
Usage: test_results_merge.py SOURCE_DIR"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.path.abspath(sys.argv.pop(1))
CAMPAIGN = os.path.join(SOURCE, "cluster", "campaign.py")
sys.path.insert(0, os.path.join(SOURCE, "cluster"))
sys.dont_write_bytecode = True
import results_merge  # noqa: E402

FAMILY = ("series,stage,k_n,phi,odd\n"
          "A,k2e5_produce,200000.0,0.5750,\"x, y\"\n"
          "A,k2e6_produce,2000000.0,0.5760,\n"
          "B,k2e5_produce,200000.0,0.5600,\n")


def write(path, text):
    with open(path, "w", newline="") as f:
        f.write(text)
    return path


def read(path):
    with open(path, newline="") as f:
        return f.read()


def merge(*args):
    return subprocess.run([sys.executable, CAMPAIGN, "merge", *args], capture_output=True, text=True)


class MergeRows(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = lambda name: os.path.join(self.dir.name, name)

    def tearDown(self):
        self.dir.cleanup()

    def test_a_later_try_replaces_its_stiffness_and_a_new_series_is_sorted_in(self):
        committed = write(self.path("family.csv"), FAMILY)
        new = write(self.path("new.csv"), "series,stage,k_n,phi,extra\n"
                                          "C,k2e5_produce,200000.0,0.5500,1\n"
                                          "A,k2e6_produce02,2000000.0,0.5770,2\n")
        text, groups = results_merge.merge_file(new, committed)
        self.assertEqual(groups, {("A", (2e6, "")): "replaced", ("C", (2e5, "")): "new"})
        lines = text.split("\n")
        self.assertEqual(lines[0], "series,stage,k_n,phi,odd,extra")  # committed order, then the new column
        self.assertEqual(lines[1], "A,k2e5_produce,200000.0,0.5750,\"x, y\",")  # kept as it was
        self.assertEqual(lines[2], "A,k2e6_produce02,2000000.0,0.5770,,2")  # the first try's row is gone
        self.assertEqual(lines[3], "B,k2e5_produce,200000.0,0.5600,,")
        self.assertEqual(lines[4], "C,k2e5_produce,200000.0,0.5500,,1")
        self.assertEqual(len(lines), 6)

    def test_a_file_merged_into_itself_is_unchanged_with_its_line_ends(self):
        crlf = write(self.path("matched.csv"), FAMILY.replace("\n", "\r\n"))
        text, groups = results_merge.merge_file(crlf, crlf)
        self.assertEqual(list(groups.values()), ["unchanged"] * 3)
        self.assertEqual(text, FAMILY.replace("\n", "\r\n"))

    def test_the_stage_gives_the_stiffness_and_a_chain_moved_aside_is_its_own(self):
        committed = write(self.path("profile.csv"), "series,stage,T\n"
                                                    "A,k2e5_extend,1\nA,k2e5_produce,2\nA,k2e8_relax01,3\n")
        new = write(self.path("new.csv"), "series,stage,T\nA,k2e5_produce,20\n")
        text, _ = results_merge.merge_file(new, committed)
        self.assertEqual(text, "series,stage,T\nA,k2e5_produce,20\nA,k2e8_relax01,3\n")  # 2e5 whole
        noise = write(self.path("noise.csv"), "series,k_n,w\nA,2e8,1\nA,2e8.cap200,2\n")
        new = write(self.path("new2.csv"), "series,k_n,w\nA,2e8,5\n")
        text, groups = results_merge.merge_file(new, noise)
        self.assertEqual(list(groups), [("A", (2e8, ""))])
        self.assertEqual(text, "series,k_n,w\nA,2e8,5\nA,2e8.cap200,2\n")

    def test_only_the_series_asked_for(self):
        committed = write(self.path("family.csv"), FAMILY)
        new = write(self.path("new.csv"), "series,stage,k_n,phi\nA,k2e5_produce,200000.0,0.1\n"
                                          "B,k2e5_produce,200000.0,0.2\n")
        text, groups = results_merge.merge_file(new, committed, ["B*"])
        self.assertEqual(list(groups), [("B", (2e5, ""))])
        self.assertIn("A,k2e5_produce,200000.0,0.5750", text)
        self.assertIn("B,k2e5_produce,200000.0,0.2", text)
        self.assertEqual(results_merge.merge_file(new, committed, ["D*"]), (None, {}))
        self.assertEqual(results_merge.merge_file(new, committed, None, {2e6}), (None, {}))
        self.assertEqual(len(results_merge.merge_file(new, committed, None, {2e5})[1]), 2)


class MergeCommand(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.results = os.path.join(self.dir.name, "results")
        self.into = os.path.join(self.dir.name, "table2")
        os.makedirs(os.path.join(self.results, "C"))
        os.makedirs(self.into)
        write(os.path.join(self.into, "family.csv"), FAMILY)
        write(os.path.join(self.results, "family.csv"), "series,stage,k_n,phi\nC,k2e5_produce,200000.0,0.55\n")
        write(os.path.join(self.results, "C", "k2e5_produce.json"), json.dumps({"series": "C"}) + "\n")

    def tearDown(self):
        self.dir.cleanup()

    def test_a_results_folder_lands_once(self):
        r = merge(self.results, "--into", self.into)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("merge: family.csv C 2e5 (new)", r.stdout)
        self.assertEqual(read(os.path.join(self.into, "C", "k2e5_produce.json")), '{"series": "C"}\n')
        self.assertTrue(read(os.path.join(self.into, "family.csv")).endswith("C,k2e5_produce,200000.0,0.55,\n"))
        before = read(os.path.join(self.into, "family.csv"))
        again = merge(self.results, "--into", self.into)
        self.assertIn("0 file(s) changed", again.stdout)
        self.assertEqual(read(os.path.join(self.into, "family.csv")), before)
        crlf = write(os.path.join(self.into, "matched.csv"), FAMILY.replace("\n", "\r\n"))
        self.assertIn("0 file(s) changed", merge(crlf, "--into", self.into).stdout)  # its line ends kept

    def test_only_the_stiffness_asked_for_json_included(self):
        write(os.path.join(self.results, "C", "k2e6_produce.json"), "{}\n")
        r = merge(self.results, "--into", self.into, "--stiffness", "2e6")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(os.listdir(os.path.join(self.into, "C")), ["k2e6_produce.json"])
        self.assertEqual(read(os.path.join(self.into, "family.csv")), FAMILY)
        self.assertEqual(merge(self.results, "--into", self.into, "--stiffness", "stiff").returncode, 2)

    def test_groups_of_takes_only_the_groups_the_results_hold(self):
        # a table made from a root that also holds C at 2e6 (still running) and A at 2e5
        table = write(os.path.join(self.dir.name, "matched.csv"), "series,k_n,phi\n"
                      "A,2e5,0.1\nC,2e5,0.2\nC,2e6,0.3\n")
        r = merge(table, "--into", self.into, "--groups-of", self.results)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(read(os.path.join(self.into, "matched.csv")), "series,k_n,phi\nC,2e5,0.2\n")
        self.assertIn("0 file(s) changed", merge(table, "--into", self.into, "--groups-of", self.results,
                                                 "--stiffness", "2e6").stdout)
        r = merge(table, "--into", self.into, "--groups-of", table)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--groups-of", r.stderr)

    def test_a_bad_row_is_refused_and_nothing_is_written(self):
        write(os.path.join(self.results, "other.csv"), "series,stage,phi\nC,develop,0.5\n")
        r = merge(self.results, "--into", self.into)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertIn("other.csv, line 2: expected a series and a stiffness", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.into, "C")))  # not even the json
        self.assertEqual(read(os.path.join(self.into, "family.csv")), FAMILY)


if __name__ == "__main__":
    unittest.main()

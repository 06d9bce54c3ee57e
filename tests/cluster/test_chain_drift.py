#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""cluster/chain_drift.py on synthetic chains of known answer: six windows of 50 sqrt(d/g) of a
kinetic energy with fast noise and a slow stationary fluctuation (AR(1), 2 %, correlation time
30 sqrt(d/g)), as the 2000-sphere chutes show. Each window's own error (1 %) misses the slow part,
as the engine's does. Without a trend the chain's drift lies within 2 of its errors in 92 % of
300 chains (95 % for an exact error: with 12-24 chunks the correlation correction is
approximate), and the verdict is steady for 276 of them; a real rise of 5 % per 100 sqrt(d/g)
is found at more than 3 errors in 80 of 100 and its size within 2 errors in 92, its verdict a
slow drift (bounded by a tolerance of 10 % per 100) in 88; a rise of 20 % is accelerating in all
100. The asserted bounds sit below those measured rates. Windows too short for their own error
count as unknown. A window is finished at its own equilibrate_steps + steps, without a failure."""
import json
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cluster"))
import chain_drift  # noqa: E402

SAMPLE, WINDOW, WINDOWS = 0.05, 50.0, 6


def chain(seed, rise_per_100=0.0):
    rng = np.random.default_rng(seed)
    n = int(WINDOW / SAMPLE)
    a = np.exp(-SAMPLE / 30.0)
    slow, out = 0.02 * rng.normal(), []
    for w in range(WINDOWS):
        t = SAMPLE * (np.arange(n) + 1)
        e = np.empty(n)
        for k in range(n):
            slow = a * slow + 0.02 * np.sqrt(1 - a * a) * rng.normal()
            time = w * WINDOW + t[k]
            e[k] = 12.0 * (1.0 + rise_per_100 * time / 100.0 + slow + 0.03 * rng.normal())
        x = t - t.mean()
        slope = (x @ (e - e.mean())) / (x @ x) * WINDOW / e.mean()
        out.append(({"slope": slope, "err": 0.01}, t, e))  # a window's own error, too small
    return out


class ChainDrift(unittest.TestCase):
    def test_a_stationary_chain_has_no_significant_drift(self):
        within = naive = steady = 0
        for seed in range(100):
            windows = chain(seed)
            c = chain_drift.chain_stats(windows)
            self.assertIn((c["chunk"], c["chunks"]), ((12.5, 24), (25.0, 12)))  # 50: 6 chunks, too few
            within += abs(c["drift_per_100"]) < 2.0 * c["drift_per_100_err"]
            naive += all(abs(d["slope"]) < 3.0 * d["err"] for d, *_ in windows)  # every window "steady"
            steady += chain_drift.verdict(c, 0.1) == "steady"
        self.assertGreaterEqual(within, 85)
        self.assertGreaterEqual(steady, 85)
        self.assertLess(naive, 20)  # the windows' own verdicts: most chains have a "drifting" window

    def test_a_real_rise_is_found(self):
        found = close = slow = fast = 0
        truth = 0.05 / (1 + 0.05 * 1.5)  # relative to the chain's mean, 1.075 times the start
        for seed in range(100):
            c = chain_drift.chain_stats(chain(seed, 0.05))
            found += c["drift_per_100"] > 3.0 * c["drift_per_100_err"]
            close += abs(c["drift_per_100"] - truth) < 2.0 * c["drift_per_100_err"]
            slow += chain_drift.verdict(c, 0.1) == "slow drift"
            fast += chain_drift.verdict(chain_drift.chain_stats(chain(seed, 0.2)), 0.1) == "accelerating"
        self.assertGreaterEqual(found, 72)
        self.assertGreaterEqual(close, 85)
        self.assertGreaterEqual(slow, 80)
        self.assertEqual(fast, 100)

    def test_the_verdict_on_its_boundaries(self):
        v = lambda d, err: chain_drift.verdict({"drift_per_100": d, "drift_per_100_err": err}, 0.1)  # noqa: E731
        self.assertEqual((v(0.01, 0.02), v(-0.05, 0.02), v(-0.09, 0.02), v(0.12, 0.02)),
                         ("steady", "slow drift", "decelerating", "accelerating"))
        self.assertEqual((v(0.02, 0.05), chain_drift.verdict(None, 0.1)), ("unknown", "unknown"))

    def test_one_long_window_is_a_chain_and_the_chunks_grow_to_the_largest_error(self):
        windows = chain(3)
        c = chain_drift.chain_stats(windows[:2])  # 100 sqrt(d/g): 8 chunks of 12.5, too few of 25
        self.assertEqual((c["chunk"], c["chunks"]), (12.5, 8))
        self.assertIsNone(chain_drift.chain_stats(windows[:1]))  # 50: 4 chunks
        c = chain_drift.chain_stats(windows)
        t = np.concatenate([w[1] - w[1][0] + i * WINDOW for i, w in enumerate(windows)])  # as chain_stats lays them
        e = np.concatenate([w[2] for w in windows])
        for chunk in (12.5, 25.0):
            self.assertLessEqual(chain_drift.chunk_drift(t, e, WINDOWS * WINDOW, chunk)["drift_per_100_err"],
                                 c["drift_per_100_err"])

    def test_too_little_is_none_and_a_window_without_error_is_unknown(self):
        windows = chain(1)
        self.assertIsNone(chain_drift.chain_stats([windows[0], None]))
        windows[2] = ({"slope": None, "err": None}, windows[2][1], windows[2][2])
        c = chain_drift.chain_stats(windows)
        self.assertIsNone(c["z"][2])
        self.assertEqual(len([z for z in c["z"] if z is not None]), WINDOWS - 1)

    def test_a_window_is_finished_at_its_own_steps_and_without_a_failure(self):
        with tempfile.TemporaryDirectory() as d:
            def summary(**kw):
                run = {"steps": 1000, "equilibrate_steps": 200}
                with open(os.path.join(d, "summary.json"), "w") as f:
                    json.dump({"scene": {"run": run}, **kw}, f)
            self.assertFalse(chain_drift.finished(d))  # no summary
            summary(steps=1000)  # short of equilibrate_steps + steps
            self.assertFalse(chain_drift.finished(d))
            summary(steps=1200)
            self.assertTrue(chain_drift.finished(d))
            summary(steps=1200, failure="overlap beyond 5 % of d")
            self.assertFalse(chain_drift.finished(d))
            self.assertIsNone(chain_drift.window(d))


if __name__ == "__main__":
    unittest.main()

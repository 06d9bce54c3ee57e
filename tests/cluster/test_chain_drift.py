#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""cluster/chain_drift.py on synthetic chains of known answer: six windows of 50 sqrt(d/g) of a
kinetic energy with fast noise and a slow stationary fluctuation (AR(1), 2 %, correlation time
30 sqrt(d/g)), as the 2000-sphere chutes show. Each window's own error (1 %) misses the slow part,
as the engine's does. Without a trend the chain's drift lies within 2 of its errors in 87 % of
300 chains (95 % for an exact error: with 12 chunks the correlation correction is approximate);
a real rise of 5 % per 100 sqrt(d/g) is found at more than 3 errors in 83 of 100. The asserted
bounds sit below those measured rates. Windows too short for their own error count as unknown."""
import os
import sys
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
        within = naive = 0
        for seed in range(100):
            windows = chain(seed)
            c = chain_drift.chain_stats(windows)
            self.assertEqual((c["windows"], c["chunks"]), (WINDOWS, 12))
            within += abs(c["drift_per_100"]) < 2.0 * c["drift_per_100_err"]
            naive += all(abs(d["slope"]) < 3.0 * d["err"] for d, *_ in windows)  # every window "steady"
        self.assertGreaterEqual(within, 78)
        self.assertLess(naive, 20)  # the windows' own verdicts: most chains have a "drifting" window

    def test_a_real_rise_is_found(self):
        found = close = 0
        truth = 0.05 / (1 + 0.05 * 1.5)  # relative to the chain's mean, 1.075 times the start
        for seed in range(100):
            c = chain_drift.chain_stats(chain(seed, 0.05))
            found += c["drift_per_100"] > 3.0 * c["drift_per_100_err"]
            close += abs(c["drift_per_100"] - truth) < 2.0 * c["drift_per_100_err"]
        self.assertGreaterEqual(found, 72)
        self.assertGreaterEqual(close, 78)

    def test_too_little_is_none_and_a_window_without_error_is_unknown(self):
        windows = chain(1)
        self.assertIsNone(chain_drift.chain_stats(windows[:1]))
        self.assertIsNone(chain_drift.chain_stats([windows[0], None]))
        windows[2] = ({"slope": None, "err": None}, windows[2][1], windows[2][2])
        c = chain_drift.chain_stats(windows)
        self.assertIsNone(c["z"][2])
        self.assertEqual(len([z for z in c["z"] if z is not None]), WINDOWS - 1)


if __name__ == "__main__":
    unittest.main()

# SPDX-License-Identifier: MIT
"""Steadiness over a chain of consecutive windows of one flow (a stiffness's relax segments and
its produce). One window's drift error comes from its own fluctuations and misses those slower
than the window (2000 spheres: +-2 % over 25-100 sqrt(d/g)), so its verdict speaks for the window,
not for the flow. Over the chain, for a flow steady on long times, the windows' kinetic-energy
drifts z = slope/err scatter about zero and change sign; a trend keeps one sign. The chain cut
into chunks of `chunk` sqrt(d/g) gives the slow fluctuation (the chunk means' relative scatter
and lag-1 autocorrelation rho) and the chain's drift per 100 sqrt(d/g): least squares through the
chunk means, its error inflated by sqrt((1 + rho)/(1 - rho)) for AR(1) chunks (rho >= 0, its
small-sample bias corrected); measured coverage on synthetic chains in tests/cluster/test_chain_drift.py.
Used by campaign.py (results) and tests/regression/table2/verdict_noise.py."""
import json
import math
import os

import numpy as np


def summary_of(run_dir):
    """The run's summary.json, or None where there is none (or it does not parse)."""
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def finished(run_dir, summary=None):
    """Whether the chute run in run_dir reached its own run.equilibrate_steps + run.steps without
    a failure (a run stopped before, resumable, holds part of a window). The one rule for the
    campaign (campaign.py) and the tables made from its root."""
    summary = summary or summary_of(run_dir)
    if not summary or "failure" in summary:
        return False
    run = summary.get("scene", {}).get("run", {})
    return summary.get("steps", 0) >= run.get("steps", 0) + run.get("equilibrate_steps", 0)


def window(run_dir):
    """(drift of the kinetic energy from summary.json, times, kinetic energies) of a finished
    window; None without h5py, profiles.h5 or a drift, or for a run not finished."""
    try:
        import h5py
    except ImportError:
        return None
    try:
        summary = summary_of(run_dir)
        if not finished(run_dir, summary):
            return None
        drift = summary["drifts"]["kinetic_energy"]
        with h5py.File(os.path.join(run_dir, "profiles.h5"), "r") as f:
            return drift, f["series/time"][()], f["series/kinetic_energy"][()]
    except (OSError, KeyError, ValueError):
        return None


def chain_stats(windows, chunk=12.5):
    """windows: [(drift, t, e), ...] in time order (one window is a chain too). None if a window
    is missing or the chain holds fewer than 8 chunks. A window too short for its own drift error
    has z = None; rms_z and sign_changes count the rest. Blocking: the drift and its error at
    chunks of chunk, 2 chunk, 4 chunk, ... while 8 or more fill the chain; the largest error is
    reported, with its chunk (a correlation time near the chunk makes the AR(1) correction
    unreliable, and a longer chunk then shows the larger error)."""
    if not windows or any(w is None for w in windows):
        return None
    z = [w[0]["slope"] / w[0]["err"] if w[0].get("slope") is not None and w[0].get("err") else None for w in windows]
    known = np.array([v for v in z if v is not None])
    t0, ts, es = 0.0, [], []
    for _, t, e in windows:  # each window's length: its samples' span and one sampling interval
        ts.append(t - t[0] + t0)
        es.append(e)
        t0 += t[-1] - t[0] + (t[1] - t[0] if len(t) > 1 else 0.0)
    t, e = np.concatenate(ts), np.concatenate(es)
    fits = []
    while True:
        fit = chunk_drift(t, e, t0, chunk)
        if fit is None:
            break
        fits.append(fit)
        chunk *= 2.0
    if not fits:
        return None
    best = max(fits, key=lambda f: f["drift_per_100_err"])
    return {"windows": len(windows), "z": z, "rms_z": float(np.sqrt(np.mean(known ** 2))) if len(known) else None,
            "sign_changes": int(np.sum(np.sign(known[1:]) != np.sign(known[:-1]))), "time": float(t0), **best}


def chunk_drift(t, e, length, chunk):
    """The drift per 100 sqrt(d/g) through the means of chunks of `chunk` over a chain of `length`
    (a last chunk under 90 % full left out), its error inflated for AR(1) chunks; None under 8 chunks."""
    index = (t // chunk).astype(int)
    full = [i for i in range(int(length / chunk + 0.1)) if np.any(index == i)]
    if len(full) < 8:
        return None
    m = np.array([e[index == i].mean() for i in full])
    tc = (np.array(full) + 0.5) * chunk
    a = np.vstack([np.ones_like(tc), tc - tc.mean()]).T
    coef, *_ = np.linalg.lstsq(a, m, rcond=None)
    r = m - a @ coef
    # Lag-1 autocorrelation of the residuals, with the first-order small-sample bias of an AR(1)
    # estimate put back (Kendall: E[rho_hat] = rho - (1 + 3 rho)/n), clipped to [0, 0.9].
    raw = float(np.corrcoef(r[:-1], r[1:])[0, 1])
    rho = min(0.9, max(0.0, (raw * len(r) + 1.0) / (len(r) - 3.0)))
    err = math.sqrt(r @ r / (len(m) - 2) / ((tc - tc.mean()) @ (tc - tc.mean()))) * math.sqrt((1 + rho) / (1 - rho))
    return {"chunk": chunk, "chunks": len(m), "chunk_scatter": float(r.std() / coef[0]), "chunk_rho": rho,
            "drift_per_100": float(coef[1] * 100 / coef[0]), "drift_per_100_err": float(err * 100 / coef[0])}


def verdict(stats, tolerance_per_100):
    """The chain's verdict, from its drift d and error s per 100 sqrt(d/g) against a relative
    tolerance per 100: "steady" (|d| <= 2 s and |d| + 2 s <= tolerance), "slow drift" (|d| > 2 s,
    |d| + 2 s <= tolerance: a significant drift that changes the flow by less than the tolerance
    over 100 sqrt(d/g), so its means stand for the flow), "accelerating" or "decelerating"
    (|d| > 2 s, not bounded by the tolerance), "unknown" (neither significant nor bounded, or no
    stats)."""
    if not stats:
        return "unknown"
    d, err = stats["drift_per_100"], stats["drift_per_100_err"]
    bounded = abs(d) + 2.0 * err <= tolerance_per_100
    if abs(d) > 2.0 * err:
        return "slow drift" if bounded else ("accelerating" if d > 0 else "decelerating")
    return "steady" if bounded else "unknown"

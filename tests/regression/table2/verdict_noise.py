#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Are the flow-state verdicts' drift errors honest over a chain of consecutive windows?
A stiffness's relax segments and its produce follow one another from one state: for a flow that
is steady on long times, their within-window kinetic-energy slopes z = slope/err should scatter
as unit normals (rms z about 1, signs changing at random). The chain itself (all windows but the
first after the switch of stiffness, which holds the relaxation) is cut into chunks of CHUNK
sqrt(d/g); the chunks' mean kinetic energies give the slow fluctuation (relative scatter, lag-1
autocorrelation rho) and the chain's drift per 100 sqrt(d/g), least squares through the chunk
means with its error inflated by sqrt((1 + rho)/(1 - rho)) (AR(1) chunks, rho >= 0).
One CSV row per (series, k_n) with at least two windows after the first, on stdout.
  verdict_noise.py [ROOT] [--chunk 25] [--aside SUFFIX ...] > verdict_noise.csv   (ROOT: /work/campaign)
--aside: also the chains moved aside as <stage>SUFFIX (e.g. .cap200: made under an older list),
reported with k_n = <K>SUFFIX."""
import argparse
import csv
import glob
import json
import os
import re
import sys

import h5py
import numpy as np


def windows(series_dir, k, suffix=""):
    """The chain at stiffness k in order: relax01, 02, ..., produce (those with profiles.h5)."""
    names = sorted(glob.glob(os.path.join(series_dir, f"k{k}_relax[0-9][0-9]{suffix}"))) + \
        [os.path.join(series_dir, f"k{k}_produce{suffix}")]
    out = []
    for d in names:
        summary, h5 = os.path.join(d, "summary.json"), os.path.join(d, "profiles.h5")
        if not (os.path.isfile(summary) and os.path.isfile(h5)):
            break  # the chain stops at the first window not finished
        with open(summary) as f:
            s = json.load(f)
        with h5py.File(h5, "r") as f:
            t, e = f["series/time"][()], f["series/kinetic_energy"][()]
        out.append((os.path.basename(d), s.get("flow_state", ""), s["drifts"]["kinetic_energy"], t, e))
    return out


def chain_drift(chain, chunk):
    t0, ts, es = 0.0, [], []
    for *_, t, e in chain:
        ts.append(t - t[0] + t0)
        es.append(e)
        t0 += t[-1] - t[0]
    t, e = np.concatenate(ts), np.concatenate(es)
    index = (t // chunk).astype(int)
    full = [i for i in range(index.max() + 1) if (t[index == i].max() - t[index == i].min()) > 0.9 * chunk]
    m = np.array([e[index == i].mean() for i in full])
    tc = (np.array(full) + 0.5) * chunk
    a = np.vstack([np.ones_like(tc), tc - tc.mean()]).T
    coef, *_ = np.linalg.lstsq(a, m, rcond=None)
    r = m - a @ coef
    rho = max(0.0, float(np.corrcoef(r[:-1], r[1:])[0, 1])) if len(r) > 2 else float("nan")
    err = np.sqrt(r @ r / (len(m) - 2) / ((tc - tc.mean()) @ (tc - tc.mean()))) * np.sqrt((1 + rho) / (1 - rho))
    return {"chunks": len(m), "chunk_scatter": float(r.std() / coef[0]), "chunk_rho": rho,
            "drift_per_100": float(coef[1] * 100 / coef[0]), "drift_per_100.err": float(err * 100 / coef[0]),
            "chain_time": float(t0)}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("root", nargs="?", default="/work/campaign")
    p.add_argument("--chunk", type=float, default=25.0)
    p.add_argument("--aside", nargs="*", default=[])
    a = p.parse_args()
    w = csv.writer(sys.stdout)
    w.writerow(["series", "k_n", "windows", "verdicts", "z", "rms_z", "sign_changes", "chain_time", "chunks",
                "chunk_scatter", "chunk_rho", "drift_per_100", "drift_per_100.err"])
    for series_dir in sorted(glob.glob(os.path.join(a.root, "table2", "*"))):
        for suffix in [""] + a.aside:
            ks = {re.match(r"k(.+?)_", os.path.basename(d))[1]
                  for d in glob.glob(os.path.join(series_dir, f"k*_relax01{suffix}"))}
            for k in sorted(ks, key=float):
                chain = windows(series_dir, k, suffix)[1:]  # the first window after the switch holds the relaxation
                if len(chain) < 2:
                    continue
                z = np.array([d["slope"] / d["err"] for _, _, d, *_ in chain])
                c = chain_drift(chain, a.chunk)
                w.writerow([os.path.basename(series_dir), k + suffix, len(chain), " ".join(v for _, v, *_ in chain),
                            " ".join(f"{v:+.1f}" for v in z), f"{np.sqrt(np.mean(z**2)):.2f}",
                            int(np.sum(np.sign(z[1:]) != np.sign(z[:-1]))), f"{c['chain_time']:.0f}", c["chunks"],
                            f"{c['chunk_scatter']:.4f}", f"{c['chunk_rho']:.2f}", f"{c['drift_per_100']:+.4f}",
                            f"{c['drift_per_100.err']:.4f}"])

if __name__ == "__main__":
    main()

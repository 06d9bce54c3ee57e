#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Where is a relaxing chute going? Fits x(t) = x_inf + (x_0 - x_inf) exp(-t/tau) to phi and B_yy
of long_relax.csv (postproc/relaxation.py), over the segments from --from on (the first segments
after a jump of stiffness need not be exponential).
  fit.py long_relax.csv [--from T]"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "..", "postproc"))
import relaxation  # noqa: E402


def main():
    p = argparse.ArgumentParser()
    p.add_argument("table")
    p.add_argument("--from", dest="start", type=float, default=0.0)
    a = p.parse_args()
    rows = relaxation.read_segments(a.table, a.start)
    t = relaxation.mid_times(rows)
    print(f"{len(rows)} segments, t = {t[0]:.0f} ... {t[-1]:.0f} sqrt(d/g) after the stiffness was switched on")
    for name in ("phi", "B_yy"):
        f = relaxation.fit(rows, name)
        print(f"{name}: x_inf = {f['x_inf']:.5g} +- {f['x_inf_err']:.2g}, tau = {f['tau']:.3g} +- {f['tau_err']:.2g} "
              f"sqrt(d/g), chi2/dof = {f['chi2_dof']:.2f}; last segment {f['last']:.5g} +- {f['last_err']:.2g}")


if __name__ == "__main__":
    main()

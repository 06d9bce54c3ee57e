# SPDX-License-Identifier: MIT
"""The campaign's result rows as the claims, the limits and the figures read them
(tests/regression/table2/*.csv, written by cluster/campaign.py): a value, whether a row's chain
stands for its stiffness, its chain's verdict, and its label."""
import csv
import math
import os


def read_rows(path):
    if not os.path.isfile(path):
        return []
    with open(path, newline="") as f:  # a hand-made table's provenance is in its leading '#' lines
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def number(row, key):
    try:
        return float(row.get(key, ""))
    except ValueError:
        return math.nan


# A produce stands for its stiffness when its chain (campaign.py, cluster/chain_drift.py) drifts
# by less than the campaign's tolerance, significantly or not; one window's flow_state overstates
# its significance (tests/regression/table2/verdict_noise.csv).
STANDS = ("steady", "slow drift")


def state(row):
    """The chain's verdict and drift, e.g. "slow drift +6.9 ± 0.7 %/100"; the window's flow_state
    for a row without one."""
    verdict = row.get("chain.verdict")
    if not verdict:
        return f"window {row['flow_state']}"
    d, err = number(row, "chain.drift_per_100"), number(row, "chain.drift_per_100_err")
    return verdict + (f" {100 * d:+.1f} ± {100 * err:.1f} %/100" if math.isfinite(d) else "")


def stands(row):
    return row.get("chain.verdict") in STANDS


def flows_and_arrested(rows):
    """The campaign's rows of flows, and of beds that stopped (a result, but no flow: no flow's
    claim, limit or figure takes them)."""
    arrested = [r for r in rows if r.get("flow_state") == "arrested"]
    return [r for r in rows if r not in arrested], arrested


def same_row(a, b):
    """The same series and stiffness: the campaign keeps one produce row per stiffness (the last
    try's) and runs at most one shear box there."""
    return a["series"] == b["series"] and math.isclose(float(a["k_n"]), float(b["k_n"]))


def fmt(x, err=None, digits=4):
    if not math.isfinite(x):
        return "–"
    text = f"{x:.{digits}g}"
    return text if err is None or not math.isfinite(err) else f"{text} ± {err:.2g}"


CAMPAIGN_PARTICLES = 2000  # the Table II lists' size; a row of another size (the paper's 8000) says its own


def size_label(r):
    """'8000 spheres, ' for a row of another size than the campaign's, else ''."""
    size = number(r, "particles")
    return f"{size:.0f} spheres, " if math.isfinite(size) and size != CAMPAIGN_PARTICLES else ""


def series_label(r):
    friction = f"μ {float(r['mu']):g}, " if number(r, "mu") > 0 else ""
    return f"{size_label(r)}{friction}e_n {float(r['e_n']):g}, {float(r['theta_deg']):g}°"

# SPDX-License-Identifier: MIT
"""Rows of the collector's table (or of one flattened summary.json): what model, e_n, state a run has."""
import csv
import math

ANGLE_MARKERS = {21: "o", 22: "^", 23: "v", 24: "<", 25: ">"}
EN_MARKERS = {0.5: "s", 0.6: "v", 0.7: "^", 0.8: "o", 0.9: "<", 1.0: "+"}
EN_COLOURS = {0.5: "C4", 0.6: "C2", 0.7: "C1", 0.8: "C0", 0.9: "C3", 1.0: "k"}
MODEL_TITLES = {"linear_frictionless": "linear, no friction", "linear_mu": "linear, μ = 0.5",
                "hertz_mu": "Hertz, μ = 0.5"}


class Skip(Exception):
    """No data for a figure: the message says what was missing."""


# ---------------------------------------------------------------- rows of the table (or summaries)
def num(row, key):
    try:
        v = float(row.get(key))
    except (TypeError, ValueError):
        return math.nan
    return v


def flatten(tree, prefix=""):
    """summary.json -> the table's column names: nested keys joined with '.', lists by index."""
    items = tree.items() if isinstance(tree, dict) else enumerate(tree) if isinstance(tree, list) else None
    if items is None:
        return {prefix: tree}
    out = {}
    for key, value in items:
        out.update(flatten(value, f"{prefix}.{key}" if prefix else str(key)))
    return out


def is_ed(row):
    return row.get("engine") == "event_driven" or row.get("scene.scene.kind") == "shear_box"


def model(row):
    if is_ed(row):
        return "event_driven"
    friction = "mu" if math.isfinite(num(row, "scene.contact.mu")) else "frictionless"
    return f"{row.get('scene.contact.law', '')}_{friction}"


def restitution(row):
    keys = ["scene.shear_box.e_n"] if is_ed(row) else ["scene.contact.e_n", "scene.resolved.e_n"]
    for key in keys:
        if math.isfinite(num(row, key)):
            return round(num(row, key), 2)
    return math.nan


def hertz_dissipation(row):
    """Fig. 4's two Hertz families: gamma'_n / sqrt(k'_n) is 0.62 ('higher') or 0.13 ('lower')."""
    gamma = num(row, "scene.contact.gamma_n")
    if not math.isfinite(gamma):
        gamma = num(row, "scene.resolved.gamma_n")
    return "higher dissipation" if gamma / math.sqrt(num(row, "scene.contact.k_n")) > 0.3 else "lower dissipation"


def usable(row):
    """Steady DE flows and ED runs without overlap or collapse (Sec. II: those are discarded)."""
    return row.get("flow_state", "") in ("steady", "unknown", "")


def sheared(row):
    """False for the shear box at equilibrium (shear_rate = 0): it has no gamma_dot to scale by."""
    return not (is_ed(row) and num(row, "scene.shear_box.shear_rate") == 0.0)


def select(rows, mdl, k_n=None, e_n=None, equilibrium=False):
    out = [r for r in rows if model(r) == mdl and usable(r) and sheared(r) != equilibrium]
    if k_n is not None:
        out = [r for r in out if math.isclose(num(r, "scene.contact.k_n"), k_n, rel_tol=1e-6)]
    if e_n is not None:
        out = [r for r in out if math.isclose(restitution(r), e_n)]
    return out


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    bad = [r.get("run", "?") for r in rows if not usable(r)]
    if bad:
        more = " ..." if len(bad) > 5 else ""
        print(f"figures: leaving out {len(bad)} run(s) not steady: {', '.join(bad[:5])}{more}")
    return rows

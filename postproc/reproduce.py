#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The reproduction of Reddy & Kumaran (2010) from committed data, in one command:

  /usr/bin/python3 postproc/reproduce.py [--results tests/regression/table2] [--figures docs/figures/table2]

1. The Table II campaign's rows (RESULTS/linear_frictionless.csv, RESULTS/ed_matched.csv, written
   by cluster/campaign.py) become one table in the collector's format, RESULTS/table.csv: the
   scene columns that postproc/figures.py selects on are filled in from each row's identity
   (k_n, e_n, angle; the shear box's e_n and phi).
2. The paper's figures from that table (postproc/figures.py): DE filled, ED open, into FIGURES.
3. The hard-particle limit of each observable, per series (e_n, theta): the fit
   x(k) = x_inf + a k^-1/2 over the steady stiffnesses (at least 3), weighted by 1/err^2, with
   x_inf's standard error (scaled up by sqrt(chi^2/dof) when the points scatter more than their
   errors); beside it the stiffest run's value and, where the event-driven engine defines the
   observable, the shear box's value at the stiffest run's phi. RESULTS/limit.csv.
"""
import argparse
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import figures  # noqa: E402

# Observables of the limit table: bulk key; the ED summary's key where it has the same one.
LIMIT_OBSERVABLES = ["phi", "coordination", "Z.0", "Z.1", "Z.2", "Z.3", "force_ratio", "force_cosine", "q6",
                     "T_star", "D_star", "B_xx", "B_yy", "B_zz", "B_xy", "tan_theta_measured", "omega_ratio",
                     "nu_star"]
ED_DEFINED = {"q6", "T_star", "B_xx", "B_yy", "B_zz", "B_xy", "nu_star", "omega_ratio"}


def read_rows(path):
    if not os.path.isfile(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(row, key):
    try:
        return float(row.get(key, ""))
    except ValueError:
        return math.nan


def as_collected(row, engine):
    """A campaign row with the scene columns figures.py reads."""
    out = dict(row)
    out["run"] = f"{row['series']}/{row['stage']}"
    out["engine"] = engine
    if engine == "dem":
        out.update({"scene.scene.kind": "chute", "scene.contact.law": "linear", "scene.contact.k_n": row["k_n"],
                    "scene.contact.e_n": row["e_n"], "scene.chute.angle_deg": row["theta_deg"]})
    else:
        out.update({"scene.scene.kind": "shear_box", "scene.shear_box.e_n": row["e_n"],
                    "scene.shear_box.phi": row["phi"], "scene.shear_box.shear_rate": "1.0"})
    return out


def limit_fit(ks, values, errors):
    """x_inf, its error, chi^2/dof of x = x_inf + a k^-1/2 (weighted least squares)."""
    xs = [k ** -0.5 for k in ks]
    ws = [1.0 / e ** 2 if e > 0 else 1.0 for e in errors]
    sw = sum(ws)
    sx = sum(w * x for w, x in zip(ws, xs))
    sy = sum(w * y for w, y in zip(ws, values))
    sxx = sum(w * x * x for w, x in zip(ws, xs))
    sxy = sum(w * x * y for w, x, y in zip(ws, xs, values))
    det = sw * sxx - sx * sx
    if det <= 0:
        return math.nan, math.nan, math.nan
    intercept = (sxx * sy - sx * sxy) / det
    slope = (sw * sxy - sx * sy) / det
    dof = len(ks) - 2
    chi2 = sum(w * (y - intercept - slope * x) ** 2 for w, x, y in zip(ws, xs, values))
    scale = max(1.0, chi2 / dof) if dof > 0 else 1.0
    return intercept, math.sqrt(sxx / det * scale), chi2 / dof if dof > 0 else math.nan


def limit_table(de, ed):
    out = []
    for series in sorted({r["series"] for r in de}):
        rows = sorted((r for r in de if r["series"] == series and r["flow_state"] == "steady"),
                      key=lambda r: float(r["k_n"]))
        if not rows:
            continue
        stiffest = rows[-1]
        ed_row = next((r for r in ed if r["series"] == series and r["stage"] == stiffest["stage"].replace(
            "_produce", "_ed")), None)
        for name in LIMIT_OBSERVABLES:
            points = [(float(r["k_n"]), number(r, f"bulk.{name}.mean"), number(r, f"bulk.{name}.err")) for r in rows]
            points = [p for p in points if math.isfinite(p[1])]
            fit = limit_fit(*zip(*points)) if len(points) >= 3 else (math.nan, math.nan, math.nan)
            entry = {"series": series, "e_n": stiffest["e_n"], "theta_deg": stiffest["theta_deg"], "observable": name,
                     "stiffnesses": " ".join(f"{p[0]:g}" for p in points),
                     "limit": fit[0], "limit_err": fit[1], "chi2_per_dof": fit[2],
                     "stiffest_k_n": stiffest["k_n"], "stiffest": number(stiffest, f"bulk.{name}.mean"),
                     "stiffest_err": number(stiffest, f"bulk.{name}.err"),
                     "ed": number(ed_row, f"bulk.{name}.mean") if ed_row and name in ED_DEFINED else math.nan,
                     "ed_err": number(ed_row, f"bulk.{name}.err") if ed_row and name in ED_DEFINED else math.nan}
            out.append(entry)
    return out


def write_csv(path, rows):
    columns = []
    for r in rows:
        columns += [c for c in r if c not in columns]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, restval="")
        w.writeheader()
        for r in rows:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--results", default=os.path.join(REPO, "tests", "regression", "table2"))
    p.add_argument("--figures", default=os.path.join(REPO, "docs", "figures", "table2"))
    a = p.parse_args(argv)
    de = read_rows(os.path.join(a.results, "linear_frictionless.csv"))
    ed = read_rows(os.path.join(a.results, "ed_matched.csv"))
    if not de:
        print(f"reproduce: no campaign rows in {a.results}", file=sys.stderr)
        return 1
    table = os.path.join(a.results, "table.csv")
    write_csv(table, [as_collected(r, "dem") for r in de] + [as_collected(r, "event_driven") for r in ed])
    limits = limit_table(de, ed)
    write_csv(os.path.join(a.results, "limit.csv"), limits)
    print(f"reproduce: {len(de)} DE and {len(ed)} ED rows -> {table}; {len(limits)} limits -> limit.csv")
    return figures.main([table, "--out", a.figures])


if __name__ == "__main__":
    sys.exit(main())

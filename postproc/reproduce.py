#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The reproduction of Reddy & Kumaran (2010) from committed data, in one command:

  /usr/bin/python3 postproc/reproduce.py [--results tests/regression/table2] [--figures docs/figures/table2]

1. The Table II campaign's rows (RESULTS/linear_frictionless.csv, RESULTS/ed_matched.csv, written
   by cluster/campaign.py; RESULTS/linear_friction.csv, the frictional rows, for Figs. 3, 6, 9
   and the contact claims; RESULTS/linear_frictionless_8000.csv, 22 and 21 deg at the paper's
   8000 spheres, for the claims and limits) and the shear boxes of the phi scans
   (RESULTS/ed_mu_scan*.csv, written by RESULTS/ed_table.py) become one table in the collector's format, RESULTS/table.csv: the
   scene columns that postproc/figures.py selects on are filled in from each row's identity
   (k_n, e_n, angle, mu; the shear box's e_n and phi).
2. The paper's figures from that table (postproc/figures.py): DE filled, ED open, into FIGURES.
3. The paper's quantitative claims against the campaign (postproc/claims.py), as a table written
   into docs/reproduction.md between its <!-- claims:begin --> and <!-- claims:end --> markers.
4. The hard-particle limit of each observable, per series (e_n, theta; postproc/limit.py): the fit
   x(k) = x_inf + a k^-1/2 over the stiffnesses whose chain stands for the flow (STANDS; at least 3), weighted by 1/err^2, with
   x_inf's standard error (scaled up by sqrt(chi^2/dof) when the points scatter more than their
   errors); beside it the stiffest run's value and, where the event-driven engine defines the
   observable, the shear box's value at the stiffest run's phi, and the hard-particle chute: the
   shear box of the phi scan at the phi where its mu is tan(theta). RESULTS/limit.csv.
"""
import argparse
import csv
import glob
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import claims  # noqa: E402
import figures  # noqa: E402
from limit import limit_table  # noqa: E402
from rows import flows_and_arrested, fmt, number, read_rows, series_label, stands  # noqa: E402


def as_collected(row, engine):
    """A campaign row with the scene columns figures.py reads."""
    out = dict(row)
    out["run"] = f"{row['series']}/{row['stage']}"
    out["engine"] = engine
    if row.get("chain.verdict"):
        # A campaign row is judged over its chain of windows, not by its own window's flow_state
        # (verdict_noise.csv); the figures take the rows whose chain stands, or cannot say.
        out["window_flow_state"] = row["flow_state"]
        out["flow_state"] = "steady" if stands(row) else row["chain.verdict"]
    if engine == "dem":
        out.update({"scene.scene.kind": "chute", "scene.contact.law": "linear", "scene.contact.k_n": row["k_n"],
                    "scene.contact.e_n": row["e_n"], "scene.chute.angle_deg": row["theta_deg"],
                    "scene.contact.mu": row.get("mu", "")})
    else:
        out.update({"scene.scene.kind": "shear_box", "scene.shear_box.e_n": row["e_n"],
                    "scene.shear_box.phi": row["phi"], "scene.shear_box.shear_rate": "1.0"})
    return out



def matched_markdown(rows):
    """RESULTS/matched.csv (tests/regression/table2/matched.py) as a table: each observable as
    "DE / ED" at the chute's phi, T*_own (about each sample's own bin or layer mean) beside T*."""
    names = [("B_xx", "B_xx"), ("B_yy", "B_yy"), ("B_zz", "B_zz"), ("B_xy", "B_xy"), ("T_star", "T*"),
             ("nu_star", "ν/γ̇"), ("alpha", "α"), ("T_wn", "T_wn"), ("C", "C")]
    lines = ["| series | k_n | φ | verdict: chute chain / box | " + " | ".join(label for _, label in names) +
             " | T*_own |", "|" + "---|" * (5 + len(names))]
    for r in rows:
        cells = []
        for key, _ in names:
            de, ed = number(r, f"de.{key}"), number(r, f"ed.{key}")
            de_err, ed_err = number(r, f"de.{key}.err"), number(r, f"ed.{key}.err")
            cells.append(f"{fmt(de, de_err, 3)} / {fmt(ed, ed_err, 3)}")
        cells.append(f"{fmt(number(r, 'de.T_star_own'), number(r, 'de.T_star_own.err'), 3)} / "
                     f"{fmt(number(r, 'ed.T_star_own'), number(r, 'ed.T_star_own.err'), 3)}")
        lines.append(f"| {series_label(r)} | {float(r['k_n']):g} | {r['phi']} | {r['chain_verdict']} / {r['ed_flow_state']} | " +
                     " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def splice(path, begin, end, text):
    """Replaces what lies between the markers in path (the rest is prose written by hand)."""
    with open(path) as f:
        doc = f.read()
    a, b = doc.index(begin) + len(begin), doc.index(end)
    with open(path, "w") as f:
        f.write(doc[:a] + "\n" + text + doc[b:])


def write_csv(path, rows):
    columns = []
    for r in rows:
        columns += [c for c in r if c not in columns]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, restval="")
        w.writeheader()
        for r in rows:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})


def figure_rows(chutes, boxes, other_size):
    """The figures' rows: the chutes and the shear boxes, less the boxes matched to a chute of
    another size (other_size), so that a figure's DE and ED points are of one chute size."""
    apart = {r["series"] for r in other_size}
    return ([as_collected(r, "dem") for r in chutes] +
            [as_collected(r, "event_driven") for r in boxes if r.get("series") not in apart])


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--results", default=os.path.join(REPO, "tests", "regression", "table2"))
    p.add_argument("--figures", default=os.path.join(REPO, "docs", "figures", "table2"))
    p.add_argument("--doc", default=os.path.join(REPO, "docs", "reproduction.md"),
                   help="the document whose claims table (between its markers) is rewritten")
    a = p.parse_args(argv)
    de, arrested = flows_and_arrested(read_rows(os.path.join(a.results, "linear_frictionless.csv")))
    ed = read_rows(os.path.join(a.results, "ed_matched.csv"))
    scan = [r for path in sorted(glob.glob(os.path.join(a.results, "ed_mu_scan*.csv"))) for r in read_rows(path)]
    flatness = read_rows(os.path.join(a.results, "profile_flatness.csv"))
    accelerating = read_rows(os.path.join(a.results, "en09.csv"))
    if not de:
        print(f"reproduce: no campaign rows in {a.results}", file=sys.stderr)
        return 1
    # The frictional rows enter the figures (Figs. 3, 6, 9) and the contact-statistics claims; the
    # limits and DE = ED stay the frictionless model's (the shear box is frictionless-rough).
    frictional, _ = flows_and_arrested(read_rows(os.path.join(a.results, "linear_friction.csv")))
    # The 8000-sphere series (22 and 21 deg at the paper's size) are series of their own in the
    # claims and limits; the figures keep to one size, the 2000-sphere list's.
    paper_size, paper_arrested = flows_and_arrested(read_rows(os.path.join(a.results, "linear_frictionless_8000.csv")))
    table = os.path.join(a.results, "table.csv")
    write_csv(table, figure_rows(de + frictional, ed + scan, paper_size))
    limits = limit_table(de + paper_size, ed, scan)
    write_csv(os.path.join(a.results, "limit.csv"), limits)
    print(f"reproduce: {len(de)} frictionless (and {len(paper_size)} at 8000 spheres) and {len(frictional)} frictional "
          f"DE rows, {len(ed)} ED rows -> {table}; "
          f"{len(limits)} limits -> limit.csv")
    matched = read_rows(os.path.join(a.results, "matched.csv"))
    long_boxes = read_rows(os.path.join(a.results, "ed_long.csv"))
    if os.path.isfile(a.doc):
        splice(a.doc, "<!-- claims:begin -->", "<!-- claims:end -->",
               claims.markdown(claims.table(de + paper_size, ed, scan, flatness, accelerating,
                                            arrested + paper_arrested, matched, frictional, long_boxes)))
        if matched:
            splice(a.doc, "<!-- matched:begin -->", "<!-- matched:end -->", matched_markdown(matched))
        print(f"reproduce: claims table -> {a.doc}")
    relaxing = os.path.join(a.results, "long_relax", "long_relax.csv")
    return figures.main([table, "--out", a.figures] + (["--relaxation", relaxing] if os.path.isfile(relaxing) else []))


if __name__ == "__main__":
    sys.exit(main())

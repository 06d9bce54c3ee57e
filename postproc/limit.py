# SPDX-License-Identifier: MIT
"""The hard-particle limit k_n -> infinity of an observable measured at several stiffnesses.

The soft-sphere corrections come with the contact time, t_c ~ k_n^-1/2 for the linear law (Eq. A6):
the fraction of time a particle spends in contact, and so the coordination number, goes as t_c
times the collision rate. The limit is the intercept of the weighted least-squares line
x(k) = x_inf + a k^-1/2, each point weighted by 1/err^2; x_inf's standard error is scaled up by
sqrt(chi^2/dof) when the points scatter more than their errors (never down). At least
MIN_STIFFNESSES points: with two, the line passes through both and nothing checks its form.
limit_table: that fit per series and observable of the campaign's rows, beside the stiffest run,
the shear box at its phi and the hard-particle chute (the phi scan's box where mu = tan(theta);
scan_curves, crossing, interpolate)."""
import math

from rows import number, same_row, stands

MIN_STIFFNESSES = 3


def limit_fit(ks, values, errors):
    """(x_inf, its error, chi^2/dof) of x = x_inf + a k^-1/2; nan where it cannot be fitted."""
    if len(ks) < MIN_STIFFNESSES:
        return math.nan, math.nan, math.nan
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
    return intercept, math.sqrt(sxx / det * max(1.0, chi2 / dof)), chi2 / dof


# Observables of the limit table: bulk key; the ED summary's key where it has the same one.
LIMIT_OBSERVABLES = ["phi", "coordination", "Z.0", "Z.1", "Z.2", "Z.3", "force_ratio", "force_cosine", "q6",
                     "T_star", "D_star", "B_xx", "B_yy", "B_zz", "B_xy", "tan_theta_measured", "omega_ratio",
                     "nu_star"]
ED_DEFINED = {"q6", "T_star", "B_xx", "B_yy", "B_zz", "B_xy", "nu_star", "omega_ratio"}


def limit_table(de, ed, scan=()):
    """Per series and observable: the fit's x_inf, the stiffest standing run, the shear box at its
    phi (with its flow_state), and the hard-particle chute: the shear box of the phi scan where its mu = -B_xy/B_yy is
    tan(theta) (a steady chute's bulk has -sigma_xy/sigma_yy = tan(theta), Eq. 1-2), hard_phi,
    with the scan's values interpolated there (phi itself: hard_phi)."""
    mu = scan_curves(scan)
    out = []
    for series in sorted({r["series"] for r in de}):
        rows = sorted((r for r in de if r["series"] == series and stands(r)),
                      key=lambda r: float(r["k_n"]))
        if not rows:
            continue
        stiffest = rows[-1]
        e_n = round(float(stiffest["e_n"]), 6)
        hard_phi = crossing(mu.get(e_n, []), math.tan(math.radians(float(stiffest["theta_deg"]))))
        ed_row = next((r for r in ed if same_row(r, stiffest)), None)
        for name in LIMIT_OBSERVABLES:
            points = [(float(r["k_n"]), number(r, f"bulk.{name}.mean"), number(r, f"bulk.{name}.err")) for r in rows]
            points = [p for p in points if math.isfinite(p[1])]
            fit = limit_fit(*zip(*points)) if points else (math.nan, math.nan, math.nan)
            entry = {"series": series, "e_n": stiffest["e_n"], "theta_deg": stiffest["theta_deg"], "observable": name,
                     "stiffnesses": " ".join(f"{p[0]:g}" for p in points),
                     "limit": fit[0], "limit_err": fit[1], "chi2_per_dof": fit[2],
                     "stiffest_k_n": stiffest["k_n"], "stiffest": number(stiffest, f"bulk.{name}.mean"),
                     "stiffest_err": number(stiffest, f"bulk.{name}.err"),
                     "ed": number(ed_row, f"bulk.{name}.mean") if ed_row and name in ED_DEFINED else math.nan,
                     "ed_err": number(ed_row, f"bulk.{name}.err") if ed_row and name in ED_DEFINED else math.nan,
                     # a drifting box's mean is no steady reference; a failed one has no values
                     "ed_flow_state": ed_row.get("flow_state", "") if ed_row and name in ED_DEFINED else "",
                     "hard_phi": hard_phi, "ed_hard": math.nan, "ed_hard_err": math.nan}
            if name == "phi":
                entry["ed_hard"] = hard_phi
            elif name in ED_DEFINED and math.isfinite(hard_phi):
                entry["ed_hard"], entry["ed_hard_err"] = interpolate(scan_curves(scan, name).get(e_n, []), hard_phi)
            out.append(entry)
    return out


def interpolate(points, x):
    """Linear interpolation in sorted (x, y, y_err) points; (nan, nan) outside their range."""
    for (x0, y0, e0), (x1, y1, e1) in zip(points, points[1:]):
        if x0 <= x <= x1:
            w = (x - x0) / (x1 - x0)
            return y0 + w * (y1 - y0), math.hypot((1 - w) * e0, w * e1)
    return math.nan, math.nan


def crossing(points, y):
    """Where the sorted (x, y, y_err) points cross y (the first crossing), by linear interpolation."""
    for (x0, y0, _), (x1, y1, _) in zip(points, points[1:]):
        if (y0 - y) * (y1 - y) <= 0 and y0 != y1:
            return x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return math.nan


def scan_curves(scan, key="mu", log=False):
    """e_n -> sorted (phi, value, err) of the random-state shear boxes of the scan, for bulk value
    `key` ("mu": the table's own column); log: its logarithm (errors dropped)."""
    column = "mu" if key == "mu" else f"bulk.{key}"
    curves = {}
    for r in scan:
        value, err = number(r, f"{column}.mean"), number(r, f"{column}.err")
        if r.get("order") != "random" or not math.isfinite(value) or (log and value <= 0):
            continue
        point = (float(r["phi"]), math.log(value), 0.0) if log else (float(r["phi"]), value, err)
        curves.setdefault(round(float(r["e_n"]), 6), []).append(point)
    return {e: sorted(points) for e, points in curves.items()}

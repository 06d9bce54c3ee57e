# SPDX-License-Identifier: MIT
"""The paper's quantitative claims checked against the campaign's rows: (claim, the paper, bagnold,
verdict) rows, in the order docs/reproduction.md's table gives them, and that table in markdown.
A claim that bounds a value is judged with the value's error (below, within)."""
import math

import theory
from limit import crossing, interpolate, limit_table, scan_curves
from rows import fmt, number, same_row, series_label, size_label, state, stands


def below(pairs, bound):
    """The verdict on "each value is below the bound" from (value, error) pairs: "agrees" where
    every value is, "agrees within 2σ" where some exceeds it by less than twice its error (a NaN
    error counts as none), "disagrees" where one exceeds it by more."""
    err = lambda e: e if math.isfinite(e) else 0.0  # noqa: E731
    if all(v < bound for v, _ in pairs):
        return "agrees"
    return "agrees within 2σ" if all(v < bound + 2 * err(e) for v, e in pairs) else "disagrees"


def within(changes, bound):
    """below() for |change| < bound."""
    return below([(abs(c), e) for c, e in changes], bound)


def ratio(a, b):
    """a / b of two (mean, error) pairs, with the error of independent errors in quadrature (a
    NaN error counts as none)."""
    rel = lambda m, e: e / m if math.isfinite(e) else 0.0  # noqa: E731
    value = a[0] / b[0]
    return value, abs(value) * math.hypot(rel(*a), rel(*b))


def bulk(r, key):
    """(mean, err) of a row's bulk value."""
    return number(r, f"bulk.{key}.mean"), number(r, f"bulk.{key}.err")


def multibody(r):
    """(Z_2 + Z_3+, its error): the fraction of particles with two or more contacts."""
    (z2, e2), (z3, e3) = bulk(r, "Z.2"), bulk(r, "Z.3")
    return z2 + z3, math.hypot(e2, e3)


def profiled(de, f):
    """The row of de whose run a profile_flatness.csv row f was made from (None if none): the
    same series and stage, so a produce's profile is not taken for its extension's row."""
    return next((r for r in de if r["series"] == f["series"] and r["stage"] == f["stage"]), None)


def table(de, ed, scan=(), flatness=(), accelerating=(), arrested=(), matched=(), frictional=(), long_boxes=()):
    """(claim, the paper, bagnold, verdict) rows from the campaign's rows; scan: the shear boxes of
    the phi scan (mu = -B_xy/B_yy against phi); flatness: the profiles' changes across the bulk
    (RESULTS/profile_flatness.csv); accelerating: the segments of the e_n = 0.9 chute (RESULTS/en09.csv);
    arrested: the campaign's rows of beds that stopped (flow_state arrested), kept out of de;
    matched: RESULTS/matched.csv, for the chute's T*_own (a rerun's where the produce predates it);
    frictional: the rows of the linear model with friction (RESULTS/linear_friction.csv), for the
    contact statistics the paper reports for every model; long_boxes: the drifting shear boxes run
    ten times longer (RESULTS/ed_long.csv)."""
    by_series = {}
    for r in de:
        by_series.setdefault(r["series"], []).append(r)
    for rows in by_series.values():
        rows.sort(key=lambda r: float(r["k_n"]))
    return (coordination_claims(frictional, de) + arrested_beds(arrested) + softest_coordination(de, arrested, frictional)
            + contacts(by_series, de, frictional) + structure(de, ed, flatness) + stresses(by_series, de)
            + hard_particle(de, ed, scan, matched, long_boxes) + profiles(de, flatness) + balances(de, frictional, accelerating))


def markdown(rows):
    lines = ["| claim | the paper | bagnold | verdict |", "|---|---|---|---|"]
    cell = lambda text: str(text).replace("|", "\\|")  # noqa: E731
    lines += [f"| {cell(c)} | {cell(p)} | {cell(b)} | {cell(v)} |" for c, p, b, v in rows]
    return "\n".join(lines) + "\n"


def coordination_claims(frictional, de):
    """The paper's two statements on the coordination across models (Sec. III.A, Figs. 2-3): it is
    larger with friction, and it rises as e_n falls. With friction against without at the same
    angle and k, pairing e_n 0.9 with the frictionless 0.8 (the frictional side the more elastic:
    its coordination should be the lower for that alone) and 0.5 with 0.6; and each model's two
    e_n at the same chute (size, angle, k)."""
    out = []

    def coordination(r):
        return number(r, "bulk.coordination.mean"), number(r, "bulk.coordination.err")

    def larger(a, b):
        (ca, ea), (cb, eb) = coordination(a), coordination(b)
        return ca - cb > 2 * math.hypot(ea, eb)

    def key(r, e_n):  # the same chute but for e_n (and friction): size, k, angle
        return number(r, "particles"), round(float(r["k_n"])), round(float(r["theta_deg"])), e_n

    without = {key(r, float(r["e_n"])): r for r in de}
    for r in frictional:
        pair = {0.9: 0.8, 0.5: 0.6}.get(float(r["e_n"]))  # none for an e_n outside Table II's pairs
        other = without.get(key(r, pair)) if pair else None
        if other:
            out.append((f"coordination larger with friction ({series_label(r)} against e_n {float(other['e_n']):g} "
                        f"without, k = {float(r['k_n']):g})", "larger with friction",
                        f"{fmt(*coordination(r), 3)} against {fmt(*coordination(other), 3)}",
                        "agrees" if larger(r, other) else "disagrees"))
    # "The coordination number increases systematically as the coefficient of restitution is
    # decreased" (Sec. III A): each model's two e_n of Table II at the same chute.
    for rows, model, (high, low) in ((frictional, "μ 0.5", (0.9, 0.5)), (de, "frictionless", (0.8, 0.6))):
        index = {key(r, float(r["e_n"])): r for r in rows}
        for r in rows:
            lower = index.get(key(r, low)) if float(r["e_n"]) == high else None
            if lower:
                out.append((f"coordination rises as e_n falls ({size_label(r)}{model}, {float(r['theta_deg']):g}°, "
                            f"k = {float(r['k_n']):g})", f"e_n {low:g} above {high:g}",
                            f"{fmt(*coordination(lower), 3)} against {fmt(*coordination(r), 3)}",
                            "agrees" if larger(lower, r) else "disagrees"))
    return out


def softest_coordination(de, arrested, frictional):
    """Sec. III A: "the coordination number has a maximum value between 2 and 4 for the lowest
    angles of inclination and the lowest scaled spring stiffness of 2x10^5", for each linear model:
    its flowing rows at 2e5 and Table II's lowest angle, 21 deg. A bed that stopped there is no
    flow to compare (its coordination, of a packing at rest, is said beside)."""
    out = []
    for model, flows, stopped in (("frictionless", de, arrested), ("μ 0.5", frictional, ())):
        at = lambda rows: [r for r in rows if math.isclose(float(r["k_n"]), 2e5) and float(r["theta_deg"]) == 21]  # noqa: E731
        rows, still = at(flows), at(stopped)
        if not rows and not still:
            continue
        values = ", ".join(f"e_n {float(r['e_n']):g}: {number(r, 'bulk.coordination.mean'):.2f}" for r in rows)
        rest = ", ".join(f"e_n {float(r['e_n']):g} arrested, at rest {number(r, 'bulk.coordination.mean'):.2f}"
                         for r in still)
        top = max((number(r, "bulk.coordination.mean") for r in rows), default=math.nan)
        out.append((f"coordination 2–4 at 21°, k = 200000 ({model})", "maximum between 2 and 4",
                    "; ".join(t for t in (values, rest) if t),
                    ("agrees" if 2 <= top <= 4 else "disagrees") if rows else "no flow to compare"))
    return out


def arrested_beds(arrested):
    """A bed that stopped: a claim of its own, no flow."""
    out = []
    # Table II's frictionless rows flow at 21-24 deg (PARAMETERS.md); a bed that stopped is no flow.
    for r in arrested:
        out.append((f"steady flow ({series_label(r)}, k = {float(r['k_n']):g})", "flows (Table II, 21°–24°)",
                    f"arrested after {number(r, 'time_at_stiffness'):.0f} √(d/g) of relaxation at this k ({r['stage']}): φ "
                    f"{number(r, 'bulk.phi.mean'):.4f}, coordination {number(r, 'bulk.coordination.mean'):.2f}, "
                    f"Q6 {number(r, 'bulk.q6.mean'):.4f}", "disagrees"))
    return out


def contacts(by_series, de, frictional):
    """The coordination and the contact fractions against k, and the forces on particles with two
    or more contacts."""
    out = []
    # Coordination against k: the local slopes d ln c / d ln k between neighbouring stiffnesses,
    # their errors from the two rows'. The stiffest within 0.05 + 2 sigma of -1/2 agrees (the
    # paper's "proportional to k^-1/2" read to 0.05 in the exponent); else the trend towards it.
    for rows in by_series.values():
        c = [(float(r["k_n"]), *bulk(r, "coordination")) for r in rows]
        slopes = [(math.log(c2 / c1) / math.log(k2 / k1), math.hypot(e1 / c1, e2 / c2) / math.log(k2 / k1))
                  for (k1, c1, e1), (k2, c2, e2) in zip(c, c[1:]) if c1 > 0 and c2 > 0]
        if slopes:
            (stiff, err), soft = slopes[-1], slopes[0][0]
            trend = "agrees" if abs(stiff + 0.5) < 0.05 + 2 * err else "–" if len(slopes) < 2 else (
                "approaching" if abs(stiff + 0.5) < abs(soft + 0.5) else "not approaching")
            out.append((f"coordination ∝ k^−1/2 for θ ≥ 22° ({series_label(rows[0])})", "slope −1/2",
                        "local slopes " + ", ".join(f"{s:.2f} ± {e:.2f}" for s, e in slopes)
                        + f" (k = {c[0][0]:g}…{c[-1][0]:g})", trend))
        last = rows[-1]
        if float(last["k_n"]) >= 2e8:
            value, err = bulk(last, "coordination")
            # below 1 from 22 deg up; at 21 deg not: its distance from 1 then counts the other way
            verdict = below([(value, err)], 1.0) if float(last["theta_deg"]) >= 22 else below([(-value, err)], -1.0)
            out.append((f"coordination < 1 at 2e8 except 21° ({series_label(last)})", "< 1 (θ ≥ 22°)",
                        fmt(value, err), verdict))
    # Z_n against k (Figs. 25-27): Z_0 rises and every Z_n>=1 falls with k for theta >= 22.
    for rows in by_series.values():
        if len(rows) < 2:
            continue
        trends = []
        for n, rising in (("0", True), ("1", False), ("2", False), ("3", False)):
            z = [bulk(r, f"Z.{n}") for r in rows]
            if not all(math.isfinite(v) for v, _ in z):
                break
            steps = [(b[0] - a[0]) * (1 if rising else -1) for a, b in zip(z, z[1:])]
            wrong = [i for i, (st, a, b) in enumerate(zip(steps, z, z[1:])) if st < -2 * math.hypot(a[1], b[1])]
            text = f"Z_{n}{'+' if n == '3' else ''} {z[0][0]:.3f} → {z[-1][0]:.3f}"
            # Each step the wrong way, with the coordination across it: multibody contacts break up
            # through fewer ones, so Z_1 can rise while the coordination falls.
            text += "".join(f" ({'down' if rising else 'up'} {z[i][0]:.3f} → {z[i + 1][0]:.3f} from k = "
                            f"{float(rows[i]['k_n']):g} to {float(rows[i + 1]['k_n']):g}, coordination "
                            f"{bulk(rows[i], 'coordination')[0]:.2f} → {bulk(rows[i + 1], 'coordination')[0]:.2f})"
                            for i in wrong)
            trends.append((not wrong, text))
        if len(trends) < 4:
            continue
        expect = float(rows[0]["theta_deg"]) >= 22
        out.append((f"Z_0 rises, Z_n≥1 fall with k ({series_label(rows[0])}; Figs. 25–27)",
                    "monotonic for θ ≥ 22°; Z_1, Z_2 flat at 21°", "; ".join(text for _, text in trends),
                    ("agrees" if all(m for m, _ in trends) else "disagrees") if expect else "–"))
    # "The fraction of particles with two or more contacts is small, typically less than 0.15, for
    # theta > 21" (Sec. V), at the stiffnesses of real materials: the stiffest rows, 2e8.
    for r in list(de) + list(frictional):
        if float(r["k_n"]) >= 2e8 and float(r["theta_deg"]) > 21:
            out.append((f"two or more contacts < 0.15 at 2e8 ({series_label(r)})", "< 0.15 (θ > 21°)",
                        fmt(*multibody(r), 3), below([multibody(r)], 0.15)))
    # Force ratio and cosine, as defined and as the paper's magnitudes read (Figs. 5-10: every model).
    for r in list(de) + list(frictional):
        (fr, fr_err), (cos, cos_err), (multi, multi_err) = bulk(r, "force_ratio"), bulk(r, "force_cosine"), multibody(r)
        # over all particles: times the fraction with two or more contacts, errors in quadrature
        fr_all = fr * multi, math.hypot(fr_err * multi, fr * multi_err)
        cos_all = cos * multi, math.hypot(cos_err * multi, cos * multi_err)
        said = lambda verdict: verdict if verdict == "disagrees" else f"{verdict} over all particles"  # noqa: E731
        label = f"{series_label(r)}, k = {float(r['k_n']):g}"
        paper = "≤ 0.4 (softest), < 0.2 above 21°"
        bound = 0.4 if float(r["k_n"]) <= 2e5 or float(r["theta_deg"]) <= 21 else 0.2
        defined = below([(fr, fr_err)], bound)
        out.append((f"force ratio ({label})", paper,
                    f"{fmt(fr, fr_err, 3)} over particles with ≥ 2 contacts; {fmt(*fr_all, 3)} over all",
                    said(below([fr_all], bound)) + ("" if defined == "agrees" else f"; {defined} as defined")))
        # -0.25 < cos < 0: within 0.125 of -0.125
        out.append((f"force cosine ({label})", "negative, numerically small",
                    f"{fmt(cos, cos_err, 3)} over ≥ 2 contacts; {fmt(*cos_all, 3)} over all",
                    said(within([(cos_all[0] + 0.125, cos_all[1])], 0.125))))
    return out


def structure(de, ed, flatness):
    """Q6, the energy components and the spin."""
    out = []
    q6 = [bulk(r, "q6") for r in de]
    if q6:
        # Beside it, the shear boxes at the chutes' phi: random sheared hard spheres, the paper's
        # reference for a random state, read by the same Eq. 3 (over collision normals).
        boxes = [q for q in (number(r, "bulk.q6.mean") for r in ed) if math.isfinite(q)]
        beside = f"; the shear box at the chutes' φ: {min(boxes):.4f} – {max(boxes):.4f} over {len(boxes)}" if boxes else ""
        verdict = below(q6, 0.025)
        out.append(("Q6 < 0.025 (random state)", "< 0.025",
                    f"{min(q for q, _ in q6):.4f} – {max(q for q, _ in q6):.4f} over {len(q6)} runs" + beside,
                    verdict + (f" in {sum(below([x], 0.025) == 'disagrees' for x in q6)} runs"
                               if verdict == "disagrees" else "")))
    # Fig. 15: <v_i^2>/T and I<w_i^2>/T "vary in a small range of 0.9-1.1 for both the event-driven
    # and the DE simulations"; the flow direction holds the most translational energy, the vorticity
    # direction the most rotational.
    parts = ("u_x", "u_y", "u_z", "omega_x", "omega_y", "omega_z")
    for who, rows in (("DE", de), ("ED", ed)):
        a = [[number(r, f"bulk.anisotropy.{p}.mean") for p in parts] for r in rows]
        a_err = [[number(r, f"bulk.anisotropy.{p}.err") for p in parts] for r, x in zip(rows, a)
                 if all(math.isfinite(v) for v in x)]
        a = [x for x in a if all(math.isfinite(v) for v in x)]
        if not a:
            continue
        low, high = min(min(x) for x in a), max(max(x) for x in a)
        out.append((f"energy components 0.9–1.1 of T ({who}; Fig. 15)", "0.9–1.1 (DE and ED)",
                    f"{low:.2f} – {high:.2f} over {len(a)} runs",
                    within([(v - 1, e) for x, xe in zip(a, a_err) for v, e in zip(x, xe)], 0.1)))
        ordered = sum(x[0] > max(x[1:3]) and x[5] > max(x[3:5]) for x in a)
        out.append((f"most translational energy along the flow, most rotational along the vorticity ({who}; Fig. 15)",
                    "u_x and ω_z the largest", f"in {ordered} of {len(a)} runs",
                    "agrees" if ordered == len(a) else "disagrees"))
    om = [(bulk(r, "omega_ratio")) for r in de]
    if om:
        worst = max(om, key=lambda m: abs(m[0] + 0.5))
        # Beside it, from the rows' profiles (profile_flatness.py): where the spin resolves an
        # excess over the material rotation, Omega_z + gammadot/2, and the slope of Omega_z on
        # gammadot there; an excess the same at every shear rate shows most where gammadot is small.
        # And whether it grows toward a boundary: its slope in height, pooled over those rows
        # (weighted by the inverse variances; rows made before 2026-12-25 lack it).
        keys = ("slope", "slope_err", "excess", "excess_err", "excess_per_d", "excess_per_d_err")
        spins = [{k: number(f, f"spin.{k}") for k in keys} for f in flatness if profiled(de, f)]
        spins = [x for x in spins if all(math.isfinite(x[k]) for k in keys[:4])]
        resolved = [x for x in spins if abs(x["excess"]) > 3 * x["excess_err"]]
        beside = (f"; Ω_z + γ̇/2 beyond 3σ in {len(resolved)} of {len(spins)} rows' profiles, "
                  f"{min(x['excess'] for x in resolved):+.4f} to {max(x['excess'] for x in resolved):+.4f} √(g/d), "
                  f"at slopes on γ̇ within {max(abs(x['slope'] + 0.5) / x['slope_err'] for x in resolved):.1f}σ of −1/2"
                  if resolved else "")
        trend = [x for x in resolved if math.isfinite(x["excess_per_d"]) and x["excess_per_d_err"] > 0]
        if trend:
            w = [1 / x["excess_per_d_err"]**2 for x in trend]
            pooled = sum(wi * x["excess_per_d"] for wi, x in zip(w, trend)) / sum(w)
            upward = sum(x["excess_per_d"] * x["excess"] > 0 for x in trend)  # its size growing toward the free surface
            beside += (f"; the excess's slope in height {1e5 * pooled:+.1f} ± {1e5 / math.sqrt(sum(w)):.1f} × 10⁻⁵ √(g/d) "
                       f"per d, pooled over {len(trend)} of them, growing toward the free surface in {upward}")
        out.append(("Ω_z/γ̇ = −1/2", "−0.5", f"{min(m[0] for m in om):.3f} – {max(m[0] for m in om):.3f}" + beside,
                    "agrees" if abs(worst[0] + 0.5) < 3 * max(worst[1], 0.005) else "disagrees"))
    return out


def stresses(by_series, de):
    """The normal-stress differences, the Bagnold coefficients against k and the paper's headline
    phi."""
    out = []
    # B_xx/B_yy - 1 with the two errors in quadrature, as if independent: an upper estimate, the
    # two stresses share their gammadot and move together from block to block.
    for r in de:
        bxx, bxx_err = bulk(r, "B_xx")
        byy, byy_err = bulk(r, "B_yy")
        bzz = bulk(r, "B_zz")[0]
        diff = bxx / byy - 1
        out.append((f"B_xx ≈ B_yy within 1 %, B_zz < B_xx ({series_label(r)}, k = {float(r['k_n']):g})",
                    "|B_xx/B_yy − 1| < 0.01; B_zz < B_xx", f"B_xx/B_yy − 1 = {diff:+.3f} ± {math.hypot(bxx_err / bxx, byy_err / byy):.3f}; B_zz/B_xx = {bzz / bxx:.3f}",
                    within([(diff, math.hypot(bxx_err / bxx, byy_err / byy))], 0.01) if bzz < bxx else "disagrees"))
    # Bagnold coefficients per decade of k, between the stiffnesses whose chain stands for the
    # flow (a drifting production's B is the flow's at that moment only).
    for every in by_series.values():
        rows = [r for r in every if stands(r)]
        changes = []  # (change per decade, its error from the two rows' 4-block errors)
        for a, b in zip(rows, rows[1:]):
            decades = math.log10(float(b["k_n"]) / float(a["k_n"]))
            (ba, ea), (bb, eb) = bulk(a, "B_yy"), bulk(b, "B_yy")
            changes.append(((bb / ba - 1) / decades, bb / ba * math.hypot(ea / ba, eb / bb) / decades))
        if changes:
            left = [r for r in every if not stands(r)]
            out.append((f"Bagnold coefficients change < 10 % per decade of k ({series_label(rows[0])})", "< 10 %",
                        "B_yy: " + ", ".join(f"{100 * c:+.0f} ± {100 * e:.0f} %" for c, e in changes) + " between k = "
                        + ", ".join(f"{float(r['k_n']):g}" for r in rows) + " (" + "; ".join(state(r) for r in rows) + ")"
                        + ("; left out: " + "; ".join(f"{float(r['k_n']):g} ({state(r)})" for r in left) if left else ""),
                        within(changes, 0.1)))
    # phi at 23 deg, e_n = 0.8, 2e8.
    for r in de:
        if math.isclose(float(r["theta_deg"]), 23) and math.isclose(float(r["e_n"]), 0.8) and float(r["k_n"]) >= 2e8:
            phi, phi_err = bulk(r, "phi")
            spread = bulk(r, "phi_spread")[0]
            out.append(("φ(23°, e_n = 0.8, k = 2e8)", "0.5697 ± 0.0039 (bin spread)",
                        f"{fmt(phi, phi_err)} (bin spread {spread:.4f}; {state(r)}, relaxed {r['relaxed']})",
                        "agrees" if abs(phi - 0.5697) < math.hypot(0.0039, spread) else "disagrees"))
    return out


# The box's quantity whose drift over its production (ed_matched.csv drift.*) moves each DE/ED ratio.
DRIFT_OF = {"T_star_own": "temperature", "T_star": "temperature", "B_yy": "pressure", "B_xy": "pressure",
            "nu_star": "collision_rate"}


def nearest_over_drift(value, slope):
    """(DE/ED − 1, its error) at the end of a drifting box's production nearer to 1, from the ratio
    to the box's mean: the box went from 1 − |s|/2 to 1 + |s|/2 times its mean over it (s its
    relative drift, src/ed/box_state.cpp), so the ratio went from value/(1 + |s|/2) to
    value/(1 − |s|/2). 0 where that range holds 1, or where the drift is unknown."""
    r, err = value
    half = abs(slope) / 2
    if not math.isfinite(half):
        return 0.0, err
    ends = [r / (1 + half), r / (1 - half) if half < 1 else math.inf]
    if ends[0] <= 1 <= ends[1]:
        return 0.0, err
    end = min(ends, key=lambda x: abs(x - 1))
    return end - 1, err * end / r


def against_box(chute, own, box, box_own):
    """(text, verdict) of DE = ED for a chute against one shear box at its phi. The chute's T*
    holds the motion of each bin as a whole from sample to sample, which grows as the chute
    shrinks (finite_size/README.md); T*_own leaves it out, and the box's T*_own the same motion of
    its layers. Judged on T*_own where the chute has it (own): against the box's own (box_own)
    where it has one, else against the box's T*; T* shown beside it."""
    ratios = {key: ratio(bulk(chute, key), bulk(box, key)) for key in ("T_star", "B_yy", "B_xy", "nu_star")}
    if math.isfinite(own[0]):
        ratios = {"T_star_own": ratio(own, box_own if math.isfinite(box_own[0]) else bulk(box, "T_star")), **ratios}
    keys = [k for k in ratios if k != "T_star" or not math.isfinite(own[0])]
    text = "DE/ED: " + ", ".join(f"{k} {v:.2f} ± {err:.2f}" for k, (v, err) in ratios.items())
    if box.get("flow_state") != "drifting":
        return text, within([(ratios[k][0] - 1, ratios[k][1]) for k in keys], 0.1)
    # Its means are not a steady state: a disagreement stands only at the end of the box's
    # production nearer to DE, and no agreement can be read from it.
    drifts = {q: number(box, f"drift.{q}.slope") for q in sorted(set(DRIFT_OF.values()))}
    verdict = within([nearest_over_drift(ratios[k], drifts[DRIFT_OF[k]]) for k in keys], 0.1)
    shown = (q.replace("_", " ") + (f" {100 * v:+.0f} %" if math.isfinite(v) else " unrecorded") for q, v in drifts.items())
    return (text + f"; the box drifting ({', '.join(shown)} over its production), judged at its end nearer to DE",
            "disagrees" if verdict == "disagrees" else "undecided: the shear box drifts")


def over_seeds(chute, own, seeds):
    """(text, verdict) of DE = ED against the seeds of one longer box (ed_long.csv): "ED fails"
    where every seed collapses; otherwise each lasting seed judged as a box of its own, and one
    verdict where they all give it, else undecided."""
    lasting = [b for b in seeds if not b.get("collapse_strain")]
    collapsed = f"{len(seeds) - len(lasting)} of {len(seeds)} seeds collapse" + (
        " (at strain " + ", ".join(f"{float(b['collapse_strain']):.2f}" for b in seeds if b.get("collapse_strain")) + ")"
        if len(lasting) < len(seeds) else "")
    if not lasting:
        return collapsed + ": no lasting sheared state", "ED fails"
    judged = [against_box(chute, own, b, bulk(b, "T_star_own")) for b in lasting]
    verdicts = {v for _, v in judged}
    text = "; ".join(f"seed {b['seed']} ({b['flow_state']}, {float(b['production_strain']):.0f} strain): {t}"
                     for b, (t, _) in zip(lasting, judged))
    return f"{collapsed}; {text}", verdicts.pop() if len(verdicts) == 1 else "undecided: the seeds differ"


def hard_particle(de, ed, scan, matched, long_boxes=()):
    """DE against ED at matched phi (and against the drifting boxes run longer: long_boxes,
    RESULTS/ed_long.csv), the k-series against the hard-particle chute, the angle the box supports
    (Fig. 21), and the box against Eq. 6."""
    out = []
    # DE against ED at matched phi.
    for e in ed:
        chute = next((r for r in de if same_row(r, e)), None)
        if not chute:
            continue
        name = f"DE = ED at matched φ ({series_label(chute)}, k = {float(chute['k_n']):g}, φ = {float(e['phi']):.4f})"
        if e.get("failure"):  # the hard-sphere box has no sheared state at the chute's phi
            out.append((name, "quantitative agreement", f"the shear box: {e['flow_state']} (no sheared hard-sphere state); "
                        f"the chute: coordination {fmt(bulk(chute, 'coordination')[0], None, 3)}", "ED fails"))
            continue
        m = next((m for m in matched if same_row(m, e)), {})
        own = number(m, "de.T_star_own"), number(m, "de.T_star_own.err")
        text, verdict = against_box(chute, own, e, (number(m, "ed.T_star_own"), number(m, "ed.T_star_own.err")))
        out.append((name, "quantitative agreement (within 10 %)", text, verdict))
        # The box again, ten times longer (the campaign's k<K>_ed_long_s<seed> after a drifting
        # box, or ed_long.sh's): what a box that lasts says, seed by seed.
        seeds = [b for b in long_boxes if same_row(b, e)]
        if seeds:
            out.append((name + ", the box run ten times longer", "quantitative agreement (within 10 %)",
                        *over_seeds(chute, own, seeds)))
    # The paper's question: do the soft chutes tend to the hard-particle flow as k grows? The
    # k-series' x_inf against the hard-particle chute (the shear box where mu = tan(theta)).
    limits = limit_table(de, ed, scan)
    for series in sorted({x["series"] for x in limits}):
        rows = {x["observable"]: x for x in limits if x["series"] == series}
        phi, byy = rows["phi"], rows["B_yy"]
        if not (math.isfinite(phi["limit"]) and math.isfinite(phi["hard_phi"])):
            continue
        out.append((f"the k-series tends to the hard-particle chute (e_n {float(phi['e_n']):g}, "
                    f"{float(phi['theta_deg']):g}°; k = {phi['stiffnesses']})", "DE → ED as k → ∞ (Sec. I's question)",
                    f"x∞ of x = x∞ + a k^−1/2: φ {fmt(phi['limit'], phi['limit_err'])}, B_yy {fmt(byy['limit'], byy['limit_err'])}; "
                    f"the shear box where μ = tan θ: φ {phi['hard_phi']:.4f}, B_yy {fmt(byy['ed_hard'], None)}",
                    "agrees" if abs(phi["limit"] - phi["hard_phi"]) < 2 * phi["limit_err"] + 0.0025 else "disagrees"))
    # Fig. 21: a steady chute has sigma_xy/sigma_yy = -tan(theta) (Eq. 1-2); the hard-particle
    # model at the chute's phi supports the angle where the shear box's mu = -B_xy/B_yy is tan(theta).
    curves = scan_curves(scan)
    log_byy = scan_curves(scan, "B_yy", log=True)  # B_yy diverges towards phi_ad: interpolated in its logarithm
    for r in de:
        points = curves.get(round(float(r["e_n"]), 6))
        if not points:
            continue
        phi, phi_err = bulk(r, "phi")
        mu, mu_err = interpolate(points, phi)
        if not math.isfinite(mu):
            continue
        slope = (points[-1][1] - points[0][1]) / (points[-1][0] - points[0][0])
        tan = math.tan(math.radians(float(r["theta_deg"])))
        err = math.hypot(mu_err, slope * phi_err)
        hard_phi = crossing(points, tan)
        ed_byy = math.exp(interpolate(log_byy.get(round(float(r["e_n"]), 6), []), phi)[0])
        gap = float(r["theta_deg"]) - math.degrees(math.atan(mu))  # the chute's angle less the box's at its phi
        out.append((f"tan θ against the shear box's −B_xy/B_yy at the chute's φ ({series_label(r)}, "
                    f"k = {float(r['k_n']):g}; Fig. 21)", "agree (DE 2e8, ED, theory)",
                    f"tan θ = {tan:.4f}; ED at φ = {phi:.4f}: {fmt(mu, err, 4)} (B_yy DE/ED {bulk(r, 'B_yy')[0] / ed_byy:.2f});"
                    " ED gives tan θ at φ = " + (f"{hard_phi:.4f}" if math.isfinite(hard_phi) else "– (outside the scan)")
                    + f" ({state(r)}); angle {gap:+.2f}°",
                    ("agrees" if abs(tan - mu) < 2 * err else "disagrees")
                    # Sec. V's own tolerance: DE and ED angles "a difference of less than 1°" at phi = 0.56.
                    + ("; within 1°" if abs(gap) < 1 else "; beyond 1°")))
    # The shear box against the paper's own ED fit of the collision frequency (Eq. 6, Table III).
    for e_n in sorted({round(float(r["e_n"]), 6) for r in scan}):
        boxes = sorted((r for r in scan if round(float(r["e_n"]), 6) == e_n and r.get("order") == "random"),
                       key=lambda r: float(r["phi"]))
        ratios = [(float(r["phi"]), number(r, "bulk.nu_star.mean") / float(theory.collision_frequency(float(r["phi"]), e_n)),
                   number(r, "bulk.nu_star.err") / float(theory.collision_frequency(float(r["phi"]), e_n))) for r in boxes]
        ratios = [x for x in ratios if math.isfinite(x[1])]
        if ratios:
            out.append((f"shear box ν/γ̇ against Eq. 6 (e_n {e_n:g}, φ = {ratios[0][0]:g}…{ratios[-1][0]:g})",
                        "Eq. 6 with Table III (the paper's ED)",
                        "ED/Eq. 6: " + ", ".join(f"{r:.2f}" for _, r, _ in ratios),
                        "agrees" if all(abs(r - 1) < max(0.05, 2 * e) for _, r, e in ratios) else "disagrees"))
    return out


def profiles(de, flatness):
    """The profiles' changes across the bulk."""
    out = []
    # T* and D* flat in height (Sec. IV, Fig. 12), read as: the straight line through the bulk's
    # bins changes by less than 10 % of the mean across the bulk. The error is the larger of the
    # bins' scatter about the line and, where the root held the stiffness's chain, the change's
    # scatter from window to window (profile_flatness.py); the bins' alone is a lower bound.
    for f in flatness:
        r = profiled(de, f)
        if not r:
            continue
        change = {k: (number(f, f"{k}.change"), max(number(f, f"{k}.change_err"), number(f, f"{k}.change_scatter")
                                                    if math.isfinite(number(f, f"{k}.change_scatter")) else 0.0))
                  for k in ("T_star", "D_star", "phi")}
        windows = math.isfinite(number(f, "T_star.change_scatter"))
        out.append((f"T* and D* flat in height ({series_label(r)}, k = {float(r['k_n']):g})",
                    "flat (Fig. 12)", "change across the bulk: " + ", ".join(
                        f"{k} {100 * c:+.0f} ± {100 * e:.0f} %" for k, (c, e) in change.items() if k != "phi")
                    + (f" (errors with the scatter over {f['chain_windows']} windows)" if windows
                       else " (errors from the bins alone: lower bounds)")
                    + f"; φ {change['phi'][0]:+.4f} ({state(r)})", within([change["T_star"], change["D_star"]], 0.1)))
        # "The coordination number within the bulk ... varies by about 15 %" (Sec. III A), read as: its
        # line changes by at most twice that across the bulk. Beside it, its two factors: the
        # collision frequency and the mean contact time (coordination / collision frequency).
        c, c_err = number(f, "coordination.change"), number(f, "coordination.change_err")
        if math.isfinite(c):
            out.append((f"coordination varies by about 15 % across the bulk ({series_label(r)}, k = {float(r['k_n']):g})",
                        "about 15 % (Sec. III A)",
                        f"{100 * c:+.0f} ± {100 * c_err:.0f} %; collision frequency "
                        f"{100 * number(f, 'collision_frequency.change'):+.0f} %, contact time "
                        f"{100 * number(f, 'contact_time.change'):+.0f} ± {100 * number(f, 'contact_time.change_err'):.0f} %",
                        within([(c, c_err)], 0.3)))
    return out


def balances(de, frictional, accelerating):
    """e_n = 0.9 accelerating, and the energy and momentum balances."""
    out = []
    # e_n = 0.9 without friction accelerates without bound (Sec. II): every segment after the
    # start-up accelerating.
    for series in sorted({r["series"] for r in accelerating}):
        segs = sorted((r for r in accelerating if r["series"] == series), key=lambda r: float(r["t_start"]))
        later = segs[1:]
        if not later:
            continue
        out.append((f"e_n = 0.9 without friction accelerates ({series}, {segs[-1]['t_end']} √(d/g) from the pour)",
                    "accelerates without bound", "kinetic energy per segment: " + ", ".join(
                        f"{100 * number(r, 'drift.kinetic_energy.slope'):+.0f} ± {100 * number(r, 'drift.kinetic_energy.err'):.0f} %"
                        for r in segs) + " (" + ", ".join(r["flow_state"] for r in segs) + ")",
                    "agrees" if all(r["flow_state"] == "accelerating" for r in later) else "disagrees"))
    # Energy balance (bagnold's own check).
    bal = [(number(r, "energy_balance.bed.ratio_with_storage.mean"), number(r, "energy_balance.bed.ratio_with_storage.err"))
           for r in de]
    bal = [b for b in bal if math.isfinite(b[0])]
    if bal:
        worst = max(bal, key=lambda b: abs(b[0] - 1))
        out.append(("energy balance of the bed (dissipation = work of gravity − dE/dt)", "(not in the paper)",
                    f"{min(b[0] for b in bal):.4f} – {max(b[0] for b in bal):.4f}", "closes within 1 %"
                    if abs(worst[0] - 1) < 0.01 + 2 * worst[1] else "does not close"))
    # Momentum balance (bagnold's own check; Eqs. 1-2, PARAMETERS.md): in the bulk of a fully
    # developed flow -sigma_xy/sigma_yy = tan(theta), in every flowing row, frictional or not.
    mom = [(number(r, "bulk.tan_theta_measured.mean") / t - 1, number(r, "bulk.tan_theta_measured.err") / t)
           for r in list(de) + list(frictional) for t in [math.tan(math.radians(number(r, "theta_deg")))]]
    mom = [m for m in mom if math.isfinite(m[0]) and m[1] > 0]
    if mom:
        in_2sigma = sum(abs(d) <= 2 * e for d, e in mom)
        out.append(("momentum balance of the bulk (−σ_xy/σ_yy = tan θ)", "(Eqs. 1–2)",
                    f"{100 * min(d for d, _ in mom):+.2f} % – {100 * max(d for d, _ in mom):+.2f} % of tan θ over "
                    f"{len(mom)} rows, {in_2sigma} within 2σ, largest {max(abs(d) / e for d, e in mom):.1f}σ",
                    "holds within 1 % + 2σ" if all(abs(d) < 0.01 + 2 * e for d, e in mom) else "does not hold"))
    return out

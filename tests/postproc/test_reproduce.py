#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""postproc/reproduce.py on hand-made campaign rows: the limit k -> infinity of x = x_inf + a k^-1/2
comes back from four exact points, the claims table is written between the document's markers and
nowhere else, the force ratio is judged both as defined and over all particles, and the chute's
tan(theta) is judged against a shear-box mu(phi) line of known slope; the momentum balance fires on a
row 3 % off and not on rows within their errors; the bounds on changes (flatness, coordination,
Bagnold coefficients per decade, DE/ED at matched φ, Z_2+, Q6, the coordination at 2e8, the energy
components) agree, agree within 2σ or disagree by the value and its error."""
import math
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "postproc"))
import claims  # noqa: E402
import limit  # noqa: E402
import reproduce  # noqa: E402
from rows import flows_and_arrested, read_rows, series_label, state  # noqa: E402
from table import model  # noqa: E402

KS = [2e5, 2e6, 2e7, 2e8]


def row(k, **bulk):
    r = {"series": "linear_frictionless_e0.8_theta23", "stage": f"k{k:g}_produce".replace("+0", ""), "e_n": "0.8",
         "theta_deg": "23", "k_n": repr(k), "flow_state": "steady", "relaxed": "True", "chain.verdict": "steady",
         "chain.drift_per_100": "0.01", "chain.drift_per_100_err": "0.02"}
    for name, (mean, err) in bulk.items():
        r[f"bulk.{name}.mean"], r[f"bulk.{name}.err"] = repr(mean), repr(err)
    return r


class Reproduce(unittest.TestCase):
    def rows(self):
        return [row(k, phi=(0.57 + 0.3 * k ** -0.5, 1e-4), coordination=(30 * k ** -0.5, 0.01),
                    force_ratio=(0.6, 0.01), force_cosine=(-0.4, 0.01), **{"Z.2": (0.1, 0.0), "Z.3": (0.05, 0.0)},
                    B_xx=(300.0, 5.0), B_yy=(300.0, 5.0), B_zz=(250.0, 5.0), q6=(0.02, 0.001),
                    omega_ratio=(-0.5, 0.01)) for k in KS]

    def test_limit_of_an_exact_k_to_the_minus_half_series(self):
        limits = limit.limit_table(self.rows(), [])
        phi = next(r for r in limits if r["observable"] == "phi")
        self.assertAlmostEqual(phi["limit"], 0.57, places=9)
        coord = next(r for r in limits if r["observable"] == "coordination")
        self.assertAlmostEqual(coord["limit"], 0.0, places=9)

    def test_the_hard_particle_chute_is_the_shear_box_where_mu_is_tan_theta(self):
        # mu = 0.45 - (phi - 0.52) and B_yy = 100 + 1000 (phi - 0.52): tan 23 deg = 0.42447 at
        # phi = 0.54553, where B_yy = 125.53.
        scan = [{"e_n": "0.8", "phi": repr(p), "order": "random", "mu.mean": repr(0.45 - (p - 0.52)), "mu.err": "0.001",
                 "bulk.B_yy.mean": repr(100 + 1000 * (p - 0.52)), "bulk.B_yy.err": "1.0"}
                for p in (0.52, 0.53, 0.54, 0.55, 0.56)]
        limits = {r["observable"]: r for r in limit.limit_table(self.rows(), [], scan)}
        hard = 0.52 + 0.45 - math.tan(math.radians(23))
        self.assertAlmostEqual(limits["phi"]["hard_phi"], hard, places=9)
        self.assertAlmostEqual(limits["phi"]["ed_hard"], hard, places=9)
        self.assertAlmostEqual(limits["B_yy"]["ed_hard"], 100 + 1000 * (hard - 0.52), places=6)
        self.assertTrue(math.isnan(limits["coordination"]["ed_hard"]))  # the shear box does not define it
        self.assertTrue(math.isnan(limit.limit_table(self.rows(), [])[0]["hard_phi"]))  # no scan
        # The rows' phi tends to 0.57, not to the hard-particle chute's 0.5455: the claim disagrees.
        claim = [c for c in claims.table(self.rows(), [], scan) if c[0].startswith("the k-series tends")]
        self.assertEqual(len(claim), 1)
        self.assertIn("φ 0.5455", claim[0][2])
        self.assertEqual(claim[0][3], "disagrees")

    def test_bagnold_per_decade_only_between_rows_that_stand(self):
        rows = self.rows()
        rows[3]["bulk.B_yy.mean"] = repr(150.0)  # half: -50 % in one decade
        claim = lambda rs: [c for c in claims.table(rs, []) if c[0].startswith("Bagnold")][0]  # noqa: E731
        self.assertEqual(claim(rows)[3], "disagrees")
        rows[3]["chain.verdict"] = "accelerating"
        self.assertEqual(claim(rows)[3], "agrees")
        self.assertIn("left out: 2e+08 (accelerating", claim(rows)[2])

    def test_matched_table_sets_de_beside_ed(self):
        r = {"series": "linear_frictionless_e0.8_theta24", "e_n": "0.8", "theta_deg": "24", "k_n": "2e7",
             "phi": "0.5594", "chain_verdict": "slow drift", "ed_flow_state": "steady",
             "de.B_yy": "103", "de.B_yy.err": "2.4", "ed.B_yy": "85.29", "ed.B_yy.err": "1.2", "de.alpha": "2.022",
             "de.alpha.err": "", "ed.alpha": "1.69", "ed.alpha.err": "0.0025"}
        lines = reproduce.matched_markdown([r]).splitlines()
        self.assertEqual(len(lines), 3)
        cells = [c.strip() for c in lines[2].split("|")]
        header = [c.strip() for c in lines[0].split("|")]
        self.assertEqual(cells[1:5], ["e_n 0.8, 24°", "2e+07", "0.5594", "slow drift / steady"])
        self.assertEqual(cells[header.index("B_yy")], "103 ± 2.4 / 85.3 ± 1.2")
        self.assertEqual(cells[header.index("α")], "2.02 / 1.69 ± 0.0025")
        self.assertEqual(cells[header.index("C")], "– / –")

    def test_only_rows_whose_chain_stands_for_the_flow_enter_the_limit(self):
        rows = self.rows()
        rows[0]["bulk.phi.mean"] = repr(0.60)  # far off the line: would pull the fit
        rows[0]["chain.verdict"] = "accelerating"
        rows[1]["chain.verdict"], rows[1]["flow_state"] = "slow drift", "accelerating"  # the window's verdict does not count
        phi = next(r for r in limit.limit_table(rows, []) if r["observable"] == "phi")
        self.assertEqual(phi["stiffnesses"], "2e+06 2e+07 2e+08")
        self.assertAlmostEqual(phi["limit"], 0.57, places=9)
        self.assertEqual(state(rows[1]), "slow drift +1.0 ± 2.0 %/100")

    def test_the_shear_box_belongs_to_the_last_try_at_its_stiffness(self):
        rows = self.rows()
        rows[-1]["stage"] = "k2e8_produce02"  # campaign.py produced 2e8 again after a chain not bounded
        box = {"series": rows[-1]["series"], "stage": "k2e8_ed", "k_n": "200000000.0",
               "bulk.B_yy.mean": "290.0", "bulk.B_yy.err": "3.0", "flow_state": "drifting"}
        b_yy = next(r for r in limit.limit_table(rows, [box]) if r["observable"] == "B_yy")
        self.assertEqual((b_yy["ed"], b_yy["ed_err"], b_yy["ed_flow_state"]), (290.0, 3.0, "drifting"))
        other = dict(box, series="linear_frictionless_e0.8_theta24")
        b_yy = next(r for r in limit.limit_table(rows, [other]) if r["observable"] == "B_yy")
        self.assertTrue(math.isnan(b_yy["ed"]))

    def test_de_against_ed_judged_on_t_star_own_where_the_chute_has_one(self):
        de = [row(2e8, T_star=(0.85, 0.02), B_yy=(300.0, 5.0), B_xy=(-120.0, 2.0), nu_star=(500.0, 10.0))]
        box = {"series": de[0]["series"], "stage": "k2e8_ed", "k_n": "200000000.0", "phi": "0.5676",
               "bulk.T_star.mean": "0.84", "bulk.T_star.err": "0.01", "bulk.B_yy.mean": "290.0",
               "bulk.B_yy.err": "3.0", "bulk.B_xy.mean": "-118.0", "bulk.B_xy.err": "2.0",
               "bulk.nu_star.mean": "490.0", "bulk.nu_star.err": "9.0"}
        claim = lambda matched: next(c for c in claims.table(de, [box], matched=matched)  # noqa: E731
                                     if c[0].startswith("DE = ED"))
        self.assertEqual(claim([])[3], "agrees")
        own = {"series": de[0]["series"], "k_n": "200000000.0", "de.T_star_own": "0.70", "de.T_star_own.err": "0.01"}
        judged = claim([own])
        self.assertIn("T_star_own 0.83 ± 0.02, T_star 1.01 ± 0.03,", judged[2])
        self.assertEqual(judged[3], "disagrees")  # T*_own 17 ± 2 % below the box's T*; T* 1 % above it
        # 12 ± 1.4 % below: beyond 10 % by less than twice its error
        self.assertEqual(claim([dict(own, **{"de.T_star_own": "0.74"})])[3], "agrees within 2σ")
        # Where the box has its own T*_own too, like is compared with like.
        self.assertIn("T_star_own 0.85 ± 0.01,", claim([dict(own, **{"ed.T_star_own": "0.82"})])[2])
        # A box with no sheared state at that phi is no comparison: it says so.
        collapsed = {"series": de[0]["series"], "stage": "k2e8_ed", "k_n": "200000000.0", "phi": "0.5781",
                     "flow_state": "inelastic_collapse", "failure": "inelastic collapse: the clock advanced ..."}
        failed = next(c for c in claims.table(de, [collapsed]) if c[0].startswith("DE = ED"))
        self.assertEqual(failed[3], "ED fails")
        self.assertIn("inelastic_collapse", failed[2])

    def test_a_drifting_box_can_refute_de_equals_ed_but_not_confirm_it(self):
        de = [row(2e8, T_star=(0.85, 0.02), B_yy=(300.0, 5.0), B_xy=(-120.0, 2.0), nu_star=(500.0, 10.0))]
        box = {"series": de[0]["series"], "stage": "k2e8_ed", "k_n": "200000000.0", "phi": "0.5676",
               "flow_state": "drifting", "bulk.T_star.mean": "0.84", "bulk.T_star.err": "0.01",
               "bulk.B_yy.mean": "290.0", "bulk.B_yy.err": "3.0", "bulk.B_xy.mean": "-118.0", "bulk.B_xy.err": "2.0",
               "bulk.nu_star.mean": "490.0", "bulk.nu_star.err": "9.0", "drift.temperature.slope": "0.02",
               "drift.pressure.slope": "0.2", "drift.collision_rate.slope": "0.2"}
        claim = lambda b: next(c for c in claims.table(de, [b]) if c[0].startswith("DE = ED"))  # noqa: E731
        self.assertEqual(claim(dict(box, flow_state="unknown"))[3], "agrees")
        within = claim(box)  # within 10 % at its mean, but the box is not steady
        self.assertEqual(within[3], "undecided: the shear box drifts")
        self.assertIn("pressure +20 %", within[2])
        # B_yy 4 times the box's: outside the box's range over its production by far.
        self.assertEqual(claim(dict(box, **{"bulk.B_yy.mean": "75.0"}))[3], "disagrees")
        # Half the box's mean, but the box doubled over its production (+160 %): the ratio went
        # from 0.28 to 2.5 and held 1. Judged at its mean, it would disagree.
        doubled = dict(box, **{"bulk.B_yy.mean": "600.0", "drift.pressure.slope": "1.6"})
        self.assertEqual(claim(dict(doubled, flow_state="unknown"))[3], "disagrees")
        self.assertEqual(claim(doubled)[3], "undecided: the shear box drifts")
        # The nearer end: 0.5 against a box from 0.8 to 1.2 times its mean is 0.625 at best.
        self.assertEqual(claims.nearest_over_drift((0.5, 0.05), -0.4), (0.625 - 1, 0.05 * 0.625 / 0.5))
        self.assertEqual(claims.nearest_over_drift((0.5, 0.05), math.nan), (0.0, 0.05))
        # A row written before the drifts were recorded: the box drifts by an unknown amount.
        unrecorded = claim({k: v for k, v in doubled.items() if k != "drift.pressure.slope"})
        self.assertEqual(unrecorded[3], "undecided: the shear box drifts")
        self.assertIn("pressure unrecorded", unrecorded[2])

    def test_a_hand_made_table_keeps_its_provenance_in_comment_lines(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "ed_long.csv")
            with open(path, "w") as f:
                f.write("# made by hand\n# binary x\ne_n,phi\n0.6,0.5750\n")
            self.assertEqual(read_rows(path), [{"e_n": "0.6", "phi": "0.5750"}])

    def test_a_drifting_box_run_longer_is_judged_seed_by_seed(self):
        de = [row(2e7, T_star=(0.85, 0.02), B_yy=(300.0, 5.0), B_xy=(-120.0, 2.0), nu_star=(500.0, 10.0))]
        box = {"series": de[0]["series"], "stage": "k2e7_ed", "k_n": "20000000.0", "phi": "0.57136", "e_n": "0.8",
               "flow_state": "drifting", "bulk.T_star.mean": "0.84", "bulk.T_star.err": "0.01",
               "bulk.B_yy.mean": "290.0", "bulk.B_yy.err": "3.0", "bulk.B_xy.mean": "-118.0", "bulk.B_xy.err": "2.0",
               "bulk.nu_star.mean": "490.0", "bulk.nu_star.err": "9.0", "drift.temperature.slope": "0.02",
               "drift.pressure.slope": "0.5", "drift.collision_rate.slope": "0.5"}
        lasting = {k: v for k, v in box.items() if k.startswith("bulk.")}
        at = {"series": de[0]["series"], "k_n": "20000000.0"}  # the stage k2e7_ed_long_s<seed>
        lasting.update({**at, "e_n": "0.8", "phi": "0.5714", "seed": "1", "flow_state": "unknown", "production_strain": "40",
                        "collapse_strain": "", "bulk.T_star_own.mean": "0.83", "bulk.T_star_own.err": "0.01"})
        collapsed = {**at, "e_n": "0.8", "phi": "0.5714", "seed": "2", "flow_state": "inelastic_collapse",
                     "production_strain": "", "collapse_strain": "0.47"}
        claim = lambda seeds, b=box: [c for c in claims.table(de, [b], long_boxes=seeds)  # noqa: E731
                                      if c[0].startswith("DE = ED")]
        self.assertEqual(len(claim([])), 1)  # no longer box: the campaign's alone
        self.assertEqual(len(claim([dict(lasting, k_n="2000000.0")])), 1)  # another stiffness's
        self.assertEqual(len(claim([dict(lasting, series=de[0]["series"] + "x")])), 1)  # another series'
        longer = claim([lasting, collapsed])[1]
        self.assertTrue(longer[0].endswith("φ = 0.5714), the box run ten times longer"))
        self.assertEqual(longer[3], "agrees")  # the lasting seed matches the chute within 10 %
        self.assertIn("1 of 2 seeds collapse (at strain 0.47); seed 1 (unknown, 40 strain): DE/ED: T_star 1.01", longer[2])
        self.assertEqual(claim([collapsed, dict(collapsed, seed="1", collapse_strain="0.61")])[1][2:],
                         ("2 of 2 seeds collapse (at strain 0.47, 0.61): no lasting sheared state", "ED fails"))
        # Two lasting seeds, one of them with half the chute's B_yy: they differ.
        other = dict(lasting, seed="2", **{"bulk.B_yy.mean": "600.0"})
        self.assertEqual(claim([lasting, other])[1][3], "undecided: the seeds differ")
        self.assertEqual(claim([other, dict(other, seed="3")])[1][3], "disagrees")

    def test_the_spin_claim_says_where_the_profiles_resolve_an_excess_spin(self):
        de = [row(2e7, omega_ratio=(-0.517, 0.003))]
        claim = lambda flatness: next(c for c in claims.table(de, [], flatness=flatness)  # noqa: E731
                                      if c[0].startswith("Ω_z"))
        self.assertEqual(claim([])[2:], ("-0.517 – -0.517", "disagrees"))
        profile = {"series": de[0]["series"], "stage": de[0]["stage"], "spin.slope": "-0.48", "spin.slope_err": "0.01",
                   "spin.excess": "-0.0013", "spin.excess_err": "0.0002"}
        self.assertIn("Ω_z + γ̇/2 beyond 3σ in 1 of 1 rows' profiles, -0.0013 to -0.0013 √(g/d), "
                      "at slopes on γ̇ within 2.0σ of −1/2", claim([profile])[2])
        self.assertNotIn("in height", claim([profile])[2])  # a row made before the slope in height
        # The excess -0.0013 more negative upward, by 3e-5 per d: its size grows toward the surface.
        sloped = dict(profile, **{"spin.excess_per_d": "-3e-5", "spin.excess_per_d_err": "1e-5"})
        self.assertTrue(claim([sloped])[2].endswith("; the excess's slope in height -3.0 ± 1.0 × 10⁻⁵ √(g/d) per d, "
                                                    "pooled over 1 of them, growing toward the free surface in 1"))
        self.assertTrue(claim([dict(sloped, **{"spin.excess_per_d": "3e-5"})])[2].endswith("free surface in 0"))
        # Within 3σ of none, or another run's profile: nothing beside the range.
        self.assertEqual(claim([dict(profile, **{"spin.excess_err": "0.0005"})])[2], "-0.517 – -0.517")
        self.assertEqual(claim([dict(profile, stage="k2e7_extend")])[2], "-0.517 – -0.517")

    def test_an_arrested_bed_is_a_claim_of_its_own_and_no_flow(self):
        rows = self.rows()
        stopped = row(2e5, phi=(0.59, 2e-4), coordination=(4.09, 0.2), q6=(0.0387, 5e-4), omega_ratio=(25.2, 2.1))
        stopped.update(series="linear_frictionless_e0.6_theta21", theta_deg="21", e_n="0.6", stage="k2e5_relax16",
                       flow_state="arrested", time_at_stiffness="800.37")
        for key in ("chain.verdict", "chain.drift_per_100", "chain.drift_per_100_err", "relaxed"):
            del stopped[key]
        de, arrested = flows_and_arrested(rows + [stopped])
        self.assertEqual((de, arrested), (rows, [stopped]))
        by_name = {c[0]: c for c in claims.table(de, [], arrested=arrested)}
        stop = by_name["steady flow (e_n 0.6, 21°, k = 200000)"]
        self.assertEqual(stop[3], "disagrees")
        self.assertIn("arrested after 800 √(d/g) of relaxation at this k (k2e5_relax16)", stop[2])
        self.assertIn("Q6 0.0387", stop[2])
        self.assertEqual(by_name["Ω_z/γ̇ = −1/2"][3], "agrees")  # the stopped bed's 25 is no flow's
        self.assertIn("over 4 runs", by_name["Q6 < 0.025 (random state)"][2])
        boxes = [{"series": "elsewhere", "k_n": "1.0", "bulk.q6.mean": q} for q in ("0.031", "", "0.040")]  # "": collapsed
        q6 = {c[0]: c for c in claims.table(de, boxes, arrested=arrested)}["Q6 < 0.025 (random state)"]
        self.assertIn("; the shear box at the chutes' φ: 0.0310 – 0.0400 over 2", q6[2])

    def test_claims_table_goes_between_the_markers(self):
        with tempfile.TemporaryDirectory() as tmp:
            doc = os.path.join(tmp, "doc.md")
            with open(doc, "w") as f:
                f.write("before\n<!-- claims:begin -->\nold table\n<!-- claims:end -->\nafter\n")
            reproduce.splice(doc, "<!-- claims:begin -->", "<!-- claims:end -->",
                             claims.markdown(claims.table(self.rows(), [])))
            with open(doc) as f:
                text = f.read()
        self.assertTrue(text.startswith("before\n<!-- claims:begin -->\n| claim |"))
        self.assertTrue(text.endswith("<!-- claims:end -->\nafter\n"))
        self.assertNotIn("old table", text)
        # 0.6 over particles with >= 2 contacts is 0.09 over all (15 % of them have two or more).
        ratio = [line for line in text.splitlines() if line.startswith("| force ratio") and "2e+08" in line][0]
        self.assertIn("0.09 ± 0.0015 over all", ratio)
        self.assertIn("agrees over all particles; disagrees as defined", ratio)
        # the force ratio and cosine over all particles against their bounds, with their errors
        line = lambda start, **bulk: next(c for c in claims.table([row(2e8, **bulk)], [])  # noqa: E731
                                          if c[0].startswith(start))
        multi = {"Z.2": (0.2, 0.01), "Z.3": (0.0, 0.0)}
        self.assertEqual(line("force ratio", force_ratio=(1.05, 0.05), **multi)[3],
                         "agrees within 2σ over all particles; disagrees as defined")  # 0.21 ± 0.015
        self.assertEqual(line("force ratio", force_ratio=(1.25, 0.05), **multi)[3], "disagrees; disagrees as defined")
        self.assertEqual(line("force ratio", force_ratio=(0.21, 0.01), **multi)[3],
                         "agrees over all particles; agrees within 2σ as defined")
        self.assertEqual(line("force cosine", force_cosine=(-0.5, 0.01), **multi)[3], "agrees over all particles")
        self.assertEqual(line("force cosine", force_cosine=(0.02, 0.1), **multi)[3], "agrees within 2σ over all particles")
        self.assertEqual(line("force cosine", force_cosine=(-1.5, 0.01), **multi)[3], "disagrees")
        # A coordination slope of exactly -1/2 agrees; one that steepens towards it approaches; one
        # that steepens past it does not
        slope = [line for line in text.splitlines() if line.startswith("| coordination ∝")][0]
        self.assertIn("-0.50 ± 0.21, -0.50 ± 0.68, -0.50 ± 2.15", slope)  # errors 0.01 on 0.067 ... 0.0021
        self.assertTrue(slope.endswith("| agrees |"), slope)
        claim = lambda *c: next(x for x in claims.table([row(k, coordination=(v, 0.001)) for k, v in zip(KS, c)], [])  # noqa: E731
                                if x[0].startswith("coordination ∝"))
        self.assertEqual(claim(4.0, 3.0, 2.0, 1.2)[3], "approaching")  # -0.12, -0.18, -0.22
        self.assertEqual(claim(4.0, 3.0, 1.0, 0.1)[3], "not approaching")  # -0.12, -0.48, -1.0
        self.assertEqual(claim(4.0, 1.3)[3], "agrees")  # -0.488 ± 0.0004

    def test_coordination_rises_as_e_n_falls_without_friction_at_the_same_size(self):
        e08 = dict(row(2e5, coordination=(1.46, 0.02)), particles="2000")
        e06 = dict(e08, series="linear_frictionless_e0.6_theta23", e_n="0.6", **{"bulk.coordination.mean": "1.61"})
        text = claims.markdown(claims.coordination_claims([], [e08, e06]))
        self.assertIn("| coordination rises as e_n falls (frictionless, 23°, k = 200000) | e_n 0.6 above 0.8 "
                      "| 1.61 ± 0.02 against 1.46 ± 0.02 | agrees |", text)
        # An 8000-sphere e_n 0.6 row is no partner for a 2000-sphere e_n 0.8 one.
        self.assertEqual(claims.coordination_claims([], [e08, dict(e06, particles="8000")]), [])

    def test_coordination_with_friction_and_lower_restitution_judged_beyond_two_sigma(self):
        without = row(2e5, coordination=(1.46, 0.02))
        mu = lambda e, c: dict(row(2e5, coordination=(c, 0.02)), series=f"linear_friction_e{e}_theta23",  # noqa: E731
                               e_n=str(e), mu="0.5")
        text = claims.markdown(claims.coordination_claims([mu(0.9, 1.77), mu(0.5, 2.10)], [without]))
        self.assertIn("| coordination larger with friction (μ 0.5, e_n 0.9, 23° against e_n 0.8 without, k = 200000) "
                      "| larger with friction | 1.77 ± 0.02 against 1.46 ± 0.02 | agrees |", text)
        self.assertIn("| coordination rises as e_n falls (μ 0.5, 23°, k = 200000) | e_n 0.5 above 0.9 "
                      "| 2.1 ± 0.02 against 1.77 ± 0.02 | agrees |", text)
        self.assertEqual(text.count("| agrees |"), 2)  # e_n 0.5 has no frictionless 0.6 row to pair with
        # 0.05 apart is within 2 sigma (0.057): not larger.
        text = claims.markdown(claims.coordination_claims([mu(0.9, 1.51), mu(0.5, 1.56)], [without]))
        self.assertEqual((text.count("| disagrees |"), text.count("| agrees |")), (2, 0))
        # An e_n outside Table II's pairs is compared with nothing, not with its own e_n.
        same = dict(without, e_n="0.7", series="linear_frictionless_e0.7_theta23")
        self.assertEqual(claims.coordination_claims([mu(0.7, 1.77)], [same]), [])

    def test_campaign_rows_become_collector_rows(self):
        r = reproduce.as_collected(self.rows()[0], "dem")
        self.assertEqual(r["scene.contact.k_n"], repr(2e5))
        self.assertEqual(r["scene.chute.angle_deg"], "23")
        self.assertTrue(math.isfinite(float(r["bulk.phi.mean"])))
        self.assertEqual(model(r), "linear_frictionless")
        self.assertEqual(model(reproduce.as_collected(dict(self.rows()[0], mu="0.5"), "dem")), "linear_mu")
        # The figures take a row by its chain's verdict, not by its own window's.
        for window, chain, flow in (("accelerating", "slow drift", "steady"), ("steady", "accelerating", "accelerating"),
                                    ("decelerating", "unknown", "unknown")):
            r = reproduce.as_collected(dict(self.rows()[0], flow_state=window, **{"chain.verdict": chain}), "dem")
            self.assertEqual((r["flow_state"], r["window_flow_state"]), (flow, window))

    def test_softest_coordination_at_the_lowest_angle(self):
        at21 = lambda c, **kw: dict(row(2e5, coordination=(c, 0.02)), theta_deg="21", **kw)  # noqa: E731
        line = lambda *a: claims.softest_coordination(*a)  # noqa: E731
        (c,) = line([], [], [at21(2.69, mu="0.5", e_n="0.9")])
        self.assertEqual((c[0], c[2], c[3]), ("coordination 2–4 at 21°, k = 200000 (μ 0.5)", "e_n 0.9: 2.69", "agrees"))
        (c,) = line([at21(1.8)], [], [])
        self.assertEqual(c[3], "disagrees")
        (c,) = line([], [at21(4.09, flow_state="arrested")], [])
        self.assertEqual((c[2], c[3]), ("e_n 0.8 arrested, at rest 4.09", "no flow to compare"))
        self.assertEqual(line([dict(at21(2.5), theta_deg="22")], [], []), [])  # 21 deg only

    def test_energy_components_in_range_and_ordered(self):
        parts = ("u_x", "u_y", "u_z", "omega_x", "omega_y", "omega_z")
        aniso = lambda *v: {f"anisotropy.{p}": (x, 0.01) for p, x in zip(parts, v)}  # noqa: E731
        de = [row(2e5, **aniso(1.08, 1.02, 0.92, 0.95, 0.96, 1.07)), row(2e6, **aniso(1.05, 1.0, 0.93, 0.97, 0.97, 1.08))]
        lines = {c[0]: c for c in claims.table(de, [])}
        rng = lines["energy components 0.9–1.1 of T (DE; Fig. 15)"]
        order = lines["most translational energy along the flow, most rotational along the vorticity (DE; Fig. 15)"]
        self.assertEqual((rng[2], rng[3], order[2], order[3]), ("0.92 – 1.08 over 2 runs", "agrees", "in 2 of 2 runs", "agrees"))
        de[1] = row(2e6, **aniso(1.6, 1.0, 0.8, 0.90, 0.87, 0.88))  # omega_z not the largest rotation
        lines = {c[0]: c for c in claims.table(de, [])}
        self.assertEqual(lines["energy components 0.9–1.1 of T (DE; Fig. 15)"][3], "disagrees")
        self.assertEqual(lines["most translational energy along the flow, most rotational along the vorticity "
                               "(DE; Fig. 15)"][2], "in 1 of 2 runs")

    def test_momentum_balance_over_every_flowing_row(self):
        tan23 = math.tan(math.radians(23))
        line = lambda de, frictional=(): next(c for c in claims.table(de, [], frictional=frictional)  # noqa: E731
                                              if c[0].startswith("momentum balance"))
        de = [row(2e5, tan_theta_measured=(tan23 * 1.002, tan23 * 0.002)),
              row(2e6, tan_theta_measured=(tan23 * 0.995, tan23 * 0.002))]
        self.assertEqual(line(de)[2:], ("-0.50 % – +0.20 % of tan θ over 2 rows, 1 within 2σ, largest 2.5σ",
                                        "holds within 1 % + 2σ"))
        # 3 % off in a frictional row, beyond 1 % + 2 sigma: it fires
        off = dict(row(2e5, tan_theta_measured=(tan23 * 1.03, tan23 * 0.005)), series="linear_friction_e0.9_theta23")
        self.assertEqual(line(de, [off])[3], "does not hold")
        self.assertIn("over 3 rows", line(de, [off])[2])

    def test_two_or_more_contacts_at_the_stiff_end_only(self):
        rows = [row(2e7, **{"Z.2": (0.2, 0.01), "Z.3": (0.1, 0.01)}), row(2e8, **{"Z.2": (0.04, 0.001), "Z.3": (0.005, 0.001)})]
        lines = [c for c in claims.table(rows, []) if c[0].startswith("two or more contacts")]
        self.assertEqual([(c[2], c[3]) for c in lines], [("0.045 ± 0.0014", "agrees")])  # 2e7 is not judged
        rows[1] = row(2e8, **{"Z.2": (0.12, 0.001), "Z.3": (0.05, 0.001)})
        lines = [c for c in claims.table(rows, []) if c[0].startswith("two or more contacts")]
        self.assertEqual(lines[0][3], "disagrees")

    def test_bounds_judged_with_the_errors(self):
        """below() and within() on constructed values, and the claims that use them where a value
        sits beyond its bound by less than twice its error, by more, and below it."""
        self.assertEqual(claims.below([(0.14, 0.01)], 0.15), "agrees")
        self.assertEqual(claims.below([(0.16, 0.01)], 0.15), "agrees within 2σ")
        self.assertEqual(claims.below([(0.18, 0.01)], 0.15), "disagrees")
        self.assertEqual(claims.below([(0.16, float("nan"))], 0.15), "disagrees")  # no error: none counts
        self.assertEqual(claims.within([(-0.11, 0.01), (0.05, 0.0)], 0.1), "agrees within 2σ")
        self.assertEqual(claims.within([(-0.13, 0.01)], 0.1), "disagrees")
        claim = lambda rows, start: [c for c in claims.table(rows, []) if c[0].startswith(start)]  # noqa: E731
        z = lambda z2: row(2e8, **{"Z.2": (z2, 0.01), "Z.3": (0.0, 0.0)})  # noqa: E731
        self.assertEqual(claim([z(0.16)], "two or more contacts")[0][3], "agrees within 2σ")
        # coordination below 1 at 2e8 from 22 deg, not at 21 deg
        c = lambda v, theta="23": dict(row(2e8, coordination=(v, 0.02)), theta_deg=theta)  # noqa: E731
        self.assertEqual(claim([c(1.03)], "coordination < 1")[0][2:], ("1.03 ± 0.02", "agrees within 2σ"))
        self.assertEqual(claim([c(1.10)], "coordination < 1")[0][3], "disagrees")
        self.assertEqual([claim([c(v, "21")], "coordination < 1")[0][3] for v in (3.5, 0.97, 0.5)],
                         ["agrees", "agrees within 2σ", "disagrees"])
        # Q6 of each run against 0.025: runs beyond by more than 2 errors counted
        q = lambda *v: [row(k, q6=(x, 0.001)) for k, x in zip(KS, v)]  # noqa: E731
        self.assertEqual(claim(q(0.02, 0.026), "Q6 < 0.025")[0][3], "agrees within 2σ")
        self.assertEqual(claim(q(0.02, 0.026, 0.03, 0.04), "Q6 < 0.025")[0][3], "disagrees in 2 runs")
        # energy components: 1.11 ± 0.01 is within 2 errors of 1.1
        parts = ("u_x", "u_y", "u_z", "omega_x", "omega_y", "omega_z")
        de = [row(2e5, **{f"anisotropy.{p}": (x, 0.01) for p, x in zip(parts, (1.11, 1.0, 0.92, 0.95, 0.96, 1.07))})]
        self.assertEqual(claim(de, "energy components")[0][3], "agrees within 2σ")

    def test_figures_keep_to_one_chute_size(self):
        chute = self.rows()[0]
        box = dict(chute, stage="k2e5_ed", phi="0.56")
        big = dict(chute, series="linear_frictionless_8000_e0.8_theta23", particles="8000")
        big_box = dict(big, stage="k2e5_ed")
        rows = reproduce.figure_rows([chute], [box, big_box], [big])
        self.assertEqual([(r["run"], r["engine"]) for r in rows],
                         [(f"{chute['series']}/{chute['stage']}", "dem"), (f"{box['series']}/k2e5_ed", "event_driven")])

    def test_a_row_of_another_size_says_its_own(self):
        r = row(2e5)
        self.assertEqual(series_label(dict(r, particles="2000")), "e_n 0.8, 23°")
        self.assertEqual(series_label(dict(r, particles="8000")), "8000 spheres, e_n 0.8, 23°")
        self.assertEqual(series_label(dict(r, particles="8000", mu="0.5")), "8000 spheres, μ 0.5, e_n 0.8, 23°")

    def test_contact_fractions_judged_monotonic_within_their_errors(self):
        z = lambda k, z0, z1, err: {"Z.0": (z0, err), "Z.1": (z1, err), "Z.2": (0.1, 0.0), "Z.3": (0.05, 0.0)}  # noqa: E731
        rows = [row(2e5, **z(2e5, 0.4, 0.3, 0.001)), row(2e6, **z(2e6, 0.6, 0.2, 0.001)),
                row(2e7, **z(2e7, 0.8, 0.1, 0.001))]
        line = lambda rs: [c for c in claims.table(rs, []) if c[0].startswith("Z_0 rises")][0]  # noqa: E731
        self.assertEqual(line(rows)[3], "agrees")
        self.assertIn("Z_0 0.400 → 0.800", line(rows)[2])
        rows[2] = row(2e7, **z(2e7, 0.55, 0.1, 0.001))  # Z_0 falls by 0.05, 35 sigma
        self.assertEqual(line(rows)[3], "disagrees")
        self.assertIn("Z_0 0.400 → 0.550 (down 0.600 → 0.550 from k = 2e+06 to 2e+07, coordination", line(rows)[2])
        rows[2] = row(2e7, **z(2e7, 0.599, 0.1, 0.001))  # falls by 0.001: within 2 sigma
        self.assertEqual(line(rows)[3], "agrees")

    def test_flat_profiles_within_ten_percent(self):
        rows = self.rows()[:2]
        flat = [{"series": rows[0]["series"], "stage": rows[0]["stage"], "T_star.change": "0.05", "T_star.change_err": "0.02",
                 "D_star.change": "-0.08", "D_star.change_err": "0.03", "phi.change": "0.001", "phi.change_err": "0.001"},
                {"series": rows[1]["series"], "stage": rows[1]["stage"], "T_star.change": "0.05", "T_star.change_err": "0.02",
                 "D_star.change": "-0.43", "D_star.change_err": "0.07", "phi.change": "-0.003", "phi.change_err": "0.003"}]
        lines = [c for c in claims.table(rows, [], (), flat) if c[0].startswith("T* and D* flat")]
        self.assertEqual([c[3] for c in lines], ["agrees", "disagrees"])
        self.assertIn("D_star -43 ± 7 % (errors from the bins alone: lower bounds)", lines[1][2])
        # 12 % is beyond the bound by less than 2 errors; 15 % by more, until the windows' scatter is the error
        flat[0]["T_star.change"] = "0.12"
        flat[1].update({"T_star.change": "0.15", "D_star.change": "0.0"})
        lines = [c for c in claims.table(rows, [], (), flat) if c[0].startswith("T* and D* flat")]
        self.assertEqual([c[3] for c in lines], ["agrees within 2σ", "disagrees"])
        flat[1].update({"chain_windows": "7", "T_star.change_scatter": "0.05", "D_star.change_scatter": "0.01"})
        line = [c for c in claims.table(rows, [], (), flat) if c[0].startswith("T* and D* flat")][1]
        self.assertEqual(line[3], "agrees within 2σ")
        self.assertIn("T_star +15 ± 5 %, D_star +0 ± 7 % (errors with the scatter over 7 windows)", line[2])
        flat[0].update({"coordination.change": "-0.12", "coordination.change_err": "0.02", "collision_frequency.change": "-0.1",
                        "contact_time.change": "-0.02", "contact_time.change_err": "0.02"})
        flat[1].update({"coordination.change": "-0.75", "coordination.change_err": "0.05", "collision_frequency.change": "-0.5",
                        "contact_time.change": "-0.3", "contact_time.change_err": "0.02"})
        lines = [c for c in claims.table(rows, [], (), flat) if c[0].startswith("coordination varies")]
        self.assertEqual([c[3] for c in lines], ["agrees", "disagrees"])
        self.assertEqual(lines[1][2], "-75 ± 5 %; collision frequency -50 %, contact time -30 ± 2 %")

    def test_normal_stress_differences_judged_within_their_errors(self):
        def line(b_xx, b_zz=250.0):
            r = row(2e5, B_xx=(b_xx, 3.0), B_yy=(300.0, 3.0), B_zz=(b_zz, 3.0))
            return next(c for c in claims.table([r], []) if c[0].startswith("B_xx ≈ B_yy"))
        self.assertEqual(line(301.5)[3], "agrees")
        c = line(304.2)  # +1.4 ± 1.4 %
        self.assertEqual((c[2], c[3]), ("B_xx/B_yy − 1 = +0.014 ± 0.014; B_zz/B_xx = 0.822", "agrees within 2σ"))
        self.assertEqual(line(312.0)[3], "disagrees")
        self.assertEqual(line(301.5, b_zz=310.0)[3], "disagrees")

    def test_bagnold_coefficients_per_decade_judged_within_their_errors(self):
        def line(b_yy, err):
            rows = [row(k, B_yy=(b, err)) for k, b in zip(KS[:3], b_yy)]
            return [c for c in claims.table(rows, []) if c[0].startswith("Bagnold coefficients")][0]
        self.assertEqual(line([300.0, 315.0, 330.0], 1.0)[3], "agrees")
        c = line([300.0, 315.0, 345.0], 1.0)  # +5 %, then +9.5 ± 0.5 %: within the bound
        self.assertEqual((c[2].split(" between")[0], c[3]), ("B_yy: +5 ± 0 %, +10 ± 0 %", "agrees"))
        self.assertEqual(line([300.0, 315.0, 350.0], 1.0)[3], "disagrees")  # +11.1 ± 0.5 %
        self.assertEqual(line([300.0, 315.0, 350.0], 6.0)[3], "agrees within 2σ")  # +11.1 ± 2.7 %

    def test_shear_box_collision_frequency_against_eq6(self):
        sys.path.insert(0, os.path.join(HERE, "..", "..", "postproc"))
        import theory  # noqa: E402
        scan = [{"e_n": "0.8", "phi": repr(p), "order": "random", "bulk.nu_star.err": "0.5",
                 "bulk.nu_star.mean": repr(float(theory.collision_frequency(p, 0.8)) * f)} for p, f in ((0.50, 1.0), (0.55, 1.02))]
        line = lambda: [c for c in claims.table(self.rows(), [], scan) if c[0].startswith("shear box ν")][0]  # noqa: E731
        self.assertEqual(line()[2], "ED/Eq. 6: 1.00, 1.02")
        self.assertEqual(line()[3], "agrees")
        scan[1]["bulk.nu_star.mean"] = repr(float(theory.collision_frequency(0.55, 0.8)) * 0.8)
        self.assertEqual(line()[3], "disagrees")

    def test_accelerating_means_every_segment_after_the_start_up(self):
        seg = lambda t, state, slope: {"series": "e0.9", "t_start": str(t), "t_end": str(t + 250), "flow_state": state,  # noqa: E731
                                       "drift.kinetic_energy.slope": str(slope), "drift.kinetic_energy.err": "0.01"}
        segs = [seg(0, "accelerating", 2.0), seg(250, "accelerating", 0.3), seg(500, "accelerating", 0.2)]
        line = lambda: [c for c in claims.table(self.rows(), [], (), (), segs) if c[0].startswith("e_n = 0.9")][0]  # noqa: E731
        self.assertEqual(line()[3], "agrees")
        self.assertIn("+200 ± 1 %, +30 ± 1 %, +20 ± 1 %", line()[2])
        segs[2] = seg(500, "steady", 0.01)
        self.assertEqual(line()[3], "disagrees")

    def test_tan_theta_against_a_known_shear_box_line(self):
        # mu(phi) = 0.45 - (phi - 0.53): tan(23 deg) = 0.42447 at phi = 0.55553.
        # B_yy = 30 exp(100 (phi - 0.53)), exponential between the boxes too.
        scan = [{"e_n": "0.8", "phi": repr(p), "order": "random", "mu.mean": repr(0.45 - (p - 0.53)),
                 "mu.err": "0.001", "bulk.B_yy.mean": repr(30 * math.exp(100 * (p - 0.53)))}
                for p in (0.53, 0.54, 0.55, 0.56, 0.57)]
        on = row(2e8, phi=(0.5555316, 1e-4), B_yy=(1.5 * 30 * math.exp(100 * 0.0255316), 1.0))
        off = row(2e5, phi=(0.5650, 1e-4))
        table = claims.markdown(claims.table([off, on], [], scan))
        lines = [line for line in table.splitlines() if line.startswith("| tan θ")]
        self.assertEqual(len(lines), 2)
        self.assertIn("ED gives tan θ at φ = 0.5555", lines[0])
        self.assertIn("(B_yy DE/ED 1.50)", lines[1])
        # 0.0095 off, err 0.001, but 0.46 deg: within the paper's 1 deg (Sec. V)
        self.assertTrue(lines[0].endswith("angle +0.46° | disagrees; within 1° |"), lines[0])
        self.assertTrue(lines[1].endswith("angle +0.00° | agrees; within 1° |"), lines[1])
        steep = dict(off, theta_deg="24")  # 24 deg where the box carries 22.54
        line = [c for c in claims.table([steep], [], scan) if c[0].startswith("tan θ")][0]
        self.assertEqual(line[3], "disagrees; beyond 1°")
        # Outside the scan's phi range there is no claim, and ordered boxes are not on the line.
        self.assertTrue(math.isnan(limit.interpolate(limit.scan_curves(scan)[0.8], 0.60)[0]))
        scan[2]["order"] = "ordered"
        self.assertEqual(len(limit.scan_curves(scan)[0.8]), 4)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])

# SPDX-License-Identifier: MIT
"""A shear box's summary.json as the columns every table of shear boxes shares
(tests/regression/table2: ed_matched.csv and ed_long.csv from the campaign, ed_long.sh's and
ed_mu_scan.sh's boxes through ed_table.py), so that one name means one thing in all of them:

  flow_state, order, failure     the box's verdict (src/ed/box_state.cpp), Q6's, a failure's line
  collisions, particles, wall_s  of the production (none after a failure), the box, the whole run
  tc_elastic_fraction            with the TC model only
  production_strain              the production's sheared time x shear rate (none after a failure)
  collapse_strain                the time x shear rate, from the box's start, at which it failed
  drift.<quantity>.slope/err     the relative drift over the production of each quantity the box
                                 judges (temperature, pressure, collision_rate, time_per_collision):
                                 a drifting box's means are not a steady state (postproc/claims.py)
  bulk.<name>.mean/err           every bulk value, as the chutes' rows"""
import re

import collect  # flatten

# Both of the engine's failure lines say when: "... (t = 0.883005), below ..." (the clock stalls)
# and "inelastic collapse at t = 12: ..." / "... collide at t = 3.1 at distance ..." (src/ed).
FAILED_AT = re.compile(r"\bt = ([0-9.]+(?:[eE][+-]?[0-9]+)?)")


def row(summary):
    s = summary
    rate = ((s.get("scene") or {}).get("shear_box") or {}).get("shear_rate", 1.0)
    failure = s.get("failure") or ""
    out = {"flow_state": s.get("flow_state"), "order": s.get("order") or None, "failure": failure or None,
           "collisions": None if failure else s.get("collisions"), "particles": s.get("particles"),
           "wall_s": s.get("wall_s"), "tc_elastic_fraction": s.get("tc_elastic_fraction"),
           "production_strain": None if failure or "sim_time" not in s else s["sim_time"] * rate, "collapse_strain": None}
    at = FAILED_AT.search(failure)
    if at:
        out["collapse_strain"] = float(at[1]) * rate
    if not failure:  # a production that did not end has no drift and no means
        collect.flatten(s.get("drifts"), "drift", out)
        collect.flatten(s.get("bulk"), "bulk", out)
    return {k: v for k, v in out.items() if v is not None}

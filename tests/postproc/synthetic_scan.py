# SPDX-License-Identifier: MIT
"""A made-up speed-accuracy scan (the layout cluster/speed_accuracy.py writes) whose answers are known.

Observables are x(k) = x_inf * (1 + A k_n^-1/2) with A = 0.08 (2e5)^1/2, the same at every dt: the
hard-particle limit is x_inf exactly, and the deviation from it 0.08 at 2e5, 0.0253 at 2e6, 0.008 at
2e7, 0.00253 at 2e8. The coordination number instead goes to 0: 0.2 (2e8 / k_n)^1/2. Cost is 1e-6 core-s per
particle-step: a run at (k, f) costs 1e-6 / (f t_c(k)) per particle per sqrt(d/g), t_c(k) = 5e-3 (2e5 / k)^1/2.
Special settings: (2e5, 0.5) blew up; (2e6, 0.3) is not steady; (2e6, 0.4) has a binary-collision e_n
off by -9 % and every dt_factor 0.5 one off by -64 %; (2e8, 0.005) is not steady (so the finest steady point at 2e8 is (2e8, 0.01)).
"""
import json
import math
import os

KS = [2e5, 2e6, 2e7, 2e8]
FS = [0.005, 0.01, 0.1, 0.3, 0.4, 0.5]
REF = {"phi": 0.57, "coordination": 0.2, "T_star": 0.45, "D_star": 150.0, "nu_star": 900.0, "B_xx": 100.0,
       "B_yy": 100.0, "B_xy": -47.0, "tan_theta_measured": 0.445, "omega_ratio": -0.5, "force_ratio": 0.1,
       "q6": 0.05}
A = 0.08 * math.sqrt(2e5)
PARTICLES = 2000


def t_c(k):
    return 5e-3 * math.sqrt(2e5 / k)


def cost(k, f):
    return 1e-6 / (f * t_c(k))


def value(key, k):
    if key == "coordination":
        return REF[key] * math.sqrt(2e8 / k)
    return REF[key] * (1 + A / math.sqrt(k))


def status(k, f):
    if (k, f) == (2e5, 0.5):
        return "blow_up"
    if (k, f) in ((2e6, 0.3), (2e8, 0.005)):
        return "unknown"
    return "steady"


def restitution_error(k, f):
    if f == 0.5:
        return -0.64
    return -0.09 if (k, f) == (2e6, 0.4) else -0.01 * f


def write(root):
    for k in KS:
        for f in FS:
            name = f"k{k:g}_f{f:g}".replace("e+0", "e")
            d = os.path.join(root, name)
            os.makedirs(d, exist_ok=True)
            dt = f * t_c(k)
            steps = round(2.0 / dt)
            summary = {"particles": PARTICLES, "start": "initial synthetic", "steps": steps,
                       "integration": {"restitution_error": restitution_error(k, f)},
                       "scene": {"contact": {"law": "linear", "mu": 0.5}, "resolved": {"e_n": 0.8, "dt": dt},
                                 "chute": {"angle_deg": 24.0}}}
            st = status(k, f)
            if st == "blow_up":
                summary["failure"] = "step 8: particles 1 and 2 overlap"
            else:
                summary["flow_state"] = st
                bulk = {key: {"mean": value(key, k), "err": 0.01 * abs(x)} for key, x in REF.items()}
                bulk["Z"] = [{"mean": z, "err": 0.01} for z in (0.5, 0.3, 0.1, 0.3 if k == 2e5 else 0.02)]
                summary["bulk"] = bulk
            with open(os.path.join(d, "summary.json"), "w") as fh:
                json.dump(summary, fh)
            if st != "blow_up":
                c = {"k_n": k, "dt_factor": f, "dt": dt, "equilibrate_steps": 0, "steps": steps, "exit_code": 0,
                     "cpu_s": cost(k, f) * PARTICLES * steps * dt, "commit": "synthetic"}
                with open(os.path.join(d, "cost.json"), "w") as fh:
                    json.dump(c, fh)

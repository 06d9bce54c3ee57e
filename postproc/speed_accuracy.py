#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The speed-accuracy chart: what each observable costs against how far it is from the hard-particle limit.

  /usr/bin/python3 postproc/speed_accuracy.py ROOT --out DIR [--tolerance 0.05] [--scene SCENE]
                                              [--bagnold PATH]

ROOT is a scan by cluster/speed_accuracy.py: ROOT/k<k>_f<f>/summary.json for every stiffness and
time-step factor, with the cost of each in ROOT/cost/k<k>_f<f>/cost.json (a probe) or beside the
summary. Writes
  DIR/speed_accuracy.csv  one row per (k_n, dt_factor): status, cost, the integration check, and for
                          every observable its mean, error, and deviation from the reference with
                          its error; '#' lines on top give the provenance. `bagnold advise` reads it.
  DIR/speed_accuracy.png  one panel per observable: cost against |deviation|.

Cost is core-seconds per flowing particle per sqrt(d/g) of simulated flow, start-up excluded where the
probe measured it. The reference is the hard-particle limit: for each observable, x_inf of the fit
x(k) = x_inf + a k^-1/2 (postproc/limit.py) over one point per stiffness, the steady run at that
k_n's finest step (the step's own error is then smallest; the chart shows what coarser steps add),
except where the hard-particle model fixes the limit (KNOWN_LIMITS: coordination 0). A large
chi^2/dof in the table's header says the points do not follow k^-1/2; the error is scaled by it.
The stiffest run is one more point, not the reference. Deviation is x / x_inf - 1, its error
combining the run's block error and x_inf's; where x_inf is zero or not distinguishable from it
(within 2 of its errors) the deviation is the absolute difference x - x_inf instead, and the
table says so. With fewer than 3 steady
stiffnesses there is no fit: the reference falls back to the stiffest, finest steady run, and
the table's header says that too.
A setting is marked where the
integration fails:
  blow-up       the run stopped with a numerical failure (exit 3),
  unsteady      the flow-state test did not find the flow steady (accelerating, arrested, unknown),
  biased e_n    an isolated collision at that step misses the contact law's e_n by more than the
                tolerance (summary.json "integration"; the chute's collisions all carry that bias),
  multibody     more than 10 % of particles touch three or more others at once (Z_3+ > 0.1, the
                paper's line between binary and multibody contact, Sec. III).
The cheapest setting that is steady, unbiased and within the tolerance is starred in each panel.
"""
import argparse
import glob
import json
import math
import os
import re
import subprocess
import sys
import tempfile

import matplotlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from limit import MIN_STIFFNESSES, limit_fit  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)

# The observables of the chart: summary.json bulk key, label.
OBSERVABLES = [("phi", "φ"), ("coordination", "coordination number"), ("T_star", "T*"), ("D_star", "D*"),
               ("nu_star", "ν/γ̇"), ("B_xx", "B_xx"), ("B_yy", "B_yy"), ("B_xy", "B_xy"),
               ("tan_theta_measured", "−σ_xy/σ_yy"), ("omega_ratio", "Ω_z/γ̇"), ("force_ratio", "force ratio"),
               ("q6", "Q6")]
MULTIBODY_Z3 = 0.1
# Limits the hard-particle model fixes: its collisions are instantaneous, so no two particles touch
# at an instant. The coordination number does not follow k^-1/2 over 2e5-2e8 (multibody contact
# at the soft end): a fit in k^-1/2 would put a finite limit where the model's is 0.
KNOWN_LIMITS = {"coordination": 0.0}


def point_name(name):
    m = re.fullmatch(r"k([0-9.e+-]+)_f([0-9.]+)", name)
    return (float(m.group(1)), float(m.group(2))) if m else None


def read_json(path):
    with open(path) as f:
        return json.load(f)


def integration(summary, bagnold, scene, k, f):
    """The run's own integration check, or the same check from a zero-step run of the scene."""
    if "integration" in summary:
        return summary["integration"]
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([bagnold, "run", scene, "--set", f"contact.k_n={k}", "--set", f"run.dt_factor={f}",
                        "--set", "run.steps=0", "--set", "run.equilibrate_steps=0", "--out", tmp],
                       check=True, capture_output=True)
        return read_json(os.path.join(tmp, "summary.json"))["integration"]


def cost_per_particle_time(root, name):
    """Core-seconds per flowing particle per sqrt(d/g), from the probe or the run's own cost.json."""
    for path in (os.path.join(root, "cost", name, "cost.json"), os.path.join(root, name, "cost.json")):
        if os.path.isfile(path):
            c = read_json(path)
            steps = c["steps"] + c["equilibrate_steps"]
            if c["exit_code"] == 0 and steps > 0:
                particles = c.get("particles") or read_json(os.path.join(root, name, "summary.json"))["particles"]
                return (c["cpu_s"] - c.get("cpu_startup_s", 0.0)) / (particles * steps * c["dt"]), c
    return math.nan, None


def collect(root, bagnold, scene):
    rows = []
    for path in sorted(glob.glob(os.path.join(root, "k*_f*", "summary.json"))):
        name = os.path.basename(os.path.dirname(path))
        kf = point_name(name)
        if kf is None:
            continue
        s = read_json(path)
        row = {"name": name, "k_n": kf[0], "dt_factor": kf[1], "summary": s}
        row["status"] = "blow_up" if "failure" in s else s.get("flow_state", "unknown")
        row["cost"], row["cost_record"] = cost_per_particle_time(root, name)
        check = integration(s, bagnold, scene, kf[0], kf[1])
        row["restitution_error"] = check["restitution_error"]
        bulk = s.get("bulk", {})
        row["z3plus"] = bulk["Z"][3]["mean"] if "Z" in bulk else math.nan
        for key, _ in OBSERVABLES:
            v = bulk.get(key, {})
            row[key] = v.get("mean", math.nan)
            row[key + "_err"] = v.get("err", math.nan)
        rows.append(row)
    return rows


def finest_steady(rows):
    """One row per stiffness: the steady run at its finest step."""
    best = {}
    for r in rows:
        if r["status"] == "steady" and (r["k_n"] not in best or r["dt_factor"] < best[r["k_n"]]["dt_factor"]):
            best[r["k_n"]] = r
    return [best[k] for k in sorted(best)]


def pick_reference(rows):
    """The reference of every observable: {key: (x_inf, err, 'relative' | 'absolute')}, and how it was made."""
    points = finest_steady(rows)
    if not points:
        raise SystemExit("speed_accuracy: no steady run to take as the reference")
    ref, fits = {}, {}
    if len(points) >= MIN_STIFFNESSES:
        for key, _ in OBSERVABLES:
            if key in KNOWN_LIMITS:
                ref[key] = (KNOWN_LIMITS[key], 0.0, "absolute")
                continue
            pts = [(r["k_n"], r[key], r[key + "_err"]) for r in points if math.isfinite(r[key])]
            x, e, chi2 = limit_fit(*zip(*pts)) if pts else (math.nan, math.nan, math.nan)
            ref[key] = (x, e, "absolute" if abs(x) <= 2 * e else "relative")
            fits[key] = (x, e, chi2, [p[0] for p in pts])
        how = ("limit k_n -> inf of x = x_inf + a k_n^-1/2 over the finest steady step at k_n = " +
               " ".join(f"{r['k_n']:g} (dt_factor {r['dt_factor']:g})" for r in points))
    else:
        stiffest = points[-1]
        for key, _ in OBSERVABLES:
            ref[key] = (stiffest[key], stiffest[key + "_err"], "relative")
        how = (f"k_n={stiffest['k_n']:g} dt_factor={stiffest['dt_factor']:g} (the stiffest, finest steady run: "
               f"fewer than {MIN_STIFFNESSES} steady stiffnesses, no limit fit)")
    return {"values": ref, "fits": fits, "how": how}


def add_deviations(rows, ref):
    for r in rows:
        for key, _ in OBSERVABLES:
            x, e = r[key], r[key + "_err"]
            x0, e0, kind = ref["values"][key]
            if kind == "absolute":
                r[key + "_dev"], r[key + "_dev_err"] = x - x0, math.hypot(e, e0)
            else:
                r[key + "_dev"] = x / x0 - 1.0
                r[key + "_dev_err"] = math.hypot(e / x0, x * e0 / x0 ** 2)


def usable(r, tolerance):
    """Steady, and an isolated collision at its step keeps e_n within the tolerance."""
    return r["status"] == "steady" and abs(r["restitution_error"]) <= tolerance and math.isfinite(r["cost"])


def cheapest(rows, key, tolerance):
    good = [r for r in rows if usable(r, tolerance) and abs(r[key + "_dev"]) <= tolerance]
    return min(good, key=lambda r: r["cost"]) if good else None


COLUMNS = (["k_n", "dt_factor", "status", "cost", "restitution_error", "z3plus"] +
           [f"{key}{suffix}" for key, _ in OBSERVABLES for suffix in ("", "_err", "_dev", "_dev_err")])


def write_csv(path, rows, ref, scene_summary, root):
    s = scene_summary["scene"]
    friction = "mu" if s["contact"].get("mu") is not None else "frictionless"
    commits = sorted({r["cost_record"]["commit"] for r in rows if r["cost_record"]})
    lengths = sorted({round(r["summary"].get("steps", 0) * s_dt(r), 2) for r in rows if "failure" not in r["summary"]})
    with open(path, "w") as f:
        f.write("# bagnold speed-accuracy table (postproc/speed_accuracy.py; read by `bagnold advise`)\n")
        f.write(f"# law: {s['contact']['law']}_{friction}\n")
        f.write(f"# e_n: {s['resolved']['e_n']}\n")
        f.write(f"# angle_deg: {s['chute']['angle_deg']}\n")
        f.write(f"# particles: {scene_summary['particles']}\n")
        starts = sorted({r["summary"].get("start", "?") for r in rows})
        f.write(f"# start: {'; '.join(starts)}\n")
        f.write(f"# reference: {ref['how']}\n")
        for key, _ in OBSERVABLES:
            x0, e0, kind = ref["values"][key]
            fit = ref["fits"].get(key)
            chi2 = f", chi2/dof {fit[2]:.3g}" if fit else " (the hard-particle model's)" if key in KNOWN_LIMITS else ""
            f.write(f"# limit {key}: {fmt(x0)} ± {fmt(e0)}{chi2}; deviation {kind}\n")
        f.write(f"# scan: {os.path.abspath(root)}; cost commits {', '.join(commits)}\n")
        f.write(f"# run lengths (sqrt(d/g), equilibration included): {', '.join(str(x) for x in lengths)}\n")
        f.write(",".join(COLUMNS) + "\n")
        for r in sorted(rows, key=lambda r: (r["k_n"], r["dt_factor"])):
            f.write(",".join(fmt(r[c]) for c in COLUMNS) + "\n")


def read_csv(path):
    """The table back as rows of numbers (status as text), for tests and other scripts."""
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    header = lines[0].strip().split(",")
    return [{key: v if key == "status" else float(v) for key, v in zip(header, line.strip().split(","))}
            for line in lines[1:]]


def s_dt(r):
    return r["summary"]["scene"]["resolved"]["dt"]


def fmt(v):
    if isinstance(v, str):
        return v
    return "nan" if not math.isfinite(v) else f"{v:.6g}"


K_COLOURS = {2e5: "C0", 2e6: "C1", 2e7: "C2", 2e8: "C3"}


def estimated_cost(rows, r):
    """Cost scales as 1/dt at a given k_n: from the same k_n's run at the nearest step."""
    same_k = [o for o in rows if o["k_n"] == r["k_n"] and math.isfinite(o["cost"])]
    if not same_k:
        return math.nan
    near = min(same_k, key=lambda o: abs(math.log(o["dt_factor"] / r["dt_factor"])))
    return near["cost"] * near["dt_factor"] / r["dt_factor"]


def chart(path, rows, ref, tolerance):
    n = len(OBSERVABLES)
    cols = 4
    fig, axes = plt.subplots((n + cols - 1) // cols, cols, figsize=(4.2 * cols, 3.4 * ((n + cols - 1) // cols)),
                             squeeze=False)
    top = 30.0
    for ax, (key, label) in zip(axes.flat, OBSERVABLES):
        for r in rows:
            colour = K_COLOURS.get(r["k_n"], "k")
            if not math.isfinite(r["cost"]):
                # A run that blew up has no cost: drawn at the top, where its step would have put it.
                ax.plot(estimated_cost(rows, r), top, "x", color=colour, ms=7)
                continue
            dev = abs(r[key + "_dev"])
            y = max(dev, 1e-4)
            style = dict(color=colour, ms=6, ls="none")
            if r["status"] != "steady":
                marker, fill = "D", "none"
            elif abs(r["restitution_error"]) > tolerance:
                marker, fill = "v", "none"
            elif r["z3plus"] > MULTIBODY_Z3:
                marker, fill = "s", colour
            else:
                marker, fill = "o", colour
            ax.errorbar(r["cost"], y, yerr=min(r[key + "_dev_err"], 0.9 * y), marker=marker, mfc=fill, **style)
        best = cheapest(rows, key, tolerance)
        if best is not None:
            ax.plot(best["cost"], max(abs(best[key + "_dev"]), 1e-4), "*", ms=16, mfc="gold", mec="k", zorder=5)
        ax.axhline(tolerance, color="grey", ls="--", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(1e-4 / 1.5, top * 2)
        x0, e0, kind = ref["values"][key]
        ax.set_title(f"{label}: limit {x0:.4g} ± {e0:.2g}", fontsize=10)
        ax.set_xlabel("core-s per particle per √(d/g)", fontsize=8)
        ax.set_ylabel("|x − x_∞|" if kind == "absolute" else "|x / x_∞ − 1|", fontsize=8)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    handles = [plt.Line2D([], [], color=c, marker="o", ls="none", label=f"k_n = {k:.0e}") for k, c in K_COLOURS.items()]
    handles += [plt.Line2D([], [], color="k", marker=m, mfc=fc, ls="none", label=lbl) for m, fc, lbl in
                [("o", "k", "steady, binary"), ("s", "k", "multibody (Z_3+ > 0.1)"),
                 ("v", "none", "e_n biased by the step"), ("D", "none", "not steady"),
                 ("x", "k", "blow-up (exit 3)"), ("*", "gold", "cheapest within tolerance")]]
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=8)
    what = "the hard-particle limit x_∞ (fit in k_n^-1/2)" if ref["fits"] else "the stiffest, finest steady run"
    fig.suptitle(f"Speed against accuracy: deviation from {what}; tolerance {tolerance:g} (dashed)", fontsize=11)
    fig.tight_layout(rect=(0, 0.07, 1, 0.96))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root")
    ap.add_argument("--out", required=True)
    ap.add_argument("--tolerance", type=float, default=0.05)
    ap.add_argument("--scene", default=os.path.join(REPO, "input", "default.toml"))
    ap.add_argument("--bagnold", default=os.path.join(REPO, "build", "release", "bagnold"))
    args = ap.parse_args(argv)
    rows = collect(args.root, args.bagnold, args.scene)
    ref = pick_reference(rows)
    add_deviations(rows, ref)
    os.makedirs(args.out, exist_ok=True)
    stiffest = finest_steady(rows)[-1]
    write_csv(os.path.join(args.out, "speed_accuracy.csv"), rows, ref, stiffest["summary"], args.root)
    chart(os.path.join(args.out, "speed_accuracy.png"), rows, ref, args.tolerance)
    print(f"reference: {ref['how']}; {len(rows)} settings")
    for key, label in OBSERVABLES:
        best = cheapest(rows, key, args.tolerance)
        print(f"  {key:20s} " + (f"k_n = {best['k_n']:g}, dt_factor = {best['dt_factor']:g}, "
                                   f"deviation {best[key + '_dev']:+.3f} ± {best[key + '_dev_err']:.3f}"
                                   if best else "none within tolerance"))
    return 0


if __name__ == "__main__":
    sys.exit(main())

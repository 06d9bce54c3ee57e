#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Regenerate the figures of Reddy & Kumaran, Phys. Fluids 22, 113302 (2010) that the data allow.

  /usr/bin/python3 postproc/figures.py TABLE.csv --out DIR [--runs RUNDIR ...] [--relaxation CSV ...]

TABLE.csv: one row per run, summary.json flattened (nested keys joined with '.', list elements by
index, column `run` = run directory), as cluster/collect.py writes it. --runs: run directories whose
profiles.h5 feed the profile figures (Figs. 12, 18, 22-24). --relaxation: continuation tables of
chutes past the campaign's relaxation cap (tests/regression/table2/long_relax), drawn on Fig. 21 with
the phi they relax to. A figure without data is skipped with a message. DE = soft-sphere chute
(engine "dem"), ED = event-driven shear box (filled / open symbols).
"""
import argparse
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import profiles  # noqa: E402
import relaxation  # noqa: E402
import theory  # noqa: E402
from table import (ANGLE_MARKERS, EN_COLOURS, EN_MARKERS, MODEL_TITLES, Skip, flatten, is_ed,  # noqa: E402
                   hertz_dissipation, num, read_table, restitution, select)

# ---------------------------------------------------------------- drawing helpers
def errorbars(ax, rows, xkey, ykey, xerr_key=None, sign=1.0, filled=True, **style):
    x = np.array([num(r, xkey) for r in rows])
    y = sign * np.array([num(r, f"{ykey}.mean") for r in rows])
    yerr = np.array([num(r, f"{ykey}.err") for r in rows])
    xerr = np.array([num(r, xerr_key) for r in rows]) if xerr_key else None
    keep = np.isfinite(x) & np.isfinite(y)
    if not keep.any():
        return False
    colour = style.pop("color", "k")
    ax.errorbar(x[keep], y[keep], yerr=np.nan_to_num(yerr[keep]),
                xerr=None if xerr is None else np.nan_to_num(xerr[keep]), linestyle="none", color=colour,
                markerfacecolor=colour if filled else "none", capsize=2, **style)
    return True


def phi_key(row):
    return "bulk.phi.mean" if math.isfinite(num(row, "bulk.phi.mean")) else "scene.shear_box.phi"


def by_restitution(ax, rows, ykey, label, filled, sign=1.0, xkey=None, marker=None):
    """One series per e_n against phi (or xkey). Chute runs get the paper's phi error bar: the standard
    deviation over the bulk bins (Sec. VI), bulk.phi_spread."""
    drawn = False
    for e_n in sorted({restitution(r) for r in rows}):
        group = [r for r in rows if restitution(r) == e_n]
        xk = xkey or phi_key(group[0])
        xerr = "bulk.phi_spread.mean" if xk == "bulk.phi.mean" and not is_ed(group[0]) else None
        style = dict(marker=marker or EN_MARKERS.get(e_n, "x"), color=EN_COLOURS.get(e_n, "k"),
                     label=f"{label} $e_n$ = {e_n:g}" if label else "_nolegend_")
        drawn |= errorbars(ax, group, xk, ykey, xerr, sign, filled, **style)
    return drawn


def new_figure(panels=1, title=""):
    rows, cols = (2, 2) if panels == 4 else (1, panels)
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.8 * rows), squeeze=False)
    if title:
        fig.suptitle(title, fontsize=10)
    return fig, list(axes.flat)


def reference_lines(ax, mdl):
    hertz = mdl.startswith("hertz")
    refs, name = (theory.E_REFERENCE, "$Ed^2/mg$") if hertz else (theory.K_N_REFERENCE, "$k_n/(mg/d)$")
    for size, value in refs.items():
        ax.axvline(value, linestyle="--", color="0.5", linewidth=0.8)
        ax.annotate(f"{name} = {value:.3g}\n({size})", (value, 0.02), xycoords=("data", "axes fraction"),
                    fontsize=6, rotation=90, ha="right", va="bottom", color="0.4")


# ---------------------------------------------------------------- Figs. 2-10, 25-27: against k
def k_series(rows, mdl):
    """(label, filled, rows) per dissipation class and angle: filled = e_n higher / dissipation lower."""
    cls = hertz_dissipation if mdl.startswith("hertz") else restitution
    classes = sorted({cls(r) for r in rows}, key=lambda c: (-c) if isinstance(c, float) else c[0] != "l")
    for i, c in enumerate(classes):
        for angle in sorted({round(num(r, "scene.chute.angle_deg")) for r in rows}):
            group = [r for r in rows if cls(r) == c and round(num(r, "scene.chute.angle_deg")) == angle]
            if group:
                name = f"$e_n$ = {c:g}" if isinstance(c, float) else c
                yield f"{name}, {angle}°", i == 0, angle, f"C{i}", group


def against_k(data, key, mdl, ylabel, panels=None, slope=False):
    rows = select(data.rows, mdl)
    if not rows:
        raise Skip(f"no steady DE runs of the {MODEL_TITLES[mdl]} model in the table")
    panels = panels or [(key, ylabel)]
    fig, axes = new_figure(len(panels), MODEL_TITLES[mdl])
    for ax, (k, yl) in zip(axes, panels):
        for label, filled, angle, colour, group in k_series(rows, mdl):
            errorbars(ax, group, "scene.contact.k_n", k, None, 1.0, filled, marker=ANGLE_MARKERS.get(angle, "x"),
                      color=colour, label=label)
        ax.set_xscale("log")
        if slope:
            ax.set_yscale("log")
            ks = np.array([num(r, "scene.contact.k_n") for r in rows])
            ys = np.array([num(r, f"{k}.mean") for r in rows])
            k0 = ks.max()
            y0 = np.nanmedian(ys[ks == k0])
            kk = np.geomspace(ks.min(), k0, 20)
            ax.plot(kk, y0 * (kk / k0) ** -0.5, ":", color="k", label="slope $-1/2$")
        reference_lines(ax, mdl)
        ax.set_xlim(1e5, 1e11 if mdl.startswith("hertz") else 1e10)
        ax.set_xlabel("$k'_n/(mg/d^{3/2})$" if mdl.startswith("hertz") else "$k_n/(mg/d)$")
        ax.set_ylabel(yl)
    axes[0].legend(fontsize=6, ncol=2)
    return fig


# ---------------------------------------------------------------- Figs. 11, 13-17, 19-21: against phi
def against_phi(data, ykey, ylabel, de_k, sign=1.0, en=None, logy=False, title=""):
    de = select(data.rows, "linear_frictionless", k_n=de_k, e_n=en)
    ed = select(data.rows, "event_driven", e_n=en)
    if not de and not ed:
        raise Skip(f"no DE (linear, no friction, k_n = {de_k:g}) or ED runs")
    fig, (ax,) = new_figure(1, title)
    by_restitution(ax, de, ykey, f"DE $k_n$={de_k:g}", True, sign)
    by_restitution(ax, ed, ykey, "ED", False, sign)
    ax.set_xlabel("$\\phi$")
    ax.set_ylabel(ylabel)
    if logy:
        ax.set_yscale("log")
    return fig, ax, de, ed


def fig11_q6(data):
    fig, ax, _, _ = against_phi(data, "bulk.q6", "$Q_6$", 2e5, title="Fig. 11")
    elastic = select(data.rows, "event_driven", equilibrium=True)
    if elastic:
        errorbars(ax, elastic, phi_key(elastic[0]), "bulk.q6", marker="+", color="k", label="elastic, no shear")
    ax.legend(fontsize=7)
    return fig


def fig13_t_star(data):
    fig, ax, _, _ = against_phi(data, "bulk.T_star", "$T^* = T/(m\\dot\\gamma^2 d^2)$", 2e8, logy=True, title="Fig. 13")
    ax.legend(fontsize=7)
    return fig


def fig14_d_star(data):
    fig, ax, _, _ = against_phi(data, "bulk.D_star", "$D^* = Dd^4/T^{3/2}$", 2e8, logy=True, title="Fig. 14")
    ax.legend(fontsize=7)
    return fig


ANISOTROPY = [("u_x", "$\\langle(u_x-U)^2\\rangle/T$", "o"), ("u_y", "$\\langle u_y^2\\rangle/T$", "^"),
              ("u_z", "$\\langle u_z^2\\rangle/T$", "v"), ("omega_x", "$I\\langle\\omega_x^2\\rangle/T$", "<"),
              ("omega_y", "$I\\langle\\omega_y^2\\rangle/T$", ">"),
              ("omega_z", "$I\\langle(\\omega_z-\\Omega)^2\\rangle/T$", "D")]


def fig15_anisotropy(data):
    de, ed = select(data.rows, "linear_frictionless", k_n=2e8, e_n=0.6), select(data.rows, "event_driven", e_n=0.6)
    if not de and not ed:
        raise Skip("no DE (linear, no friction, k_n = 2e8, e_n = 0.6) or ED (e_n = 0.6) runs")
    fig, (ax,) = new_figure(1, "Fig. 15, $e_n$ = 0.6")
    for i, (comp, label, marker) in enumerate(ANISOTROPY):
        for rows, filled, who in ((de, True, "DE"), (ed, False, "ED")):
            if rows:
                errorbars(ax, rows, phi_key(rows[0]), f"bulk.anisotropy.{comp}", None, 1.0, filled, marker=marker,
                          color=f"C{i}", label=f"{who} {label}")
    ax.set_xlabel("$\\phi$")
    ax.set_ylabel("scaled mean square velocity")
    ax.legend(fontsize=6, ncol=2)
    return fig


def fig16_omega(data):
    de = select(data.rows, "linear_frictionless")
    if not de:
        raise Skip("no DE runs of the linear model without friction")
    fig, (ax,) = new_figure(1, "Fig. 16")
    by_restitution(ax, de, "bulk.omega_ratio", "DE", True, sign=-1.0)
    ax.axhline(0.5, linestyle="--", color="0.5", linewidth=0.8)
    ax.set_xlabel("$\\phi$")
    ax.set_ylabel("$-\\langle\\Omega_z/\\dot\\gamma\\rangle$")
    ax.legend(fontsize=7)
    return fig


def fig17_collision_frequency(data):
    fig, ax, de, ed = against_phi(data, "bulk.nu_star", "$\\nu^* = \\nu/\\dot\\gamma$ (each collision once)", 2e8,
                                  logy=True, title="Fig. 17, dashed: Eq. 6, Table III")
    for e_n in sorted({restitution(r) for r in de + ed} & set(theory.TABLE_III)):
        phi = np.linspace(0.38, theory.TABLE_III[e_n][0] - 0.002, 200)
        ax.plot(phi, theory.collision_frequency(phi, e_n), "--", color=EN_COLOURS[e_n], linewidth=0.9)
    ax.legend(fontsize=7)
    return fig


BAGNOLD_PANELS = [(("bulk.B_xx", "bulk.B_yy"), "$B_{xx}$ (symbols), $B_{yy}$ (x)", 1.0),
                  (("bulk.B_zz",), "$B_{zz}$", 1.0), (("bulk.B_xy",), "$-B_{xy}$", -1.0)]


def bagnold(data, sets, title):
    if not any(rows for rows, *_ in sets):
        raise Skip("no runs for " + ", ".join(label for _, label, _ in sets))
    fig, axes = new_figure(3, title)
    for ax, (keys, ylabel, sign) in zip(axes, BAGNOLD_PANELS):
        for rows, label, filled in sets:
            by_restitution(ax, rows, keys[0], label, filled, sign)
            if len(keys) > 1:
                by_restitution(ax, rows, keys[1], None, filled, sign, marker="x")
        ax.set_xlabel("$\\phi$")
        ax.set_ylabel(ylabel)
        ax.set_yscale("log")
    axes[0].legend(fontsize=6)
    return fig


def fig19_bagnold_k(data):
    return bagnold(data, [(select(data.rows, "linear_frictionless", k_n=2e5), "DE $k_n$=2e5", False),
                          (select(data.rows, "linear_frictionless", k_n=2e8), "DE $k_n$=2e8", True)], "Fig. 19")


def fig20_bagnold_ed(data):
    print("figures: Fig. 20's theory lines need Kumaran (2009)'s constitutive relations, not in this paper: left out")
    return bagnold(data, [(select(data.rows, "linear_frictionless", k_n=2e8), "DE $k_n$=2e8", True),
                          (select(data.rows, "event_driven"), "ED", False)], "Fig. 20 (no theory lines)")


def fig21_phi_tan_theta(data):
    sets = [(select(data.rows, "linear_frictionless", k_n=2e8), "DE $k_n$=2e8", True),
            (select(data.rows, "linear_frictionless", k_n=2e5), "DE $k_n$=2e5", False)]
    ed = select(data.rows, "event_driven")
    if not any(rows for rows, *_ in sets) and not ed and not data.relaxations:
        raise Skip("no DE runs (linear, no friction, k_n = 2e5 or 2e8), ED runs or relaxation tables")
    fig, (ax,) = new_figure(1, "Fig. 21 (theory of Refs. 28-29 not reproduced)")
    for rows, label, filled in sets:
        for r in rows:
            r["tan_theta"] = math.tan(math.radians(num(r, "scene.chute.angle_deg")))
        by_restitution(ax, rows, "bulk.phi", label, filled, xkey="tan_theta")
    for e_n in sorted({restitution(r) for r in ed}):
        group = [r for r in ed if restitution(r) == e_n]
        x = [-num(r, "bulk.B_xy.mean") / num(r, "bulk.B_yy.mean") for r in group]
        ax.plot(x, [num(r, phi_key(r)) for r in group], "s", markerfacecolor="none", color=EN_COLOURS.get(e_n, "k"),
                label=f"ED $-B_{{xy}}/B_{{yy}}$, $e_n$ = {e_n:g}")
    for name, rows in data.relaxations:
        # A chute still relaxing at the cap: the phi its exponential fit goes to, on the main axes at
        # its tan(theta), and its segments against time, with the fit, in an inset.
        theta, e_n = float(re.search(r"_theta(\d+)", name)[1]), float(re.search(r"_e([\d.]+)_", name)[1])
        colour = EN_COLOURS.get(e_n, "k")
        f = relaxation.fit(rows, "phi")
        ax.errorbar([math.tan(math.radians(theta))], [f["x_inf"]], yerr=[f["x_inf_err"]], marker="D",
                    markerfacecolor="none", color=colour, capsize=2, linestyle="none",
                    label=f"DE {rows[0]['k_n']} relaxing: fitted $\\phi_\\infty$ (inset)")
        inset = ax.inset_axes([0.1, 0.1, 0.36, 0.32])  # below the ED line: phi falls with tan(theta)
        t = relaxation.mid_times(rows)
        inset.errorbar(t, [float(r["phi"]) for r in rows], yerr=[float(r["phi.err"]) for r in rows], fmt=".",
                       color=colour, markersize=3, capsize=1)
        tt = np.linspace(0.0, max(t[-1], 3.0 * f["tau"]), 200)
        inset.plot(tt, relaxation.relax(tt, f["x_inf"], f["dx"], f["tau"]), "-", color=colour,
                   linewidth=0.7)
        inset.axhline(f["x_inf"], color=colour, linestyle=":", linewidth=0.7)
        inset.set_title(f"{theta:g}°, $k_n$ = {rows[0]['k_n']}: $\\phi$ against $t$", fontsize=6)
        inset.tick_params(labelsize=5)
    ax.set_xlabel("$\\tan\\theta$")
    ax.set_ylabel("$\\phi$")
    ax.legend(fontsize=6, loc="upper right")
    return fig


def extra_alpha(data):
    ed = [r for r in select(data.rows, "event_driven") if math.isfinite(num(r, "bulk.alpha.mean"))]
    if not ed:
        raise Skip("no ED runs with bulk.alpha")
    fig, (ax,) = new_figure(1, "$\\alpha$ (Eq. 8) against Eq. 13 (not a figure of the paper)")
    by_restitution(ax, ed, "bulk.alpha", "ED", False)
    for e_n in sorted({restitution(r) for r in ed} & set(theory.TABLE_IV)):
        phi = np.linspace(theory.ALPHA_PHI_MIN, theory.TABLE_III[e_n][0], 100)
        ax.plot(phi, theory.alpha_cubic(phi, e_n), "-", color=EN_COLOURS[e_n], linewidth=0.9)
    ax.set_xlabel("$\\phi$")
    ax.set_ylabel("$\\alpha$ [$(T/m)^{-1/2}$]")
    ax.legend(fontsize=7)
    return fig


# ---------------------------------------------------------------- registry
def k_figures():
    out = []
    for fig_numbers, key, ylabel, slope in (((2, 3, 4), "bulk.coordination", "coordination number", True),
                                           ((5, 6, 7), "bulk.force_ratio", "$F_r = |F_2|/|F_1|$", False),
                                           ((8, 9, 10), "bulk.force_cosine", "$F_1\\cdot F_2/(|F_1||F_2|)$", False)):
        for n, mdl in zip(fig_numbers, MODEL_TITLES):
            out.append((f"fig{n:02d}_{key.split('.')[1]}_{mdl}",
                        lambda d, k=key, m=mdl, y=ylabel, s=slope: against_k(d, k, m, y, slope=s)))
    z_panels = [(f"bulk.Z.{i}", f"$Z_{i}$" if i < 3 else "$\\sum_{n\\geq3} Z_n$") for i in range(4)]
    for n, mdl in zip((25, 26, 27), MODEL_TITLES):
        out.append((f"fig{n}_Z_{mdl}", lambda d, m=mdl: against_k(d, None, m, None, panels=z_panels)))
    return out


FIGURES = k_figures() + [
    ("fig11_q6", fig11_q6), ("fig12_T_D_profiles", profiles.fig12_t_d_profiles),
    ("fig13_T_star", fig13_t_star), ("fig14_D_star", fig14_d_star), ("fig15_anisotropy", fig15_anisotropy),
    ("fig16_omega", fig16_omega), ("fig17_collision_frequency", fig17_collision_frequency),
    ("fig18_wn_distribution", profiles.fig18_wn_distribution), ("fig19_bagnold", fig19_bagnold_k),
    ("fig20_bagnold_ed", fig20_bagnold_ed), ("fig21_phi_tan_theta", fig21_phi_tan_theta),
    ("fig22_coordination_profiles_linear_mu", lambda d: profiles.coordination_profiles(d, "linear_mu", 22)),
    ("fig23_coordination_profiles_linear_frictionless",
     lambda d: profiles.coordination_profiles(d, "linear_frictionless", 23)),
    ("fig24_coordination_profiles_hertz_mu", lambda d: profiles.coordination_profiles(d, "hertz_mu", 24)),
    ("profiles_U_phi", profiles.velocity_and_phi_profiles), ("extra_alpha_phi", extra_alpha)]


class Data:
    def __init__(self, rows, run_dirs, relaxation_tables=()):
        self.rows = rows
        self.relaxations = []
        for path in relaxation_tables:
            segments = relaxation.read_segments(path)
            if len(segments) >= 4:  # three parameters to fit
                self.relaxations.append((segments[0]["series"], segments))
        self.runs = []
        for d in run_dirs:
            summary = os.path.join(d, "summary.json")
            h5 = os.path.join(d, "profiles.h5")
            if not (os.path.isfile(summary) and os.path.isfile(h5)):
                print(f"figures: {d} has no summary.json or profiles.h5: left out")
                continue
            with open(summary) as f:
                row = flatten(json.load(f))
            row["run"] = d
            self.runs.append((row, h5))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("table", help="the collector's CSV, one row per run")
    parser.add_argument("--out", required=True, help="folder for the PNGs")
    parser.add_argument("--runs", nargs="*", default=[], help="run directories with profiles.h5")
    parser.add_argument("--relaxation", nargs="*", default=[], help="continuation tables (long_relax.csv)")
    args = parser.parse_args(argv)
    data = Data(read_table(args.table), args.runs, args.relaxation)
    os.makedirs(args.out, exist_ok=True)
    written = failed = 0
    for name, make in FIGURES:
        try:
            fig = make(data)
        except Skip as why:
            print(f"skipped {name}: {why}")
            continue
        except Exception as why:  # one broken figure must not cost the others
            print(f"failed {name}: {type(why).__name__}: {why}")
            failed += 1
            plt.close("all")
            continue
        path = os.path.join(args.out, f"{name}.png")
        fig.tight_layout()
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written += 1
        print(f"wrote {path}")
    print(f"figures: {written} written, {failed} failed, {len(FIGURES) - written - failed} skipped")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

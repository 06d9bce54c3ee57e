# SPDX-License-Identifier: MIT
"""Figures from the profiles.h5 of run directories (--runs): Figs. 12, 18, 22-24 and U, phi against y."""
import math

import h5py
import matplotlib.pyplot as plt
import numpy as np

import theory
from table import ANGLE_MARKERS, EN_COLOURS, MODEL_TITLES, Skip, hertz_dissipation, is_ed, model, num, restitution

FLOWING_PHI = 0.3  # bins below this volume fraction (the free surface, empty bins) are not drawn


def _figure(panels, title):
    fig, axes = plt.subplots(1, panels, figsize=(4.6 * panels, 3.8), squeeze=False)
    fig.suptitle(title, fontsize=10)
    return fig, list(axes[0])


def label(row):
    e_n = restitution(row)
    if is_ed(row):
        return f"ED $\\phi$={num(row, 'scene.shear_box.phi'):.3f} $e_n$={e_n:g}"
    k, angle = num(row, "scene.contact.k_n"), num(row, "scene.chute.angle_deg")
    law = "Hertz" if row.get("scene.contact.law") == "hertz" else "lin"
    mu = "" if model(row).endswith("frictionless") else " $\\mu$"
    return f"{law}{mu} k={k:.0e} $e_n$={e_n:.2g} {angle:g}°"


def chute_runs(data, mdl=None):
    runs = [(row, h5) for row, h5 in data.runs if not is_ed(row) and (mdl is None or model(row) == mdl)]
    if not runs:
        raise Skip("no chute run directories" + (f" of the {MODEL_TITLES[mdl]} model" if mdl else "") + " in --runs")
    return runs


def read(h5, *names):
    with h5py.File(h5, "r") as f:
        missing = [n for n in names if n not in f]
        if missing:
            raise KeyError(f"{h5} lacks {', '.join(missing)}")
        return [f[n][()] for n in names]


def bulk_band(ax, row):
    lo, hi = num(row, "diagnostics.bulk_range.0"), num(row, "diagnostics.bulk_range.1")
    if math.isfinite(lo) and math.isfinite(hi):
        ax.axvspan(lo, hi, color="0.92", zorder=0)


def fig12_t_d_profiles(data):
    runs = chute_runs(data)
    fig, (ax,) = _figure(1, "Fig. 12: $T^*$ (circles, left), $D^*$ (triangles, right)")
    right = ax.twinx()
    for i, (row, h5) in enumerate(runs):
        y, phi, gdot, t, d = read(h5, "y", "phi", "gammadot", "T", "D")
        keep = (phi > FLOWING_PHI) & (np.abs(gdot) > 0) & (t > 0)
        ax.plot(y[keep], theory.scaled_temperature(t[keep], gdot[keep]), "o", color=f"C{i}", label=label(row), ms=4)
        right.plot(y[keep], theory.scaled_dissipation(d[keep], t[keep]), "^", color=f"C{i}", markerfacecolor="none",
                   ms=4)
    bulk_band(ax, runs[0][0])
    ax.set_xlabel("$y/d$")
    ax.set_ylabel("$T^* = T/(m\\dot\\gamma^2 d^2)$")
    right.set_ylabel("$D^* = Dd^4/T^{3/2}$")
    ax.legend(fontsize=6)
    return fig


def velocity_and_phi_profiles(data):
    runs = chute_runs(data)
    fig, (left, right) = _figure(2, "velocity and volume fraction profiles")
    for i, (row, h5) in enumerate(runs):
        y, phi, u = read(h5, "y", "phi", "U")
        keep = phi > 0.0
        left.plot(y[keep], u[keep], "-", color=f"C{i}", label=label(row))
        right.plot(y[keep], phi[keep], "-", color=f"C{i}")
    for ax, name in ((left, "$U/\\sqrt{gd}$"), (right, "$\\phi$")):
        bulk_band(ax, runs[0][0])
        ax.set_xlabel("$y/d$")
        ax.set_ylabel(name)
    left.legend(fontsize=6)
    return fig


def coordination_profiles(data, mdl, number):
    runs = chute_runs(data, mdl)
    ks = sorted({num(row, "scene.contact.k_n") for row, _ in runs})
    fig, axes = _figure(len(ks), f"Fig. {number}: {MODEL_TITLES[mdl]}")
    cls = hertz_dissipation if mdl.startswith("hertz") else restitution
    classes = sorted({cls(row) for row, _ in runs}, key=str)
    for ax, k in zip(axes, ks):
        for row, h5 in runs:
            if num(row, "scene.contact.k_n") != k:
                continue
            y, phi, z = read(h5, "y", "phi", "coordination")
            keep = phi > 0.0
            i = classes.index(cls(row))
            ax.plot(y[keep], z[keep], "-", marker=ANGLE_MARKERS.get(round(num(row, "scene.chute.angle_deg")), "x"),
                    color=f"C{i}", markerfacecolor="none" if i else f"C{i}", ms=3, label=label(row))
        ax.set_title(f"k = {k:g}", fontsize=9)
        ax.set_xlabel("$y/d$")
        ax.set_ylabel("coordination number")
        ax.legend(fontsize=5)
    return fig


def measured_wn(row, h5):
    """(x = w_n/sqrt(2T), f on x, alpha of Eq. 8 in units (T/m)^(-1/2)) or None when no collisions."""
    edges, hist = read(h5, "collisions/wn_edges", "collisions/wn_histogram")
    if not np.any(hist > 0):
        return None
    # Both engines write f of Eq. 7 (the chute weights each collision by 1/w_n).
    f = hist
    mid = 0.5 * (edges[1:] + edges[:-1])
    x, fx = theory.to_fig18_axis(mid, f)
    return x, fx, theory.alpha_from_distribution(edges, f)


def fig18_wn_distribution(data):
    runs = [(row, h5) for row, h5 in data.runs if measured_wn(row, h5) is not None]
    if not runs:
        raise Skip("no run directory in --runs with collisions in /collisions/wn_histogram")
    fig, axes = _figure(2, "Fig. 18: points measured, dashed Eq. 7 with $\\alpha$ of Eq. 13, solid Gaussian")
    x_line = np.linspace(0.0, 4.0, 200)
    for row, h5 in runs:
        x, fx, alpha_measured = measured_wn(row, h5)
        e_n = restitution(row)
        phi = num(row, "bulk.phi.mean")
        phi = phi if math.isfinite(phi) else num(row, "scene.shear_box.phi")
        colour = EN_COLOURS.get(e_n, "k")
        where = "" if is_ed(row) else f" $\\phi$={phi:.3f}"
        style = dict(marker="o" if is_ed(row) else "v", linestyle="none", ms=3, color=colour,
                     markerfacecolor="none" if is_ed(row) else colour,
                     label=f"{label(row)}{where}, $\\alpha_8$={alpha_measured:.2f}")
        try:
            alpha = float(theory.alpha_cubic(phi, e_n))
        except (ValueError, KeyError) as why:
            print(f"figures: Fig. 18, {row.get('run', '?')}: no Eq. 13 curve ({why})")
            alpha = None
        for ax in axes:
            keep = fx > 0
            ax.plot(x[keep], fx[keep], **style)
            if alpha is not None:
                w = x_line * math.sqrt(2.0)
                ax.plot(*theory.to_fig18_axis(w, theory.wn_distribution(w, alpha, e_n, unit_area=True)), "--",
                        color=colour, linewidth=0.9)
    for ax, scale in zip(axes, ("linear", "log")):
        ax.plot(x_line, theory.elastic_gaussian_fig18(x_line), "-", color="k", linewidth=0.9, label="Gaussian")
        ax.set_yscale(scale)
        ax.set_xlim(0, 4)
        ax.set_xlabel("$w_n/\\sqrt{2T}$")
        ax.set_ylabel("$f_{wn}^{(0)}$")
    axes[1].set_ylim(1e-4, 10)
    axes[0].legend(fontsize=5)
    return fig

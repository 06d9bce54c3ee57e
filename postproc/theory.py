# SPDX-License-Identifier: MIT
"""Closed forms and tables of Reddy & Kumaran, Phys. Fluids 22, 113302 (2010), as pure functions.

Units: d = m = 1. Velocities in f(w_n) are in units of sqrt(T/m), T of Eq. 5 (the paper's
w_n* = w_n / T^(1/2), Sec. V); Fig. 18 plots against w_n / sqrt(2T), see `to_fig18_axis`.
Every function takes scalars or numpy arrays.
"""
import math

import numpy as np

# Reference lines of Figs. 2-10 and 25-27 (k_n = 0.5e6 N/m, E = 0.5e11 Pa, rho = 2500 kg/m^3),
# for d = 1 mm and d = 100 um.
K_N_REFERENCE = {"1 mm": 3.82e7, "100 um": 3.82e9}           # k_n / (m g / d), linear law
E_REFERENCE = {"1 mm": 3.82e9, "100 um": 3.82e10}             # E d^2 / (m g), Hertz law
# Table I: E d^2 / (m g) for d = 100 um, in units of 1e10 (low, high).
TABLE_I = {"iron/steel": (4.63, 5.13), "copper": (2.77, 2.77), "aluminium": (4.94, 4.94),
           "sand": (6.87, 9.55), "glass": (3.67, 6.61)}
# Table III: e_n -> (phi_ad, a, nu_0) of Eq. 6, rough particles e_t = 1.
TABLE_III = {0.9: (0.602, 1.28, 2.188), 0.8: (0.585, 1.65, 0.670),
             0.7: (0.583, 1.74, 0.641), 0.6: (0.582, 1.88, 0.492)}
# Table IV: e_n -> (C0, C1, C2, C3) of Eq. 13.
TABLE_IV = {0.8: (1.67016, -1.9478, -6.44372, 50.4024),
            0.7: (2.83984, -7.89639, 25.4586, -62.9158),
            0.6: (4.48184, -21.2864, 141.291, -417.005)}
ALPHA_PHI_MIN = 0.52  # lower end of the range Eq. 13 was fitted on (Sec. VI)


def _row(table, e_n, name):
    for key, row in table.items():
        if abs(key - e_n) < 1e-6:
            return row
    raise KeyError(f"{name} has no row for e_n = {e_n} (rows: {sorted(table)})")


def scaled_spring_constant(k_n, rho, d, g=10.0):
    """k_n / (m g / d), m = rho pi d^3 / 6 (SI in). The paper's 3.82e7 and 3.82e9 follow with g = 10."""
    return k_n * d / (rho * math.pi * d**3 / 6.0 * g)


def scaled_young_modulus(young, rho, d, g=10.0):
    """E d^2 / (m g), m = rho pi d^3 / 6 (SI in); Table I and the Hertz reference lines, g = 10."""
    return young * d**2 / (rho * math.pi * d**3 / 6.0 * g)


def collision_frequency(phi, e_n):
    """Eq. 6: nu / gamma_dot = nu_0 / (phi_ad - phi)^a, Table III; a collision counted once.

    NaN where phi >= phi_ad (the fit diverges there)."""
    phi_ad, a, nu0 = _row(TABLE_III, e_n, "Table III")
    gap = phi_ad - np.asarray(phi, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(gap > 0.0, nu0 / np.abs(gap) ** a, np.nan)


def collision_frequency_per_particle(phi, e_n):
    """Collisions per particle per unit strain, each counted for both partners: 2 x Eq. 6."""
    return 2.0 * collision_frequency(phi, e_n)


def alpha_cubic(phi, e_n, extrapolate=False):
    """Eq. 13: alpha = C0 + C1 s + C2 s^2 + C3 s^3, s = 1 - phi/phi_ad, Table IV (phi_ad of Table III).

    Fitted for 0.52 <= phi <= phi_ad: outside that range raises ValueError unless extrapolate."""
    c0, c1, c2, c3 = _row(TABLE_IV, e_n, "Table IV")
    phi_ad = _row(TABLE_III, e_n, "Table III")[0]
    phi = np.asarray(phi, dtype=float)
    if not extrapolate and np.any((phi < ALPHA_PHI_MIN) | (phi > phi_ad)):
        raise ValueError(f"Eq. 13 holds for {ALPHA_PHI_MIN} <= phi <= {phi_ad} (e_n = {e_n}); got {phi}")
    s = 1.0 - phi / phi_ad
    return c0 + s * (c1 + s * (c2 + s * c3))


def alpha_log(phi, a_alpha, b_alpha, phi_ad):
    """Eq. 11: alpha = A_alpha log(phi_ad - phi) + B_alpha (natural log; A, B from Ref. 29, not printed)."""
    return a_alpha * np.log(phi_ad - np.asarray(phi, dtype=float)) + b_alpha


def composite_weight(e_n):
    """Eq. 10: C = 2.5 (1 - e_n) for e_n > 0.6, 1 otherwise (the two agree at e_n = 0.6)."""
    return np.where(np.asarray(e_n, dtype=float) > 0.6, 2.5 * (1.0 - np.asarray(e_n, dtype=float)), 1.0)


def t_wn(alpha):
    """Eq. 9: T_wn = 3 / alpha^2."""
    return 3.0 / np.asarray(alpha, dtype=float) ** 2


def wn_distribution(w, alpha, e_n, c=None, unit_area=False):
    """Eq. 7 on w_n >= 0 (precollisional approach speed, units sqrt(T/m)):

      f(w) = C/(1 + 1/e_n) alpha exp(-alpha w)
           + (1 - C)/[(1 + 1/e_n) sqrt(pi T_wn / 2)] exp(-w^2 / (2 T_wn)),  T_wn = 3/alpha^2 (Eq. 9),

    C from Eq. 10 unless given. Its area on w >= 0 is 1/(1 + 1/e_n): the postcollisional half
    (w' = e_n w, same collision flux w f dw) carries the rest. unit_area=True drops the common
    factor, as Fig. 18 normalises ("area under the curve is 1")."""
    w = np.asarray(w, dtype=float)
    c = composite_weight(e_n) if c is None else c
    tw = t_wn(alpha)
    f = c * alpha * np.exp(-alpha * w) + (1.0 - c) * np.exp(-w * w / (2.0 * tw)) / np.sqrt(math.pi * tw / 2.0)
    f = np.where(w >= 0.0, f, 0.0)
    return f if unit_area else f / (1.0 + 1.0 / e_n)


def _moment_ratio(edges, f):
    """int w^3 f dw / int w f dw over histogram bins (midpoints)."""
    edges, f = np.asarray(edges, dtype=float), np.asarray(f, dtype=float)
    w, dw = 0.5 * (edges[1:] + edges[:-1]), np.diff(edges)
    return np.sum(w**3 * f * dw) / np.sum(w * f * dw)


def alpha_from_distribution(edges, f):
    """Eq. 8: alpha = [int w^3 f dw / (6 int w f dw)]^(-1/2) (the printed form is garbled; this one
    returns alpha for f = alpha exp(-alpha w) and agrees with Eq. 9's T_wn = 3/alpha^2)."""
    return (_moment_ratio(edges, f) / 6.0) ** -0.5


def t_wn_from_distribution(edges, f):
    """Eq. 9: T_wn = int w^3 f dw / (2 int w f dw) (= the variance for a half-Gaussian f)."""
    return _moment_ratio(edges, f) / 2.0


def composite_weight_from_distribution(edges, f):
    """Eq. 7's C for a measured f of unit area on w >= 0, with alpha from Eq. 8 and T_wn from
    Eq. 9: least squares over the bins' midpoints, f being linear in C (as the shear box fits it)."""
    edges, f = np.asarray(edges, dtype=float), np.asarray(f, dtype=float)
    w = 0.5 * (edges[1:] + edges[:-1])
    alpha = alpha_from_distribution(edges, f)
    exponential = wn_distribution(w, alpha, 1.0, c=1.0, unit_area=True)
    gaussian = wn_distribution(w, alpha, 1.0, c=0.0, unit_area=True)
    d = exponential - gaussian
    return float(np.sum((f - gaussian) * d) / np.sum(d * d))


def to_fig18_axis(w, f):
    """(w_n/sqrt(T), f) -> (w_n/sqrt(2T), f): x = w/sqrt(2), density sqrt(2) f."""
    return np.asarray(w) / math.sqrt(2.0), math.sqrt(2.0) * np.asarray(f)


def elastic_gaussian_fig18(x):
    """Fig. 18's Gaussian: elastic spheres, w_n of variance 2T, on x = w_n/sqrt(2T): sqrt(2/pi) exp(-x^2/2)."""
    x = np.asarray(x, dtype=float)
    return np.sqrt(2.0 / math.pi) * np.exp(-x * x / 2.0)


def bagnold_coefficient(sigma, gamma_dot, d=1.0):
    """Eq. 12: B_ij = sigma_ij / (d gamma_dot^2)."""
    return np.asarray(sigma) / (d * np.asarray(gamma_dot) ** 2)


def scaled_temperature(temperature, gamma_dot):
    """T* = T / (m gamma_dot^2 d^2) (Fig. 12)."""
    return np.asarray(temperature) / np.asarray(gamma_dot) ** 2


def scaled_dissipation(dissipation, temperature):
    """D* = D d^4 / (m (T/m)^(3/2)) (Fig. 12), m = d = 1."""
    return np.asarray(dissipation) / np.asarray(temperature) ** 1.5


def conduction_length(e_n, d=1.0):
    """Sec. VI: delta = d / (1 - e_n)^(1/2), the boundary layer where Bagnold's law fails."""
    return d / math.sqrt(1.0 - e_n)

"""Figures, tables and glued words of the derivation page, ``notebooks/derivation.md``.

They keep the page readable as text: the page calls one short function per figure or table.

Not part of the trackmodel library: the glue between the library and the page's text (the
numbers come from the library, the wording from :mod:`trackmodel.reporting`). Units: SI inside.
"""
from __future__ import annotations

from types import SimpleNamespace



__all__ = ["symbolic_model", "docstring_section", "printed_effects"]


def symbolic_model(N: int = 5) -> SimpleNamespace:
    """The free-body model in SymPy: symbols, station forces and accelerations, states, inputs
    and the state derivative (the equations of the derivation page)."""
    import sympy as sp

    s = SimpleNamespace(N=N)
    s.M_o, s.J_o = sp.symbols("M_o J_o", positive=True)
    s.M_w, s.K_w, s.D_w, s.k, s.D = (sp.symbols(f"{n}1:{N + 1}", positive=True)
                                     for n in ("M_w", "K_w", "D_w", "k", "D"))
    s.L = sp.symbols(f"L1:{N + 1}", real=True)
    s.y_o, s.v_o, s.th, s.w_th = sp.symbols("y_o ydot_o theta thetadot")
    s.y_w, s.v_w = sp.symbols(f"y_w1:{N + 1}"), sp.symbols(f"ydot_w1:{N + 1}")
    s.a, s.a_dot = sp.symbols(f"a_1:{N + 1}"), sp.symbols(f"adot_1:{N + 1}")
    r = range(N)
    delta = [s.y_w[i] - s.y_o - s.L[i] * s.th for i in r]             # suspension compression
    delta_dot = [s.v_w[i] - s.v_o - s.L[i] * s.w_th for i in r]
    s.F = [s.k[i] * delta[i] + s.D[i] * delta_dot[i] for i in r]      # on the hull, up positive
    s.P = [s.K_w[i] * (s.a[i] - s.y_w[i]) + s.D_w[i] * (s.a_dot[i] - s.v_w[i]) for i in r]
    s.y_o_ddot = sum(s.F) / s.M_o
    s.theta_ddot = sum(s.L[i] * s.F[i] for i in r) / s.J_o
    s.y_w_ddot = [(s.P[i] - s.F[i]) / s.M_w[i] for i in r]
    s.Z = [s.y_o, s.v_o, s.th, s.w_th] + [x for i in r for x in (s.y_w[i], s.v_w[i])]
    s.U = [x for i in r for x in (s.a[i], s.a_dot[i])]
    s.Zdot = sp.Matrix([s.v_o, s.y_o_ddot, s.w_th, s.theta_ddot]
                       + [x for i in r for x in (s.v_w[i], s.y_w_ddot[i])])
    return s


def docstring_section(doc: str, title: str) -> str:
    """The section ``title`` of a numpydoc/reST docstring as Markdown (math and literals
    converted), up to its pointer to other code (``:func:``)."""
    import re

    section = doc.split(title)[1].split("\n", 2)[2]          # drop the underline
    section = section.split(":func:")[0].strip()
    text = re.sub(r":math:`([^`]*)`", r"$\1$", section)
    return re.sub(r"``([^`]*)``", r"`\1`", text)


def printed_effects(p, speed_kmh: float = 25.0):
    """One row per printed difference of :mod:`trackmodel.article` (both printed forms): is the
    literal form stable, and how much it changes the hull-acceleration extrema at
    ``speed_kmh`` [km/h] against our model [%]; round-off (below 1e-9) is no effect."""
    import pandas as pd
    from trackmodel import article

    rows = []
    for variant, errata in (("a", article.ERRATA_A), ("b", article.ERRATA_B)):
        for key, what in errata.items():
            e = article.literal_effect(p, variant, [key], speeds_kmh=(speed_kmh,), dt=1e-3).iloc[0]
            stable = "yes" if e.stable else f"no, grows at {e.growth_rate_per_s:.0f} 1/s"
            rows.append({"form": "eqs. 6-14" if variant == "a" else "eqs. 1-3",
                         "difference": what, "stable": stable,
                         "min accel change [%]": e.d_min_pct,
                         "max accel change [%]": e.d_max_pct,
                         "largest deviation / peak": e.max_abs_diff_over_peak})
    effects = pd.DataFrame(rows)
    num = effects.select_dtypes("number").columns
    effects[num] = effects[num].mask(effects[num].abs() < 1e-9, 0.0)
    return effects

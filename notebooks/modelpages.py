"""Figures and the symbolic model of the model pages (derivation, standard inputs, hill, terrain,
frequency), so that those pages read as text (not part of the trackmodel library).

Every function draws data it is given (the pages save the same data as CSV first) and hands the
figure to the book with :func:`booktools.show`; nothing here computes a result that a page
states. Units: SI; g only on the secondary acceleration axis.
"""
from __future__ import annotations

from types import SimpleNamespace

import matplotlib.pyplot as plt
import numpy as np

import booktools as bt

__all__ = ["panels", "mode_drawings", "transmissibility_figure", "spectral_figure",
           "symbolic_model", "docstring_section", "printed_effects", "free_response_facts",
           "variants_table", "contact_sentence", "peaks_table",
           "zoh_figure", "profile_figure"]


def panels(key: str, df, spec: list[dict], shape=(1, 2), figsize=(7.5, 3.2), sharex=False,
           xlabel: str = "time [s]", x: str = "t", suptitle: str | None = None):
    """Line plots of columns of ``df`` on a grid of axes, one ``spec`` entry per axis.

    Each entry: ``lines`` (list of ``(column, label or None[, format dict])``), ``ylabel``, and
    optionally ``g`` (a secondary axis in g), ``limits`` (the article's g limits), ``legend``
    (a location, or a dict of legend keywords). The x label goes on the bottom row.
    """
    fig, axs = plt.subplots(*shape, sharex=sharex, figsize=figsize)
    axs = np.atleast_1d(axs)
    for ax, s in zip(axs.flat, spec):
        for line in s["lines"]:
            col, label, fmt = (*line, {})[:3]
            ax.plot(df[x], df[col], label=label, **fmt)
        if s.get("limits"):
            bt.limit_lines(ax)
        if s.get("g"):
            bt.g_axis(ax)
        ax.set_ylabel(s["ylabel"])
        if s.get("legend"):
            leg = s["legend"]
            ax.legend(**(leg if isinstance(leg, dict) else {"loc": leg}))
    for ax in (axs[-1] if axs.ndim == 2 else (axs if shape[0] == 1 else axs[-1:])):
        ax.set_xlabel(xlabel)
    if suptitle:
        fig.suptitle(suptitle, fontsize=10)
    bt.show(key, fig)


def mode_drawings(key: str, shapes: list[dict], hull0: float = 0.6, wheel0: float = 0.0):
    """One side view per mode shape (:func:`trackmodel.frequency.mode_shape_on_vehicle`): grey
    at rest, blue the hull, orange the wheels, thin lines the suspensions; ``hull0`` and
    ``wheel0`` are the drawing heights of hull and wheels [m]."""
    fig, axs = plt.subplots(len(shapes), 1, figsize=(7, 1.45 * len(shapes)), sharex=True)
    axs = np.atleast_1d(axs)
    for j, (ax, d) in enumerate(zip(axs, shapes)):
        ax.plot(d["hull_x"], [hull0, hull0], color="0.75", lw=4, solid_capstyle="butt")
        ax.plot(d["hull_x"], hull0 + d["hull_y"], color="C0", lw=4, solid_capstyle="butt")
        for xw, wy, ay in zip(d["wheel_x"], d["wheel_y"], d["attach_y"]):
            ax.plot([xw, xw], [hull0 + ay, wheel0 + wy], color="0.4", lw=0.8)
            ax.plot(xw, wheel0, "o", ms=9, mfc="none", mec="0.75")
            ax.plot(xw, wheel0 + wy, "o", ms=9, color="C1")
        ax.axhline(-0.25, color="0.5", lw=0.6)
        ax.set_ylim(-0.3, 0.95)
        ax.set_yticks([])
        ax.set_title(f"mode {j + 1}: {d['label']}, {d['f_n_Hz']:.2f} Hz, zeta = {d['zeta']:.2f}",
                     fontsize=8.5, loc="left")
    axs[-1].set_xlabel("position along the hull, forward positive [m]")
    bt.show(key, fig)


def transmissibility_figure(key: str, tr, speeds_kmh, f_n_Hz):
    """|H| against frequency (columns ``f_Hz``, ``abs_H_<v>kmh``, ``abs_H_in_phase`` of
    ``tr``), dotted lines at the natural frequencies ``f_n_Hz`` [Hz]."""
    fig, ax = plt.subplots(figsize=(7, 3.8))
    ax.loglog(tr.f_Hz, tr.abs_H_in_phase, color="0.5", ls="--",
              label="all stations in phase ($V\\to\\infty$)")
    for v in speeds_kmh:
        ax.loglog(tr.f_Hz, tr[f"abs_H_{v}kmh"], label=f"{v} km/h")
    for fn in f_n_Hz:
        ax.axvline(fn, color="0.6", lw=0.6, ls=":")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("$|H|$: hull acceleration per road height [(m/s²)/m]")
    ax.set_ylim(1e-1, 1e5)
    ax.legend(fontsize=8)
    bt.show(key, fig)


def spectral_figure(key: str, curves, points, lift_label: str | None, v_lift: float,
                    v_top: float = 60.0):
    """RMS acceleration (unweighted, W_k) and absorbed power against speed: the spectral
    ``curves`` as lines, the time-domain ``points`` as markers, grey above ``v_lift`` [km/h]
    (labelled ``lift_label``; none when ``lift_label`` is None)."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8.5, 3.4))
    if lift_label is not None:
        for ax in (a1, a2):
            ax.axvspan(v_lift, v_top, color="0.9", zorder=0, label=lift_label)
    a1.plot(curves.speed_kmh, curves.rms_spectral, color="C0", label="unweighted, spectral")
    a1.plot(curves.speed_kmh, curves.Wk_spectral, color="C1", label="$W_k$, spectral")
    a1.plot(points.speed_kmh, points.rms_time, "o", color="C0", label="unweighted, time domain")
    a1.plot(points.speed_kmh, points.Wk_time, "s", color="C1", label="$W_k$, time domain")
    a2.plot(curves.speed_kmh, curves.absorbed_spectral, color="C2", label="spectral")
    a2.plot(points.speed_kmh, points.absorbed_time, "o", color="C2", label="time domain")
    a2.axhline(6.0, color="crimson", ls="--", lw=0.9, label="NRMM 6 W")
    a1.set_ylabel("RMS hull acceleration [m/s²]")
    a2.set_ylabel("absorbed power [W]")
    for ax in (a1, a2):
        ax.set_xlabel("speed [km/h]")
        ax.legend(fontsize=7.5)
    bt.show(key, fig)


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


def free_response_facts(frame, p) -> dict:
    """The glued values of the initial-condition section of the standard-inputs page, from the
    free response ``frame`` (columns ``y_o``, ``y_w1..y_w5`` [m]) of the set ``p``: the damper
    clause, the overshoots in words, the largest wheel motion and the release height [mm], the
    track/suspension stiffness ratio, the bounce mode's damping ratio and its swing factor
    ``exp(-pi zeta / sqrt(1 - zeta^2))`` and the full model's first swing (fraction of the
    release)."""
    from trackmodel import reporting as rp
    from trackmodel.frequency import mode_table

    y = frame.y_o.to_numpy()
    bounce = mode_table(p).query("label == 'bounce'").zeta
    zb = float(bounce.iloc[0]) if len(bounce) else float("nan")
    first = rp.overshoots(y, band=0.0)
    return {"si_dampers": rp.dampers_clause(p.D),
            "si_settling": rp.settling_text(rp.overshoots(y), float(y[0])),
            "si_wheel_max_mm": 1e3 * float(frame[[f"y_w{i}" for i in range(1, 6)]].abs().max().max()),
            "si_hull_mm": 1e3 * float(y[0]),
            "si_stiffness_ratio": rp.stiffness_ratio_text(p.K_w, p.k),
            "si_bounce_zeta": zb,
            "si_bounce_factor": float(np.exp(-np.pi * zb / np.sqrt(1 - zb ** 2))) if zb < 1 else 0.0,
            "si_first_swing": abs(first[0]) / abs(float(y[0])) if first else 0.0}


def variants_table(models: dict):
    """The four model variants of :func:`trackmodel.pipeline.compare_models` side by side:
    extrema [m/s^2], peak [g], settling time [s], contact switches, summed airborne time [s]."""
    import pandas as pd

    return pd.DataFrame({name: {"min accel [m/s²]": v["hull_accel_min"],
                                "max accel [m/s²]": v["hull_accel_max"],
                                "peak [g]": v["hull_accel_peak_g"],
                                "settling time [s]": v["settling_time"],
                                "switches": v.get("n_switches", 0),
                                "wheels airborne, summed [s]": sum(v.get("airborne_s", [0]))}
                         for name, v in models.items()}).T


def contact_sentence(models: dict, speed_kmh: float) -> str:
    """What the contact model changes at this speed, in words (:mod:`trackmodel.reporting`)."""
    from trackmodel import reporting as rp

    lin, con = models["linear"], models["contact"]
    lift = (f"lets wheels leave the ground ({con['n_switches']} contact switches); "
            if con.get("lift_off") else "keeps every wheel on the ground; ")
    ch = {k: rp.pct_range([rp.pct_diff(con[k], lin[k])])
          for k in ("hull_accel_max", "hull_accel_min", "settling_time")}
    return (f"At {speed_kmh:g} km/h the contact model {lift}its maximum hull acceleration "
            f"differs from the linear model's by {ch['hull_accel_max']}, its minimum by "
            f"{ch['hull_accel_min']} and its settling time by {ch['settling_time']}.")


def peaks_table(rows: dict):
    """Extrema [m/s^2], peak [g] and settling time [s] of several runs' metrics, one row each."""
    import pandas as pd

    return pd.DataFrame({name: {"min accel [m/s²]": m["hull_accel_min"],
                                "max accel [m/s²]": m["hull_accel_max"],
                                "peak [g]": m["hull_accel_peak_g"],
                                "settling time [s]": m["settling_time"]}
                         for name, m in rows.items()}).T


def zoh_figure(key: str, out, z):
    """The exact hull acceleration (``out``: ``t``, ``y_o_ddot``) beside the 10 ms rectangular
    pulses and their difference (``z``: ``t``, ``y_o_ddot_exact``, ``y_o_ddot_pulses_10ms``)."""
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(7, 4.4))
    ax1.plot(out.t, out.y_o_ddot, label="exact")
    ax1.plot(z.t, z.y_o_ddot_pulses_10ms, "--", label="rectangular pulses, 10 ms")
    ax2.plot(z.t, z.y_o_ddot_pulses_10ms - z.y_o_ddot_exact, color="C1")
    ax1.set_ylabel("hull acceleration [m/s²]")
    ax2.set_ylabel("pulses - exact [m/s²]")
    ax2.set_xlabel("time [s]")
    ax1.legend(loc="lower right")
    bt.g_axis(ax1)
    bt.show(key, fig)


def profile_figure(key: str, samples, spline):
    """The terrain's samples (dots) and its cubic spline (line), height against distance [m]."""
    fig, ax = plt.subplots(figsize=(7, 2.8))
    ax.plot(spline.x_m, spline.z_m, label="cubic spline (not-a-knot)")
    ax.plot(samples.x_m, samples.z_m, "k.", ms=4, label="samples")
    ax.set_xlabel("distance travelled $x$ [m]")
    ax.set_ylabel("height $z$ [m]")
    ax.legend()
    bt.show(key, fig)


# ---- errata page ---------
__all__ += ["no_negative_zero", "facts_table", "printed_models_figure"]


def no_negative_zero(df, decimals: int = 5):
    """``df`` with its numeric columns rounded to ``decimals`` and no ``-0`` shown."""
    d = df.copy()
    num = d.select_dtypes("number").columns
    d[num] = d[num].round(decimals) + 0.0
    return d


def facts_table(facts: dict, units: dict | None = None):
    """A dict of checks as a two-column table (``check``, ``result``): booleans as yes/no,
    lists of numbers joined by commas, each with its unit from ``units`` (key -> unit)."""
    import pandas as pd

    units = units or {}

    def word(k, v):
        if isinstance(v, bool):
            return "yes" if v else "no"
        text = ", ".join(f"{x:g}" for x in v) if isinstance(v, (list, tuple)) else f"{v:g}"
        return f"{text} {units[k]}" if k in units else text
    return pd.DataFrame({"check": list(facts),
                         "result": [word(k, v) for k, v in facts.items()]})


def printed_models_figure(key: str, a, b):
    """Left: the printed eqs. (6)-(14) minus the consistent model (``a``: ``t`` [s],
    ``consistent``, ``printed_6_14`` [m/s^2]); right: |hull acceleration| of the printed eqs.
    (1)-(3) and of the consistent model on a log scale (``b``: ``t``, ``consistent``,
    ``printed_1_3``)."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8.5, 3.3))
    a1.plot(a.t, a.printed_6_14 - a.consistent, color="tab:red")
    a1.set_xlabel("time [s]")
    a1.set_ylabel("printed eqs. (6)-(14) minus consistent [m/s²]")
    a1.set_title(f"eqs. (6)-(14); peak |a| = {np.abs(a.consistent).max():.1f} m/s²")
    a2.semilogy(b.t, np.abs(b.printed_1_3), color="tab:red", label="printed eqs. (1)-(3)")
    a2.semilogy(b.t, np.abs(b.consistent), color="k", label="consistent")
    a2.set_ylim(1e-2, None)
    a2.set_xlabel("time [s]")
    a2.set_ylabel("|hull acceleration| [m/s²]")
    a2.set_title("eqs. (1)-(3): unstable")
    a2.legend()
    bt.show(key, fig)


# ---- identification page ---------
__all__ += ["profiles_figure", "fit_figure"]


def profiles_figure(key: str, prof, bounds: dict):
    """The rms residual after refitting (``prof``: ``name``, ``value``, ``rms_pct``) against each
    fixed value as a fraction of its ``bounds`` entry ``(low, high, ...)`` interval."""
    fig, ax = plt.subplots(figsize=(6, 3.2))
    for n, g in prof.groupby("name", sort=False):
        lo, hi = bounds[n][:2]
        ax.plot((g["value"] - lo) / (hi - lo), g["rms_pct"], "o-", label=n)
    ax.set_xlabel("fixed value, as a fraction of its bound interval [-]")
    ax.set_ylabel("rms residual after refitting M_o, K_w [%]")
    ax.legend()
    bt.show(key, fig)


def fit_figure(key: str, data, labels: dict, table, v_lift: float):
    """Hull-acceleration maxima (solid) and minima (dashed) against speed (``data``: columns
    ``speed_kmh`` and ``<key>_min_mps2`` / ``<key>_max_mps2`` for each key of ``labels``, key ->
    legend label), the article's table (``table``: ``speeds_kmh``, ``accel_min``, ``accel_max``)
    as triangles, grey above ``v_lift`` [km/h] (a wheel lifts off)."""
    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    V = data.speed_kmh
    for (k, lab), c in zip(labels.items(), ("tab:blue", "tab:green", "tab:gray")):
        ax.plot(V, data[f"{k}_max_mps2"], color=c, label=f"{lab}: max")
        ax.plot(V, data[f"{k}_min_mps2"], color=c, ls="--", label=f"{lab}: min")
    ax.axvspan(max(v_lift, V.iloc[0]), V.iloc[-1], color="0.9", zorder=0,
               label=f"a wheel lifts (above {v_lift:.2g} km/h): outside the linear model")
    ax.plot(table.speeds_kmh, table.accel_max, "k^", label="Table 1: max")
    ax.plot(table.speeds_kmh, table.accel_min, "kv", label="Table 1: min")
    bt.limit_lines(ax)
    bt.g_axis(ax)
    ax.set_xlabel("speed [km/h]")
    ax.set_ylabel("hull acceleration extremum [m/s²]")
    ax.legend(fontsize=7, loc="center right")
    bt.show(key, fig)

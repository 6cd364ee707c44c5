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


# ---- results, amcp and parameters pages ---------
# The results page's tables and figures read the saved runs of the hill, terrain, validity,
# uncertainty and contact pages; their words come from :mod:`trackmodel.reporting`.

def say_each(**texts):
    """Glue each sentence part as Markdown for the page's ``{glue:md}`key` `` roles.

    Parameters
    ----------
    **texts : str
        ``key=text`` pairs, each glued under its key (:func:`booktools.say`).
    """
    for key, text in texts.items():
        bt.say(key, text)


def build_runs(generated, build: dict):
    """The saved hill, terrain and uncertainty runs, each checked to belong to the build's set.

    Parameters
    ----------
    generated : str or Path
        The folder holding the runs (``<generated>/<notebook>/<tag>/metrics.json``).
    build : dict
        :func:`booktools.build_params` of this build; each run's ``build_params`` digest must
        equal its ``digest``.

    Returns
    -------
    tuple
        ``(hill_runs, terrain_runs, uq)``: two lists of run metrics sorted by speed, and the
        uncertainty page's metrics.
    """
    hill_runs, terrain_runs = (bt.load_runs(generated, kind) for kind in ("hill", "terrain"))
    uq = bt.load_runs(generated, "uncertainty")[0]          # Monte Carlo over the priors
    for r in hill_runs + terrain_runs + [uq]:
        assert r["build_params"]["digest"] == build["digest"], (r["_tag"], r["build_params"])
    return hill_runs, terrain_runs, uq


def lifted_speeds(hill_runs) -> list:
    """Speeds of the hill runs whose contact check finds a wheel lifting off.

    Parameters
    ----------
    hill_runs : list of dict
        The hill runs' metrics.

    Returns
    -------
    list of float
        Their speeds [km/h].
    """
    return [r["speed_kmh"] for r in hill_runs if r["contact"]["lift_off"]]


def table1_words(t1, uq: dict, hill_runs, this: str) -> dict:
    """The glued parts of the paragraph under Table 1.

    Parameters
    ----------
    t1 : pandas.DataFrame
        :func:`trackmodel.reporting.compare_printed` of the hill runs against Table 1.
    uq : dict
        The uncertainty page's metrics (``quantiles``, ``n_samples``).
    hill_runs : list of dict
        The hill runs' metrics.
    this : str
        The build's set in prose (:func:`trackmodel.reporting.build_set_words`).

    Returns
    -------
    dict
        Text by glue key (``t1_lift``, ``t1_max``, ``t1_umax``, ...).
    """
    from trackmodel import reporting as rp

    lifted, qq = lifted_speeds(hill_runs), uq["quantiles"]
    return dict(t1_lift=rp.runs_lift_text(lifted, [r["speed_kmh"] for r in hill_runs]),
                t1_lift_so=rp.lift_validity_clause(bool(lifted)), t1_this=this,
                t1_max=rp.size_word(rp.diffs_of(t1, "max")),
                t1_min=rp.size_word(rp.diffs_of(t1, "min")),
                t1_set=rp.size_word(rp.diffs_of(t1, "settling"), words=("shorter", "longer")),
                uq_n=str(uq["n_samples"]), t1_umax=rp.interval_pct_range(t1, qq, "max"),
                t1_umin=rp.interval_pct_range(t1, qq, "min"))


def table2_words(t2, printed: dict, terrain_runs) -> dict:
    """The glued parts of the sentence under Table 2: the size of the gaps and the printed
    columns without a run.

    Parameters
    ----------
    t2 : pandas.DataFrame
        :func:`trackmodel.reporting.compare_printed` of the terrain runs against Table 2.
    printed : dict
        The article's Table 2 by speed [km/h].
    terrain_runs : list of dict
        The terrain runs' metrics.

    Returns
    -------
    dict
        Text by glue key (``t2_size``, ``t2_gaps``).
    """
    import pandas as pd
    from trackmodel import reporting as rp

    ran = [r["speed_kmh"] for r in terrain_runs]
    acc = pd.concat([rp.diffs_of(t2, "min"), rp.diffs_of(t2, "max")])
    return dict(t2_size=rp.size_word(acc), t2_gaps=rp.unmatched_columns_text(
        [v for v in printed if v not in set(ran)], [v for v in ran if v not in printed]))


def terrain_accel_frame(terrain_runs):
    """The hull acceleration of every terrain run against time, read from its saved figure data.

    Parameters
    ----------
    terrain_runs : list of dict
        The terrain runs' metrics (``_dir``: the run folder holding ``fig_outputs.csv``).

    Returns
    -------
    pandas.DataFrame
        Column ``t`` [s] and one column ``y_o_ddot_<v>kmh`` [m/s^2] per speed.
    """
    import pandas as pd

    curves = {r["speed_kmh"]: pd.read_csv(r["_dir"] / "fig_outputs.csv").set_index("t")["y_o_ddot"]
              for r in terrain_runs}
    return pd.DataFrame({f"y_o_ddot_{v:g}kmh": c for v, c in curves.items()}).reset_index()


def terrain_accel_figure(key: str, acc):
    """One panel per terrain speed, the fastest at the top (the article's Fig. 15 order).

    Parameters
    ----------
    key : str
        The glue key of the figure.
    acc : pandas.DataFrame
        :func:`terrain_accel_frame`.
    """
    cols = sorted(acc.columns[1:], key=lambda c: float(c[len("y_o_ddot_"):-len("kmh")]))
    fig, axs = plt.subplots(len(cols), 1, sharex=True, figsize=(7, 1.5 + 1.3 * len(cols)))
    axs = np.atleast_1d(axs)
    for ax, col in zip(axs[::-1], cols):
        ax.plot(acc["t"], acc[col], lw=1)
        ax.set_ylabel(f"{col[len('y_o_ddot_'):-len('kmh')]} km/h\n[m/s²]")
    axs[-1].set_xlabel("time [s]")
    axs[0].set_title("hull vertical acceleration on the irregular terrain")
    bt.show(key, fig)


def article_table3() -> dict:
    """The article's Table 3 by model and speed.

    Returns
    -------
    dict
        ``{model: {speed [mph]: (min, max) [m/s^2]}}`` for ``'TOSAN'`` and ``'AMCP'``.
    """
    from trackmodel.article import TABLE3 as T3

    return {"TOSAN": {v: (lo, hi) for v, lo, hi in zip(T3.speeds_mph, T3.tosan_min, T3.tosan_max)},
            "AMCP": {v: (lo, hi) for v, lo, hi in zip(T3.speeds_mph, T3.amcp_min, T3.amcp_max)}}


def table3_ours(params):
    """Table 3 rebuilt with our linear model and our AMCP-style model over the hill at 5 and
    15 mph.

    Parameters
    ----------
    params : VehicleParams or str
        The build's set.

    Returns
    -------
    pandas.DataFrame
        Indexed by model, speed and quantity: ``article`` and ``ours`` [m/s^2] and their
        ``difference [%]``.
    """
    import pandas as pd
    from trackmodel import reporting as rp
    from trackmodel.article import TABLE3 as T3, amcp
    from trackmodel.pipeline import run_case

    printed, rows = article_table3(), []
    for mph, kmh in zip(T3.speeds_mph, T3.speeds_kmh):
        models = {"TOSAN": run_case("hill", kmh, params).metrics,
                  "AMCP": amcp.run_case("hill", speed_kmh=kmh, params=params).metrics}
        for model, m in models.items():
            for q, key, a in zip(("min", "max"), ("hull_accel_min", "hull_accel_max"),
                                 printed[model][mph]):
                rows.append({"model": model, "speed": f"{mph:g} mph",
                             "quantity": f"{q} accel. [m/s²]", "article": a, "ours": m[key],
                             "difference [%]": rp.pct_diff(m[key], a)})
    return pd.DataFrame(rows).set_index(["model", "speed", "quantity"])


def model_gaps(t3) -> dict:
    """|AMCP - TOSAN| / |TOSAN| from the article's printed extrema and from our two models.

    Parameters
    ----------
    t3 : pandas.DataFrame
        :func:`table3_ours`.

    Returns
    -------
    dict
        :func:`trackmodel.reporting.model_gap` [%] as text (3 significant digits) by source.
    """
    from trackmodel import reporting as rp
    from trackmodel.article import TABLE3 as T3

    def ours(model, mph):
        return tuple(t3.loc[(model, f"{mph:g} mph", f"{q} accel. [m/s²]"), "ours"]
                     for q in ("min", "max"))

    mine = {model: {mph: ours(model, mph) for mph in T3.speeds_mph} for model in ("TOSAN", "AMCP")}
    return {src: rp.model_gap(d, T3.speeds_mph).map("{:.3g}".format)
            for src, d in (("article (its printed numbers)", article_table3()),
                           ("this book (our two models)", mine))}


def gap_values(gap_text: dict):
    """The gaps of :func:`model_gaps` as numbers.

    Parameters
    ----------
    gap_text : dict
        :func:`model_gaps`.

    Returns
    -------
    tuple of numpy.ndarray
        ``(article's, ours)`` [%].
    """
    return tuple(gap_text[k].astype(float).values
                 for k in ("article (its printed numbers)", "this book (our two models)"))


def critical_speeds(p):
    """The linear model's critical speeds of a set on the hill and the terrain at each limit,
    over the search of :data:`trackmodel.design.RESULTS_SEARCH` (the design map's too).

    Parameters
    ----------
    p : VehicleParams
        The build's set.

    Returns
    -------
    tuple
        ``(crit, found, sweep)``: strict-JSON records by ``'<road>_<limit>g'``; the
        :class:`trackmodel.censored.Censored` speeds [km/h] by ``(road, limit [g])``; the
        sweep's peak [g] against speed [km/h] (columns ``speed_kmh``, ``hill_peak_g``,
        ``terrain_peak_g``).
    """
    import pandas as pd
    from trackmodel.design import RESULTS_SEARCH
    from trackmodel.metrics import critical_speed
    from trackmodel.pipeline import make_road

    crit, found, sweeps = {}, {}, {}
    for kind in ("hill", "terrain"):
        road = make_road(kind)
        for lim in bt.LIMITS_G:
            cs = critical_speed(p, road, lim * bt.G, **RESULTS_SEARCH)
            crit[f"{kind}_{lim:g}g"] = cs.to_dict()          # strict JSON: value, bound, censored
            found[(kind, lim)] = cs.outcome_kmh
            sweeps[kind] = (cs.sweep_speed_mps * 3.6, cs.sweep_peak / bt.G)
    sweep = pd.DataFrame({"speed_kmh": sweeps["hill"][0], "hill_peak_g": sweeps["hill"][1],
                          "terrain_peak_g": sweeps["terrain"][1]})
    return crit, found, sweep


def _uq_key(lim: float) -> str:
    return f"critical_speed_{lim:g}g_kmh".replace(".", "p")


def critical_speed_table(found: dict, qq: dict):
    """Each critical speed beside its interval over the priors and the article's suggestion.

    Parameters
    ----------
    found : dict
        :func:`critical_speeds`' Censored speeds [km/h] by ``(road, limit [g])``.
    qq : dict
        The uncertainty page's quantiles (hill only).

    Returns
    -------
    pandas.DataFrame
        Indexed by input and limit: ours, its 5-95 % interval [km/h], the article's range.
    """
    import pandas as pd
    from trackmodel import article
    from trackmodel import reporting as rp

    claims = {kind: "{:g}-{:g} km/h".format(*article.CRITICAL_SPEED_CLAIMS[f"{kind}_range_kmh"])
              for kind in ("hill", "terrain")}
    rows = [{"input": kind, "limit": f"{lim:g} g", "ours": rp.censored_text(c),
             "ours, 5-95 % over the priors [km/h]": rp.uq_brackets(
                 qq.get(_uq_key(lim)) if kind == "hill" else None),
             "article's suggestion": claims[kind]} for (kind, lim), c in found.items()]
    return pd.DataFrame(rows).set_index(["input", "limit"])


def peak_vs_speed_figure(key: str, sw, hill_runs, lift: dict):
    """Peak hull acceleration against speed, with the runs, Table 1, the limits, the article's
    bands and the lift-off onsets found within the speeds searched.

    Parameters
    ----------
    key : str
        The glue key of the figure.
    sw : pandas.DataFrame
        :func:`critical_speeds`' sweep (speed [km/h], peaks [g]).
    hill_runs : list of dict
        The hill runs' metrics.
    lift : dict
        Censored lift-off speeds [km/h] by road (``'hill'``, ``'terrain'``).
    """
    from trackmodel import article
    from trackmodel import reporting as rp

    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.plot(sw.speed_kmh, sw.hill_peak_g, "o-", ms=3, label="hill (sweep)")
    ax.plot(sw.speed_kmh, sw.terrain_peak_g, "s-", ms=3, label="terrain (sweep)")
    ax.plot([r["speed_kmh"] for r in hill_runs], [r["hull_accel_peak_g"] for r in hill_runs],
            "k^", label="hill runs of this book")
    ax.plot(list(article.TABLE1.by_speed()), article.TABLE1.peak_abs / bt.G, "rx", ms=8,
            label="article, Table 1")
    for lim, ls in zip(bt.LIMITS_G, ("--", ":")):
        ax.axhline(lim, color="crimson", ls=ls, lw=0.9)
        ax.text(sw.speed_kmh.iloc[-1], lim, f"{lim:g} g", va="bottom", ha="right", color="crimson")
    for (kind, c), colour, y in zip(lift.items(), ("C0", "C1"), (0.97, 0.90)):
        ax.axvspan(*article.CRITICAL_SPEED_CLAIMS[f"{kind}_range_kmh"], color=colour, alpha=0.12,
                   label=f"article's claim, {kind}")
        if c.flag != "above":                        # a wheel lifts within the speeds searched
            ax.axvline(c.bound_or_value, color=colour, lw=0.8)
            ax.annotate(f"wheel lifts {rp.lift_off_on_text(kind, c)}", (c.bound_or_value, y),
                        xycoords=("data", "axes fraction"), fontsize=7, color=colour,
                        ha="left", va="top", xytext=(3, 0), textcoords="offset points")
    ax.set_xlabel("vehicle speed [km/h]")
    ax.set_ylabel("peak |hull acceleration| [g]")
    ax.legend(fontsize=7.5, loc="center right")
    bt.show(key, fig)


def critical_words(this: str, found: dict, lift: dict, uq: dict) -> dict:
    """The glued parts of the critical-speed paragraph.

    Parameters
    ----------
    this : str
        The build's set in prose.
    found : dict
        :func:`critical_speeds`' Censored speeds [km/h] by ``(road, limit [g])``.
    lift : dict
        Censored lift-off speeds [km/h] by road.
    uq : dict
        The uncertainty page's metrics.

    Returns
    -------
    dict
        Text by glue key (``crit_hill_3p2``, ``lift_where``, ``uq_crit_4``, ...).
    """
    from trackmodel import reporting as rp

    qq = uq["quantiles"]
    return dict(crit_this=this, **{f"crit_{k}_{lim:g}".replace(".", "p"): rp.reached_text(c)
                                   for (k, lim), c in found.items()},
                lift_where="; ".join(rp.lift_off_on_text(k, c) for k, c in lift.items()),
                lift_so=rp.lift_numbers_clause(any(c.flag != "above" for c in lift.values())),
                uq_crit_3p2=rp.uq_interval_text(qq.get("critical_speed_3p2g_kmh")),
                uq_crit_4=rp.uq_interval_text(qq.get("critical_speed_4g_kmh")),
                uq_lift=rp.uq_interval_text(qq.get("lift_off_kmh"),
                                            floor=uq["lift_off_grid_min_kmh"]))


def both_models_table(hill_runs, terrain_runs):
    """Every hill and terrain run's model variants side by side.

    Parameters
    ----------
    hill_runs, terrain_runs : list of dict
        The runs' metrics (``models``: each variant's metrics).

    Returns
    -------
    pandas.DataFrame
        One row per input, speed [km/h] and model: extrema [m/s^2], settling time [s] and the
        maximum against the article's Table 1 or 2 [%].
    """
    import pandas as pd
    from trackmodel import article
    from trackmodel import reporting as rp

    rows = []
    for kind, runs, printed in (("hill", hill_runs, article.TABLE1.by_speed()),
                                ("terrain", terrain_runs, article.TABLE2.by_speed())):
        for r in runs:
            art = printed.get(r["speed_kmh"], {})
            for name, v in r["models"].items():
                rows.append({"input": kind, "speed [km/h]": r["speed_kmh"], "model": name,
                             "min accel [m/s²]": v["hull_accel_min"],
                             "max accel [m/s²]": v["hull_accel_max"],
                             "settling time [s]": v["settling_time"],
                             "max vs article [%]": rp.pct_diff(v["hull_accel_max"],
                                                               art.get("hull_accel_max"))})
    return pd.DataFrame(rows)


def contact_critical(generated) -> dict:
    """The contact page's saved critical speeds, read back as censored values.

    Parameters
    ----------
    generated : str or Path
        The folder holding the runs.

    Returns
    -------
    dict
        :class:`trackmodel.censored.Censored` speeds [km/h] by ``(model, road, limit [g])``.
    """
    import pandas as pd
    from trackmodel.censored import Censored

    run = bt.load_runs(generated, "contact")[0]
    saved, cs = run["critical_speed_kmh"], pd.DataFrame(run["critical_speeds"])
    return {(m, rd, lg): Censored.from_json(saved[f"{rd}_{m}_{lg:g}g_kmh"])
            for m, rd, lg in zip(cs["model"], cs["road"], cs["limit_g"])}


def contact_critical_table(ccrit: dict, uq: dict):
    """The contact page's critical speeds by model and road, each beside its interval over the
    priors where the uncertainty page computed one.

    Parameters
    ----------
    ccrit : dict
        :func:`contact_critical`.
    uq : dict
        The uncertainty page's metrics (``quantiles``; ``contact``: the contact model's).

    Returns
    -------
    pandas.DataFrame
        Indexed by model and road, two columns per limit.
    """
    import pandas as pd
    from trackmodel import reporting as rp

    own = {("linear", "point"): uq["quantiles"], ("contact", "point"): uq["contact"]["quantiles"]}
    rows = []
    for (m, rd) in dict.fromkeys((m, rd) for m, rd, _ in ccrit):
        row = {"model": m, "road": rd}
        for lg in bt.LIMITS_G:
            row[f"{lg:g} g"] = rp.censored_text(ccrit[(m, rd, lg)])
            row[f"{lg:g} g, 5-95 % over the priors"] = rp.uq_brackets(
                own.get((m, rd), {}).get(_uq_key(lg)))
        rows.append(row)
    return pd.DataFrame(rows).set_index(["model", "road"])


def contact_words(both, ccrit: dict, uq: dict, this: str) -> dict:
    """The glued parts of the paragraph on the contact model.

    Parameters
    ----------
    both : pandas.DataFrame
        :func:`both_models_table`.
    ccrit : dict
        :func:`contact_critical`.
    uq : dict
        The uncertainty page's metrics.
    this : str
        The build's set in prose.

    Returns
    -------
    dict
        Text by glue key (``ch_max``, ``c32_contact_point``, ``claim_point``, ...).
    """
    from trackmodel import article
    from trackmodel import reporting as rp

    hill_both = both[both["input"] == "hill"].set_index(["speed [km/h]", "model"])
    c32 = {k: ccrit[k + (3.2,)] for k in (("linear", "point"), ("contact", "point"),
                                          ("contact", "envelope"))}
    claim_v = article.CRITICAL_SPEED_CLAIMS["hill_safe_at_3p2g_kmh"]     # 25 km/h at 3.2 g
    uqc = uq["contact"]       # the contact model over the first draws of the priors
    return dict(
        ch_max=rp.change_range(hill_both, "max accel [m/s²]", "contact"),
        ch_min=rp.change_range(hill_both, "min accel [m/s²]", "contact"),
        ch_set=rp.change_range(hill_both, "settling time [s]", "contact"),
        ch_env=rp.change_range(hill_both, "max accel [m/s²]", "linear, wheel envelope"),
        **{f"c32_{m}_{rd}": rp.reached_text(c) for (m, rd), c in c32.items()},
        claim_v=f"{claim_v:g}", n_contact=str(uqc.get("n_critical", uqc["n_samples"])),
        claim_point=rp.safe_claim_text(
            c32[("contact", "point")], claim_v, this, uqc["quantiles"].get("critical_speed_3p2g_kmh"),
            over="over the priors (the contact model's own interval)"),
        uq_moves=rp.pct_range(uqc["change_pct"]["critical_speed_3p2g_kmh"].values()),
        claim_env=rp.safe_claim_text(c32[("contact", "envelope")], claim_v, this),
        road_matters=rp.road_matters_text(c32[("contact", "envelope")], c32[("contact", "point")],
                                          c32[("linear", "point")]))


def survival_checks(hill_runs, terrain_runs) -> dict:
    """The article's qualitative findings checked on the runs.

    Parameters
    ----------
    hill_runs, terrain_runs : list of dict
        The runs' metrics.

    Returns
    -------
    dict
        ``{finding: holds}``: trends with speed over the hill (linear and contact model) and
        the 4 g bound.
    """
    from trackmodel import reporting as rp

    con_peaks = [r["models"]["contact"]["hull_accel_peak_g"] for r in hill_runs]
    con_settle = [r["models"]["contact"]["settling_time"] for r in hill_runs]
    steps = {k: rp.steps_along(hill_runs, k) for k in ("hull_accel_peak_g", "settling_time")}
    return {
        "hill: peak acceleration grows with speed": bool(np.all(steps["hull_accel_peak_g"] > 0)),
        "hill: settling time falls with speed": bool(np.all(steps["settling_time"] < 0)),
        "hill: below 4 g at every run": all(r["hull_accel_peak_g"] < 4 for r in hill_runs),
        "terrain: below 4 g at every run": all(r["hull_accel_peak_g"] < 4 for r in terrain_runs),
        "hill, contact model: peak grows with speed": bool(np.all(np.diff(con_peaks) > 0)),
        "hill, contact model: settling time falls with speed": bool(np.all(np.diff(con_settle) < 0)),
        "hill, contact model: below 4 g at every run": bool(max(con_peaks) < 4),
    }


def survival_words(checks: dict, hill_runs, terrain_runs, uq: dict) -> dict:
    """The glued parts of the paragraph on what survives.

    Parameters
    ----------
    checks : dict
        :func:`survival_checks`.
    hill_runs, terrain_runs : list of dict
        The runs' metrics.
    uq : dict
        The uncertainty page's metrics (``frac_above_4g_at_40kmh``).

    Returns
    -------
    dict
        Text by glue key (``sv_grows``, ``sv_4g``, ``sv_over``, ...).
    """
    from trackmodel import reporting as rp

    peaks = {k: {r["speed_kmh"]: r["hull_accel_peak_g"] for r in runs}
             for k, runs in (("hill", hill_runs), ("terrain", terrain_runs))}
    f4 = uq["frac_above_4g_at_40kmh"]
    return dict(
        sv_grows=rp.holds_word(checks["hill: peak acceleration grows with speed"]),
        sv_falls=rp.holds_word(checks["hill: settling time falls with speed"]),
        sv_contact=rp.contact_trends_text(checks["hill, contact model: peak grows with speed"],
                                          checks["hill, contact model: settling time falls with speed"]),
        sv_4g=rp.holds_word(checks["hill: below 4 g at every run"]
                            and checks["terrain: below 4 g at every run"]),
        sv_hill=rp.limit_word(peaks["hill"], 4.0), sv_terrain=rp.limit_word(peaks["terrain"], 4.0),
        sv_pct=f"{100 * f4:.0f} %", sv_over=rp.priors_4g_clause(f4))


def identified_table():
    """The ``identified`` set over the hill it was fitted on: Table 1 (the fit) and Table 3's
    TOSAN row (held out).

    Returns
    -------
    pandas.DataFrame
        Indexed by comparison, speed and quantity: the article's and the set's extrema
        [m/s^2] and their difference [%].
    """
    import pandas as pd
    from trackmodel import article
    from trackmodel import reporting as rp
    from trackmodel.article.identify import fitted_hill_kw
    from trackmodel.pipeline import run_case

    hill_kw, t1, tosan = fitted_hill_kw("identified"), article.TABLE1.by_speed(), article_table3()["TOSAN"]
    cases = ([("Table 1 (fitted)", v, f"{v:g} km/h", (t1[v]["hull_accel_min"], t1[v]["hull_accel_max"]))
              for v in t1]
             + [("Table 3 TOSAN (held out)", kmh, f"{mph:g} mph", tosan[mph])
                for mph, kmh in zip(article.TABLE3.speeds_mph, article.TABLE3.speeds_kmh)])
    rows = []
    for label, v, where, art in cases:
        m = run_case("hill", v, "identified", hill_kw=hill_kw).metrics
        for q, key, a in zip(("min", "max"), ("hull_accel_min", "hull_accel_max"), art):
            rows.append({"comparison": label, "speed": where, "quantity": f"{q} accel. [m/s²]",
                         "article": a, "identified set": m[key],
                         "difference [%]": rp.pct_diff(m[key], a)})
    return pd.DataFrame(rows).set_index(["comparison", "speed", "quantity"])


def scorecard_evidence(this, t1, ti, uq, gaps, found, lift) -> dict:
    """What the reference build's scorecard verdicts are computed from.

    Parameters
    ----------
    this : str
        The build's set in prose.
    t1 : pandas.DataFrame
        Table 1 (:func:`trackmodel.reporting.compare_printed`).
    ti : pandas.DataFrame
        :func:`identified_table`.
    uq : dict
        The uncertainty page's metrics.
    gaps : tuple of numpy.ndarray
        :func:`gap_values` [%].
    found : dict
        :func:`critical_speeds`' Censored speeds [km/h].
    lift : dict
        Censored lift-off speeds [km/h] by road.

    Returns
    -------
    dict
        The evidence :func:`trackmodel.reporting.scorecard_rows` reads.
    """
    from trackmodel import article
    from trackmodel import reporting as rp

    qq = uq["quantiles"]
    over = {k: rp.interval_pcts(t1, qq, k) for k in ("max", "min")}
    return dict(who=this, d_max=rp.diffs_of(t1, "max"), d_min=rp.diffs_of(t1, "min"),
                d_set=rp.diffs_of(t1, "settling"), fit=ti.xs("Table 1 (fitted)")["difference [%]"],
                held=ti.xs("Table 3 TOSAN (held out)")["difference [%]"], over=over,
                over_verdict={k: rp.interval_reproduced(t1, qq, k) for k in over},
                gap_art=gaps[0], gap_ours=gaps[1],
                claim_kmh=article.CRITICAL_SPEED_CLAIMS["hill_safe_at_3p2g_kmh"],
                table_crit=article.table_critical_speed(3.2 * bt.G), crit=found[("hill", 3.2)],
                q_crit=qq["critical_speed_3p2g_kmh"], n_samples=uq["n_samples"],
                terrain_crit=found[("terrain", 3.2)], lift=lift["hill"],
                q_lift=qq["lift_off_kmh"], lift_floor=uq["lift_off_grid_min_kmh"],
                slowest_kmh=min(article.TABLE1.by_speed()))


def beside_reference(p, name: str, hill_runs, found: dict) -> str:
    """The scorecard of another vehicle: its parameter differences from the reference set and
    the headline numbers of both.

    Parameters
    ----------
    p : VehicleParams
        The build's set.
    name : str
        Its name.
    hill_runs : list of dict
        The build's hill runs (the reference set is run at their speeds).
    found : dict
        :func:`critical_speeds`' Censored speeds [km/h] of the build's set.

    Returns
    -------
    str
        Markdown (:func:`trackmodel.reporting.scorecard_markdown`).
    """
    from trackmodel import reporting as rp
    from trackmodel.design import RESULTS_SEARCH
    from trackmodel.metrics import critical_speed
    from trackmodel.params import UNITS, reference_params
    from trackmodel.pipeline import make_road, run_case

    ref = reference_params()
    diffs = rp.parameter_differences(p.to_dict(include_optional=True),
                                     ref.to_dict(include_optional=True), UNITS)
    ours = {r["speed_kmh"]: r for r in hill_runs}
    theirs = {v: run_case("hill", v, ref).metrics for v in ours}
    head = [(f"Table 1, {q} hull acceleration at {v:g} km/h [m/s²]", f"{ours[v][k]:.2f}",
             f"{theirs[v][k]:.2f}") for v in ours
            for q, k in (("min", "hull_accel_min"), ("max", "hull_accel_max"))]
    for lim in bt.LIMITS_G:
        c = critical_speed(ref, make_road("hill"), lim * bt.G, **RESULTS_SEARCH)
        head.append((f"critical speed over the hill at {lim:g} g",
                     rp.censored_text(found[("hill", lim)]), rp.censored_text(c.outcome_kmh)))
    return rp.scorecard_markdown(name=name, differences=diffs, headline=head)


# The AMCP page: the AMCP-style model against TOSAN (trackmodel.article.amcp).

def amcp_vehicle(params):
    """The AMCP page's vehicle and hill.

    Parameters
    ----------
    params : str or Path
        The build's set (a shipped name or a parameter file).

    Returns
    -------
    tuple
        ``(veh, road, build, article)``: the ``identified`` set on the hill it was fitted on
        for the article's own vehicle (the reference set's values), otherwise the build's set
        on the book's hill; the build's set; whether it is the article's vehicle.
    """
    from trackmodel.article.identify import identified_hill
    from trackmodel.inputs import hill
    from trackmodel.params import load_params, reference_params

    build = load_params(params)
    article = build.digest() == reference_params().digest()
    veh, road = (load_params("identified"), identified_hill()) if article else (build, hill())
    return veh, road, build, article


def _amcp_three(tosan, runs, v: float, name: str, case: int) -> tuple:
    """TOSAN's ``name`` (case ``case``) and the AMCP model's, gravity corrected and twice, at
    speed ``v`` [km/h]."""
    return (tosan[name][case], runs[(v, "correct")][name][0], runs[(v, "double")][name][0])


def _amcp_lines(ax, t, three, labels):
    for y, label, fmt in zip(three, labels, (dict(color="k", lw=2.2),
                                             dict(color="tab:orange", lw=1.0, ls="--"),
                                             dict(color="tab:blue", lw=1.0))):
        ax.plot(t, y, label=label, **fmt)


def amcp_accel_frame(tosan, runs, speeds_kmh):
    """The hull acceleration of TOSAN and of the AMCP-style model (gravity corrected, counted
    twice) against time at the first two speeds.

    Parameters
    ----------
    tosan : Response
        TOSAN's response of :func:`trackmodel.article.amcp.compare_models` (one case a speed).
    runs : dict
        The AMCP-style model's responses by ``(speed [km/h], gravity variant)``.
    speeds_kmh : sequence of float
        The two speeds [km/h] (TOSAN's cases 0 and 1).

    Returns
    -------
    pandas.DataFrame
        Column ``t`` [s] and, per speed, ``tosan_<v>``, ``amcp_<v>``, ``amcp_double_g_<v>``
        [m/s^2].
    """
    import pandas as pd

    data = {"t": tosan.t}
    for c, v in enumerate(speeds_kmh):
        tag = f"{v:.2f}".replace(".", "p")
        yt, yc, yw = _amcp_three(tosan, runs, v, "y_o_ddot", c)
        data.update({f"tosan_{tag}": yt, f"amcp_{tag}": yc, f"amcp_double_g_{tag}": yw})
    return pd.DataFrame(data)


def amcp_accel_figure(key: str, data, speeds_kmh):
    """Two panels of :func:`amcp_accel_frame`, one per speed, the first 3 s.

    Parameters
    ----------
    key : str
        The glue key of the figure.
    data : pandas.DataFrame
        :func:`amcp_accel_frame`.
    speeds_kmh : sequence of float
        Its two speeds [km/h].
    """
    from trackmodel.article import MPH

    fig, axes = plt.subplots(1, 2, figsize=(8, 3.4), sharey=True)
    labels = ("TOSAN (linear)", "AMCP, gravity corrected", "AMCP, gravity added twice")
    for ax, v in zip(axes, speeds_kmh):
        tag = f"{v:.2f}".replace(".", "p")
        _amcp_lines(ax, data.t, [data[f"{m}_{tag}"] for m in ("tosan", "amcp", "amcp_double_g")],
                    labels)
        ax.set_title(f"{v / MPH:g} mph ({v:.2f} km/h)")
        ax.set_xlabel("time after station 1 meets the hill [s]")
        ax.set_xlim(0, 3)
    axes[0].set_ylabel("hull vertical acceleration [m/s²]")
    axes[1].legend(loc="lower right")
    bt.show(key, fig)


def amcp_six_frame(tosan, runs, v: float):
    """The six hull outputs of TOSAN (case 1) and of the AMCP-style model at one speed.

    Parameters
    ----------
    tosan : Response
        TOSAN's response of :func:`trackmodel.article.amcp.compare_models`.
    runs : dict
        The AMCP-style model's responses by ``(speed [km/h], gravity variant)``.
    v : float
        The speed [km/h] (TOSAN's case 1).

    Returns
    -------
    pandas.DataFrame
        Column ``t`` [s] and ``tosan_<output>``, ``amcp_<output>``, ``amcp_double_g_<output>``
        for each of :data:`trackmodel.article.amcp.SIX_OUTPUTS` (SI units).
    """
    import pandas as pd
    from trackmodel.article import amcp

    data = {"t": tosan.t}
    for name in amcp.SIX_OUTPUTS:
        yt, yc, yw = _amcp_three(tosan, runs, v, name, 1)
        data.update({f"tosan_{name}": yt, f"amcp_{name}": yc, f"amcp_double_g_{name}": yw})
    return pd.DataFrame(data)


def amcp_six_figure(key: str, data):
    """Six panels of :func:`amcp_six_frame`, one per output, the first 3 s.

    Parameters
    ----------
    key : str
        The glue key of the figure.
    data : pandas.DataFrame
        :func:`amcp_six_frame`.
    """
    from trackmodel.article import amcp
    from trackmodel.model import OUTPUT_UNITS

    fig, axes = plt.subplots(2, 3, figsize=(9, 4.8), sharex=True)
    for ax, name in zip(axes.ravel(), amcp.SIX_OUTPUTS):
        _amcp_lines(ax, data.t, [data[f"{m}_{name}"] for m in ("tosan", "amcp", "amcp_double_g")],
                    ("TOSAN", "AMCP corrected", "AMCP, gravity twice"))
        ax.set_ylabel(f"{name} [{OUTPUT_UNITS[name]}]")
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    axes[0, 0].set_xlim(0, 3)
    axes[0, 0].legend(fontsize=7)
    bt.show(key, fig)


def amcp_wide_table(cmp):
    """The extremum and history gaps of :func:`trackmodel.article.amcp.compare_models`, wide.

    Parameters
    ----------
    cmp : pandas.DataFrame
        :func:`trackmodel.article.amcp.compare_models`' table.

    Returns
    -------
    pandas.DataFrame
        One row per speed [km/h] and output, one column per gravity variant and quantity
        (``d_min_pct``, ``d_max_pct`` [%], ``max_abs_diff_over_peak``), no ``-0``.
    """
    from trackmodel.article import amcp

    wide = cmp.assign(speed_kmh=cmp.speed_kmh.round(2)).pivot_table(
        index=["speed_kmh", "output"], columns="gravity",
        values=["d_min_pct", "d_max_pct", "max_abs_diff_over_peak"])
    wide.columns = [f"{'corrected' if g == 'correct' else 'gravity twice'}: {v}"
                    for v, g in wide.columns]
    order = {n: i for i, n in enumerate(amcp.SIX_OUTPUTS)}
    wide = wide.reset_index().sort_values(["speed_kmh", "output"], key=lambda c: c.map(order)
                                          if c.name == "output" else c)
    num = sorted(wide.columns[2:])
    wide[num] = wide[num].round(5) + 0.0          # no "-0"
    return wide[["speed_kmh", "output"] + num]


def _gap(rows) -> tuple[float, float]:
    """The largest extremum gap [%] and the largest history gap (over the peak) of ``rows``."""
    return (float(rows[["d_min_pct", "d_max_pct"]].abs().max().max()),
            float(rows["max_abs_diff_over_peak"].max()))


def amcp_gaps(cmp, tosan, veh) -> dict:
    """How close the corrected AMCP-style model is to TOSAN, and the vehicle's layout.

    Parameters
    ----------
    cmp : pandas.DataFrame
        :func:`trackmodel.article.amcp.compare_models`' table.
    tosan : Response
        TOSAN's response.
    veh : VehicleParams
        The set run.

    Returns
    -------
    dict
        ``peak_gap`` [%] and ``history_gap`` of the hull acceleration, ``pitch_gap`` [%] of the
        pitch outputs, ``symmetric`` (stations mirrored about the centroid, one stiffness),
        TOSAN's largest pitch ``theta_max`` [rad] and, with gravity counted twice,
        ``double_gap`` [%].
    """
    good = cmp[cmp.gravity == "correct"]
    peak_gap, history_gap = _gap(good[good.output == "y_o_ddot"])
    pitch = good[good.output.isin(["theta", "theta_dot", "theta_ddot"])]
    double = cmp[(cmp.gravity == "double") & (cmp.output == "y_o_ddot")]
    return dict(peak_gap=peak_gap, history_gap=history_gap,
                pitch_gap=float(pitch[["d_min_pct", "d_max_pct"]].abs().max().max()),
                symmetric=bool(np.allclose(np.add(veh.L, veh.L[::-1]), 0.0) and len(set(veh.k)) == 1),
                theta_max=float(np.abs(tosan["theta"]).max()),
                double_gap=float(double[["d_min_pct", "d_max_pct"]].abs().max().max()))


def amcp_offset(veh, speeds_kmh, road):
    """The two models' hull and pitch accelerations with the centroid moved 0.25 m back.

    Parameters
    ----------
    veh : VehicleParams
        The set run (every station is moved 0.25 m further forward).
    speeds_kmh : sequence of float
        Speeds [km/h].
    road : RoadProfile
        The hill.

    Returns
    -------
    pandas.DataFrame
        :func:`trackmodel.article.amcp.compare_models`' table, gravity corrected.
    """
    from trackmodel.article import amcp

    off = veh.replace(L=[x + 0.25 for x in veh.L], name=f"{veh.name}, centroid 0.25 m back")
    return amcp.compare_models(off, speeds_kmh, road, t_end=4.0, gravity_variants=("correct",),
                               outputs=("y_o_ddot", "theta_ddot"))


def offset_gaps(cmp_off) -> tuple[float, float]:
    """The offset centroid's hull acceleration gaps.

    Parameters
    ----------
    cmp_off : pandas.DataFrame
        :func:`amcp_offset`.

    Returns
    -------
    tuple of float
        The largest extremum gap [%] and history gap (over the peak).
    """
    return _gap(cmp_off[cmp_off.output == "y_o_ddot"])


def table3_columns():
    """Which printed "Difference percentage" of Table 3 belongs to which cell, as a table.

    Returns
    -------
    pandas.DataFrame
        :func:`trackmodel.article.table3_difference_assignment`: each printed difference
        [%], its printed header, its cell and the value computed there [%].
    """
    import pandas as pd
    from trackmodel.article import table3_difference_assignment

    assign = pd.DataFrame(table3_difference_assignment())
    assign["printed_label"] = assign["printed_label"].map(" / ".join)
    assign["cell"] = assign["cell"].map(" / ".join)
    return assign


def amcp_table3(veh, road, article: bool):
    """Table 3 rebuilt with :func:`trackmodel.article.amcp.table3_rebuild`.

    Parameters
    ----------
    veh : VehicleParams
        The set run.
    road : RoadProfile
        Its hill.
    article : bool
        Whether the build is the article's vehicle: then the identified set on its hill and
        the reference set on the book's hill, beside the printed values; otherwise ``veh``
        alone, without the article's columns.

    Returns
    -------
    pandas.DataFrame
        One row per set, speed and extremum; column ``set`` first.
    """
    import pandas as pd
    from trackmodel.article import amcp
    from trackmodel.inputs import hill

    if article:
        t3 = amcp.table3_rebuild(veh, road=road, t_end=4.0).assign(set="identified (beta 45)")
        t3_ref = amcp.table3_rebuild("reference", road=hill(), t_end=4.0).assign(
            set="reference (x3 0.375 m)")
        table3 = pd.concat([t3, t3_ref], ignore_index=True)
    else:                  # the article's printed values belong to its vehicle: not shown here
        table3 = amcp.table3_rebuild(veh, road=road, t_end=4.0).assign(set=veh.name)
        table3 = table3.drop(columns=[c for c in table3 if c.startswith("article_")])
    return table3[["set"] + [c for c in table3 if c != "set"]]


def numerics_table(num):
    """The change of each Table 3 peak with each candidate numerics.

    Parameters
    ----------
    num : pandas.DataFrame
        :func:`trackmodel.article.numerics.article_numerics`.

    Returns
    -------
    pandas.DataFrame
        One row per speed, extremum and article gap [%]; one column per method [%].
    """
    t3n = num[num.table == "Table 3"].pivot_table(index=["speed_kmh", "extremum", "gap_pct"],
                                                columns="method", values="change_pct")
    order = ["sampled_5ms", "sampled_10ms", "zoh_1ms", "zoh_5ms", "zoh_10ms"]
    return t3n[order].reset_index().rename(columns={"gap_pct": "article AMCP/TOSAN - 1 [%]"})


def numerics_facts(num) -> dict:
    """The Table 3 numbers that :func:`trackmodel.reporting.numerics_text` states.

    Parameters
    ----------
    num : pandas.DataFrame
        :func:`trackmodel.article.numerics.article_numerics`.

    Returns
    -------
    dict
        The keyword arguments of :func:`trackmodel.reporting.numerics_text` [%].
    """
    c = num[num.table == "Table 3"].groupby("method").change_pct
    lo, hi = c.min(), c.max()
    gap = num[(num.table == "Table 3") & (num.method == "exact")].gap_pct.abs()
    return dict(sampled_10ms=lo["sampled_10ms"], sampled_5ms=lo["sampled_5ms"],
                zoh_1ms=(hi["zoh_1ms"], lo["zoh_1ms"]), gap_pct=(gap.min(), gap.max()),
                zoh_10ms=lo["zoh_10ms"])


# The parameters page: what the set implies.

def weight_share(st):
    """How the static weight is shared between the stations.

    Parameters
    ----------
    st : dict
        :func:`trackmodel.model.static_equilibrium`.

    Returns
    -------
    pandas.DataFrame
        One row per station: static track and spring loads [N], share of the weight [%].
    """
    import pandas as pd

    return pd.DataFrame({
        "static track load [N]": st["track_load_N"],
        "static spring load [N]": st["spring_load_N"],
        "share of the weight [%]": 100 * st["track_load_N"] / st["track_load_N"].sum()},
        index=pd.Index([f"station {i}" for i in range(1, len(st["track_load_N"]) + 1)]))


def parameter_summary(p, st) -> dict:
    """The parameters page's metrics.

    Parameters
    ----------
    p : VehicleParams
        The set.
    st : dict
        :func:`trackmodel.model.static_equilibrium` of ``p``.

    Returns
    -------
    dict
        ``side_mass_kg`` [kg], ``static_sag_hull_m`` [m], ``track_to_suspension_stiffness``
        (per station), ``lowest_natural_frequency_Hz`` [Hz], ``track_load_N`` [N].
    """
    from trackmodel.model import modal_analysis

    return {"params": p.name, "side_mass_kg": p.M_o + sum(p.M_w),
            "static_sag_hull_m": float(st["q"][0]),
            "track_to_suspension_stiffness": [K / k for K, k in zip(p.K_w, p.k)],
            "lowest_natural_frequency_Hz": float(modal_analysis(p)["f_n_Hz"][0]),
            "track_load_N": st["track_load_N"].tolist()}

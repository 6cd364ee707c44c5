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


# ---- uncertainty page ---------------------------------------------------------------------------
# Tables and figures of notebooks/uncertainty.md: each takes the data the page computed (and
# saves), the words of its cells come from trackmodel.reporting.

def _speed_or_accel(keys) -> list[str]:
    return ["km/h" if "kmh" in k else "m/s²" for k in keys]


def uq_intervals_table(q, cq: dict, ref_c: dict):
    """The headline numbers' table: the single sourced value, the 5 %, 50 % and 95 % quantiles
    and the censored draws of each quantity (:func:`trackmodel.reporting.uq_quantile_cell`,
    :func:`trackmodel.reporting.censored_interval_text`).

    Parameters
    ----------
    q : pandas.DataFrame
        :func:`trackmodel.uncertainty.quantile_table`, indexed by quantity.
    cq : dict
        Per quantity, its censored quantiles (:func:`trackmodel.uncertainty.censored_quantiles`).
    ref_c : dict
        Per quantity, the single sourced set's value (:class:`trackmodel.censored.Censored`).

    Returns
    -------
    pandas.DataFrame
        One row a quantity, speeds in km/h and accelerations in m/s² (with g).
    """
    import pandas as pd
    from trackmodel import reporting as rp

    cell = {k: [rp.uq_quantile_cell(k, c, bt.G) for c in [ref_c[k], *cq[k]["quantiles"].values()]]
            for k in q.index}
    disp = pd.DataFrame(cell.values(), columns=["single sourced value", "5 %", "median", "95 %"])
    disp.insert(0, "unit", _speed_or_accel(q.index))
    disp.insert(0, "quantity", list(q.index))
    disp["censored draws"] = [rp.censored_interval_text(cq[k]).partition("(5-95 %")[2]
                              .strip("; )") if "kmh" in k else "" for k in q.index]
    return disp


def uq_figure_rows(q):
    """The intervals figure's data: the 5, 50 and 95 % quantiles and the single sourced value of
    each extremum in g and each speed in km/h (the quantities of ``q``, a
    :func:`trackmodel.uncertainty.quantile_table`; ``inf`` beyond the top of a search)."""
    import pandas as pd

    speeds = [k for k in q.index if k.startswith("critical") or k.endswith("_kmh")]
    peaks = [k for k in q.index if k.startswith("hull_accel")]
    rows = []
    for keys, scale, unit in ((peaks, 1 / bt.G, "g"), (speeds, 1.0, "km/h")):
        for k in keys:
            rows.append({"quantity": k, "unit": unit,
                         **{c: q.loc[k, c] * scale for c in ("q5", "q50", "q95", "reference")}})
    return pd.DataFrame(rows)


def uq_intervals_figure(key: str, rows, top_kmh: float):
    """Each interval of ``rows`` (:func:`uq_figure_rows`) as a bar from its 5 to its 95 %
    quantile, the median a dot and the single sourced value a cross: extrema [g] left with the
    article's limits, speeds [km/h] right; a 95 % quantile beyond the grid ends in an arrow at
    ``top_kmh`` [km/h]."""
    fig, axs = plt.subplots(1, 2, figsize=(9.5, 3.8), gridspec_kw={"width_ratios": [1.4, 1]})
    for ax, unit in zip(axs, ("g", "km/h")):
        d = rows[rows.unit == unit].reset_index(drop=True)
        y, open_top = np.arange(len(d)), ~np.isfinite(d.q95.to_numpy())
        hi = np.where(open_top, top_kmh, d.q95)
        ax.hlines(y, d.q5, hi, color="C0", lw=4, alpha=0.5, capstyle="butt", label="5-95 %")
        ax.plot(hi[open_top], y[open_top], ">", color="C0", ms=7)
        ax.plot(d.q50, y, "o", color="C0", label="median")
        ax.plot(d.reference, y, "kx", ms=8, label="single sourced value")
        ax.set_yticks(y, [k.replace("hull_accel_", "").replace("_kmh", "") for k in d.quantity],
                      fontsize=8)
        ax.set_xlabel(f"[{unit}]")
        ax.invert_yaxis()
    for lim in bt.LIMITS_G:
        for sgn in (1, -1):
            axs[0].axvline(sgn * lim, color="crimson", ls="--" if lim == 3.2 else ":", lw=0.9)
    axs[0].set_title("hull acceleration extrema on the hill")
    axs[1].set_title("speeds")
    axs[0].legend(fontsize=7, loc="lower left")
    bt.show(key, fig)


def sobol_figure(key: str, si, show: list[str], names: list[str]):
    """First-order and total Sobol indices [-] (``si``: quantity, factor, S1, S1_conf, ST,
    ST_conf; :func:`trackmodel.uncertainty.sobol_indices`) of the quantities ``show`` (six, on
    a 2 x 3 grid), one pair of bars per factor of ``names``, bootstrap half-widths as error
    bars."""
    fig, axs = plt.subplots(2, 3, figsize=(9.5, 5.2), sharey=True)
    x = np.arange(len(names))
    for ax, k in zip(axs.ravel(), show):
        d = si[si.quantity == k].set_index("factor").loc[names]
        ax.bar(x - 0.2, d.S1, 0.4, yerr=d.S1_conf, label="$S_1$", color="C0", capsize=2)
        ax.bar(x + 0.2, d.ST, 0.4, yerr=d.ST_conf, label="$S_T$", color="C1", capsize=2)
        ax.set_xticks(x, names, fontsize=8)
        ax.set_title(k.replace("_kmh", " [km/h]"), fontsize=9)
        ax.set_ylim(-0.2, 1.5)
    for ax in axs[:, 0]:
        ax.set_ylabel("Sobol index [-]")
    axs[0, 0].legend(fontsize=8)
    bt.show(key, fig)


def uq_sobol_summary(si, show: list[str], results: dict, counts: dict, settings) -> str:
    """The Sobol summary's bullets (:func:`trackmodel.reporting.uq_sobol_censored_line`): per
    quantity of ``show`` its two largest total indices and, for a searched speed, how many of its
    Sobol evaluations are censored (``counts``: per searched quantity its
    :func:`trackmodel.uncertainty.censored_quantiles` over the evaluations ``results``), with no
    ranking where most are."""
    from trackmodel import reporting as rp
    from trackmodel import uncertainty as uq

    top = (si[si.quantity.isin(show)].sort_values("ST", ascending=False)
           .groupby("quantity", sort=False).head(2))
    lines = []
    for k in show:
        c = uq.censor(k, results[k], settings)
        const = rp.censored_text(c[0]) if len({x.number for x in c}) == 1 else None
        lines.append(rp.uq_sobol_censored_line(
            k, *top[top.quantity == k].iloc[:2].to_dict("records"), qs=counts.get(k),
            constant=const))
    return "\n".join(lines)


def uq_contact_table(qc, pc, sep: dict, linear: dict, contact: dict, settings, n_linear: int):
    """The two models side by side: per quantity of ``qc`` (the contact draws'
    :func:`trackmodel.uncertainty.quantile_table`) the linear model's 5-95 % interval over all
    ``n_linear`` draws and over the contact draws, the contact model's, its draws not reached,
    whether the intervals share a value (``sep``) and the paired changes [%] (``pc``,
    :func:`trackmodel.uncertainty.paired_changes`). ``linear``, ``contact``: the draws
    ([km/h] or [m/s²])."""
    import pandas as pd
    from trackmodel import reporting as rp
    from trackmodel import uncertainty as uq

    def cell(k, v):                                    # a censored end quoted as its bound
        return rp.uq_interval_cell(k, uq.censored_quantiles(k, v, settings))

    n_of = {k: len(contact[k]) for k in qc.index}
    return pd.DataFrame({
        "quantity": list(qc.index), "unit": _speed_or_accel(qc.index),
        f"linear, all {n_linear} draws (5-95 %)": [cell(k, linear[k]) for k in qc.index],
        "contact draws": [n_of[k] for k in qc.index],
        "linear, same draws": [cell(k, linear[k][:n_of[k]]) for k in qc.index],
        "contact, same draws": [cell(k, contact[k]) for k in qc.index],
        "contact not reached": qc["n_not_reached"].astype(int).to_numpy(),
        "contact vs linear interval": [sep[k] for k in qc.index],
        "contact vs linear, per draw [%]": [
            rp.pct_range(pc.loc[k, ["change_lo_pct", "change_hi_pct"]]) for k in qc.index]})


def convergence_figure(key: str, conv, sizes: list[int], dashed=None):
    """The 5, 50 and 95 % quantiles of each quantity of ``conv``
    (:func:`trackmodel.uncertainty.convergence`) against the number of draws (a quantile beyond
    the grid is not drawn), one axis a quantity; ``sizes``: the draw counts (a list, or per
    quantity a dict); ``dashed``: the same quantiles of another model over the same draws,
    drawn dashed."""
    fig, axs = plt.subplots(1, 3, figsize=(9.5, 3.2))
    for ax, (k, d) in zip(axs, conv.groupby("quantity", sort=False)):
        m = sizes[k] if isinstance(sizes, dict) else sizes
        for j, (c, lab) in enumerate((("q5", "5 %"), ("q50", "median"), ("q95", "95 %"))):
            fmt = {"color": f"C{j}"} if dashed is not None else {}
            ax.semilogx(d.n_samples, np.where(np.isfinite(d[c]), d[c], np.nan), "o-", ms=3,
                        label=f"contact, {lab}" if dashed is not None else lab, **fmt)
            if dashed is not None:
                dl = dashed[dashed.quantity == k]
                ax.semilogx(dl.n_samples, np.where(np.isfinite(dl[c]), dl[c], np.nan), "--",
                            lw=0.9, label=f"linear, {lab}", **fmt)
        ax.set_xticks(m, [str(x) for x in m], fontsize=7)
        ax.minorticks_off()
        ax.set_xlabel("number of draws")
        ax.set_title(k, fontsize=9)
    axs[0].set_ylabel("quantile [km/h or m/s²]")
    axs[0].legend(fontsize=7 if dashed is None else 6)
    bt.show(key, fig)


def uq_quantiles_json(q, cq: dict, ref_c: dict) -> dict:
    """The ``quantiles`` entry of the uncertainty page's ``metrics.json``: per quantity of ``q``
    (:func:`trackmodel.uncertainty.quantile_table`) its 5, 50 and 95 % quantiles, the single
    sourced value and the draws not reached ([km/h] or [m/s²]; ``inf`` becomes ``null`` in
    :func:`booktools.save_json`), the censoring flag of each quantile and of the single value
    (``cq``, ``ref_c``: as for :func:`uq_intervals_table`) and the censored draws per side."""
    return {k: {**{c: q.loc[k, c] for c in ("q5", "q50", "q95", "reference", "n_not_reached")},
                "censored": {f"q{100 * x:g}": c.to_json()["censored"]
                             for x, c in cq[k]["quantiles"].items()},
                "reference_censored": ref_c[k].to_json()["censored"],
                "n_above": cq[k]["n_above"], "n_below": cq[k]["n_below"]} for k in q.index}


def uq_contact_json(qc, pc) -> dict:
    """The contact model's ``quantiles`` (5, 50, 95 %, draws not reached; ``qc``) and paired
    ``change_pct`` (lowest and highest change of a draw [%]; ``pc``,
    :func:`trackmodel.uncertainty.paired_changes`) for the page's ``metrics.json``."""
    return {"quantiles": {k: {c: qc.loc[k, c] for c in ("q5", "q50", "q95", "n_not_reached")}
                          for k in qc.index},
            "change_pct": {k: {c: pc.loc[k, c] for c in ("change_lo_pct", "change_hi_pct")}
                           for k in pc.index}}


def uq_paired_convergence(contact: dict, linear: dict, keys) -> tuple[dict, object, object]:
    """The convergence check of the contact draws beside the linear model's over the same
    draws: per quantity of ``keys``, the sizes halving from its number of contact draws (four
    at most, none below 1), and :func:`trackmodel.uncertainty.convergence` of each model over
    the first draws of ``contact`` and ``linear`` (draws per quantity, [km/h] or [m/s²]).

    Returns
    -------
    tuple
        ``(sizes, contact_frame, linear_frame)``: sizes per quantity, then the two long tables
        (quantity, n_samples, q5, q50, q95), quantities in the order of ``keys``.
    """
    import pandas as pd
    from trackmodel import uncertainty as uq

    n_of = {k: len(contact[k]) for k in keys}
    sizes = {k: sorted({max(1, n_of[k] // 2 ** j) for j in range(3, -1, -1)}) for k in keys}
    frames = [pd.concat([uq.convergence({k: res[k][:n_of[k]]}, sizes[k]) for k in keys],
                        ignore_index=True) for res in (contact, linear)]
    return sizes, frames[0], frames[1]


# ---- validity page ------------------------------------------------------------------------------
# Tables and figures of notebooks/validity.md: each takes what the page computed (and saves).

def hill_forces_frame(r, rep):
    """One crossing's total track force [N] and suspension deflection [m] per station, and the
    samples where any station violates a criterion (``invalid``, 0/1), against time ``t`` [s]:
    ``r`` a :func:`trackmodel.simulate` response with
    :data:`trackmodel.validity.VALIDITY_OUTPUTS`, ``rep`` its
    :func:`trackmodel.validity.check_response`."""
    import pandas as pd

    return pd.DataFrame({"t": r.t, **{f"P_tot_{i}": r[f"P_tot_{i}"][0] for i in range(1, 6)},
                         **{f"defl_{i}": r[f"defl_{i}"][0] for i in range(1, 6)},
                         "invalid": rep.invalid[0].astype(int)})


def _travel_lines(ax, travel) -> None:
    for k, tv in enumerate(np.unique(travel)):
        ax.axhline(tv, color="crimson", ls="--", lw=0.9, label=None if k else "bump stop")


def hill_forces_figure(key: str, df, travel):
    """The track forces [kN] (top) and deflections [m] (bottom) of :func:`hill_forces_frame`
    against time, the invalid samples shaded, the bump-stop travel of each station ``travel``
    [m] dashed."""
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
    for i in range(1, 6):
        a1.plot(df.t, df[f"P_tot_{i}"] / 1e3, label=f"station {i}")
        a2.plot(df.t, df[f"defl_{i}"])
    for ax in (a1, a2):
        ax.fill_between(df.t, 0, 1, where=df.invalid > 0, transform=ax.get_xaxis_transform(),
                        color="crimson", alpha=0.12, lw=0, label="model not valid")
    a1.axhline(0, color="k", lw=0.8)
    _travel_lines(a2, travel)
    a1.set_ylabel("total track force $P_{tot,i}$ [kN]")
    a2.set_ylabel("suspension deflection $\\delta_i$ [m]")
    a2.set_xlabel("time [s]")
    a1.legend(ncol=3, fontsize=7.5)
    a2.legend(fontsize=7.5)
    bt.show(key, fig)


def margins_frame(speeds: dict, margins: dict):
    """The margins of every road in one long table: ``road``, ``speed_kmh``, ``force_margin``
    (smallest total track force over the static share [-]) and ``max_defl_m`` [m]; ``speeds``
    per road [m/s], ``margins`` per road (:func:`trackmodel.validity.validity_margins`)."""
    import pandas as pd

    return pd.concat([pd.DataFrame({"road": name, "speed_kmh": speeds[name] * 3.6,
                                    "force_margin": m["force_margin"],
                                    "max_defl_m": m["max_defl_m"]})
                      for name, m in margins.items()], ignore_index=True)


def margins_figure(key: str, df, onset: dict, travel, y_min: float):
    """Force margin (left, from ``y_min``) and largest deflection [m] (right) against speed,
    per road of ``df`` (:func:`margins_frame`), shaded from each limit speed of ``onset``
    (``{(road, criterion): Censored}`` [km/h]; not shaded where not reached); ``travel``: the
    bump-stop travel per station [m]."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8, 3.6))
    for name, c in (("hill", "C0"), ("terrain", "C1")):
        d = df[df.road == name]
        a1.plot(d.speed_kmh, d.force_margin, color=c, label=name)
        a2.plot(d.speed_kmh, d.max_defl_m, color=c, label=name)
        for crit, ax in (("lift_off", a1), ("bump_stop", a2)):
            o = onset[(name, crit)]
            if o.flag != "above":
                ax.axvspan(o.bound_or_value, 100, color=c, alpha=0.10, lw=0)
                ax.axvline(o.bound_or_value, color=c, ls=":", lw=1)
    a1.axhline(0, color="crimson", lw=0.9)
    a1.set_ylim(y_min, 1.2)
    _travel_lines(a2, travel)
    a1.set_xlabel("speed [km/h]")
    a2.set_xlabel("speed [km/h]")
    a1.set_ylabel("min $P_{tot,i}$ / static share [-]")
    a2.set_ylabel("max deflection [m]")
    a1.legend()
    a2.legend(fontsize=7.5)
    bt.show(key, fig)


def limits_table(limits: dict, onset: dict):
    """The limit speeds as a table: per ``(road, criterion)`` the speed found [km/h] (empty
    where censored), its bracket or its censored text, the bound and the flag; ``limits``:
    :class:`trackmodel.validity.LimitSpeed` per key, ``onset``: its outcome in km/h."""
    import pandas as pd
    from trackmodel import reporting as rp

    rows = []
    for (name, crit), lim in limits.items():
        o = onset[(name, crit)]
        rows.append({"road": name, "criterion": crit.replace("_", "-"), "speed_kmh": o.value,
                     "bracket_kmh": f"{lim.bracket_lo[0] * 3.6:.2f}-{lim.bracket_hi[0] * 3.6:.2f}"
                     if o.flag == "exact" else rp.censored_text(o, digits=2),
                     "bound_kmh": o.bound, "censored": o.flag if o.censored else ""})
    return pd.DataFrame(rows)


def scaled_sets(p, names, factors):
    """The set ``p`` with each parameter of ``names`` scaled by each factor (all stations
    together, the others at ``p``'s values), and the ``(name, factor)`` label of each."""
    sets, labels = [], []
    for name in names:
        for f in factors:
            val = getattr(p, name)
            sets.append(p.replace(**{name: f * val if np.isscalar(val) else [f * x for x in val]}))
            labels.append((name, f))
    return sets, labels


def sensitivity_frame(labels, outs):
    """One row per ``(parameter, factor)`` label: the onset [km/h] (empty where censored), its
    bound and flag (``outs``: :class:`trackmodel.censored.Censored` in km/h)."""
    import pandas as pd

    return pd.DataFrame([{"parameter": n, "factor": f, "lift_off_kmh": o.value,
                          "bound_kmh": o.bound, "censored": o.flag if o.censored else ""}
                         for (n, f), o in zip(labels, outs)])


def sensitivity_figure(key: str, df, factors):
    """The onset [km/h] against the factor on each parameter (:func:`sensitivity_frame`), a
    line per parameter; filled markers found, open markers bounds of the search."""
    fig, ax = plt.subplots(figsize=(6, 3.4))
    for k, (name, d) in enumerate(df.groupby("parameter", sort=False)):
        y = d.lift_off_kmh.fillna(d.bound_kmh)
        ax.plot(d.factor, y, "-", color=f"C{k}", label=name)
        ax.plot(d.factor[d.censored == ""], y[d.censored == ""], "o", color=f"C{k}")
        ax.plot(d.factor[d.censored != ""], y[d.censored != ""], "o", mfc="none", color=f"C{k}")
    ax.set_xscale("log", base=2)
    ax.set_xticks(factors, [f"{f:g}" for f in factors])
    ax.set_xlabel("factor on the build's value [-]")
    ax.set_ylabel("hill lift-off speed [km/h]")
    ax.legend()
    bt.show(key, fig)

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


# ---- contact page ---------

def save_crossings(R, LIN, speeds_kmh) -> list[SimpleNamespace]:
    """Save and return the data of each crossing of the contact page.

    Per speed ``v`` [km/h] (case ``k`` of the contact response ``R`` and the linear response
    ``LIN`` on the same grid): ``fig_crossing_v<v>.csv`` (road, wheel heights [m] and track
    forces [N] of both models, 1 ms), ``switches_v<v>.csv`` (:meth:`ContactResponse.switch_table`)
    and ``fig_hull_accel_v<v>.csv`` (hull acceleration of both models [m/s^2], 1 ms), each up to
    :meth:`ContactResponse.crossing_end_s`. Returns one namespace per speed: ``speed_kmh``,
    ``t_plot`` [s], ``cross``, ``switches``, ``acc`` (the frames) and ``air`` (the airborne spans,
    :meth:`ContactResponse.airborne_intervals`).
    """
    import pandas as pd

    out = []
    for k, v in enumerate(speeds_kmh):
        t_plot = R.crossing_end_s(k)
        keep = R.t <= t_plot
        acc = pd.DataFrame({"t": R.t[keep], "contact": R["y_o_ddot"][k][keep],
                            "linear": LIN["y_o_ddot"][k][keep]})
        out.append(SimpleNamespace(
            speed_kmh=v, t_plot=t_plot, air=R.airborne_intervals(k),
            cross=bt.save_csv(f"fig_crossing_v{v:g}", bt.every(
                R.crossing_table(k, linear=LIN, t_max=t_plot), 1e-3)),
            switches=bt.save_csv(f"switches_v{v:g}", R.switch_table(k)),
            acc=bt.save_csv(f"fig_hull_accel_v{v:g}", bt.every(acc, 1e-3))))
    return out


def crossing_figure(key: str, c: SimpleNamespace, Fs, K_w):
    """Road and wheel-pad heights [m] (left) and the track force of both models [kN] (right),
    one row per station, airborne spans shaded; ``c`` from :func:`save_crossings`, ``Fs`` the
    static track loads [N] and ``K_w`` the track stiffnesses [N/m] (the pad sits ``Fs/K_w``
    below the wheel)."""
    cross, t_end = c.cross, c.t_plot
    fig, axs = plt.subplots(5, 2, sharex=True, figsize=(8, 8.5))
    for i in range(1, 6):
        ax_h, ax_f = axs[i - 1]
        ax_h.plot(cross.t, cross[f"a_{i}"], "k--", lw=1, label="road $a_i$")
        ax_h.plot(cross.t, cross[f"y_w{i}"] - Fs[i - 1] / K_w[i - 1], label="wheel bottom")
        ax_f.plot(cross.t, cross[f"P_tot_linear_{i}"] / 1e3, color="0.6", lw=1, label="linear model")
        ax_f.plot(cross.t, cross[f"T_{i}"] / 1e3, color="C3", label="contact model")
        ax_f.axhline(0, color="k", lw=0.7)
        for ax in (ax_h, ax_f):
            for t0, t1 in [(t0, t1) for st, t0, t1 in c.air if st == i and t0 < t_end]:
                ax.axvspan(t0, min(t1, t_end), color="C1", alpha=0.18, lw=0)
        ax_h.set_ylabel(f"station {i}\nheight [m]")
        ax_f.set_ylabel("track force [kN]")
    for ax in axs[0]:
        ax.legend(fontsize=7, loc="upper right")
    for ax in axs[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(f"hill at {c.speed_kmh:g} km/h")
    bt.show(key, fig)


def hull_accel_figure(key: str, c: SimpleNamespace):
    """Hull acceleration of both models [m/s^2] with the contact model's switching instants
    (thin orange lines) and the article's limits; ``c`` from :func:`save_crossings`."""
    acc, sw = c.acc, c.switches
    fig, ax = plt.subplots(figsize=(7, 3.2))
    ax.plot(acc.t, acc.linear, color="0.6", label="linear model")
    ax.plot(acc.t, acc.contact, color="C3", label="contact model")
    for t_sw in sw.t_s[sw.t_s <= c.t_plot]:
        ax.axvline(t_sw, color="C1", lw=0.5, alpha=0.6)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("hull acceleration $\\ddot y_o$ [m/s²]")
    ax.set_title(f"hill at {c.speed_kmh:g} km/h")
    bt.limit_lines(ax)
    bt.g_axis(ax)
    ax.legend(loc="lower right", fontsize=7.5)
    bt.show(key, fig)


def airborne_table(R, speeds_kmh):
    """Per speed [km/h] and station: the time off the ground [s] (``airborne_s``), the number of
    lift-offs (contact switches to off) and of bump-stop hits of the contact response ``R``."""
    import pandas as pd

    rows = []
    for k, v in enumerate(speeds_kmh):
        sw = R.switches[k]
        for st in range(1, 6):
            rows.append({"speed_kmh": v, "station": st, "airborne_s": R.airborne_s[k, st - 1],
                         "lift_offs": int(((sw[:, 1] == st) & (sw[:, 2] == 0)
                                           & (sw[:, 3] == 0)).sum()),
                         "bump_stop_hits": int(R.bump_stop_hits[k, st - 1])})
    return pd.DataFrame(rows)


def crossings_words(R, crossings) -> str:
    """The switches of each crossing in words (:func:`trackmodel.reporting.crossing_switches_text`):
    their number, the first wheel to leave the ground, the summed airborne time and the bump-stop
    hits; ``crossings`` from :func:`save_crossings`."""
    from trackmodel import reporting as rp

    txt = []
    for k, c in enumerate(crossings):
        first = c.switches[c.switches.event == "leaves the ground"].head(1)
        txt.append(rp.crossing_switches_text(
            c.speed_kmh, len(c.switches),
            (int(first.station.iloc[0]), float(first.t_s.iloc[0]),
             float(first.road_position_m.iloc[0])) if len(first) else None,
            float(R.airborne_s[k].sum()), int(R.bump_stop_hits[k].sum())))
    return " ".join(txt)


def table1_both_models(p, roads: dict, speeds_kmh):
    """Table 1 of both models on each road: one row per road, model and speed [km/h] with the
    extrema ``min``/``max`` [m/s^2], ``settling_s`` [s], and for the contact model the summed
    ``airborne_s`` [s], the time of its maximum ``t_max_s`` and of its first switch
    ``t_first_switch_s`` [s]. Also returns, per speed, whether the linear model's total track
    force turns tensile on the first road."""
    import pandas as pd
    from trackmodel import contact as ct, simulate
    from trackmodel.metrics import settling_time

    V = np.asarray(speeds_kmh) / 3.6
    rows, tensile = [], None
    for path, rd in roads.items():
        L1, C1 = simulate(p, rd, V), ct.simulate_contact(p, rd, V)
        eL, eC = L1.extrema("y_o_ddot"), C1.extrema("y_o_ddot")
        sL, sC = settling_time(L1.t, L1["y_o_ddot"]), settling_time(C1.t, C1["y_o_ddot"])
        if tensile is None:
            tensile = [bool(min(L1[f"P_tot_{i}"][k].min() for i in range(1, 6)) < 0)
                       for k in range(len(V))]
        for k, vk in enumerate(speeds_kmh):
            sw = C1.switches[k]
            rows.append({"road": path, "model": "linear", "speed_kmh": vk, "min": eL["min"][k],
                         "max": eL["max"][k], "settling_s": sL[k], "airborne_s": np.nan})
            rows.append({"road": path, "model": "contact", "speed_kmh": vk, "min": eC["min"][k],
                         "max": eC["max"][k], "settling_s": sC[k],
                         "airborne_s": C1.airborne_s[k].sum(), "t_max_s": eC["t_max"][k],
                         "t_first_switch_s": sw[0, 0] if len(sw) else np.nan})
    return pd.DataFrame(rows), tensile


def table1_wide(t1, speeds_kmh):
    """:func:`table1_both_models`'s rows as one row per road and model, the columns ``<v> km/h
    min``, ``max`` and ``settling_s`` per speed."""
    wide = t1.pivot_table(index=["road", "model"], columns="speed_kmh",
                          values=["min", "max", "settling_s"], sort=False)
    wide.columns = [f"{vk:g} km/h {q}" for q, vk in wide.columns]
    return wide[[f"{vk:g} km/h {q}" for vk in speeds_kmh for q in ("min", "max", "settling_s")]]


def critical_both_models(p, roads: dict):
    """The critical speeds [km/h] of both models on each road at the article's limits, one row
    per road, model and limit: ``critical_kmh``, ``bound_kmh`` and ``censored`` (the flag, or
    empty), and ``c`` the :class:`trackmodel.censored.Censored` itself."""
    import pandas as pd
    from trackmodel import contact as ct
    from trackmodel.metrics import critical_speed

    crit = []
    for path, rd in roads.items():
        lin = [critical_speed(p, rd, lim * bt.G).outcome_kmh for lim in bt.LIMITS_G]
        con = [cs.outcome_kmh for cs in ct.critical_speed(p, rd, [lim * bt.G for lim in bt.LIMITS_G])]
        for model, cs in (("linear", lin), ("contact", con)):
            crit += [{"road": path, "model": model, "limit_g": lim, "critical_kmh": c.value,
                      "bound_kmh": c.bound, "censored": c.flag if c.censored else "", "c": c}
                     for lim, c in zip(bt.LIMITS_G, cs)]
    return pd.DataFrame(crit)


def critical_wide(crit):
    """:func:`critical_both_models`'s rows as one row per road and model, each limit's critical
    speed in words (:func:`trackmodel.reporting.censored_text`)."""
    from trackmodel import reporting as rp

    cw = crit.assign(text=[rp.censored_text(c, digits=2) for c in crit.c]).pivot_table(
        index=["road", "model"], columns="limit_g", values="text", aggfunc="first", sort=False)
    cw.columns = [f"critical speed at {c:g} g" for c in cw.columns]
    return cw


def table1_words(t1, crit, speeds_kmh) -> str:
    """What Table 1 and the critical speeds of both models say, in words: per speed the contact
    model's peak against the linear model's (:func:`trackmodel.contact.peak_pair_text`), the
    counted effects (:func:`trackmodel.reporting.contact_effects_text`) and per limit the
    critical speeds (:func:`trackmodel.reporting.critical_pair_text`), on the point road."""
    from trackmodel import contact as ct, reporting as rp

    pk = t1.assign(peak=np.maximum(t1["max"].abs(), t1["min"].abs()))
    pt = pk[pk.road == "point"].pivot(index="speed_kmh", columns="model", values="peak")
    lines = [ct.peak_pair_text(vk, pt.loc[vk, "contact"], pt.loc[vk, "linear"])
             for vk in speeds_kmh]
    cc = crit.set_index(["road", "model", "limit_g"]).c
    crit_txt = "; ".join(rp.critical_pair_text(lim, cc[("point", "contact", lim)],
                                               cc[("point", "linear", lim)],
                                               cc[("envelope", "contact", lim)])
                         for lim in bt.LIMITS_G)
    pt_l, pt_c = (t1[(t1.road == "point") & (t1.model == m)].set_index("speed_kmh")
                  for m in ("linear", "contact"))
    shallower = int((pt_c["min"].abs() < pt_l["min"].abs()).sum())
    before = int((pt_c.t_max_s < pt_c.t_first_switch_s.fillna(np.inf)).sum())
    longer = int((pt_c.settling_s > pt_l.settling_s).sum())
    return ("On the point-contact road, " + "; ".join(lines) + ". "
            + rp.contact_effects_text(shallower, before, longer, len(speeds_kmh)) + " "
            + crit_txt[0].upper() + crit_txt[1:] + ".")


__all__ += ["save_crossings", "crossing_figure", "hull_accel_figure", "airborne_table",
            "crossings_words", "table1_both_models", "table1_wide", "critical_both_models",
            "critical_wide", "table1_words"]


# ---- random_terrain page ---------

def rt_spectra(seeds, classes=("B", "D", "F")):
    """The random-terrain page's profiles and spectra, saved and returned.

    ``fig_profiles.csv``: the first 60 m of 400 m profiles of ``classes`` from seed 0 (2 cm...
    5 cm samples, heights [m]); ``fig_psd.csv``: Welch estimates (100 m segments) of 1000 m of
    class D from each of ``seeds`` beside the ISO 8608 line [m^3]. Returns ``(prof_df, psd_df,
    psd)``, ``psd[seed] = (n [cycle/m], G_d [m^3])``.
    """
    import pandas as pd
    from trackmodel import roughness as ro

    demo = {c: ro.iso8608_profile(c, length=400.0, dx=0.05, seed=0) for c in classes}
    keep = demo[classes[0]].x <= 60
    prof_df = pd.DataFrame({"x_m": demo[classes[0]].x[keep],
                            **{f"z_{c}_m": demo[c].z[keep] for c in demo}})
    psd = {s: ro.psd_estimate(ro.iso8608_profile("D", length=1000.0, dx=0.05, seed=s),
                              segment_length=100.0) for s in seeds}
    n = psd[seeds[0]][0]
    psd_df = pd.DataFrame({"n_cycles_per_m": n, **{f"G_seed{s}_m3": psd[s][1] for s in seeds},
                           "G_iso_D_m3": ro.road_psd(n, "D")})
    return bt.save_csv("fig_profiles", prof_df), bt.save_csv("fig_psd", psd_df), psd


def rt_psd_figure(key: str, prof_df, psd_df, seeds):
    """Profiles (left, heights in cm) and the seeds' Welch estimates against the ISO class-D
    line inside the ISO band 0.011-2.83 cycle/m (right), from :func:`rt_spectra`'s frames."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8.5, 3.4))
    for col in [c for c in prof_df.columns if c.startswith("z_")]:
        a1.plot(prof_df.x_m, prof_df[col] * 100, label=f"class {col[2:-2]}")
    a1.set_xlabel("distance [m]")
    a1.set_ylabel("height [cm]")
    a1.legend()
    n = psd_df.n_cycles_per_m
    band = (n >= 0.011) & (n <= 2.83)
    for s in seeds:
        a2.loglog(n[band], psd_df[f"G_seed{s}_m3"][band], color="0.6", lw=0.6,
                  label=f"Welch estimates ({len(seeds)} seeds)" if s == seeds[0] else None)
    a2.loglog(n[band], psd_df.G_iso_D_m3[band], "k", lw=1.4, label="ISO 8608 class D")
    a2.set_xlabel("spatial frequency $n$ [cycle/m]")
    a2.set_ylabel("$G_d(n)$ [m³]")
    a2.legend()
    bt.show(key, fig)


def rt_class_a_runs(p, seeds, V, x_d: float, t_settle: float, t_meas: float, dt: float):
    """Class-A metrics at the driver per seed and speed (the random-terrain page's runs).

    One class-A profile per seed (2 cm samples, long enough for ``t_settle + t_meas`` [s] at the
    top speed), simulated at the speeds ``V`` [m/s] on a ``dt`` [s] grid; over the window after
    ``t_settle``: ``Wk_rms_A`` the W_k-weighted RMS at the seat ``x_d`` [m ahead of the
    centroid] [m/s^2], ``absorbed_W_A`` the absorbed power [W] and ``min_Pdyn_over_static_A``
    the smallest dynamic track force over its station's static load (all stations) [-].
    """
    import pandas as pd
    from trackmodel import comfort, simulate, static_equilibrium
    from trackmodel import roughness as ro

    S = static_equilibrium(p)["track_load_N"]
    runs = []
    for s in seeds:
        road = ro.iso8608_profile("A", length=V.max() * (t_settle + t_meas) + 5.0, dx=0.02, seed=s)
        r = simulate(p, road, V, t_end=t_settle + t_meas, dt=dt,
                     outputs=["y_o_ddot", "theta_ddot"] + [f"P_dyn_{i}" for i in range(1, 6)])
        a = comfort.driver_accel(r["y_o_ddot"], r["theta_ddot"], x_d)
        win = r.t >= t_settle
        aw = comfort.weighted(a, 1 / dt, "Wk")[:, win]
        ap = comfort.apply_filter(a * comfort.FT_PER_M, 1 / dt, "absorbed")[:, win]
        unload = np.min([r[f"P_dyn_{i}"][:, win].min(axis=1) / S[i - 1] for i in range(1, 6)],
                        axis=0)
        runs.append(pd.DataFrame({"seed": s, "speed_kmh": V * 3.6,
                                  "Wk_rms_A": np.sqrt(np.mean(aw ** 2, axis=1)),
                                  "absorbed_W_A": np.mean(ap ** 2, axis=1),
                                  "min_Pdyn_over_static_A": unload}))
    return pd.concat(runs, ignore_index=True)


def rt_wk_per_class(runs, classes, V, spec_wk):
    """Each class's W_k RMS [m/s^2] over the seeds (mean, min, max) and on the spectral route
    (``spec_wk``, class A), scaled by ``2**i`` from class A (the model is linear)."""
    import pandas as pd

    g = runs.groupby("speed_kmh")["Wk_rms_A"]
    rows = [pd.DataFrame({"class": c, "speed_kmh": V * 3.6,
                          "Wk_rms_mean": 2 ** i * g.mean().to_numpy(),
                          "Wk_rms_min": 2 ** i * g.min().to_numpy(),
                          "Wk_rms_max": 2 ** i * g.max().to_numpy(),
                          "Wk_rms_spectral": 2 ** i * spec_wk}) for i, c in enumerate(classes)]
    return pd.concat(rows, ignore_index=True)


def rt_wk_figure(key: str, wk, classes):
    """:func:`rt_wk_per_class` against speed: bands over the seeds, lines the spectral route,
    with ISO 2631-1 Annex C's comfort limits 0.315 and 2.5 m/s^2."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for i, c in enumerate(classes):
        d = wk[wk["class"] == c]
        ax.fill_between(d.speed_kmh, d.Wk_rms_min, d.Wk_rms_max, color=f"C{i}", alpha=0.3, lw=0)
        ax.loglog(d.speed_kmh, d.Wk_rms_spectral, color=f"C{i}", lw=1, label=f"class {c}")
    for lim, lab in ((0.315, "not uncomfortable <"), (2.5, "extremely uncomfortable >")):
        ax.axhline(lim, color="crimson", ls=":", lw=0.9)
        ax.text(2.1, lim * 1.08, f"ISO 2631-1 Annex C: {lab} {lim} m/s²", fontsize=7,
                color="crimson")
    ax.set_xlabel("speed [km/h]")
    ax.set_ylabel("$W_k$-weighted RMS at the driver [m/s²]")
    ax.set_ylim(1e-3, 1e3)
    ax.legend(ncol=4, fontsize=7.5, loc="lower right")
    bt.show(key, fig)


def rt_crossing(v_kmh, y, lim: float, low: float, top: float):
    """The lowest speed [km/h] at which the sampled ``y`` reaches ``lim`` (log-log
    interpolation, :func:`trackmodel.metrics.first_crossing_sampled`) as a censored value:
    not reached up to ``top``, or at or below ``low`` [km/h]."""
    from trackmodel import reporting as rp
    from trackmodel.metrics import first_crossing_sampled

    return rp.censored_of(first_crossing_sampled(v_kmh, y, lim, scale="loglog"), top=top,
                          floor=low)


def rt_limits(runs, classes, seeds, low: float, top: float):
    """Per class and seed: the 6 W speed (absorbed power ``4**i`` times class A's) and the
    lift-off speed (``2**i`` times class A's unloading reaches the static load), each
    :func:`rt_crossing` [km/h]. Returns ``(ride, lift)``, dicts of lists in seed order."""
    ride = {c: [] for c in classes}
    lift = {c: [] for c in classes}
    for s in seeds:
        d = runs[runs.seed == s]
        for i, c in enumerate(classes):
            ride[c].append(rt_crossing(d.speed_kmh, 4 ** i * d.absorbed_W_A.to_numpy(), 6.0,
                                       low, top))
            lift[c].append(rt_crossing(d.speed_kmh, -(2 ** i) * d.min_Pdyn_over_static_A.to_numpy(),
                                       1.0, low, top))
    return ride, lift


def censored_columns(name: str, cs) -> dict:
    """(value, bound, flag) columns ``name``, ``name_bound``, ``name_censored`` of a list of
    :class:`trackmodel.censored.Censored` (the flag empty where exact)."""
    return {name: [c.value for c in cs], f"{name}_bound": [c.bound for c in cs],
            f"{name}_censored": [c.flag if c.censored else "" for c in cs]}


def rt_limits_frame(ride, lift, spectral, classes, seeds):
    """One row per seed and class (seed-major): the 6 W, lift-off and spectral 6 W speeds
    [km/h] as :func:`censored_columns`."""
    import pandas as pd

    key = [(c, s) for s in seeds for c in classes]
    return pd.DataFrame({"class": [c for c, _ in key], "seed": [s for _, s in key],
                         **censored_columns("ride_limited_kmh", [ride[c][s] for c, s in key]),
                         **censored_columns("lift_off_kmh", [lift[c][s] for c, s in key]),
                         **censored_columns("spectral_kmh", [spectral[c] for c, _ in key])})


def rt_limits_figure(key: str, ride, lift, spectral, classes, seeds):
    """Each seed's 6 W (dots) and lift-off (triangles) speeds and the spectral 6 W speed (bars)
    per class [km/h]; a value at or below the floor is drawn at it, one not reached is not."""
    fig, ax = plt.subplots(figsize=(7, 3.8))
    xi = np.arange(len(classes))
    mid = (len(seeds) - 1) / 2
    for k, _ in enumerate(seeds):
        for cs, m, col, lab in ((ride, "o", "C0", "6 W, per seed"),
                                (lift, "v", "C3", "lift-off, per seed")):
            y = [cs[c][k].bound_or_value if cs[c][k].flag != "above" else np.nan for c in classes]
            ax.plot(xi + (k - mid) * 0.06, y, m, ms=3.5, color=col, label=lab if k == 0 else None)
    ax.plot(xi, [spectral[c].value if not spectral[c].censored else np.nan for c in classes], "_",
            ms=16, mew=2, color="k", label="6 W, spectral route")
    ax.set_xticks(xi, [f"{c}" for c in classes])
    ax.set_yscale("log")
    ax.set_ylim(1.5, 110)
    ax.set_xlabel("ISO 8608 class")
    ax.set_ylabel("speed [km/h]")
    ax.legend(fontsize=7.5)
    bt.show(key, fig)


__all__ += ["rt_spectra", "rt_psd_figure", "rt_class_a_runs", "rt_wk_per_class", "rt_wk_figure",
            "rt_crossing", "rt_limits", "censored_columns", "rt_limits_frame",
            "rt_limits_figure"]


# ---- ride_quality page ---------

def rq_weightings(key: str, f_Hz, m):
    """Save ``fig_weightings.csv`` (the W_k and W_d gains [-] and the absorbed power per mean
    square [W/(m/s^2)^2] at ``f_Hz``) and draw it with the modes ``m``
    (:func:`trackmodel.frequency.modes`) as dotted lines; returns the frame."""
    import pandas as pd
    from trackmodel import comfort

    wdf = bt.save_csv("fig_weightings", pd.DataFrame({
        "f_Hz": f_Hz, "Wk": comfort.weighting_gain("Wk", f_Hz),
        "Wd": comfort.weighting_gain("Wd", f_Hz),
        "absorbed_W_per_ms2_sq": comfort.absorbed_power_gain(f_Hz)}))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8, 3.4))
    a1.loglog(f_Hz, wdf.Wk, label="$W_k$ (vertical)")
    a1.loglog(f_Hz, wdf.Wd, label="$W_d$ (horizontal)")
    a2.loglog(f_Hz, wdf.absorbed_W_per_ms2_sq, color="C2")
    for ax in (a1, a2):
        for fn in m["f_n_Hz"]:
            ax.axvline(fn, color="0.5", lw=0.7, ls=":")
        ax.set_xlabel("frequency [Hz]")
    a1.set_ylabel("weighting gain [-]")
    a2.set_ylabel("absorbed power per mean square [W/(m/s²)²]")
    a1.set_ylim(1e-2, 2)
    a1.legend()
    bt.show(key, fig)
    return wdf


def rq_crossing_metrics(p, roads: dict, speeds_kmh, fs: float = 1000.0):
    """The ride-quality page's crossings: per road and speed [km/h], the driver's ISO 2631-1
    metrics of W_k (``Wk_rms`` [m/s^2], ``crest`` [-], ``mtvv`` [m/s^2], ``vdv``
    [m/s^1.75]), the absorbed power ``absorbed_W`` [W] and the peaks at the driver and the
    centroid [g], over the record from station 1's first contact until 2 s after station 5
    has left the road (sampled at ``fs`` [Hz]). Returns ``(frame, models)``, ``models[road]``
    the model of the runs (:func:`trackmodel.contact.model_of`)."""
    import pandas as pd
    from trackmodel import comfort, simulate
    from trackmodel.contact import model_of

    span = p.L[0] - p.L[-1]            # first-to-last station length [m]
    rows, models = [], {}
    for name, road in roads.items():
        r = simulate(p, road, speeds_kmh / 3.6, t_end=(road.x[-1] + span) / (speeds_kmh[0] / 3.6)
                     + 2.5, outputs=["y_o_ddot", "theta_ddot"])
        models[name] = model_of(r)
        a = comfort.driver_accel(r["y_o_ddot"], r["theta_ddot"], p.driver_x)
        for j, v in enumerate(speeds_kmh):
            n = int(((road.x[-1] + span) / (v / 3.6) + 2.0) * fs)
            aj = a[j, :n]
            rows.append({"road": name, "speed_kmh": v,
                         "Wk_rms": float(comfort.weighted_rms(aj, fs, "Wk")),
                         "crest": float(comfort.crest_factor(aj, fs, "Wk")),
                         "mtvv": float(comfort.mtvv(aj, fs, "Wk")),
                         "vdv": float(comfort.vdv(aj, fs, "Wk")),
                         "absorbed_W": float(comfort.absorbed_power(aj, fs)),
                         "peak_driver_g": float(np.abs(aj).max() / bt.G),
                         "peak_hull_g": float(np.abs(r["y_o_ddot"][j, :n]).max() / bt.G)})
    return pd.DataFrame(rows), models


def rq_metrics_figure(key: str, rq, lift: dict, top_kmh: float = 60.0):
    """VDV and MTVV, the crest factor and the driver's and centroid's peaks [g] against speed,
    one colour per road of ``rq`` (:func:`rq_crossing_metrics`), shaded from each road's
    lift-off speed ``lift[road]`` (a censored value [km/h]; nothing shaded if not reached) to
    ``top_kmh``, with ISO 2631-1's crest factor 9, NRMM's 2.5 g and the article's 3.2 g."""
    from trackmodel import comfort

    fig, axs = plt.subplots(1, 3, figsize=(9.5, 3.4))
    for name, c in zip(rq.road.unique(), ("C0", "C1", "C2", "C3")):
        d = rq[rq.road == name]
        axs[0].semilogy(d.speed_kmh, d.vdv, "o-", ms=3, color=c, label=f"{name} VDV")
        axs[0].semilogy(d.speed_kmh, d.mtvv, "s--", ms=3, color=c, label=f"{name} MTVV")
        axs[1].plot(d.speed_kmh, d.crest, "o-", ms=3, color=c, label=name)
        axs[2].plot(d.speed_kmh, d.peak_driver_g, "o-", ms=3, color=c, label=f"{name}, driver")
        axs[2].plot(d.speed_kmh, d.peak_hull_g, ":", color=c, label=f"{name}, centroid")
        for ax in axs:
            if lift[name].flag != "above":
                ax.axvspan(lift[name].bound_or_value, top_kmh, color=c, alpha=0.08, lw=0)
    axs[1].axhline(9, color="crimson", ls="--", lw=0.9, label="ISO 2631-1: 9")
    axs[1].set_ylim(0, 10)
    axs[2].axhline(comfort.OBSTACLE_LIMIT_G, color="crimson", ls="--", lw=0.9, label="NRMM 2.5 g")
    axs[2].axhline(3.2, color="crimson", ls=":", lw=0.9, label="article 3.2 g")
    axs[0].set_ylabel("VDV [m/s$^{1.75}$], MTVV [m/s²]")
    axs[1].set_ylabel("crest factor of $a_w$ [-]")
    axs[2].set_ylabel("peak driver acceleration [g]")
    for ax in axs:
        ax.set_xlabel("speed [km/h]")
        ax.legend(fontsize=7)
    bt.show(key, fig)


RQ_LIMIT_ROWS = {"lift_off": "lift-off (model validity)",
                 "obstacle_2p5g": "driver peak 2.5 g (NRMM obstacle)",
                 "centroid_3p2g": "centroid peak 3.2 g (article)",
                 "absorbed_6W": "absorbed power 6 W over the crossing"}
"""The ride-quality page's speed limits, key and table row."""


def rq_limits(rq, lift: dict) -> dict:
    """Per road of ``rq`` (:func:`rq_crossing_metrics`): the lift-off speed ``lift[road]`` and
    the speeds at which the driver's peak reaches 2.5 g, the centroid's 3.2 g and the absorbed
    power 6 W (:func:`trackmodel.comfort.crossing`, censored values [km/h]), keyed as
    :data:`RQ_LIMIT_ROWS`."""
    from trackmodel import comfort

    lim = {}
    for name in rq.road.unique():
        d = rq[rq.road == name]
        lim[name] = {"lift_off": lift[name],
                     "obstacle_2p5g": comfort.crossing(d.speed_kmh, d.peak_driver_g,
                                                       comfort.OBSTACLE_LIMIT_G),
                     "centroid_3p2g": comfort.crossing(d.speed_kmh, d.peak_hull_g, 3.2),
                     "absorbed_6W": comfort.crossing(d.speed_kmh, d.absorbed_W,
                                                     comfort.RIDE_LIMIT_W)}
    return lim


def rq_limits_table(lim: dict):
    """:func:`rq_limits` as a table: one row per limit (:data:`RQ_LIMIT_ROWS`), one column per
    road, each speed in words (:func:`trackmodel.reporting.censored_text`)."""
    import pandas as pd
    from trackmodel import reporting as rp

    return pd.DataFrame({n: {lab: rp.censored_text(lim[n][k]) for k, lab in RQ_LIMIT_ROWS.items()}
                         for n in lim})


def rq_comfort_rows(rq, speeds_kmh):
    """The rows of ``rq`` at ``speeds_kmh`` with the ISO 2631-1 Annex C comfort label of their
    W_k RMS (0.315, 0.63, 1, 1.6 and 2.5 m/s^2 bounds)."""
    import pandas as pd

    sel = rq[rq.speed_kmh.isin(speeds_kmh)].reset_index(drop=True)
    sel["ISO 2631-1 Annex C"] = pd.cut(
        sel.Wk_rms, [0, 0.315, 0.63, 1.0, 1.6, 2.5, np.inf],
        labels=["not uncomfortable", "a little uncomfortable", "fairly uncomfortable",
                "uncomfortable", "very uncomfortable", "extremely uncomfortable"]).astype(str)
    return sel


__all__ += ["rq_weightings", "rq_crossing_metrics", "rq_metrics_figure", "RQ_LIMIT_ROWS",
            "rq_limits", "rq_limits_table", "rq_comfort_rows"]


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


def results_table1_words(t1, uq: dict, hill_runs, this: str) -> dict:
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
        uq_moves=uq_moves_cell(uqc, "critical_speed_3p2g_kmh"),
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


def uq_contact_table(qc, paired, sep: dict, linear: dict, contact: dict, settings,
                     n_linear: int):
    """The two models side by side: per quantity of ``qc`` (the contact draws'
    :func:`trackmodel.uncertainty.quantile_table`) the linear model's 5-95 % interval over all
    ``n_linear`` draws and over the contact draws, the contact model's, its draws not reached,
    whether the intervals share a value (``sep``) and the paired changes [%] with the censored
    pairs counted (``paired``: :func:`uq_paired`). ``linear``, ``contact``: the draws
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
        "contact vs linear, per draw [%]": [rp.paired_change_cell(paired[k]) for k in qc.index]})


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


def limits_table(brackets: dict, onset: dict):
    """The limit speeds as a table: per ``(road, criterion)`` the speed found [km/h] (empty
    where censored), its bracket or its censored text, the bound and the flag; ``brackets``:
    per key the sweep interval ``(lo, hi)`` [km/h] of the crossing, ``onset``: the outcome in
    km/h."""
    import pandas as pd
    from trackmodel import reporting as rp

    rows = []
    for (name, crit), (b_lo, b_hi) in brackets.items():
        o = onset[(name, crit)]
        rows.append({"road": name, "criterion": crit.replace("_", "-"), "speed_kmh": o.value,
                     "bracket_kmh": f"{b_lo:.2f}-{b_hi:.2f}"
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


# ---- validity page: the lift-off onset searched from near zero, the dampers switched off -------
# The onset of notebooks/validity.md found on a fine sweep from near zero (the library's
# first_crossing with a geometric grid and a largest step), every lift-off window it brackets,
# and the same search on the set with each damper switched off.

FINE_FLOOR_KMH = 0.2
"""Lowest speed of the fine lift-off sweep [km/h] (below it, the rest limit of the page)."""
FINE_STEP_KMH = 0.05
"""Largest step of the fine lift-off sweep [km/h]."""


def damper_off_sets(p):
    """The set ``p`` with each damper switched off (``D_i = 0``, one station at a time) and,
    where it has more than one damper, with every damper off; returns the sets, their labels
    (``'station i'``, ``'all stations'``) and the label of the set without any damper."""
    sets, labels = [], []
    for i, d in enumerate(p.D):
        if d > 0:
            sets.append(p.replace(D=[0.0 if j == i else x for j, x in enumerate(p.D)]))
            labels.append(f"station {i + 1}")
    if len(labels) > 1:
        sets.append(p.replace(D=[0.0] * len(p.D)))
        labels.append("all stations")
    return sets, labels, (labels[-1] if labels else None)


def fine_lift_off(sets, road, top_kmh: float, floor_kmh: float = FINE_FLOOR_KMH,
                  step_kmh: float = FINE_STEP_KMH, n_geometric: int = 16, xtol_mps: float = 1e-3):
    """The lowest lift-off speed of each set on a sweep from near zero (one batched search).

    The sweep is :func:`trackmodel._tools.first_crossing`'s geometric grid of ``n_geometric``
    speeds from ``floor_kmh`` to ``top_kmh`` with points added wherever two are more than
    ``step_kmh`` apart; the criterion is that of :func:`trackmodel.validity.validity_limit_speed`
    (the smallest track force over its static share below zero). Returns a namespace:
    ``sweep_kmh`` (speeds), ``fails`` (sets x speeds, a wheel lifts), ``outcome`` (one
    :class:`~trackmodel.censored.Censored` per set [km/h]), ``windows`` (per set,
    :func:`trackmodel.reporting.lift_windows`), ``bracket_kmh`` (per set, the sweep interval
    of the first crossing), ``margin`` (sets x speeds, the force margin [-]), ``xtol_kmh``,
    ``floor_kmh``, ``top_kmh``."""
    from trackmodel import reporting as rp, validity as va
    from trackmodel._tools import first_crossing
    from trackmodel.censored import from_search

    def g(idx, v):
        return -va.validity_margins([sets[i] for i in idx], road, v)["force_margin"]

    lo, hi = floor_kmh / 3.6, top_kmh / 3.6
    r = first_crossing(g, len(sets), lo, hi, n_sweep=n_geometric, spacing="geometric",
                       max_step=step_kmh / 3.6, xtol=xtol_mps)
    V = r["sweep_v"] * 3.6
    fails = r["sweep_g"] >= 0
    outs = [from_search(bool(r["found"][j]), bool(r["below_at_v_min"][j]),
                        float(r["speed_mps"][j]), lo, hi).scaled(3.6) for j in range(len(sets))]
    return SimpleNamespace(sweep_kmh=V, fails=fails, outcome=outs, margin=-r["sweep_g"],
                           windows=[rp.lift_windows(V, f) for f in fails],
                           bracket_kmh=list(zip(r["bracket_lo"] * 3.6, r["bracket_hi"] * 3.6)),
                           xtol_kmh=xtol_mps * 3.6, floor_kmh=floor_kmh, top_kmh=top_kmh)


def fine_top_kmh(coarse) -> float:
    """Top of the fine sweep [km/h]: three times the coarse search's onset (``coarse``, a
    :class:`~trackmodel.censored.Censored` in km/h; its bound where censored), between 1 and
    100 km/h, so that the fine sweep covers every speed below the onset the coarse one found,
    and room above it for the sets that move it up."""
    return float(min(max(3.0 * coarse.bound_or_value, 1.0), 100.0))


def fine_sweep_frame(fine, labels):
    """The fine sweep as a long table: ``set`` (label), ``speed_kmh``, ``force_margin`` (the
    smallest track force over its static share [-]) and ``lifts`` (0/1)."""
    import pandas as pd

    return pd.concat([pd.DataFrame({"set": lab, "speed_kmh": fine.sweep_kmh,
                                    "force_margin": fine.margin[j],
                                    "lifts": fine.fails[j].astype(int)})
                      for j, lab in enumerate(labels)], ignore_index=True)


def fine_onset_table(fine, labels):
    """One row per set of the fine search: ``set``, ``lift_off_kmh`` (empty where censored),
    ``bound_kmh``, ``censored``, ``bracket_kmh`` (the sweep interval of the first crossing,
    or the bound in words) and ``windows`` (lift-off windows on the sweep)."""
    import pandas as pd
    from trackmodel import reporting as rp

    return pd.DataFrame([{"set": lab, "lift_off_kmh": o.value, "bound_kmh": o.bound,
                          "censored": o.flag if o.censored else "",
                          "bracket_kmh": f"{b[0]:.3f}-{b[1]:.3f}" if o.flag == "exact"
                          else rp.censored_text(o, digits=3),
                          "windows": len(w)}
                         for lab, o, b, w in zip(labels, fine.outcome, fine.bracket_kmh,
                                                 fine.windows)])


def fine_sweep_figure(key: str, df):
    """The force margin [-] of each set of :func:`fine_sweep_frame` against speed [km/h], the
    lift-off line at zero; a marker at every sweep speed, so the grid shows."""
    fig, ax = plt.subplots(figsize=(7, 3.4))
    for k, (lab, d) in enumerate(df.groupby("set", sort=False)):
        ax.plot(d.speed_kmh, d.force_margin, ".-", ms=3, lw=1, color=f"C{k}", label=lab)
    ax.axhline(0, color="crimson", lw=0.9)
    ax.set_xscale("log")
    ax.set_xlabel("speed [km/h] (log scale)")
    ax.set_ylabel("min $P_{tot,i}$ / static share [-]")
    ax.legend(fontsize=7.5)
    bt.show(key, fig)


def cause_table(of, p):
    """The forces on the most tensile wheel at the onset (``of``:
    :func:`trackmodel.validity.onset_forces`; ``p`` the set), with the static track load
    (the spring's preload plus the wheel's weight) apart from the dynamic terms that unload
    it: a frame indexed by term, column ``force [N]``; the dynamic terms and the static load
    sum to the total track force."""
    import pandas as pd
    from trackmodel.params import G

    st = of["station"] - 1
    w = of["wheel_terms"]
    weight = float(p.M_w[st]) * G
    spring = w["suspension spring k (static + dynamic)"]
    inertia = w["inertia and weight M_w (y_w'' + g)"]
    kw = of["track_terms"]["track spring K_w (static + dynamic)"]
    rows = {"static track load (spring preload + wheel weight)": of["static_N"],
            "  of which the spring's static preload": of["preload_N"],
            "  of which the wheel's weight M_w g": weight,
            "suspension spring k, dynamic part": spring - of["preload_N"],
            "suspension damper D": w["suspension damper D"],
            "wheel inertia M_w y_w''": inertia - weight,
            "track spring K_w, dynamic part": kw - of["static_N"],
            "track damper D_w": of["track_terms"]["track damper D_w"],
            "total track force P_tot": of["total_N"]}
    return pd.DataFrame({"force [N]": rows})


__all__ += ["FINE_FLOOR_KMH", "FINE_STEP_KMH", "damper_off_sets", "fine_lift_off",
            "fine_top_kmh", "fine_sweep_frame", "fine_onset_table", "fine_sweep_figure",
            "cause_table"]


# ---- uncertainty page: paired model comparisons over every draw, censored ones counted ---------
# The contact-vs-linear changes of notebooks/uncertainty.md with the censored pairs of draws
# (not reached by one model or both) counted, and each quantity's change against the spread of
# the unknowns judged draw by draw.

def uq_paired(linear: dict, contact: dict, settings, csettings) -> dict:
    """Per quantity of ``contact``, :func:`trackmodel.reporting.paired_counts` of the same draws
    censored (:func:`trackmodel.uncertainty.censor`; ``settings`` of the linear, ``csettings``
    of the contact study; draws [km/h] or [m/s²])."""
    from trackmodel import reporting as rp, uncertainty as uq

    return {k: rp.paired_counts(uq.censor(k, linear[k][:len(v)], settings),
                                uq.censor(k, v, csettings)) for k, v in contact.items()}


def uq_shift(linear: dict, contact: dict, width: dict, settings, csettings) -> dict:
    """Per quantity whose ``width`` (the linear 5-95 % interval over all draws) is finite, the
    ``|contact - linear|`` of every pair of draws exact in both models over that width [-]."""
    from trackmodel import uncertainty as uq

    out = {}
    for k, v in contact.items():
        if np.isfinite(width[k]):
            a, b = uq.censor(k, linear[k][:len(v)], settings), uq.censor(k, v, csettings)
            out[k] = np.array([abs(y.value - x.value) / width[k] for x, y in zip(a, b)
                               if x.flag == y.flag == "exact"], float)
    return out


def uq_paired_frame(paired: dict):
    """The censored pairs of each quantity as columns for ``intervals_contact.csv``:
    ``n_both`` (exact in both models), ``n_contact_only``, ``n_linear_only``, ``n_neither``
    and ``n_changed_1pct`` (pairs exact in both changing by more than 1 %)."""
    import pandas as pd

    return pd.DataFrame({k: {"n_both": pc["n_exact"], "n_contact_only": pc["other_only"],
                             "n_linear_only": pc["linear_only"], "n_neither": pc["neither"],
                             "n_changed_1pct": pc["n_changed"]} for k, pc in paired.items()}).T


__all__ += ["uq_paired", "uq_shift", "uq_paired_frame"]


# ---- results page: the contact model's change over the draws, censored pairs counted ---------
def uq_moves_cell(uqc: dict, key: str) -> str:
    """How the contact model moves ``key`` over the uncertainty page's paired draws, as
    :func:`trackmodel.reporting.paired_change_cell`: the range over the draws both models reach
    [%], then the censored pairs counted (``uqc``: the ``contact`` part of that page's metrics,
    its ``change_pct`` range and its ``paired`` counts)."""
    from trackmodel import reporting as rp

    ch, pc = uqc["change_pct"][key], uqc["paired"][key]
    return rp.paired_change_cell({"pct": np.array([ch["change_lo_pct"], ch["change_hi_pct"]]),
                                  "n_exact": pc["n_both"], "other_only": pc["n_contact_only"],
                                  "linear_only": pc["n_linear_only"], "neither": pc["n_neither"]})


__all__ += ["uq_moves_cell"]

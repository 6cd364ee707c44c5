"""Figures, tables and glued words of the contact page, ``notebooks/contact.md``.

They keep the page readable as text: the page calls one short function per figure or table.

Not part of the trackmodel library: the glue between the library and the page's text (the
numbers come from the library, the wording from :mod:`trackmodel.reporting`). Units: SI inside.
"""
from __future__ import annotations

from types import SimpleNamespace

import matplotlib.pyplot as plt
import numpy as np

import booktools as bt

__all__ = ["save_crossings", "crossing_figure", "hull_accel_figure", "airborne_table",
           "crossings_words", "table1_both_models", "table1_wide", "critical_both_models",
           "critical_wide", "table1_words", "envelope_radii", "envelope_radii_wide",
           "envelope_radii_json"]


def save_crossings(R, LIN, speeds_kmh) -> list[SimpleNamespace]:
    """Save and return the data of each crossing of the contact page.

    Per speed ``v`` [km/h] (case ``k`` of the contact response ``R`` and the linear response
    ``LIN`` on the same grid): ``fig_crossing_v<v>.csv`` (road, wheel heights [m] and track
    forces [N] of both models, 1 ms), ``switches_v<v>.csv`` (:meth:`trackmodel.Response.switch_table`)
    and ``fig_hull_accel_v<v>.csv`` (hull acceleration of both models [m/s^2], 1 ms), each up to
    :meth:`trackmodel.Response.crossing_end_s`. Returns one namespace per speed: ``speed_kmh``,
    ``t_plot`` [s], ``cross``, ``switches``, ``acc`` (the frames) and ``air`` (the airborne spans,
    :meth:`trackmodel.Response.airborne_intervals`).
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
    hits (and the rebound-stop and damper-limit ones, for a set that has them); ``crossings``
    from :func:`save_crossings`."""
    from trackmodel import reporting as rp

    txt, p = [], R.params[0]                  # one set, at every speed
    for k, c in enumerate(crossings):
        first = c.switches[c.switches.event == "leaves the ground"].head(1)
        txt.append(rp.crossing_switches_text(
            c.speed_kmh, len(c.switches),
            (int(first.station.iloc[0]), float(first.t_s.iloc[0]),
             float(first.road_position_m.iloc[0])) if len(first) else None,
            float(R.airborne_s[k].sum()), int(R.bump_stop_hits[k].sum()),
            int(R.rebound_stop_hits[k].sum()) if p.has_rebound_stop else None,
            int(R.damper_limit_hits[k].sum()) if p.has_damper_limit else None))
    return " ".join(txt)


def table1_both_models(p, roads: dict, speeds_kmh):
    """Table 1 of both models on each road: one row per road, model and speed [km/h] with the
    extrema ``min``/``max`` [m/s^2], ``settling_s`` [s], and for the contact model the summed
    ``airborne_s`` [s], the time of its maximum ``t_max_s`` and of its first switch
    ``t_first_switch_s`` [s]. Also returns, per speed, whether the linear model's total track
    force turns tensile on the first road."""
    import pandas as pd
    from trackmodel import simulate
    from trackmodel.metrics import settling_time

    V = np.asarray(speeds_kmh) / 3.6
    rows, tensile = [], None
    for path, rd in roads.items():
        L1, C1 = simulate(p, rd, V), simulate(p, rd, V, model="unilateral")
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
    from trackmodel.metrics import critical_speed

    crit = []
    for path, rd in roads.items():
        lims = [lim * bt.G for lim in bt.LIMITS_G]
        lin = [cs.outcome_kmh for cs in critical_speed(p, rd, lims)]
        # the contact sweep stops at the first speed over both limits: the same crossings
        con = [cs.outcome_kmh for cs in critical_speed(p, rd, lims, model="unilateral",
                                                       progressive=True)]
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
    model's peak against the linear model's (:func:`trackmodel.reporting.peak_pair_text`), the
    counted effects (:func:`trackmodel.reporting.contact_effects_text`) and per limit the
    critical speeds (:func:`trackmodel.reporting.critical_pair_text`), on the point road."""
    from trackmodel import reporting as rp

    pk = t1.assign(peak=np.maximum(t1["max"].abs(), t1["min"].abs()))
    pt = pk[pk.road == "point"].pivot(index="speed_kmh", columns="model", values="peak")
    lines = [rp.peak_pair_text(vk, pt.loc[vk, "contact"], pt.loc[vk, "linear"])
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


def envelope_radii(p, road, radii_m, crit):
    """The critical speeds of both models on the wheel envelope at the set's own radius and at
    each other radius of ``radii_m`` [m] (the set with its ``wheel_radius`` replaced,
    ``road.envelope(wheel_radius)``, searched by :func:`critical_both_models`); the own radius's
    rows are taken from ``crit`` (that function's result on this page, its ``'envelope'``
    road), not searched again.

    Returns
    -------
    tuple
        The radii [m], increasing, and a DataFrame of :func:`critical_both_models`' rows with a
        ``radius_m`` column [m] in place of ``road``.
    """
    import pandas as pd

    own = crit[crit.road == "envelope"].assign(radius_m=p.wheel_radius)
    parts = [own]
    for r in sorted(set(map(float, radii_m)) - {float(p.wheel_radius)}):
        q = p.replace(wheel_radius=float(r), name=p.name)
        parts.append(critical_both_models(q, {"envelope": road.envelope(q.wheel_radius)})
                     .assign(radius_m=float(r)))
    env = pd.concat(parts, ignore_index=True).drop(columns="road").sort_values(
        "radius_m", kind="stable", ignore_index=True)      # linear, then contact, per radius
    cols = ["radius_m"] + [c for c in env.columns if c != "radius_m"]
    return sorted({float(r) for r in env.radius_m}), env[cols]


def envelope_radii_wide(env):
    """:func:`envelope_radii`' rows as one row per radius and model, each limit's critical speed
    in words (:func:`trackmodel.reporting.censored_text`)."""
    from trackmodel import reporting as rp

    cw = env.assign(text=[rp.censored_text(c, digits=2) for c in env.c]).pivot_table(
        index=["radius_m", "model"], columns="limit_g", values="text", aggfunc="first",
        sort=False)
    cw.columns = [f"critical speed at {c:g} g" for c in cw.columns]
    cw.index.names = ["wheel radius [m]", "model"]
    return cw


def envelope_radii_json(radii, env, claim_kmh: float, verdict: str) -> dict:
    """The radius study for ``metrics.json``: the radii [m], the claim [km/h] and its verdict,
    and each critical speed as ``{"value", "bound", "censored"}`` [km/h], keyed
    ``R<radius>_<model>_<limit>g_kmh``."""
    return {"radii_m": list(radii), "claim_kmh": claim_kmh, "verdict": verdict,
            "critical_speed_kmh": {f"R{r:g}_{m}_{lim:g}g_kmh": c.to_json()
                                   for r, m, lim, c in env[["radius_m", "model", "limit_g", "c"]]
                                   .itertuples(index=False)}}


# -- what a damper limit and a rebound stop would change (issue 20, items 2 and 5) ------------
__all__ += ["limits_table", "limits_words", "limits_json"]


def _labels(study, short: bool = False) -> list[str]:
    from trackmodel import reporting as rp

    return [rp.limit_variant_label(r.knee_mps, r.blowoff_ratio, r.rebound_travel_m,
                                   r.rebound_stiffness_Npm, short=short)
            for r in study.table.itertuples()]


def _num(values, scale: float = 1.0) -> str:
    """One value, or the range of a set's per-station values, to 3 significant digits."""
    lo, hi = (f"{float(x) / scale:.3g}" for x in (np.min(values), np.max(values)))
    return lo if lo == hi else f"{lo}-{hi}"


def limits_table(study, p):
    """:func:`trackmodel.limits.limits_study`'s table as the page shows it: one row per variant
    (its kind in words, every one but the set's an assumption), the values used (the set's own
    where a variant keeps them, "none" where the set has none; 3 significant digits), the peak
    |hull acceleration| per speed [m/s^2, 0.1], each number as text (show it with
    ``md_table(..., floatfmt="")``, which prints a number as written), the critical speed in words
    (:func:`trackmodel.reporting.censored_text`) and the engagements of each kind, summed over
    the stations and speeds; ``p`` the set."""
    import pandas as pd
    from trackmodel import reporting as rp

    t = study.table
    own = dict(zip(("knee_mps", "blowoff_ratio", "rebound_travel_m", "rebound_stiffness_Npm"),
                   (p.damper_knee_velocity, p.damper_blowoff_ratio, p.rebound_travel,
                    p.rebound_stiffness)))
    cols = {"knee_mps": ("damper knee [m/s]", 1.0), "blowoff_ratio": ("blow-off ratio", 1.0),
            "rebound_travel_m": ("rebound travel [m]", 1.0),
            "rebound_stiffness_Npm": ("rebound stiffness [MN/m]", 1e6)}
    out = pd.DataFrame({"variant": _labels(study, short=True)})
    for key, (label, scale) in cols.items():
        mine = "none" if own[key] is None else _num(own[key], scale)
        out[label] = [mine if np.isnan(x) else _num([x], scale) for x in t[key]]
    for v in study.speeds_kmh:
        out[f"peak at {v:g} km/h [m/s²]"] = [f"{x:.1f}" for x in t[f"peak_v{v:g}"]]
    out[f"critical speed at {study.limit_g:g} g"] = [rp.censored_text(c) for c in t.c]
    out["damper-limit engagements"] = t.damper_limit_hits.astype(str)
    out["rebound-stop engagements"] = t.rebound_stop_hits.astype(str)
    out["bump-stop engagements"] = t.bump_stop_hits.astype(str)
    return out.set_index("variant")


def limits_words(study, speed_kmh: float = 25.0, threshold_pct: float = 1.0) -> str:
    """What each assumed variant changes against the set as it is, in words
    (:func:`trackmodel.reporting.limit_change_text`, one sentence each, with the speeds at which
    its peak turns downward where the set's is upward), then whether any
    changes the peak at ``speed_kmh`` [km/h] by more than ``threshold_pct`` [%] or moves the
    critical speed (:func:`trackmodel.reporting.limits_unchanged_clause`)."""
    from trackmodel import reporting as rp

    t, labels = study.table, _labels(study)
    base = t.iloc[0]
    peaks = [{v: r[f"peak_v{v:g}"] for v in study.speeds_kmh} for _, r in t.iterrows()]
    txt, pcts, orders = [], [], []
    def down(r, v):                  # the peak at v is the minimum (downward)
        return -r[f"min_v{v:g}"] > r[f"max_v{v:g}"]

    for k in range(1, len(t)):
        r = t.iloc[k]
        turned = [(v, r[f"min_v{v:g}"]) for v in study.speeds_kmh if down(r, v)
                  and not down(base, v)]
        txt.append(rp.limit_change_text(labels[k], speed_kmh, peaks[0], peaks[k], study.limit_g,
                                        base.c, r.c,
                                        int(r.damper_limit_hits + r.rebound_stop_hits),
                                        turned_down=turned))
        pcts.append(rp.pct_diff(peaks[k][speed_kmh], peaks[0][speed_kmh]))
        orders.append(rp.censored_order(r.c, base.c, 0.05))
    txt.append(rp.limits_unchanged_clause(pcts, orders, speed_kmh, study.limit_g, threshold_pct))
    return " ".join(txt)


def limits_json(study, speed_kmh: float = 25.0) -> dict:
    """The study for ``metrics.json`` (the results page reads it back): the speeds [km/h], the
    limit [g], the basis of the variants, and per variant its label, values, peaks [m/s^2],
    hits and critical speed as ``{"value", "bound", "censored"}`` [km/h]."""
    t, labels = study.table, _labels(study)
    keep = [c for c in t.columns if c != "c"]
    return {"speeds_kmh": list(study.speeds_kmh), "limit_g": study.limit_g,
            "focus_speed_kmh": speed_kmh, "v_damper_mps": study.v_damper_mps,
            "travel_m": study.travel_m, "travel_basis": study.travel_basis,
            "variants": [dict({k: r[k] for k in keep}, label=lab, critical=r.c.to_json())
                         for lab, (_, r) in zip(labels, t.iterrows())]}

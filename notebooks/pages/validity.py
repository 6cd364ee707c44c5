"""Figures, tables and glued words of the validity page, ``notebooks/validity.md``.

They keep the page readable as text: the page calls one short function per figure or table.

Not part of the trackmodel library: the glue between the library and the page's text (the
numbers come from the library, the wording from :mod:`trackmodel.reporting`). Units: SI inside.
"""
from __future__ import annotations

from types import SimpleNamespace

import matplotlib.pyplot as plt
import numpy as np

import booktools as bt
from trackmodel.constants import LIFT_OFF_FLOOR_KMH

__all__ = ["hill_forces_frame", "hill_forces_figure", "margins_frame", "margins_figure",
           "limits_table", "scaled_sets", "sensitivity_frame", "sensitivity_figure",
           "FINE_FLOOR_KMH", "FINE_STEP_KMH", "damper_off_sets", "fine_lift_off", "fine_top_kmh",
           "fine_sweep_frame", "fine_onset_table", "fine_sweep_figure", "cause_table"]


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
    per key the sweep interval ``(lo, hi)`` [km/h] of the crossing (None for an onset at rest),
    ``onset``: the outcome in km/h."""
    import pandas as pd
    from trackmodel import reporting as rp

    rows = []
    for name, crit in brackets:
        o = onset[(name, crit)]
        rows.append({"road": name, "criterion": crit.replace("_", "-"), "speed_kmh": o.value,
                     "bracket_kmh": rp.bracket_text(o, brackets[(name, crit)], digits=2),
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


FINE_FLOOR_KMH = LIFT_OFF_FLOOR_KMH
"""Lowest speed of the fine lift-off sweep [km/h]: the one floor of every lift-off search
(:data:`trackmodel.constants.LIFT_OFF_FLOOR_KMH`, the uncertainty study's too)."""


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
    """The lowest lift-off speed of each set on a sweep from near zero (one batched search), or
    0 (exact) for a set that lifts a wheel at rest.

    A set whose vehicle at rest on ``road`` already has a negative margin
    (:func:`trackmodel.validity.rest_minimum`, ``margin < 0``) lifts a wheel at any speed
    however low: its onset is ``exact(0.0)`` and its bracket None; it stays in the sweep, whose
    margins still show how it changes with speed. The sweep is
    :func:`trackmodel.search.first_crossing`'s geometric grid of ``n_geometric`` speeds from
    ``floor_kmh`` to ``top_kmh`` with points added wherever two are more than ``step_kmh``
    apart; the criterion is that of :func:`trackmodel.validity.validity_limit_speed` (the
    smallest track force over its static share below zero). Returns a namespace:
    ``sweep_kmh`` (speeds), ``fails`` (sets x speeds, a wheel lifts), ``outcome`` (one
    :class:`~trackmodel.censored.Censored` per set [km/h]), ``windows`` (per set,
    :func:`trackmodel.reporting.lift_windows`), ``bracket_kmh`` (per set, the sweep interval
    of the first crossing; None at rest), ``margin`` (sets x speeds, the force margin [-]),
    ``searched`` (per set, the search's own outcome, at rest too), ``rest`` (per set,
    :func:`trackmodel.validity.rest_minimum`), ``at_rest`` (per set, its margin < 0),
    ``xtol_kmh``, ``floor_kmh``, ``top_kmh``."""
    from trackmodel import reporting as rp, validity as va
    from trackmodel.censored import exact
    from trackmodel.search import first_crossing

    def g(idx, v):
        return -va.validity_margins([sets[i] for i in idx], road, v)["force_margin"]

    lo, hi = floor_kmh / 3.6, top_kmh / 3.6
    r = first_crossing(g, len(sets), lo, hi, n_sweep=n_geometric, spacing="geometric",
                       max_step=step_kmh / 3.6, xtol=xtol_mps)
    V = r.sweep_v * 3.6
    fails = r.sweep_g >= 0
    rest = [va.rest_minimum(q, road) for q in sets]
    at_rest = [m["lifts_at_rest"] for m in rest]
    searched = [r.outcome(j).scaled(3.6) for j in range(len(sets))]
    outs = [exact(0.0) if still else o for still, o in zip(at_rest, searched)]
    brackets = [None if still else b
                for still, b in zip(at_rest, zip(r.bracket_lo * 3.6, r.bracket_hi * 3.6))]
    return SimpleNamespace(sweep_kmh=V, fails=fails, outcome=outs, margin=-r.sweep_g,
                           windows=[rp.lift_windows(V, f) for f in fails], bracket_kmh=brackets,
                           searched=searched, rest=rest, at_rest=at_rest,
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
    """One row per set of the fine search: ``set``, ``lift_off_kmh`` (empty where censored; 0
    at rest), ``bound_kmh``, ``censored``, ``bracket_kmh`` (the sweep interval of the first
    crossing, the bound in words, or that a wheel lifts at rest) and ``windows`` (lift-off
    windows on the sweep)."""
    import pandas as pd
    from trackmodel import reporting as rp

    return pd.DataFrame([{"set": lab, "lift_off_kmh": o.value, "bound_kmh": o.bound,
                          "censored": o.flag if o.censored else "",
                          "bracket_kmh": rp.bracket_text(o, b, digits=3),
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
    return pd.DataFrame({"force [N]": rows}).rename_axis("term")

"""Figures, tables and glued words of the ride quality page, ``notebooks/ride_quality.md``.

They keep the page readable as text: the page calls one short function per figure or table.

Not part of the trackmodel library: the glue between the library and the page's text (the
numbers come from the library, the wording from :mod:`trackmodel.reporting`). Units: SI inside.
"""
from __future__ import annotations


import matplotlib.pyplot as plt
import numpy as np

import booktools as bt

__all__ = ["rq_weightings", "rq_crossing_metrics", "rq_metrics_figure", "RQ_LIMIT_ROWS",
           "rq_limits", "rq_limits_table", "rq_comfort_rows", "RQ_WORDS"]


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
    the model of the runs (:attr:`trackmodel.Response.model`)."""
    import pandas as pd
    from trackmodel import comfort, simulate

    span = p.L[0] - p.L[-1]            # first-to-last station length [m]
    rows, models = [], {}
    for name, road in roads.items():
        r = simulate(p, road, speeds_kmh / 3.6, t_end=(road.x[-1] + span) / (speeds_kmh[0] / 3.6)
                     + 2.5, outputs=["y_o_ddot", "theta_ddot"])
        models[name] = r.model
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


RQ_WORDS = {"Wk_rms": "W_k RMS [m/s²]", "crest": "crest factor [-]", "mtvv": "MTVV [m/s²]",
            "vdv": "VDV [m/s^1.75]"}
"""The comfort metrics' column names (:func:`rq_crossing_metrics`) in words with units, for the
table shown (the CSV keeps the code names; the other columns :func:`booktools.label_words`
puts in words)."""


def rq_limits_table(lim: dict):
    """:func:`rq_limits` as a table: one row per limit (:data:`RQ_LIMIT_ROWS`), one column per
    road, each speed in words (:func:`trackmodel.reporting.censored_text`)."""
    import pandas as pd
    from trackmodel import reporting as rp

    return pd.DataFrame({n: {lab: rp.censored_text(lim[n][k]) for k, lab in RQ_LIMIT_ROWS.items()}
                         for n in lim}).rename_axis("limit")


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

"""Figures, tables and glued words of the model pages (standard inputs, hill, terrain) alike.

They keep the page readable as text: the page calls one short function per figure or table.

Not part of the trackmodel library: the glue between the library and the page's text (the
numbers come from the library, the wording from :mod:`trackmodel.reporting`). Units: SI inside.
"""
from __future__ import annotations


import matplotlib.pyplot as plt
import numpy as np

import booktools as bt

__all__ = ["panels", "variants_table", "contact_sentence"]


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


def variants_table(models: dict):
    """The four model variants of :func:`trackmodel.pipeline.compare_models` side by side:
    extrema [m/s^2], peak [g], settling time [s], switches (contact, stops and damper limits: a
    whole number), summed
    airborne time [s]; one row a model (index ``model``)."""
    import pandas as pd

    return pd.DataFrame({name: {"min accel [m/s²]": v["hull_accel_min"],
                                "max accel [m/s²]": v["hull_accel_max"],
                                "peak [g]": v["hull_accel_peak_g"],
                                "settling time [s]": v["settling_time"],
                                "switches (contact, stops, limits)": v.get("n_switches", 0),
                                "wheels airborne, summed [s]": sum(v.get("airborne_s", [0]))}
                         for name, v in models.items()}).T.rename_axis("model").astype(
                             {"switches (contact, stops, limits)": int})   # a count prints as one


def contact_sentence(models: dict, speed_kmh: float) -> str:
    """What the contact model changes at this speed, in words (:mod:`trackmodel.reporting`)."""
    from trackmodel import reporting as rp

    lin, con = models["linear"], models["contact"]
    hits = [sum(con.get(k, [0])) for k in ("bump_stop_hits", "rebound_stop_hits",
                                           "damper_limit_hits")]
    sw = rp.switches_text(con["n_switches"], *hits)
    if con.get("lift_off"):
        lift = f"lets wheels leave the ground ({sw}); "
    else:
        lift = "keeps every wheel on the ground" + (f" ({sw}); " if con["n_switches"] else "; ")
    ch = {k: rp.pct_range([rp.pct_diff(con[k], lin[k])])
          for k in ("hull_accel_max", "hull_accel_min", "settling_time")}
    return (f"At {speed_kmh:g} km/h the contact model {lift}its maximum hull acceleration "
            f"differs from the linear model's by {ch['hull_accel_max']}, its minimum by "
            f"{ch['hull_accel_min']} and its settling time by {ch['settling_time']}.")

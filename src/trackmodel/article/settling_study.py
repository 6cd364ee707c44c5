r"""Which settling-time definition, if any, reproduces the article's 3.53, 2.0, 1.69, 1.54 s?

The article reports settling times for the hill at 10, 25, 30 and 40 km/h (Table 1; Table 2
repeats them) but never defines them.  This module computes the usual definitions on the model's
response and compares each with the article's four numbers.

Definitions tried (all on an output measured from the static equilibrium, final value 0):

* **relative band** -- the last time :math:`|y| > b\,\max|y|` with ``b`` = 2 % (MATLAB's
  ``stepinfo``/``lsiminfo`` default) or 5 %, measured from station 1's first contact with the
  hill (``t = 0``);
* **relative band with a lead-in** -- the same, but measured from the start of a simulation that
  began before the contact: either a constant lead-in time :math:`t_\ell` or a constant lead-in
  distance :math:`d` (time :math:`d/V`).  The lead-in is unknown and is *fitted* to the four
  numbers (one free constant, closed-form least squares), so agreement is partly by
  construction and is reported as such;
* **absolute band** -- the last time :math:`|y| >` 0.05, 0.1, 0.2, 0.5 or 1 m/s^2, from contact;
* the same relative bands on the hull **bounce displacement** ``y_o`` (section 9 says the
  displacements "become stable in less than 3 seconds").

The settling times themselves come from :func:`trackmodel.metrics.settling_time`.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import pandas as pd

from ..inputs import RoadProfile
from ..metrics import settling_time
from ..params import VehicleParams
from ..solver import simulate
from .tables import TABLE1

__all__ = ["SettlingDefinition", "DEFINITIONS", "settling_table", "study", "verdict"]


@dataclass(frozen=True)
class SettlingDefinition:
    """One settling-time definition.

    ``signal``: output name; ``band``: relative band (fraction of the peak) or None;
    ``absolute``: absolute band in the signal's unit or None; ``lead``: ``None`` (from first
    contact), ``'time'`` (fitted constant lead-in time) or ``'distance'`` (fitted lead-in
    distance).
    """

    name: str
    signal: str = "y_o_ddot"
    band: float | None = 0.05
    absolute: float | None = None
    lead: str | None = None


DEFINITIONS: tuple[SettlingDefinition, ...] = (
    SettlingDefinition("2 % of peak |a|, from contact", band=0.02),
    SettlingDefinition("5 % of peak |a|, from contact", band=0.05),
    SettlingDefinition("2 % of peak |a|, fitted lead-in time", band=0.02, lead="time"),
    SettlingDefinition("5 % of peak |a|, fitted lead-in time", band=0.05, lead="time"),
    SettlingDefinition("2 % of peak |a|, fitted lead-in distance", band=0.02, lead="distance"),
    SettlingDefinition("5 % of peak |a|, fitted lead-in distance", band=0.05, lead="distance"),
    SettlingDefinition("|a| < 0.05 m/s^2, from contact", band=None, absolute=0.05),
    SettlingDefinition("|a| < 0.1 m/s^2, from contact", band=None, absolute=0.1),
    SettlingDefinition("|a| < 0.2 m/s^2, from contact", band=None, absolute=0.2),
    SettlingDefinition("|a| < 0.5 m/s^2, from contact", band=None, absolute=0.5),
    SettlingDefinition("|a| < 1 m/s^2, from contact", band=None, absolute=1.0),
    SettlingDefinition("2 % of peak |y_o|, from contact", signal="y_o", band=0.02),
    SettlingDefinition("5 % of peak |y_o|, from contact", signal="y_o", band=0.05),
)
"""The definitions compared by :func:`study`."""


def _lead_fit(ts: np.ndarray, target: np.ndarray, V: np.ndarray, lead: str):
    """Least-squares lead-in: constant time (s) or constant distance (m)."""
    r = target - ts
    if lead == "time":
        c = float(np.mean(r))
        return c, ts + c
    w = 1.0 / V
    c = float(np.sum(r * w) / np.sum(w * w))
    return c, ts + c * w


def settling_table(p: VehicleParams, road: RoadProfile,
                   speeds_kmh: Sequence[float] = TABLE1.speeds_kmh,
                   definitions: Sequence[SettlingDefinition] = DEFINITIONS,
                   target: Sequence[float] = TABLE1.settling_s, t_end: float = 10.0,
                   dt: float = 1e-3):
    """Settling times of one parameter set under every definition, beside the article's.

    All speeds in one batched simulation; the settling times are those of
    :func:`trackmodel.metrics.settling_time` (final value 0), the targets those of the article's
    Table 1.

    Parameters
    ----------
    p : VehicleParams
        Parameter set (SI units).
    road : RoadProfile
        Road height over distance [m] (the article's hill, for a comparison with Table 1).
    speeds_kmh : sequence of float
        Speeds [km/h], > 0 (default Table 1's 10, 25, 30, 40 km/h).
    definitions : sequence of SettlingDefinition
        Definitions to evaluate (default :data:`DEFINITIONS`).
    target : sequence of float
        Settling times to compare with [s], one per speed (default Table 1's).
    t_end : float
        Simulated time [s], > 0 (default 10 s).
    dt : float
        Output step [s], > 0 (default 1 ms).

    Returns
    -------
    pandas.DataFrame
        One row per definition: the settling time at each speed [s] (``T@<v>``), ``lead_in``
        (fitted lead-in: s for ``'time'``, m for ``'distance'``, else NaN), ``rms_error_s``,
        ``max_abs_error_s``, ``max_rel_error_pct`` against ``target``.
    """
    V = np.asarray(speeds_kmh, float) / 3.6
    target = np.asarray(target, float)
    sig = sorted({d.signal for d in definitions})
    r = simulate(p, road, V, t_end=t_end, dt=dt, outputs=sig)
    rows = []
    for d in definitions:
        y = r[d.signal]
        if d.absolute is not None:
            ts = settling_time(r.t, y, absolute=d.absolute)
        else:
            ts = settling_time(r.t, y, band=d.band)
        lead = np.nan
        if d.lead is not None:
            lead, ts = _lead_fit(ts, target, V, d.lead)
        err = ts - target
        row = {"definition": d.name}
        row.update({f"T@{v:g}": float(t) for v, t in zip(speeds_kmh, ts)})
        row.update(lead_in=lead, rms_error_s=float(np.sqrt(np.mean(err ** 2))),
                   max_abs_error_s=float(np.abs(err).max()),
                   max_rel_error_pct=float(100 * np.abs(err / target).max()))
        rows.append(row)
    return pd.DataFrame(rows)


def study(sets: dict[str, tuple[VehicleParams, RoadProfile]], **kw):
    """:func:`settling_table` for several (label -> (params, road)) cases, stacked, with the
    article's row first.

    Parameters
    ----------
    sets : dict of str to (VehicleParams, RoadProfile)
        Case label -> parameter set (SI units) and road height over distance [m].
    **kw
        Keyword arguments of :func:`settling_table` (``speeds_kmh`` [km/h], ``definitions``,
        ``target`` [s], ``t_end`` [s], ``dt`` [s]).

    Returns
    -------
    pandas.DataFrame
        A first row ``set = 'article (Table 1)'``, ``definition = 'undefined'`` with the printed
        settling times [s], then the rows of :func:`settling_table` for each case, with a
        ``set`` column holding its label.
    """
    art = {"set": "article (Table 1)", "definition": "undefined"}
    art.update({f"T@{v:g}": t for v, t in zip(TABLE1.speeds_kmh, TABLE1.settling_s)})
    parts = [pd.DataFrame([art])]
    for lab, (p, road) in sets.items():
        df = settling_table(p, road, **kw)
        df.insert(0, "set", lab)
        parts.append(df)
    return pd.concat(parts, ignore_index=True)


def verdict(table, tolerance_pct: float = 10.0) -> dict:
    """The definition that comes closest, and whether any reproduces all four numbers within
    ``tolerance_pct`` without a fitted constant.

    Parameters
    ----------
    table : pandas.DataFrame
        A table of :func:`settling_table` or :func:`study` (the ``'undefined'`` article row is
        skipped).
    tolerance_pct : float
        Largest relative error [%] at every speed for a definition to count as reproducing the
        article (default 10 %).

    Returns
    -------
    dict
        ``best`` (row of the smallest rms error among definitions without a fitted lead-in),
        ``best_any`` (including fitted lead-ins), ``reproduced`` (list of definitions, without
        fitted constants, within the tolerance at every speed).
    """
    t = table[table["definition"] != "undefined"]
    nofit = t[t["lead_in"].isna()]
    best = nofit.loc[nofit["rms_error_s"].idxmin()]
    best_any = t.loc[t["rms_error_s"].idxmin()]
    ok = nofit[nofit["max_rel_error_pct"] <= tolerance_pct]
    return {"best": best, "best_any": best_any,
            "reproduced": list(zip(ok["set"], ok["definition"])) if "set" in ok else
            list(ok["definition"])}

r"""The article's numerics: how much of each gap its probable numerical methods explain.

The article computes its responses by a "rectangular pulse series" (section 7: the input held
constant over each time step, a zero-order hold) and reads its peaks off the computed time
series; it gives neither the step nor the output spacing.  Both lower the magnitude of a peak
against the exact response of the same linear model:

* **output sampling**: the largest *sample* of an exactly computed response at a spacing ``h``
  misses the true peak between samples (the hill's peaks sit on the ramp corners, where the
  acceleration jumps, so the loss is first order in ``h``);
* **rectangular pulses** (:func:`trackmodel.solver.simulate` with ``method='zoh'``): the ramp is
  replaced by a staircase of step ``h``, which both delays and smooths the input.

:func:`article_numerics` reruns Table 1 (hill, 10-40 km/h) and Table 3 (hill, 5 and 15 mph) with
each method and sets the change it makes beside the gap it is meant to explain:

* Table 1: the gap between the article's value and our exact value for the given parameter set,
  ``article / exact - 1``; the method *explains* the fraction ``(method - exact) / (article -
  exact)`` of it (1 = all of it, negative = it moves the other way).
* Table 3: the article's own gap between its two models, ``AMCP / TOSAN - 1`` per cell, to be
  compared with the change a method makes, ``method / exact - 1``, if one of the two models was
  the exact response and the other computed with that method.

Units: SI inside (m/s^2, s); ``speed_kmh`` and ``*_pct`` columns at the edge.
"""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np
import pandas as pd

from ..inputs import RoadProfile, hill
from ..params import VehicleParams, load_params
from ..solver import simulate
from .tables import MPH, TABLE1, TABLE3

__all__ = ["METHODS", "peaks_by_method", "article_numerics"]

METHODS: dict[str, tuple[str, float]] = {
    "exact": ("exact", 1e-3),
    "sampled_5ms": ("sampled", 5e-3),
    "sampled_10ms": ("sampled", 10e-3),
    "zoh_1ms": ("zoh", 1e-3),
    "zoh_5ms": ("zoh", 5e-3),
    "zoh_10ms": ("zoh", 10e-3),
}
"""Methods: name -> (kind, step [s]).  ``exact``: the exact response with its peaks found between
grid points; ``sampled``: the exact response at the step, largest sample; ``zoh``: rectangular
pulses at the step (their samples)."""


def peaks_by_method(p: VehicleParams, road: RoadProfile, speeds_kmh: Sequence[float],
                    methods: Mapping[str, tuple[str, float]] = METHODS, t_end: float = 4.0
                    ) -> dict[str, np.ndarray]:
    """Hull acceleration min and max per method, ``{name: array (2, n_speeds)}`` [m/s^2].

    Parameters
    ----------
    p : VehicleParams
        Parameter set (SI units).
    road : RoadProfile
        The road, heights over distance [m] (the hill).
    speeds_kmh : sequence of float
        Speeds [km/h], > 0.
    methods : mapping of str to (str, float)
        Method name -> ``(kind, step)``: ``kind`` one of ``'exact'``, ``'sampled'``,
        ``'zoh'`` (see :data:`METHODS`), ``step`` the time step [s], > 0 (default
        :data:`METHODS`).
    t_end : float
        Simulated time [s], > 0 (default 4 s); it should cover the passage of every station
        over the road, ``(x_end + L_1 - L_5) / V``, for the peaks to be those of the whole hill.

    Returns
    -------
    dict of str to numpy.ndarray, shape (2, n_speeds)
        Per method, row 0 the minimum and row 1 the maximum of ``y_o_ddot`` [m/s^2]: exact
        between grid points for ``'exact'``, the extreme sample otherwise.
    """
    V = np.asarray(speeds_kmh, float) / 3.6
    out = {}
    for name, (kind, h) in methods.items():
        r = simulate(p, road, V, t_end=t_end, dt=h, outputs=["y_o_ddot"],
                     method="zoh" if kind == "zoh" else "exact")
        if kind == "exact":
            e = r.extrema("y_o_ddot")
            out[name] = np.stack([e["min"], e["max"]])
        else:
            y = r["y_o_ddot"]
            out[name] = np.stack([y.min(axis=1), y.max(axis=1)])
    return out


def article_numerics(params: "VehicleParams | str | None" = None,
                     road: RoadProfile | None = None,
                     methods: Mapping[str, tuple[str, float]] = METHODS):
    """Table 1 and Table 3 rerun with each method, beside the gap each is meant to explain.

    Parameters
    ----------
    params : VehicleParams, str or None
        The parameter set, anything :func:`trackmodel.params.load_params` accepts (SI units;
        default None: the reference set).
    road : RoadProfile, optional
        The hill, heights over distance [m] (default the printed geometry, ``hill()``).
    methods : mapping of str to (str, float)
        Method name -> ``(kind, step [s])`` as :data:`METHODS` (the default); it must hold
        ``'exact'``, the baseline of every change.

    Returns
    -------
    pandas.DataFrame
        One row per (table, speed, extremum, method): ``table``, ``speed_kmh``, ``extremum``,
        ``method``, ``article_mps2`` (Table 1; Table 3: its TOSAN value), ``exact_mps2``,
        ``method_mps2``, ``change_pct`` = method/exact - 1, ``gap_pct`` (Table 1: article/exact
        - 1; Table 3: AMCP/TOSAN - 1 of the article) and ``explained`` (Table 1: (method - exact)
        / (article - exact); Table 3: change/gap).

    Raises
    ------
    ValueError
        If ``methods`` has no ``'exact'`` entry.
    """
    if "exact" not in methods:
        raise ValueError("methods: must include 'exact'")
    p = load_params(params)
    road = hill() if road is None else road
    rows = []
    t1 = peaks_by_method(p, road, TABLE1.speeds_kmh, methods)
    art1 = np.array([TABLE1.accel_min, TABLE1.accel_max])
    v3 = [v * MPH for v in TABLE3.speeds_mph]
    t3 = peaks_by_method(p, road, v3, methods)
    tos = np.array([TABLE3.tosan_min, TABLE3.tosan_max])
    amc = np.array([TABLE3.amcp_min, TABLE3.amcp_max])
    for table, res, speeds, art, gap in (
            ("Table 1", t1, TABLE1.speeds_kmh, art1, None),
            ("Table 3", t3, v3, tos, 100 * (amc / tos - 1))):
        ex = res["exact"]
        for j, v in enumerate(speeds):
            for r, lab in enumerate(("min", "max")):
                g = 100 * (art[r, j] / ex[r, j] - 1) if gap is None else gap[r, j]
                for name in methods:
                    mv = res[name][r, j]
                    ch = 100 * (mv / ex[r, j] - 1)
                    if gap is None:
                        expl = (mv - ex[r, j]) / (art[r, j] - ex[r, j])
                    else:
                        expl = ch / g
                    rows.append({"table": table, "speed_kmh": float(v), "extremum": lab,
                                 "method": name, "article_mps2": float(art[r, j]),
                                 "exact_mps2": float(ex[r, j]), "method_mps2": float(mv),
                                 "change_pct": float(ch), "gap_pct": float(g),
                                 "explained": float(expl)})
    return pd.DataFrame(rows)

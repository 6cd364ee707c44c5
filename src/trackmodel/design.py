r"""Design maps: critical speed and ride-limited speed over a grid of suspension stiffness k and
damping D.

The article's previous work optimised ``k`` and ``D`` (section 4: k = 110 kN/m, D = 20 kN s/m at
stations 1 and 5, :data:`DESIGN_POINT`).  A map shows how the speed limits move around the
build's own suspension: its design point (:func:`design_point`) is the base set's ``k`` and ``D``.

Grid convention
---------------
A grid point ``(k, D)`` is the base parameter set (default: the reference set) with its
springs and dampers **scaled together**, keeping its own per-station pattern
(:func:`grid_params`): station ``i`` has ``k * k_i / max(k_base)`` and ``D * D_i / max(D_base)``.
The axes therefore show the base set's largest station stiffness and damping.  For the
reference set (equal springs, dampers ``D_1 = D_5`` alone, as in the article's eqs. (1) and
(6)-(14)) a grid point is ``k`` at all five stations and ``D`` at stations 1 and 5; for a set
with a damper at every station, all its dampers scale.  :func:`default_grid` carries the
article's ranges about its design point (40-300 kN/m, 4-60 kN s/m) to the base set's own
``k`` and ``D`` (the same factors), so the reference set keeps the article's grid exactly.

The design point's critical speed is :func:`trackmodel.metrics.critical_speed` of the base set
itself with :data:`RESULTS_SEARCH` (the results page's search), so the map and the results page
quote the same number (:func:`design_critical_speed`).

Quantities
----------
``'critical_speed'``
    Lowest speed at which the exact peak ``|hull vertical acceleration|`` on a road (the hill or
    the terrain) reaches ``limit_mps2`` (the article's 3.2 g by default), as in
    :func:`trackmodel.metrics.critical_speed`.
``'ride_limited_speed'``
    NRMM ride-limited speed: lowest speed at which the absorbed power at the hull centroid (or at
    ``x_d``) on an ISO 8608 road reaches 6 W, by the spectral route
    (:func:`trackmodel.frequency.ride_limited_speed`).

Algorithm (critical speed), all grid points of a chunk together
---------------------------------------------------------------
1. Sweep: ``n_sweep`` speeds for every grid point in batched solver calls (cases of similar
   speed share one call, :func:`trackmodel.sweep.sweep`); the exact peak of each
   response from :meth:`~trackmodel.timeresp.Response.extrema`.
2. Bracket: the first sweep interval whose upper end reaches the limit.
3. Refine: batched Illinois false position (:func:`trackmodel.search.first_crossing`): one
   solver call per iteration for all unconverged grid points, each at its own speed, until the
   bracket is narrower than ``xtol`` (default 0.05 km/h), typically 3-5 iterations.

No scalar root finder runs per grid point.  An earlier crossing between two sweep speeds (the
peak rising over the limit and back) is missed, as in ``metrics.critical_speed``.

Parallel engines
----------------
:func:`design_map` splits the grid into chunks (:class:`MapChunk`, picklable), evaluates each
with the pure function :func:`evaluate_chunk`, and runs them with
:func:`trackmodel.parallel.run_chunks`: in this process by default (``workers=1``), on a dask
``LocalCluster`` of ``workers`` processes, or on an existing dask cluster (``scheduler=
"tcp://HOST:PORT"`` or ``$DASK_SCHEDULER_ADDRESS``).  The chunks depend on the grid and
``chunk_size`` only, so the map is identical whatever the engine.  ``map_fn(func, chunks)``
(results in the order of ``chunks``) still overrides the engine, e.g. a thread pool's ``map``.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

from .comfort import RIDE_LIMIT_W
from .inputs import RoadProfile, hill, reference_terrain
from .constants import MAX_SPEED_KMH, SAFE_ACCEL_G
from .censored import Censored, exact, from_search
from .metrics import critical_speed
from .params import G, N_STATIONS, VehicleParams, load_params
from .parallel import run_chunks
from .sweep import sweep
from .timeresp import Reduction
from ._tools import check_number, field_error, rule_error
from .search import first_crossing

__all__ = ["DESIGN_POINT", "QUANTITIES", "CRITICAL_LIMIT_MPS2", "RESULTS_SEARCH", "grid_params",
           "design_point", "is_article_pattern", "article_point_on_map", "design_critical_speed",
           "map_slices", "MapChunk",
           "evaluate_chunk", "DesignMap", "design_map", "default_grid", "make_chunks",
           "peak_accel", "ContactMapChunk", "evaluate_contact_chunk",
           "contact_critical_speed_map", "map_model", "lift_off_speed", "axis_labels",
           "peak_slices", "map_words", "contact_comparison", "contact_frame",
           "draw_contact_panels", "map_summary",
           "log_ticks", "draw_map"]

DESIGN_POINT = (110e3, 20e3)
"""The article's design point (k [N/m] at all stations, D [N s/m] at stations 1 and 5), section 4."""
ARTICLE_D_STATIONS = (1, 5)
"""The stations that carry the article's dampers (eqs. 1 and 6-14)."""
RESULTS_SEARCH = {"v_min": 5.0 / 3.6, "v_max": 150.0 / 3.6, "n_sweep": 30}
"""The results page's critical-speed search (``notebooks/results.md``): arguments of
:func:`trackmodel.metrics.critical_speed` [m/s, m/s, -]."""
_K_RANGE = (40e3, 300e3)
_D_RANGE = (4e3, 60e3)
QUANTITIES = ("critical_speed", "ride_limited_speed")
CRITICAL_LIMIT_MPS2 = SAFE_ACCEL_G * G
"""The article's critical-speed limit, 3.2 g [m/s^2]."""


def _ref_value(values) -> float:
    """The largest station value (the axis value of a set) [N/m or N s/m]."""
    return float(max(values))


def design_point(base: "VehicleParams | str | None" = None) -> tuple[float, float]:
    """The design point of a set on the map's axes: its largest station stiffness and damping.

    Parameters
    ----------
    base : VehicleParams, name or path, optional
        The set (default the reference set).

    Returns
    -------
    (k, D) : tuple of float
        Stiffness [N/m] and damping [N s/m]; for the reference set the article's
        :data:`DESIGN_POINT`.

    Raises
    ------
    ValueError
        If the set has no spring or no damper (nothing to scale).
    """
    b = load_params(base)
    k0, D0 = _ref_value(b.k), _ref_value(b.D)
    if not k0 > 0:
        raise ValueError("k: every station's stiffness is 0; a map over k needs a spring")
    if not D0 > 0:
        raise ValueError("D: every station's damping is 0; a map over D needs a damper")
    return k0, D0


def grid_params(k: float, D: float, base: "VehicleParams | str | None" = None) -> VehicleParams:
    """The base set with its springs scaled to ``k`` and its dampers to ``D``, per station
    pattern kept (module docstring).

    Station ``i`` gets ``k * k_i / max(k_base)`` [N/m] and ``D * D_i / max(D_base)`` [N s/m];
    at the base set's own :func:`design_point` the set is returned with its own values.  For the
    reference set: ``k`` at all five stations, ``D`` at stations 1 and 5, 0 at stations 2-4, as
    in the article.

    Parameters
    ----------
    k : float
        Largest station stiffness of the grid point [N/m].
    D : float
        Largest station damping of the grid point [N s/m].
    base : VehicleParams, name or path, optional
        The parameters not varied and the station pattern (default the reference set).

    Returns
    -------
    VehicleParams
        Named ``k=<kN/m>kN/m,D=<kN s/m>kNs/m``.
    """
    b = load_params(base)
    k0, D0 = design_point(b)
    ks = b.k if float(k) == k0 else tuple(ki / k0 * float(k) for ki in b.k)
    Ds = b.D if float(D) == D0 else tuple(di / D0 * float(D) for di in b.D)
    return b.replace(k=[float(v) for v in ks], D=[float(v) for v in Ds],
                     name=f"k={k / 1e3:g}kN/m,D={D / 1e3:g}kNs/m")


def is_article_pattern(base: "VehicleParams | str | None" = None) -> bool:
    """True if the set's suspension has the article's pattern: equal springs at all stations
    and equal dampers at stations 1 and 5 only, so that the article's :data:`DESIGN_POINT` means
    the article's layout on this set's map axes.

    Parameters
    ----------
    base : VehicleParams, name or path, optional
        The set (default the reference set).

    Returns
    -------
    bool
    """
    b = load_params(base)
    d_st = tuple(i + 1 for i, d in enumerate(b.D) if d != 0)
    return (len(set(b.k)) == 1 and d_st == ARTICLE_D_STATIONS
            and b.D[0] == b.D[N_STATIONS - 1])


def article_point_on_map(base: "VehicleParams | str | None", k_values, D_values
                         ) -> tuple[float, float] | None:
    """The article's design point if it belongs on this set's map, else None.

    It belongs there when the set has the article's pattern (:func:`is_article_pattern`) and
    the point lies inside the grid's ranges.

    Parameters
    ----------
    base : VehicleParams, name or path
        The build's set.
    k_values, D_values : array_like
        The map's axes [N/m, N s/m].

    Returns
    -------
    (k, D) or None
        :data:`DESIGN_POINT` [N/m, N s/m] or None.
    """
    if not is_article_pattern(base):
        return None
    k, D = DESIGN_POINT
    kv, Dv = np.asarray(k_values, float), np.asarray(D_values, float)
    inside = kv.min() <= k <= kv.max() and Dv.min() <= D <= Dv.max()
    return DESIGN_POINT if inside else None


def design_critical_speed(base: "VehicleParams | str | None" = None,
                          road: "RoadProfile | str" = "hill",
                          limit: float = CRITICAL_LIMIT_MPS2) -> Censored:
    """The set's own critical speed, searched as the results page does.

    :func:`trackmodel.metrics.critical_speed` with :data:`RESULTS_SEARCH` (5 to 150 km/h, 30
    sweep speeds, then false position), on the set itself.

    Parameters
    ----------
    base : VehicleParams, name or path, optional
        The set (default the reference set).
    road : RoadProfile, 'hill' or 'terrain'
        The road (default the article's hill; 'terrain' the shipped profile).
    limit : float
        Peak hull acceleration [m/s^2] (default 3.2 g).

    Returns
    -------
    Censored
        The critical speed [m/s], or the searched range's end it lies beyond.
    """
    _, _, road = _grid_and_road([1.0], [0.0], road)
    cs = critical_speed(load_params(base), road, limit, **RESULTS_SEARCH)
    return cs.outcome


def default_grid(n_k: int = 40, n_D: int = 40, base: "VehicleParams | str | None" = None
                 ) -> tuple[np.ndarray, np.ndarray]:
    """A geometric grid around the set's design point [N/m, N s/m].

    The article's ranges about its design point (k from 40 to 300 kN/m about 110 kN/m, D from 4
    to 60 kN s/m about 20 kN s/m: factors 0.36-2.7 and 0.2-3), carried to the set's own
    :func:`design_point` (the same factors), so that the design point sits inside the map on
    log axes.  For the reference set this is the article's grid exactly.

    Parameters
    ----------
    n_k : int
        Number of stiffness values (>= 2).
    n_D : int
        Number of damping values (>= 2).
    base : VehicleParams, name or path, optional
        The set the grid is about (default the reference set).

    Returns
    -------
    k : ndarray (n_k,)
        Stiffnesses [N/m].
    D : ndarray (n_D,)
        Dampings [N s/m].
    """
    for nm, v in (("n_k", n_k), ("n_D", n_D)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 2:
            raise field_error(nm, v, "an integer >= 2")
    k0, D0 = design_point(base)
    ka, Da = DESIGN_POINT
    # (value * end) / article's value: exact for the article's own point
    return (np.geomspace(k0 * _K_RANGE[0] / ka, k0 * _K_RANGE[1] / ka, n_k),
            np.geomspace(D0 * _D_RANGE[0] / Da, D0 * _D_RANGE[1] / Da, n_D))


def _parabolic_peak(y: np.ndarray) -> np.ndarray:
    """max |y| per row, refined by a parabola through the largest sample and its neighbours."""
    a = np.abs(y)
    n = a.shape[1]
    j = np.clip(np.argmax(a, axis=1), 1, n - 2)
    r = np.arange(a.shape[0])
    ym, y0, yp = a[r, j - 1], a[r, j], a[r, j + 1]
    den = ym - 2.0 * y0 + yp
    with np.errstate(divide="ignore", invalid="ignore"):
        vertex = np.where(den < 0, y0 - (yp - ym) ** 2 / (8.0 * den), y0)
    return np.maximum(np.where(np.isfinite(vertex), vertex, y0), a.max(axis=1))


def peak_accel(params: Sequence[VehicleParams], road: RoadProfile, speeds, *, dt: float = 4e-3,
               settle: float = 1.0, peak: str = "exact", n_candidates: int = 2,
               output: str = "y_o_ddot") -> np.ndarray:
    """Peak ``|output|`` for pairs (params[j], speeds[j]), batched [output unit].

    Cases of similar speed share one solver call, simulated until ``settle`` s after station 5
    leaves the road's last knot.

    ``peak='exact'``: :meth:`~trackmodel.timeresp.Response.extrema` (exact to round-off between
    grid points).  ``peak='grid'``: the largest sample refined by a parabola through it and its
    two neighbours; cheaper, and accurate only for smooth peaks: on the shipped terrain at
    ``dt`` = 2 ms it is within 0.2 % of the exact peak from 20 to 150 km/h, but on the hill,
    whose peaks sit on the corners of the ramp, it is off by up to 3 % (``tests/test_design.py``).

    Parameters
    ----------
    params : sequence of VehicleParams
        One parameter set per case.
    road : RoadProfile
        Road over distance.
    speeds : array_like
        One speed per case [m/s].
    dt : float
        Output step [s].
    settle : float
        Time simulated after station 5 leaves the road's last knot [s].
    peak : {'exact', 'grid'}
        How the peak is taken (above).
    n_candidates : int
        Grid local maxima refined per case (``peak='exact'``).
    output : str
        Output of :data:`trackmodel.model.OUTPUT_NAMES` (default the hull acceleration).

    Returns
    -------
    ndarray (n,)
        Peak ``|output|`` per case [m/s^2 for the hull acceleration].
    """
    if peak not in ("exact", "grid"):
        raise field_error("peak", peak, "'exact' or 'grid'")

    if peak == "grid":
        return sweep(list(params), road, speeds,
                     reduce=lambda resp: _parabolic_peak(resp[output]), outputs=[output],
                     settle=settle, dt=dt)
    # streaming: exact extrema, no histories held
    e = sweep(list(params), road, speeds, settle=settle, dt=dt,
              reduce=Reduction(extrema=(output,), n_candidates=n_candidates))["extrema"][output]
    return np.maximum(np.abs(e["max"]), np.abs(e["min"]))


@dataclass(frozen=True)
class MapChunk:
    """One chunk of a design map: everything :func:`evaluate_chunk` needs (picklable).

    ``k``, ``D`` (m,) are the grid points of the chunk [N/m, N s/m]; the other fields are the
    settings of :func:`design_map`.
    """

    k: tuple
    D: tuple
    quantity: str
    base: VehicleParams
    road: RoadProfile | None = None
    road_class: str | float = "D"
    limit: float = CRITICAL_LIMIT_MPS2
    v_min: float = 3.0 / 3.6
    v_max: float = 100.0 / 3.6
    n_sweep: int = 12
    max_step: float | None = 5.0 / 3.6
    xtol: float = 0.05 / 3.6
    dt: float = 4e-3
    settle: float = 1.0
    peak: str = "exact"
    x_d: float | None = None
    n_per_decade: int = 200


def evaluate_chunk(chunk: MapChunk) -> dict:
    """Evaluate one chunk of a design map (pure: the result depends on ``chunk`` only).

    Parameters
    ----------
    chunk : MapChunk
        Grid points and settings.

    Returns
    -------
    dict
        Arrays (m,): ``speed_mps`` (NaN: limit not reached by ``v_max``), ``found``,
        ``below_at_v_min`` (False: already over the limit at ``v_min``, and ``speed_mps =
        v_min``); ``sweep_v`` (n_s,) the sweep speeds [m/s] and ``sweep_value`` (m, n_s) the
        peak acceleration [m/s^2] or absorbed power [W] there (NaN where a progressive sweep
        stopped after the crossing).
    """
    plist = [grid_params(k, D, chunk.base) for k, D in zip(chunk.k, chunk.D)]
    return _evaluate_chunk(chunk, plist)


def _evaluate_chunk(chunk: MapChunk, plist: list) -> dict:
    if chunk.quantity == "critical_speed":
        if chunk.road is None:
            raise ValueError("road: required for quantity 'critical_speed'")

        def g(idx, v):
            pk = peak_accel([plist[i] for i in idx], chunk.road, v, dt=chunk.dt,
                            settle=chunk.settle, peak=chunk.peak)
            return np.log(pk / chunk.limit)

        r = first_crossing(g, len(plist), chunk.v_min, chunk.v_max, n_sweep=chunk.n_sweep,
                           xtol=chunk.xtol, spacing="geometric", progressive=True,
                           max_step=chunk.max_step)
    elif chunk.quantity == "ride_limited_speed":
        from .frequency import ride_limited_speed

        r = ride_limited_speed(plist, chunk.road_class, chunk.limit, chunk.x_d, chunk.v_min,
                               chunk.v_max, n_sweep=max(chunk.n_sweep, 2), xtol=chunk.xtol,
                               n_per_decade=chunk.n_per_decade)
    else:
        raise field_error("quantity", chunk.quantity, ', '.join(QUANTITIES))
    sweep = chunk.limit * np.exp(r.sweep_g)   # g = log(value/limit): peaks [m/s^2] or W
    return {"speed_mps": r.speed_mps, "found": r.found, "below_at_v_min": r.below_at_v_min,
            "sweep_v": r.sweep_v, "sweep_value": sweep}


def make_chunks(k_values, D_values, quantity: str, chunk_size: int = 100, **settings
                ) -> list[MapChunk]:
    """Split the grid ``D_values x k_values`` (row-major: D rows, k columns) into chunks.

    Parameters
    ----------
    k_values : array_like
        Stiffnesses [N/m].
    D_values : array_like
        Dampings [N s/m].
    quantity : {'critical_speed', 'ride_limited_speed'}
        What the chunks evaluate.
    chunk_size : int
        Grid points per chunk (>= 1).
    **settings
        The other fields of :class:`MapChunk` (``base``, ``road``, ``limit`` [m/s^2 or W],
        speeds [m/s], ...).

    Returns
    -------
    list of MapChunk
    """
    K, Dm = np.meshgrid(np.asarray(k_values, float), np.asarray(D_values, float))
    kf, Df = K.ravel(), Dm.ravel()
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, (int, np.integer)) \
            or chunk_size < 1:
        raise field_error("chunk_size", chunk_size, "an integer >= 1")
    return [MapChunk(tuple(kf[s:s + chunk_size]), tuple(Df[s:s + chunk_size]), quantity,
                     **settings) for s in range(0, kf.size, chunk_size)]


@dataclass
class DesignMap:
    """A design map.  ``speed_mps[i, j]`` belongs to ``D[i]``, ``k[j]``.

    ``found`` False: the limit is not reached by ``v_max`` (the speed is "above v_max");
    ``below_at_v_min`` False: already over the limit at ``v_min``.  ``sweep_v`` (n_s,) and
    ``sweep_value`` (n_D, n_k, n_s) hold the sweep (peak [m/s^2] or absorbed power [W]; NaN
    where not evaluated).  ``design`` holds the design point (by default the base set's own,
    :func:`design_point`) and its speed ``'speed'`` as a censored value [m/s], evaluated
    separately (not interpolated; a critical speed by :func:`design_critical_speed`).
    """

    k: np.ndarray
    D: np.ndarray
    speed_mps: np.ndarray
    found: np.ndarray
    below_at_v_min: np.ndarray
    quantity: str
    sweep_v: np.ndarray = field(default=None, repr=False)
    sweep_value: np.ndarray = field(default=None, repr=False)
    settings: dict = field(default_factory=dict)
    design: dict = field(default_factory=dict)
    elapsed_s: float = float("nan")

    @property
    def speed_kmh(self) -> np.ndarray:
        return self.speed_mps * 3.6

    def cell(self, i: int, j: int) -> Censored:
        """The speed of cell ``(D[i], k[j])`` as a censored value [m/s]: found, not reached up
        to ``v_max`` or at or below ``v_min``."""
        return from_search(bool(self.found[i, j]), bool(self.below_at_v_min[i, j]),
                           float(self.speed_mps[i, j]), self.settings["v_min"],
                           self.settings["v_max"])

    def bound_and_flag(self) -> tuple[np.ndarray, np.ndarray]:
        """Per cell: the searched range's end a censored speed lies beyond [km/h] (NaN where
        found) and the flag (``''`` found, ``'above'`` not reached up to ``v_max``, ``'below'``
        at or below ``v_min``)."""
        flag = np.where(~self.found, "above", np.where(~self.below_at_v_min, "below", ""))
        bound = np.where(flag == "above", self.settings["v_max"] * 3.6,
                         np.where(flag == "below", self.settings["v_min"] * 3.6, np.nan))
        return bound, flag

    def to_frame(self):
        """Long-format DataFrame: ``k_N_per_m``, ``D_Ns_per_m``, ``speed_kmh`` (empty where
        censored), ``found``, ``below_at_v_min``, ``bound_kmh`` (the searched range's end where
        censored, else empty) and ``censored`` (``''``, ``'above'`` or ``'below'``)."""
        import pandas as pd

        K, Dm = np.meshgrid(self.k, self.D)
        bound, flag = self.bound_and_flag()
        return pd.DataFrame({"k_N_per_m": K.ravel(), "D_Ns_per_m": Dm.ravel(),
                             "speed_kmh": self.speed_kmh.ravel(),
                             "found": self.found.ravel(),
                             "below_at_v_min": self.below_at_v_min.ravel(),
                             "bound_kmh": bound.ravel(), "censored": flag.ravel()})


def map_slices(m: "DesignMap", point: tuple[float, float]) -> dict:
    """The map's row and column through the grid cell nearest ``point`` (on log axes).

    Parameters
    ----------
    m : DesignMap
        A map.
    point : (k, D)
        The point [N/m, N s/m], e.g. the design point.

    Returns
    -------
    dict
        ``{"i": row, "j": column, "k": m.k, "along_k": [Censored km/h] over k at D[i],
        "D": m.D, "along_D": [Censored km/h] over D at k[j]}``.
    """
    j = int(np.argmin(np.abs(np.log(m.k / point[0]))))
    i = int(np.argmin(np.abs(np.log(m.D / point[1])))) if point[1] > 0 else 0
    return {"i": i, "j": j, "k": np.asarray(m.k), "D": np.asarray(m.D),
            "along_k": [m.cell(i, jj).scaled(3.6) for jj in range(m.k.size)],
            "along_D": [m.cell(ii, j).scaled(3.6) for ii in range(m.D.size)]}


def _grid_and_road(k_values, D_values, road) -> tuple[np.ndarray, np.ndarray, RoadProfile]:
    """The checked grid axes [N/m], [N s/m] and the road of a map (a name or a profile)."""
    k_values = np.atleast_1d(np.asarray(k_values, float))
    D_values = np.atleast_1d(np.asarray(D_values, float))
    if k_values.ndim != 1 or not np.all(np.isfinite(k_values) & (k_values > 0)):
        raise rule_error("k_values", None, "a 1-D array of finite stiffnesses > 0 N/m")
    if D_values.ndim != 1 or not np.all(np.isfinite(D_values) & (D_values >= 0)):
        raise rule_error("D_values", None, "a 1-D array of finite dampings >= 0 N s/m")
    if isinstance(road, str):
        if road not in ("hill", "terrain"):
            raise field_error("road", road, "'hill', 'terrain' or a RoadProfile")
        road = hill() if road == "hill" else reference_terrain()
    return k_values, D_values, road

def _design_entry(settings: dict, quantity: str, point, design_road) -> dict:
    """``DesignMap.design``: the design point's (k, D) [N/m, N s/m] and its speed, as a
    :class:`~trackmodel.censored.Censored` [m/s] under ``'speed'``."""
    base = settings["base"]
    own = isinstance(point, str)
    if own and point != "own":
        raise field_error("design_point", point, "'own', (k, D) or None")
    dk, dD = design_point(base) if own else (float(point[0]), float(point[1]))
    p = base if own else grid_params(dk, dD, base)
    if quantity == "critical_speed":
        road = settings["road"] if design_road is None else design_road
        c = design_critical_speed(p, road, settings["limit"])
        search = dict(RESULTS_SEARCH)
    else:
        r = evaluate_chunk(MapChunk((dk,), (dD,), quantity, **{**settings, "base": p}))
        c = from_search(bool(r["found"][0]), bool(r["below_at_v_min"][0]),
                        float(r["speed_mps"][0]), settings["v_min"], settings["v_max"])
        search = {k: settings[k] for k in ("v_min", "v_max", "n_sweep")}
    return {"k": dk, "D": dD, "speed": c, "search": search,
            "speed_mps": c.value if c.flag == "exact" else
            (c.bound if c.flag == "below" else math.nan),
            "found": c.flag != "above", "below_at_v_min": c.flag != "below"}


def design_map(k_values=None, D_values=None, quantity: str = "critical_speed", *,
               base: "VehicleParams | str | None" = None, road: "RoadProfile | str" = "hill",
               road_class: "str | float" = "D", limit: float | None = None,
               v_min: float | None = None, v_max: float | None = None,
               n_sweep: int | None = None, max_step: float | None = 5.0 / 3.6,
               xtol: float = 0.05 / 3.6, dt: float = 4e-3, settle: float = 1.0,
               peak: str = "exact", x_d: float | None = None, n_per_decade: int = 200,
               chunk_size: int = 100, workers: int = 1, scheduler: str | None = None,
               map_fn: Callable | None = None, progress: bool = True,
               design_point: "tuple | str | None" = "own",
               design_road: "RoadProfile | str | None" = None) -> DesignMap:
    """Critical speed or ride-limited speed over a grid of k and D.

    Parameters
    ----------
    k_values, D_values : array_like
        Stiffness [N/m] and damping [N s/m] values on the map's axes (:func:`grid_params`;
        default :func:`default_grid` about the base set, 40 x 40).
    quantity : {'critical_speed', 'ride_limited_speed'}
        What the map shows (module docstring).
    base : VehicleParams or name
        Parameters not varied (default: the reference set).
    road : RoadProfile, 'hill' or 'terrain'
        Road of the critical speed (default the article's hill).
    road_class : 'A'..'H' or Gd(n0)
        ISO 8608 road of the ride-limited speed.
    limit : float
        Peak acceleration [m/s^2] for the critical speed (default 3.2 g) or absorbed power [W]
        for the ride-limited speed (default 6 W).
    v_min, v_max : float
        Speed range [m/s]; default 3 km/h (critical speed: below it the damper force on the
        45-degree ramp is too small to reach g-level peaks anywhere on the default grid) or
        1 km/h (ride-limited speed), to 100 km/h (critical speed, as
        :func:`trackmodel.metrics.critical_speed`) or 150 km/h (ride-limited speed).  A point
        already over the limit at ``v_min`` is reported as ``v_min`` with ``below_at_v_min``
        False.
    n_sweep : int
        Geometric sweep speeds; default 12 (critical speed) or 24 (ride-limited speed).
    max_step : float or None
        Largest gap between sweep speeds [m/s] (critical speed; default 5 km/h): peak(V) is not
        monotonic for lightly damped designs and may rise over the limit and fall back within
        about 10 km/h.
    xtol : float
        Final bracket width [m/s] (default 0.05 km/h; the false-position estimate inside it
        is closer, about 0.01 km/h).
    dt, settle : float
        Solver output step [s] (default 4 ms: grid values and peaks are exact whatever dt, which
        only sets where the peak search starts; ``tests/test_design.py`` checks against the
        scalar :func:`trackmodel.metrics.critical_speed` at 1 ms) and time simulated after
        station 5 leaves the road [s] (default 1 s).
    peak : {'exact', 'grid'}
        How the peak of each response is taken (:func:`peak_accel`): exact (default; needed on
        the hill, whose peaks sit on the ramp corners) or the parabola-refined grid maximum
        (about 2.5 times cheaper on the terrain, within 0.2 % there at dt = 2 ms).
    x_d : float, optional
        Ride-limited speed at ``x_d`` m ahead of the centroid.
    n_per_decade : int
        Frequency-grid density of the spectral ride evaluation (default 200: ride-limited
        speeds within 0.05 % of those at 400 on the default grid).
    chunk_size : int
        Grid points per chunk (the unit of work).
    workers, scheduler : int, str
        Engine of :func:`trackmodel.parallel.run_chunks` (default: this process).
    map_fn : callable, optional
        ``map_fn(func, chunks)`` -> iterable of results in order; overrides the engine.
    progress : bool
        Show a tqdm progress bar over chunks on stderr (pass False in a notebook page).
    design_point : 'own', (k, D) or None
        Also evaluate this point into ``DesignMap.design`` (default ``'own'``: the base set's
        own :func:`design_point`, the base set itself; a tuple [N/m, N s/m]: that grid point).
        A critical speed there is :func:`design_critical_speed` (the results page's search,
        not the map's), a ride-limited speed the map's own evaluation.
    design_road : RoadProfile, 'hill' or 'terrain', optional
        Road of the design point's critical speed (default the map's road; pass ``'terrain'``
        for the results page's terrain when the map runs on a coarser polyline of it).

    Returns
    -------
    DesignMap
    """
    if quantity not in QUANTITIES:
        raise field_error("quantity", quantity, ', '.join(QUANTITIES))
    if k_values is None or D_values is None:
        dk, dD = default_grid(base=base)
        k_values = dk if k_values is None else k_values
        D_values = dD if D_values is None else D_values
    k_values, D_values, road = _grid_and_road(k_values, D_values, road)
    if limit is None:
        limit = CRITICAL_LIMIT_MPS2 if quantity == "critical_speed" else RIDE_LIMIT_W
    check_number(limit, "limit", lo=0.0)
    if n_sweep is None:
        n_sweep = 12 if quantity == "critical_speed" else 24
    if v_min is None:
        v_min = (3.0 if quantity == "critical_speed" else 1.0) / 3.6
    if v_max is None:
        v_max = (100.0 if quantity == "critical_speed" else MAX_SPEED_KMH) / 3.6
    settings = dict(base=load_params(base), road=road if quantity == "critical_speed" else None,
                    road_class=road_class, limit=float(limit), v_min=float(v_min),
                    v_max=float(v_max), n_sweep=int(n_sweep),
                    max_step=None if max_step is None else float(max_step), xtol=float(xtol),
                    dt=float(dt), settle=float(settle), peak=peak, x_d=x_d,
                    n_per_decade=int(n_per_decade))
    if peak not in ("exact", "grid"):
        raise field_error("peak", peak, "'exact' or 'grid'")
    t0 = time.perf_counter()
    chunks = make_chunks(k_values, D_values, quantity, chunk_size, **settings)
    desc = f"{quantity} {D_values.size}x{k_values.size}"
    if map_fn is not None:
        results = map_fn(evaluate_chunk, chunks)
        if progress:
            import sys

            from tqdm import tqdm

            results = tqdm(results, total=len(chunks), unit="chunk", file=sys.stderr,
                           desc=desc, mininterval=1.0)
        parts = list(results)
    else:
        parts = run_chunks(evaluate_chunk, chunks, workers=workers, scheduler=scheduler,
                           progress=progress, desc=desc)
    shape = (D_values.size, k_values.size)
    cat = {key: np.concatenate([np.asarray(p[key]) for p in parts]).reshape(shape)
           for key in ("speed_mps", "found", "below_at_v_min")}
    sweep_v = parts[0]["sweep_v"]
    sweep_value = np.concatenate([p["sweep_value"] for p in parts]).reshape(shape + (-1,))
    design = {}
    if design_point is not None:
        design = _design_entry(settings, quantity, design_point, design_road)
    elapsed = time.perf_counter() - t0
    out_settings = {k: v for k, v in settings.items() if k not in ("base", "road")}
    out_settings.update(base=settings["base"].name,
                        road=None if settings["road"] is None else settings["road"].name)
    return DesignMap(k_values, D_values, cat["speed_mps"], cat["found"].astype(bool),
                     cat["below_at_v_min"].astype(bool), quantity, sweep_v, sweep_value,
                     out_settings, design, elapsed)


# -- the critical speed of the contact model (trackmodel.contact) over the grid ----------------
@dataclass(frozen=True)
class ContactMapChunk:
    """One chunk of a contact-model critical-speed map (picklable): grid points ``k``, ``D``
    [N/m, N s/m] and the settings of :func:`contact_critical_speed_map`."""

    k: tuple
    D: tuple
    base: VehicleParams
    road: RoadProfile
    limit: float = CRITICAL_LIMIT_MPS2
    v_min: float = 5.0 / 3.6
    v_max: float = 100.0 / 3.6
    n_sweep: int = 30
    xtol: float = 0.1 / 3.6
    dt: float = 1e-3
    settle: float = 0.5


def evaluate_contact_chunk(chunk: ContactMapChunk) -> dict:
    """Contact-model critical speed of every grid point of a chunk (pure).

    Each point is :func:`trackmodel.metrics.critical_speed` (``model='unilateral'``) of
    :func:`grid_params` with the chunk's settings: a sweep of ``n_sweep`` evenly spaced speeds
    (exact peaks, refined between grid points) run from the lowest, one speed at a time, up to
    the first that reaches the limit (``progressive=True``: the speeds above it, which cannot
    change the result, are not run), then false position inside that sweep interval.

    Parameters
    ----------
    chunk : ContactMapChunk
        Grid points and settings.

    Returns
    -------
    dict
        Arrays (m,) as :func:`evaluate_chunk`: ``speed_mps`` [m/s] (NaN: not reached by
        ``v_max``), ``found``, ``below_at_v_min``, ``sweep_v`` (n_s,) [m/s], ``sweep_value``
        (m, n_s) peak hull acceleration [m/s^2] (NaN above the first speed that reaches the
        limit).
    """
    out = [critical_speed(grid_params(k, D, chunk.base), chunk.road, chunk.limit,
                          v_min=chunk.v_min, v_max=chunk.v_max, n_sweep=chunk.n_sweep,
                          xtol=chunk.xtol, model="unilateral", dt=chunk.dt, settle=chunk.settle,
                          progressive=True)
           for k, D in zip(chunk.k, chunk.D)]
    return {"speed_mps": np.array([c.speed_mps for c in out]),
            "found": np.array([c.found for c in out]),
            "below_at_v_min": np.array([c.below_at_v_min for c in out]),
            "sweep_v": np.asarray(out[0].sweep_speed_mps) if out else np.zeros(0),
            "sweep_value": np.array([c.sweep_peak for c in out])}


def contact_critical_speed_map(k_values, D_values, *, base: "VehicleParams | str | None" = None,
                               road: "RoadProfile | str" = "hill", limit: float | None = None,
                               v_min: float = 5.0 / 3.6, v_max: float = 100.0 / 3.6,
                               n_sweep: int = 30, xtol: float = 0.1 / 3.6, dt: float = 1e-3,
                               settle: float = 0.5, chunk_size: int = 1, workers: int = 1,
                               scheduler: str | None = None, progress: bool = False,
                               design_point: tuple | None = None) -> DesignMap:
    """Critical speed over a grid of k and D computed with the contact model.

    The model of :mod:`trackmodel.contact` (wheels may leave the ground, bump stops of the base
    set), where :func:`design_map` uses the linear model.  Same grid convention
    (:func:`grid_params`) and the same :class:`DesignMap`; the chunks run on
    :func:`trackmodel.parallel.run_chunks` like :func:`design_map`'s.  A contact critical speed
    costs far more than a linear one (the switching solve runs case by case; about 0.15 s per
    grid point of the book's 9 x 9 map, ``benchmarks/bench_pages.py``), so maps are coarser.

    Parameters
    ----------
    k_values : array_like
        Stiffnesses [N/m] (all five stations).
    D_values : array_like
        Dampings [N s/m] (stations 1 and 5).
    base : VehicleParams, name or path, optional
        Parameters not varied (default the reference set), its bump stops included.
    road : RoadProfile, 'hill' or 'terrain'
        What the wheels roll on (continuous; default the article's hill).
    limit : float, optional
        Peak hull acceleration [m/s^2] (default 3.2 g).
    v_min, v_max : float
        Speed range of the sweep [m/s] (default 5 to 100 km/h).
    n_sweep : int
        Evenly spaced sweep speeds (default 30, a spacing of 3.3 km/h, as
        :func:`trackmodel.metrics.critical_speed` with ``model='unilateral'``).  A window of
        speeds above the limit narrower than the spacing is missed: where the peak over speed
        has such windows, a finer sweep finds a lower first crossing.
    xtol : float
        Largest width of the final bracket of the speed [m/s] (default 0.1 km/h).
    dt : float
        Output step of the contact solver [s] (default 1 ms; switches are located exactly,
        a switching function crossing zero twice within one step is not seen).
    settle : float
        Time simulated after station 5 leaves the road [s] (default 0.5 s).
    chunk_size : int
        Grid points per chunk (default 1).
    workers : int
        Local worker processes (1: this process).
    scheduler : str, optional
        Address of an existing dask scheduler.
    progress : bool
        Show a progress bar over chunks on stderr.
    design_point : (k, D), optional
        Also evaluate this point [N/m, N s/m] into ``DesignMap.design``.

    Returns
    -------
    DesignMap
        With ``settings['model'] = 'unilateral'``.
    """
    k_values, D_values, road = _grid_and_road(k_values, D_values, road)
    limit = CRITICAL_LIMIT_MPS2 if limit is None else float(limit)
    check_number(limit, "limit", lo=0.0)
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, (int, np.integer)) \
            or chunk_size < 1:
        raise field_error("chunk_size", chunk_size, "an integer >= 1")
    settings = dict(base=load_params(base), road=road, limit=limit, v_min=float(v_min),
                    v_max=float(v_max), n_sweep=int(n_sweep), xtol=float(xtol), dt=float(dt),
                    settle=float(settle))
    t0 = time.perf_counter()
    K, Dm = np.meshgrid(k_values, D_values)
    kf, Df = K.ravel(), Dm.ravel()
    chunks = [ContactMapChunk(tuple(kf[s:s + chunk_size]), tuple(Df[s:s + chunk_size]),
                              **settings) for s in range(0, kf.size, chunk_size)]
    parts = run_chunks(evaluate_contact_chunk, chunks, workers=workers, scheduler=scheduler,
                       progress=progress, desc=f"contact critical_speed {D_values.size}x"
                                                f"{k_values.size}")
    shape = (D_values.size, k_values.size)
    cat = {key: np.concatenate([np.asarray(p[key]) for p in parts]).reshape(shape)
           for key in ("speed_mps", "found", "below_at_v_min")}
    sweep_value = np.concatenate([p["sweep_value"] for p in parts]).reshape(shape + (-1,))
    design = {}
    if design_point is not None:
        dk, dD = design_point
        r = evaluate_contact_chunk(ContactMapChunk((float(dk),), (float(dD),), **settings))
        design = {"k": float(dk), "D": float(dD), "speed_mps": float(r["speed_mps"][0]),
                  "found": bool(r["found"][0]), "below_at_v_min": bool(r["below_at_v_min"][0])}
    elapsed = time.perf_counter() - t0
    out_settings = {k: v for k, v in settings.items() if k not in ("base", "road")}
    out_settings.update(base=settings["base"].name, road=road.name, model="unilateral")
    return DesignMap(k_values, D_values, cat["speed_mps"], cat["found"].astype(bool),
                     cat["below_at_v_min"].astype(bool), "critical_speed", parts[0]["sweep_v"],
                     sweep_value, out_settings, design, elapsed)


def map_model(m: DesignMap) -> str:
    """Which model a map was computed with: ``'unilateral'`` for
    :func:`contact_critical_speed_map` (recorded in its settings), ``'linear'`` for
    :func:`design_map` (its critical speeds come from the linear solver through
    :func:`trackmodel.sweep.sweep`, its ride-limited speeds from the linear
    model's frequency response).

    Parameters
    ----------
    m : DesignMap
        A map of :func:`design_map` or :func:`contact_critical_speed_map`.

    Returns
    -------
    str
        ``'linear'`` or ``'unilateral'`` (named by :func:`trackmodel.reporting.model_text`).
    """
    return m.settings.get("model", "linear")


def peak_slices(m: DesignMap, point: tuple[float, float], scale: float = 1.0) -> dict:
    """The peak at the top sweep speed along the row and column through the cell nearest
    ``point``, as exact values (cells whose sweep stopped before the top speed, after an
    earlier crossing, are left out with their axis values).

    Parameters
    ----------
    m : DesignMap
        A critical-speed map.
    point : (k, D)
        The point [N/m, N s/m].
    scale : float
        Factor applied to the peaks (``1 / G`` for g).

    Returns
    -------
    dict
        ``{"k": k values, "along_k": [Censored], "D": D values, "along_D": [Censored]}``.
    """
    s = map_slices(m, point)
    top = m.sweep_value[:, :, -1] * scale
    row, col = top[s["i"]], top[:, s["j"]]
    ok_k, ok_D = np.isfinite(row), np.isfinite(col)
    return {"k": np.asarray(m.k)[ok_k], "along_k": [exact(v) for v in row[ok_k]],
            "D": np.asarray(m.D)[ok_D], "along_D": [exact(v) for v in col[ok_D]]}


def lift_off_speed(base: "VehicleParams | str | None" = None) -> Censored:
    """The speed from which a wheel of the set lifts off the hill, searched as the validity page
    does (:func:`trackmodel.validity.validity_limit_speed`, criterion ``'lift_off'``, 0.5 to
    100 km/h, 25 sweep speeds).

    Parameters
    ----------
    base : VehicleParams, name or path, optional
        The set (default the reference set).

    Returns
    -------
    Censored
        The lift-off speed [m/s], or the searched range's end it lies beyond.
    """
    from .validity import validity_limit_speed

    return validity_limit_speed(load_params(base), hill(), "lift_off", v_min=0.5 / 3.6,
                                v_max=100.0 / 3.6, n_sweep=25).outcome()


def axis_labels(base: "VehicleParams | str | None" = None) -> tuple[str, str]:
    """The map's axis labels for a set: which stations each axis scales, with units.

    Parameters
    ----------
    base : VehicleParams, name or path, optional
        The set (default the reference set).

    Returns
    -------
    (str, str)
        e.g. ``('stiffness $k$ (all five stations) [kN/m]', 'damping $D$ (stations 1 and 5)
        [kN s/m]')``; where the stations' values differ, ``'largest station damping $D$ (all
        five stations in proportion) [kN s/m]'``.
    """
    from .reporting import stations_text

    b = load_params(base)
    out = []
    for name, sym, unit, vals in (("stiffness", "k", "kN/m", b.k), ("damping", "D", "kN s/m", b.D)):
        on = stations_text([i for i, v in enumerate(vals) if v != 0], len(vals))
        uneven = len({v for v in vals if v != 0}) > 1
        out.append(f"{'largest station ' if uneven else ''}{name} ${sym}$ "
                   f"({on}{' in proportion' if uneven else ''}) [{unit}]")
    return out[0], out[1]


def log_ticks(ax) -> None:
    """Readable ticks on a map's log axes: 1, 2, 3, 5 times powers of ten, plain numbers, no
    minor labels (needs matplotlib, the ``book`` extra).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes with logarithmic x and y.
    """
    from matplotlib.ticker import LogLocator, NullFormatter, StrMethodFormatter

    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 3.0, 5.0)))
        axis.set_major_formatter(StrMethodFormatter("{x:g}"))
        axis.set_minor_formatter(NullFormatter())
    ax.tick_params(labelsize=8)


def draw_map(ax, m: DesignMap, design: tuple[float, float], article: tuple | None = None,
             title: str = "", z=None, vmin: float = 0.0, vmax: float | None = None,
             cmap: str = "viridis", levels=(10, 20, 30, 50, 80), fmt: str = "%g",
             labels: tuple[str, str] | None = None):
    """Draw a design map on log axes (needs matplotlib, the ``book`` extra).

    Cells coloured by their value; censored cells distinct: grey where not reached up to
    ``v_max``, dark red where at or below ``v_min`` (legend entries for those present).
    The design point is a red star, the article's point (if given) a white circle.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    m : DesignMap
        The map.
    design : (k, D)
        The build's design point [N/m, N s/m].
    article : (k, D), optional
        The article's design point where it belongs on this map (:func:`article_point_on_map`).
    title : str
        Panel title.
    z : ndarray (n_D, n_k), optional
        Values to colour instead of the speed [km/h] (e.g. a peak [g]); then no cell is drawn
        as censored.
    vmin, vmax : float or None
        Colour range (default 0 to the map's ``v_max`` in km/h; with ``z``, None: the values'
        range).
    cmap : str
        Colour map.
    levels : sequence of float
        Contour levels (those inside the values' range are drawn).
    fmt : str
        Contour label format.
    labels : (str, str), optional
        Axis labels (default :func:`axis_labels` of the map's base set is the caller's to pass;
        without it, generic labels).

    Returns
    -------
    matplotlib.collections.QuadMesh
        The coloured cells (for a colour bar).
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    K, DD = np.meshgrid(m.k / 1e3, m.D / 1e3)
    _, flag = m.bound_and_flag()
    if z is None:
        z = np.where(flag == "", m.speed_kmh, np.nan)
        vmax = m.settings["v_max"] * 3.6 if vmax is None else vmax
    else:
        flag = np.full(flag.shape, "")
    pc = ax.pcolormesh(K, DD, np.ma.masked_invalid(z), shading="nearest", cmap=cmap, vmin=vmin,
                       vmax=vmax)
    handles = []
    for fl, colour, text in (
            ("above", "0.72", f"not reached up to {m.settings['v_max'] * 3.6:g} km/h"),
            ("below", "#7a0019", f"at or below {m.settings['v_min'] * 3.6:g} km/h")):
        cells = flag == fl
        if cells.any():
            ax.pcolormesh(K, DD, np.ma.masked_where(~cells, np.ones(z.shape)), shading="nearest",
                          cmap=ListedColormap([colour]))
            handles.append(Patch(facecolor=colour, label=text))
    zf = np.ma.masked_invalid(z)
    lv = [v for v in levels if zf.count() and zf.min() < v < zf.max()]
    if lv:
        cs = ax.contour(K, DD, zf, levels=lv, colors="w", linewidths=0.7)
        ax.clabel(cs, fmt=fmt, fontsize=7)
    same = article is not None and tuple(article) == tuple(design)
    handles.append(ax.plot(design[0] / 1e3, design[1] / 1e3, "r*", ms=12, mec="k",
                           label="design point (this set" + (", the article's)" if same else ")")
                           )[0])
    if article is not None and not same:
        handles.append(ax.plot(article[0] / 1e3, article[1] / 1e3, "o", mfc="w", mec="k", ms=7,
                               label="the article's design point")[0])
    ax.set_xscale("log")
    ax.set_yscale("log")
    log_ticks(ax)
    xl, yl = labels or ("stiffness $k$ [kN/m]", "damping $D$ [kN s/m]")
    ax.set_xlabel(xl)
    ax.set_ylabel(yl)
    ax.set_title(title, fontsize=9)
    ax.legend(handles=handles, loc="lower left", fontsize=7, framealpha=0.85)
    return pc


def map_words(m: DesignMap, point: tuple[float, float], what: str = "the limit") -> dict:
    """The sentences of a speed map about a point, from :mod:`trackmodel.reporting`'s
    design-map words.

    Parameters
    ----------
    m : DesignMap
        A map.
    point : (k, D)
        The design point [N/m, N s/m].
    what : str
        What the map's search reaches (for the censored count).

    Returns
    -------
    dict
        ``{"k": trend over k, "D": trend over D, "dominant": which matters more, "censored":
        the censored cells}`` (str each).
    """
    from . import reporting as rp

    s = map_slices(m, point)
    _, flag = m.bound_and_flag()
    return {"k": rp.trend_text(m.k / 1e3, s["along_k"], "k", "kN/m"),
            "D": rp.trend_text(m.D / 1e3, s["along_D"], "D", "kN s/m", axis_digits=1),
            "dominant": rp.dominant_text(s["along_k"], s["along_D"], m.k[-1] / m.k[0],
                                         m.D[-1] / m.D[0]),
            "censored": rp.censored_cells_text(m.found.size, int((flag == "above").sum()),
                                               int((flag == "below").sum()),
                                               m.settings["v_max"] * 3.6,
                                               m.settings["v_min"] * 3.6, what)}


def contact_comparison(contact: DesignMap, linear: DesignMap) -> dict:
    """The contact map against the linear map at the same grid points.

    Parameters
    ----------
    contact, linear : DesignMap
        Maps over the same grid.

    Returns
    -------
    dict
        ``diff_kmh`` (n_D, n_k): contact minus linear where both found the speed inside their
        searches, NaN elsewhere [km/h]; ``only_contact``: the contact model's speeds
        (:class:`~trackmodel.censored.Censored`, km/h) where only it reaches the limit;
        ``n_only_linear``; ``n_low``: points both reach, at least one already at its lowest
        speed searched; ``n``: points.
    """
    ce, le = contact.found & contact.below_at_v_min, linear.found & linear.below_at_v_min
    diff = np.where(ce & le, contact.speed_kmh - linear.speed_kmh, np.nan)
    only = [contact.cell(i, j).scaled(3.6) for i, j in zip(*np.nonzero(contact.found &
                                                                      ~linear.found))]
    return {"diff_kmh": diff, "only_contact": only,
            "n_only_linear": int((linear.found & ~contact.found).sum()),
            "n_low": int((contact.found & linear.found & ~(ce & le)).sum()),
            "n": int(diff.size)}


def contact_frame(contact: DesignMap, linear: DesignMap):
    """The contact and linear maps at the same grid points, side by side (the page's data
    file): ``contact_kmh``, ``contact_found``, ``contact_below_at_v_min``, ``contact_bound_kmh``,
    ``contact_censored``, ``linear_kmh``, ``linear_found``, ``difference_kmh`` (contact minus
    linear where both found the speed inside their searches, else empty), ``linear_bound_kmh``,
    ``linear_censored`` [km/h].

    Parameters
    ----------
    contact, linear : DesignMap
        Maps over the same grid.

    Returns
    -------
    pandas.DataFrame
    """
    cdf = contact.to_frame().rename(columns=lambda c: c if c[0] in "kD" else f"contact_{c}")
    cdf = cdf.rename(columns={"contact_speed_kmh": "contact_kmh"})
    ldf = linear.to_frame()
    cdf["linear_kmh"], cdf["linear_found"] = ldf.speed_kmh, ldf.found
    cdf["difference_kmh"] = contact_comparison(contact, linear)["diff_kmh"].ravel()
    cdf["linear_bound_kmh"], cdf["linear_censored"] = ldf.bound_kmh, ldf.censored
    return cdf


def draw_contact_panels(axs, linear: DesignMap, contact: DesignMap, design: tuple,
                        article: tuple | None = None, labels: tuple | None = None) -> list:
    """The page's three contact-map panels: the linear map, the contact map and their difference,
    each cell's value written in it (needs matplotlib).

    Parameters
    ----------
    axs : sequence of 3 matplotlib.axes.Axes
        Where to draw.
    linear, contact : DesignMap
        Maps over the same grid.
    design, article : (k, D)
        Points as :func:`draw_map` [N/m, N s/m].
    labels : (str, str), optional
        Axis labels.

    Returns
    -------
    list
        The three coloured meshes (for colour bars).
    """
    diff = contact_comparison(contact, linear)["diff_kmh"]
    lim = max(float(np.nanmax(np.abs(diff))), 0.1) if np.isfinite(diff).any() else 1.0
    out = []
    for ax, m, z, title in zip(axs, (linear, contact, contact), (None, None, diff),
                               ("linear model", "contact model", "contact minus linear [km/h]")):
        extra = {} if z is None else dict(vmin=-lim, vmax=lim, cmap="RdBu_r")
        out.append(draw_map(ax, m, design, article, title, z=z, labels=labels, **extra))
        for (i, j), v in np.ndenumerate(m.speed_kmh if z is None else z):
            txt = "–" if not np.isfinite(v) else (f"{v:+.1f}" if z is not None else f"{v:.0f}")
            ax.text(m.k[j] / 1e3, m.D[i] / 1e3, txt, ha="center", va="center", fontsize=6)
    return out


def map_summary(maps: dict, contact: DesignMap) -> dict:
    """The page's ``metrics.json``: design-point speeds (strict-JSON censored values, km/h),
    grid and counts, the models, the best hill cell.

    Parameters
    ----------
    maps : dict
        ``{"hill": .., "terrain": .., "ride": ..}`` maps of :func:`design_map` with a design point.
    contact : DesignMap
        The contact-model map.

    Returns
    -------
    dict
    """
    h = maps["hill"]
    out = {f"{n}_design_point_kmh": m.design["speed"].scaled(3.6).to_json()
           for n, m in maps.items()}
    out.update({f"{n}_found_points": int(m.found.sum()) for n, m in maps.items()})
    out.update(contact_map_grid=[int(contact.D.size), int(contact.k.size)],
               contact_found_points=int(contact.found.sum()),
               models={**{n: map_model(m) for n, m in maps.items()},
                       "hill_contact": map_model(contact)},
               grid=[int(h.D.size), int(h.k.size)], k_range_N_per_m=[h.k[0], h.k[-1]],
               D_range_Ns_per_m=[h.D[0], h.D[-1]],
               design_point={"k": h.design["k"], "D": h.design["D"]}, workers=1)
    best = None
    if h.found.any():
        i, j = np.unravel_index(np.nanargmax(np.where(h.found, h.speed_mps, -1)), h.found.shape)
        best = {"k": h.k[j], "D": h.D[i], "speed_kmh": h.speed_kmh[i, j]}
    out["hill_best_on_grid"] = best
    return out

"""The design maps: the critical and ride-limited speeds over a grid of (k, D), in chunks,
with the linear model (:func:`design_map`) and the contact model
(:func:`contact_critical_speed_map`).

Part of :mod:`trackmodel.design` (its docstring gives the algorithm and the engines).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..comfort import RIDE_LIMIT_W
from ..inputs import RoadProfile
from ..constants import MAX_SPEED_KMH
from ..censored import Censored, exact, from_search
from ..metrics import critical_speed
from ..params import VehicleParams, load_params
from ..parallel import run_chunks
from .._tools import check_number, field_error
from ..search import first_crossing

from .grid import (CRITICAL_LIMIT_MPS2, QUANTITIES, RESULTS_SEARCH, default_grid, design_critical_speed,
                   design_point, grid_params, peak_accel, _grid_and_road)

__all__ = ["map_slices", "MapChunk", "evaluate_chunk", "DesignMap", "design_map", "make_chunks",
           "ContactMapChunk", "evaluate_contact_chunk", "contact_critical_speed_map", "map_model",
           "peak_slices"]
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
        from ..frequency import ride_limited_speed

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

"""The design point and the grid of a design map: which parameter set a point (k, D) is, the
base set's own design point and its critical speed, and the batched peak acceleration.

Part of :mod:`trackmodel.design` (its docstring gives the grid convention).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from ..inputs import RoadProfile, hill, reference_terrain
from ..constants import SAFE_ACCEL_G
from ..censored import Censored
from ..metrics import critical_speed
from ..params import G, N_STATIONS, VehicleParams, load_params
from ..sweep import sweep
from ..timeresp import Reduction
from .._tools import field_error, rule_error


__all__ = ["DESIGN_POINT", "QUANTITIES", "CRITICAL_LIMIT_MPS2", "RESULTS_SEARCH", "grid_params",
           "design_point", "is_article_pattern", "article_point_on_map", "design_critical_speed",
           "default_grid", "peak_accel"]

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

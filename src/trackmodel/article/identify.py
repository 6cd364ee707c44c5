r"""Identification of the article's unpublished parameters from its Table 1, and its checks.

The article publishes only the suspension stiffness and damping (section 4).  The hull mass and
inertia, the unsprung mass, the track stiffness and damping and the station positions are not
published.  Here they are **fitted** to the eight hull-acceleration extrema of Table 1 (the hill at
10, 25, 30 and 40 km/h) by bounded least squares.  What is fitted is never a prediction; what was
held out (Table 3, the settling times) is predicted afterwards and reported as such.

Parameterisation (low-dimensional, physical)
--------------------------------------------
One value per quantity, the same at every station, each bounded by physics for an 8 t class
vehicle (one side), see :data:`BOUNDS`:

========  ==============================  =====================================================
name      meaning                         bounds and why
========  ==============================  =====================================================
``M_o``   half sprung mass [kg]           3200-4190: combat mass 7-9 t less ~0.6 t unsprung, /2
``M_w``   unsprung mass per station [kg]  40-160: a road wheel alone (~36 kg) up to wheel, arm
                                          and a share of the track
``K_w``   track stiffness [N/m]           1e6-4e6: lumped track/tyre models use 1e6-3e6
``D_w``   track damping [N s/m]           500-8000: track wheel-hop damping ratio ~0.02-0.3
``span``  first-to-last station [m]       2.1-2.8: FV101 class ~2.4 m; stations kept equally
                                          spaced and centred on the centroid
========  ==============================  =====================================================

``J_o`` is *not* fitted: with the stations symmetric about the centroid and equal springs, the
bounce of the hull is exactly decoupled from its pitch, so the hull's vertical acceleration does
not depend on ``J_o`` at all (:func:`trackmodel.article.identify_checks.sensitivity` computes a
zero column; it is not assumed).
The fit is done in the logarithm of each value (scale-free steps), with residuals relative to the
article's values, ``model / article - 1``.

Candidates
----------
Two hill geometries (``x3 = 0.375 m`` as printed, or the symmetric ``beta = 45 deg`` the text also
states), two sign conventions for the reported acceleration (``'up'``: the article's numbers are
up-positive like ours; ``'down'``: positive-down, so its minimum is our maximum negated, which its
``|min| > |max|`` might suggest), and two damper layouts, both printed by the article (``'1+5'``:
dampers at stations 1 and 5 only, as in eqs. 1-2 and 6-14; ``'all'``: ``D_i = 20 kN s/m`` at every
station, as section 4 states and eq. 3 writes).  The damper values are the article's; only their
layout is a candidate.  :func:`compare_candidates` fits all eight.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from typing import Mapping, Sequence

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from .._tools import field_error
from ..constants import ACCEL_LIMITS_G
from ..inputs import RoadProfile, hill
from ..metrics import critical_speed
from ..params import G, N_STATIONS, VehicleParams, reference_params
from ..solver import simulate
from .tables import MPH, TABLE1, TABLE3, table_critical_speed

__all__ = ["FIT_NAMES", "IDENTIFIABLE", "profile", "table3_error", "BOUNDS", "DAMPER_LAYOUTS",
           "GEOMETRIES",
           "SIGNS", "span", "params_from_values",
           "values_of", "candidate_road", "model_peaks", "FitResult", "fit_peaks",
           "fit_table1", "compare_candidates", "held_out_table3",
           "critical_speed_check", "article_critical_speeds", "FITS", "fit_record",
           "fitted_hill_kw", "identified_hill", "UNITS"]

FIT_NAMES = ("M_o", "M_w", "K_w", "D_w", "span")
"""The quantities that may be fitted (see the module docstring)."""

IDENTIFIABLE = ("M_o", "K_w")
"""The quantities Table 1 actually determines.  Fitting all of :data:`FIT_NAMES` lowers the rms
residual only slightly while ``M_w``, ``D_w`` and ``span`` wander to their bounds; the cost is
flat along ``D_w``, along the lighter half of ``M_w`` and the longer half of ``span``
(:func:`profile`): eight hull peaks rule out heavy wheels and a short running gear but do not
determine these three.  The identified set therefore fits ``M_o`` and ``K_w`` and keeps the others at their
sourced reference values."""

BOUNDS: dict[str, tuple[float, float, str]] = {
    "M_o": (3200.0, 4190.0, "combat mass 7-9 t (8 t class: FV101 Scorpion 7.9-8.1 t) less the "
                            "unsprung 10 x 60.7 kg, halved for one side (3197-4197 kg, rounded "
                            "inward)"),
    "M_w": (40.0, 160.0, "from a road wheel alone (Chrono M113: 35.6 kg) to wheel + whole arm "
                         "(+75.3 kg) + a share of the track"),
    "K_w": (1.0e6, 4.0e6, "lumped track/tyre stiffness of such models is 1e6-3e6 N/m; 4e6 allows "
                          "a stiff steel track"),
    "D_w": (500.0, 8000.0, "wheel-hop damping ratio from the track alone of about 0.02-0.3"),
    "span": (2.1, 2.8, "first-to-last station of an FV101-class running gear, about 2.4 m"),
}
"""Physical bounds of each fitted quantity (SI) with the reason."""

DAMPER_LAYOUTS = {"1+5": (20e3, 0.0, 0.0, 0.0, 20e3), "all": (20e3,) * 5}
"""Suspension damper layouts [N s/m]: eqs. (1)-(2), (6)-(14) (``'1+5'``) or section 4 and eq. (3)
(``'all'``)."""

GEOMETRIES = {"x3": {"x3": 0.375}, "beta45": {"beta_deg": 45.0}}
"""Hill geometry candidates: keyword arguments of :func:`trackmodel.inputs.hill`."""
SIGNS = ("up", "down")
"""Sign conventions of the article's reported acceleration."""

UNITS = {"M_o": "kg", "M_w": "kg", "K_w": "N/m", "D_w": "N s/m", "span": "m", "J_o": "kg m^2"}
"""SI unit of each fitted quantity."""

FITS = resources.files("trackmodel.data").joinpath("fits")
"""Where the record of each shipped fitted set lives: ``data/fits/<set>.toml`` beside the set's
``data/params/<set>.toml``, written with it by ``scripts/identify_parameters.py``.  A record
holds ``set``, ``geometry`` (a key of :data:`GEOMETRIES`), ``sign``, ``dampers`` (a key of
:data:`DAMPER_LAYOUTS`), ``fitted`` (the quantities fitted) and a table ``[hill]``: the keyword
arguments of :func:`trackmodel.inputs.hill` for the reading of section 6's hill the set was
fitted on (the data of the fit, so that no page repeats it by hand).

:meta hide-value:
"""


def span(p: VehicleParams) -> float:
    """Distance from the first to the last station, ``L_1 - L_5`` [m].

    Parameters
    ----------
    p : VehicleParams
        Parameter set (SI units).

    Returns
    -------
    float
        ``L_1 - L_5`` [m].
    """
    return float(p.L[0] - p.L[-1])


def params_from_values(values: Mapping[str, float], base: VehicleParams | None = None,
                       name: str = "custom") -> VehicleParams:
    """A parameter set from fitted quantities (any subset of :data:`FIT_NAMES` and ``J_o``).

    ``M_w``, ``K_w``, ``D_w`` are set equal at every station; ``span`` scales ``base.L``
    (positions keep their proportions about the centroid).  The rest comes from ``base``
    (default: the reference set).

    Parameters
    ----------
    values : mapping of str to float
        Quantity name (``M_o`` [kg], ``J_o`` [kg m^2], ``M_w`` [kg], ``K_w`` [N/m], ``D_w``
        [N s/m], ``span`` [m]) -> value in SI units.
    base : VehicleParams, optional
        The set providing every other value (default the reference set).
    name : str
        Name of the new set (free text; default ``'custom'``).

    Returns
    -------
    VehicleParams
        The new set (validated).

    Raises
    ------
    KeyError
        For a quantity outside :data:`FIT_NAMES` and ``J_o``.
    """
    base = reference_params() if base is None else base
    ch: dict = {}
    for kname, v in values.items():
        v = float(v)
        if kname in ("M_o", "J_o"):
            ch[kname] = v
        elif kname in ("M_w", "K_w", "D_w"):
            ch[kname] = [v] * N_STATIONS
        elif kname == "span":
            s = v / span(base)
            ch["L"] = [x * s for x in base.L]
        else:
            raise KeyError(f"unknown fitted quantity {kname!r}; allowed: "
                           f"{', '.join(FIT_NAMES + ('J_o',))}")
    return base.replace(name=name, **ch)


def values_of(p: VehicleParams, names: Sequence[str] = FIT_NAMES) -> dict[str, float]:
    """The fitted quantities of a set (station 1's value for per-station ones).

    Parameters
    ----------
    p : VehicleParams
        Parameter set (SI units).
    names : sequence of str
        Quantities to read: :data:`FIT_NAMES` (default) and/or ``J_o``.

    Returns
    -------
    dict of str to float
        Name -> value in SI units (kg, kg m^2, N/m, N s/m, m).
    """
    out = {}
    for n in names:
        out[n] = span(p) if n == "span" else (getattr(p, n) if n in ("M_o", "J_o")
                                              else getattr(p, n)[0])
    return out


def candidate_road(geometry: str) -> RoadProfile:
    """The hill of a geometry candidate (``'x3'`` or ``'beta45'``).

    Parameters
    ----------
    geometry : {'x3', 'beta45'}
        Key of :data:`GEOMETRIES`: the printed fall length ``x3 = 0.375 m``, or the symmetric
        fall at ``beta = 45 deg``.

    Returns
    -------
    RoadProfile
        The article's hill (:func:`trackmodel.inputs.hill`), heights and distances [m].
    """
    return hill(**GEOMETRIES[geometry])


def model_peaks(param_sets: Sequence[VehicleParams], road: RoadProfile,
                speeds_kmh: Sequence[float], sign: str = "up", t_end: float = 3.0,
                dt: float = 2e-3) -> np.ndarray:
    """Hull acceleration extrema in the article's convention, batched over sets and speeds.

    One :func:`trackmodel.solver.simulate` call runs ``len(param_sets) * len(speeds_kmh)``
    cases.  Extrema are exact (refined between grid points).

    Parameters
    ----------
    param_sets : sequence of VehicleParams
        Parameter sets (SI units).
    road : RoadProfile
        Road height over distance [m].
    speeds_kmh : sequence of float
        Speeds [km/h], > 0.
    sign : {'up', 'down'}
        ``'up'``: the article's acceleration is up-positive like ours; ``'down'``: it is
        positive-down.
    t_end, dt : float
        Simulated time and output step [s] (defaults 3 s and 2 ms; extrema are exact
        regardless of ``dt``).

    Returns
    -------
    ndarray (n_sets, 2, n_speeds)
        ``[:, 0]`` the minima, ``[:, 1]`` the maxima [m/s^2].  With ``sign='down'`` the
        article's minimum is our maximum negated and vice versa.
    """
    V = np.asarray(speeds_kmh, float) / 3.6
    ps = [p for p in param_sets for _ in V]
    r = simulate(ps, road, np.tile(V, len(param_sets)), t_end=t_end, dt=dt,
                 outputs=["y_o_ddot"])
    e = r.extrema("y_o_ddot")
    mn = e["min"].reshape(len(param_sets), V.size)
    mx = e["max"].reshape(len(param_sets), V.size)
    if sign == "down":
        mn, mx = -mx, -mn
    elif sign != "up":
        raise field_error("sign", sign, "'up' or 'down'")
    return np.stack([mn, mx], axis=1)


@dataclass
class FitResult:
    """A bounded least-squares fit of hull-acceleration extrema.

    ``values`` are the fitted quantities (SI), ``params`` the full set; ``target`` and
    ``model`` (2, n_speeds) the extrema [m/s^2] (row 0 minima, row 1 maxima); ``residual`` their
    relative difference ``model/target - 1``; ``at_bound`` which fitted quantities ended on a
    bound.
    """

    label: str
    geometry: str
    sign: str
    speeds_kmh: tuple[float, ...]
    free: tuple[str, ...]
    values: dict[str, float]
    params: VehicleParams
    target: np.ndarray
    model: np.ndarray
    residual: np.ndarray
    at_bound: dict[str, str | None]
    nfev: int
    success: bool
    message: str
    starts: int = 1
    all_costs: list = field(default_factory=list)
    dampers: str = "?"

    @property
    def rms(self) -> float:
        """Root-mean-square relative residual [-]."""
        return float(np.sqrt(np.mean(self.residual ** 2)))

    @property
    def max_abs(self) -> float:
        """Largest ``|relative residual|`` [-]."""
        return float(np.abs(self.residual).max())

    def frame(self):
        """Per-peak table: speed, extremum, article, model, residual [%]."""
        rows = []
        for j, v in enumerate(self.speeds_kmh):
            for r, lab in enumerate(("min", "max")):
                rows.append({"speed_kmh": v, "extremum": lab, "article_mps2": self.target[r, j],
                             "model_mps2": self.model[r, j],
                             "residual_pct": 100 * self.residual[r, j]})
        return pd.DataFrame(rows)

    def summary(self) -> dict:
        d = {"candidate": self.label, "geometry": self.geometry, "sign": self.sign,
             "dampers": self.dampers,
             "rms_pct": 100 * self.rms, "max_abs_pct": 100 * self.max_abs,
             "n_within_10pct": int(np.count_nonzero(np.abs(self.residual) <= 0.10)),
             "success": self.success}
        for n in self.free:
            d[n] = self.values[n]
            d[n + "_bound"] = self.at_bound[n] or ""
        return d


def fit_peaks(target: np.ndarray, speeds_kmh: Sequence[float], road: RoadProfile,
              sign: str = "up", free: Sequence[str] = FIT_NAMES,
              base: VehicleParams | None = None,
              bounds: Mapping[str, tuple] | None = None,
              starts: Sequence[Mapping[str, float]] | None = None, label: str = "fit",
              geometry: str = "?", t_end: float = 3.0, dt: float = 2e-3,
              tol: float = 1e-10, include_base: bool = True) -> FitResult:
    """Bounded least squares of relative extremum residuals.

    Parameters
    ----------
    target : array (2, n_speeds)
        Minima (row 0) and maxima (row 1) to fit [m/s^2], in the convention given by ``sign``.
    speeds_kmh : sequence of float
        Speeds [km/h], > 0, one per column of ``target``.
    road : RoadProfile
        The hill (geometry candidate), heights over distance [m].
    sign : {'up', 'down'}
        Sign convention of ``target``, see :func:`model_peaks`.
    free : sequence of str
        Quantities to fit (subset of :data:`FIT_NAMES`, or ``J_o``); the rest from ``base``.
    base : VehicleParams, optional
        The set providing the fixed values and the first start (default reference).
    bounds : mapping of str to tuple, optional
        Per-quantity ``(lo, hi, ...)`` in SI units (kg, kg m^2, N/m, N s/m, m), ``0 < lo < hi``;
        default :data:`BOUNDS` (physical).  ``J_o`` needs an explicit bound.
    starts : sequence of mapping, optional
        Extra starting points (mappings of free quantities to SI values); the fit is run from
        ``base`` (unless ``include_base`` is False) and from each, and the lowest cost kept.
    label : str
        Name of the fit and of its parameter set (free text; default ``'fit'``).
    geometry : str
        Label of the hill geometry, recorded in the result (free text, normally a key of
        :data:`GEOMETRIES`; default ``'?'``).
    t_end, dt : float
        Simulated time and output step [s] (defaults 3 s and 2 ms; extrema are exact
        regardless of ``dt``).
    tol : float
        ``ftol = xtol = gtol`` of :func:`scipy.optimize.least_squares` (``'trf'``) [-].
    include_base : bool
        Also start from ``base`` (default True); with False, ``starts`` must not be empty.

    Returns
    -------
    FitResult
        The fitted quantities [SI], the full set, the model's extrema [m/s^2] and the relative
        residuals [-] at the lowest cost over the starts.

    Notes
    -----
    The Jacobian is forward differences in ``log(value)`` (step 1e-5), all ``len(free) + 1``
    parameter sets in one batched simulation.
    """
    base = reference_params() if base is None else base
    bounds = dict(BOUNDS if bounds is None else bounds)
    free = tuple(free)
    target = np.asarray(target, float)
    lo = np.log([bounds[n][0] for n in free])
    hi = np.log([bounds[n][1] for n in free])

    def sets(thetas):
        return [params_from_values(dict(zip(free, np.exp(th))), base) for th in thetas]

    def peaks_many(thetas):
        return model_peaks(sets(thetas), road, speeds_kmh, sign, t_end, dt)

    h = 1e-5
    # the model's peaks at every point fun was run at: least_squares asks for the Jacobian
    # where it has just run fun, and the fit ends at one of those points (a case's peaks do
    # not depend on the other cases of its batch, so these are the same numbers)
    seen: dict = {}

    def fun(th):
        m = peaks_many([th])[0]
        seen[np.asarray(th, float).tobytes()] = m
        return (m / target - 1.0).ravel()

    def jac(th):
        ths = [th + h * np.eye(len(free))[j] for j in range(len(free))]
        m0 = seen.get(np.asarray(th, float).tobytes())
        m = peaks_many(ths if m0 is not None else [th] + ths)
        if m0 is None:
            m0, m = m[0], m[1:]
        r0 = (m0 / target - 1.0).ravel()
        r = (m / target[None] - 1.0).reshape(len(ths), -1)
        return ((r - r0) / h).T

    v0 = values_of(base, free)
    start_list = ([v0] if include_base else []) + [dict(v0, **s) for s in (starts or [])]
    if not start_list:
        raise ValueError("fit_peaks: no starting point (include_base=False and no starts)")
    best, costs = None, []
    for s in start_list:
        th0 = np.clip(np.log([s[n] for n in free]), lo + 1e-9, hi - 1e-9)
        r = least_squares(fun, th0, jac=jac, bounds=(lo, hi), method="trf", ftol=tol,
                          xtol=tol, gtol=tol, max_nfev=200)
        costs.append(float(r.cost))
        if best is None or r.cost < best.cost:
            best = r
    vals = dict(zip(free, np.exp(best.x).tolist()))
    p = params_from_values(vals, base, name=label)
    model = seen.get(np.asarray(best.x, float).tobytes())
    if model is None:
        model = model_peaks([p], road, speeds_kmh, sign, t_end, dt)[0]
    at = {}
    for j, n in enumerate(free):
        if best.x[j] <= lo[j] + 1e-6:
            at[n] = "lower"
        elif best.x[j] >= hi[j] - 1e-6:
            at[n] = "upper"
        else:
            at[n] = None
    return FitResult(label=label, geometry=geometry, sign=sign,
                     speeds_kmh=tuple(float(v) for v in speeds_kmh), free=free, values=vals,
                     params=p, target=target, model=model, residual=model / target - 1.0,
                     at_bound=at, nfev=int(best.nfev), success=bool(best.success),
                     message=str(best.message), starts=len(start_list), all_costs=costs)


def _table1_target() -> np.ndarray:
    return np.array([TABLE1.accel_min, TABLE1.accel_max], float)


def _default_starts(free: Sequence[str], bounds=None) -> list[dict]:
    """One extra start: the geometric centre of the bounds."""
    b = BOUNDS if bounds is None else bounds
    return [{n: math.sqrt(b[n][0] * b[n][1]) for n in free}]


def fit_table1(geometry: str = "beta45", sign: str = "up", free: Sequence[str] = FIT_NAMES,
               base: VehicleParams | None = None, n_starts: int = 2, start: str = "base",
               dampers: str = "1+5", **kw) -> FitResult:
    """Fit Table 1's eight extrema for one candidate (geometry x sign x damper layout).

    ``base`` (default the reference set) gives the fixed values, with its suspension damping
    replaced by the layout ``dampers`` (:data:`DAMPER_LAYOUTS`).  ``n_starts``: 2 starts from
    ``base`` and from the geometric centre of the bounds; 1 starts from ``start`` only
    (``'base'`` or ``'centre'``).

    Parameters
    ----------
    geometry : {'beta45', 'x3'}
        Hill geometry candidate, a key of :data:`GEOMETRIES` (default ``'beta45'``).
    sign : {'up', 'down'}
        Sign convention of the article's acceleration (:func:`model_peaks`; default ``'up'``).
    free : sequence of str
        Quantities to fit (subset of :data:`FIT_NAMES`, or ``J_o`` with explicit bounds).
    base : VehicleParams, optional
        The set providing the fixed values (default the reference set).
    n_starts : int
        2 (default, or any value > 1): start from ``base`` and from the centre of the bounds;
        1: from ``start`` only.
    start : {'base', 'centre'}
        The single start when ``n_starts`` is 1 (default ``'base'``).
    dampers : {'1+5', 'all'}
        Suspension damper layout, a key of :data:`DAMPER_LAYOUTS` (default ``'1+5'``).
    **kw
        Further keyword arguments of :func:`fit_peaks` (``bounds``, ``t_end`` [s], ``dt`` [s],
        ``tol``).

    Returns
    -------
    FitResult
        The fit, labelled ``'<geometry>/<sign>/D:<dampers>'``.
    """
    base = (reference_params() if base is None else base).replace(D=list(DAMPER_LAYOUTS[dampers]))
    if n_starts > 1:
        starts, inc = _default_starts(free), True
    elif start == "centre":
        starts, inc = _default_starts(free), False
    else:
        starts, inc = [], True
    f = fit_peaks(_table1_target(), TABLE1.speeds_kmh, candidate_road(geometry), sign,
                  free=free, base=base, starts=starts, label=f"{geometry}/{sign}/D:{dampers}",
                  geometry=geometry, include_base=inc, **kw)
    f.dampers = dampers
    return f


def compare_candidates(n_starts: int = 2, dampers: Sequence[str] = tuple(DAMPER_LAYOUTS),
                       geometries: Sequence[str] = tuple(GEOMETRIES),
                       signs: Sequence[str] = SIGNS, **kw) -> tuple[list[FitResult], "object"]:
    """Fit every candidate (geometries x signs x damper layouts; default all eight).

    Parameters
    ----------
    n_starts : int
        Starts per fit (see :func:`fit_table1`; default 2).
    dampers : sequence of str
        Damper layouts, keys of :data:`DAMPER_LAYOUTS` (default both).
    geometries : sequence of str
        Hill geometries, keys of :data:`GEOMETRIES` (default both).
    signs : sequence of str
        Sign conventions, items of :data:`SIGNS` (default both).
    **kw
        Further keyword arguments of :func:`fit_table1` (``free``, ``base``, ``start``) and
        :func:`fit_peaks` (``bounds``, ``t_end`` [s], ``dt`` [s], ``tol``).

    Returns
    -------
    (list of FitResult, pandas.DataFrame)
        The fits, best first (lowest rms), and their summary table.
    """
    fits = [fit_table1(g, s, n_starts=n_starts, dampers=d, **kw)
            for d in dampers for g in geometries for s in signs]
    fits.sort(key=lambda f: f.rms)
    rows = []
    for f in fits:
        d = f.summary()
        d["table3_rms_pct"], d["table3_max_pct"] = table3_error(f)
        rows.append(d)
    return fits, pd.DataFrame(rows)


def table3_error(fit: FitResult) -> tuple[float, float]:
    """Held-out check of a fit: rms and largest ``|error|`` [%] of its prediction of Table 3's
    TOSAN row at 5 and 15 mph (four extrema, not fitted), in the fit's sign convention.

    Parameters
    ----------
    fit : FitResult
        A fit of :func:`fit_table1` (its ``geometry`` a key of :data:`GEOMETRIES`).

    Returns
    -------
    (float, float)
        The rms and the largest ``|error|`` [%].
    """
    h = held_out_table3(fit.params, candidate_road(fit.geometry), fit.sign)
    e = h["error_pct"].to_numpy()[:4]
    return float(np.sqrt(np.mean(e ** 2))), float(np.abs(e).max())


def profile(name: str, values: Sequence[float], geometry: str = "beta45", sign: str = "up",
            free: Sequence[str] = IDENTIFIABLE, base: VehicleParams | None = None,
            dampers: str = "1+5"):
    """Profile of the fit along one quantity: fix ``name`` at each of ``values`` and refit
    ``free``.  A flat rms means Table 1 does not determine ``name``.

    Parameters
    ----------
    name : str
        The quantity to fix, one of :data:`FIT_NAMES` or ``J_o``.
    values : sequence of float
        Its values, in SI units (kg, kg m^2, N/m, N s/m or m).
    geometry : {'beta45', 'x3'}
        Hill geometry candidate, a key of :data:`GEOMETRIES` (default ``'beta45'``).
    sign : {'up', 'down'}
        Sign convention of the article's acceleration (:func:`model_peaks`; default ``'up'``).
    free : sequence of str
        Quantities refitted at each value (default :data:`IDENTIFIABLE`); should not hold
        ``name``, which would then be refitted too.
    base : VehicleParams, optional
        The set providing the other values (default the reference set).
    dampers : {'1+5', 'all'}
        Suspension damper layout, a key of :data:`DAMPER_LAYOUTS` (default ``'1+5'``).

    Returns
    -------
    pandas.DataFrame
        ``name``, ``value``, ``rms_pct``, ``max_abs_pct`` and the refitted ``free`` values.
    """
    base = reference_params() if base is None else base
    rows = []
    for v in values:
        b = params_from_values({name: v}, base)
        f = fit_table1(geometry, sign, free=free, base=b, n_starts=1, dampers=dampers)
        rows.append({"name": name, "value": float(v), "rms_pct": 100 * f.rms,
                     "max_abs_pct": 100 * f.max_abs, **{n: f.values[n] for n in free}})
    return pd.DataFrame(rows)


# -- held-out predictions ------------------------------------------------------------------------
def held_out_table3(p: VehicleParams, road: RoadProfile, sign: str = "up",
                    t_end: float = 4.0, dt: float = 1e-3):
    """Prediction of Table 3's TOSAN row (not fitted) at the mph speeds and at the text's km/h.

    Table 3 gives the article's own model at 5 and 15 mph (8.05, 24.14 km/h); the text calls the
    same cases 10 and 24, or 10 and 25 km/h.  Both pairs are predicted.

    Parameters
    ----------
    p : VehicleParams
        Parameter set (SI units).
    road : RoadProfile
        The hill, heights over distance [m].
    sign : {'up', 'down'}
        Sign convention of the article's acceleration (:func:`model_peaks`; default ``'up'``).
    t_end, dt : float
        Simulated time and output step [s] (defaults 4 s and 1 ms).

    Returns
    -------
    pandas.DataFrame
        ``label``, ``speed_kmh``, ``extremum``, ``article_mps2``, ``predicted_mps2``, ``error_pct``.
    """
    pairs = [("5 mph", 5 * MPH, 0), ("15 mph", 15 * MPH, 1), ("'10 km/h'", 10.0, 0),
             ("'25 km/h'", 25.0, 1)]
    m = model_peaks([p], road, [v for _, v, _ in pairs], sign, t_end, dt)[0]
    rows = []
    for j, (lab, v, col) in enumerate(pairs):
        for r, ext, art in ((0, "min", TABLE3.tosan_min[col]), (1, "max", TABLE3.tosan_max[col])):
            rows.append({"label": lab, "speed_kmh": v, "extremum": ext, "article_mps2": art,
                         "predicted_mps2": m[r, j], "error_pct": 100 * (m[r, j] / art - 1)})
    return pd.DataFrame(rows)


# -- critical speeds ---------------------------------------------------------------------------
def article_critical_speeds(limits_g: Sequence[float] = ACCEL_LIMITS_G):
    """What the article's own Table 1 (and the identical Table 2) imply, by interpolation.

    Parameters
    ----------
    limits_g : sequence of float
        Acceleration limits [g] (default the article's 3.2 g and 4 g).

    Returns
    -------
    pandas.DataFrame
        For each limit [g] and magnitude (``peak`` = ``max(|min|, |max|)``, ``|min|``,
        ``|max|``; :func:`trackmodel.article.tables.table_critical_speed`), the interpolated speed
        [km/h] at which Table 1 reaches it.
    """
    rows = []
    for lg in limits_g:
        row = {"limit_g": lg, "limit_mps2": lg * G}
        for col in ("peak", "min", "max"):
            row[f"table1_{col}_kmh"] = table_critical_speed(lg * G, TABLE1, col)
        rows.append(row)
    return pd.DataFrame(rows)


def critical_speed_check(sets: Mapping[str, tuple[VehicleParams, RoadProfile]],
                         limits_g: Sequence[float] = ACCEL_LIMITS_G, v_min_kmh: float = 5.0,
                         v_max_kmh: float = 80.0, n_sweep: int = 76, chunk: int = 32):
    """Critical speeds from the model for several (set, road) pairs and limits.

    Uses :func:`trackmodel.metrics.critical_speed` (sweep + false position, exact peaks).

    Parameters
    ----------
    sets : mapping of str to (VehicleParams, RoadProfile)
        Case label -> parameter set (SI units) and road height over distance [m].
    limits_g : sequence of float
        Acceleration limits [g] (default 3.2 g and 4 g).
    v_min_kmh, v_max_kmh : float
        Sweep range [km/h], ``0 < v_min_kmh < v_max_kmh`` (default 5 to 80 km/h).
    n_sweep : int
        Number of sweep speeds, an integer >= 2 (default 76: 1 km/h spacing).
    chunk : int
        Cases simulated per batch, an integer >= 1 (memory bound for long terrain runs).

    Returns
    -------
    pandas.DataFrame
        ``case``, ``limit_g``, ``critical_speed_kmh`` (empty where censored), ``bound_kmh`` and
        ``censored`` (the search's end and ``'above'``/``'below'`` where censored:
        :attr:`trackmodel.metrics.CriticalSpeed.outcome`), ``bracket_kmh`` (the sweep interval
        of a crossing found, else empty).
    """
    rows = []
    for lab, (p, road) in sets.items():
        for lg in limits_g:
            cs = critical_speed(p, road, lg * G, v_min=v_min_kmh / 3.6, v_max=v_max_kmh / 3.6,
                                n_sweep=n_sweep, chunk=chunk)
            c = cs.outcome_kmh
            rows.append({"case": lab, "limit_g": lg, "critical_speed_kmh": c.value,
                         "bound_kmh": c.bound, "censored": c.flag if c.censored else "",
                         "bracket_kmh": ("" if c.censored else
                                         f"{cs.bracket[0] * 3.6:.1f}-{cs.bracket[1] * 3.6:.1f}")})
    return pd.DataFrame(rows)


# -- the record of a shipped fit -------------------------------------------------------------------
def fit_record(name: str = "identified") -> dict:
    """The record of a shipped fitted set: what it was fitted on (:data:`FITS`).

    Parameters
    ----------
    name : str
        Name of a shipped fitted parameter set (default ``'identified'``).

    Returns
    -------
    dict
        ``set``, ``geometry``, ``sign``, ``dampers``, ``fitted`` and ``hill`` (keyword arguments
        of :func:`trackmodel.inputs.hill`, lengths in m, angles in degrees).

    Raises
    ------
    KeyError
        If no record of that name ships.
    """
    res = FITS.joinpath(f"{name}.toml")
    if not res.is_file():
        have = sorted(f.name[:-5] for f in FITS.iterdir() if f.name.endswith(".toml"))
        raise KeyError(f"fit: no record of a fitted set named {name!r}; available: "
                       + ", ".join(have))
    return tomllib.loads(res.read_text(encoding="utf-8"))


def fitted_hill_kw(name: str = "identified") -> dict[str, float]:
    """Keyword arguments of :func:`trackmodel.inputs.hill` for the hill a set was fitted on.

    Parameters
    ----------
    name : str
        Name of a shipped fitted parameter set (default ``'identified'``).

    Returns
    -------
    dict of str to float
        E.g. ``{'beta_deg': 45.0}`` (lengths in m, angles in degrees), from :func:`fit_record`.
    """
    return dict(fit_record(name)["hill"])


def identified_hill(name: str = "identified") -> RoadProfile:
    """The hill a shipped fitted set was fitted on, to run that set on.

    Parameters
    ----------
    name : str
        Name of a shipped fitted parameter set (default ``'identified'``).

    Returns
    -------
    RoadProfile
        :func:`trackmodel.inputs.hill` with :func:`fitted_hill_kw`, heights and distances [m].
    """
    return hill(**fitted_hill_kw(name))

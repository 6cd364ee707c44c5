r"""How sure are the numbers: uncertainty of the headline results over the unpublished parameters.

The article publishes only the suspension stiffness and damping (section 4).  Every other
parameter of the model is a sourced guess (``data/params/reference.toml``).  This module puts a
documented distribution on each (:func:`load_priors`, data in ``data/priors/*.toml``), draws
parameter sets from it and propagates them to the book's headline numbers:

* the Table 1 peaks: minimum and maximum hull vertical acceleration on the hill at each article
  speed (10, 25, 30, 40 km/h), exact between grid points
  (:meth:`trackmodel.timeresp.Response.extrema`);
* the critical speeds at 3.2 g and 4 g: lowest speed at which the exact peak ``|hull
  acceleration|`` on the hill reaches the limit (as :func:`trackmodel.metrics.critical_speed`);
* the lift-off speed: 0 where a wheel lifts even at rest on the hill
  (:func:`trackmodel.validity.rest_minimum`, exact), else the lowest speed at which any
  station's total track force ``P_tot_i`` turns
  negative on the hill (as :func:`trackmodel.validity.validity_limit_speed`, criterion
  ``'lift_off'``; grid extrema of the force, which has a direct feed-through);
* the ride-limited speed: lowest speed at which the absorbed power at the hull centroid on an
  ISO 8608 class D road reaches the NRMM 6 W (spectral route,
  :func:`trackmodel.frequency.ride_limited_speed`, as on the design-map page).

Propagation is plain Monte Carlo (:func:`monte_carlo`, seeded :class:`numpy.random.Generator`,
reproducible) and the global sensitivity is the Sobol first- and total-order indices of SALib
(Saltelli's scheme, :func:`sobol_indices`), over the same factors.

Efficiency
----------
The unit of work is a :class:`SampleChunk` (picklable): a block of factor vectors and the
settings.  :func:`evaluate_chunk` is a pure function ``chunk -> dict of arrays``; :func:`evaluate`
splits the samples into chunks and hands them to ``map_fn`` (default the built-in ``map``; any
``map``-like engine, e.g. one built on :func:`trackmodel.parallel.run_chunks` (dask) or a dask
``client.map`` + ``gather``, parallelises it without touching the model).  Inside a chunk:

1. Table 1 peaks: one :func:`~trackmodel.solver.simulate` call per article speed for all sets of
   the chunk.
2. Critical speeds: one progressive speed grid (every 5 km/h from 10 to 60 km/h, so that it holds
   the article speeds, whose peaks are reused from step 1; a draw already over a limit at 10 km/h
   is reported at 10 km/h) for all sets at once, each set leaving
   the grid once it has crossed the higher limit; both limits share the grid; then a batched
   Illinois refinement of each set's crossing (:func:`trackmodel.search.first_crossing`, the
   package's one speed search), one solver call per iteration for all unconverged sets.
3. Lift-off speed: the same scheme on the track-force margin.
4. Ride-limited speed: the spectral evaluator, batched over the chunk's sets.

Contact model
-------------
The quantities are computed through a *model* object named by the ``model`` setting
(:data:`MODELS`): ``'linear'``, the article's linear model (:class:`LinearModel`), or
``'unilateral'``, the contact model of :mod:`trackmodel.contact` (:class:`ContactModel`: wheels
may leave the ground, bump stops), which computes the Table 1 peaks and the critical speeds only
(its ``computes``; :attr:`UQSettings.names` leaves the others out) and costs seconds per draw
instead of milliseconds (``benchmarks/bench_uncertainty.py`` prints the ratio), so the book runs
it on the first draws of the same seeded sample (:func:`paired_changes`), its critical speeds on
fewer of them (``critical_on`` of :func:`evaluate`).  Its cost is per simulated case (the
switches of each run): a draw is one contact run of its set at the Table 1 speeds, then one
per step of the critical-speed search, the same search as the linear model's
(:func:`evaluate_chunk`).  Another model plugs in by
registering an object with :class:`LinearModel`'s methods.
"""
from __future__ import annotations

import math
import sys
import time
import tomllib
import dataclasses
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np
import pandas as pd
from tqdm import tqdm

from . import censored
from .constants import ACCEL_LIMITS_G, LIFT_OFF_FLOOR_KMH
from .frequency import ride_limited_speed
from .inputs import RoadProfile, hill
from .model import static_equilibrium
from .parallel import run_chunks
from .params import (FIELDS, G, N_STATIONS, PER_STATION, SCALARS, VehicleParams, load_params,
                     params_from_dict, reference_params)
from ._tools import TrackmodelError, field_error, rule_error
from .search import first_crossing
from .solver import simulate
from .sweep import sweep
from .validity import FORCE_OUTPUTS, rest_minimum

__all__ = ["PriorError", "Factor", "Priors", "load_priors", "available_priors", "default_priors",
           "UQSettings", "censor", "censored_quantiles", "censored_columns", "search_range",
           "SampleChunk",
           "LinearModel", "ContactModel", "MODELS", "evaluate_chunk", "evaluate", "monte_carlo",
           "sobol_indices", "quantile_table", "convergence", "reference_values",
           "param_columns", "params_from_row", "quantity_names", "QUANTITY_LABELS",
           "sample_frame", "MCResult", "SobolResult", "salib_problem", "chunk_map",
           "paired_changes"]

_DATA = "trackmodel.data.priors"
DISTRIBUTIONS = ("uniform", "triangular", "loguniform")
APPLY = ("scalar", "radius_of_gyration", "all_stations", "span", "centroid_offset")


class PriorError(TrackmodelError):
    """A priors file is invalid (one line naming the file, the factor and the field)."""


def _stations_at(base: Sequence[float], v: float) -> list[float]:
    """Station 1 at ``v``, the others in the base set's ratio to station 1 (``v`` at every
    station where the set has one value for all, or a zero at station 1)."""
    b0 = float(base[0])
    if b0 == 0:
        return [float(v)] * N_STATIONS
    return [float(v) * (float(x) / b0) for x in base]


@dataclass(frozen=True)
class Factor:
    """One uncertain quantity: its distribution, how it sets the parameters, and its source.

    ``lo``, ``hi`` bound the support (unit ``unit``); ``mode`` is the triangular mode (for the
    other shapes it is the reference value, for display only); ``relative`` the file's ``[a,
    b]`` where the range was stated relative to the base set (None: stated absolutely).
    """

    name: str
    param: str
    apply: str
    dist: str
    lo: float
    hi: float
    mode: float
    unit: str
    source: str
    relative: tuple | None = None

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Inverse CDF: values [unit] of uniform numbers ``u`` in [0, 1].

        Parameters
        ----------
        u : array_like of float
            Probabilities in [0, 1] [-], any shape.

        Returns
        -------
        numpy.ndarray
            The factor's values at those probabilities, same shape as ``u``, in the factor's
            unit ``unit`` (e.g. kg, N/m, m).
        """
        u = np.asarray(u, float)
        a, b = self.lo, self.hi
        if self.dist == "uniform":
            return a + (b - a) * u
        if self.dist == "loguniform":
            return np.exp(math.log(a) + (math.log(b) - math.log(a)) * u)
        c = (self.mode - a) / (b - a)                        # triangular
        return np.where(u < c, a + np.sqrt(u * (b - a) * (self.mode - a)),
                        b - np.sqrt((1 - u) * (b - a) * (b - self.mode)))

    def moments(self) -> tuple[float, float]:
        """Mean and standard deviation of the distribution [unit] (closed forms).

        Returns
        -------
        tuple of float
            ``(mean, sd)`` in the factor's unit ``unit``.
        """
        a, b, c = self.lo, self.hi, self.mode
        if self.dist == "uniform":
            return (a + b) / 2, (b - a) / math.sqrt(12)
        if self.dist == "triangular":
            m = (a + b + c) / 3
            var = (a * a + b * b + c * c - a * b - a * c - b * c) / 18
            return m, math.sqrt(var)
        la, lb = math.log(a), math.log(b)
        m = (b - a) / (lb - la)
        m2 = (b * b - a * a) / (2 * (lb - la))
        return m, math.sqrt(max(m2 - m * m, 0.0))


@dataclass(frozen=True)
class Priors:
    """The joint prior: independent :class:`Factor` s applied to a base parameter set."""

    name: str
    factors: tuple[Factor, ...]
    base: VehicleParams
    fixed: tuple[str, ...]
    fixed_source: str

    @property
    def names(self) -> list[str]:
        """The factor names, in the order of :attr:`factors` (the columns of the samples)."""
        return [f.name for f in self.factors]

    @property
    def dim(self) -> int:
        """Number of factors ``d``."""
        return len(self.factors)

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Factor values (n, d) of uniform numbers (n, d) in [0, 1].

        Parameters
        ----------
        u : array_like of float, shape (n, d) or (d,)
            Probabilities in [0, 1] [-], one column per factor (in the order of
            :attr:`factors`); a single row may be given as (d,).

        Returns
        -------
        numpy.ndarray, shape (n, d)
            Column ``j`` is :meth:`Factor.ppf` of factor ``j`` [factor ``j``'s unit].

        Raises
        ------
        ValueError
            If ``u`` does not have one column per factor.
        """
        u = np.atleast_2d(np.asarray(u, float))
        if u.shape[1] != self.dim:
            raise ValueError(f"u: expected {self.dim} columns (one per factor), got {u.shape[1]}")
        return np.column_stack([f.ppf(u[:, j]) for j, f in enumerate(self.factors)])

    def sample(self, n: int, rng: "np.random.Generator | int | None" = None) -> np.ndarray:
        """``n`` independent draws (n, d) [factor units] from a seeded Generator.

        Parameters
        ----------
        n : int
            Number of draws, >= 0.
        rng : numpy.random.Generator, int or None
            The generator, or a seed for :func:`numpy.random.default_rng` (None: fresh,
            unseeded entropy; the draws are then not reproducible).

        Returns
        -------
        numpy.ndarray, shape (n, d)
            One row per draw, one column per factor [factor units].
        """
        rng = np.random.default_rng(rng)
        return self.ppf(rng.random((int(n), self.dim)))

    def reference_values(self) -> np.ndarray:
        """The factor values (d,) of the base set itself (the single sourced value).

        Returns
        -------
        numpy.ndarray, shape (d,)
            One value per factor [factor units]: the base set's field for ``'scalar'`` and
            ``'all_stations'`` (station 1), ``sqrt(J_o / M_o)`` [m] for
            ``'radius_of_gyration'``, ``L_1 - L_5`` [m] for ``'span'`` and ``-(L_1 + L_5) / 2``
            [m] for ``'centroid_offset'``.
        """
        return np.array([_own_value(f.apply, f.param, self.base) for f in self.factors], float)

    def to_params(self, values: np.ndarray, name: str = "sample") -> list[VehicleParams]:
        """Validated parameter sets, one per row of factor values (``base.replace(...)``).

        Parameters
        ----------
        values : array_like of float, shape (n, d) or (d,)
            Factor values, one column per factor [factor units] (e.g. from :meth:`sample` or
            :meth:`ppf`).
        name : str
            Prefix of the sets' names (free text; default ``'sample'``): row ``i`` is named
            ``f"{name}{i}"``.

        Returns
        -------
        list of VehicleParams
            One set per row (SI units): the base set with each factor applied as its ``apply``
            says; an ``'all_stations'`` factor sets station 1 and the other stations keep the
            base set's ratio to it; the stations keep their relative spacing, scaled to the
            span and shifted by the centroid offset; ``J_o = M_o r^2`` when the radius of
            gyration ``r`` [m] is a factor.  Every factor at the base set's own value
            (:meth:`reference_values`) gives the base set back.

        Raises
        ------
        trackmodel.params.ParameterError
            If a resulting set is invalid (one line naming the field).
        """
        values = np.atleast_2d(np.asarray(values, float))
        b = self.base
        # the stations about the middle of the running gear (L1 + L5 = 0); a draw scales them
        # to its span and puts that middle at -offset from the centroid
        Lsym = np.asarray(b.L) - (b.L[0] + b.L[-1]) / 2
        span0 = Lsym[0] - Lsym[-1]
        out = []
        for i, row in enumerate(values):
            ch: dict = {}
            r_g, span, off = None, span0, -(b.L[0] + b.L[-1]) / 2
            for f, v in zip(self.factors, row):
                v = float(v)
                if f.apply == "scalar":
                    ch[f.param] = v
                elif f.apply == "radius_of_gyration":
                    r_g = v
                elif f.apply == "all_stations":
                    ch[f.param] = _stations_at(getattr(b, f.param), v)
                elif f.apply == "span":
                    span = v
                else:
                    off = v
            if r_g is not None:
                ch["J_o"] = ch.get("M_o", b.M_o) * r_g * r_g
            ch["L"] = [float(x) for x in Lsym * (span / span0) - off]
            out.append(b.replace(name=f"{name}{i}", **ch))
        return out

    def frame(self):
        """The priors as a table: factor, parameter, shape, range, mode, mean, sd, source.

        Returns
        -------
        pandas.DataFrame
            One row per factor: ``factor``, ``sets``, ``how``, ``unit``, ``shape``, ``low``,
            ``mode`` (NaN unless triangular), ``high``, ``mean``, ``sd``, ``reference`` (the
            base set's value) and ``source``; values in the factor's ``unit``; and, if a
            factor is stated relative to the base set, ``relative`` (its ``a to b``, empty for
            the absolute ones).
        """
        ref = self.reference_values()
        rows = []
        for f, r in zip(self.factors, ref):
            m, s = f.moments()
            rows.append({"factor": f.name, "sets": f.param, "how": f.apply, "unit": f.unit,
                         "shape": f.dist, "low": f.lo, "mode": f.mode if f.dist == "triangular"
                         else math.nan, "high": f.hi, "mean": m, "sd": s, "reference": r,
                         "source": f.source})
            if any(g.relative is not None for g in self.factors):
                rows[-1]["relative"] = ("" if f.relative is None else
                                        f"{f.relative[0]:g} to {f.relative[1]:g}")
        return pd.DataFrame(rows)


def available_priors() -> list[str]:
    """Names of the shipped priors (``'reference'``).

    Returns
    -------
    list of str
        The stems of ``data/priors/*.toml``, sorted.
    """
    return sorted(p.name[:-5] for p in resources.files(_DATA).iterdir()
                  if p.name.endswith(".toml"))


def default_priors(params: "VehicleParams | str | None" = None) -> str:
    """The shipped priors a build of ``params`` uses when none is named.

    Parameters
    ----------
    params : VehicleParams, str or None
        The build's set, anything :func:`trackmodel.params.load_params` accepts.

    Returns
    -------
    str
        ``'reference'`` (the absolute ranges of the article's vehicle) for the reference set
        (the same values), ``'relative'`` (ranges around the set's own values) for any other.
    """
    p = load_params(params)
    return "reference" if p.digest() == reference_params().digest() else "relative"


def _own_value(apply: str, param: str, b: VehicleParams) -> float:
    """The base set's own value of a factor (as :meth:`Priors.reference_values`)."""
    if apply == "scalar":
        return float(getattr(b, param))
    if apply == "radius_of_gyration":
        return math.sqrt(b.J_o / b.M_o)
    if apply == "all_stations":
        return float(getattr(b, param)[0])
    if apply == "span":
        return float(b.L[0] - b.L[-1])
    return -(b.L[0] + b.L[-1]) / 2


def _factor(name: str, d: Mapping, base: VehicleParams) -> Factor:
    def num(key, v=None):
        v = d.get(key) if v is None else v
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise field_error(f"factors.{name}.{key}", v, "a finite number", error=PriorError)
        return float(v)

    for key in ("param", "apply", "dist", "unit", "source"):
        if not isinstance(d.get(key), str) or not d.get(key):
            raise rule_error(f"factors.{name}.{key}", "missing", "a non-empty string", error=PriorError)
    if d["param"] not in FIELDS:
        raise field_error(f"factors.{name}.param", d['param'], ', '.join(FIELDS), error=PriorError)
    if d["apply"] not in APPLY:
        raise field_error(f"factors.{name}.apply", d['apply'], ', '.join(APPLY), error=PriorError)
    if d["dist"] not in DISTRIBUTIONS:
        raise field_error(f"factors.{name}.dist", d["dist"], ", ".join(DISTRIBUTIONS), error=PriorError)
    rel = None
    if "relative" in d:
        r = d["relative"]
        absolute = [k for k in ("lo", "hi", "mode") if k in d]
        if absolute:
            raise field_error(f"factors.{name}.{absolute[0]}", "a value beside 'relative'",
                              "either lo, hi (and mode) or relative = [low, high]", fmt="s",
                              error=PriorError)
        if not isinstance(r, list) or len(r) != 2:
            raise field_error(f"factors.{name}.relative", r, "[low, high]", error=PriorError)
        rel = (num("relative", r[0]), num("relative", r[1]))
        own = _own_value(d["apply"], d["param"], base)
        if d["apply"] == "centroid_offset":          # a fraction of the span, added
            span = float(base.L[0] - base.L[-1])
            lo, hi = own + rel[0] * span, own + rel[1] * span
        else:                                        # a factor of the set's own value
            if own <= 0:
                raise field_error(f"factors.{name}.relative", f"{own:g} {d['unit']} in the set "
                                  f"{base.name!r}", "an absolute range (lo, hi)", fmt="s",
                                  error=PriorError)
            lo, hi = own * rel[0], own * rel[1]
        mode = own
        if not rel[0] < rel[1] or not lo <= mode <= hi:
            one = "0" if d["apply"] == "centroid_offset" else "1"
            raise field_error(f"factors.{name}.relative", list(rel), f"low < high, low <= {one} <= "
                              "high (the set's own value)", error=PriorError)
    else:
        lo, hi, mode = num("lo"), num("hi"), num("mode")
    if not lo < hi or not lo <= mode <= hi:
        raise rule_error(f"factors.{name}", f"got lo={lo:g}, mode={mode:g}, hi={hi:g}",
                         "lo <= mode <= hi and lo < hi", error=PriorError)
    if d["dist"] == "loguniform" and lo <= 0:
        raise rule_error(f"factors.{name}.lo", f"got {lo:g}", "> 0 for 'loguniform'", error=PriorError)
    if d["apply"] != "centroid_offset" and lo <= 0:
        raise rule_error(f"factors.{name}.lo", f"got {lo:g}", f"> 0 ({d['unit']})", error=PriorError)
    return Factor(name, d["param"], d["apply"], d["dist"], lo, hi, mode, d["unit"], d["source"],
                  rel)


def load_priors(name: str = "reference", base: "VehicleParams | str | None" = None) -> Priors:
    """Priors from ``data/priors/<name>.toml`` or a priors file (see the shipped files'
    comments for every source).

    A factor states its range either absolutely (``lo``, ``hi`` and ``mode``, in its unit: the
    article's vehicle in ``reference.toml``) or relative to the base set (``relative = [a,
    b]``: from ``a`` to ``b`` times the set's own value, or, for a ``'centroid_offset'``, the
    set's own offset plus ``a`` to ``b`` times its span; the mode is the set's own value;
    ``relative.toml``).

    Parameters
    ----------
    name : str or path
        Name of a shipped priors file, one of :func:`available_priors` (default
        ``'reference'``), or the path of a ``.toml`` priors file.
    base : VehicleParams, str or None
        The base parameter set, anything :func:`trackmodel.params.load_params` accepts (SI
        units); it provides every field the factors do not set, among them the fixed ``k``
        [N/m] and ``D`` [N s/m], and the own values of the relative factors.  None (default):
        the file's ``base`` entry (default ``'reference'``).

    Returns
    -------
    Priors
        The factors (independent), the base set, the fixed fields and their source; ``name``
        is the file's stem.

    Raises
    ------
    PriorError
        One line naming the file, the factor and the field, if the file is invalid, cannot be
        read or ``name`` is not shipped.
    """
    text = str(name)
    path = Path(text)
    if path.suffix.lower() == ".toml" or "/" in text or path.exists():
        label = path.name
        try:
            raw = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise PriorError(f"priors {label}: cannot read ({exc.strerror})") from None
    else:
        res = resources.files(_DATA).joinpath(f"{text}.toml")
        if not res.is_file():
            raise PriorError(f"priors: no shipped priors named {text!r}; available: "
                             + ", ".join(available_priors()))
        label, raw = f"{text}.toml", res.read_text(encoding="utf-8")
    try:
        data = tomllib.loads(raw)
    except tomllib.TOMLDecodeError as exc:
        raise PriorError(f"priors {label}: not valid TOML ({exc})") from None
    b = load_params(data.get("base", "reference") if base is None else base)
    try:
        facs = data.get("factors", {})
        if not isinstance(facs, Mapping) or not facs:
            raise PriorError("factors: no [factors.*] tables")
        facs = tuple(_factor(k, v if isinstance(v, Mapping) else {}, b)
                     for k, v in facs.items())
    except PriorError as exc:
        raise PriorError(f"priors {label}: {exc}") from None
    return Priors(path.stem if label == path.name else text, facs, b,
                  tuple(data.get("fixed", ())), str(data.get("fixed_source", "")))


# -- the quantities -------------------------------------------------------------------------
QUANTITY_LABELS = {
    "critical_speed_3p2g_kmh": "critical speed 3.2 g [km/h]",
    "critical_speed_4g_kmh": "critical speed 4 g [km/h]",
    "lift_off_kmh": "lift-off speed [km/h]",
    "ride_limited_kmh": "ride-limited speed, class D, 6 W [km/h]",
}


def _vtag(v: float) -> str:
    return f"{float(v):g}".replace(".", "p")


def _gtag(g: float) -> str:
    return f"{float(g):g}".replace(".", "p")


def quantity_names(speeds_kmh: Sequence[float] = (10, 25, 30, 40),
                   limits_g: Sequence[float] = ACCEL_LIMITS_G) -> list[str]:
    """Column names of the outputs: ``hull_accel_min_v10`` [m/s^2] ..., then the speeds [km/h].

    Parameters
    ----------
    speeds_kmh : sequence of float
        Speeds of the Table 1 peaks [km/h] (default the article's 10, 25, 30, 40).
    limits_g : sequence of float
        Critical-speed limits [g] (default 3.2 and 4).

    Returns
    -------
    list of str
        ``hull_accel_min_v<speed>`` and ``hull_accel_max_v<speed>`` per speed [m/s^2], then
        ``critical_speed_<limit>g_kmh`` per limit, ``lift_off_kmh`` and ``ride_limited_kmh``
        [km/h]; a decimal point in a tag is written ``p`` (``3p2g``).
    """
    out = []
    for v in speeds_kmh:
        out += [f"hull_accel_min_v{_vtag(v)}", f"hull_accel_max_v{_vtag(v)}"]
    out += [f"critical_speed_{_gtag(g)}g_kmh" for g in limits_g]
    return out + ["lift_off_kmh", "ride_limited_kmh"]


@dataclass(frozen=True)
class UQSettings:
    """What is computed and how (SI; speeds in m/s unless named ``_kmh``).

    ``road``: the hill (default the article's printed geometry, ``hill()``); ``speeds_kmh``: the
    article's speeds; ``limits_g``: the critical-speed limits; ``dt`` [s] the output step (peaks
    are exact between grid points whatever ``dt``; it only sets where the search starts);
    ``settle`` [s] simulated after station 5 leaves the hill (the peaks occur while a wheel is on
    it); ``crit_v`` the critical-speed grid [km/h] (must hold ``speeds_kmh`` to reuse their
    peaks); ``lift_v`` the lift-off grid [km/h] and ``dt_force`` its step (the force's grid
    minimum is used); ``xtol_kmh`` the largest final bracket width of every search (each
    speed lies within it of a crossing); ``ride_class``,
    ``ride_limit_w``, ``ride_*``: the ride-limited speed; ``model``: a key of :data:`MODELS`;
    ``contact_dt`` [s]: the output step of the contact model's exact solution.
    """

    road: RoadProfile = field(default_factory=hill)
    speeds_kmh: tuple = (10.0, 25.0, 30.0, 40.0)
    limits_g: tuple = ACCEL_LIMITS_G
    dt: float = 4e-3
    settle: float = 0.5
    crit_v: tuple = tuple(float(v) for v in range(10, 61, 5))
    lift_v: tuple = tuple(round(float(v), 6) for v in np.linspace(LIFT_OFF_FLOOR_KMH, 64.0, 12))
    dt_force: float = 2e-3
    xtol_kmh: float = 0.05
    ride_class: str = "D"
    ride_limit_w: float = 6.0
    ride_v: tuple = (1.0, 150.0)
    ride_n_sweep: int = 16
    ride_n_per_decade: int = 100
    model: str = "linear"
    n_candidates: int = 2
    contact_dt: float = 1e-3

    @property
    def names(self) -> list[str]:
        """The quantities computed: :func:`quantity_names` of ``speeds_kmh`` and ``limits_g``,
        less those the model does not compute (its ``computes`` attribute)."""
        comp = set(getattr(MODELS[self.model], "computes", ("lift_off", "ride")))
        return [k for k in quantity_names(self.speeds_kmh, self.limits_g)
                if not ((k == "lift_off_kmh" and "lift_off" not in comp)
                        or (k == "ride_limited_kmh" and "ride" not in comp))]


class LinearModel:
    """The article's linear model (:func:`trackmodel.solver.simulate`): the quantities' kernels.

    Every method is batched over pairs ``(plist[j], speeds[j])`` [m/s].
    """

    name = "linear"

    def hull_peaks(self, plist, road, speeds, s: UQSettings) -> np.ndarray:
        """(n, 2): exact min and max hull vertical acceleration [m/s^2].

        Parameters
        ----------
        plist : sequence of VehicleParams, length n
            Parameter sets (SI units), one per case.
        road : RoadProfile
            The road, heights over distance [m] (the hill).
        speeds : array_like of float, shape (n,)
            Speed of each case [m/s], > 0.
        s : UQSettings
            The settings; used: ``dt`` [s], ``settle`` [s] and ``n_candidates`` (of
            :meth:`trackmodel.timeresp.Response.extrema`).

        Returns
        -------
        numpy.ndarray, shape (n, 2)
            Column 0 the minimum, column 1 the maximum of ``y_o_ddot`` over the run [m/s^2],
            exact between grid points.
        """
        def red(resp):
            e = resp.extrema("y_o_ddot", n_candidates=s.n_candidates)
            return np.stack([e["min"], e["max"]], axis=1)

        return sweep(plist, road, speeds, reduce=red, outputs=["y_o_ddot"], settle=s.settle,
                     dt=s.dt)

    def force_margin(self, plist, road, speeds, s: UQSettings) -> np.ndarray:
        """(n,): min over stations and time of ``P_tot_i`` / static load share (< 0: lift-off).

        Parameters
        ----------
        plist : sequence of VehicleParams, length n
            Parameter sets (SI units), one per case.
        road : RoadProfile
            The road, heights over distance [m] (the hill).
        speeds : array_like of float, shape (n,)
            Speed of each case [m/s], > 0.
        s : UQSettings
            The settings; used: ``dt_force`` [s] (the force's grid minimum is taken, the force
            having a direct feed-through) and ``settle`` [s].

        Returns
        -------
        numpy.ndarray, shape (n,)
            The smallest total track force of any station over the run divided by that
            station's static load (:func:`trackmodel.model.static_equilibrium`) [-]: 1 at
            rest, negative where a station would pull on the ground (lift-off).
        """
        def red(resp):
            P = np.stack([resp[nm] for nm in FORCE_OUTPUTS], axis=1)
            st = np.array([static_equilibrium(p)["track_load_N"] for p in resp.params])
            return (P / st[:, :, None]).min(axis=(1, 2))

        return sweep(plist, road, speeds, reduce=red, outputs=list(FORCE_OUTPUTS),
                     settle=s.settle, dt=s.dt_force)

    def ride_limited_speed(self, plist, s: UQSettings) -> np.ndarray:
        """(n,): NRMM ride-limited speed [m/s] on the ISO 8608 road ``s.ride_class``.

        Parameters
        ----------
        plist : sequence of VehicleParams, length n
            Parameter sets (SI units).
        s : UQSettings
            The settings; used: ``ride_class`` (ISO 8608 class letter), ``ride_limit_w`` [W],
            ``ride_v`` (search range [km/h]), ``ride_n_sweep``, ``ride_n_per_decade`` and
            ``xtol_kmh`` [km/h] (see :func:`trackmodel.frequency.ride_limited_speed`).

        Returns
        -------
        numpy.ndarray, shape (n,)
            Lowest speed at which the absorbed power at the hull centroid reaches
            ``ride_limit_w`` [m/s]; NaN where it is not reached by ``ride_v[1]``.
        """
        r = ride_limited_speed(plist, s.ride_class, s.ride_limit_w, None, s.ride_v[0] / 3.6,
                               s.ride_v[1] / 3.6, n_sweep=s.ride_n_sweep,
                               xtol=s.xtol_kmh / 3.6, n_per_decade=s.ride_n_per_decade)
        return np.asarray(r.speed_mps, float)


class ContactModel:
    """The contact model (``trackmodel.simulate(..., model='unilateral')``: wheels may leave the
    ground, bump stops; issue 11): the Table 1 peaks and the critical speeds only.

    Not computed for this model (``computes`` lists what is):

    * the lift-off speed: the contact model *is* the linear model until its first switch
      (a wheel leaving the ground or a bump stop engaging; same equations, module docstring of
      :mod:`trackmodel.contact`), so its first lift-off is the linear model's wherever no bump
      stop engages first; and lift-off is no longer a validity limit of this model;
    * the ride-limited speed: the spectral route of :func:`trackmodel.frequency.ride_limited_speed`
      needs a linear model (a transfer function).

    Every method is batched over pairs ``(plist[j], speeds[j])`` [m/s]; the cases that share a
    parameter set go to one :func:`~trackmodel.solver.simulate` call (the contact model takes one set
    and many speeds).
    """

    name = "unilateral"
    computes = ("peaks", "critical")

    def hull_peaks(self, plist, road, speeds, s: UQSettings) -> np.ndarray:
        """(n, 2): min and max hull vertical acceleration of the contact model [m/s^2].

        Parameters
        ----------
        plist : sequence of VehicleParams, length n
            Parameter sets (SI units), one per case; cases with the same object share a run.
        road : RoadProfile
            The road, heights over distance [m] (the hill; continuous, as the contact model
            needs).
        speeds : array_like of float, shape (n,)
            Speed of each case [m/s], > 0.
        s : UQSettings
            The settings; used: ``contact_dt`` [s] (output step of the exact solution).  Each
            run lasts :func:`trackmodel.timeresp.default_t_end` (as on the hill pages), not
            ``settle``: the contact model's peaks can come seconds after the block.

        Returns
        -------
        numpy.ndarray, shape (n, 2)
            Column 0 the minimum, column 1 the maximum of ``y_o_ddot`` [m/s^2], refined
            between the output grid points (step ``contact_dt``) on the exact solution
            (:meth:`~trackmodel.timeresp.Response.extrema`; the compiled refinement adds
            about half the cost of the run; measured on 8 speeds of the reference set: the
            1 ms grid values are up to 0.6 % smaller in magnitude).
        """
        speeds = np.asarray(speeds, float)
        out = np.empty((len(plist), 2))
        groups: dict[int, list[int]] = {}
        for j, p in enumerate(plist):
            groups.setdefault(id(p), []).append(j)
        for idx in groups.values():
            # the default length of the hill pages (trackmodel.timeresp.default_t_end: 4 s after
            # the last station leaves the road, at least 6 s), not ``settle``: after a flight
            # the wheels land and hit the bump stops, and the peaks can come seconds after the
            # block (measured: a draw's 40 km/h maximum 0.7 s, its minimum 1.9 s after it)
            r = simulate(plist[idx[0]], road, speeds[idx], model="unilateral",
                         dt=s.contact_dt, outputs=["y_o_ddot"])
            e = r.extrema("y_o_ddot")
            out[idx, 0], out[idx, 1] = e["min"], e["max"]
        return out


MODELS: dict[str, object] = {"linear": LinearModel(), "unilateral": ContactModel()}
"""Models by name (the ``--contact`` choices of the CLI): ``'linear'`` :class:`LinearModel`,
``'unilateral'`` :class:`ContactModel`.  A model has ``hull_peaks`` and, if it computes them
(its ``computes`` attribute lists ``'lift_off'``, ``'ride'``; default both),
``force_margin`` and ``ride_limited_speed``."""


@dataclass(frozen=True)
class SampleChunk:
    """One block of samples: factor values (m, d), the priors and the settings (picklable)."""

    values: np.ndarray
    priors: Priors
    settings: UQSettings


def _crossings(g, n, grid_kmh, xtol_kmh):
    """The package's one speed search (:func:`trackmodel.search.first_crossing`, progressive)
    on the uniform grid ``grid_kmh`` [km/h], to ``xtol_kmh``."""
    V = np.asarray(grid_kmh, float) / 3.6
    return first_crossing(g, n, float(V[0]), float(V[-1]), n_sweep=V.size,
                          xtol=xtol_kmh / 3.6, spacing="linear", progressive=True)


def _vkey(i, v) -> tuple[int, float]:
    return int(i), round(float(v), 12)


class _Peaks:
    """The extrema (min, max) of ``y_o_ddot`` [m/s^2] of one model per (set, speed) of a chunk,
    computed on demand and kept: a (set, speed) pair is simulated once whatever asks for it."""

    def __init__(self, model, plist, road, s: UQSettings):
        self.model, self.plist, self.road, self.s = model, plist, road, s
        self.rows: dict[tuple[int, float], np.ndarray] = {}

    def fill(self, idx, v) -> None:
        """Compute the missing pairs ``(plist[idx[j]], v[j] [m/s])`` in one model call."""
        todo = [k for k in dict.fromkeys(_vkey(i, x) for i, x in zip(idx, v))
                if k not in self.rows]
        if todo:
            r = self.model.hull_peaks([self.plist[i] for i, _ in todo], self.road,
                                      np.array([x for _, x in todo]), self.s)
            for k, row in zip(todo, r):
                self.rows[k] = np.asarray(row, float)

    def extrema(self, idx, v) -> np.ndarray:
        """(n, 2) min and max [m/s^2] of the pairs (computed if missing)."""
        self.fill(idx, v)
        return np.array([self.rows[_vkey(i, x)] for i, x in zip(idx, v)]).reshape(-1, 2)

    def peak(self, idx, v) -> np.ndarray:
        """(n,) largest ``|y_o_ddot|`` [m/s^2] of the pairs (computed if missing)."""
        return np.abs(self.extrema(idx, v)).max(axis=1)


def _over_limit(pk: _Peaks, m: int, lims: np.ndarray):
    """``g(idx, v) = ln(peak / limit)`` of problems ``j m + i`` (set ``i``, limit ``lims[j]``
    [m/s^2]) at speeds ``v`` [m/s], the function the critical-speed search brackets."""
    def g(idx, v):
        idx = np.asarray(idx, int)
        return np.log(pk.peak(idx % m, v) / lims[idx // m])

    return g


def evaluate_chunk(chunk: SampleChunk) -> dict[str, np.ndarray]:
    """Every quantity of :func:`quantity_names` for each sample of a chunk (pure function).

    The critical speeds of every model are one search (:func:`_crossings`, the package's
    :func:`trackmodel.search.first_crossing`): the grid ``crit_v`` upwards for all problems of
    the chunk (one model call per step; the Table 1 speeds on it are not run again), then false
    position to ``xtol_kmh``.

    Parameters
    ----------
    chunk : SampleChunk
        The factor values (m, d) [factor units], the priors that turn them into parameter
        sets, and the settings (which name the model, a key of :data:`MODELS`).

    Returns
    -------
    dict of arrays (m,)
        Hull acceleration extrema [m/s^2]; critical, lift-off and ride-limited speeds [km/h]
        (NaN where the limit is not reached on the grid; the grid's lowest speed where it is
        already reached there).
    """
    s = chunk.settings
    model = MODELS[s.model]
    plist = chunk.priors.to_params(chunk.values)
    m = len(plist)
    road = s.road
    out: dict[str, np.ndarray] = {}
    pk = _Peaks(model, plist, road, s)
    V = np.asarray(s.speeds_kmh, float) / 3.6
    lims = np.array([lg * G for lg in s.limits_g])
    idx0 = np.tile(np.arange(m), V.size)
    v0 = np.repeat(V, m)
    pk.fill(idx0, v0)
    # 1. Table 1 peaks: all sets at each article speed
    ex = pk.extrema(idx0, v0).reshape(V.size, m, 2)
    for j, v in enumerate(s.speeds_kmh):
        out[f"hull_accel_min_v{_vtag(v)}"] = ex[j, :, 0]
        out[f"hull_accel_max_v{_vtag(v)}"] = ex[j, :, 1]
    # 2. critical speeds: every (sample, limit) pair is one problem of a single batched search,
    #    so each grid step and each refinement iteration is one solver batch for all limits;
    #    the peaks are kept, so a speed is simulated once per sample whatever the limits
    crit = _crossings(_over_limit(pk, m, lims), lims.size * m, s.crit_v, s.xtol_kmh).speed_mps
    for j, lg in enumerate(s.limits_g):
        out[f"critical_speed_{_gtag(lg)}g_kmh"] = crit[j * m:(j + 1) * m] * 3.6
    names = s.names
    # 3. lift-off speed: 0 where a wheel lifts even at rest (the zero-speed limit, exact:
    #    :func:`trackmodel.validity.rest_minimum`), else the search from the floor
    if "lift_off_kmh" in names:
        lift = np.zeros(m)
        moving = [j for j, q in enumerate(plist) if rest_minimum(q, road)["margin"] >= 0]
        if moving:
            r = _crossings(lambda idx, v: -model.force_margin([plist[moving[i]] for i in idx],
                                                              road, v, s),
                           len(moving), s.lift_v, s.xtol_kmh)
            lift[moving] = r.speed_mps * 3.6
        out["lift_off_kmh"] = lift
    # 4. ride-limited speed
    if "ride_limited_kmh" in names:
        out["ride_limited_kmh"] = model.ride_limited_speed(plist, s) * 3.6
    return {k: out[k] for k in names}


def evaluate(values: np.ndarray, priors: Priors, settings: UQSettings | None = None,
             chunk_size: int = 100, map_fn: Callable = map, progress: bool = False,
             critical_on: int | None = None) -> dict[str, np.ndarray]:
    """Evaluate factor vectors (n, d) in chunks through ``map_fn`` (results in input order).

    Parameters
    ----------
    values : array_like of float, shape (n, d) or (d,)
        Factor values, one column per factor of ``priors`` [factor units].
    priors : Priors
        The priors whose factors the columns are (they build the parameter sets).
    settings : UQSettings, optional
        What is computed and how (default ``UQSettings()``).
    chunk_size : int
        Samples per chunk, an integer >= 1, the unit of work of ``map_fn`` (default 100: the
        solver's per-call costs are amortised from about 100 samples on; 25 costs 40 % more per
        sample).
    map_fn : callable
        ``map_fn(evaluate_chunk, chunks)`` -> iterable of the chunks' results in the order of
        ``chunks`` (default the built-in ``map``; e.g. ``ProcessPoolExecutor().map``).
    progress : bool
        Show a progress bar (tqdm, on stdout, one step per chunk; default False).
    critical_on : int, optional
        Compute the critical speeds on the first ``critical_on`` samples only (0 <= .. <= n;
        default all): a chunk is split at that sample, and the later ones run with
        ``limits_g=()`` (for a model whose critical speeds cost much more than its peaks).

    Returns
    -------
    dict of str to numpy.ndarray
        One entry per quantity of :attr:`UQSettings.names`, as :func:`evaluate_chunk`: hull
        acceleration extrema [m/s^2], speeds [km/h] (NaN: not reached on the grid); shape
        (n,), or (critical_on,) for the critical speeds.

    Raises
    ------
    ValueError
        If ``chunk_size`` is not an integer >= 1.
    """
    s = UQSettings() if settings is None else settings
    values = np.atleast_2d(np.asarray(values, float))
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, (int, np.integer)) \
            or chunk_size < 1:
        raise field_error("chunk_size", chunk_size, "an integer >= 1")
    n = values.shape[0]
    cut = n if critical_on is None else int(critical_on)
    if isinstance(critical_on, bool) or not 0 <= cut <= n:
        raise field_error("critical_on", critical_on, f"an integer 0..{n}")
    s_pk = dataclasses.replace(s, limits_g=())
    chunks = []
    for a in range(0, n, chunk_size):
        b = min(a + chunk_size, n)
        for lo, hi, st in ((a, min(b, cut), s), (max(a, cut), b, s_pk)):
            if lo < hi:
                chunks.append(SampleChunk(values[lo:hi], priors, st))
    results = map_fn(evaluate_chunk, chunks)
    if progress:
        results = tqdm(results, total=len(chunks), unit="chunk", file=sys.stdout,
                       desc=f"{values.shape[0]} samples", mininterval=1.0)
    parts = list(results)
    return {k: np.concatenate([p[k] for p in parts if k in p]) for k in s.names}


# -- parameter columns of a sample ---------------------------------------------------------
def param_columns() -> list[str]:
    """``M_o``, ``J_o``, ``M_w_1`` .. ``M_w_5``, ..., ``L_5``: the keys of ``trackmodel params
    --json``, one column per key and station.

    Returns
    -------
    list of str
        The scalar fields, then each per-station field with the station number 1..5 appended
        (SI units of :class:`trackmodel.params.VehicleParams`).
    """
    cols = list(SCALARS)
    for f in PER_STATION:
        cols += [f"{f}_{i}" for i in range(1, N_STATIONS + 1)]
    return cols


def _param_row(p: VehicleParams) -> dict:
    d = p.to_dict()
    row = {k: d[k] for k in SCALARS}
    for f in PER_STATION:
        for i, v in enumerate(d[f], 1):
            row[f"{f}_{i}"] = v
    return row


def params_from_row(row: Mapping, name: str = "row",
                    base: "VehicleParams | None" = None) -> VehicleParams:
    """The parameter set of one row of a samples table (columns :func:`param_columns`).

    Parameters
    ----------
    row : mapping of str to float
        At least every column of :func:`param_columns`, in SI units (e.g. a row of
        :func:`sample_frame` or of ``samples.csv``); other keys are ignored.
    name : str
        Name of the set (free text; default ``'row'``).
    base : VehicleParams, optional
        The set that gives the keys the samples do not vary (the optional bump-stop keys of
        the contact model); default the reference set.

    Returns
    -------
    VehicleParams
        The validated set.

    Raises
    ------
    trackmodel.params.ParameterError
        If a value is outside its allowed range (one line naming the field).
    """
    data = {k: float(row[k]) for k in SCALARS}
    for f in PER_STATION:
        data[f] = [float(row[f"{f}_{i}"]) for i in range(1, N_STATIONS + 1)]
    return params_from_dict(data, base=base, name=name)


def sample_frame(values: np.ndarray, priors: Priors, results: Mapping[str, np.ndarray]):
    """One row per sample: ``sample``, the factor values, every parameter, every quantity.

    Parameters
    ----------
    values : numpy.ndarray, shape (n, d)
        Factor values, one column per factor of ``priors`` [factor units].
    priors : Priors
        The priors that turn them into parameter sets.
    results : mapping of str to array (n,)
        Quantities of the same samples (as :func:`evaluate`): [m/s^2] for the hull
        acceleration extrema, [km/h] for the speeds.

    Returns
    -------
    pandas.DataFrame
        Columns ``sample`` (0..n-1), ``factor_<name>`` [factor units], the
        :func:`param_columns` [SI], then one column per key of ``results``.
    """
    plist = priors.to_params(values)
    rows = []
    for i, p in enumerate(plist):
        r = {"sample": i}
        r.update({f"factor_{n}": float(values[i, j]) for j, n in enumerate(priors.names)})
        r.update(_param_row(p))
        r.update({k: float(v[i]) for k, v in results.items()})
        rows.append(r)
    return pd.DataFrame(rows)


# -- Monte Carlo and Sobol -----------------------------------------------------------------
@dataclass
class MCResult:
    """A Monte Carlo run: ``values`` (n, d) factor draws, ``results`` quantity -> (n,)."""

    priors: Priors
    settings: UQSettings
    seed: int
    values: np.ndarray
    results: dict
    elapsed_s: float = math.nan

    @property
    def n(self) -> int:
        """Number of draws."""
        return self.values.shape[0]

    def frame(self):
        """The run as a table, one row per draw (see :func:`sample_frame`).

        Returns
        -------
        pandas.DataFrame
            ``sample``, the factor values, every parameter [SI] and every quantity.
        """
        return sample_frame(self.values, self.priors, self.results)


def monte_carlo(n: int, seed: int = 0, priors: Priors | None = None,
                settings: UQSettings | None = None, **kw) -> MCResult:
    """``n`` seeded draws from the priors propagated to every quantity (reproducible: the same
    ``n`` and ``seed`` give the same draws, and the first ``m`` draws of a run of ``n > m`` are
    the run of ``m``).

    Parameters
    ----------
    n : int
        Number of draws, an integer >= 1.
    seed : int
        Seed of the :class:`numpy.random.Generator` (default 0).
    priors : Priors, optional
        The priors (default :func:`load_priors`, the ``'reference'`` priors).
    settings : UQSettings, optional
        What is computed and how (default ``UQSettings()``).
    **kw
        Passed to :func:`evaluate`: ``chunk_size``, ``map_fn``, ``progress``,
        ``critical_on``.

    Returns
    -------
    MCResult
        The draws (n, d) [factor units], the quantities (n,) ([m/s^2], [km/h]; the critical
        speeds (critical_on,) if given), the seed and the wall time [s].

    Raises
    ------
    ValueError
        If ``n`` is not an integer >= 1.
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise field_error("samples", n, "an integer >= 1")
    pr = load_priors() if priors is None else priors
    s = UQSettings() if settings is None else settings
    t0 = time.perf_counter()
    vals = pr.sample(n, np.random.default_rng(seed))
    res = evaluate(vals, pr, s, **kw)
    return MCResult(pr, s, int(seed), vals, res, time.perf_counter() - t0)


def _quantiles(v: np.ndarray, q) -> list[float]:
    """Quantiles (linear interpolation between order statistics) with NaN read as "not reached
    on the grid", i.e. above every finite value: a quantile that needs one of them is +inf
    (shown as "above the grid")."""
    v = np.asarray(v, float)
    if v.size == 0:
        return [math.nan for _ in q]
    w = np.sort(np.where(np.isfinite(v), v, np.inf))
    out = []
    for x in q:
        pos = float(x) * (w.size - 1)
        lo, hi = int(math.floor(pos)), int(math.ceil(pos))
        if not np.isfinite(w[hi]):
            out.append(math.inf)
        else:
            out.append(float(w[lo] + (pos - lo) * (w[hi] - w[lo])))
    return out


def quantile_table(results: Mapping[str, np.ndarray], q=(0.05, 0.5, 0.95),
                   reference: Mapping[str, float] | None = None):
    """Quantiles of each quantity; a sample where a limit is not reached on the grid (NaN)
    counts as above every reached value, so a quantile among those is +inf.

    Parameters
    ----------
    results : mapping of str to array_like (n,)
        Quantity name -> one value per sample (as :func:`evaluate`; [m/s^2] or [km/h]).
    q : sequence of float
        Probabilities in [0, 1] [-] (default 0.05, 0.5, 0.95); linear interpolation between
        order statistics.
    reference : mapping of str to float, optional
        A value per quantity to show beside the quantiles (e.g. :func:`reference_values`), in
        the quantity's unit; it must hold every key of ``results``.

    Returns
    -------
    pandas.DataFrame
        Index the quantity; columns ``q5``, ``q50``, ``q95`` (for the default ``q``), ``n``,
        ``n_not_reached`` and, if given, ``reference``.
    """
    rows = {}
    for k, v in results.items():
        v = np.asarray(v, float)
        r = dict(zip([f"q{100 * x:g}" for x in q], _quantiles(v, q)))
        r["n"] = int(v.size)
        r["n_not_reached"] = int(np.count_nonzero(~np.isfinite(v)))
        if reference is not None:
            r["reference"] = float(reference[k])
        rows[k] = r
    return pd.DataFrame(rows).T.rename_axis("quantity")


def search_range(key: str, settings: UQSettings | None = None) -> tuple[float, float] | None:
    """The speed range [km/h] searched for a quantity, or None for one that is not searched.

    Parameters
    ----------
    key : str
        A quantity of :func:`quantity_names`.
    settings : UQSettings, optional
        The settings of the run (default ``UQSettings()``): ``crit_v``, ``lift_v``, ``ride_v``.

    Returns
    -------
    tuple of float or None
        ``(lowest, highest)`` speed searched [km/h]; None for the hull acceleration extrema.
    """
    s = UQSettings() if settings is None else settings
    if key.startswith("critical_speed_"):
        return float(s.crit_v[0]), float(s.crit_v[-1])
    if key == "lift_off_kmh":
        return float(s.lift_v[0]), float(s.lift_v[-1])
    if key == "ride_limited_kmh":
        return float(s.ride_v[0]), float(s.ride_v[1])
    return None


def censor(key: str, values, settings: UQSettings | None = None) -> list:
    """Each draw's value of a quantity as a :class:`trackmodel.censored.Censored` [km/h or
    m/s^2].

    Parameters
    ----------
    key : str
        A quantity of :func:`quantity_names`.
    values : array_like of float (n,)
        The draws as :func:`evaluate` gives them: [km/h] for the speeds (NaN: not reached by
        the top of the search; the lowest speed searched where already reached there), [m/s^2]
        for the hull acceleration extrema.
    settings : UQSettings, optional
        The settings of the run (:func:`search_range`).

    Returns
    -------
    list of Censored
        ``above(top)`` for NaN, ``below(lowest)`` for a value at the lowest speed searched
        (within 1e-9 relative), else ``exact``; the extrema are always exact, and so is a
        lift-off speed of 0 (a wheel lifts at rest, :func:`evaluate_chunk`).
    """
    rng = search_range(key, settings)
    out = []
    for v in np.asarray(values, float):
        if rng is not None and not math.isfinite(v):
            out.append(censored.above(rng[1]))
        elif key == "lift_off_kmh" and v == 0.0:       # a wheel lifts at rest: exactly 0
            out.append(censored.exact(0.0))
        elif rng is not None and v <= rng[0] * (1 + 1e-9):
            out.append(censored.below(rng[0]))
        else:
            out.append(censored.exact(v))
    return out


def censored_quantiles(key: str, values, settings: UQSettings | None = None,
                       q=(0.05, 0.5, 0.95)) -> dict:
    """The quantiles of a quantity's draws as censored values (:func:`trackmodel.censored.quantiles`
    over :func:`censor`: linear interpolation between order statistics, as
    :func:`quantile_table`), for :func:`trackmodel.reporting.censoring.censored_interval_text`.

    A quantile whose interpolation uses a draw not reached by the top of the search is
    ``above(top)``; one that uses a draw reached already at the lowest speed searched is
    ``below(lowest)``.

    Parameters
    ----------
    key : str
        A quantity of :func:`quantity_names`.
    values : array_like of float (n,), n >= 1
        Its draws as :func:`evaluate` gives them ([km/h] or [m/s^2]; NaN: not reached).
    settings : UQSettings, optional
        The settings of the run (:func:`search_range`).
    q : sequence of float
        Probabilities in [0, 1] [-] (default 0.05, 0.5, 0.95).

    Returns
    -------
    dict
        ``n``, ``n_above``, ``n_below``, ``above_bound``, ``below_bound`` [km/h] (None where no
        draw is censored on that side) and ``quantiles``: ``{q: Censored}``.
    """
    if not len(values):
        raise field_error(key, "no draws", "at least one", fmt="s")
    # a speed is never below 0: a draw at the floor lies above one that lifts at rest (0)
    return censored.quantiles(censor(key, values, settings), q,
                              lower=0.0 if search_range(key, settings) is not None else None)


def censored_columns(table: pd.DataFrame, settings: UQSettings | None = None) -> pd.DataFrame:
    """A quantile table for a CSV file: each censored quantile as (value, bound, flag) columns.

    :func:`quantile_table` and :func:`convergence` keep a quantile beyond the top of a search as
    ``inf`` (it orders and plots); a file holds no ``inf``. Every quantile column (``q5``,
    ``contact_q95``, ``q50_linear``, ...) of a row whose quantity is searched
    (:func:`search_range`) gets ``<column>_bound`` and ``<column>_censored`` beside it: an
    ``inf`` becomes an empty value, the top of the search and ``'above'``; a value at the
    lowest speed searched an empty value, that speed and ``'below'``.

    Parameters
    ----------
    table : pandas.DataFrame
        Rows of quantities (index or column ``quantity``), quantile columns [km/h or m/s^2].
    settings : UQSettings, optional
        The settings of the run (default ``UQSettings()``), for the searched ranges.

    Returns
    -------
    pandas.DataFrame
        A copy with the quantity as a column and the bound and flag columns added.
    """
    import re

    t = table.reset_index() if "quantity" not in table.columns else table.copy()
    cols = [c for c in t.columns if re.search(r"(^|_)q\d+(_|$)", str(c))]
    for c in cols:
        v = t[c].to_numpy(float, copy=True)
        bound, flag = np.full(v.size, np.nan), np.full(v.size, "", dtype=object)
        for i, key in enumerate(t["quantity"]):
            rng = search_range(key, settings)
            if rng is None:
                continue
            cz = censor(key, [v[i]], settings)[0]
            if cz.censored:
                v[i], bound[i], flag[i] = np.nan, cz.bound, cz.flag
        at = t.columns.get_loc(c) + 1
        t[c] = v
        t.insert(at, f"{c}_censored", flag)
        t.insert(at, f"{c}_bound", bound)
    return t


def convergence(results: Mapping[str, np.ndarray], sizes: Sequence[int], q=(0.05, 0.5, 0.95)):
    """The quantiles of each quantity over the first ``m`` samples, for each ``m`` in ``sizes``.

    Parameters
    ----------
    results : mapping of str to array_like (n,)
        Quantity name -> one value per sample, in draw order (as :func:`evaluate`; [m/s^2] or
        [km/h]); NaN (not reached) as in :func:`quantile_table`.
    sizes : sequence of int
        Numbers of leading samples, each >= 1 (a size above ``n`` uses all ``n``).
    q : sequence of float
        Probabilities in [0, 1] [-] (default 0.05, 0.5, 0.95).

    Returns
    -------
    pandas.DataFrame
        Long format: ``quantity``, ``n_samples``, then one column per quantile (``q5``,
        ``q50``, ``q95`` for the default ``q``) in the quantity's unit.
    """
    rows = []
    for k, v in results.items():
        v = np.asarray(v, float)
        for m in sizes:
            rows.append({"quantity": k, "n_samples": int(m),
                         **dict(zip([f"q{100 * x:g}" for x in q], _quantiles(v[:m], q)))})
    return pd.DataFrame(rows)


def reference_values(priors: Priors | None = None, settings: UQSettings | None = None
                     ) -> dict[str, float]:
    """Every quantity for the single sourced set (the base of the priors), same settings.

    Parameters
    ----------
    priors : Priors, optional
        The priors (default :func:`load_priors`); the factor values are
        :meth:`Priors.reference_values`.
    settings : UQSettings, optional
        What is computed and how (default ``UQSettings()``).

    Returns
    -------
    dict of str to float
        One value per quantity of :attr:`UQSettings.names`: [m/s^2] for the hull acceleration
        extrema, [km/h] for the speeds (NaN: not reached on the grid).
    """
    pr = load_priors() if priors is None else priors
    s = UQSettings() if settings is None else settings
    r = evaluate_chunk(SampleChunk(pr.reference_values()[None, :], pr, s))
    return {k: float(r[k][0]) for k in s.names}


def salib_problem(priors: Priors) -> dict:
    """The SALib problem of the priors, on the unit hypercube (the inverse CDFs are applied to
    SALib's samples by :meth:`Priors.ppf`, so each factor keeps its documented shape).

    Parameters
    ----------
    priors : Priors
        The priors whose factors are the problem's variables.

    Returns
    -------
    dict
        ``num_vars`` (d), ``names`` (the factor names) and ``bounds`` ([0, 1] for each, [-]).
    """
    return {"num_vars": priors.dim, "names": priors.names, "bounds": [[0.0, 1.0]] * priors.dim}


@dataclass
class SobolResult:
    """Sobol indices: ``indices`` long DataFrame (quantity, factor, S1, S1_conf, ST, ST_conf),
    ``n_base`` the Saltelli base sample, ``n_evaluations`` = n_base (d + 2) (no second-order
    indices)."""

    indices: object
    n_base: int
    n_evaluations: int
    values: np.ndarray
    results: dict
    elapsed_s: float = math.nan


def sobol_indices(n_base: int = 64, seed: int = 0, priors: Priors | None = None,
                  settings: UQSettings | None = None, **kw) -> SobolResult:
    """First-order and total Sobol indices of every quantity (SALib, Saltelli's scheme).

    SALib's scrambled Sobol sequence (``SALib.sample.sobol.sample``, ``calc_second_order=False``,
    ``n_base (d + 2)`` evaluations) is mapped through the priors' inverse CDFs and evaluated;
    ``SALib.analyze.sobol.analyze`` gives S1, ST and their bootstrap 95 % confidence half-widths.
    A sample where a quantity is NaN (limit not reached) is replaced by the grid's top speed for
    that quantity's analysis (stated in the page).

    Parameters
    ----------
    n_base : int
        Saltelli base sample size, >= 1; a power of 2 keeps the Sobol sequence balanced
        (scipy's Sobol generator warns otherwise; default 64).
    seed : int
        Seed of SALib's scrambling and of its bootstrap (default 0).
    priors : Priors, optional
        The priors (default :func:`load_priors`).
    settings : UQSettings, optional
        What is computed and how (default ``UQSettings()``).
    **kw
        Passed to :func:`evaluate`: ``chunk_size``, ``map_fn``, ``progress``.

    Returns
    -------
    SobolResult
        The indices per quantity and factor ([-], with 95 % confidence half-widths), the
        ``n_base (d + 2)`` factor vectors [factor units] and their quantities ([m/s^2],
        [km/h]), and the wall time [s].  A quantity that does not vary over the sample gets
        all indices 0.
    """
    # SALib stays a local import (a measured import cost): `python -X importtime -c "import
    # trackmodel.uncertainty; import SALib.analyze.sobol"` gives SALib.analyze.sobol 3.3-3.9 s
    # on top of this module's imports (2-core machine at a load of 4.5), which every user of
    # the module (the CLI's Monte Carlo, the bench) would pay without computing a Sobol index
    from SALib.analyze import sobol as sobol_analyze
    from SALib.sample import sobol as sobol_sample

    pr = load_priors() if priors is None else priors
    s = UQSettings() if settings is None else settings
    t0 = time.perf_counter()
    prob = salib_problem(pr)
    u = sobol_sample.sample(prob, int(n_base), calc_second_order=False, seed=int(seed))
    u = np.clip(u, 1e-12, 1 - 1e-12)
    vals = pr.ppf(u)
    res = evaluate(vals, pr, s, **kw)
    tops = {"lift_off_kmh": s.lift_v[-1], "ride_limited_kmh": s.ride_v[1]}
    rows = []
    for k, y in res.items():
        y = np.asarray(y, float)
        y = np.where(np.isfinite(y), y, tops.get(k, s.crit_v[-1]))
        if np.ptp(y) == 0:
            for n in pr.names:
                rows.append({"quantity": k, "factor": n, "S1": 0.0, "S1_conf": 0.0, "ST": 0.0,
                             "ST_conf": 0.0})
            continue
        a = sobol_analyze.analyze(prob, y, calc_second_order=False, seed=int(seed))
        for j, n in enumerate(pr.names):
            rows.append({"quantity": k, "factor": n, "S1": float(a["S1"][j]),
                         "S1_conf": float(a["S1_conf"][j]), "ST": float(a["ST"][j]),
                         "ST_conf": float(a["ST_conf"][j])})
    return SobolResult(pd.DataFrame(rows), int(n_base), int(vals.shape[0]), vals, res,
                       time.perf_counter() - t0)


# -- engines and the two models side by side ------------------------------------------------
def chunk_map(workers: int = 1, scheduler: str | None = None, progress: bool = False,
              connect_timeout_s: float | None = None) -> Callable:
    """A ``map_fn`` for :func:`evaluate` on :func:`trackmodel.parallel.run_chunks`.

    Parameters
    ----------
    workers : int
        Local worker processes (1: this process; > 1: a dask LocalCluster for the call).
    scheduler : str, optional
        Address of an existing dask scheduler (default ``$DASK_SCHEDULER_ADDRESS``).
    progress : bool
        A tqdm bar of the chunks done, on stderr (default False).
    connect_timeout_s : float, optional
        How long [s] to wait for the scheduler (see :func:`trackmodel.parallel.run_chunks`).

    Returns
    -------
    callable
        ``map_fn(func, chunks) -> list`` of the chunks' results in order; the chunks depend on
        the problem only, so the engine changes the time, never a bit of the result.
    """
    def map_fn(func, chunks):
        return run_chunks(func, list(chunks), workers=workers, scheduler=scheduler,
                          progress=progress, unit="chunk", connect_timeout_s=connect_timeout_s)

    return map_fn


def paired_changes(linear: Mapping[str, np.ndarray], other: Mapping[str, np.ndarray]
                   ) -> pd.DataFrame:
    """Per-draw relative change of each quantity from the linear model to another model, over
    the draws both computed (the first ``n`` of the same seeded draws).

    Parameters
    ----------
    linear : mapping of str to array (n_lin,)
        The linear model's quantities in draw order ([m/s^2] or [km/h]; NaN: not reached).
    other : mapping of str to array (n,)
        Another model's quantities of the first ``n <= n_lin`` draws (same keys or a subset).

    Returns
    -------
    pandas.DataFrame
        Index the quantities of ``other``; columns ``n`` (draws), ``linear_lo``,
        ``linear_hi``, ``other_lo``, ``other_hi`` (smallest and largest value over those
        draws, in the quantity's unit; inf where a draw does not reach the limit),
        ``change_lo_pct``, ``change_hi_pct`` (smallest and largest ``100 (other - linear) /
        linear`` over the draws where both are finite [%], the book's convention of
        :func:`trackmodel.reporting.compare.pct_diff`: -50 % is half the magnitude, whatever the sign;
        NaN if none) and
        ``n_compared`` (those draws).
    """
    rows = {}
    for k, v in other.items():
        b = np.asarray(v, float)
        a = np.asarray(linear[k], float)[:b.size]
        ok = np.isfinite(a) & np.isfinite(b) & (a != 0)
        ch = 100.0 * (b[ok] - a[ok]) / a[ok]
        aa = np.where(np.isfinite(a), a, np.inf)
        bb = np.where(np.isfinite(b), b, np.inf)
        rows[k] = {"n": int(b.size), "linear_lo": float(aa.min()), "linear_hi": float(aa.max()),
                   "other_lo": float(bb.min()), "other_hi": float(bb.max()),
                   "change_lo_pct": float(ch.min()) if ch.size else math.nan,
                   "change_hi_pct": float(ch.max()) if ch.size else math.nan,
                   "n_compared": int(ok.sum())}
    return pd.DataFrame(rows).T.rename_axis("quantity")

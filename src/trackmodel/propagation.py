r"""Propagation of parameter draws to the book's headline numbers: the settings, the models and
the chunked evaluation of the uncertainty study (:mod:`trackmodel.uncertainty`).

:class:`UQSettings` says what is computed and how; a *model* object (:data:`MODELS`:
:class:`LinearModel`, :class:`ContactModel`) computes the quantities' kernels for a batch of
parameter sets and speeds; :func:`evaluate_chunk` turns one :class:`SampleChunk` (factor values,
the :class:`~trackmodel.priors.Priors` that make them parameter sets, the settings) into every
quantity of :func:`quantity_names`, and :func:`evaluate` maps it over chunks (any ``map``-like
engine).  SI units inside; speeds in km/h where named ``_kmh``.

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
it on the first draws of the same seeded sample (:func:`~trackmodel.uncertainty.paired_changes`), its
critical speeds on
fewer of them (``critical_on`` of :func:`evaluate`).  Its cost is per simulated case (the
switches of each run): a draw is one contact run of its set at the Table 1 speeds, then one
per step of the critical-speed search, the same search as the linear model's
(:func:`evaluate_chunk`).  Another model plugs in by
registering an object with :class:`LinearModel`'s methods.
"""
from __future__ import annotations

import dataclasses
import sys
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np
from tqdm import tqdm

from .constants import ACCEL_LIMITS_G, LIFT_OFF_FLOOR_KMH
from .frequency import ride_limited_speed
from .inputs import RoadProfile, hill
from .limits import BASIS_SPEED_KMH, damper_velocities
from .params import G, VehicleParams
from .priors import Priors, load_priors
from ._tools import field_error
from .search import first_crossing
from .solver import simulate
from .sweep import sweep
from .validity import FORCE_OUTPUTS, force_margin, rest_minimum, station_travel

__all__ = ["UQSettings", "quantity_names", "QUANTITY_LABELS", "LinearModel", "ContactModel",
           "MODELS", "SampleChunk", "evaluate_chunk", "evaluate", "contact_run", "limit_bases",
           "limit_priors"]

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
    ``contact_dt`` [s]: the output step of the contact model's exact solution; ``envelope``:
    the contact model rolls on the envelope of each set's own ``wheel_radius`` [m] over
    ``road`` (:meth:`trackmodel.inputs.RoadProfile.envelope`; False: point contact).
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
    envelope: bool = False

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
            station's static load [-]: 1 at rest, negative where a station would pull on the
            ground (lift-off): :func:`trackmodel.validity.force_margin` (its one definition,
            also that of :func:`trackmodel.validity.validity_margins`) of runs at ``dt_force``
            and ``settle``, the track forces alone simulated.
        """
        return sweep(plist, road, speeds, reduce=force_margin, outputs=list(FORCE_OUTPUTS),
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
            p = plist[idx[0]]
            r = contact_run(p, road.envelope(p.wheel_radius) if s.envelope else road,
                            speeds[idx], dt=s.contact_dt, outputs=["y_o_ddot"])
            e = r.extrema("y_o_ddot")
            out[idx, 0], out[idx, 1] = e["min"], e["max"]
        return out


def contact_run(p: VehicleParams, road: RoadProfile, speeds, **kw):
    """One contact-model run of one set at several speeds: the one place this module calls the
    contact solver (:func:`trackmodel.solver.simulate` with ``model='unilateral'``).

    Parameters
    ----------
    p : VehicleParams
        The set (SI units; its damper limits and stops are used where it defines them).
    road : RoadProfile
        What the wheels roll on (continuous).
    speeds : array_like of float
        Speeds [m/s], > 0.
    **kw
        Passed on: ``dt`` [s], ``outputs``.

    Returns
    -------
    trackmodel.timeresp.Response
        The response (exact extrema, switch log).
    """
    return simulate(p, road, np.asarray(speeds, float), model="unilateral", **kw)


def limit_bases(p: VehicleParams, road: RoadProfile | None = None) -> dict[str, float]:
    """The base set's properties that the ``limits`` priors are relative to
    (:data:`trackmodel.priors.BASES`).

    Parameters
    ----------
    p : VehicleParams
        The base set (SI units), as it is (its own limits, if any, kept).
    road : RoadProfile, optional
        The hill (default the article's printed hill, :func:`trackmodel.inputs.hill`).

    Returns
    -------
    dict of str to float
        ``damper_velocity``: the largest damper velocity ``|d_i'|`` over the stations with a
        damper, contact model at :data:`trackmodel.limits.BASIS_SPEED_KMH` on ``road`` [m/s]
        (:func:`trackmodel.limits.damper_velocities`, as :func:`trackmodel.limits.limits_study`);
        ``travel``: the mean suspension travel to the bump stop
        (:func:`trackmodel.validity.station_travel`) [m]; ``k``: the mean suspension stiffness
        [N/m].
    """
    road = hill() if road is None else road
    vd = damper_velocities(contact_run(p, road, [BASIS_SPEED_KMH / 3.6]))[0]
    damped = np.asarray(p.D) > 0
    return {"damper_velocity": float(vd[damped].max() if damped.any() else vd.max()),
            "travel": float(np.mean(station_travel(p))), "k": float(np.mean(p.k))}


def limit_priors(p: VehicleParams, road: RoadProfile | None = None,
                 name: str = "limits") -> Priors:
    """The assumed damper-limit, rebound-stop and wheel-radius priors of the contact model,
    relative to the set (``data/priors/limits.toml``; none of these is published).

    Parameters
    ----------
    p : VehicleParams
        The base set (SI units).
    road : RoadProfile, optional
        The hill of :func:`limit_bases` (default the article's printed hill).
    name : str or path
        The priors file (default the shipped ``'limits'``), as :func:`trackmodel.priors.load_priors`.

    Returns
    -------
    Priors
        Independent factors on ``p``, their ranges from :func:`limit_bases` of ``p``.
    """
    return load_priors(name, base=p, bases=limit_bases(p, road))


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
        moving = [j for j, q in enumerate(plist) if not rest_minimum(q, road)["lifts_at_rest"]]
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

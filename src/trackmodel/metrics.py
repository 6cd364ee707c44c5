"""Response metrics: acceleration extrema, settling time and critical speed.

The article reports the minimum and maximum hull vertical acceleration and a "settling time"
(Tables 1-2) without defining the latter, and critical speeds at 3.2 g and 4 g (section 9).
The definitions used here are stated in each docstring and are parameters.

:func:`critical_speed` solves ``peak(V) = limit`` on the model itself (the package's one speed
search, :func:`trackmodel.search.first_crossing`: a sweep, then false position);
:func:`first_crossing_sampled` (from :mod:`trackmodel._tools`, the one home of the rule) finds
the first crossing of values already computed at sampled speeds, by interpolation between the
two bracketing samples.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
from .censored import Censored, from_search
from ._tools import check_choice, check_number, check_range, first_crossing_sampled
from .inputs import InputError, RoadProfile
from .params import G, VehicleParams, load_params
from .search import Crossing, first_crossing
from .solver import simulate
from .sweep import sweep
from .timeresp import Reduction

__all__ = ["G", "settling_time", "CriticalSpeed", "critical_speed",
           "peak_abs_accel", "SETTLING_BAND", "first_crossing_sampled"]

SETTLING_BAND = 0.05
"""Default settling band: 5 % of the largest absolute value of the signal."""


def settling_time(t: np.ndarray, y: np.ndarray, band: float = SETTLING_BAND,
                  t_ref: float = 0.0, final: float = 0.0, absolute: float | None = None
                  ) -> np.ndarray:
    """Settling time of a signal: the last time it lies outside a band around its final value.

    Definition (the article gives none): ``T_s = t_last - t_ref`` where ``t_last`` is the last
    sample with ``|y - final| > band * max|y - final|`` (or ``> absolute`` if given).  A signal
    that never leaves the band has ``T_s = 0``.  The last crossing is linearly interpolated
    between samples.

    Parameters
    ----------
    t : array (n_t,)
        Time [s].
    y : array (..., n_t)
        Signal(s), any unit; time along the last axis.
    band : float
        Relative half-width of the band [-], a fraction of ``max|y - final|`` (default 0.05,
        i.e. 5 % of the peak); ignored when ``absolute`` is given.
    t_ref : float
        Time origin [s] (default 0, station 1's first contact); results are clipped at 0.
    final : float
        Final value, in the unit of ``y`` (0 for outputs measured from static equilibrium).
    absolute : float, optional
        Absolute half-width instead of the relative one, in the unit of ``y``.

    Returns
    -------
    ndarray (...)
        Settling time [s].
    """
    y = np.asarray(y, float) - final
    t = np.asarray(t, float)
    mag = np.abs(y)
    thr = (band * mag.max(axis=-1) if absolute is None
           else np.full(mag.shape[:-1], float(absolute)))
    outside = mag > thr[..., None]
    any_out = outside.any(axis=-1)
    last = mag.shape[-1] - 1 - np.argmax(outside[..., ::-1], axis=-1)
    nxt = np.minimum(last + 1, mag.shape[-1] - 1)
    m1 = np.take_along_axis(mag, last[..., None], -1)[..., 0]
    m2 = np.take_along_axis(mag, nxt[..., None], -1)[..., 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = np.where((nxt > last) & (m1 != m2), (m1 - thr) / (m1 - m2), 0.0)
    frac = np.clip(frac, 0.0, 1.0)
    t_last = t[last] + frac * (t[nxt] - t[last])
    return np.where(any_out, np.maximum(t_last - t_ref, 0.0), 0.0)


def peak_abs_accel(params: "VehicleParams | Sequence[VehicleParams] | str | None",
                   road: RoadProfile, speeds_mps, output: str = "y_o_ddot", **kw) -> np.ndarray:
    """Exact peak ``|output|`` [its unit] over the response, for each speed (batched).

    Parameters
    ----------
    params : VehicleParams, name, sequence of them, or None
        Parameter set(s) (see :func:`trackmodel.params.load_params`); ``None`` for the
        reference set; broadcast against ``speeds_mps``.
    road : RoadProfile
        Road height over distance [m].
    speeds_mps : float or sequence of float
        Vehicle speed(s) [m/s], finite and > 0.
    output : str
        Output name, one of :data:`trackmodel.model.OUTPUT_NAMES` (default ``'y_o_ddot'``,
        hull vertical acceleration [m/s^2]).
    **kw
        Further keyword arguments of :func:`trackmodel.solver.simulate` (``t_end`` [s],
        ``dt`` [s], ``method``, ...).

    Returns
    -------
    ndarray (n_cases,)
        ``max(|max|, |min|)`` of the output, in its unit (m/s^2 for accelerations).
    """
    resp = simulate(params, road, speeds_mps, outputs=[output], **kw)
    e = resp.extrema(output)
    return np.maximum(np.abs(e["max"]), np.abs(e["min"]))


@dataclass
class CriticalSpeed:
    """Result of :func:`critical_speed` (either model).

    :attr:`outcome` is the result as a :class:`trackmodel.censored.Censored` [m/s]: the
    crossing speed if found inside the sweep, ``above(v_max)`` if the limit is not reached up to
    ``v_max``, ``below(v_min)`` if it is already reached at ``v_min``; :attr:`outcome_kmh` is
    the same in km/h, and :meth:`to_dict` stores it as strict JSON.

    The other fields are the search's record: ``speed_mps`` [m/s] the crossing speed (``v_min``
    when already over the limit there, NaN when not reached: use :attr:`outcome` to print or
    store it); ``bracket`` the sweep interval [m/s] that contains it; ``limit`` [m/s^2];
    ``found`` False if not reached up to ``v_max``; ``below_at_v_min`` False if the limit is
    already exceeded at ``v_min``; ``sweep_speed_mps`` [m/s] and ``sweep_peak`` [m/s^2] the
    sweep that located the crossing.
    """

    speed_mps: float
    bracket: tuple[float, float]
    limit: float
    found: bool
    below_at_v_min: bool
    sweep_speed_mps: np.ndarray = field(repr=False)
    sweep_peak: np.ndarray = field(repr=False)

    @property
    def speed_kmh(self) -> float:
        """``speed_mps`` in km/h (NaN when not reached: prefer :attr:`outcome_kmh`)."""
        return self.speed_mps * 3.6

    @property
    def outcome(self) -> Censored:
        """The critical speed as a censored value [m/s] (see the class docstring)."""
        return from_search(self.found, self.below_at_v_min, self.speed_mps,
                           float(self.sweep_speed_mps[0]), float(self.sweep_speed_mps[-1]))

    @property
    def outcome_kmh(self) -> Censored:
        """:attr:`outcome` in km/h."""
        return self.outcome.scaled(3.6)

    def to_dict(self) -> dict:
        """Strict-JSON summary (no NaN or inf).

        ``critical_speed_kmh``: ``{"value", "bound", "censored"}`` of :attr:`outcome_kmh`
        (:meth:`trackmodel.censored.Censored.to_json`, 6 decimals); ``bracket_kmh``: the sweep
        interval [km/h] holding an exact crossing, None when censored; ``limit_mps2`` [m/s^2].
        """
        c = self.outcome_kmh
        return {"critical_speed_kmh": c.to_json(6),
                "bracket_kmh": (None if c.censored
                                else [round(b * 3.6, 6) for b in self.bracket]),
                "limit_mps2": float(self.limit)}

    @classmethod
    def from_crossing(cls, r: Crossing, j: int, limit_mps2: float) -> "CriticalSpeed":
        """Problem ``j`` of the one speed search (:func:`trackmodel.search.first_crossing` of
        ``g = peak - limit``), the rule shared by the linear and the contact model.

        Parameters
        ----------
        r : Crossing
            The search's result.
        j : int
            The problem (one limit of the search).
        limit_mps2 : float
            Its limit [m/s^2, or the output's unit].

        Returns
        -------
        CriticalSpeed
        """
        V = np.asarray(r.sweep_v, float)
        return cls(float(r.speed_mps[j]), (float(r.bracket_lo[j]), float(r.bracket_hi[j])),
                   float(limit_mps2), bool(r.found[j]), bool(r.below_at_v_min[j]), V,
                   np.asarray(r.sweep_g[j], float) + limit_mps2)


CRITICAL_SEARCH = {"linear": {"v_min": 1.0 / 3.6, "n_sweep": 100, "xtol": 1e-6},
                   "unilateral": {"v_min": 5.0 / 3.6, "n_sweep": 30, "xtol": 1e-4}}
"""Default sweep of :func:`critical_speed` per model: its lowest speed [m/s], number of sweep
speeds and final bracket width [m/s].  The contact model's is coarser (30 speeds from 5 km/h, a
spacing of 3.3 km/h): its runs cost more, the slow ones most, since a run lasts the time to
cross the road; on the reference set this takes a seventh of the time of 50 speeds from 2 km/h
and moves its critical speeds by less than 1e-4 km/h."""


def critical_speed(params: "VehicleParams | str | None", road: RoadProfile,
                   limit_mps2, v_min: float | None = None, v_max: float = 100.0 / 3.6,
                   n_sweep: int | None = None, output: str = "y_o_ddot",
                   xtol: float | None = None, *, model: str = "linear",
                   progressive: bool = False, **sim_kw) -> "CriticalSpeed | list[CriticalSpeed]":
    """Lowest speed at which the exact peak ``|output|`` reaches ``limit_mps2``, for either model.

    A batched sweep of ``n_sweep`` speeds (uniform in ``[v_min, v_max]``, m/s) finds the first
    sweep interval whose end exceeds the limit; false position then solves ``peak(V) = limit``
    inside it to ``xtol`` (the package's one speed search,
    :func:`trackmodel.search.first_crossing`, for all limits at once: a speed is run once
    whatever the limits).  Because the *first* exceeding sweep point is used, an earlier crossing
    is missed only if ``peak(V)`` rises above the limit and falls back below it between two
    sweep points; refine ``n_sweep`` to rule that out.

    Parameters
    ----------
    params : VehicleParams, name, or None
        Parameter set (see :func:`trackmodel.params.load_params`); ``None`` for the reference
        set.
    road : RoadProfile
        Road height over distance [m] (continuous for the contact model).
    limit_mps2 : float or sequence of float
        Limit(s) [m/s^2], finite and > 0 (3.2 g = 31.38 m/s^2; 4 g = 39.23 m/s^2); in the unit
        of ``output`` if another output is chosen.
    v_min, v_max : float
        Speed range [m/s], ``0 < v_min < v_max`` (default :data:`CRITICAL_SEARCH`'s ``v_min`` to
        100 km/h).
    n_sweep : int
        Number of sweep speeds, an integer >= 2 (default :data:`CRITICAL_SEARCH`).
    output : str
        Output name (default ``'y_o_ddot'``, hull vertical acceleration [m/s^2]): one of
        :data:`trackmodel.model.OUTPUT_NAMES`, or of :data:`trackmodel.contact.ALL_OUTPUTS`
        for the contact model.
    xtol : float
        Largest width of the final bracket of the speed [m/s] (default
        :data:`CRITICAL_SEARCH`).
    model : {'linear', 'unilateral'}
        The article's linear model (:func:`trackmodel.solver.simulate`, exact extrema) or the
        contact model (:func:`trackmodel.sweep.sweep` with ``model='unilateral'``, refined
        extrema).
    progressive : bool
        Run the sweep one speed at a time, from the lowest, and stop at the first that reaches
        every limit (:func:`trackmodel.search.first_crossing`): the same crossing, bracket and
        sweep values up to it, for fewer runs; the sweep's peaks after it are NaN.  Worth it
        where a run is dear (the contact model); default False.
    **sim_kw
        Further keyword arguments of :func:`trackmodel.solver.simulate` (``t_end`` [s],
        ``dt`` [s], ``method``, ...) or, for the contact model, of
        :func:`trackmodel.sweep.sweep` (``dt`` [s], ``settle`` [s] (default 1.5 s), ...).

    Returns
    -------
    CriticalSpeed, or a list of them for a sequence of limits
        Each with its :attr:`~CriticalSpeed.outcome`: the crossing speed [m/s], or
        ``above(v_max)`` / ``below(v_min)``; with the sweep bracket and the sweep itself.
    """
    check_choice(model, "model", tuple(CRITICAL_SEARCH), error=InputError)
    d = CRITICAL_SEARCH[model]
    v_min = d["v_min"] if v_min is None else v_min
    n_sweep = d["n_sweep"] if n_sweep is None else n_sweep
    xtol = d["xtol"] if xtol is None else xtol
    p = load_params(params)
    lims = np.atleast_1d(np.asarray(limit_mps2, float))
    for lim in lims:
        check_number(lim, "limit", lo=0.0, unit="m/s^2", error=InputError)
    check_range(v_min, v_max, "v_min, v_max", unit="m/s", error=InputError)
    if model == "linear":
        def peaks(u):
            return peak_abs_accel(p, road, u, output, **sim_kw)
    else:
        kw = {"settle": 1.5, **sim_kw}

        def peaks(u):
            e = sweep(p, road, u, model="unilateral", reduce=Reduction(extrema=(output,)),
                      **kw)["extrema"][output]
            return np.maximum(np.abs(e["min"]), np.abs(e["max"]))

    def g(idx, v):          # one run per distinct speed, shared by the limits
        u, inv = np.unique(v, return_inverse=True)
        return peaks(u)[inv] - lims[idx]

    r = first_crossing(g, lims.size, v_min, v_max, n_sweep=int(n_sweep), xtol=xtol,
                       progressive=progressive)
    out = [CriticalSpeed.from_crossing(r, j, float(lim)) for j, lim in enumerate(lims)]
    return out if np.ndim(limit_mps2) else out[0]

"""Road inputs: the standard inputs, the Belgian-block hill and irregular terrain.

Every road is a :class:`RoadProfile`, a height ``z(x)`` [m] over distance travelled ``x`` [m],
piecewise linear (jumps allowed, as two knots at the same ``x``) and constant beyond its ends.
Being a function of distance, the same road serves any speed: :meth:`RoadProfile.at_speed` turns
it into the time histories under the five stations, station 1 (front) meeting ``x = 0`` at
``t = t0`` and station *i* meeting it ``(L_1 - L_i)/V`` later (article eqs. 19-22).

Inputs that are not a road met at a speed (the unit step of the article's previous work applied
to all stations at once) are :class:`StationInputs` directly.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Sequence

import numpy as np

from ._tools import TrackmodelError, check_number, field_error, pwl_eval
from .params import N_STATIONS
from .roadgrid import knot_times, station_offsets

__all__ = [
    "InputError",
    "RoadProfile",
    "StationInputs",
    "hill",
    "step_input",
    "initial_state",
    "spline_profile",
    "terrain_from_csv",
    "reference_terrain",
    "REFERENCE_TERRAIN",
    "ROAD_WHEEL_RADIUS_M",
    "WHEEL_PATHS",
    "wheel_path",
    "last_knot_before",
]

ROAD_WHEEL_RADIUS_M = 0.305
"""Road-wheel radius [m] for the wheel envelope.  Source: Project Chrono's open M113 model
(``M113_RoadWheel::m_wheel_radius = 0.305`` m), the model the reference set's unsprung mass
comes from (``reference.toml``, ``M_w``); the Tosan/FV101 figure is not published."""

WHEEL_PATHS = ("point", "envelope", "bridging")
"""What the wheel rolls on: the profile itself (point contact, the article's and today's default),
the envelope of a wheel of radius R rolling over it, or a track-bridging moving average."""


class InputError(TrackmodelError):
    """An input (road geometry, terrain file, speed) is invalid; the message is one line."""


def _as_pwl(x, z, what: str) -> tuple[np.ndarray, np.ndarray]:
    x = np.asarray(x, dtype=float)
    z = np.asarray(z, dtype=float)
    if x.ndim != 1 or x.shape != z.shape or x.size < 1:
        raise InputError(f"{what}: knots must be two 1-D arrays of equal length")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(z))):
        raise InputError(f"{what}: knots must be finite numbers")
    if np.any(np.diff(x) < 0):
        raise InputError(f"{what}: knot positions must be non-decreasing")
    return x, z


@dataclass(frozen=True)
class StationInputs:
    """Road height under each station as a function of time [s -> m], piecewise linear.

    ``t[i]``, ``z[i]``: knots of station ``i`` (0 = station 1).  Equal consecutive times make a jump
    (the rate input then carries a Dirac impulse, which the solver applies exactly).  Before the
    first knot the height is ``z[i][0]``, after the last ``z[i][-1]``.  With
    ``include_rate=False`` the rate channels ``a_i_dot`` are held at zero (height channels only).
    """

    t: tuple[np.ndarray, ...]
    z: tuple[np.ndarray, ...]
    name: str = "inputs"
    include_rate: bool = True

    def __post_init__(self):
        if len(self.t) != N_STATIONS or len(self.z) != N_STATIONS:
            raise InputError(f"{self.name}: need knots for exactly {N_STATIONS} stations")
        pairs = [_as_pwl(t, z, f"{self.name} station {i + 1}")
                 for i, (t, z) in enumerate(zip(self.t, self.z))]
        object.__setattr__(self, "t", tuple(p[0] for p in pairs))
        object.__setattr__(self, "z", tuple(p[1] for p in pairs))

    def values(self, t) -> tuple[np.ndarray, np.ndarray]:
        """Heights ``a`` [m] and rates ``a_dot`` [m/s] at times ``t``, shape ``(5, len(t))``.

        At a corner the rate is the right-hand (forward) slope; at a jump the height is the value
        after the jump and the impulse of the rate is not represented.
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        a = np.empty((N_STATIONS, t.size))
        ad = np.empty_like(a)
        for i in range(N_STATIONS):
            a[i], ad[i] = pwl_eval(self.t[i], self.z[i], t)
        return a, ad

    def corner_times(self) -> np.ndarray:
        """Sorted unique knot times of all stations [s]."""
        return np.unique(np.concatenate(self.t))


@dataclass(frozen=True)
class RoadProfile:
    """Road height over distance travelled, piecewise linear [m -> m].

    Parameters
    ----------
    x, z : array_like
        Knots: distance [m] (non-decreasing; a repeated value makes a jump) and height [m].
    name : str
        Used in messages and outputs.
    meta : dict
        Free-form provenance (geometry parameters, source file, spline spacing...).
    """

    x: np.ndarray
    z: np.ndarray
    name: str = "road"
    meta: dict = field(default_factory=dict, compare=False)

    def __post_init__(self):
        x, z = _as_pwl(self.x, self.z, self.name)
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "z", z)

    @property
    def length(self) -> float:
        """Distance from the first to the last knot [m]."""
        return float(self.x[-1] - self.x[0])

    def height(self, x) -> np.ndarray:
        """Height [m] at distances ``x`` [m] (right-continuous at jumps)."""
        return pwl_eval(self.x, self.z, np.atleast_1d(np.asarray(x, float)))[0]

    def slope(self, x) -> np.ndarray:
        """Forward slope dz/dx [-] at distances ``x`` [m]."""
        return pwl_eval(self.x, self.z, np.atleast_1d(np.asarray(x, float)))[1]

    def envelope(self, radius_m: float = ROAD_WHEEL_RADIUS_M, spacing: float | None = None
                 ) -> "RoadProfile":
        """The locus of the bottom of a wheel of radius ``radius_m`` [m] rolling over the road.

        The wheel centre rides at ``y(x) = max_u [z(u) + sqrt(R^2 - (x - u)^2)]`` (the highest
        point of contact within ``|x - u| <= R``), computed exactly at samples ``spacing`` apart
        (default ``min(5 mm, R/50)``) from the road's vertices, its segments (tangent contact)
        and the flat ground beyond its ends; the returned road is ``y - R`` joined linearly
        between samples (chord error at most ``spacing^2 / (8 R)``, 10 um for R = 0.305 m).
        Corners are rounded (arcs of radius R over convex corners) and a jump becomes a quarter
        circle, so the wheel path is continuous.  The wheel meets a rise ``R`` before its centre
        is over it; the returned profile is shifted ``R`` forward (``meta['wheel_path']
        ['x_shift_m']``) so that it starts at the road's first knot, where station 1 is at
        ``t = t0``: time zero stays the first contact with the feature.
        """
        R = _check_positive(radius_m, "envelope", "the road-wheel radius in m")
        ds = min(0.005, R / 50) if spacing is None else _check_positive(spacing, "spacing", "m")
        u, z = self.x, self.z
        xs = np.arange(u[0] - R, u[-1] + R + ds, ds)
        y = np.full(xs.shape, -np.inf)
        du = np.diff(u)
        seg = du > 0
        m = np.where(seg, np.diff(z) / np.where(seg, du, 1.0), 0.0)
        cn = 1.0 / np.sqrt(1.0 + m * m)
        for lo in range(0, xs.size, 400):
            x = xs[lo:lo + 400, None]
            dx = x - u[None, :]
            vert = np.where(np.abs(dx) <= R, z[None, :] + np.sqrt(np.maximum(R * R - dx * dx,
                                                                           0.0)), -np.inf)
            ut = x + m[None, :] * R * cn[None, :]
            inside = seg[None, :] & (ut >= u[None, :-1]) & (ut <= u[None, 1:])
            tang = np.where(inside, z[None, :-1] + m[None, :] * (ut - u[None, :-1])
                            + R * cn[None, :], -np.inf)
            yy = np.maximum(vert.max(axis=1), tang.max(axis=1) if tang.size else -np.inf)
            xf = xs[lo:lo + 400]
            yy = np.where(xf <= u[0], np.maximum(yy, z[0] + R), yy)
            yy = np.where(xf >= u[-1], np.maximum(yy, z[-1] + R), yy)
            y[lo:lo + 400] = yy
        meta = dict(self.meta)
        meta["wheel_path"] = {"kind": "envelope", "radius_m": R, "spacing_m": ds,
                              "source": self.name, "x_shift_m": R}
        return RoadProfile(xs + R, y - R, name=f"{self.name} (envelope R={R:g} m)", meta=meta)

    def bridged(self, span_m: float, spacing: float = 0.005, max_span_m: float | None = None
                ) -> "RoadProfile":
        """A track-bridging filter: the moving average of the road over ``span_m`` [m].

        ``z_b(x) = (1/S) * integral of z over [x - S/2, x + S/2]``, exact at samples
        ``spacing`` apart (the integral of the piecewise-linear road is piecewise quadratic),
        joined linearly.  It models a track whose tension spreads each wheel's load over a
        length ``S`` of ground (a documented choice, e.g. the road-wheel spacing, 0.6 m in the
        reference set); ``max_span_m`` (the vehicle's first-to-last station length) bounds it.
        Shifted ``S/2`` forward, like :meth:`envelope`, so that it starts at the road's first
        knot.
        """
        S = _check_positive(span_m, "bridging", "m")
        if max_span_m is not None and S > max_span_m:
            raise field_error("bridging", S, f"0 < span <= {max_span_m:g} m (the vehicle's "
                              "first-to-last station length)", unit="m", fmt="g",
                              error=InputError)
        ds = _check_positive(spacing, "spacing", "m")
        u, z = self.x, self.z
        xs = np.arange(u[0] - S / 2, u[-1] + S / 2 + ds, ds)
        Ik = np.concatenate([[0.0], np.cumsum(0.5 * (z[1:] + z[:-1]) * np.diff(u))])

        def integral(v):  # integral of z from u[0] to v (constant continuation beyond the ends)
            v = np.asarray(v, float)
            k = np.clip(np.searchsorted(u, v, side="right") - 1, 0, u.size - 1)
            zk, sl = pwl_eval(u, z, np.clip(v, u[0], u[-1]))
            # value and slope at the knot k (right segment), then the quadratic from it
            zk0 = z[k]
            m = sl
            d = np.clip(v, u[0], u[-1]) - u[k]
            inner = Ik[k] + zk0 * d + 0.5 * m * d * d
            return np.where(v < u[0], z[0] * (v - u[0]),
                            np.where(v > u[-1], Ik[-1] + z[-1] * (v - u[-1]), inner))

        zb = (integral(xs + S / 2) - integral(xs - S / 2)) / S
        meta = dict(self.meta)
        meta["wheel_path"] = {"kind": "bridging", "span_m": S, "spacing_m": ds,
                              "source": self.name, "x_shift_m": S / 2}
        return RoadProfile(xs + S / 2, zb, name=f"{self.name} (bridging {S:g} m)", meta=meta)

    def at_speed(self, speed_mps: float, L: Sequence[float], t0: float = 0.0) -> StationInputs:
        """Time histories under the five stations at constant speed ``speed_mps`` [m/s].

        Station 1 is at ``x = 0`` at ``t = t0``; station *i* trails it by ``L[0] - L[i]`` metres
        and meets every feature ``(L[0] - L[i]) / V`` seconds later (article eqs. 19-22).
        """
        V = check_number(speed_mps, "speed", lo=0.0, unit="m/s", error=InputError)
        ts = tuple(knot_times(self.x, station_offsets(L), np.array([V]), t0)[0])
        return StationInputs(ts, tuple(self.z for _ in range(N_STATIONS)),
                             name=f"{self.name}@{V * 3.6:g}km/h")


def _check_positive(value, name: str, unit: str) -> float:
    return check_number(value, name, lo=0.0, allowed=f"finite and > 0 ({unit})",
                        error=InputError)


def wheel_path(road: RoadProfile, envelope: float | None = None, bridging: float | None = None,
               max_span_m: float | None = None) -> RoadProfile:
    """What the wheels roll on: ``road`` itself (point contact), its wheel envelope, or its
    track-bridging average.  Give one of ``envelope`` and ``bridging`` at most.

    Parameters
    ----------
    road : RoadProfile
        Road height over distance [m].
    envelope : float, optional
        Radius of the road wheel [m] whose envelope the wheels follow
        (:meth:`RoadProfile.envelope`).
    bridging : float, optional
        Span of the moving average [m] (:meth:`RoadProfile.bridged`).
    max_span_m : float, optional
        Largest allowed ``bridging`` span [m] (the vehicle's first-to-last station length).

    Returns
    -------
    RoadProfile
        ``road`` itself when neither option is given, else the derived profile [m].
    """
    if envelope is not None and bridging is not None:
        raise InputError("envelope, bridging: give one of them at most")
    if envelope is not None:
        return road.envelope(envelope)
    if bridging is not None:
        return road.bridged(bridging, max_span_m=max_span_m)
    return road


def hill(h: float = 0.15, x1: float = 0.15, x2: float = 0.15, x3: float | None = None,
         beta_deg: float | None = None, start: float = 0.0) -> RoadProfile:
    """The Belgian-block 'trapezoidal hill' of section 6 (Fig. 2b, eqs. 15-18).

    Parameters
    ----------
    h : float
        Height [m]; the article's 6 in (0.15 m).
    x1, x2 : float
        Length of the rise and of the flat top [m]; the article's 0.15 m each
        (``tan(alpha) = h/x1``: alpha = 45 degrees).
    x3 : float, optional
        Length of the fall [m].  The article gives ``x3 = 0.375 m`` (fall slope 21.8 degrees) and
        in the same sentence ``beta = alpha = 45 degrees``, which would need ``x3 = h = 0.15 m``
        (``tan(beta) = h/x3``, eq. 17).  The two contradict each other.  The reference uses the
        explicit length, ``x3 = 0.375 m``; pass ``beta_deg=45`` for the symmetric version.
    beta_deg : float, optional
        Fall angle [deg]; sets ``x3 = h / tan(beta)``.  Give ``x3`` or ``beta_deg``, not both.
    start : float
        Distance at which the rise begins [m].
    """
    if x3 is not None and beta_deg is not None:
        raise InputError("hill: give x3 or beta_deg, not both")
    if beta_deg is not None:
        check_number(beta_deg, "beta_deg", lo=0.0, hi=90.0, error=InputError)
        x3 = h / math.tan(math.radians(beta_deg)) if beta_deg < 90 else 0.0
    if x3 is None:
        x3 = 0.375
    for nm, v in (("h", h), ("x1", x1), ("x2", x2), ("x3", x3), ("start", start)):
        check_number(v, nm, error=InputError)
    for nm, v in (("x1", x1), ("x2", x2), ("x3", x3)):
        check_number(v, nm, lo=0.0, lo_open=False, unit="m", fmt="g", error=InputError)
    x = start + np.array([0.0, x1, x1 + x2, x1 + x2 + x3])
    z = np.array([0.0, h, h, 0.0])
    return RoadProfile(x, z, name="hill",
                       meta={"h": h, "x1": x1, "x2": x2, "x3": x3, "start": start,
                             "alpha_deg": math.degrees(math.atan2(h, x1)),
                             "beta_deg": math.degrees(math.atan2(h, x3))})


def step_input(height: float = 1.0, t_step: float = 0.0, rate_impulse: bool = True
               ) -> StationInputs:
    """A step of the road height under all five stations at once (the 'unit step').

    Parameters
    ----------
    height : float
        Step height [m]; 1 m for the unit step.  The model is linear, so responses scale.
    t_step : float
        Time of the step [s].
    rate_impulse : bool
        If True (the physical step), the rate input carries the Dirac impulse ``height*delta(t)``
        so the track damper ``D_w`` gives each wheel a velocity jump ``D_w height / M_w``.  If False,
        only the height channels step (the rate channels stay 0), as MATLAB's ``step`` applied to
        the height inputs would do.
    """
    t = np.array([t_step, t_step])
    z = np.array([0.0, height])
    return StationInputs(tuple(t for _ in range(N_STATIONS)), tuple(z for _ in range(N_STATIONS)),
                         name="step" if rate_impulse else "step (height channels only)",
                         include_rate=rate_impulse)


def initial_state(y_o: float = 0.1, theta: float = 0.0, y_o_dot: float = 0.0,
                  theta_dot: float = 0.0) -> np.ndarray:
    """Initial state vector (14,) for the free response: hull displaced and released.

    The wheels start at rest at their equilibrium.  Default: the hull lifted 0.1 m and released.

    Parameters
    ----------
    y_o : float
        Hull bounce from static equilibrium [m], up positive.
    theta : float
        Hull pitch [rad], nose-up positive.
    y_o_dot : float
        Hull bounce rate [m/s].
    theta_dot : float
        Hull pitch rate [rad/s].

    Returns
    -------
    ndarray (14,)
        The state in the order of :data:`trackmodel.model.STATE_NAMES` [m, m/s, rad, rad/s].
    """
    x0 = np.zeros(2 * (2 + N_STATIONS))
    x0[0], x0[1], x0[2], x0[3] = y_o, y_o_dot, theta, theta_dot
    return x0


# -- irregular terrain ----------------------------------------------------------------------
def spline_profile(x, z, spacing: float = 0.01, name: str = "terrain",
                   meta: dict | None = None) -> RoadProfile:
    """Fit a cubic spline through sampled ``(x, z)`` [m] and return it as a fine polyline.

    The article fits "a cubic spline curve" in MATLAB (section 7); MATLAB's ``spline`` uses
    not-a-knot end conditions, as does :class:`scipy.interpolate.CubicSpline` by default.  The
    spline is sampled every ``spacing`` metres (default 1 cm) so that the exact piecewise-linear
    solver applies; the spline itself stays available in ``meta['spline']``.

    Parameters
    ----------
    x : array_like (n,)
        Sample distances [m], strictly increasing, at least 4.
    z : array_like (n,)
        Sample heights [m].
    spacing : float
        Spacing of the polyline [m], finite and > 0 (default 0.01).
    name : str
        Name of the profile (messages, outputs).
    meta : dict, optional
        Provenance kept in the profile's ``meta`` (the spline and the samples are added).

    Returns
    -------
    RoadProfile
        The spline sampled every ``spacing`` [m].
    """
    # local import, measured: scipy.interpolate costs about 1 s and pandas (below) about 0.6 s
    # at `import trackmodel` (python -X importtime; the package itself about 0.6 s); only the
    # terrain profiles need them
    from scipy.interpolate import CubicSpline

    x = np.asarray(x, float)
    z = np.asarray(z, float)
    _validate_terrain(x, z, name)
    check_number(spacing, "spacing", lo=0.0, unit="m", error=InputError)
    cs = CubicSpline(x, z)
    n = max(int(math.ceil((x[-1] - x[0]) / spacing)), 1) + 1
    xs = np.linspace(x[0], x[-1], n)
    m = dict(meta or {})
    m.update({"spline": cs, "spacing": spacing, "samples_x": x, "samples_z": z})
    return RoadProfile(xs, cs(xs), name=name, meta=m)


def _validate_terrain(x: np.ndarray, z: np.ndarray, where: str) -> None:
    if x.size < 4:
        raise InputError(f"{where}: need at least 4 points for a cubic spline, got {x.size}")
    for col, v in (("x_m", x), ("z_m", z)):
        bad = np.where(~np.isfinite(v))[0]
        if bad.size:
            raise InputError(f"{where}: column {col} has a missing or non-finite value at row "
                             f"{bad[0] + 1}")
    d = np.where(np.diff(x) <= 0)[0]
    if d.size:
        raise InputError(f"{where}: column x_m must be strictly increasing; row {d[0] + 2} "
                         f"({x[d[0] + 1]:g}) does not exceed row {d[0] + 1} ({x[d[0]]:g})")


def terrain_from_csv(path: str | Path, spacing: float = 0.01) -> RoadProfile:
    """Load a terrain profile from a CSV with columns ``x_m`` (distance) and ``z_m`` (height).

    Lines starting with ``#`` are comments.  At least 4 points, strictly increasing ``x_m``, no
    missing values; otherwise :class:`InputError` naming the file and the column.

    Parameters
    ----------
    path : str or Path
        The CSV file (columns ``x_m`` [m], ``z_m`` [m]).
    spacing : float
        Spacing of the spline's polyline [m] (see :func:`spline_profile`; default 0.01).

    Returns
    -------
    RoadProfile
        The cubic spline through the samples, as a polyline.
    """
    import pandas as pd              # local import: measured cost, see spline_profile

    path = Path(path)
    try:
        df = pd.read_csv(path, comment="#", skipinitialspace=True)
    except FileNotFoundError:
        raise InputError(f"{path}: no such terrain file") from None
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: not a readable CSV ({str(exc).splitlines()[0]})") from None
    missing = [c for c in ("x_m", "z_m") if c not in df.columns]
    if missing:
        raise InputError(f"{path}: missing column {missing[0]} (need columns x_m, z_m; "
                         f"found {', '.join(map(str, df.columns)) or 'none'})")
    x = pd.to_numeric(df["x_m"], errors="coerce").to_numpy(float)
    z = pd.to_numeric(df["z_m"], errors="coerce").to_numpy(float)
    _validate_terrain(x, z, str(path))
    return spline_profile(x, z, spacing=spacing, name=path.stem, meta={"source": str(path)})


REFERENCE_TERRAIN = "terrain_reference.csv"


def reference_terrain(spacing: float = 0.01) -> RoadProfile:
    """The shipped irregular-terrain profile (``data/terrain_reference.csv``).

    The article's profile (Fig. 11) is not published.  This one is synthetic and documented in
    the file's header: 15 m of ISO 8608 class-E-like roughness sampled every 0.25 m, tapered to
    zero height over the first and last metre, from a fixed seed.

    Parameters
    ----------
    spacing : float
        Spacing of the spline's polyline [m] (see :func:`spline_profile`; default 0.01).

    Returns
    -------
    RoadProfile
        The profile, named ``'terrain'``.
    """
    res = resources.files("trackmodel.data").joinpath(REFERENCE_TERRAIN)
    with resources.as_file(res) as p:
        prof = terrain_from_csv(p, spacing=spacing)
    return RoadProfile(prof.x, prof.z, name="terrain", meta=prof.meta)


def last_knot_before(inputs: StationInputs, t: float, tol: float = 1e-6
                     ) -> tuple[int, int, float] | None:
    """The latest change of the road under any station at or before time ``t``.

    A peak of the response follows the change of the input that excited it; on a road made of
    straight pieces (the hill) every change is a knot of one station's history.  The knot
    searched is the latest one with time ``<= t + tol`` over all stations, so a peak found at a
    corner to round-off (the corner itself) counts that corner.

    Parameters
    ----------
    inputs : StationInputs
        Road heights under the stations (knot times [s]).
    t : float
        Time of interest [s], e.g. that of a peak.
    tol : float
        Time tolerance [s], >= 0 (default 1 us).

    Returns
    -------
    tuple or None
        ``(station, knot, t_knot)``: the 0-based station (0 = station 1), the 0-based index of
        the knot in that station's history and its time [s]; ``None`` when no knot lies at or
        before ``t + tol``.  On a tie the front-most station is returned.
    """
    best = None
    for i, ti in enumerate(inputs.t):
        k = int(np.searchsorted(ti, t + tol, side="right")) - 1
        if k >= 0 and (best is None or ti[k] > best[2]):
            best = (i, k, float(ti[k]))
    return best

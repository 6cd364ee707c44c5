"""Response words of the model pages (standard inputs, hill, terrain): where the hill's knots
are met, how the wheel follows the road, overshoots and settling, lift-off, the step's kick, the
g limits reached and the contact forces of a run, each from the run's data.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from ._common import _g, _join, _sig
from .numbers import stations_text

__all__ = ["knot_event_text", "overshoots", "settling_text", "lift_off_text", "step_kick_text", "HILL_KNOTS",
           "wheel_follow_text", "after_text", "limits_text", "contact_text"]


HILL_KNOTS = ("meets the rise", "reaches the top", "starts down the fall", "comes off the block")
"""What each knot of the hill (:func:`trackmodel.inputs.hill`) is to the station that meets it."""


def knot_event_text(last, t_event: float, knot_names: Sequence[str] = HILL_KNOTS) -> str:
    """When a response event (a peak) comes against the road change that preceded it.

    Parameters
    ----------
    last : tuple or None
        ``(station, knot, t_knot)`` of :func:`trackmodel.inputs.last_knot_before`: 0-based
        station, 0-based knot of its road history, knot time [s]; ``None`` when no knot
        precedes the event.
    t_event : float
        Time of the event [s].
    knot_names : sequence of str
        What each knot is, as a verb phrase (default :data:`HILL_KNOTS`).

    Returns
    -------
    str
        ``'as station 1 reaches the top'`` when within half a millisecond of the change, else
        ``'4 ms after station 2 reaches the top'``; ``'before any station meets the road's first
        change'`` without a preceding knot.
    """
    if last is None:
        return "before any station meets the road's first change"
    station, knot, t_knot = last
    what = f"station {station + 1} {knot_names[knot]}"
    dt_s = float(t_event) - float(t_knot)
    if dt_s < 5e-4:
        return f"as {what}"
    return f"{dt_s * 1e3:.0f} ms after {what}"


def wheel_follow_text(rise_s: float, f_hop_Hz: "float | None", lag_m: float, h_m: float) -> str:
    """How the station-1 wheel follows the rise, from the rise time, the wheel hop and the lag.

    Parameters
    ----------
    rise_s : float
        Time the station takes to climb the rise [s], > 0.
    f_hop_Hz : float or None
        Lowest wheel-hop natural frequency [Hz]; ``None`` when no wheel-hop mode oscillates.
    lag_m : float
        Largest gap between road and wheel over the crossing [m].
    h_m : float
        Height of the block [m], > 0.

    Returns
    -------
    str
        e.g. ``'the rise lasts 54 ms at this speed, 1.6 periods of the wheel hop (29.7 Hz), and
        the wheel and the road come up to 26 mm apart (17 % of the block's height)'``.
    """
    lag = (f"the wheel and the road come up to {_g(1e3 * lag_m, 2)} mm apart "
           f"({_g(100 * lag_m / h_m, 2)} % of the block's height)")
    rise = f"the rise lasts {1e3 * rise_s:.0f} ms at this speed"
    if f_hop_Hz is None:
        return f"{rise} (no wheel-hop mode oscillates), and {lag}"
    return (f"{rise}, {_g(rise_s * f_hop_Hz, 2)} periods of the wheel hop "
            f"({_sig(f_hop_Hz, 3)} Hz), and {lag}")


def overshoots(y, band: float = 0.05) -> list[float]:
    """The overshoots of a free response that starts displaced: extrema past each zero crossing.

    Parameters
    ----------
    y : array_like
        Displacement from equilibrium over time [any unit]; ``y[0]`` is the release value.
    band : float
        Overshoots smaller than ``band * |y[0]|`` are not counted [-] (default 5 %, the
        settling band of :func:`trackmodel.metrics.settling_time`).

    Returns
    -------
    list of float
        The signed extremum of each half-swing after the first zero crossing, in order, until
        the first one within the band [unit of ``y``].
    """
    y = np.asarray(y, float)
    s = np.sign(y)
    cross = np.where(s[1:] * s[:-1] < 0)[0] + 1
    out = []
    for a, b in zip(cross, np.r_[cross[1:], y.size]):
        seg = y[a:b]
        ext = float(seg[np.argmax(np.abs(seg))])
        if abs(ext) <= band * abs(y[0]):
            break
        out.append(ext)
    return out


def settling_text(over: Sequence[float], y0: float, band: float = 0.05, unit_scale: float = 1e3,
                  unit: str = "mm", shown: int = 4) -> str:
    """How a released hull comes back: the overshoots of :func:`overshoots` in words.

    Parameters
    ----------
    over : sequence of float
        The overshoots [m].
    y0 : float
        The release displacement [m].
    band : float
        The band the overshoots were counted above [-].
    unit_scale, unit : float, str
        Printed unit (default mm).
    shown : int
        Largest number of overshoots printed.

    Returns
    -------
    str
        e.g. ``'comes back without overshooting by more than 5 % of its 100 mm release'``,
        ``'overshoots once (-22.8 mm) before it stays within 5 % of its 100 mm release'``,
        ``'overshoots 9 times (-73.4, +54.1, -39.9, +29.5 mm, ...) before ...'``.
    """
    rel = f"{100 * band:g} % of its {abs(y0) * unit_scale:g} {unit} release"
    n = len(over)
    if n == 0:
        return f"comes back without overshooting by more than {rel}"
    times = {1: "once", 2: "twice"}.get(n, f"{n} times")
    vals = ", ".join(f"{v * unit_scale:+.1f}" for v in over[:shown])
    more = ", ..." if n > shown else ""
    return f"overshoots {times} ({vals} {unit}{more}) before it stays within {rel}"


def lift_off_text(c) -> str:
    """Where a wheel starts to lift off on a profile, from a censored onset speed [km/h].

    Parameters
    ----------
    c : trackmodel.censored.Censored
        The lowest speed at which a wheel lifts off [km/h] (``above``: not up to the top
        speed searched).

    Returns
    -------
    str
        ``'at every speed shown (already at 1 km/h, the lowest speed searched)'``, ``'at every
        speed, even at rest on it (its geometry alone)'`` (exactly 0), ``'above 23.4 km/h'`` or
        ``'at no speed up to 60 km/h'``.
    """
    if c.flag == "below":
        return f"at every speed shown (already at {_g(c.bound)} km/h, the lowest speed searched)"
    if c.flag == "exact" and c.value == 0:
        return "at every speed, even at rest on it (its geometry alone)"
    if c.flag == "above":
        return f"at no speed up to {_g(c.bound)} km/h"
    return f"above {_g(c.value)} km/h"


def step_kick_text(dy_max_m: float, step_m: float, t: Sequence[float], da: Sequence[float],
                   band: float = 0.05) -> str:
    """How much the rate impulse of a step changes the response, from the two responses' gaps.

    Parameters
    ----------
    dy_max_m : float
        Largest difference of the hull displacement between the two step forms [m].
    step_m : float
        Step height [m], > 0.
    t : sequence of float
        Times [s].
    da : sequence of float
        Difference of the hull acceleration between the two forms at ``t`` [m/s^2].
    band : float
        The acceleration difference counts as gone once it stays below ``band`` times its
        largest magnitude [-] (default 5 %).

    Returns
    -------
    str
        e.g. ``'The two displacements differ by at most 1.2 % of the step; the accelerations
        differ by up to 356 m/s² at first, and by less than 5 % of that after 29 ms'``.
    """
    t = np.asarray(t, float)
    a = np.abs(np.asarray(da, float))
    peak = float(a.max())
    last = float(t[a > band * peak].max()) if peak > 0 else 0.0
    return (f"The two displacements differ by at most {_g(100 * dy_max_m / step_m, 2)} % of the "
            f"step; the accelerations differ by up to {_g(peak, 3)} m/s² at first, and by less "
            f"than {100 * band:g} % of that after {last * 1e3:.0f} ms")


def after_text(t_s: float, t_ref_s: float, digits: int = 2) -> str:
    """``'0.37 s after'``, ``'0.12 s before'`` or ``'at the same time as'``: when ``t_s`` [s]
    comes against ``t_ref_s`` [s], to ``digits`` decimals.

    Parameters
    ----------
    t_s, t_ref_s : float
        The two times [s].
    digits : int
        Decimals printed (default 2).

    Returns
    -------
    str
        The comparison, to be followed by what ``t_ref_s`` is.
    """
    d = round(float(t_s) - float(t_ref_s), digits)
    if d == 0:
        return "at the same time as"
    return f"{abs(d):.{digits}f} s {'after' if d > 0 else 'before'}"


def limits_text(peak_g: float, limits_g: Sequence[float]) -> str:
    """One run's peak against the article's limits: ``'below 3.2 g and 4 g'``, ``'at or above
    3.2 g but below 4 g'`` or ``'at or above 3.2 g and 4 g'``.

    Parameters
    ----------
    peak_g : float
        Peak magnitude of the hull acceleration [g].
    limits_g : sequence of float
        The limits [g], ascending (the article's 3.2 g and 4 g).

    Returns
    -------
    str
        Where the peak lies among the limits.
    """
    lims = sorted(float(x) for x in limits_g)
    over = [x for x in lims if peak_g >= x]
    under = [x for x in lims if peak_g < x]
    def g(xs):
        return _join([f"{x:g}" for x in xs]) + " g"

    if not over:
        return f"below {g(under)}"
    if not under:
        return f"at or above {g(over)}"
    return f"at or above {g(over)} but below {g(under)}"


def contact_text(lifts: Sequence[bool], t_lift_s: "float | None", min_force_N: Sequence[float],
                 speed_kmh: float) -> str:
    """Whether every wheel of one run stays on the ground, in words.

    Parameters
    ----------
    lifts : sequence of bool
        Per station: does its total track force go negative (the wheel would lift off)?
    t_lift_s : float or None
        First time a wheel lifts off [s]; ``None`` when none does.
    min_force_N : sequence of float
        Per station, the smallest total track force over the run [N] (compression positive).
    speed_kmh : float
        The run's speed [km/h].

    Returns
    -------
    str
        ``'Every wheel stays on the ground at 25 km/h: the smallest total track force, 5.1 kN,
        is at station 1.'``, ``'A wheel lifts off at 40 km/h, at station 3 at t = 0.123 s;
        ...'`` or ``'Wheels lift off at 40 km/h, at stations 1 and 2, the first at t = 0.123 s;
        from then on the linear model does not hold.'``.
    """
    st = [i for i, x in enumerate(lifts) if x]
    if not st:
        i = int(np.argmin(min_force_N))
        return (f"Every wheel stays on the ground at {speed_kmh:g} km/h: the smallest total track "
                f"force, {_g(min_force_N[i] / 1e3)} kN, is at station {i + 1}.")
    where = stations_text(st, len(lifts))
    if len(st) == 1:
        t = f" at t = {t_lift_s:.3f} s" if t_lift_s is not None else ""
        return (f"A wheel lifts off at {speed_kmh:g} km/h, at {where}{t}; from then on the linear "
                "model does not hold.")
    t = f", the first at t = {t_lift_s:.3f} s" if t_lift_s is not None else ""
    return (f"Wheels lift off at {speed_kmh:g} km/h, at {where}{t}; from then on the linear "
            "model does not hold.")

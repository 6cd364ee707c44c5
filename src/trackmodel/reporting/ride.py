"""Vehicle ride words (the ride-quality page): modal frequencies, the driver's seat, how the
driver's peak compares with the centroid's, the hill against the terrain, and the censored speed
limits (:mod:`trackmodel.censored`), each computed from the build.
"""
from __future__ import annotations

from typing import Iterable, Mapping, Sequence

import numpy as np

from .._tools import field_error
from ._common import _join, _sig
from .censoring import censored_text

__all__ = ["origin_text", "key_origin_text", "ride_modes_text", "band_text", "hop_weighting_text",
           "seat_text", "times_text", "driver_peak_text", "vdv_ratio_text", "lift_off_runs_text",
           "shaded_text", "road_limits_text"]


def origin_text(origin: Mapping[str, str], file_name: str) -> str:
    """Which values of a set its file gives and which are the reference set's.

    Parameters
    ----------
    origin : mapping
        Field -> ``'file'`` or ``'reference'`` (:func:`trackmodel.params.describe`).
    file_name : str
        The set's file name (``'m113.toml'``).

    Returns
    -------
    str
        ``'Every value comes from m113.toml.'``; ``'No value comes from x.toml: every value is
        the reference set's.'``; ``'2 of the 11 values come from mine.toml (M_o and k); the
        other 9 are the reference set's (origin "reference").'``
    """
    mine = [k for k, o in origin.items() if o == "file"]
    n = len(origin)
    if len(mine) == n:
        return f"Every value comes from {file_name}."
    if not mine:
        return f"No value comes from {file_name}: every value is the reference set's."
    verb = "comes" if len(mine) == 1 else "come"
    rest = ("the other one is" if n - len(mine) == 1 else f"the other {n - len(mine)} are")
    return (f"{len(mine)} of the {n} values {verb} from {file_name} ({_join(mine)}); {rest} "
            "the reference set's (origin \"reference\").")


def key_origin_text(origin: str, file_name: str) -> str:
    """Where one value comes from.

    Parameters
    ----------
    origin : str
        ``'file'`` or ``'reference'`` (:func:`trackmodel.params.describe`).
    file_name : str
        The set's file name.

    Returns
    -------
    str
        ``'given in m113.toml'`` or ``'the reference set's value, as mine.toml does not give
        it'``.
    """
    if origin == "file":
        return f"given in {file_name}"
    if origin == "reference":
        return f"the reference set's value, as {file_name} does not give it"
    raise field_error("origin", origin, "'file' or 'reference'")


def ride_modes_text(labels: Sequence[str], f_n_Hz: Sequence[float]) -> str:
    """The natural frequencies as a figure caption lists them, to 0.1 Hz.

    Parameters
    ----------
    labels : sequence of str
        Mode labels (:func:`trackmodel.frequency.modes`: ``'pitch'``, ``'bounce'``,
        ``'wheel hop'``), in the order of ``f_n_Hz``.
    f_n_Hz : sequence of float
        Undamped natural frequencies [Hz].

    Returns
    -------
    str
        ``'pitch 1.2 Hz, bounce 2.0 Hz, wheel hop 29.7 Hz'``; the wheel-hop modes as a range
        where they print differently (``'wheel hop 29.2-29.3 Hz'``); ``'no oscillating mode'``.
    """
    groups: dict[str, list[float]] = {}
    for lab, f in zip(labels, f_n_Hz):
        groups.setdefault(str(lab), []).append(float(f))
    parts = []
    for lab, fs in groups.items():
        lo, hi = f"{min(fs):.1f}", f"{max(fs):.1f}"
        parts.append(f"{lab} {lo if lo == hi else lo + '-' + hi} Hz")
    return ", ".join(parts) if parts else "no oscillating mode"


def band_text(freqs_Hz: Mapping[str, float], lo: float = 4.0, hi: float = 8.0) -> str:
    """Where the hull modes fall against the band both ride criteria weight most.

    Parameters
    ----------
    freqs_Hz : mapping
        Mode name -> natural frequency [Hz] (e.g. ``{'pitch': 1.18, 'bounce': 1.99}``).
    lo, hi : float
        The band [Hz] (default 4-8 Hz).

    Returns
    -------
    str
        ``'the hull modes fall below the 4-8 Hz band both criteria weight most'`` (all below,
        or all inside / above), else each mode's place: ``'pitch falls below and bounce inside
        the 4-8 Hz band both criteria weight most'``; ``'no hull mode oscillates'``.
    """
    if not freqs_Hz:
        return "no hull mode oscillates"
    band = f"the {lo:g}-{hi:g} Hz band both criteria weight most"
    where = {k: "below" if f < lo else ("above" if f > hi else "inside") for k, f in
             freqs_Hz.items()}
    if len(set(where.values())) == 1:
        w = next(iter(where.values()))
        who = "the hull modes fall" if len(where) > 1 else f"the {next(iter(where))} mode falls"
        return f"{who} {w} {band}"
    parts = [f"{k} {'falls ' if i == 0 else ''}{w}" for i, (k, w) in enumerate(where.items())]
    return f"{_join(parts)} {band}"


def _attenuation(frac: float) -> str:
    return ("strongly attenuated" if frac < 0.1 else "attenuated" if frac < 0.5
            else "slightly attenuated" if frac < 0.9 else "not attenuated")


def hop_weighting_text(f_hop_Hz: float, wk_frac: float, ap_frac: float) -> str:
    """How much the two ride weightings pass of the wheel-hop frequency.

    Parameters
    ----------
    f_hop_Hz : float
        Wheel-hop frequency [Hz].
    wk_frac, ap_frac : float
        The W_k gain and the absorbed power per mean square at ``f_hop_Hz``, each as a
        fraction of its own peak over frequency [-].

    Returns
    -------
    str
        e.g. ``'wheel hop (29.7 Hz) is attenuated by W_k (to 41 % of its peak gain) and
        strongly attenuated by the absorbed power (to 2.8 % of its peak)'``; the words:
        below 0.1 strongly attenuated, below 0.5 attenuated, below 0.9 slightly attenuated,
        else not attenuated.
    """
    return (f"wheel hop ({f_hop_Hz:.1f} Hz) is {_attenuation(wk_frac)} by W_k (to "
            f"{_sig(100 * wk_frac, 2)} % of its peak gain) and {_attenuation(ap_frac)} by the "
            f"absorbed power (to {_sig(100 * ap_frac, 2)} % of its peak)")


def seat_text(x_d: float) -> str:
    """Where the driver sits.

    Parameters
    ----------
    x_d : float
        Seat position from the hull centroid, forward positive [m] (printed to 1 mm).

    Returns
    -------
    str
        ``'1.5 m ahead of the centroid'``, ``'0.3 m behind the centroid'`` or ``'at the
        centroid'``.
    """
    x = round(float(x_d), 3)
    if x == 0:
        return "at the centroid"
    return f"{abs(x):g} m {'ahead of' if x > 0 else 'behind'} the centroid"


def times_text(ratios: Iterable[float]) -> str:
    """A ratio, or its range over runs.

    Parameters
    ----------
    ratios : iterable of float
        Ratios [-]; non-finite ones are ignored (at least one finite).

    Returns
    -------
    str
        ``'about 1.9 times'`` (the median, 2 significant figures) where the largest is within
        25 % of the smallest, ``'about twice'`` for a median of 2.0, else ``'1.6-2.0 times'``.
    """
    r = np.asarray(list(ratios), float)
    r = r[np.isfinite(r)]
    if not r.size:
        raise field_error("ratios", "no finite ratio", "one or more finite numbers", fmt="s")
    if r.max() <= 1.25 * r.min():
        m = _sig(np.median(r), 2)
        return "about twice" if m == "2.0" else f"about {m} times"
    return f"{_sig(r.min(), 2)}-{_sig(r.max(), 2)} times"


def driver_peak_text(ratios: Iterable[float], x_d: float, road: str = "hill") -> str:
    """The driver's peak against the centroid's, and why.

    Parameters
    ----------
    ratios : iterable of float
        Driver's peak / centroid's peak over the runs [-].
    x_d : float
        Driver seat [m] ahead of the centroid (negative: behind).
    road : str
        The road's name (text only).

    Returns
    -------
    str
        e.g. ``'about twice the centroid's on the hill, as pitch adds to bounce ahead of the
        centroid'``; ``'... as pitch partly cancels bounce at the seat'`` (all ratios below 1);
        ``'... as pitch adds to or cancels bounce depending on the speed'`` (some above 1, some
        below); ``'the centroid's on the hill, the seat being at the centroid'`` (x_d = 0).
    """
    if round(float(x_d), 3) == 0:
        return f"the centroid's on the {road}, the seat being at the centroid"
    r = np.asarray(list(ratios), float)
    r = r[np.isfinite(r)]
    where = "ahead of" if x_d > 0 else "behind"
    head = f"{times_text(r)} the centroid's on the {road}"
    if r.min() >= 1:
        return f"{head}, as pitch adds to bounce {where} the centroid"
    if r.max() <= 1:
        return f"{head}, as pitch partly cancels bounce at the seat"
    return f"{head}, as pitch adds to or cancels bounce depending on the speed"


def vdv_ratio_text(ratios: Iterable[float]) -> str:
    """The hill's VDV against the terrain's at the same speeds.

    Parameters
    ----------
    ratios : iterable of float
        Hill VDV / terrain VDV at each speed [-].

    Returns
    -------
    str
        ``'3.7-47 times the terrain's at the same speed'`` (all above 1; ``'an order of
        magnitude or more above the terrain's at every speed'`` if all are 10 or more);
        ``'below the terrain's at every speed (0.2-0.5 times)'``; ``'0.5-3 times the
        terrain's, above it at some speeds and below at others'``.
    """
    r = np.asarray(list(ratios), float)
    r = r[np.isfinite(r)]
    if not r.size:
        raise field_error("ratios", "no finite ratio", "one or more finite numbers", fmt="s")
    if r.min() >= 10:
        return f"an order of magnitude or more above the terrain's at every speed ({times_text(r)})"
    if r.min() > 1:
        return f"{times_text(r)} the terrain's at the same speed"
    if r.max() < 1:
        return f"below the terrain's at every speed ({times_text(r)})"
    return f"{times_text(r)} the terrain's, above it at some speeds and below at others"


def lift_off_runs_text(lift: Mapping[str, "object"], unit: str = "km/h") -> str:
    """Where a wheel lifts off on each road, for the runs of a linear model.

    Parameters
    ----------
    lift : mapping
        Road name -> lift-off speed as a :class:`trackmodel.censored.Censored` in ``unit``.
    unit : str
        Unit printed.

    Returns
    -------
    str
        e.g. ``'A wheel lifts off from 1.1 km/h on the hill and 19.3 km/h on the terrain
        (validity page): above those speeds the ride numbers are those of a model that holds the
        wheels down.'``; a road where no wheel lifts off is named so (``'on the terrain no
        wheel lifts off (not reached up to 60 km/h)'``); ``'No wheel lifts off on the hill or
        the terrain (not reached up to 60 km/h): the linear model holds at every speed
        shown.'``; a road whose geometry alone unloads a wheel (exactly 0) reads ``'already at
        rest (0 km/h) on the hill'``.
    """
    off = {n: c for n, c in lift.items() if c.flag != "above"}
    on = [n for n, c in lift.items() if c.flag == "above"]
    if not off:
        top = censored_text(next(iter(lift.values())), unit)
        return (f"No wheel lifts off on the {' or the '.join(lift)} ({top}): the linear model "
                "holds at every speed shown.")
    parts = [("already at rest (0 " + unit + ")" if c.flag == "exact" and c.value == 0 else
              ("from " if c.flag == "exact" else "") + censored_text(c, unit)) + f" on the {n}"
             for n, c in off.items()]
    text = "A wheel lifts off " + _join(parts)
    if on:
        text += "; on the " + " or the ".join(on) + " no wheel lifts off (" + censored_text(
            lift[on[0]], unit) + ")"
    return (text + " (validity page): above " + ("those speeds" if len(off) > 1 else "that speed")
            + " the ride numbers are those of a model that holds the wheels down.")


def shaded_text(lift: Mapping[str, "object"], lowest: float, unit: str = "km/h") -> str:
    """What the shading of the ride-metrics figure covers, per road.

    Parameters
    ----------
    lift : mapping
        Road name -> lift-off speed (:class:`trackmodel.censored.Censored`, in ``unit``).
    lowest : float
        The lowest speed shown [unit].
    unit : str
        Unit printed.

    Returns
    -------
    str
        e.g. ``'on the hill that is every speed shown; on the terrain, the speeds above 19.3
        km/h'``; ``'on the terrain nothing is shaded: no wheel lifts off (not reached up to 60
        km/h)'``.
    """
    parts = []
    for n, c in lift.items():
        if c.flag == "above":
            parts.append(f"on the {n} nothing is shaded: no wheel lifts off "
                         f"({censored_text(c, unit)})")
        elif c.bound_or_value <= lowest:
            parts.append(f"on the {n} that is every speed shown")
        else:
            parts.append(f"on the {n}, the speeds above {censored_text(c, unit)}")
    return "; ".join(parts)


def _reached_text(c, unit: str) -> str:
    return ("at " + censored_text(c, unit)) if c.flag == "exact" else censored_text(c, unit)


def road_limits_text(road: str, obstacle, centroid, absorbed, lift, unit: str = "km/h",
                     obstacle_g: float = 2.5, centroid_g: float = 3.2,
                     power_W: float = 6.0) -> str:
    """The paragraph on one road's ride speed limits, every speed a censored value.

    Parameters
    ----------
    road : str
        The road's name (text only).
    obstacle, centroid, absorbed, lift : trackmodel.censored.Censored
        In ``unit``: the speed at which the driver's peak reaches ``obstacle_g``, the centroid's
        peak reaches ``centroid_g``, the absorbed power reaches ``power_W``, and a wheel lifts
        off.
    unit : str
        Unit printed.
    obstacle_g, centroid_g, power_W : float
        The limits named (NRMM 2.5 g and 6 W; the article's 3.2 g).

    Returns
    -------
    str
        Three sentences: the driver against the centroid (which reaches its limit first, or
        which does not reach it), the absorbed power, and which of the reached speeds lie above
        the lift-off speed (where the linear model cannot confirm them).
    """
    d, c = obstacle, centroid
    first = f"On the {road} the driver "
    if d.flag == "above":
        first += (f"stays below the NRMM {obstacle_g:g} g obstacle limit "
                  f"({censored_text(d, unit)})")
        first += (f", and so does the centroid below the article's {centroid_g:g} g."
                  if c.flag == "above" else
                  f", while the centroid reaches the article's {centroid_g:g} g "
                  f"{_reached_text(c, unit)}.")
    else:
        first += f"reaches the NRMM {obstacle_g:g} g obstacle limit {_reached_text(d, unit)}"
        if c.flag == "above":
            first += (f", while the centroid stays below the article's {centroid_g:g} g "
                      f"({censored_text(c, unit)}): the article's criterion, taken at the "
                      "centroid, passes speeds at which the driver exceeds the NRMM limit.")
        elif d.bound_or_value < c.bound_or_value:
            first += (f", below the speed at which the centroid reaches the article's "
                      f"{centroid_g:g} g ({censored_text(c, unit)}): the article's criterion, "
                      "taken at the centroid, passes speeds at which the driver exceeds the "
                      "NRMM limit.")
        else:
            first += (f", at or above the speed at which the centroid reaches the article's "
                      f"{centroid_g:g} g ({censored_text(c, unit)}): there the article's "
                      "criterion is the stricter one.")
    second = (f" The absorbed power over the crossing stays below {power_W:g} W "
              f"({censored_text(absorbed, unit)})." if absorbed.flag == "above" else
              f" The absorbed power over the crossing reaches {power_W:g} W "
              f"{_reached_text(absorbed, unit)}.")
    reached = [x.bound_or_value for x in (d, c, absorbed) if x.flag != "above"]
    if lift.flag == "above":
        third = (f" No wheel lifts off on the {road} ({censored_text(lift, unit)}): the linear "
                 "model holds at these speeds.")
    elif not reached:
        third = f" A wheel lifts off {_reached_text(lift, unit)} (validity page)."
    else:
        n_above = sum(v > lift.bound_or_value for v in reached)
        where = f"the {road}'s lift-off speed, {censored_text(lift, unit)}"
        if n_above == len(reached):
            what = ({1: "That speed lies", 2: "Both speeds lie"}.get(len(reached))
                    or "All three speeds lie")
            third = (f" {what} above {where}, so the linear model cannot confirm "
                     f"{'it' if len(reached) == 1 else 'them'}.")
        elif n_above == 0:
            what = ({1: "That speed lies", 2: "Both speeds lie"}.get(len(reached))
                    or "All three speeds lie")
            third = f" {what} at or below {where}, where the linear model holds."
        else:
            third = (f" {n_above} of these {len(reached)} speeds lie above {where}, where the "
                     "linear model cannot confirm them.")
    return first + second + third

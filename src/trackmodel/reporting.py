"""Comparison words computed from numbers: what the book's prose says about a difference.

Every comparison word of the book ("within 6 %", "smaller in magnitude", "below 4 g",
"contradicted") is produced here from the numbers it describes, so that a page built for another
vehicle, another speed or another build cannot state what its own numbers do not show.

Conventions
-----------
* A relative difference is ``(ours - theirs) / theirs`` in percent (:func:`pct_diff`): ``-20 %``
  means 20 % smaller in magnitude than the printed value, whatever the sign of the value.
* A set of differences is *reproduced* when every magnitude is at most :data:`REPRODUCED_PCT`;
  "within N %" quotes the worst magnitude rounded **up** to a whole percent, so it is never
  stronger than the data (a worst case of -5.2 % reads "within 6 %").
"""
from __future__ import annotations

import math
from typing import Iterable, Mapping, Sequence

import numpy as np
import pandas as pd

__all__ = ["REPRODUCED_PCT", "pct_diff", "pct_range", "worst_pct", "within_text",
           "reproduced", "size_word", "limit_word", "compare_printed", "speed_text"]

REPRODUCED_PCT = 10.0
"""Largest magnitude of a relative difference [%] for which the book calls a printed number
reproduced (the unpublished masses, inertia and track data move the peaks by more than this, see
the uncertainty and identification pages)."""


def pct_diff(ours, theirs) -> float:
    """``100 (ours - theirs) / theirs`` [%]; NaN when ``theirs`` is missing or zero.

    Parameters
    ----------
    ours : float or None
        Our value, in any unit (the same as ``theirs``); ``None`` gives NaN.
    theirs : float or None
        The reference (printed) value, same unit as ``ours``; ``None``, zero or non-finite
        gives NaN.

    Returns
    -------
    float
        Relative difference [%].
    """
    if theirs is None or ours is None:
        return math.nan
    theirs = float(theirs)
    if theirs == 0 or not math.isfinite(theirs):
        return math.nan
    return 100.0 * (float(ours) - theirs) / theirs


def _finite(values: Iterable[float]) -> np.ndarray:
    a = np.asarray(list(values), float).ravel()
    return a[np.isfinite(a)]


def worst_pct(values_pct: Iterable[float]) -> float:
    """Largest magnitude among the finite differences [%] (NaN when there are none).

    Parameters
    ----------
    values_pct : iterable of float
        Relative differences [%]; NaN and infinite entries are ignored.

    Returns
    -------
    float
        Largest ``|value|`` [%], or NaN if no entry is finite.
    """
    a = _finite(values_pct)
    return float(np.abs(a).max()) if a.size else math.nan


def pct_range(values_pct: Iterable[float], digits: int = 1) -> str:
    """``'-5.2 to +3.1 %'``: the smallest and largest finite difference, signed.

    Parameters
    ----------
    values_pct : iterable of float
        Relative differences [%]; NaN and infinite entries are ignored.
    digits : int
        Decimals printed (an integer >= 0; default 1).

    Returns
    -------
    str
        ``'lo to hi %'``, a single ``'x %'`` when both round to the same value, or
        ``'no comparable values'`` when no entry is finite.
    """
    a = _finite(values_pct)
    if not a.size:
        return "no comparable values"
    lo, hi = a.min(), a.max()
    if round(lo, digits) == round(hi, digits):
        return f"{lo:+.{digits}f} %"
    return f"{lo:+.{digits}f} to {hi:+.{digits}f} %"


def within_text(values_pct: Iterable[float]) -> str:
    """``'within 6 %'``: the worst magnitude rounded up to a whole percent (never stronger).

    Parameters
    ----------
    values_pct : iterable of float
        Relative differences [%]; NaN and infinite entries are ignored.

    Returns
    -------
    str
        ``'within N %'`` with ``N >= 1`` the worst magnitude rounded up, or
        ``'not comparable'`` when no entry is finite.
    """
    w = worst_pct(values_pct)
    if not math.isfinite(w):
        return "not comparable"
    return f"within {max(math.ceil(w - 1e-9), 1):d} %"


def reproduced(values_pct: Iterable[float], tol_pct: float = REPRODUCED_PCT) -> bool:
    """True when every finite difference has magnitude at most ``tol_pct`` [%].

    Parameters
    ----------
    values_pct : iterable of float
        Relative differences [%]; NaN and infinite entries are ignored.
    tol_pct : float
        Largest allowed magnitude [%] (default :data:`REPRODUCED_PCT`).

    Returns
    -------
    bool
        False also when no entry is finite.
    """
    w = worst_pct(values_pct)
    return bool(math.isfinite(w) and w <= tol_pct)


def size_word(values_pct: Iterable[float], tol_pct: float = REPRODUCED_PCT,
              words: tuple[str, str] = ("smaller in magnitude", "larger in magnitude")) -> str:
    """How a set of differences compares in size, as a phrase with its range.

    ``'of the printed size (within 6 %)'`` when :func:`reproduced`;
    ``'smaller in magnitude (-29.1 to -23.0 %)'`` or ``'larger in magnitude (...)'`` when every
    difference is beyond ``tol_pct`` on one side; otherwise ``'mixed (...)'``.

    Parameters
    ----------
    values_pct : iterable of float
        Relative differences [%]; NaN and infinite entries are ignored.
    tol_pct : float
        Largest magnitude [%] still called "of the printed size" (default
        :data:`REPRODUCED_PCT`).
    words : tuple of str
        The words for all smaller and all larger (default ``'smaller in magnitude'``,
        ``'larger in magnitude'``; ``('shorter', 'longer')`` for times).

    Returns
    -------
    str
        The phrase, or ``'not comparable'`` when no entry is finite.
    """
    a = _finite(values_pct)
    if not a.size:
        return "not comparable"
    if reproduced(a, tol_pct):
        return f"of the printed size ({within_text(a)})"
    if np.all(a < 0):
        return f"{words[0]} ({pct_range(a)})"
    if np.all(a > 0):
        return f"{words[1]} ({pct_range(a)})"
    return f"mixed, some smaller and some larger ({pct_range(a)})"


def limit_word(values, limit: float, unit: str = "g") -> str:
    """``'below 4 g at every speed'`` or ``'above 4 g at 40 km/h'``-style verdict of peaks.

    Parameters
    ----------
    values : mapping of float to float or None
        Peak value (same unit as ``limit``) by speed [km/h]; ``None`` peaks are never over.
    limit : float
        The limit, in the unit named by ``unit`` (e.g. 4.0 for 4 g); a peak at or above it is
        over the limit.
    unit : str
        Unit printed after the limit (default ``'g'``); text only, no conversion is done.

    Returns
    -------
    str
        ``'below L unit at every speed run'``, ``'at or above L unit at v1, v2 km/h'``, or
        ``'no runs'`` for an empty mapping.
    """
    over = [v for v, x in values.items() if x is not None and x >= limit]
    if not values:
        return "no runs"
    if not over:
        return f"below {limit:g} {unit} at every speed run"
    return (f"at or above {limit:g} {unit} at " +
            ", ".join(f"{speed_text(v)} km/h" for v in sorted(over)))


def speed_text(v_kmh: float) -> str:
    """A speed [km/h] as the book prints it (no trailing zeros).

    Parameters
    ----------
    v_kmh : float
        Speed [km/h].

    Returns
    -------
    str
        The speed formatted with ``'g'`` (e.g. ``'40'``, ``'12.5'``).
    """
    return f"{float(v_kmh):g}"


QUANTITIES = (("min acceleration", "hull_accel_min", "m/s²"),
              ("max acceleration", "hull_accel_max", "m/s²"),
              ("settling time", "settling_time", "s"))


def compare_printed(runs: Sequence[Mapping], printed: Mapping[float, Mapping[str, float]]
                    ) -> pd.DataFrame:
    """Long table of each run's peaks and settling time beside the printed values.

    Parameters
    ----------
    runs : sequence of dict
        Saved run metrics (``speed_kmh`` [km/h], ``hull_accel_min``/``max`` [m/s^2],
        ``settling_time`` [s] and ``contact.lift_off``), sorted by speed.
    printed : mapping of float to mapping of str to float
        The article's values by speed [km/h]: ``{key: value}`` with the keys of ``runs``
        (``hull_accel_min``/``max`` [m/s^2], ``settling_time`` [s]); speeds it does not print
        get no article value.

    Returns
    -------
    pandas.DataFrame
        Indexed by ``speed [km/h]`` and ``quantity``, columns ``article``, ``ours``,
        ``difference [%]`` (:func:`pct_diff`) and ``a wheel lifts off (ours)``.
    """
    rows = []
    for r in runs:
        v = r["speed_kmh"]
        art = printed.get(v, {})
        for q, key, unit in QUANTITIES:
            a = art.get(key)
            rows.append({"speed [km/h]": v, "quantity": f"{q} [{unit}]", "article": a,
                         "ours": r[key], "difference [%]": pct_diff(r[key], a),
                         "a wheel lifts off (ours)": "yes" if r["contact"]["lift_off"] else "no"})
    return pd.DataFrame(rows).set_index(["speed [km/h]", "quantity"])

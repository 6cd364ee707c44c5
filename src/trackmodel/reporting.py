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

from ._tools import field_error
from .censored import Censored, above, below, exact

__all__ = ["REPRODUCED_PCT", "pct_diff", "pct_range", "worst_pct", "within_text",
           "reproduced", "size_word", "limit_word", "compare_printed", "speed_text",
           "diffs_of", "model_gap", "crit_text", "change_range", "steps_along", "holds_word",
           "reproduced_verdict", "safe_word", "interval_text", "claim_verdict", "position_word",
           "kmh_text", "quantity_text", "interval_brackets", "last_doubling_change", "claim_text",
           "uq_key", "table_intervals", "overlap_word", "end_gap_fraction", "interval_pct_range",
           "interval_pcts", "interval_reproduced", "censored_text", "censored_interval_text"]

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
    # rounded first, then + 0.0: a value that rounds to zero prints "+0.0", never "-0.0"
    lo, hi = (round(float(x), digits) + 0.0 for x in (a.min(), a.max()))
    if lo == hi:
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


# -- helpers of the results and uncertainty pages -------------------------------------------
def diffs_of(table: pd.DataFrame, prefix: str) -> pd.Series:
    """The ``difference [%]`` of the rows of a :func:`compare_printed` table whose quantity
    starts with ``prefix`` (e.g. ``'max'``, ``'min'``, ``'settling'``).

    Parameters
    ----------
    table : pandas.DataFrame
        As :func:`compare_printed` returns: index levels ``speed [km/h]`` and ``quantity``, a
        column ``difference [%]``.
    prefix : str
        Start of the quantity label.

    Returns
    -------
    pandas.Series
        The matching differences [%], indexed as ``table``.
    """
    q = table.index.get_level_values("quantity")
    return table["difference [%]"][q.str.startswith(prefix)]


def model_gap(src: Mapping, speeds_mph: Sequence[float]) -> pd.DataFrame:
    """``|AMCP - TOSAN| / |TOSAN|`` [%] for the min and max hull acceleration at each speed.

    Parameters
    ----------
    src : mapping
        ``src[model][mph] = (min, max)`` [m/s^2] for ``model`` in ``'TOSAN'``, ``'AMCP'``.
    speeds_mph : sequence of float
        The speeds [mph], the columns of the result.

    Returns
    -------
    pandas.DataFrame
        Index ``'min [%]'``, ``'max [%]'``; one column ``'<v> mph'`` per speed; values [%].
    """
    gap = {f"{mph:g} mph": {q: abs(pct_diff(src["AMCP"][mph][i], src["TOSAN"][mph][i]))
                            for i, q in enumerate(("min [%]", "max [%]"))}
           for mph in speeds_mph}
    return pd.DataFrame(gap)


def crit_text(c: Mapping, v_max_kmh: float) -> str:
    """``'at 23.6 km/h'`` or ``'nowhere up to 150 km/h'`` for a critical speed.

    Parameters
    ----------
    c : mapping
        :meth:`trackmodel.metrics.CriticalSpeed.to_dict`: ``found`` (bool) and
        ``critical_speed_kmh`` [km/h].
    v_max_kmh : float
        Top of the searched speeds [km/h].

    Returns
    -------
    str
    """
    return (f"at {c['critical_speed_kmh']:.1f} km/h" if c["found"]
            else f"nowhere up to {v_max_kmh:g} km/h")


def change_range(table: pd.DataFrame, col: str, variant: str, ref: str = "linear") -> str:
    """Range of the relative change [%] of a column from model ``ref`` to ``variant``, over the
    speeds of ``table`` (:func:`pct_range` of ``pct_diff(variant, ref)`` per speed).

    Parameters
    ----------
    table : pandas.DataFrame
        Indexed by (speed [km/h], model), with column ``col`` (any unit).
    col : str
        The column compared.
    variant, ref : str
        Model names of the index's second level.

    Returns
    -------
    str
        As :func:`pct_range`, e.g. ``'-52.3 to -6.1 %'``.
    """
    h = table[col]
    return pct_range([pct_diff(h[(v, variant)], h[(v, ref)])
                      for v in h.index.get_level_values(0).unique()])


def steps_along(runs: Sequence[Mapping], key: str) -> np.ndarray:
    """Differences of ``key`` between consecutive runs (sorted by speed), in ``key``'s unit.

    Parameters
    ----------
    runs : sequence of mapping
        Saved run metrics, sorted by speed.
    key : str
        A numeric key of every run.

    Returns
    -------
    numpy.ndarray, shape (len(runs) - 1,)
    """
    return np.diff([r[key] for r in runs])


def holds_word(flag: bool) -> str:
    """``'holds'`` or ``'does **not** hold'``.

    Parameters
    ----------
    flag : bool
        Whether the check holds.

    Returns
    -------
    str
    """
    return "holds" if flag else "does **not** hold"


def reproduced_verdict(values_pct: Iterable[float], what: str) -> str:
    """``'yes, within N %, by <what>'`` or ``'**no** by <what>'`` (:func:`reproduced`).

    Parameters
    ----------
    values_pct : iterable of float
        Relative differences [%].
    what : str
        Who reproduces it (e.g. ``'the sourced set'``).

    Returns
    -------
    str
    """
    return (f"yes, {within_text(values_pct)}, by {what}" if reproduced(values_pct)
            else f"**no** by {what}")


def safe_word(v_crit: float | None, claim_kmh: float) -> str:
    """Is the claimed safe speed below the speed at which 3.2 g is reached?

    Parameters
    ----------
    v_crit : float or None
        The critical speed [km/h]; None or NaN: the limit is never reached.
    claim_kmh : float
        The claimed safe speed [km/h] (the article's 25 km/h).

    Returns
    -------
    str
        ``'supported (22.1 km/h)'``, ``'contradicted (22.1 km/h)'`` or
        ``'supported (3.2 g never reached)'``.
    """
    if v_crit is None or not np.isfinite(v_crit):
        return "supported (3.2 g never reached)"
    return ("supported" if v_crit >= claim_kmh else "contradicted") + f" ({v_crit:.1f} km/h)"


def _num(x) -> float:
    """None (a JSON null: not reached) -> +inf; otherwise float."""
    return math.inf if x is None else float(x)


def interval_text(q: Mapping, unit: str = "km/h") -> str:
    """``'between 19.3 and 26.1 km/h'`` or ``'from 19.3 km/h to beyond the searched speeds'``.

    Parameters
    ----------
    q : mapping
        ``q5``, ``q95`` in ``unit`` (None or inf: not reached on the searched grid).
    unit : str
        Unit printed (text only).

    Returns
    -------
    str
    """
    if not math.isfinite(_num(q["q95"])):
        return f"from {q['q5']:.1f} {unit} to beyond the searched speeds"
    return f"between {q['q5']:.1f} and {q['q95']:.1f} {unit}"


def claim_verdict(q5, q95, claim: float) -> str:
    """A claim "``claim`` is at or below the critical speed" judged over an interval.

    ``'supported'`` when the whole interval is at or above ``claim``, ``'contradicted'`` when
    the whole interval is below it, otherwise ``'undecided'`` (it depends on the unknowns).

    Parameters
    ----------
    q5, q95 : float or None
        The interval's ends [km/h] (None or inf: beyond the searched speeds).
    claim : float
        The claimed safe speed [km/h].

    Returns
    -------
    str
        ``'supported'``, ``'contradicted'`` or ``'undecided'``.
    """
    lo, hi = _num(q5), _num(q95)
    if lo >= claim:
        return "supported"
    if hi < claim:
        return "contradicted"
    return "undecided"


def position_word(x: float, lo: float, hi: float) -> str:
    """``'inside'``, ``'below'`` or ``'above'`` the interval ``[lo, hi]``.

    Parameters
    ----------
    x : float
        The value (any unit).
    lo, hi : float
        The interval's ends, same unit (``hi`` may be inf).

    Returns
    -------
    str
    """
    return "inside" if lo <= x <= hi else ("below" if x < lo else "above")


def kmh_text(v: float, top_kmh: float) -> str:
    """``'23.6 km/h'``, or ``'above 60 km/h'`` for a speed not reached below ``top_kmh``.

    Parameters
    ----------
    v : float or None
        Speed [km/h]; None, NaN or inf: not reached on the grid.
    top_kmh : float
        Top of the searched grid [km/h].

    Returns
    -------
    str
    """
    v = math.nan if v is None else float(v)
    return f"{v:.1f} km/h" if np.isfinite(v) else f"above {top_kmh:g} km/h"


def quantity_text(key: str, v, top_kmh: float, g: float = 9.80665) -> str:
    """A quantity of the uncertainty study as the book prints it.

    Parameters
    ----------
    key : str
        Quantity name; one ending in ``kmh`` is a speed [km/h], any other a hull acceleration
        [m/s^2].
    v : float or None
        The value (None, NaN or inf: not reached on the grid).
    top_kmh : float
        Top of the searched speed grid [km/h].
    g : float
        Standard gravity [m/s^2] for the value in g (default 9.80665).

    Returns
    -------
    str
        ``'23.6'`` (speeds, km/h implied), ``'above 60'``, ``'35.61 (+3.63 g)'``
        (accelerations), or ``'-'`` for a missing acceleration.
    """
    v = math.nan if v is None else float(v)
    if not np.isfinite(v):
        return f"above {top_kmh:g}" if "kmh" in key else "-"
    return f"{v:.1f}" if "kmh" in key else f"{v:.2f} ({v / g:+.2f} g)"


def interval_brackets(q: Mapping | None, digits: int = 2, unit: str = "") -> str:
    """``'[19.3, 26.1]'`` or ``'[19.3, beyond]'``: a 5-95 % interval beside a value.

    Parameters
    ----------
    q : mapping or None
        ``q5``, ``q95`` (None or inf: beyond the searched speeds); None gives ``''``.
    digits : int
        Decimals (default 2).
    unit : str
        Appended after a space when given (text only).

    Returns
    -------
    str
    """
    if q is None:
        return ""
    ends = []
    for k in ("q5", "q95"):
        x = _num(q[k])
        ends.append(f"{x:.{digits}f}" if math.isfinite(x) else "beyond")
    return f"[{ends[0]}, {ends[1]}]" + (f" {unit}" if unit else "")


def last_doubling_change(conv: pd.DataFrame) -> float:
    """Largest move of the 5 % or 95 % quantile over the last step of a convergence table, as a
    fraction of the interval's width at the largest sample (NaN-ignoring).

    Parameters
    ----------
    conv : pandas.DataFrame
        As :func:`trackmodel.uncertainty.convergence`: ``quantity``, ``n_samples``, ``q5``,
        ``q95``, in increasing ``n_samples`` per quantity (any unit, one per quantity).

    Returns
    -------
    float
        ``max |q(last) - q(second last)| / (q95 - q5)(last)`` over the quantities and both
        quantiles [-]; NaN if no quantity has finite values.
    """
    out = []
    for _, d in conv.groupby("quantity", sort=False):
        # an end beyond the grid is inf at both sizes: inf - inf and inf / inf are NaN, and a
        # NaN change is skipped, as pandas' max does
        with np.errstate(invalid="ignore"):
            width = d.q95.iloc[-1] - d.q5.iloc[-1]
            ch = pd.Series([abs(d.q5.iloc[-1] - d.q5.iloc[-2]),
                            abs(d.q95.iloc[-1] - d.q95.iloc[-2])]).max()
            out.append(np.float64(ch) / width)
    a = np.asarray(out, float)
    a = a[np.isfinite(a)]
    return float(a.max()) if a.size else math.nan


def claim_text(v_crit: float | None, q: Mapping | None, claim_kmh: float,
               over: str = "over the priors") -> str:
    """The claim "``claim_kmh`` is safe" judged by a single value and, if given, an interval.

    The word is never stronger than the interval: ``'contradicted'`` or ``'supported'`` for
    the unknowns as a whole only when the whole interval says so (:func:`claim_verdict`).

    Parameters
    ----------
    v_crit : float or None
        The single sourced set's critical speed [km/h] (None or NaN: never reached).
    q : mapping or None
        ``q5``, ``q95`` [km/h] of the critical speed (None or inf ends: beyond the searched
        speeds); None: no interval computed.
    claim_kmh : float
        The claimed safe speed [km/h].
    over : str
        What the interval is over (text, default ``'over the priors'``).

    Returns
    -------
    str
        E.g. ``'contradicted for the single sourced set (21.9 km/h), and over the priors
        undecided (5-95 %: between 19.3 and 26.1 km/h)'``; without ``q``: ``'contradicted for
        the single sourced set (21.9 km/h)'``.
    """
    single = safe_word(v_crit, claim_kmh)
    word, _, rest = single.partition(" ")
    out = f"{word} for the single sourced set {rest}"
    if q is None:
        return out
    return (out + f", and {over} {claim_verdict(q['q5'], q['q95'], claim_kmh)} (5-95 %: "
            f"{interval_text(q)})")


def uq_key(quantity: str, speed_kmh: float) -> str | None:
    """The uncertainty study's column of a :func:`compare_printed` row, or None.

    Parameters
    ----------
    quantity : str
        A row label of :func:`compare_printed` (``'min acceleration [m/s²]'``, ...).
    speed_kmh : float
        The row's speed [km/h].

    Returns
    -------
    str or None
        ``'hull_accel_min_v25'`` / ``'hull_accel_max_v25'`` for the acceleration rows
        (a decimal point written ``p``), None for the others (settling time).
    """
    for q, key, _ in QUANTITIES[:2]:
        if quantity.startswith(q):
            return f"{key}_v{speed_text(speed_kmh).replace('.', 'p')}"
    return None


def table_intervals(table: pd.DataFrame, quantiles: Mapping, digits: int = 2) -> list[str]:
    """The 5-95 % interval of each row of a :func:`compare_printed` table, as text.

    Parameters
    ----------
    table : pandas.DataFrame
        Index levels ``speed [km/h]`` and ``quantity``.
    quantiles : mapping
        The uncertainty run's ``quantiles``: key (:func:`uq_key`) -> ``{'q5', 'q95', ...}``
        in the quantity's unit ([m/s^2]).
    digits : int
        Decimals (default 2).

    Returns
    -------
    list of str
        :func:`interval_brackets` per row; ``''`` where the study has no such quantity.
    """
    out = []
    for v, q in table.index:
        k = uq_key(q, v)
        out.append(interval_brackets(quantiles.get(k), digits) if k else "")
    return out


def interval_pct_range(table: pd.DataFrame, quantiles: Mapping, prefix: str) -> str:
    """Range of the differences [%] from the printed values of the 5 % and 95 % quantiles of
    the rows whose quantity starts with ``prefix`` (:func:`pct_range` of both ends).

    Parameters
    ----------
    table : pandas.DataFrame
        A :func:`compare_printed` table (column ``article`` in the quantity's unit).
    quantiles : mapping
        As in :func:`table_intervals` ([m/s^2]).
    prefix : str
        ``'min'`` or ``'max'``.

    Returns
    -------
    str
        E.g. ``'-29.4 to +12.1 %'``; ``'no comparable values'`` without any.
    """
    return pct_range(interval_pcts(table, quantiles, prefix))


def interval_pcts(table: pd.DataFrame, quantiles: Mapping, prefix: str) -> list[float]:
    """The differences [%] from the printed values of the 5 % and 95 % quantiles, two per row
    whose quantity starts with ``prefix`` (the extremes of the interval's differences, since a
    difference is monotonic in the value).

    Parameters
    ----------
    table, quantiles, prefix
        As in :func:`interval_pct_range`.

    Returns
    -------
    list of float
        ``pct_diff(q5, article)``, ``pct_diff(q95, article)`` per matching row [%] (NaN for a
        missing article value; rows without a quantity in the study are skipped).
    """
    vals = []
    for (v, q), art in zip(table.index, table["article"]):
        k = uq_key(q, v)
        if q.startswith(prefix) and k in quantiles:
            vals += [pct_diff(_num(quantiles[k][e]), art) for e in ("q5", "q95")]
    return vals


def interval_reproduced(table: pd.DataFrame, quantiles: Mapping, prefix: str,
                        tol_pct: float = REPRODUCED_PCT) -> str:
    """Is a row of printed values reproduced over the 5-95 % intervals of the unknowns?

    Per speed, the interval's differences from the printed value run from
    ``pct_diff(q5, article)`` to ``pct_diff(q95, article)`` (:func:`interval_pcts`).

    Parameters
    ----------
    table, quantiles, prefix
        As in :func:`interval_pct_range`.
    tol_pct : float
        Largest magnitude [%] called reproduced (default :data:`REPRODUCED_PCT`).

    Returns
    -------
    str
        ``'yes'`` when every end at every speed is within ``tol_pct`` (the whole intervals
        reproduce the row); ``'no'`` when at some speed the whole interval is beyond
        ``tol_pct`` on one side (no draw in it reproduces that value); otherwise
        ``'depends'``; ``'not comparable'`` without any finite pair.
    """
    v = np.asarray(interval_pcts(table, quantiles, prefix), float).reshape(-1, 2)
    v = v[np.all(np.isfinite(v), axis=1)]
    if not v.size:
        return "not comparable"
    lo, hi = v.min(axis=1), v.max(axis=1)
    if np.all(np.maximum(np.abs(lo), np.abs(hi)) <= tol_pct):
        return "yes"
    if np.any((lo > tol_pct) | (hi < -tol_pct)):
        return "no"
    return "depends"


def overlap_word(a: Mapping, b: Mapping) -> str:
    """``'apart'`` where two 5-95 % intervals share no value, else ``'overlap'``.

    Parameters
    ----------
    a, b : mapping
        Intervals with keys ``'q5'`` and ``'q95'`` (the same unit).

    Returns
    -------
    str
        ``'apart'`` or ``'overlap'`` (touching ends overlap).
    """
    return "apart" if (a["q95"] < b["q5"] or a["q5"] > b["q95"]) else "overlap"


def end_gap_fraction(a: Mapping, b: Mapping) -> float:
    """Largest gap between the ends of interval ``a`` and those of ``b``, over ``b``'s width.

    Parameters
    ----------
    a, b : mapping
        Intervals with keys ``'q5'`` and ``'q95'`` (the same unit); ``b`` is the reference.

    Returns
    -------
    float
        ``max(|a.q5 - b.q5|, |a.q95 - b.q95|) / (b.q95 - b.q5)`` [-], over the ends finite in
        both (an end beyond a search grid is NaN or infinite and left out); NaN if no end is
        left or ``b`` has no finite width.
    """
    g = [abs(a[e] - b[e]) for e in ("q5", "q95") if np.isfinite(a[e]) and np.isfinite(b[e])]
    if not (g and np.isfinite(b["q5"]) and np.isfinite(b["q95"])):
        return float("nan")
    return max(g) / (b["q95"] - b["q5"])


# ---- censored values (trackmodel.censored) -----------------------------------------------------

def censored_text(c, unit: str = "km/h", digits: int = 1, what: str = "speed searched") -> str:
    """A censored value as the book prints it.

    Parameters
    ----------
    c : trackmodel.censored.Censored
        The value, already in the unit printed (e.g. ``c.scaled(3.6)`` for km/h).
    unit : str
        Unit printed after the number (text only).
    digits : int
        Decimals (default 1).
    what : str
        What the bound is the end of, for the lower bound's note (default ``'speed searched'``).

    Returns
    -------
    str
        ``'23.6 km/h'``; ``'not reached up to 150 km/h'``; ``'at or below 0.5 km/h (the lowest
        speed searched)'``.
    """
    u = f" {unit}" if unit else ""
    if c.flag == "exact":
        return f"{c.value:.{digits}f}{u}"
    b = f"{c.bound:.{digits}f}".rstrip("0").rstrip(".") if digits else f"{c.bound:.0f}"
    if c.flag == "above":
        return f"not reached up to {b}{u}"
    return f"at or below {b}{u} (the lowest {what})"


def censored_interval_text(qs: Mapping, unit: str = "km/h", digits: int = 1,
                           lo: float = 0.05, hi: float = 0.95) -> str:
    """A 5-95 % interval over draws some of which are censored, with the censored counts.

    Parameters
    ----------
    qs : mapping
        The result of :func:`trackmodel.censored.quantiles`, in the unit printed.
    unit : str
        Unit printed (text only).
    digits : int
        Decimals (default 1).
    lo, hi : float
        The quantile levels of the interval's ends (default 0.05 and 0.95).

    Returns
    -------
    str
        e.g. ``'between 19.3 and 26.1 km/h (5-95 %)'``, ``'from 19.3 km/h to not reached up to
        60 km/h (5-95 %; 12 of 100 draws not reached up to 60 km/h)'``, ``'at or below 1 km/h
        (the lowest speed searched) in at least 95 % of the draws (83 of 100 ...)'``.
    """
    a, b = qs["quantiles"][lo], qs["quantiles"][hi]
    n = qs["n"]
    pct = f"{100 * lo:g}-{100 * hi:g} %"
    notes = []
    if qs["n_below"]:
        notes.append(f"{qs['n_below']} of {n} draws {censored_text(below(qs['below_bound']), unit, digits)}")
    if qs["n_above"]:
        notes.append(f"{qs['n_above']} of {n} draws {censored_text(above(qs['above_bound']), unit, digits)}")
    tail = f" ({pct}" + ("; " + "; ".join(notes) if notes else "") + ")"
    if a.flag == b.flag == "below":
        return f"{censored_text(b, unit, digits)} in at least {100 * hi:g} % of the draws" + tail
    if a.flag == b.flag == "above":
        return f"{censored_text(a, unit, digits)} in at least {100 * (1 - lo):g} % of the draws" + tail
    if a.flag == b.flag == "exact":
        return f"between {a.value:.{digits}f} and {b.value:.{digits}f} {unit}".rstrip() + tail
    return f"from {censored_text(a, unit, digits)} to {censored_text(b, unit, digits)}" + tail



# ---- vehicle ride words (ride quality) ----
# The sentences of the ride-quality page about the vehicle and its runs: modal frequencies,
# the driver's seat, how the driver's peak compares with the centroid's, the hill against the
# terrain, and the censored speed limits (trackmodel.censored), each computed from the build.

__all__ += ["origin_text", "key_origin_text", "ride_modes_text", "band_text",
            "hop_weighting_text", "seat_text", "times_text", "driver_peak_text",
            "vdv_ratio_text", "lift_off_runs_text", "shaded_text", "road_limits_text"]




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
        shown.'``
    """
    off = {n: c for n, c in lift.items() if c.flag != "above"}
    on = [n for n, c in lift.items() if c.flag == "above"]
    if not off:
        top = censored_text(next(iter(lift.values())), unit)
        return (f"No wheel lifts off on the {' or the '.join(lift)} ({top}): the linear model "
                "holds at every speed shown.")
    parts = [("from " if c.flag == "exact" else "") + f"{censored_text(c, unit)} on the {n}"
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


# ---- validity and contact words ----------------------------------------------------------------

def onset_text(c, event: str = "a wheel lifts", none_event: str = "no wheel lifts",
               unit: str = "km/h", digits: int = 2) -> str:
    """The onset of a failure found by a speed search, as a clause.

    Parameters
    ----------
    c : trackmodel.censored.Censored
        The onset speed, in the unit printed (e.g. ``lim.outcome().scaled(3.6)`` for km/h).
    event : str
        What starts at the onset (``'a wheel lifts'``).
    none_event : str
        The same, negated (``'no wheel lifts'``), for an onset not reached.
    unit : str
        Unit printed (text only).
    digits : int
        Decimals of an exact onset (default 2).

    Returns
    -------
    str
        ``'a wheel lifts from 1.06 km/h on'``; ``'no wheel lifts up to 100 km/h'``; ``'a wheel
        lifts already at the lowest speed searched: the onset is at or below 0.5 km/h (the lowest
        speed searched)'``.
    """
    u = f" {unit}" if unit else ""
    if c.flag == "exact":
        return f"{event} from {c.value:.{digits}f}{u} on"
    if c.flag == "above":
        return f"{none_event} up to {censored_text(c, unit, digits)[len('not reached up to '):]}"
    return (f"{event} already at the lowest speed searched: the onset is "
            f"{censored_text(c, unit, digits)}")


def article_speeds_text(c, lo: float = 10.0, hi: float = 40.0, road: str = "hill",
                        unit: str = "km/h") -> str:
    """Which of the article's speeds lie beyond a lift-off onset (where the model fails).

    Parameters
    ----------
    c : trackmodel.censored.Censored
        The lift-off onset, in ``unit``.
    lo, hi : float
        The article's lowest and highest speed on that road, in ``unit`` (default 10-40).
    road : str
        The road's name (text only).
    unit : str
        Unit printed (text only).

    Returns
    -------
    str
        ``'every hill speed of the article (10-40 km/h) lies above the onset, outside the linear
        model's validity'`` (onset at or below ``lo``); ``'the article's hill speeds from 25 km/h
        on (of 10-40 km/h) lie outside ...'`` (onset between); ``'no hill speed of the article
        (10-40 km/h) reaches the onset'`` (onset above ``hi``, or not reached beyond it); with an
        onset not reached up to a bound below ``hi``, what is known up to that bound.
    """
    rng = f"{lo:g}-{hi:g} {unit}"
    x = c.bound_or_value
    if c.flag == "below" or (c.flag == "exact" and x <= lo):
        return (f"every {road} speed of the article ({rng}) lies above the onset, outside the "
                "linear model's validity")
    if c.flag == "exact" and x <= hi:
        return (f"the article's {road} speeds above {x:.1f} {unit} (of {rng}) lie outside the "
                "linear model's validity, the lower ones inside")
    if c.flag == "exact" or x >= hi:
        return f"no {road} speed of the article ({rng}) reaches the onset"
    return (f"no {road} speed of the article up to {x:g} {unit} reaches the onset; above that "
            "the search did not look")


def onset_span_text(outcomes: Mapping[str, Sequence], unit: str = "km/h", digits: int = 3) -> str:
    """How far halving and doubling each parameter moves a searched onset.

    A parameter moves the onset by the spread of its exact values only when all are exact; a
    censored value (at a search floor or not reached) makes the spread a bound, said as such.
    The words "largest" and "smallest" are used only among parameters whose spread is measured,
    and only where at least two are.

    Parameters
    ----------
    outcomes : mapping of str to sequence of Censored
        Parameter name -> the onset at each factor, in ``unit``.
    unit : str
        Unit printed (text only).
    digits : int
        Decimals (default 3).

    Returns
    -------
    str
        A sentence, e.g. ``'Halving and doubling moves the onset by 0.850 km/h for `J_o` (from
        0.759 to 1.609 km/h), the largest of the measured spreads, ...'``.
    """
    exact_span, other = {}, []
    for name, cs in outcomes.items():
        cs = list(cs)
        if all(c.flag == "exact" for c in cs):
            vals = [c.value for c in cs]
            exact_span[name] = (max(vals) - min(vals), min(vals), max(vals))
        else:
            flags = {c.flag for c in cs}
            if len(flags) == 1 and len({c.bound for c in cs}) == 1:
                other.append(f"`{name}` leaves it {censored_text(cs[0], unit, digits)} at every "
                             "factor")
            else:
                lo_c = min(cs, key=lambda c: c.number)
                hi_c = max(cs, key=lambda c: c.number)
                other.append(f"`{name}` moves it from {censored_text(lo_c, unit, digits)} to "
                             f"{censored_text(hi_c, unit, digits)} (a bound, not a measured "
                             "spread)")
    parts = []
    if exact_span:
        ranked = sorted(exact_span, key=lambda n: exact_span[n][0], reverse=True)
        for k, n in enumerate(ranked):
            s, a, b = exact_span[n]
            tag = ""
            if len(ranked) >= 2 and k == 0:
                tag = ", the largest of the measured spreads"
            elif len(ranked) >= 2 and k == len(ranked) - 1:
                tag = ", the smallest"
            parts.append(f"by {s:.{digits}f} {unit} for `{n}` (from {a:.{digits}f} to "
                         f"{b:.{digits}f} {unit}){tag}")
    text = ""
    if parts:
        text = "Halving and doubling moves the onset " + "; ".join(parts) + "."
    if len(other) > 1 and not parts and len({o.split("` ", 1)[1] for o in other}) == 1:
        names = [o.split("`")[1] for o in other]
        return (f"Halving or doubling any of {', '.join(f'`{n}`' for n in names)} "
                + other[0].split("` ", 1)[1] + ".")
    if other:
        text += (" " if text else "Halving and doubling: ") + "; ".join(other) + "."
    return text or "No parameter was varied."


def unloading_text(station: int, static_N: float, quasi_static_N: float, total_N: float,
                   preload_N: float) -> str:
    """The unloading of the most tensile station split into its quasi-static and dynamic parts.

    States what the numbers show and no cause: the force the station would carry at rest in
    the same position on the road (the geometry alone), what the motion adds, and the spring's
    static preload separately.

    Parameters
    ----------
    station : int
        The station (1-5).
    static_N : float
        Its static track load [N].
    quasi_static_N : float
        Its track force at rest in the same position [N].
    total_N : float
        Its track force in the crossing [N].
    preload_N : float
        The static force of its suspension spring [N].

    Returns
    -------
    str
        One or two sentences, forces in kN to two decimals.
    """
    def kn(x):
        return f"{x / 1e3:.2f} kN" if abs(x) >= 50 else f"{x:.1f} N"
    dyn = total_N - quasi_static_N
    if quasi_static_N < 0:
        geo = (f"at rest in the same position on the road station {station} would already pull "
               f"on the ground ({kn(quasi_static_N)} of a static load of {kn(static_N)}): the "
               "road's geometry alone lifts this wheel")
    elif quasi_static_N < static_N:
        geo = (f"at rest in the same position on the road station {station} would carry "
               f"{kn(quasi_static_N)} of its static load of {kn(static_N)} (the geometry alone "
               f"unloads it by {kn(static_N - quasi_static_N)})")
    else:
        geo = (f"at rest in the same position on the road station {station} would carry "
               f"{kn(quasi_static_N)}, more than its static load of {kn(static_N)}")
    dyn_txt = (f"the motion changes the force by {'+' if dyn >= 0 else '-'}{kn(abs(dyn))}, to "
               f"{kn(total_N)}")
    return (geo[0].upper() + geo[1:] + "; " + dyn_txt + ". The static load it starts from is "
            f"the suspension spring's static preload, {kn(preload_N)}, plus the wheel's weight, "
            f"{kn(static_N - preload_N)}: a load the wheel carries at rest, stated apart from "
            "the parts that unload it.")


def bump_stop_text(travel_m: Sequence[float] | None, stiffness_Npm: Sequence[float] | None,
                   note: str | None, set_name: str, default_m: float | None = None) -> str:
    """The bump stop of a parameter set and where its values come from.

    Parameters
    ----------
    travel_m : sequence of float or None
        Jounce travel to the stop per station [m]; None if the set defines no bump stop.
    stiffness_Npm : sequence of float or None
        The stop's stiffness per station [N/m]; None with ``travel_m``.
    note : str or None
        The set's own source note for the travel (None or empty: no note).
    set_name : str
        The set's name.
    default_m : float, optional
        The travel the validity check uses for a set without a stop [m].

    Returns
    -------
    str
        e.g. ``'The set `reference` puts the bump stop at 0.20 m of jounce above the static
        position at every station (stiffness 1.1 MN/m). Its source note: "..."'``.
    """
    if travel_m is None:
        d = f" The validity check assumes {default_m:.2f} m." if default_m is not None else ""
        return f"The set `{set_name}` defines no bump stop (the contact model has none).{d}"
    tr = [float(x) for x in travel_m]
    ks = [float(x) for x in stiffness_Npm] if stiffness_Npm is not None else []
    same = len(set(tr)) == 1
    txt = (f"The set `{set_name}` puts the bump stop at "
           + (f"{tr[0]:.2f} m" if same else ", ".join(f"{v:.2f}" for v in tr) + " m")
           + " of jounce above the static position"
           + (" at every station" if same else " at stations 1-5"))
    if ks:
        txt += (f" (stiffness {ks[0] / 1e6:.3g} MN/m" if len(set(ks)) == 1 else
                " (stiffness " + ", ".join(f"{v / 1e6:.3g}" for v in ks) + " MN/m") + ")"
    txt += "."
    if note:
        return txt + f" Its source note: \"{note.strip()}\""
    return txt + " The set gives no source for it."


def offaxis_text(speeds_kmh: Sequence[float], values: Sequence[float], y_min: float,
                 what: str, digits: int = 1) -> str:
    """A sentence naming the lowest value of a curve that runs below a plot's axis.

    Parameters
    ----------
    speeds_kmh : sequence of float
        Abscissae [km/h].
    values : sequence of float
        The curve.
    y_min : float
        The axis' lower limit, in the unit of ``values``.
    what : str
        The curve's name, starting the sentence (``"The hill's curve"``).
    digits : int
        Decimals of the value (default 1).

    Returns
    -------
    str
        ``"The hill's curve continues down to -13.3 at 60 km/h, off the axis."``, or ``''``
        when the curve stays on the axis.
    """
    v = np.asarray(values, float)
    j = int(np.argmin(v))
    if v[j] >= y_min:
        return ""
    return (f"{what} continues down to {v[j]:.{digits}f} at {float(speeds_kmh[j]):.0f} km/h, "
            "off the axis.")


def tensile_text(lift: bool, speed_kmh: float) -> str:
    """Whether the linear model's track forces turn tensile in one crossing.

    Parameters
    ----------
    lift : bool
        Some station's total track force goes below zero.
    speed_kmh : float
        The crossing's speed [km/h].

    Returns
    -------
    str
        ``'At 10 km/h the track forces of the hill already turn tensile.'`` or ``'At 10 km/h
        every track force of the hill stays compressive.'``.
    """
    if lift:
        return f"At {speed_kmh:g} km/h the track forces of the hill already turn tensile."
    return f"At {speed_kmh:g} km/h every track force of the hill stays compressive."


def critical_pair_text(limit_g: float, contact, linear, envelope=None, unit: str = "km/h",
                       digits: int = 1, equal_pct: float = 0.01) -> str:
    """The critical speeds of the contact and the linear model at one limit, compared.

    Parameters
    ----------
    limit_g : float
        The limit [g].
    contact, linear : trackmodel.censored.Censored
        The contact and the linear model's critical speed, in ``unit``.
    envelope : Censored, optional
        The contact model's on the wheel envelope.
    unit : str
        Unit printed.
    digits : int
        Decimals (default 1).
    equal_pct : float
        Largest relative difference [%] called the same.

    Returns
    -------
    str
        e.g. ``'at 3.2 g the critical speed is 23.6 km/h with both models (equal to 0.01 %)'``,
        ``'... 21.0 km/h with the contact model, 2.3 % below the linear one's 21.5 km/h'``,
        ``'... not reached up to 100 km/h with the contact model, while the linear one reaches
        it at 40.0 km/h'``.
    """
    c, li = contact, linear
    head = f"at {limit_g:g} g the critical speed is "
    if c.flag == li.flag == "exact":
        d = pct_diff(c.value, li.value)
        if abs(d) < equal_pct:
            txt = (head + f"{c.value:.{digits}f} {unit} with both models (equal to "
                   f"{equal_pct:g} %)")
        else:
            txt = (head + f"{c.value:.{digits}f} {unit} with the contact model, {abs(d):.2g} % "
                   f"{'above' if d > 0 else 'below'} the linear one's {li.value:.{digits}f} {unit}")
    elif c == li:
        txt = head + f"{censored_text(c, unit, digits)} with both models"
    else:
        txt = (head + f"{censored_text(c, unit, digits)} with the contact model and "
               f"{censored_text(li, unit, digits)} with the linear one")
    if envelope is not None:
        txt += f"; on the wheel envelope, {censored_text(envelope, unit, digits)}"
    return txt


def count_text(n: int, total: int, what: str) -> str:
    """``'at 3 of the 4 speeds'``, ``'at every one of the 4 speeds'``, ``'at none of the 4
    speeds'``.

    Parameters
    ----------
    n, total : int
        Count and number of cases.
    what : str
        The cases' plural name (``'speeds'``).

    Returns
    -------
    str
    """
    if n == total:
        return f"at every one of the {total} {what}"
    if n == 0:
        return f"at none of the {total} {what}"
    return f"at {n} of the {total} {what}"


def rest_text(min_force_N: float, station: int) -> str:
    """What the road does to the vehicle at rest: the zero-speed limit of lift-off.

    Parameters
    ----------
    min_force_N : float
        The smallest track force over every position of the vehicle at rest on the road [N]
        (:func:`trackmodel.validity.quasi_static_track_force`).
    station : int
        The station where it occurs (1-5).

    Returns
    -------
    str
        ``'Even at rest on the block a wheel would pull on the ground (station 1: -10.41 kN at
        its worst position), so a wheel lifts at any speed however low: the search's lowest
        speed is a floor, not a resolution limit.'`` or ``'At rest every wheel keeps at least
        1.20 kN on the block (station 1), so the lift-off comes from the motion.'``.
    """
    if min_force_N < 0:
        return (f"Even at rest on the block a wheel would pull on the ground (station {station}: "
                f"{min_force_N / 1e3:.2f} kN at its worst position), so a wheel lifts at any speed "
                "however low: the search's lowest speed is a floor, not a resolution limit.")
    return (f"At rest every wheel keeps at least {min_force_N / 1e3:.2f} kN on the block (station "
            f"{station}), so the lift-off needs the motion.")


def set_stops_text(set_name: str, has_bump_stop: bool) -> str:
    """The parameter set a page runs, and whether it has bump stops.

    Parameters
    ----------
    set_name : str
        The set's name.
    has_bump_stop : bool
        The set defines ``bump_travel`` and ``bump_stiffness``.

    Returns
    -------
    str
        ``'the set `reference` and its bump stops'`` or ``'the set `x`, which has no bump
        stop'``.
    """
    if has_bump_stop:
        return f"the set `{set_name}` and its bump stops"
    return f"the set `{set_name}`, which has no bump stop"


def contact_effects_text(shallower: int, before: int, longer: int, n: int) -> str:
    """What the contact model changes against the linear one over ``n`` speeds, counted.

    Parameters
    ----------
    shallower : int
        Speeds at which the contact model's minimum (largest downward acceleration) is smaller
        in magnitude.
    before : int
        Speeds at which the contact model's upward peak comes before its first switch.
    longer : int
        Speeds at which its settling time is longer.
    n : int
        Number of speeds.

    Returns
    -------
    str
        Three sentences; the reason for the first two is given only where the count is not 0.
    """
    a = ("The largest downward acceleration (the minimum) is smaller in magnitude with the "
         f"contact model {count_text(shallower, n, 'speeds')}"
         + (": a wheel that leaves the ground cannot pull the hull down." if shallower else "."))
    b = (f" The upward peak comes before the first switch {count_text(before, n, 'speeds')}"
         + (": until the first switch every wheel is on the ground and the two models are the "
            "same model." if before else "."))
    c = f" The settling time is longer with the contact model {count_text(longer, n, 'speeds')}."
    return a + b + c


def amcp_vehicle_text(build_name: str, article: bool) -> str:
    """Which vehicle the AMCP page runs, and why.

    Parameters
    ----------
    build_name : str
        The build's parameter set.
    article : bool
        The build's set is the article's vehicle (the reference set).

    Returns
    -------
    str
        For the article's vehicle: the identified set on its fitted hill, with Table 3; for
        another: that set against its AMCP-style model on the book's hill, without the
        article's verdicts.
    """
    if article:
        return (f"this build's set, `{build_name}`, is the article's vehicle, so the page runs the "
                "**identified** set (fitted to the article's Table 1, see the {ref}"
                "`identification page <identification-page>`) on the hill geometry it was fitted "
                "with ($\\beta = 45^\\circ$), and the reference set beside it for Table 3.")
    return (f"this build's set, `{build_name}`, is not the article's vehicle, so the page runs "
            "the AMCP-style model **of that set** against ours (TOSAN) on the book's hill: the "
            "check a user of this vehicle can make. The article's Table 3 belongs to its own "
            "vehicle: its printed values and verdicts are not shown for this set; the sections "
            "on the article's printed table and numerics stay with the article's vehicle and "
            "say so.")


PEAK_RESOLUTION_PCT = 2e-3
"""Gap of two peaks [%] below which the AMCP page calls it the peak search's resolution (the
peaks are interpolated between 1 ms grid points; about 1e-3 %)."""


def amcp_layout_text(symmetric: bool, peak_gap_pct: float, history_gap: float,
                     pitch_gap_pct: float, theta_max_rad: float) -> str:
    """How closely the AMCP-style model follows TOSAN, and the two candidate reasons.

    Parameters
    ----------
    symmetric : bool
        Stations symmetric about the centroid with equal springs.
    peak_gap_pct : float
        Largest gap of the hull acceleration extrema [%].
    history_gap : float
        Largest gap of the hull acceleration histories over TOSAN's peak [-].
    pitch_gap_pct : float
        Largest gap of the pitch outputs' extrema [%].
    theta_max_rad : float
        Largest pitch angle [rad].

    Returns
    -------
    str
    """
    hist = (f"the time histories agree to {history_gap:.1e} of the peak, the integration "
            "tolerance" if history_gap < 1e-7 else
            f"the time histories differ by up to {history_gap:.1e} of the peak")
    agree = (f"agree to within {peak_gap_pct:.1e} % (the resolution of the peak search "
             f"between grid points; {hist})" if peak_gap_pct <= PEAK_RESOLUTION_PCT else
             f"differ by up to {peak_gap_pct:.1e} % ({hist})")
    head = (f"With the gravity handled correctly the hull acceleration peaks of the two models "
            f"{agree}, and the pitch outputs by {pitch_gap_pct:.2g} % at most. ")
    size = (f"the largest pitch angle here is {theta_max_rad:.3f} rad, and the exact geometry "
            "differs from the linear one by terms of relative order theta^2/2 = "
            f"{100 * theta_max_rad ** 2 / 2:.2g} %")
    if symmetric:
        return head + ("Two explanations are possible. The layout: the stations of this set are "
                       "symmetric about the centroid with equal springs, so the bounce equations "
                       "close on symmetric station pairs (the exact geometry enters the five "
                       "springs through the sine of the pitch angle with lever arms that sum to "
                       f"zero). The size of the motion: {size}. The test between them: the same "
                       "comparison with the centroid moved 0.25 m back, which breaks the "
                       "symmetry:")
    return head + ("The stations of this set are not symmetric about the centroid with equal "
                   "springs, so the exact geometry can act on the bounce; how much depends on "
                   f"the size of the motion: {size}. The same comparison with the centroid moved "
                   "0.25 m further back shows how the gap changes with the layout:")


def amcp_offset_text(symmetric: bool, history_gap: float, offset_history_gap: float,
                     offset_peak_gap_pct: float, article: bool) -> str:
    """What moving the centroid 0.25 m back does to the AMCP/TOSAN gap.

    Parameters
    ----------
    symmetric : bool
        The set's own layout is symmetric.
    history_gap, offset_history_gap : float
        Largest gap of the hull acceleration histories over the peak, own layout and centroid
        moved [-].
    offset_peak_gap_pct : float
        Largest gap of the extrema with the centroid moved [%].
    article : bool
        The article's vehicle (then the gap is set beside Table 3's 0.3-2 %).

    Returns
    -------
    str
    """
    ratio = offset_history_gap / max(history_gap, 1e-300)
    own = "the symmetric stations" if symmetric else "the set's own stations"
    txt = ("The peaks are a coarse measure here (their search resolves about 1e-3 %); the time "
           "histories are finer. The largest gap between the two hull accelerations, over the "
           f"peak: {history_gap:.1e} with {own}, {offset_history_gap:.1e} with the centroid "
           f"0.25 m back, {ratio:.1e} times more; on the peaks, {offset_peak_gap_pct:.2g} %. ")
    if symmetric and ratio > 100:
        txt += ("So the symmetric layout is what makes the two models agree to the integration "
                "tolerance: with "
                "it the exact geometry cannot act on the bounce at all. Without it the geometry "
                "does act, but only through the small pitch angle.")
    elif symmetric:
        txt += ("Breaking the symmetry does not open the gap, so the agreement is not due to the "
                "layout but to the small pitch angle.")
    else:
        txt += ("Moving the centroid " + ("opens the gap by more than a factor of 100."
                                          if ratio > 100 else
                                          "changes the gap by less than a factor of 100."))
    if article:
        g = offset_peak_gap_pct
        word = ("far less than" if g < 0.1 else "less than" if g < 0.3 else
                "as much as" if g <= 2.0 else "more than")
        txt += f" In both layouts the peaks differ by {word} the 0.3 % to 2 % of Table 3."
    return txt


def table3_which_text(set_name: str, article: bool) -> str:
    """Which sets the rebuilt Table 3 shows.

    Parameters
    ----------
    set_name : str
        The set the page runs.
    article : bool
        The article's vehicle.

    Returns
    -------
    str
    """
    if article:
        return ("the identified set, and below it the reference set on its own hill geometry "
                "($x_3 = 0.375$ m), each beside the article's printed values.")
    return (f"the set `{set_name}`, AMCP-style against TOSAN at the article's two speeds; the "
            "article's printed values belong to its own vehicle and are not set beside it.")


def article_set_note(article_set: str, build_name: str, article: bool) -> str:
    """A section that stays with the article's vehicle, naming the build's set.

    Parameters
    ----------
    article_set : str
        The set the section runs (e.g. ``'identified'``).
    build_name : str
        The build's set.
    article : bool
        The build's set is the article's vehicle.

    Returns
    -------
    str
    """
    if article:
        return f"(The `{article_set}` set on its hill.)"
    return (f"This section is about the article's own numbers, so it runs the `{article_set}` "
            f"set (the article's vehicle) whatever the build (this build: `{build_name}`).")


def amcp_conclusion_text(set_name: str, article: bool, symmetric: bool, own_gap_pct: float,
                         offset_gap_pct: float, double_g_pct: float,
                         numerics_pct: tuple[float, float, float]) -> str:
    """The AMCP page's conclusions, as Markdown bullets.

    Parameters
    ----------
    set_name : str
        The set the page runs.
    article : bool
        The article's vehicle (then Table 3 and the article's numerics are judged).
    symmetric : bool
        The set's layout is symmetric.
    own_gap_pct, offset_gap_pct : float
        Largest gap of the hull acceleration extrema, own layout and centroid moved [%].
    double_g_pct : float
        Largest gap of the extrema with the weight counted twice [%].
    numerics_pct : (float, float, float)
        The article vehicle's peak changes [%] with output sampling every 5 and 10 ms and with
        1 ms rectangular pulses (magnitudes).

    Returns
    -------
    str
    """
    layout = "symmetric layout" if symmetric else "its own layout"
    first = (f"* The physical differences an AMCP-style model adds -- absolute coordinates, "
             f"gravity with its preload, exact pitch geometry -- change the hull acceleration "
             f"peaks of `{set_name}` by at most {own_gap_pct:.1e} % ({layout}) or "
             f"{offset_gap_pct:.2g} % (a centroid 0.25 m further back).")
    grav = (f"* The gravity error, if it were left in, would be visible at once: up to "
            f"{double_g_pct:.1f} % on the acceleration peaks (blue curves) and a whole static "
            "sag on the displacement.")
    if not article:
        return (first + " This compares the linear model with an independent nonlinear model "
                "of this vehicle; the article's Table 3 (0.3 % to 2 %) belongs to the article's "
                "vehicle and is not a measure for it.\n" + grav)
    s5, s10, z1 = numerics_pct
    first += (f" They {'cannot' if offset_gap_pct < 0.3 else 'can'} produce the 0.3 % to 2 % of "
              f"Table 3. Output sampling every 5-10 ms, or rectangular pulses of a millisecond, "
              f"give differences of {s5:.1f} % to {s10:.1f} % and {z1:.1f} % respectively: the "
              "article's numerics, not a second model, are the simplest explanation (its "
              "unspecified \"innovation in the way of calculation of spring and damper forces\" "
              "or another set of parameters in its AMCP model remain possible).")
    return (first + "\n" + grav + "\n* Our TOSAN numbers for Table 3 differ from the article's "
            "because the parameters are not published: the identified set is fitted to Table 1 "
            "only, and Table 3 is a held-out prediction of it (see the {ref}`identification page "
            "<identification-page>`).")


__all__ += ["PEAK_RESOLUTION_PCT", "amcp_vehicle_text", "amcp_layout_text", "amcp_offset_text",
            "table3_which_text", "article_set_note", "amcp_conclusion_text", "set_stops_text",
            "contact_effects_text", "onset_text", "article_speeds_text", "onset_span_text",
            "unloading_text", "rest_text", "bump_stop_text", "offaxis_text", "tensile_text",
            "critical_pair_text", "count_text"]


# ---- design-map words ----
# The prose of notebooks/design_maps.md: the design point, the article's point, the grid, the
# trends along the design point's row and column, which parameter moves the speed more, the
# censored cells and the lift-off caveat.  Values in the unit printed (km/h, kN/m, kN s/m, g).

_NUMBER_WORDS = {2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight"}
TREND_TOL = 0.01
"""Relative change [-] below which a design-map line "stays" (1 %)."""
DOMINANT_RATIO = 1.5
"""Ratio of the speed's spans along k and along D above which one parameter "matters more"."""




def _num_text(x: float, digits: int) -> str:
    """A number with at most ``digits`` decimals, trailing zeros dropped."""
    t = f"{x:.{digits}f}"
    return t.rstrip("0").rstrip(".") if "." in t else t


def station_values_text(values: Sequence[float], unit: str, digits: int = 1) -> str:
    """A per-station suspension element in words, already in the unit printed.

    Parameters
    ----------
    values : sequence of float
        One value per station (0: none there) [unit].
    unit : str
        Unit printed (text only), e.g. ``'kN/m'``.
    digits : int
        Largest number of decimals (trailing zeros dropped).

    Returns
    -------
    str
        ``'110 kN/m at all five stations'``; ``'20 kN s/m at stations 1 and 5 (none at stations
        2, 3 and 4)'``; ``'5, 4, 4, 4 and 6 kN s/m at stations 1 to 5'`` (unequal values);
        ``'none at any station'``.
    """
    v = [float(x) for x in values]
    n = len(v)
    on = [i + 1 for i, x in enumerate(v) if x != 0]
    if not on:
        return "none at any station"
    vals = {v[i - 1] for i in on}
    if len(vals) > 1:
        return (_join([_num_text(x, digits) for x in v]) + f" {unit} at stations 1 to {n}")
    t = f"{_num_text(v[on[0] - 1], digits)} {unit} at {stations_text([i - 1 for i in on], n)}"
    off = [i for i in range(n) if v[i] == 0]
    return t + (f" (none at {stations_text(off, n)})" if off else "")


def design_point_text(set_name: str, k_kn: Sequence[float], D_kns: Sequence[float]) -> str:
    """The sentence that says what the design point is.

    Parameters
    ----------
    set_name : str
        The build's parameter set.
    k_kn : sequence of float
        Station stiffnesses [kN/m].
    D_kns : sequence of float
        Station dampings [kN s/m].

    Returns
    -------
    str
        e.g. ``"The design point (the star) is the set 'reference' itself: k = 110 kN/m at all
        five stations, D = 20 kN s/m at stations 1 and 5 (none at stations 2, 3 and 4)."``
    """
    return (f"The design point (the star) is the set '{set_name}' itself: "
            f"k = {station_values_text(k_kn, 'kN/m')}, D = {station_values_text(D_kns, 'kN s/m')}.")


def design_speeds_text(items: Sequence[tuple[str, object]]) -> str:
    """The design point's speeds, one clause per map.

    Parameters
    ----------
    items : sequence of (str, Censored)
        What each speed is (``'critical speed on the hill at 3.2 g'``) and its value [km/h].

    Returns
    -------
    str
        e.g. ``'There, the critical speed on the hill at 3.2 g is 23.6 km/h and the ride-limited
        speed is not reached up to 150 km/h.'`` (a censored value reads "is not reached up to",
        "is at or below").
    """
    if not items:
        raise field_error("items", "none", "at least one (what, Censored)", fmt="s")
    parts = [f"the {what} is {censored_text(c)}" for what, c in items]
    return "There, " + _join(parts) + "."


def article_point_text(same: bool, pattern: bool, inside: bool, k_kn: float, D_kns: float
                       ) -> str:
    """Whether and why the article's design point is marked on the build's maps.

    Parameters
    ----------
    same : bool
        The build's design point is the article's (the star marks both).
    pattern : bool
        The build's set has the article's pattern (equal springs, dampers at stations 1 and 5
        only), so the article's point means the article's layout on these axes.
    inside : bool
        The article's point lies inside the map's ranges.
    k_kn, D_kns : float
        The article's design point [kN/m, kN s/m].

    Returns
    -------
    str
        One sentence.
    """
    pt = (f"the article's design point (section 4: k = {_num_text(k_kn, 1)} kN/m at all five "
          f"stations, D = {_num_text(D_kns, 1)} kN s/m at stations 1 and 5)")
    if same:
        return f"This set's suspension is {pt}, so the star marks both."
    if pattern and inside:
        return (f"The white circle marks {pt}: this set has the article's pattern of springs and "
                "dampers, so on these axes the point is the article's layout on this vehicle.")
    if pattern:
        return (f"{pt[0].upper()}{pt[1:]} is not marked: it lies outside this map's ranges, "
                "which are centred on this set's own suspension.")
    return (f"{pt[0].upper()}{pt[1:]} is not marked: this set's springs and dampers have "
            "another pattern, so that point on these axes would be another suspension than the "
            "article's.")


def grid_text(n_k: int, n_D: int, k_range_kn: Sequence[float], D_range_kns: Sequence[float],
              k_kn: Sequence[float], D_kns: Sequence[float]) -> str:
    """The map's grid in words.

    Parameters
    ----------
    n_k, n_D : int
        Grid points along k and along D.
    k_range_kn, D_range_kns : (float, float)
        Axis ends [kN/m, kN s/m].
    k_kn, D_kns : sequence of float
        The build's station values [kN/m, kN s/m] (the pattern scaled).

    Returns
    -------
    str
        e.g. ``'a grid of 40 × 40 points, k from 40 to 300 kN/m and D from 4 to 60 kN s/m (log-spaced),
        with this set's springs (at all five stations) and dampers (at stations 1 and 5) scaled
        together'``; unequal station values add ``', each station in proportion to its own
        value'``.
    """
    def where(vals):
        return stations_text([i for i, x in enumerate(vals) if x != 0], len(vals))

    uneven = len({x for x in k_kn if x}) > 1 or len({x for x in D_kns if x}) > 1
    return (f"a grid of {n_D} × {n_k} points, k from {_num_text(k_range_kn[0], 0)} to "
            f"{_num_text(k_range_kn[1], 0)} kN/m and D from {_num_text(D_range_kns[0], 1)} to "
            f"{_num_text(D_range_kns[1], 1)} kN s/m (log-spaced), with this set's springs (at "
            f"{where(k_kn)}) and dampers (at {where(D_kns)}) scaled together"
            + (", each station in proportion to its own value" if uneven else ""))


def _greater(a, b, tol: float) -> bool:
    """``a`` above ``b`` by more than ``tol`` relative (censored values by their order)."""
    x, y = a.number, b.number
    if math.isinf(x) or math.isinf(y):
        return x > y
    return x - y > tol * max(abs(x), abs(y))


def trend_text(axis: Sequence[float], cells: Sequence, axis_name: str, axis_unit: str,
               unit: str = "km/h", digits: int = 1, axis_digits: int = 0,
               tol: float = TREND_TOL) -> str:
    """How a map's value moves along one line of the grid, in increasing axis order.

    Parameters
    ----------
    axis : sequence of float
        The axis values of the line, ascending [axis_unit].
    cells : sequence of Censored
        The value at each [unit].
    axis_name : str
        The varied parameter (``'k'``, ``'D'``).
    axis_unit : str
        Its unit (text only).
    unit : str
        The value's unit (text only).
    digits, axis_digits : int
        Decimals of the values and of the axis values.
    tol : float
        Relative change below which the value "stays" (default :data:`TREND_TOL`).

    Returns
    -------
    str
        A clause: ``'as D grows from 4 to 60 kN s/m it falls from not reached up to 100 km/h to
        21.0 km/h'``; ``'... it rises to 99.5 km/h at D = 7 kN s/m, then falls to 21.0 km/h'``;
        ``'... it stays at 23.6 km/h (within 1 %)'``; ``'it is not reached up to 100 km/h
        anywhere along D from 4 to 60 kN s/m'``.
    """
    ax, c = [float(x) for x in axis], list(cells)
    if len(ax) != len(c) or len(c) < 2:
        raise field_error("cells", len(cells), "one value per axis value, at least two")
    span = f"{axis_name} from {_num_text(ax[0], axis_digits)} to {_num_text(ax[-1], axis_digits)} {axis_unit}"
    if all(x.censored for x in c) and len({(x.flag, x.bound) for x in c}) == 1:
        return f"it is {censored_text(c[0], unit, digits)} anywhere along {span}"

    def t(x):
        return censored_text(x, unit, digits)

    a, b = c[0], c[-1]
    inner = list(range(1, len(c) - 1))
    head = f"as {span.replace(' from ', ' grows from ', 1)} it"
    if inner:
        jm = max(inner, key=lambda j: c[j].number)
        jn = min(inner, key=lambda j: c[j].number)
        at = f" at {axis_name} = {{}} {axis_unit}"
        if _greater(c[jm], a, tol) and _greater(c[jm], b, tol):
            return (f"{head} rises from {t(a)} to {t(c[jm])}"
                    f"{at.format(_num_text(ax[jm], axis_digits))}, then falls to {t(b)}")
        if _greater(a, c[jn], tol) and _greater(b, c[jn], tol):
            return (f"{head} falls from {t(a)} to {t(c[jn])}"
                    f"{at.format(_num_text(ax[jn], axis_digits))}, then rises to {t(b)}")
    if _greater(b, a, tol):
        return f"{head} rises from {t(a)} to {t(b)}"
    if _greater(a, b, tol):
        return f"{head} falls from {t(a)} to {t(b)}"
    return f"{head} stays at {t(a)} (within {100 * tol:g} %)"


def _span(cells: Sequence) -> tuple[float, bool]:
    """The range of a line's values over its finite ends (bounds for censored cells) and
    whether it is only a lower bound (a censored cell at an end of the range)."""
    vals = [x.bound_or_value for x in cells]
    lo, hi = min(vals), max(vals)
    cens = any(x.censored and x.bound_or_value in (lo, hi) for x in cells)
    return hi - lo, cens


def dominant_text(along_k: Sequence, along_D: Sequence, k_factor: float, D_factor: float,
                  unit: str = "km/h", digits: int = 1, ratio: float = DOMINANT_RATIO,
                  what: str = "the speed") -> str:
    """Which parameter moves the map's value more through the design point.

    The span of the value along the design point's row (over k) and column (over D); a span
    involving a censored cell is a lower bound ("at least"), and a comparison that a lower
    bound cannot decide is not made.

    Parameters
    ----------
    along_k, along_D : sequence of Censored
        The values along the row and along the column [unit].
    k_factor, D_factor : float
        Ratio of the last to the first axis value (the map's range) [-].
    unit : str
        Unit printed.
    digits : int
        Decimals.
    ratio : float
        Span ratio above which one parameter "matters more" (default :data:`DOMINANT_RATIO`).
    what : str
        What the value is (default ``'the speed'``).

    Returns
    -------
    str
        One sentence, e.g. ``'On this map D matters more: over its range (× 15) the speed changes
        by at least 77.0 km/h, over k's (× 7.5) by 3.1 km/h.'``
    """
    sk, ck = _span(along_k)
    sD, cD = _span(along_D)

    def by(s, c):
        return f"by {'at least ' if c else ''}{s:.{digits}f} {unit}"

    rng = (f"over D's range (× {_num_text(D_factor, 1)}) {what} changes {by(sD, cD)}, over k's "
           f"(× {_num_text(k_factor, 1)}) {by(sk, ck)}")
    tiny = 10.0 ** (-digits)
    if not ck and not cD and max(sk, sD) < tiny:
        return f"On this map neither k nor D moves the value: {rng}."
    if sD >= ratio * sk and not ck:
        return f"On this map D matters more than k: {rng}."
    if sk >= ratio * sD and not cD:
        return f"On this map k matters more than D: {rng}."
    if not ck and not cD:
        return f"On this map k and D matter about as much: {rng}."
    return (f"This map cannot rank k and D: {rng}, and a censored span is only a lower bound.")


def censored_cells_text(n: int, n_above: int, n_below: int, top_kmh: float, low_kmh: float,
                        what: str = "the limit") -> str:
    """How many cells of a map are censored, and how.

    Parameters
    ----------
    n : int
        Cells of the map.
    n_above, n_below : int
        Cells not reaching the limit up to ``top_kmh``; cells at or below ``low_kmh``.
    top_kmh, low_kmh : float
        The searched range's ends [km/h].
    what : str
        What is reached (default ``'the limit'``).

    Returns
    -------
    str
        e.g. ``'304 of 1600 cells do not reach the limit up to 100 km/h (grey); none is at or
        below 3 km/h, the lowest speed searched.'``
    """
    def cells(m):
        return f"{m} of {n} cell{'s' if n != 1 else ''}"

    top, low = _num_text(top_kmh, 1), _num_text(low_kmh, 1)
    if n_above == 0 and n_below == 0:
        return f"Every cell reaches {what} between {low} and {top} km/h."
    hi = (f"every cell reaches {what} by {top} km/h" if n_above == 0 else
          f"no cell reaches {what} up to {top} km/h (grey)" if n_above == n else
          f"{cells(n_above)} {'does' if n_above == 1 else 'do'} not reach {what} up to "
          f"{top} km/h (grey)")
    lo = (f"none is at or below {low} km/h, the lowest speed searched" if n_below == 0 else
          f"{cells(n_below)} {'is' if n_below == 1 else 'are'} at or below {low} km/h, the "
          "lowest speed searched (dark red)")
    return f"{hi[0].upper()}{hi[1:]}; {lo}."


def design_lift_off_text(lift, crit) -> str:
    """The linear model's validity at the design point on the hill, in words.

    Parameters
    ----------
    lift : Censored
        The speed from which a wheel lifts off the hill at the design point [km/h].
    crit : Censored
        The design point's critical speed on the hill [km/h].

    Returns
    -------
    str
        One sentence.
    """
    if lift.flag == "above":
        return (f"At the design point no wheel lifts off the hill up to "
                f"{_num_text(lift.bound, 1)} km/h (validity page), so the linear model holds "
                "over the speeds searched there.")
    when = (f"from {censored_text(lift)}" if lift.flag == "exact" else
            f"already at {_num_text(lift.bound, 1)} km/h, the lowest speed searched")
    head = f"At the design point a wheel lifts off the hill {when} (validity page)"
    if crit.flag == "above":
        return (f"{head}, while 3.2 g is {censored_text(crit)}: above the lift-off speed the "
                "map's values there belong to a model that no longer describes the vehicle.")
    if lift.number < crit.number:
        return (f"{head}, below its critical speed of {censored_text(crit)}: the map compares "
                "designs by the article's criterion rather than predicting the vehicle's limits.")
    return (f"{head}, at or above its critical speed of {censored_text(crit)}: the linear model "
            "holds up to the critical speed there.")


def contact_search_text(n_D: int, n_k: int, k_kn: Sequence[float], D_kns: Sequence[float],
                        n_sweep: int, v_min_kmh: float, v_max_kmh: float, dt_ms: float,
                        xtol_kmh: float, settle_s: float) -> str:
    """The contact map's grid and search in words.

    Parameters
    ----------
    n_D, n_k : int
        Grid size.
    k_kn, D_kns : sequence of float
        The grid's axis values [kN/m, kN s/m].
    n_sweep : int
        Evenly spaced sweep speeds.
    v_min_kmh, v_max_kmh : float
        The sweep's range [km/h].
    dt_ms : float
        Output step [ms].
    xtol_kmh : float
        The search's tolerance, the final bracket's largest width [km/h].
    settle_s : float
        Time simulated after the last wheel leaves the block [s].

    Returns
    -------
    str
        Two sentences; the sweep's spacing is ``(v_max - v_min) / (n_sweep - 1)``.
    """
    spacing = (v_max_kmh - v_min_kmh) / (n_sweep - 1)
    return (f"The contact map's grid is {n_D} × {n_k}: k = "
            + ", ".join(_num_text(v, 0) for v in k_kn) + " kN/m, D = "
            + ", ".join(_num_text(v, 1) for v in D_kns) + " kN s/m. At each point a sweep of "
            f"{n_sweep} speeds from {_num_text(v_min_kmh, 1)} to {_num_text(v_max_kmh, 1)} km/h "
            f"(a spacing of {spacing:.1f} km/h) with exact peaks, refined between output steps "
            f"of {dt_ms:g} ms, then false position to {xtol_kmh:g} km/h, with {settle_s:g} s "
            "simulated after the last wheel leaves the block. A window of speeds above 3.2 g "
            "narrower than the sweep's spacing is missed (as on the linear maps), so a cell's "
            "value is the first crossing that sweep sees.")


def model_difference_text(diff_kmh: Sequence[float], only_contact: Sequence, n_only_linear: int,
                          n: int, top_kmh: float, n_low: int = 0, close_kmh: float = 0.5) -> str:
    """How the contact model's critical speeds differ from the linear model's over a map.

    Parameters
    ----------
    diff_kmh : sequence of float
        Contact minus linear where both models found the speed inside their searches [km/h].
    only_contact : sequence of Censored
        The contact model's speeds where only it reaches the limit [km/h] (found, or at or below
        its lowest speed searched).
    n_only_linear : int
        Points where only the linear model reaches it.
    n : int
        Points of the map.
    top_kmh : float
        The top of both searches [km/h].
    n_low : int
        Points where both reach it but at least one already at its lowest speed searched (no
        difference is given there).
    close_kmh : float
        What "close" means [km/h] (default 0.5).

    Returns
    -------
    str
        Up to four sentences.
    """
    d = [float(x) for x in diff_kmh]
    top = _num_text(top_kmh, 1)
    if d:
        n_close = sum(abs(x) < close_kmh for x in d)
        out = (f"Both models find the 3.2 g speed below {top} km/h at {len(d)} of {n} points; "
               f"there the contact model's critical speed differs from the linear model's by "
               f"{min(d):+.1f} to {max(d):+.1f} km/h, by less than {close_kmh:g} km/h at "
               f"{n_close} of them.")
    else:
        out = f"No point has a 3.2 g speed found below {top} km/h by both models."
    c = list(only_contact)
    if c:
        ex = [x.value for x in c if x.flag == "exact"]
        lo = [x.bound for x in c if x.flag == "below"]
        parts = []
        if ex:
            parts.append(f"at {ex[0]:.1f} km/h" if len(ex) == 1 else
                         f"at {min(ex):.1f} to {max(ex):.1f} km/h")
        if lo:
            parts.append(f"{'all' if not ex else f'{len(lo)} of them'} at or below "
                         f"{_num_text(max(lo), 1)} km/h, the lowest speed searched")
        out += (f" At {len(c)} point{'s' if len(c) != 1 else ''} only the contact model reaches "
                f"3.2 g below {top} km/h ({'; '.join(parts)}); the linear model does not.")
    if n_only_linear:
        out += (f" At {n_only_linear} point{'s' if n_only_linear != 1 else ''} only the linear "
                "model reaches it.")
    if n_low:
        out += (f" At {n_low} point{'s' if n_low != 1 else ''} both reach it but at least one "
                "model already at its lowest speed searched, so no difference is given there.")
    return out


__all__ += ["TREND_TOL", "DOMINANT_RATIO", "station_values_text",
            "design_point_text", "design_speeds_text", "article_point_text", "grid_text",
            "trend_text", "dominant_text", "censored_cells_text", "design_lift_off_text",
            "contact_search_text", "model_difference_text"]


# ---- results and censored words ----
# The results page, its scorecard and the command line: critical speeds as censored values
# (trackmodel.censored), the claim "V is safe" judged on them, the wheel checks of a run and
# this build's vehicle beside the reference vehicle.

__all__ += ["censored_of", "reached_text", "critical_speed_text", "safe_verdict",
            "safe_claim_text", "uq_interval_text", "wheels_text", "lift_off_on_text",
            "markdown_table", "parameter_differences", "beside_reference_text"]


def censored_of(d: float, top: float | None = None, floor: float | None = None) -> Censored:
    """A sampled first crossing as a censored value.

    Parameters
    ----------
    d : float
        The crossing of :func:`trackmodel._tools.first_crossing_sampled` (NaN: not reached over
        the samples), in the unit of the samples (e.g. km/h).
    top : float, optional
        The top of the sampled range, in the unit of ``d``: the bound of a crossing that was not
        reached; required when ``d`` is NaN.
    floor : float, optional
        The lowest sample, in the unit of ``d``: a crossing at or below it was already reached
        there, read as ``below(floor)``.

    Returns
    -------
    Censored

    Raises
    ------
    ValueError
        If ``d`` is NaN and no ``top`` is given.
    """
    x = float(d)
    if not math.isnan(x):
        return below(floor) if floor is not None and x <= floor else exact(x)
    if top is None:
        raise field_error("top", None, f"the top of the sampled range for a crossing not reached ({d!r})")
    return above(top)


def reached_text(c: Censored, unit: str = "km/h", digits: int = 1) -> str:
    """How a limit is reached, to follow "3.2 g is": ``'reached at 23.6 km/h'``.

    Parameters
    ----------
    c : Censored
        The critical speed, in the unit printed.
    unit : str
        Unit printed (text only).
    digits : int
        Decimals (default 1).

    Returns
    -------
    str
        ``'reached at 23.6 km/h'``, ``'not reached up to 150 km/h'`` or ``'reached at or below
        5 km/h (the lowest speed searched)'``.
    """
    t = censored_text(c, unit, digits)
    if c.flag == "exact":
        return f"reached at {t}"
    return t if c.flag == "above" else f"reached {t}"


def critical_speed_text(c: Censored, bracket_kmh: Sequence[float] | None = None) -> str:
    """A critical speed [km/h] as the command line prints it.

    Parameters
    ----------
    c : Censored
        The critical speed [km/h].
    bracket_kmh : sequence of 2 float, optional
        The sweep interval holding an exact crossing [km/h].

    Returns
    -------
    str
        ``'23.637 km/h (bracket 20.00-25.00 km/h)'``, ``'not reached up to 100 km/h'`` or
        ``'at or below 5 km/h (the lowest speed searched)'``.
    """
    if c.flag != "exact":
        return censored_text(c)
    out = censored_text(c, digits=3)
    if bracket_kmh is not None:
        out += f" (bracket {bracket_kmh[0]:.2f}-{bracket_kmh[1]:.2f} km/h)"
    return out


def safe_verdict(c: Censored, claim_kmh: float) -> str:
    """Is ``claim_kmh`` at or below the critical speed ``c``?

    Exact: ``'supported'`` if ``c >= claim``, else ``'contradicted'``.  Not reached up to
    ``b``: ``'supported'`` if ``b >= claim`` (the critical speed lies above ``b``), else
    ``'undecided'``.  At or below ``b``: ``'contradicted'`` if ``b < claim``, else
    ``'undecided'``.

    Parameters
    ----------
    c : Censored
        The critical speed [km/h].
    claim_kmh : float
        The claimed safe speed [km/h].

    Returns
    -------
    str
        ``'supported'``, ``'contradicted'`` or ``'undecided'``.
    """
    if c.flag == "exact":
        return "supported" if c.value >= claim_kmh else "contradicted"
    if c.flag == "above":
        return "supported" if c.bound >= claim_kmh else "undecided"
    return "contradicted" if c.bound < claim_kmh else "undecided"


def uq_interval_text(q: Mapping | None, unit: str = "km/h", digits: int = 1,
                     floor: float | None = None) -> str:
    """A 5-95 % interval of a speed over the priors, whatever form it was stored in.

    Parameters
    ----------
    q : mapping or None
        Either :func:`trackmodel.censored.quantiles`' result (``'quantiles'`` key: printed by
        :func:`censored_interval_text`), or ``q5``, ``q95`` as numbers, None or inf (not reached
        on the searched grid) or ``{"value", "bound", "censored"}`` forms, with an optional
        ``n_not_reached`` count; None: no interval computed.
    unit : str
        Unit printed (text only).
    digits : int
        Decimals (default 1).
    floor : float, optional
        The lowest speed searched: an end at or below it is "at or below" it, not a value.

    Returns
    -------
    str
        ``'between 19.3 and 26.1 km/h'``, ``'from 19.3 km/h to beyond the searched speeds (14
        draws not reached)'``, ``'beyond the searched speeds in at least 95 % of the draws'``,
        ``'at or below 1 km/h (the lowest speed searched) in at least 95 % of the draws'``,
        ``'from at or below 1 km/h (the lowest speed searched) to 3.5 km/h'`` or ``'not
        computed'``.
    """
    if q is None:
        return "not computed"
    if "quantiles" in q:
        return censored_interval_text(q, unit, digits)

    def end(x):
        if isinstance(x, Mapping):
            c = Censored.from_json(x)
        else:
            v = math.inf if x is None else float(x)
            if not math.isfinite(v):
                return None                       # beyond the grid, bound unknown here
            c = exact(v)
        if floor is not None and c.flag == "exact" and c.value <= floor:
            c = below(floor)
        return c

    a, b = end(q["q5"]), end(q["q95"])
    n = q.get("n_not_reached")
    tail = f" ({int(n)} draws not reached)" if n else ""
    u = f" {unit}" if unit else ""
    if a is None:
        return "beyond the searched speeds in at least 95 % of the draws" + tail
    if a.flag == "below" and b is not None and b.flag == "below":
        return f"{censored_text(a, unit, digits)} in at least 95 % of the draws" + tail
    if b is None:
        return f"from {censored_text(a, unit, digits)} to beyond the searched speeds" + tail
    if a.flag == b.flag == "exact":
        return f"between {a.value:.{digits}f} and {b.value:.{digits}f}{u}" + tail
    return f"from {censored_text(a, unit, digits)} to {censored_text(b, unit, digits)}" + tail


def safe_claim_text(c: Censored, claim_kmh: float, who: str, q: Mapping | None = None,
                    over: str = "over the priors") -> str:
    """The claim "``claim_kmh`` is safe" judged on one set's critical speed and an interval.

    The interval's word is :func:`claim_verdict` (never stronger than the whole interval).

    Parameters
    ----------
    c : Censored
        The set's critical speed [km/h].
    claim_kmh : float
        The claimed safe speed [km/h].
    who : str
        The set judged (text, e.g. ``'the sourced set'``).
    q : mapping, optional
        ``q5``, ``q95`` [km/h] of the critical speed over the priors (numbers; None or inf: not
        reached); None: no interval.
    over : str
        What the interval is over (text).

    Returns
    -------
    str
        e.g. ``'contradicted for the sourced set (21.9 km/h), and over the priors undecided:
        5-95 % between 19.3 and 26.1 km/h'``; ``'contradicted for the sourced set (at or below
        5 km/h, the lowest speed searched)'``.
    """
    out = f"{safe_verdict(c, claim_kmh)} for {who} ({_aside(c)})"
    if q is None:
        return out
    return (out + f", and {over} {claim_verdict(q['q5'], q['q95'], claim_kmh)}: 5-95 % "
            f"{uq_interval_text(q)}")


def _aside(c: Censored) -> str:
    """:func:`censored_text` [km/h] without parentheses, to stand inside a pair of them."""
    return censored_text(c).replace(" (the lowest", ", the lowest").rstrip(")") if \
        c.flag == "below" else censored_text(c)


def wheels_text(w: Mapping) -> str:
    """The wheel checks of one run (:func:`trackmodel.pipeline.wheel_checks`) in one line.

    Parameters
    ----------
    w : mapping
        ``checked``, ``model``, ``lift_off``, ``lift_off_stations``, ``t_lift_off_s`` [s] or
        None, ``bump_stop``, ``bump_stop_stations``, ``t_bump_stop_s`` [s] or None.

    Returns
    -------
    str
        e.g. ``'wheels (linear model): the wheel at station 1 lifts off (first at t = 0.123 s);
        no bump stop is hit'``, ``'wheels (contact model, unilateral): the wheels at stations 1
        and 2 lift off; the bump stop at station 3 is hit'``, or ``'wheels: not checked (this
        model has no track-force outputs)'``.
    """
    if not w["checked"]:
        return "wheels: not checked (this model has no track-force outputs)"
    model = "linear model" if w["model"] == "linear" else f"contact model, {w['model']}"

    def at(t):
        return "" if t is None else f" (first at t = {t:.3f} s)"

    lo, bs = w["lift_off_stations"], w["bump_stop_stations"]
    lift = (f"the wheel{'s' if len(lo) > 1 else ''} at {stations_text([int(i) - 1 for i in lo])} "
            f"lift{'' if len(lo) > 1 else 's'} off{at(w['t_lift_off_s'])}" if w["lift_off"]
            else "every wheel stays on the ground")
    bump = (f"the bump stop{'s' if len(bs) > 1 else ''} at {stations_text([int(i) - 1 for i in bs])} "
            f"{'are' if len(bs) > 1 else 'is'} hit{at(w['t_bump_stop_s'])}" if w["bump_stop"]
            else "no bump stop is hit")
    return f"wheels ({model}): {lift}; {bump}"


def lift_off_on_text(kind: str, c: Censored) -> str:
    """Where a wheel starts to lift off on one input, for a list of inputs.

    Parameters
    ----------
    kind : str
        The input's name (text, e.g. ``'hill'``).
    c : Censored
        The lift-off onset speed [km/h].

    Returns
    -------
    str
        ``'on the hill '`` followed by :func:`lift_off_text` of ``c``.
    """
    return f"on the {kind} {lift_off_text(c)}"


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A Markdown pipe table from text cells (a ``|`` in a cell is escaped).

    Parameters
    ----------
    header : sequence of str
        Column titles.
    rows : sequence of sequence of str
        The cells, one sequence per row, as many as the header.

    Returns
    -------
    str
        The table, one line per row and a final newline.

    Raises
    ------
    ValueError
        If a row has another number of cells than the header.
    """
    def line(cells):
        return "| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |"

    out = [line(header), "|" + "|".join("---" for _ in header) + "|"]
    for r in rows:
        if len(r) != len(header):
            raise field_error("rows", f"a row of {len(r)} cells", str(len(header)), fmt="s")
        out.append(line(r))
    return "\n".join(out) + "\n"


def parameter_differences(this: Mapping, ref: Mapping, units: Mapping | None = None
                          ) -> list[tuple[str, str, str, str]]:
    """The parameters in which a set differs from the reference set, as text cells.

    Parameters
    ----------
    this, ref : mapping
        ``VehicleParams.to_dict(include_optional=True)`` of the build's set and of the
        reference set (SI units; per-station fields as lists, optional ones may be None).
    units : mapping, optional
        Field -> unit text (:data:`trackmodel.params.UNITS`).

    Returns
    -------
    list of tuple
        ``(field, this value, reference value, unit)`` for every field whose values differ,
        in ``this``'s order; values printed with ``:g``, lists joined by ``', '``, None as
        ``'none'``.
    """
    def show(v):
        if v is None:
            return "none"
        if isinstance(v, (list, tuple)):
            return ", ".join(f"{x:g}" for x in v)
        return f"{v:g}"

    units = units or {}
    return [(k, show(v), show(ref.get(k)), units.get(k, "")) for k, v in this.items()
            if show(v) != show(ref.get(k))]


def beside_reference_text(name: str, n_diff: int) -> str:
    """The lead-in of the introduction's comparison for a build of another vehicle.

    Parameters
    ----------
    name : str
        The build's set (text).
    n_diff : int
        How many parameters differ from the reference set's.

    Returns
    -------
    str
        e.g. ``'This book was built for the set `apc`, not the article's vehicle, so the
        article's numbers are not verdicts on it: below, the 9 parameters in which it differs
        from the reference set, then its headline numbers beside the reference vehicle's.'``
    """
    what = ("no parameter" if n_diff == 0 else
            "the parameter" if n_diff == 1 else f"the {n_diff} parameters")
    return (f"This book was built for the set `{name}`, not the article's vehicle, so the "
            f"article's numbers are not verdicts on it: below, {what} in which it differs from "
            "the reference set, then its headline numbers beside the reference vehicle's.")


__all__ += ["SCORECARD_HEADER", "scorecard_rows"]

SCORECARD_HEADER = ("article's number", "reproduced?", "evidence")
"""Columns of the reference build's scorecard (:func:`scorecard_rows`)."""

_OVER_WORDS = {"yes": None, "depends": "over the priors it depends on the unpublished values",
               "not comparable": "not comparable over the priors"}


def _over_word(verdict: str, pcts) -> str:
    if verdict == "yes":
        return f"over the priors {within_text(pcts)}"
    if verdict == "no":
        return ("**no** over the priors either (at some speed the whole 5-95 % interval is "
                f"more than {REPRODUCED_PCT:g} % off)")
    return _OVER_WORDS[verdict]


def scorecard_rows(e: Mapping) -> list[tuple[str, str, str]]:
    """The rows of the scorecard of the article's numbers (the reference vehicle's build).

    Parameters
    ----------
    e : mapping
        The evidence, from the results page: ``who`` (the set judged, text); ``d_max``,
        ``d_min``, ``d_set`` (Table 1 differences [%]), ``fit`` (the fitted set's Table 1
        differences [%]), ``held`` (its Table 3 TOSAN differences [%]); ``over`` (``'max'``,
        ``'min'``: the interval ends' differences [%]) and ``over_verdict`` (the same keys:
        :func:`interval_reproduced`); ``gap_art``, ``gap_ours`` (the two models' gaps [%]);
        ``claim_kmh``, ``table_crit`` (3.2 g speed implied by the article's Table 1 [km/h],
        None or NaN if not reached), ``crit`` (our hill's 3.2 g speed, Censored [km/h]),
        ``q_crit`` (its 5-95 % interval: ``q5``, ``q95``), ``n_samples``; ``terrain_crit``
        (Censored [km/h]); ``lift`` (the hill's lift-off onset, Censored [km/h]), ``q_lift``
        (its interval), ``lift_floor`` (lowest speed searched [km/h]) and ``slowest_kmh`` (the
        slowest speed of Table 1).

    Returns
    -------
    list of tuple
        ``(article's number, reproduced?, evidence)`` text cells, for :func:`markdown_table`.
    """
    who, over, ov = e["who"], e["over"], e["over_verdict"]
    fit = e["fit"]
    fitted = f"a fit {within_text(fit)}" if reproduced(fit) else "**no**, even fitted"
    gap_art, gap_ours = np.asarray(e["gap_art"], float), np.asarray(e["gap_ours"], float)
    c, q = e["crit"], e["q_crit"]
    decided = claim_verdict(q["q5"], q["q95"], e["claim_kmh"])
    lift = e["lift"]
    if lift.flag == "above":
        lift_row = f"yes: no wheel lifts on the block up to {_g(lift.bound)} km/h"
    else:
        where = (f"above {lift.value:.2g} km/h" if lift.flag == "exact"
                 else f"at every speed searched ({_aside(lift)})")
        below_all = lift.bound_or_value < e["slowest_kmh"]
        lift_row = (f"**no**: on the block a wheel lifts {where}"
                    + (", so every hill result of Table 1 is outside the linear model"
                       if below_all else "")
                    + "; over the priors (5-95 %) a wheel lifts "
                    + uq_interval_text(e['q_lift'], floor=e['lift_floor']))
    return [
        ("Table 1, maximum hull acceleration",
         f"{reproduced_verdict(e['d_max'], who)} (not fitted to it); "
         f"{_over_word(ov['max'], over['max'])}",
         f"{pct_range(e['d_max'])}; 5-95 % over the priors: {pct_range(over['max'])}"),
        ("Table 1, minimum hull acceleration",
         f"{reproduced_verdict(e['d_min'], who)} on the printed hill ($x_3$ = 0.375 m), "
         f"{_over_word(ov['min'], over['min'])}; by the *fitted* set on the symmetric 45° "
         f"hill: {fitted}",
         f"{pct_range(e['d_min'])}; 5-95 % over the priors: {pct_range(over['min'])}; fitted: "
         f"{pct_range(fit)}"),
        ("Table 1, settling times",
         f"{reproduced_verdict(e['d_set'], who)}: undefined in the article",
         f"ours {pct_range(e['d_set'])}"),
        ("Table 2 (terrain)", "**cannot be compared**: a verbatim copy of Table 1, and the "
         "terrain profile is unpublished", "errata page"),
        ("Table 3, TOSAN row", reproduced_verdict(e["held"], "the fitted set (held out)"),
         pct_range(e["held"])),
        (f"Table 3, AMCP gap of {gap_art.min():.2g}-{gap_art.max():.2g} %",
         ("**no**" if gap_ours.max() < gap_art.min() else "yes")
         + f": our AMCP-style model agrees with ours to {gap_ours.max():.2g} %", "AMCP page"),
        (f"{e['claim_kmh']:g} km/h safe at 3.2 g over the block",
         f"by the article's own Table 1 (interpolated): "
         f"{safe_word(e['table_crit'], e['claim_kmh'])}; by our model with {who}: "
         f"{safe_verdict(c, e['claim_kmh'])} ({_aside(c)}); over the priors of the "
         f"unpublished values ({e['n_samples']} draws, 5-95 %) 3.2 g is reached "
         f"{uq_interval_text(q)}, "
         + ("so our model alone cannot decide it" if decided == "undecided"
            else f"so our model decides it ({decided} whatever the unknowns)"),
         "results and uncertainty pages"),
        ("40-45 km/h on the terrain", "**cannot be compared**: the terrain is unpublished; on "
         f"our synthetic profile 3.2 g is {reached_text(e['terrain_crit'])}", "results page"),
        ("all wheels stay on the ground", lift_row, "validity page"),
    ]


__all__ += ["runs_lift_text", "road_matters_text"]


def runs_lift_text(lifted_kmh: Sequence[float], speeds_kmh: Sequence[float]) -> str:
    """Which runs of a table lift a wheel in the linear model, as a sentence's subject+verb.

    Parameters
    ----------
    lifted_kmh : sequence of float
        Speeds [km/h] of the runs at which a wheel lifts off.
    speeds_kmh : sequence of float
        Speeds [km/h] of all the runs.

    Returns
    -------
    str
        ``'every hill speed of Table 1 lifts a wheel'``, ``'the hill runs at 25 and 30 km/h
        lift a wheel (of 10, 25, 30 and 40 km/h)'`` or ``'no hill speed of Table 1 lifts a
        wheel'``.
    """
    lifted = [v for v in speeds_kmh if v in set(lifted_kmh)]
    if not lifted:
        return "no hill speed of Table 1 lifts a wheel"
    if len(lifted) == len(speeds_kmh):
        return "every hill speed of Table 1 lifts a wheel"

    def join(vs):
        s = [speed_text(v) for v in vs]
        return s[0] if len(s) == 1 else ", ".join(s[:-1]) + " and " + s[-1]

    verb = "lifts" if len(lifted) == 1 else "lift"
    run = "run" if len(lifted) == 1 else "runs"
    return f"the hill {run} at {join(lifted)} km/h {verb} a wheel (of {join(speeds_kmh)} km/h)"


def road_matters_text(envelope: Censored, point: Censored, linear: Censored) -> str:
    """End of the sentence comparing three critical speeds [km/h]: what moves them most.

    Parameters
    ----------
    envelope, point, linear : Censored
        The contact model's critical speed on the wheel envelope and on the point-contact
        road, and the linear model's on the point-contact road [km/h].

    Returns
    -------
    str
        ``': what the wheel rolls on matters more than whether it may leave the ground.'`` when
        all three are found and ``|envelope - point| > |point - linear|``; ``': whether the wheel
        may leave the ground matters more than what it rolls on.'`` when all are found and it is
        the other way round; ``'.'`` when one is censored (the gaps are not known).
    """
    if any(c.censored for c in (envelope, point, linear)):
        return "."
    if abs(envelope.value - point.value) > abs(point.value - linear.value):
        return ": what the wheel rolls on matters more than whether it may leave the ground."
    return ": whether the wheel may leave the ground matters more than what it rolls on."


__all__ += ["SCORECARD_LEAD", "scorecard_markdown"]

SCORECARD_LEAD = (
    "Which of the article's numbers this book reproduces, which it cannot, and why (computed "
    "on the {ref}`results <results-page>` page from this build's runs; \"sourced\" is our "
    "reference parameter set, \"fitted\" the set identified from Table 1, which therefore is "
    "no evidence for Table 1):")
"""The scorecard's first sentence in the reference vehicle's build."""


def scorecard_markdown(rows: Sequence[Sequence[str]] | None = None, *, name: str = "",
                       differences: Sequence[Sequence[str]] = (),
                       headline: Sequence[Sequence[str]] = ()) -> str:
    """The introduction's scorecard: the article's verdicts, or this vehicle beside the reference.

    Parameters
    ----------
    rows : sequence of 3-sequences of str, optional
        :func:`scorecard_rows`: the reference build's verdicts on the article's numbers. When
        given, the other arguments are ignored.
    name : str
        The build's set, for a build of another vehicle (``rows`` None).
    differences : sequence of 4-sequences of str
        :func:`parameter_differences` of the build's set against the reference set.
    headline : sequence of 3-sequences of str
        ``(number, this set, reference set)``: Table 1 peaks and critical speeds, as text.

    Returns
    -------
    str
        Markdown: :data:`SCORECARD_LEAD` and the verdict table, or
        :func:`beside_reference_text`, the parameter table and the headline table.
    """
    if rows is not None:
        return SCORECARD_LEAD + "\n\n" + markdown_table(SCORECARD_HEADER, rows)
    out = beside_reference_text(name, len(differences)) + "\n\n"
    if differences:
        out += markdown_table(("parameter", f"`{name}`", "reference set", "unit"),
                              differences) + "\n"
    return out + markdown_table(("headline number", f"`{name}`", "reference set"), headline)


__all__ += ["uq_brackets"]


def uq_brackets(q: Mapping | None, digits: int = 1) -> str:
    """A 5-95 % interval beside a value, ``'[19.3, 26.1]'``, whatever form it was stored in.

    Parameters
    ----------
    q : mapping or None
        :func:`trackmodel.censored.quantiles`' result (``'quantiles'`` key), or ``q5``, ``q95``
        as numbers, None or inf (not reached on the searched grid) or ``{"value", "bound",
        "censored"}`` forms; None: no interval.
    digits : int
        Decimals (default 1).

    Returns
    -------
    str
        ``'[19.3, 26.1]'``; an end not reached is ``'beyond'`` (``'beyond 60'`` when its bound
        is known), an end at or below the lowest speed searched ``'<= 1'``; ``'not studied'``
        for None.
    """
    if q is None:
        return "not studied"
    ends = ((q["quantiles"][0.05], q["quantiles"][0.95]) if "quantiles" in q
            else (q["q5"], q["q95"]))

    def one(x):
        if isinstance(x, Mapping):
            x = Censored.from_json(x)
        if isinstance(x, Censored):
            b = None if x.bound is None else f"{x.bound:g}"
            return {"exact": lambda: f"{x.value:.{digits}f}", "above": lambda: f"beyond {b}",
                    "below": lambda: f"<= {b}"}[x.flag]()
        v = math.inf if x is None else float(x)
        return f"{v:.{digits}f}" if math.isfinite(v) else "beyond"

    return f"[{one(ends[0])}, {one(ends[1])}]"


# ---- uncertainty words ----------------------------------------------------------------------
# The uncertainty page's sentences about the build's set and its priors (notebooks/uncertainty.md)

__all__ += ["uq_priors_choice", "uq_fixed_text", "uq_factors_inside", "uq_reference_position",
            "uq_lift_off_text", "uq_quantile_cell", "uq_interval_cell"]


def uq_priors_choice(file_name: str, named: bool, set_name: str, relative: bool) -> str:
    """Which priors file the uncertainty page used, and why.

    Parameters
    ----------
    file_name : str
        The priors file's name (``'reference.toml'``, ``'relative.toml'``, a user's file).
    named : bool
        True if the build named it (``make book PRIORS=...``), False if the page chose it.
    set_name : str
        The build's parameter set.
    relative : bool
        True if any factor's range is stated relative to the set's own values.

    Returns
    -------
    str
        One or two sentences (Markdown).
    """
    what = ("a range around the set's own value (a factor range, with the reason: what is "
            "typically unknown about a vehicle's published data)" if relative else
            "an absolute range, with its source")
    if named:
        return (f"The priors are `{file_name}`, named for this build (`PRIORS=`): {what}, "
                f"applied to the parameter set '{set_name}'.")
    if not relative:
        return (f"The priors are `{file_name}`: the build's set '{set_name}' has the reference "
                f"set's values (the article's vehicle), so each unknown gets {what}, for that "
                "vehicle's class.")
    return (f"The priors are `{file_name}`: the build's set '{set_name}' is not the reference "
            f"vehicle, so each unknown gets {what}; `make book PRIORS=file.toml` names another "
            "file.")


def _station_values(values: Sequence[float], scale: float, unit: str) -> str:
    v = [float(x) / scale for x in values]
    if all(x == v[0] for x in v):
        return f"{v[0]:g} {unit} at every station"
    return f"{', '.join(f'{x:g}' for x in v)} {unit} at stations 1-{len(v)}"


def uq_fixed_text(params, fields: Sequence[str], sources: Mapping[str, str]) -> str:
    """The fields the priors keep fixed, with the build's values and the set's own sources.

    Parameters
    ----------
    params : trackmodel.params.VehicleParams
        The build's set (SI units).
    fields : sequence of str
        The fixed fields (``'k'`` [N/m], ``'D'`` [N s/m], or any other field).
    sources : mapping of str to str
        The set's ``[sources]`` table (:func:`trackmodel.params.sources`).

    Returns
    -------
    str
        e.g. ``"Fixed at the values of the parameter set 'x': k = 410 kN/m at every station
        (source: ...); D = 5 kN s/m at every station (source: ...)."``; ``''`` for no field.
    """
    units = {"k": (1e3, "kN/m"), "D": (1e3, "kN s/m")}
    parts = []
    for f in fields:
        scale, unit = units.get(f, (1.0, ""))
        v = getattr(params, f)
        val = (_station_values(v, scale, unit) if isinstance(v, (tuple, list))
               else f"{float(v) / scale:g} {unit}").replace("  ", " ")
        src = sources.get(f) or "no source given in the set's file"
        parts.append(f"{f} = {val} (source: {src.strip()})")
    if not parts:
        return ""
    return f"Fixed at the values of the parameter set '{params.name}': " + "; ".join(parts) + "."


def uq_factors_inside(frame: pd.DataFrame) -> str:
    """Whether the build's own value of each factor lies inside its prior range.

    Parameters
    ----------
    frame : pandas.DataFrame
        :meth:`trackmodel.uncertainty.Priors.frame`: ``factor``, ``unit``, ``low``, ``high``
        and ``reference`` (the set's own value), in the factor's unit.

    Returns
    -------
    str
        A sentence naming every factor whose own value is outside, with value and range.
    """
    out = [r for r in frame.itertuples() if not r.low <= r.reference <= r.high]
    if not out:
        return ("The set's own value of every factor lies inside its range, so the single "
                "sourced set is one possible draw.")
    items = "; ".join(f"{r.factor} {r.reference:.4g} {r.unit} (range {r.low:.4g}-{r.high:.4g})"
                      for r in out)
    return (f"The set's own value lies outside the range of {len(out)} of {len(frame)} "
            f"factors: {items}. These priors do not describe this set, so its single value "
            "is not one of the draws below.")


def uq_reference_position(rows: Sequence[tuple], own_inside: bool = True) -> str:
    """Whether the single sourced set's value of each quantity lies in its 5-95 % interval.

    Parameters
    ----------
    rows : sequence of (str, Censored, mapping, float)
        Per quantity: its name, the set's own value (:class:`trackmodel.censored.Censored`),
        its censored quantiles (:func:`trackmodel.uncertainty.censored_quantiles`, levels
        0.05 and 0.95) and the fraction of the draws below the set's value [-].
    own_inside : bool
        Whether the set's own value of every factor lies inside its prior range
        (:func:`uq_factors_inside`); it says why a value can lie outside.

    Returns
    -------
    str
        ``'... inside the 5-95 % interval of every quantity.'`` or the quantities outside, each
        with its side and the share of the draws below it, and why.
    """
    out = []
    for name, ref, qs, frac in rows:
        lo, hi = qs["quantiles"][0.05].number, qs["quantiles"][0.95].number
        if not lo <= ref.number <= hi:
            out.append(f"{name} ({'below' if ref.number < lo else 'above'}: "
                       f"{100 * frac:.0f} % of the draws lie below it)")
    if not out:
        return ("The single sourced set's value of every quantity lies inside its 5-95 % "
                "interval.")
    why = (" The priors do not contain this set's own values (above), so the draws describe "
           "another vehicle's range." if not own_inside else
           " A 5-95 % interval leaves a tenth of the draws outside it, and the set's own values "
           "are the modes of the priors, not the medians of these quantities.")
    return (f"The single sourced set's value lies outside the 5-95 % interval of {len(out)} of "
            f"{len(rows)} quantities: " + "; ".join(out) + "." + why)


def uq_lift_off_text(qs: Mapping, lowest_table_kmh: float) -> str:
    """What the lift-off draws say about the speeds of Table 1.

    Parameters
    ----------
    qs : mapping
        The lift-off speed's censored quantiles [km/h] (levels 0.05, 0.5, 0.95;
        :func:`trackmodel.uncertainty.censored_quantiles`).
    lowest_table_kmh : float
        The lowest speed of the Table 1 peaks [km/h].

    Returns
    -------
    str
        A sentence: how many draws lift a wheel at the lowest speed searched, and whether the
        95 % quantile lies below the lowest Table 1 speed (the linear model then outside its
        assumptions before the first Table 1 speed in at least 95 % of the draws).
    """
    n, nb = qs["n"], qs["n_below"]
    head = (f"On this hill {nb} of {n} draws lift a wheel already at "
            f"{qs['below_bound']:g} km/h, the lowest speed searched" if nb else
            "On this hill no draw lifts a wheel at the lowest speed searched")
    q95 = qs["quantiles"][0.95]
    if q95.number < lowest_table_kmh:
        return (head + f"; in at least 95 % of the draws a wheel lifts off below "
                f"{lowest_table_kmh:g} km/h, the lowest speed of Table 1, so in those draws the "
                "linear model leaves its assumptions (a track that never pulls) before the "
                "first Table 1 speed.")
    return (head + f"; the 95 % quantile, {censored_text(q95)}, is not below "
            f"{lowest_table_kmh:g} km/h, so some draws keep every wheel on the ground at the "
            "lowest speed of Table 1.")


def uq_quantile_cell(key: str, c, g: float = 9.80665) -> str:
    """One quantile of the uncertainty page's table.

    Parameters
    ----------
    key : str
        Quantity name; one ending in ``kmh`` is a speed [km/h], any other a hull acceleration
        [m/s^2].
    c : trackmodel.censored.Censored
        The quantile (or the single sourced value), in that unit.
    g : float
        Standard gravity [m/s^2] for the value in g.

    Returns
    -------
    str
        ``'23.6'``, ``'not reached up to 60'``, ``'at or below 1 (the lowest speed
        searched)'`` (speeds, km/h implied) or ``'35.61 (+3.63 g)'``.
    """
    if "kmh" in key:
        return censored_text(c, unit="")
    return f"{c.value:.2f} ({c.value / g:+.2f} g)"


def uq_interval_cell(key: str, qs: Mapping, g: float = 9.80665) -> str:
    """A 5-95 % interval in a table cell: ``'[19.3, not reached up to 60]'``.

    Parameters
    ----------
    key : str
        Quantity name (a speed [km/h] if it ends in ``kmh``, else a hull acceleration
        [m/s^2]).
    qs : mapping
        Its censored quantiles (:func:`trackmodel.uncertainty.censored_quantiles`, levels 0.05
        and 0.95).
    g : float
        Standard gravity [m/s^2] (unused for speeds).

    Returns
    -------
    str
        Both ends as :func:`uq_quantile_cell` gives them, an acceleration without its value in
        g (``'[-13.19, -10.55]'``).
    """
    ends = [uq_quantile_cell(key, qs["quantiles"][x], g).split(" (")[0] if "kmh" not in key
            else uq_quantile_cell(key, qs["quantiles"][x], g) for x in (0.05, 0.95)]
    return f"[{ends[0]}, {ends[1]}]"


# ---- vehicle and response words (model pages) ---------------------------------------------------
# The sentences of the derivation, standard-inputs, hill, terrain and frequency pages about the
# vehicle and its response: each computed from the build's parameter set or the run's data.

DAMPING_LIGHT = 0.2
"""A mode with damping ratio below this is called lightly damped [-]."""

DAMPING_HEAVY = 0.7
"""A mode with damping ratio from this up to 1 is called heavily damped (between
:data:`DAMPING_LIGHT` and this: moderately damped; 1 and above: overdamped) [-]."""

__all__ += ["DAMPING_LIGHT", "DAMPING_HEAVY", "count_word", "damping_word",
            "damping_thresholds_text", "stations_text", "damper_stations", "range_text",
            "modes_text", "overdamped_text", "stiffness_ratio_text", "knot_event_text",
            "overshoots", "settling_text", "spacing_text", "node_text", "wheel_hop_text",
            "same_word", "set_features_text", "printed_effects_text", "lift_off_text",
            "dampers_clause", "step_kick_text", "HILL_KNOTS", "wheel_follow_text",
            "mode_shapes_text", "notch_frequencies", "notches_text",
            "after_text", "limits_text", "contact_text"]

_NUMBER_WORDS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine",
                 "ten")


def count_word(n: int) -> str:
    """``'two'`` for 2: the count in words up to ten, in digits above (``'12'``).

    Parameters
    ----------
    n : int
        The count, >= 0.

    Returns
    -------
    str
        The count as a page writes it (``'no'`` for 0).
    """
    n = int(n)
    return _NUMBER_WORDS[n] if 0 <= n < len(_NUMBER_WORDS) else str(n)


def damping_word(zeta: float) -> str:
    """How damped a mode of damping ratio ``zeta`` [-] is.

    Parameters
    ----------
    zeta : float
        Damping ratio [-], finite.

    Returns
    -------
    str
        ``'unstable'`` (zeta < 0), ``'lightly damped'`` (< :data:`DAMPING_LIGHT`),
        ``'moderately damped'`` (< :data:`DAMPING_HEAVY`), ``'heavily damped'`` (< 1) or
        ``'overdamped'`` (>= 1).
    """
    z = float(zeta)
    if not math.isfinite(z):
        raise field_error("zeta", zeta, "a finite damping ratio")
    if z < 0:
        return "unstable"
    if z < DAMPING_LIGHT:
        return "lightly damped"
    if z < DAMPING_HEAVY:
        return "moderately damped"
    return "heavily damped" if z < 1 else "overdamped"


def damping_thresholds_text() -> str:
    """The thresholds of :func:`damping_word`, as the pages state them."""
    return (f"lightly damped below zeta = {DAMPING_LIGHT:g}, moderately damped below "
            f"{DAMPING_HEAVY:g}, heavily damped below 1")


def _join(items: Sequence[str]) -> str:
    items = list(items)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def stations_text(stations: Iterable[int], n: int = 5) -> str:
    """Stations named as a page writes them, from 0-based indices (0 = station 1).

    Parameters
    ----------
    stations : iterable of int
        0-based station indices (any order, repeats ignored).
    n : int
        Number of stations of the vehicle (default 5).

    Returns
    -------
    str
        ``'no station'``, ``'every station'``, ``'station 3'``, ``'stations 1 and 5'``,
        ``'stations 2-4'`` (three or more consecutive), ``'stations 1-3 and 5'``.
    """
    s = sorted({int(i) + 1 for i in stations})
    if not s:
        return "no station"
    if len(s) == n:
        return "every station"
    if len(s) == 1:
        return f"station {s[0]}"
    runs, start = [], s[0]
    for a, b in zip(s, s[1:] + [None]):
        if b != a + 1:
            runs.append((start, a))
            start = b
    parts = []
    for lo, hi in runs:
        if hi - lo >= 2:
            parts.append(f"{lo}-{hi}")
        else:
            parts.extend(str(x) for x in range(lo, hi + 1))
    return "stations " + _join(parts)


def damper_stations(D: Sequence[float]) -> list[int]:
    """The stations that carry a suspension damper.

    Parameters
    ----------
    D : sequence of float
        Suspension damping per station [N s/m].

    Returns
    -------
    list of int
        0-based indices (0 = station 1) of the stations whose ``D`` is above zero.
    """
    return [i for i, d in enumerate(D) if float(d) > 0]


def _sig(x: float, digits: int = 2) -> str:
    """``x`` to ``digits`` significant figures, without exponent for page-sized numbers."""
    x = float(x)
    if x == 0:
        return "0"
    d = max(digits - 1 - int(math.floor(math.log10(abs(x)))), 0)
    return f"{round(x, d):.{d}f}"


def _g(x: float, digits: int = 3) -> str:
    """``x`` to ``digits`` significant figures, trailing zeros dropped (``0.6``, ``20``)."""
    return f"{float(f'{float(x):.{digits}g}'):g}"


def range_text(values: Iterable[float], digits: int = 3, unit: str = "") -> str:
    """``'29.7 Hz'`` or ``'22.9-23.6 Hz'``: the range of values to ``digits`` significant figures.

    Parameters
    ----------
    values : iterable of float
        Finite values (at least one).
    digits : int
        Significant figures (default 3).
    unit : str
        Unit appended (text only).

    Returns
    -------
    str
        One value when the smallest and largest print alike, else ``'lo-hi'``.
    """
    a = np.asarray(list(values), float)
    if not a.size or not np.all(np.isfinite(a)):
        raise field_error("values", a.tolist(), "one or more finite numbers")
    lo, hi = _sig(a.min(), digits), _sig(a.max(), digits)
    u = f" {unit}" if unit else ""
    return (lo if lo == hi else f"{lo}-{hi}") + u


def modes_text(table: pd.DataFrame) -> str:
    """The sentence on the oscillatory modes: frequency, damping ratio and damping word.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`trackmodel.frequency.mode_table`: columns ``label``, ``f_n_Hz`` [Hz], ``zeta``.

    Returns
    -------
    str
        e.g. ``'The pitch mode lies at 1.18 Hz (zeta = 0.51, moderately damped) and the bounce
        mode at 1.99 Hz (zeta = 0.42, moderately damped); the wheels hop at 29.7 Hz in three
        modes (zeta = 0.088, lightly damped).'``
    """
    hull = table[table["label"] != "wheel hop"]
    hop = table[table["label"] == "wheel hop"]
    parts = [f"the {r.label} mode {'lies ' if j == 0 else ''}at {_sig(r.f_n_Hz, 3)} Hz "
             f"(zeta = {_sig(r.zeta, 2)}, {damping_word(r.zeta)})"
             for j, r in enumerate(hull.itertuples())]
    head = _join(parts) if parts else "no hull mode oscillates"
    if len(hop):
        words = sorted({damping_word(z) for z in hop["zeta"]})
        n = len(hop)
        tail = (f"the wheels hop at {range_text(hop['f_n_Hz'], 3, 'Hz')} in "
                f"{count_word(n)} mode{'s' if n > 1 else ''} "
                f"(zeta = {range_text(hop['zeta'], 2)}, {' to '.join(words)})")
    else:
        tail = "no wheel-hop mode oscillates"
    text = f"{head}; {tail}."
    return text[0].upper() + text[1:]


def overdamped_text(od: Mapping, D: Sequence[float], M_w: Sequence[float]) -> str:
    """The sentence on the overdamped motions (real eigenvalues) and where the dampers are.

    Parameters
    ----------
    od : mapping
        :func:`trackmodel.frequency.overdamped_stations`: ``real_eigenvalues`` [1/s],
        ``stations`` (0-based).
    D : sequence of float
        Suspension damping per station [N s/m].
    M_w : sequence of float
        Unsprung mass per station [kg].

    Returns
    -------
    str
        e.g. ``'Stations 1 and 5 are overdamped (four real eigenvalues): each carries a
        suspension damper, 20 kN s/m on a wheel of 60.7 kg.'`` or ``'No motion is overdamped:
        every eigenvalue is complex, so every mode oscillates.'``
    """
    n = len(od["real_eigenvalues"])
    if n == 0:
        return "No motion is overdamped: every eigenvalue is complex, so every mode oscillates."
    st = list(od["stations"])
    ev = f"{count_word(n)} real eigenvalue{'s' if n > 1 else ''}"
    if not st:
        return f"The hull's motion is overdamped in {ev}; no station's wheel dominates them."
    name = stations_text(st, len(D))
    verb = "is" if len(st) == 1 else "are"
    text = f"{name[0].upper() + name[1:]} {verb} overdamped ({ev})"
    damped = set(damper_stations(D))
    if set(st) <= damped:
        d = _join(sorted({_g(D[i] / 1e3) for i in st})) + " kN s/m"
        m = _join(sorted({_g(M_w[i]) for i in st})) + " kg"
        each = "each carries" if len(st) > 1 else "it carries"
        return f"{text}: {each} a suspension damper, {d} on a wheel of {m}."
    return f"{text}; {stations_text(sorted(set(st) - damped), len(D))} without a suspension damper."


def stiffness_ratio_text(K_w: Sequence[float], k: Sequence[float]) -> str:
    """``'18 times'``: how many times the suspension spring the track is, station by station.

    Parameters
    ----------
    K_w, k : sequence of float
        Track and suspension stiffness per station [N/m] (``k > 0``).

    Returns
    -------
    str
        ``'N times'`` (two significant figures) or ``'N-M times'`` when the stations differ.
    """
    r = np.asarray(K_w, float) / np.asarray(k, float)
    return range_text(r, 2) + " times"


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


def spacing_text(L: Sequence[float]) -> str:
    """The wheel-base filtering clause: station spacing and the wavelengths that cancel.

    Parameters
    ----------
    L : sequence of float
        Station positions, front first [m].

    Returns
    -------
    str
        MyST Markdown (math as ``{math}`` roles, for ``{glue:md}``). Evenly spaced (within 1 mm):
        ``'for five stations 0.6 m apart, road wavelengths V/f near 3/k m, k not a multiple of
        5'``; otherwise the spacing range and the same rule for the mean spacing, said to hold
        only approximately.
    """
    d = -np.diff(np.asarray(L, float))
    n = d.size + 1
    s = float(d.mean())
    rule = (f"road wavelengths {{math}}`V/f` near {{math}}`{_g(n * s)}/k` m, {{math}}`k` not a "
            f"multiple of {n}")
    if np.ptp(d) <= 1e-3:
        return f"for {count_word(n)} stations {_g(s)} m apart, {rule}"
    return (f"for {count_word(n)} stations {_g(d.min())} to {_g(d.max())} m apart (unevenly, "
            f"so only approximately: the mean spacing is {_g(s)} m), {rule}")


def node_text(d: Mapping) -> str:
    """How a hull mode moves the hull, from its drawing (:func:`trackmodel.frequency.mode_shape_on_vehicle`).

    Parameters
    ----------
    d : mapping
        ``label``, ``hull_x`` (front end, rear end) [m] and ``hull_y`` their displacements [m];
        the hull is rigid, so its displacement is linear in ``x``.

    Returns
    -------
    str
        ``'the pitch mode rotating about a point 0.05 m behind the centroid'`` when the node is
        on the hull, else ``'the bounce mode moving the whole hull one way, its rear end 91 % as
        far as its front end'``.
    """
    (xf, xr), (yf, yr) = d["hull_x"], d["hull_y"]
    lab = d["label"]
    if yf * yr < 0:
        x0 = xf + yf * (xr - xf) / (yf - yr)          # where the rigid hull's line crosses 0
        where = ("at the centroid" if abs(x0) < 5e-3 else
                 f"{abs(x0):.2f} m {'ahead of' if x0 > 0 else 'behind'} the centroid")
        return f"the {lab} mode rotating about a point {where}"
    big, small, nb, ns = (yf, yr, "front", "rear") if abs(yf) >= abs(yr) else (yr, yf, "rear", "front")
    if big == 0:
        return f"the {lab} mode leaving the hull still"
    if abs(small) >= 0.995 * abs(big):
        return f"the {lab} mode moving the whole hull evenly (its ends within 1 % of each other)"
    return (f"the {lab} mode moving the whole hull one way, its {ns} end "
            f"{100 * abs(small) / abs(big):.0f} % as far as its {nb} end")


def wheel_hop_text(m: Mapping, share: float = 0.15) -> str:
    """Which stations the wheel-hop modes move, and how little of their energy is the hull's.

    Parameters
    ----------
    m : mapping
        :func:`trackmodel.frequency.modes`: ``label`` and ``energy`` (7, n_modes), the kinetic
        energy shares of ``[y_o, theta, y_w1..y_w5]`` [-].
    share : float
        A station is named when its wheel holds more than this share of a wheel-hop mode [-]
        (default 0.15, :data:`trackmodel.frequency.DOMINANT_SHARE`).

    Returns
    -------
    str
        ``'the wheel-hop modes moving stations 2-4 against a hull that holds at most 0.1 % of
        their kinetic energy'``, or ``'no wheel-hop mode (every wheel motion is overdamped)'``.
    """
    e = np.asarray(m["energy"], float)
    hop = [j for j, lab in enumerate(m["label"]) if lab == "wheel hop"]
    if not hop:
        return "no wheel-hop mode (every wheel motion is overdamped)"
    st = sorted({int(i) for j in hop for i in np.where(e[2:, j] > share)[0]})
    hull = max(float(e[0, j] + e[1, j]) for j in hop)
    return (f"the wheel-hop mode{'s' if len(hop) > 1 else ''} moving {stations_text(st, e.shape[0] - 2)} "
            f"against a hull that holds at most {_g(100 * hull, 2)} % of "
            f"{'their' if len(hop) > 1 else 'its'} kinetic energy")


def same_word(values: Sequence[float], rtol: float = 1e-9) -> bool:
    """Whether every value equals the first (springs, wheels alike).

    Parameters
    ----------
    values : sequence of float
        Values of one quantity per station [any unit].
    rtol : float
        Relative tolerance [-] (default 1e-9).

    Returns
    -------
    bool
        True when every value is within ``rtol`` of the first, relative to the largest.
    """
    a = np.asarray(values, float)
    return bool(np.all(np.abs(a - a[0]) <= rtol * max(np.max(np.abs(a)), 1e-300)))


def set_features_text(p) -> str:
    """The features of a set on which the printed forms of the article are ambiguous.

    Parameters
    ----------
    p : VehicleParams
        The parameter set (``L`` [m], ``k`` [N/m], ``D`` [N s/m], ``M_w`` [kg], ``K_w`` [N/m],
        ``D_w`` [N s/m]).

    Returns
    -------
    str
        MyST Markdown (math as ``{math}`` roles, for ``{glue:md}``), e.g. ``'its station 3 sits
        under the centroid (L_3 = 0), its springs are equal, its dampers are at stations 1 and 5
        and its wheels are alike (equal M_w, K_w and D_w)'``.
    """
    L3 = float(p.L[2])
    s3 = ("sits under the centroid ({math}`L_3 = 0`)" if abs(L3) < 1e-9 else
          f"sits {abs(L3):.3g} m {'ahead of' if L3 > 0 else 'behind'} the centroid")
    springs = "equal" if same_word(p.k) else "unequal"
    alike = same_word(p.M_w) and same_word(p.K_w) and same_word(p.D_w)
    dampers = stations_text(damper_stations(p.D), len(p.D))
    return (f"its station 3 {s3}, its springs are {springs}, its dampers are at {dampers} and "
            f"its wheels are {'alike' if alike else 'not alike'} "
            f"({'equal' if alike else 'unequal'} {{math}}`M_w`, {{math}}`K_w` and {{math}}`D_w`)")


def printed_effects_text(effects: pd.DataFrame, tol_pct: float = 0.05) -> str:
    """What the printed differences do to the peaks, counted from the effects table.

    Parameters
    ----------
    effects : pandas.DataFrame
        One row per printed difference: ``stable`` (``'yes'`` or ``'no, ...'``),
        ``min accel change [%]`` and ``max accel change [%]`` (NaN when unstable).
    tol_pct : float
        A difference changing neither extremum by more than this [%] has no effect.

    Returns
    -------
    str
        e.g. ``'6 of the 8 printed differences change neither peak by more than 0.05 %, 1
        changes them by up to 0.15 % and 1 makes the model unstable'``.
    """
    unstable = ~effects["stable"].astype(str).str.startswith("yes")
    ch = effects[["min accel change [%]", "max accel change [%]"]].abs().max(axis=1)
    none = (~unstable) & (ch <= tol_pct)
    some = (~unstable) & (ch > tol_pct)
    n = len(effects)
    parts = [f"{int(none.sum())} of the {n} printed differences change neither peak by more "
             f"than {tol_pct:g} %"]
    if some.any():
        k = int(some.sum())
        parts.append(f"{k} change{'s' if k == 1 else ''} them by up to {_sig(ch[some].max(), 2)} %")
    if unstable.any():
        k = int(unstable.sum())
        parts.append(f"{k} make{'s' if k == 1 else ''} the model unstable")
    return _join(parts)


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
        ``'at every speed shown (already at 1 km/h, the lowest speed searched)'``, ``'above
        23.4 km/h'`` or ``'at no speed up to 60 km/h'``.
    """
    if c.flag == "below":
        return f"at every speed shown (already at {_g(c.bound)} km/h, the lowest speed searched)"
    if c.flag == "above":
        return f"at no speed up to {_g(c.bound)} km/h"
    return f"above {_g(c.value)} km/h"


def dampers_clause(D: Sequence[float]) -> str:
    """What takes the energy out of the suspension.

    Parameters
    ----------
    D : sequence of float
        Suspension damping per station [N s/m].

    Returns
    -------
    str
        ``'the suspension dampers at stations 1 and 5 and the track damping'``, ``'... at every
        station and ...'``, or ``'the track damping alone (no station carries a suspension
        damper)'``.
    """
    st = damper_stations(D)
    if not st:
        return "the track damping alone (no station carries a suspension damper)"
    return (f"the suspension damper{'s' if len(st) > 1 else ''} at {stations_text(st, len(D))} "
            "and the track damping")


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


def mode_shapes_text(shapes: Sequence[Mapping], m: Mapping) -> str:
    """What the drawn mode shapes show: each hull mode's motion (:func:`node_text`) and the
    wheel-hop modes (:func:`wheel_hop_text`).

    Parameters
    ----------
    shapes : sequence of mapping
        :func:`trackmodel.frequency.mode_shape_on_vehicle` for every oscillatory mode.
    m : mapping
        :func:`trackmodel.frequency.modes` of the same set.

    Returns
    -------
    str
        e.g. ``'the pitch mode rotating about a point at the centroid, the bounce mode moving
        the whole hull one way, ... and the wheel-hop modes moving stations 2-4 against ...'``.
    """
    return _join([node_text(d) for d in shapes if d["label"] != "wheel hop"]
                 + [wheel_hop_text(m)])


def notch_frequencies(f, ratio, below: float = 0.5, f_max: float | None = None) -> list[float]:
    """The notches of a transmissibility: local minima of its ratio to the in-phase limit.

    Parameters
    ----------
    f : array_like
        Frequencies [Hz], ascending.
    ratio : array_like
        ``|H(f; V)| / |H_in_phase(f)|`` at ``f`` [-].
    below : float
        Only minima deeper than this ratio count (default 0.5: the inputs cancel to less than
        half) [-].
    f_max : float, optional
        Highest frequency searched [Hz].

    Returns
    -------
    list of float
        Frequencies of the notches [Hz], ascending (grid points; no interpolation).
    """
    f = np.asarray(f, float)
    r = np.asarray(ratio, float)
    i = np.where((r[1:-1] < r[:-2]) & (r[1:-1] <= r[2:]) & (r[1:-1] < below))[0] + 1
    if f_max is not None:
        i = i[f[i] <= f_max]
    return [float(x) for x in f[i]]


def notches_text(notches: Sequence[float], f_even: float) -> str:
    """The notches found beside those of equal stations evenly spaced (multiples of ``f_even``).

    Parameters
    ----------
    notches : sequence of float
        Notch frequencies [Hz] (:func:`notch_frequencies`).
    f_even : float
        ``V / (N s)`` [Hz]: the first notch of ``N`` equal stations ``s`` apart at speed ``V``.

    Returns
    -------
    str
        e.g. ``'equal stations would put them at the multiples of 2.31 Hz; this set's lie at
        1.75, 4.35, 7.23 and 10.0 Hz'`` or ``'...; this set shows none that deep'``.
    """
    head = f"equal stations would put them at the multiples of {_sig(f_even, 3)} Hz"
    if not notches:
        return f"{head}; this set shows none that deep"
    return f"{head}; this set's lie at {_join([_sig(x, 3) for x in notches])} Hz"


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


# ---- random-terrain words ----
# Sentences of the random-terrain page (ISO 8608 roads, 6 W ride-limited speeds, lift-off):
# each claim about the seeds, the spectral route and which of lift-off and 6 W comes first is
# worded from the run's own numbers.

__all__ += ["road_classes_text", "seed_range_text", "seed_scatter_text", "interpolation_text",
            "lift_first_text", "band_trend_text"]


def road_classes_text(classes: Sequence[str]) -> str:
    """ISO 8608 classes named for a sentence: ``'class D'``, ``'classes D-H'``, ``'classes B and D'``.

    Parameters
    ----------
    classes : sequence of str
        Class letters (at least one), in any order.

    Returns
    -------
    str
        One class; a run of two or more consecutive letters as ``'D-H'``, else the letters
        listed (``'classes B, D and F'``).
    """
    c = sorted(set(classes))
    if not c:
        raise field_error("classes", "none", "one or more class letters", fmt="s")
    if len(c) == 1:
        return f"class {c[0]}"
    if len(c) > 2 and all(ord(b) - ord(a) == 1 for a, b in zip(c, c[1:])):
        return f"classes {c[0]}-{c[-1]}"
    return f"classes {_join(c)}"


def seed_range_text(cs: Sequence[Censored], digits: int = 3) -> str:
    """One table cell for a speed found on several seeds, some of them censored.

    Parameters
    ----------
    cs : sequence of Censored
        One value per seed, in the table's unit (the unit is in the column heading).
    digits : int
        Significant figures of the found values (default 3).

    Returns
    -------
    str
        ``'38.1-46.1'`` (every seed found), ``'not reached up to 100'`` or ``'at or below 2 (the
        lowest speed searched)'`` (every seed alike), else the found range followed by the
        censored counts: ``'24.2-29.2; 2 of 5 not reached up to 100'``.
    """
    cs = list(cs)
    n = len(cs)
    found = [c.value for c in cs if c.flag == "exact"]
    parts = [range_text(found, digits)] if found else []
    for flag, pick in (("below", max), ("above", min)):
        k = sum(c.flag == flag for c in cs)
        if k:
            c = Censored(flag, bound=pick(c.bound for c in cs if c.flag == flag))
            parts.append(censored_text(c, "", 1) if k == n else
                         f"{k} of {n} {censored_text(c, '', 1)}")
    return "; ".join(parts)


def seed_scatter_text(diff_pct: Sequence[float], road_m: Sequence[float], window_s: float,
                      longest_m: float = 90.0) -> str:
    """How far the seeds' 6 W speeds lie from the spectral route's, and how much road they see.

    Parameters
    ----------
    diff_pct : sequence of float
        Per seed and class where both were found: seed / spectral - 1 [%].
    road_m : sequence of float
        The road one measuring window covers at those speeds [m].
    window_s : float
        The measuring window [s].
    longest_m : float
        The longest wavelength of the road band [m] (default 90, ISO 8608's 0.011 cycle/m).

    Returns
    -------
    str
        A sentence: ``'The seeds lie -6.2 to +13.7 % from the spectral route; at their
        ride-limited speeds a 20 s window covers 17-233 m of road, against wavelengths up to
        90 m.'``, or that no class allows the comparison.
    """
    if not len(diff_pct):
        return ("No class reaches 6 W both on a seed and on the spectral route, so the seeds "
                "cannot be set against it.")
    return (f"The seeds lie {pct_range(diff_pct)} from the spectral route; at their "
            f"ride-limited speeds a {window_s:g} s window covers {range_text(road_m, 2)} m of "
            f"road, against wavelengths up to {longest_m:g} m.")


def interpolation_text(diff_pct: Sequence[float], n_speeds: int) -> str:
    """What interpolating between the simulated speeds does to a 6 W speed, measured.

    Parameters
    ----------
    diff_pct : sequence of float
        Per class where the spectral route reaches 6 W: the speed interpolated between the
        simulated speeds on the spectral power, against the spectral route's own root [%].
    n_speeds : int
        Number of simulated speeds.

    Returns
    -------
    str
        A sentence: ``'Applied to the spectral route, the log-log interpolation between the 14
        simulated speeds moves its 6 W speed by -0.3 to +1.4 %.'``, or that it is not measured.
    """
    if not len(diff_pct):
        return (f"No class reaches 6 W on the spectral route, so the error of the log-log "
                f"interpolation between the {n_speeds} simulated speeds is not measured here.")
    return (f"Applied to the spectral route, the log-log interpolation between the {n_speeds} "
            f"simulated speeds moves its 6 W speed by {pct_range(diff_pct)}.")


def _lift_order(lift: Censored, ride: Censored) -> str:
    """``'lift'`` if a wheel surely lifts below the 6 W speed, ``'ride'`` if surely not, else
    ``'open'`` (the sampled speeds cannot order the two)."""
    if ride.flag == "exact" and lift.flag != "above" and lift.bound_or_value < ride.value:
        return "lift"
    if lift.flag == "above" or (lift.flag == "exact" and lift.value > ride.bound_or_value):
        return "ride"
    return "open"


def lift_first_text(ride: Mapping[str, Sequence[Censored]], lift: Mapping[str, Sequence[Censored]],
                    top_kmh: float) -> str:
    """Which comes first per road class and seed: a wheel lifting off, or 6 W at the driver.

    Parameters
    ----------
    ride : mapping of str to sequence of Censored
        Per class, the 6 W speed of each seed [km/h].
    lift : mapping of str to sequence of Censored
        Per class, the lift-off speed of the same seeds [km/h].
    top_kmh : float
        The top speed simulated [km/h].

    Returns
    -------
    str
        One or two sentences: no class reaches 6 W; a wheel lifts first in every class that
        does (the linear model does not hold at the ride-limited speed, a unilateral contact is
        needed); or the classes split into those where it lifts first on every seed and those
        where, on at least one seed, 6 W comes first or the speeds cannot order the two.
    """
    reach, first = [], []
    for c, rs in ride.items():
        orders = [_lift_order(lc, rc) for lc, rc in zip(lift[c], rs) if rc.flag != "above"]
        if orders:
            reach.append(c)
            if all(o == "lift" for o in orders):
                first.append(c)
    top = f"{top_kmh:g} km/h"
    if not reach:
        return (f"No class reaches 6 W below {top} on any seed: on these roads the ride limit "
                "lies above the speeds simulated.")
    rest = [c for c in reach if c not in first]
    lifted = ("a wheel lifts first, at a lower speed, on every seed: by the linear model's own "
              "test, the NRMM ride-limited speed")
    other = ("on at least one seed 6 W comes before a wheel lifts, or the speeds simulated "
             "cannot order the two")
    if not rest:
        return (f"In every class that reaches 6 W below {top} ({road_classes_text(reach)}), "
                f"{lifted} on these roads lies where the model no longer holds, and a model with "
                "wheel lift-off (a unilateral track contact) would be needed to predict it.")
    if not first:
        return (f"In every class that reaches 6 W below {top} ({road_classes_text(reach)}), "
                f"{other}: there the linear model's ride-limited speed is not ruled out by its "
                "own lift-off test.")
    return (f"In {road_classes_text(first)}, {lifted} lies where the model no longer holds; "
            f"in {road_classes_text(rest)}, {other}.")


def band_trend_text(width_pct: Sequence[float], v_kmh: Sequence[float], window_s: float) -> str:
    """How the band over the seeds changes from the lowest to the highest speed, and the road
    a measuring window covers at each.

    Parameters
    ----------
    width_pct : sequence of float
        The band's width (largest minus smallest seed) relative to the spectral value, at the
        lowest and the highest speed [%].
    v_kmh : sequence of float
        The lowest and the highest speed [km/h].
    window_s : float
        The measuring window [s].

    Returns
    -------
    str
        ``'the bands, which narrow as the speed grows (54 % of the spectral value at 2 km/h,
        6.1 % at 100 km/h): 20 s covers 11 m of road at 2 km/h and 556 m at 100 km/h'``;
        ``'widen'`` or ``'keep their width'`` where the numbers say so (to two significant
        figures).
    """
    (w0, w1), (v0, v1) = width_pct, v_kmh
    a, b = _sig(w0, 2), _sig(w1, 2)
    word = ("keep their width" if a == b else "narrow" if w1 < w0 else "widen")
    road = [_sig(v / 3.6 * window_s, 2) for v in (v0, v1)]
    return (f"the bands, which {word} as the speed grows ({a} % of the spectral value at "
            f"{v0:g} km/h, {b} % at {v1:g} km/h): {window_s:g} s covers {road[0]} m of road at "
            f"{v0:g} km/h and {road[1]} m at {v1:g} km/h")


def crossing_switches_text(speed_kmh: float, n_switches: int, first, airborne_s: float,
                           bump_hits: int) -> str:
    """One crossing of the contact model in words: its switches, the first wheel to leave the
    ground, the summed airborne time and the bump-stop hits.

    Parameters
    ----------
    speed_kmh : float
        The speed [km/h].
    n_switches : int
        Number of switches (contact and stop) of the crossing.
    first : tuple of (int, float, float) or None
        The first lift-off: station (1-5), instant [s] and that station's distance from the foot
        of the block [m]; ``None`` if no wheel leaves the ground.
    airborne_s : float
        Time off the ground summed over the stations [s].
    bump_hits : int
        Number of bump-stop engagements, all stations.

    Returns
    -------
    str
        ``'At 10 km/h the crossing has **12 switches**; the first wheel to leave the ground is
        station 1, at t = 0.2000 s, +0.300 m from the foot of the block. The wheels are off the
        ground for 0.400 s in total (summed over the stations); the bump stops engage 0
        times.'``, or ``'...; no wheel leaves the ground. ...'``.
    """
    head = f"At {speed_kmh:g} km/h the crossing has **{n_switches} switches**"
    if first is None:
        head += "; no wheel leaves the ground"
    else:
        st, t, x = first
        head += (f"; the first wheel to leave the ground is station {int(st)}, at t = {t:.4f} s, "
                 f"{x:+.3f} m from the foot of the block")
    return (head + f". The wheels are off the ground for {airborne_s:.3f} s in total (summed "
            f"over the stations); the bump stops engage {int(bump_hits)} times.")


__all__ += ["crossing_switches_text"]


def crossing_look_text(lift_offs: int) -> str:
    """What to look at in a crossing figure of the contact page (road, wheels, track forces).

    Parameters
    ----------
    lift_offs : int
        Number of times a wheel leaves the ground in the crossing (all stations).

    Returns
    -------
    str
        ``'Look at the grey curve going below zero where the red one is held at zero and the
        wheel lifts clear of the road.'`` or ``'No wheel leaves the ground at this speed.'``.
    """
    if not lift_offs:
        return "No wheel leaves the ground at this speed."
    return ("Look at the grey curve going below zero where the red one is held at zero and the "
            "wheel lifts clear of the road.")


def landing_look_text(landings: int) -> str:
    """Where a crossing figure of the contact page shows the landings.

    Parameters
    ----------
    landings : int
        Number of times a wheel lands in the crossing (all stations).

    Returns
    -------
    str
        ``'Look at the track-force spikes where a wheel lands.'`` or ``'No wheel lands at this
        speed.'``.
    """
    if not landings:
        return "No wheel lands at this speed."
    return "Look at the track-force spikes where a wheel lands."


def accel_look_text(n_switches: int) -> str:
    """What to look at in a hull-acceleration figure of the contact page.

    Parameters
    ----------
    n_switches : int
        Number of switches (contact and stop) of the crossing.

    Returns
    -------
    str
        ``'Look at where the two curves part: from the first switch on.'`` or ``'Nothing
        switches at this speed, so the two models give one curve.'``.
    """
    if n_switches:
        return "Look at where the two curves part: from the first switch on."
    return "Nothing switches at this speed, so the two models give one curve."


__all__ += ["crossing_look_text", "landing_look_text", "accel_look_text"]


# ---- results and AMCP pages: the clauses the pages glued from inline text --------------------

__all__ += ["is_sourced_build", "build_set_words", "lift_validity_clause", "track_pull_clause",
            "unmatched_columns_text", "lift_numbers_clause", "contact_trends_text",
            "priors_4g_clause", "numerics_text"]


def is_sourced_build(name: str, file: str) -> bool:
    """Whether a build uses the shipped, sourced reference set (the article's vehicle).

    Parameters
    ----------
    name : str
        The build's set (:func:`booktools.build_params` ``name``).
    file : str
        The user's file name, or ``'shipped'`` for a shipped set.

    Returns
    -------
    bool
        True only for the shipped set named ``reference``.
    """
    return name == "reference" and file == "shipped"


def build_set_words(name: str, file: str) -> tuple[str, str]:
    """Which parameter set a page's headline tables use, and how the prose names it.

    Parameters
    ----------
    name : str
        The build's set (:func:`booktools.build_params` ``name``).
    file : str
        The user's file name, or ``'shipped'`` for a shipped set.

    Returns
    -------
    tuple of str
        ``(which, this)``: the end of "Tables 1-3 and the critical speeds below ...", and the
        set's name in prose: ``'the sourced set'`` for the shipped reference set, otherwise
        ``"this build's set `name`"`` (and the file it was read from, in ``which``).
    """
    if is_sourced_build(name, file):
        return ("use the *sourced* `reference` set: every unpublished value chosen from a "
                "stated public source, none fitted to the article (see the parameters page)",
                "the sourced set")
    which = (f"use this build's set `{name}`"
             + (f", read from the file `{file}`" if file != "shipped" else "")
             + ", not the shipped reference set; the parameters page shows which values it sets")
    return which, f"this build's set `{name}`"


def lift_validity_clause(lifted: bool) -> str:
    """What a lifted wheel means for Table 1: a clause after :func:`runs_lift_text`.

    Parameters
    ----------
    lifted : bool
        Whether any hill run of the table lifts a wheel.

    Returns
    -------
    str
        ``" (some station's total track force turns tensile), so the linear model (and the
        article's) is outside its validity there"``, or ``''`` when no wheel lifts.
    """
    if not lifted:
        return ""
    return (" (some station's total track force turns tensile), so the linear model (and the "
            "article's) is outside its validity there")


def track_pull_clause(lifted: bool) -> str:
    """What a lifted wheel means for the linear model's answers (after :func:`runs_lift_text`).

    Parameters
    ----------
    lifted : bool
        Whether any hill run lifts a wheel.

    Returns
    -------
    str
        ``', so there its answers describe a vehicle whose track could pull'``, or ``''``.
    """
    return ", so there its answers describe a vehicle whose track could pull" if lifted else ""


def unmatched_columns_text(no_run: Sequence[float], no_col: Sequence[float]) -> str:
    """The printed columns without a run and the runs without a printed column [km/h].

    Parameters
    ----------
    no_run : sequence of float
        Printed speeds [km/h] that have no run.
    no_col : sequence of float
        Run speeds [km/h] that have no printed column.

    Returns
    -------
    str
        ``'; the printed 30 km/h column(s) have no terrain run, and our 50 km/h run(s) have no
        printed column'``, either half alone, or ``''`` when every column matches a run.
    """
    out = (f"; the printed {', '.join(speed_text(v) for v in no_run)} km/h column(s) have no "
           "terrain run" if no_run else "")
    return out + (f", and our {', '.join(speed_text(v) for v in no_col)} km/h run(s) have no "
                  "printed column" if no_col else "")


def lift_numbers_clause(any_lift: bool) -> str:
    """What a lift-off within the speeds searched means for the speed plots' numbers.

    Parameters
    ----------
    any_lift : bool
        Whether a wheel lifts within the speeds searched on some input.

    Returns
    -------
    str
        ``', so every number to the right of those speeds belongs to a model that no longer
        describes the vehicle'``, or ``''``.
    """
    if not any_lift:
        return ""
    return (", so every number to the right of those speeds belongs to a model that no longer "
            "describes the vehicle")


def contact_trends_text(grows: bool, falls: bool) -> str:
    """Whether the article's two trends over the hill hold in the contact model too.

    Parameters
    ----------
    grows : bool
        The contact model's peak acceleration grows with the speed.
    falls : bool
        Its settling time falls with the speed.

    Returns
    -------
    str
        ``'hold too'``, or ``'do not both hold (peak grows: holds; settling falls: does **not**
        hold)'`` naming each.
    """
    if grows and falls:
        return "hold too"
    return (f"do not both hold (peak grows: {holds_word(grows)}; settling falls: "
            f"{holds_word(falls)})")


def priors_4g_clause(frac_above: float) -> str:
    """What the share of prior draws above 4 g says about the article's 4 g conclusion.

    Parameters
    ----------
    frac_above : float
        Share of the draws whose peak exceeds 4 g (0-1).

    Returns
    -------
    str
        ``', so it does **not** hold over the priors either'`` from 95 % up, ``', so over the
        priors it depends on the unknowns'`` above 5 %, ``''`` at 5 % or less.
    """
    if frac_above >= 0.95:
        return ", so it does **not** hold over the priors either"
    if frac_above > 0.05:
        return ", so over the priors it depends on the unknowns"
    return ""


def numerics_text(sampled_10ms: float, sampled_5ms: float, zoh_1ms: Sequence[float],
                  gap_pct: Sequence[float], zoh_10ms: float) -> str:
    """Whether the article's numerics can explain its AMCP/TOSAN gaps (the AMCP page).

    Parameters
    ----------
    sampled_10ms, sampled_5ms : float
        The largest drop of a Table 3 peak with the output sampled every 10 and 5 ms [%]
        (negative: lower).
    zoh_1ms : sequence of float
        The smallest and largest change with rectangular pulses of 1 ms [%].
    gap_pct : sequence of float
        The smallest and largest magnitude of the article's gaps [%].
    zoh_10ms : float
        The largest drop with rectangular pulses of 10 ms [%] (negative).

    Returns
    -------
    str
        The paragraph; "of the same size ..., so the numerics alone can explain them" when
        the 10 ms sampling drop lies between a third of the smallest gap and three times the
        largest, otherwise "of another size ..., so the numerics alone do not explain them";
        10 ms pulses moving the peaks by more than the largest gap: "far more than any gap: the
        article's step was short", otherwise "no more than the largest gap".
    """
    (z_lo, z_hi), (g_lo, g_hi) = zoh_1ms, gap_pct
    same = g_lo / 3 <= -sampled_10ms <= 3 * g_hi
    size = ("of the same size" if same else "of another size")
    can = "can explain them" if same else "do not explain them"
    step = ("far more than any gap: the article's step was short" if -zoh_10ms > g_hi else
            "no more than the largest gap: a step of 10 ms is not ruled out")
    return (f"Sampling the exact response every 10 ms lowers the Table 3 peaks by up to "
            f"{-sampled_10ms:.1f} %, every 5 ms by up to {-sampled_5ms:.1f} %; rectangular pulses "
            f"at 1 ms change them by {z_lo:.1f} to {z_hi:.1f} %. The article's gaps are "
            f"{g_lo:.1f} % to {g_hi:.1f} % in magnitude: {size} as the output-sampling effect, so "
            f"the numerics alone {can}. Rectangular pulses at 10 ms would move the "
            f"peaks by {-zoh_10ms:.0f} %, {step}. "
            f"The sign is a limit of the explanation: coarse sampling only lowers a peak, while "
            f"one of the article's four gaps (the minimum at 5 mph) has AMCP larger.")


# ---- uncertainty and validity pages: Sobol censoring and the pages' verdicts -------------------
# The uncertainty page's Sobol summary with its censored evaluations counted, its verdicts on the
# contact draws and the sample size, and the validity page's words on where the stations are at
# the lift-off onset (notebooks/uncertainty.md, notebooks/validity.md).

__all__ += ["SOBOL_MOSTLY_CENSORED", "sobol_censored_text",
            "uq_article_speed_text", "uq_contact_counts_text",
            "uq_settled_text", "uq_contact_settled_text", "block_position_word",
            "onset_where_text", "onset_positions_text"]

SOBOL_MOSTLY_CENSORED = 0.5
"""Share of a quantity's Sobol evaluations above which its indices rank nothing [-]: more than
half of the evaluations then enter the estimate at a bound of the search, not at a value."""


def sobol_censored_text(qs: Mapping, unit: str = "km/h", digits: int = 1) -> str:
    """How many Sobol evaluations of a searched quantity are censored, and how they enter.

    Parameters
    ----------
    qs : mapping
        The evaluations' censored counts (:func:`trackmodel.censored.quantiles` or
        :func:`trackmodel.uncertainty.censored_quantiles` over the Sobol sample): ``n``,
        ``n_above``, ``n_below``, ``above_bound``, ``below_bound`` [km/h].
    unit : str
        Unit printed after the bounds (text only).
    digits : int
        Decimals of the bounds (trailing zeros dropped).

    Returns
    -------
    str
        ``'none of its 288 evaluations is censored'``, or e.g. ``'120 of its 288 evaluations
        are censored (120 not reached up to 60 km/h, each entering the estimate at 60 km/h)'``.
    """
    n, na, nb = int(qs["n"]), int(qs["n_above"]), int(qs["n_below"])
    if not na + nb:
        return f"none of its {n} evaluations is censored"
    parts = []
    if na:
        b = censored_text(above(qs["above_bound"]), unit, digits)
        parts.append(f"{na} {b}, each entering the estimate at {b.removeprefix('not reached up to ')}")
    if nb:
        c = censored_text(below(qs["below_bound"]), unit, digits)
        parts.append(f"{nb} {c}, each entering the estimate at "
                     f"{c.removeprefix('at or below ').split(' (')[0]}")
    verb = "is" if na + nb == 1 else "are"
    return f"{na + nb} of its {n} evaluations {verb} censored ({'; '.join(parts)})"


def uq_article_speed_text(art_kmh: float, where: str, frac_below: float, table1_g: float,
                          limit_g: float = 3.2) -> str:
    """The article's critical speed against the interval of the draws (its own vehicle only).

    Parameters
    ----------
    art_kmh : float
        The article's critical speed [km/h].
    where : str
        Its position against the 5-95 % interval (:func:`position_word`: ``'inside'``,
        ``'below'``, ``'above'``).
    frac_below : float
        Share of the draws whose critical speed is below it [-].
    table1_g : float
        The article's Table 1 peak at that speed [g].
    limit_g : float
        The limit [g].

    Returns
    -------
    str
        Two sentences: where the article's speed lies, and that whether the model contradicts
        it depends (inside) or does not depend on the unpublished parameters.
    """
    return (f"The article's {art_kmh:g} km/h is {where} that interval, and "
            f"{100 * frac_below:.0f} % of the draws put the critical speed below it. So whether "
            f"our model contradicts the article's {art_kmh:g} km/h "
            + ("depends" if where == "inside" else "does not depend")
            + f" on the unpublished parameters; the article's own Table 1 ({table1_g:.2f} g at "
            f"{art_kmh:g} km/h, {'above' if table1_g > limit_g else 'below'} {limit_g:g} g) "
            "settles the question alone.")


def uq_contact_counts_text(n: int, n_crit: int) -> str:
    """On how many contact draws the page computed what.

    Parameters
    ----------
    n : int
        Draws through the contact model (Table 1 peaks).
    n_crit : int
        Those of them with critical speeds.

    Returns
    -------
    str
        One sentence.
    """
    return (f"The contact model's Table 1 peaks are computed on all {n} draws, "
            + (f"and its critical speeds on the same {n_crit} draws" if n_crit == n else
               f"its critical speeds on the first {n_crit} only, so their intervals below rest "
               "on fewer draws") + ".")


def uq_settled_text(worst: float, n_from: int, n_to: int) -> str:
    """Whether the linear model's intervals have settled over the last doubling of the sample.

    Parameters
    ----------
    worst : float
        The largest move of a 5 % or 95 % quantile over the last doubling, over the interval's
        width [-] (:func:`last_doubling_change`).
    n_from, n_to : int
        The sample sizes of the last doubling.

    Returns
    -------
    str
        One sentence: settled to about a tenth of their width (``worst <= 0.1``) or still
        moving.
    """
    settled = ("settled to about a tenth of their width" if worst <= 0.1 else
               "still moving; read them to their first digit")
    return (f"Over the last doubling of the sample ({n_from} to {n_to} draws) the 5 % and "
            f"95 % quantiles move by at most {100 * worst:.0f} % of the interval's width: the "
            f"intervals are {settled}.")


def uq_contact_settled_text(worst: float, sizes: Mapping[str, Sequence[int]],
                            gap: Mapping[str, float], moved: Mapping[str, float]) -> str:
    """Whether the contact draws resolve the difference between the two models.

    Parameters
    ----------
    worst : float
        The largest last-doubling move of a 5 % or 95 % quantile of the contact draws, over
        the interval's width [-].
    sizes : mapping of str to sequence of int
        Per quantity, the sample sizes of its convergence check (the last two are its last
        doubling).
    gap : mapping of str to float
        Per quantity, the distance of the contact interval's ends from the linear ends over
        the linear interval's width [-] (:func:`end_gap_fraction`; infinite or NaN where an
        end lies beyond the grid).
    moved : mapping of str to float
        Per quantity, its own last-doubling move [-].

    Returns
    -------
    str
        Two sentences: how settled the contact intervals are (a tenth, a quarter, still
        moving), and for which quantities the models' difference exceeds the sampling error
        (gap larger than the last-doubling move).
    """
    keys = list(sizes)
    resolved = [k for k in keys if gap[k] > moved[k]]
    settled = ("settled to about a tenth of their width" if worst <= 0.1 else
               "settled to about a quarter of their width" if worst <= 0.25 else
               "still moving; read them to their first digit")
    return (
        "Over the last doubling of the contact draws ("
        + ", ".join(f"{sizes[k][-2]} to {sizes[k][-1]} for {k}" for k in keys)
        + f") its 5 % and 95 % quantiles move by at most {100 * worst:.0f} % of the interval's "
        f"width: the contact model's intervals of these quantities are {settled}. The ends of "
        "the contact interval lie "
        + "; ".join((f"{100 * gap[k]:.0f} % of the linear interval's width from the linear ends"
                     if math.isfinite(gap[k]) else
                     "beyond the grid at one end (no width to compare)")
                    + f" for {k} (last-doubling move {100 * moved[k]:.0f} %)" for k in keys)
        + ": the difference between the models is "
        + (f"larger than the sampling error of the interval for {', '.join(resolved)}"
           if resolved else "not larger than the sampling error of the interval for any of them")
        + (f", not for {', '.join(k for k in keys if k not in resolved)}."
           if resolved and len(resolved) < len(keys) else "."))


def block_position_word(x_m: float, rise_m: float = 0.15, top_m: float = 0.30,
                        end_m: float = 0.675) -> str:
    """Where on the hill's block a station is, from its distance along the block.

    Parameters
    ----------
    x_m : float
        Distance of the station from the foot of the block [m] (negative: before it).
    rise_m, top_m, end_m : float
        Where the rise ends, the top ends and the fall ends [m] (the article's block).

    Returns
    -------
    str
        ``'before the block'``, ``'on the rise'``, ``'on the top'``, ``'on the fall'`` or
        ``'past the block'``.
    """
    return ("before the block" if x_m < 0 else "on the rise" if x_m < rise_m else "on the top"
            if x_m <= top_m else "on the fall" if x_m < end_m else "past the block")


def onset_where_text(v_kmh: float, flag: str) -> str:
    """The speed at which the validity page splits the forces, and what it is.

    Parameters
    ----------
    v_kmh : float
        The speed [km/h] (just above the onset, or above the bound of the search).
    flag : str
        The onset's censoring flag: ``'exact'``, ``'below'`` (at or below the lowest speed
        searched) or ``'above'`` (not reached up to the top).

    Returns
    -------
    str
        ``'1.061 km/h, just above the onset found'`` and the like.
    """
    return f"{v_kmh:.3f} km/h, " + (
        "just above the onset found" if flag == "exact" else
        "just above the speed at which the search starts" if flag == "below" else
        "the top of the searched range, where no wheel lifts")


def onset_positions_text(station: int, t_s: float, positions_m: Mapping[int, float],
                         v_kmh: float) -> str:
    """Where the most tensile station and the other stations on the block are at that instant.

    Parameters
    ----------
    station : int
        The most tensile station (1-based).
    t_s : float
        The instant [s].
    positions_m : mapping of int to float
        Per station, its distance from the foot of the block [m].
    v_kmh : float
        The speed [km/h].

    Returns
    -------
    str
        One sentence, e.g. ``'At 1.061 km/h the most tensile station is **station 1**, at
        t = 0.523 s, +0.160 m from the foot of the block (on the top), while station 2 is on
        the rise (+0.010 m). '`` (with a trailing space, for the next sentence).
    """
    where = {i: block_position_word(x) for i, x in positions_m.items()}
    others = [i for i in where
              if i != station and where[i] not in ("before the block", "past the block")]
    return (f"At {v_kmh:.3f} km/h the most tensile station is **station {station}**, at "
            f"t = {t_s:.3f} s, {positions_m[station]:+.3f} m from the foot of the block "
            f"({where[station]}), while "
            + (", ".join(f"station {i} is {where[i]} ({positions_m[i]:+.3f} m)" for i in others)
               or "no other station is on the block") + ". ")


# ---- claims judged over what they depend on: the fine lift-off search, the dampers switched off,
# ---- paired model comparisons with their censored draws (issue 20, items 3, 4 and 6)
# The validity page's onset searched from near zero (what its grid resolves, every lift-off
# window it brackets, what each damper switched off does) and the uncertainty page's paired
# contact-vs-linear changes, counted over every draw, censored ones included.

__all__ += ["ONE_PCT", "fine_sweep_text", "lift_windows", "lift_windows_text",
            "censored_order", "damper_off_text", "unloading_shares_text", "paired_counts",
            "paired_change_cell", "paired_change_text", "uq_model_vs_unknowns_text",
            "uq_lift_floor_text"]

ONE_PCT = 1.0
"""Paired change [%] above which a draw counts as changed by the other model."""


def fine_sweep_text(sweep_kmh: Sequence[float], xtol_kmh: float, floor_kmh: float) -> str:
    """What a speed sweep from near zero resolves.

    Parameters
    ----------
    sweep_kmh : sequence of float
        The speeds of the sweep, increasing [km/h].
    xtol_kmh : float
        Width to which the first crossing is refined [km/h].
    floor_kmh : float
        The lowest speed searched [km/h] (the first of ``sweep_kmh``).

    Returns
    -------
    str
        Two sentences: the grid (its count, range and largest and smallest step) and what it
        cannot see (a window narrower than the step where it lies, or one below the floor).
    """
    v = np.asarray(sweep_kmh, float)
    dv = np.diff(v)
    return (f"The sweep runs over {v.size} speeds from {floor_kmh:g} to {v[-1]:.3g} km/h, "
            f"{dv.min():.3f} km/h apart at the bottom and never more than {dv.max():.3f} km/h "
            f"apart, and the first crossing is refined to {xtol_kmh:.4f} km/h. It resolves "
            "every lift-off window at least as wide as the step where it lies; a narrower window "
            f"between two of its speeds, or one below {floor_kmh:g} km/h, it does not see.")


def lift_windows(sweep_kmh: Sequence[float], fails: Sequence[bool]) -> list[tuple]:
    """The runs of a sweep in which a criterion fails, each end bracketed by two sweep speeds.

    Parameters
    ----------
    sweep_kmh : sequence of float
        The sweep's speeds, increasing [km/h].
    fails : sequence of bool
        At each speed, whether the criterion fails (a wheel lifts).

    Returns
    -------
    list of tuple
        One ``(start, end)`` per run: ``start`` is ``(lo, hi)``, the last passing and the first
        failing speed, or None where the run starts at the first speed; ``end`` is ``(lo, hi)``,
        the last failing and the first passing speed, or None where it lasts to the last speed.
    """
    v = np.asarray(sweep_kmh, float)
    f = np.asarray(fails, bool)
    out, start = [], None if f[0] else False
    for j in range(1, v.size):
        if f[j] and not f[j - 1]:
            start = (float(v[j - 1]), float(v[j]))
        elif f[j - 1] and not f[j]:
            out.append((start, (float(v[j - 1]), float(v[j]))))
            start = False
    if f[-1]:
        out.append((start, None))
    return out


def lift_windows_text(windows: Sequence[tuple], floor_kmh: float, top_kmh: float,
                      digits: int = 2) -> str:
    """The lift-off windows of a sweep (:func:`lift_windows`) in words, every end bracketed.

    Parameters
    ----------
    windows : sequence of tuple
        :func:`lift_windows`' runs [km/h].
    floor_kmh, top_kmh : float
        The sweep's lowest and highest speed [km/h].
    digits : int
        Decimals (default 2).

    Returns
    -------
    str
        e.g. ``'a wheel lifts in 2 windows of the sweep: from 0.38-0.41 to 0.41-0.44 km/h, and
        from 0.44-0.47 km/h to the top of the sweep (2.11 km/h)'``, ``'no wheel lifts at any
        speed of the sweep (up to 2.11 km/h)'`` or ``'a wheel lifts at every speed of the sweep
        (0.2-2.11 km/h)'``. Each end ``a-b`` is the last speed on one side and the first on the
        other. With more than one window, the caveat that a narrower one may lie between two
        speeds of the sweep, below the first.
    """
    def br(b):
        return f"{b[0]:.{digits}f}-{b[1]:.{digits}f}"
    if not windows:
        return f"no wheel lifts at any speed of the sweep (up to {top_kmh:.3g} km/h)"
    if len(windows) == 1 and windows[0] == (None, None):
        return f"a wheel lifts at every speed of the sweep ({floor_kmh:g}-{top_kmh:.3g} km/h)"
    parts = []
    for s, e in windows:
        a = f"the bottom of the sweep ({floor_kmh:g} km/h)" if s is None else br(s)
        b = f"the top of the sweep ({top_kmh:.3g} km/h)" if e is None else br(e) + " km/h"
        parts.append(f"from {a}{' km/h' if s is not None and e is None else ''} to {b}")
    n = len(windows)
    head = ("a wheel lifts in one window of the sweep: " if n == 1 else
            f"a wheel lifts in {n} separate windows of the sweep (the onset is not monotonic in "
            "speed): ")
    tail = ("; windows this close together may hide narrower ones between two speeds of the "
            "sweep, so the first is the lowest onset this sweep sees, not necessarily the lowest "
            "there is" if n > 1 else "")
    return head + ("; ".join(parts[:-1]) + ", and " if n > 1 else "") + parts[-1] + tail


def censored_order(a: Censored, b: Censored, tol: float = 0.0) -> int | None:
    """Whether one censored value is decidably below, equal to or above another.

    Parameters
    ----------
    a, b : Censored
        Two values in the same unit (``below(x)``: in (0, x]; ``above(x)``: beyond x).
    tol : float
        Largest difference of two exact values called equal (their unit).

    Returns
    -------
    int or None
        -1 (a below b), 0 (equal: exact within ``tol``), +1 (a above b), or None where the
        censoring leaves it open (both at or below a floor, both not reached, or a bound on
        the wrong side).
    """
    def lo(c):
        return c.value if c.flag == "exact" else (0.0 if c.flag == "below" else c.bound)

    def hi(c):
        return c.value if c.flag == "exact" else (c.bound if c.flag == "below" else math.inf)
    if a.flag == b.flag == "exact":
        d = a.value - b.value
        return 0 if abs(d) <= tol else (1 if d > 0 else -1)
    if hi(a) < lo(b) or (hi(a) == lo(b) and (a.flag == "below" or b.flag == "above")):
        return -1
    if hi(b) < lo(a) or (hi(b) == lo(a) and (b.flag == "below" or a.flag == "above")):
        return 1
    return None


def damper_off_text(base: Censored, off: Mapping[str, Censored], all_label: str | None,
                    unit: str = "km/h", digits: int = 3, tol: float = 1e-3) -> str:
    """What switching each damper off does to a lift-off onset, and whether the dampers delay it.

    Parameters
    ----------
    base : Censored
        The onset with every damper of the set [``unit``].
    off : mapping of str to Censored
        Per label (``'station 1'``, ..., and ``all_label``), the onset of the set with that
        damper (those dampers) switched off [``unit``].
    all_label : str or None
        The label of the set with every damper off (None: not among ``off``).
    unit : str
        Unit printed.
    digits : int
        Decimals (default 3).
    tol : float
        Largest change called none [``unit``].

    Returns
    -------
    str
        One sentence per label and a verdict: ``'the dampers delay lift-off'`` where the onset
        without any damper is decidably lower, ``'the dampers bring lift-off forward'`` where it
        is decidably higher, ``'the dampers do not move the onset'`` where it is equal within
        ``tol``, else that the search cannot tell.
    """
    if not off:
        return "The set has no damper to switch off."
    said = {-1: "lowers it to {t}", 1: "raises it to {t}", 0: "leaves it at {t}",
            None: "gives {t}, which the search cannot order against the onset with every damper"}
    groups: dict = {}
    for lab, c in off.items():
        groups.setdefault((censored_order(c, base, tol), censored_text(c, unit, digits)),
                          []).append(lab)

    def who(labs):
        nums = [lab.removeprefix("station ") for lab in labs if lab != all_label]
        parts = ([("the damper at station " if len(nums) == 1 else
                   "the damper at any one of stations ") + ", ".join(nums[:-1])
                  + (" or " if len(nums) > 1 else "") + nums[-1]] if nums else [])
        return ", or ".join(parts + (["every damper"] if all_label in labs else []))
    parts = [f"switching off {who(labs)} " + said[o].format(t=t)
             for (o, t), labs in groups.items()]
    txt = (f"With every damper the onset is {censored_text(base, unit, digits)}; "
           + "; ".join(parts) + ".")
    if all_label is None or all_label not in off:
        return txt
    o = censored_order(off[all_label], base, tol)
    verdict = {-1: "The dampers delay lift-off on this set: without them a wheel lifts at a lower "
                   "speed.",
               1: "The dampers bring lift-off forward on this set: without them it comes at a "
                  "higher speed.",
               0: f"The dampers do not move the onset on this set (within {tol:g} {unit}).",
               None: "Whether the dampers delay lift-off the search cannot tell: both onsets lie "
                     "at the same bound of the sweep."}[o]
    return txt + " " + verdict


def unloading_shares_text(static_N: float, quasi_static_N: float, total_N: float) -> str:
    """How the unloading of a station at the onset splits into geometry and motion, in shares.

    Parameters
    ----------
    static_N : float
        The station's static track load [N] (spring preload plus the wheel's weight).
    quasi_static_N : float
        Its track force at rest in the same position on the road [N].
    total_N : float
        Its track force in the crossing [N].

    Returns
    -------
    str
        ``'Of the 7.85 kN the station loses from its static load, the road's geometry alone
        takes 6.26 kN (80 %) and the motion 1.60 kN (20 %).'``; where one part adds load
        instead, the signed parts without shares; where the station is not unloaded, that.
    """
    lost, geo, dyn = static_N - total_N, static_N - quasi_static_N, quasi_static_N - total_N
    if lost <= 0:
        return (f"The station is not unloaded: it carries {total_N / 1e3:.2f} kN, its static "
                f"load is {static_N / 1e3:.2f} kN.")
    if geo >= 0 and dyn >= 0:
        return (f"Of the {lost / 1e3:.2f} kN the station loses from its static load, the road's "
                f"geometry alone takes {geo / 1e3:.2f} kN ({100 * geo / lost:.0f} %) and the "
                f"motion {dyn / 1e3:.2f} kN ({100 * dyn / lost:.0f} %).")
    return (f"The station loses {lost / 1e3:.2f} kN from its static load: the road's geometry "
            f"alone changes its force by {-geo / 1e3:+.2f} kN and the motion by "
            f"{-dyn / 1e3:+.2f} kN, so the two parts do not split the loss into shares.")


def paired_counts(linear: Sequence[Censored], other: Sequence[Censored]) -> dict:
    """Paired changes of draws from one model to another, censored draws counted.

    Parameters
    ----------
    linear, other : sequence of Censored
        The same draws' values in the two models (the first ``len(other)`` of ``linear``).

    Returns
    -------
    dict
        ``n`` (pairs), ``pct`` (array of ``100 (other - linear) / linear`` over the pairs exact
        in both, the book's convention), ``n_exact``, ``n_changed`` (exact pairs changing by
        more than :data:`ONE_PCT`), and per kind of censored pair its count and the other
        model's values: ``other_only`` (the other model's value exact, the linear one
        censored; ``other_only_values``), ``linear_only`` (the reverse; ``linear_only_values``)
        and ``neither`` (both censored); ``linear_bounds`` and ``other_bounds``, the censored
        values themselves of each kind.
    """
    pairs = list(zip(linear, other))
    ex = [(a.value, b.value) for a, b in pairs if a.flag == b.flag == "exact" and a.value != 0]
    pct = np.array([100.0 * (b - a) / a for a, b in ex], float)
    oo = [(a, b) for a, b in pairs if a.censored and not b.censored]
    lo = [(a, b) for a, b in pairs if b.censored and not a.censored]
    ne = [(a, b) for a, b in pairs if a.censored and b.censored]
    return {"n": len(pairs), "pct": pct, "n_exact": len(ex),
            "n_changed": int(np.sum(np.abs(pct) > ONE_PCT)),
            "other_only": len(oo), "other_only_values": [b.value for _, b in oo],
            "other_only_linear": [a for a, _ in oo],
            "linear_only": len(lo), "linear_only_values": [a.value for a, _ in lo],
            "linear_only_other": [b for _, b in lo],
            "neither": len(ne), "neither_pairs": ne}


def _bounds_text(cs: Sequence[Censored], unit: str, digits: int) -> str:
    texts = sorted({censored_text(c, unit, digits) for c in cs})
    return " or ".join(texts)


def paired_change_cell(pc: Mapping, digits: int = 1) -> str:
    """A table cell of paired changes: their range over the pairs both models give, then the
    censored pairs counted.

    Parameters
    ----------
    pc : mapping
        :func:`paired_counts`.
    digits : int
        Decimals (default 1).

    Returns
    -------
    str
        ``'-32.7 to +0.0 % (86 draws); 8 contact only, 6 neither'``, ``'+0.0 % (100 draws)'``,
        ``'no draw both reach; 3 linear only'``.
    """
    head = (f"{pct_range(pc['pct'], digits)} ({pc['n_exact']} draws)" if pc["n_exact"] else
            "no draw both reach")
    rest = [f"{pc[k]} {w}" for k, w in (("other_only", "contact only"),
                                       ("linear_only", "linear only"), ("neither", "neither"))
            if pc[k]]
    return head + ("; " + ", ".join(rest) if rest else "")


def paired_change_text(pc: Mapping, what: str = "the limit", unit: str = "km/h",
                       digits: int = 1) -> str:
    """Paired changes over every draw, censored pairs with their values and bounds, in words.

    Parameters
    ----------
    pc : mapping
        :func:`paired_counts` (the second model is the contact model).
    what : str
        What is reached (``'3.2 g'``), for the censored pairs.
    unit : str
        Unit of the values (text only).
    digits : int
        Decimals.

    Returns
    -------
    str
        e.g. ``'by -32.7 to +0.0 % over the 86 draws in which both models reach 3.2 g; in 8
        draws the contact model reaches it (at 38.0-59.0 km/h) where the linear model does not
        (not reached up to 60 km/h), and in 6 neither does (not reached up to 60 km/h)'``.
    """
    if pc["n_exact"] == pc["n"]:
        return f"by {pct_range(pc['pct'], digits)} over all {pc['n']} draws"
    out = (f"by {pct_range(pc['pct'], digits)} over the {pc['n_exact']} draws in which both "
           f"models reach {what}" if pc["n_exact"] else
           f"in none of the {pc['n']} draws do both models reach {what}")
    more = []
    if pc["other_only"]:
        v = pc["other_only_values"]
        more.append(f"in {pc['other_only']} the contact model reaches it (at "
                    f"{min(v):.{digits}f}-{max(v):.{digits}f} {unit}) where the linear model "
                    f"does not ({_bounds_text(pc['other_only_linear'], unit, digits)})")
    if pc["linear_only"]:
        v = pc["linear_only_values"]
        more.append(f"in {pc['linear_only']} the linear model reaches it (at "
                    f"{min(v):.{digits}f}-{max(v):.{digits}f} {unit}) where the contact model "
                    f"does not ({_bounds_text(pc['linear_only_other'], unit, digits)})")
    if pc["neither"]:
        more.append(f"in {pc['neither']} neither gives a value "
                    f"({_bounds_text([a for a, _ in pc['neither_pairs']], unit, digits)} for the "
                    "linear model)")
    return out + ("; " + "; ".join(more) if more else "")


def uq_model_vs_unknowns_text(key: str, shift: Sequence[float], pc: Mapping) -> str:
    """Whether the model or the unknowns matter more for one quantity, judged over every draw.

    Parameters
    ----------
    key : str
        The quantity.
    shift : sequence of float
        Per paired draw both models give, ``|contact - linear|`` over the width of the linear
        model's 5-95 % interval over all draws [-].
    pc : mapping
        :func:`paired_counts` of the quantity.

    Returns
    -------
    str
        e.g. ``'hull_accel_max_v25: 2 of 100 draws change by more than 1 %, 1 by more than the
        width of the linear interval (largest: 2.5 widths): the model matters more than the
        unknowns in 1 of 100 draws, not in the others'``; ``'... in every draw'`` where every
        paired draw changes by more than the width, ``'the unknowns matter far more than the
        model in every draw'`` where none changes by a tenth of it.
    """
    s = np.asarray(shift, float)
    n = s.size
    big, small = int(np.sum(s >= 1)), int(np.sum(s < 0.1))
    if not n:
        return f"{key}: no draw both models give"
    mx = f"{s.max():.2f} widths" if s.max() >= 0.005 else "under 0.01 widths"
    head = (f"{key}: {pc['n_changed']} of {n} draws change by more than {ONE_PCT:g} %, {big} by "
            f"more than the width of the linear interval (largest: {mx})")
    if big == n:
        verdict = "the model matters more than the unknowns in every draw"
    elif small == n:
        verdict = "the unknowns matter far more than the model in every draw"
    elif big:
        verdict = f"the model matters more than the unknowns in {big} of {n} draws, not in the others"
    else:
        verdict = ("the model changes no draw by the width of the linear interval: the unknowns "
                   "matter more in every draw")
    cens = n != pc["n"]
    return head + ": " + verdict + (f" ({pc['n'] - n} draws with a censored value not compared)"
                                    if cens else "")


def uq_lift_floor_text(qs: Mapping, unit: str = "km/h", digits: int = 1) -> str:
    """The lift-off interval over the draws, with the draws at the search floor said as such.

    Parameters
    ----------
    qs : mapping
        The lift-off speed's censored quantiles [km/h] (:func:`trackmodel.censored.quantiles`;
        levels 0.05 and 0.95).
    unit : str
        Unit printed.
    digits : int
        Decimals.

    Returns
    -------
    str
        e.g. ``'For the 204 of 256 draws (80 %) that lift a wheel at the lowest speed searched
        the onset is at or below 1 km/h: a bound at the floor of the search, not a measurement;
        the 5-95 % interval runs from at or below 1 km/h (the floor) to 1.4 km/h.'``
    """
    n, nb = int(qs["n"]), int(qs["n_below"])
    a, b = qs["quantiles"][0.05], qs["quantiles"][0.95]
    if not nb:
        return ("No draw lifts a wheel at the lowest speed searched; the 5-95 % interval is "
                f"{censored_interval_text(qs, unit, digits)}.")
    fl = f"{qs['below_bound']:g} {unit}"
    head = (f"For the {nb} of {n} draws ({100 * nb / n:.0f} %) that lift a wheel at the lowest "
            f"speed searched the onset is at or below {fl}: a bound at the floor of the search, "
            "not a measurement")
    if b.flag == "below":
        return head + "; so is the 95 % quantile: the interval is the floor, not a measurement."
    lo = (f"at or below {fl} (the floor)" if a.flag == "below" else censored_text(a, unit, digits))
    return head + f"; the 5-95 % interval runs from {lo} to {censored_text(b, unit, digits)}."


__all__ += ["uq_contact_paired_text", "floor_note_text"]


def uq_contact_paired_text(changes: Mapping[str, str], n: int, crit: Mapping[str, str],
                           verdicts: Sequence[str], no_width: Sequence[str],
                           overlap: Mapping[str, str]) -> str:
    """The contact model's paired changes over every draw, censored ones counted, and whether the
    model or the unknowns matter more, judged over every paired draw.

    Parameters
    ----------
    changes : mapping of str to str
        The range of the paired changes (:func:`pct_range`) of the ``'maxima'`` and the
        ``'minima'`` (never censored).
    n : int
        Contact draws with peaks.
    crit : mapping of str to str
        Per limit (``'3.2 g'``), :func:`paired_change_text` of its critical speed.
    verdicts : sequence of str
        One :func:`uq_model_vs_unknowns_text` per quantity compared.
    no_width : sequence of str
        The quantities whose linear interval reaches beyond the speed grid (no width).
    overlap : mapping of str to str
        Per quantity, :func:`overlap_word` of the two models' intervals.

    Returns
    -------
    str
        Three paragraphs' worth of sentences: the changes, the verdicts as a list, which
        intervals are apart.
    """
    apart = [k for k, v in overlap.items() if v == "apart"]
    crit_txt = "; ".join(f"the {lim} critical speed changes {t}" if t.startswith("by ") else
                         f"for the {lim} critical speed, {t}" for lim, t in crit.items())
    return (
        f"Over these draws the contact model changes the maxima by {changes['maxima']} and the "
        f"minima by {changes['minima']} (each over all {n} draws)"
        + (f"; {crit_txt}" if crit else "") + ". "
        "Against the spread the unknowns make (the width of the linear model's 5-95 % interval "
        "over all draws), judged draw by draw over every paired draw"
        + (f" (not compared for {', '.join(no_width)}: the linear interval over all draws "
           "reaches beyond the speed grid, so it has no width)" if no_width else "") + ":\n\n"
        + "\n".join(f"* {v}." for v in verdicts) + "\n\n"
        "The contact model's own 5-95 % interval shares no value with the linear model's "
        + (f"over the same draws for {', '.join(apart)}" if apart else
           "for none of the quantities: every interval overlaps the linear one over the same "
           "draws")
        + (", and overlaps it for the others." if apart and len(apart) < len(overlap) else ".")
        + " Whether these intervals are resolved by this many draws is checked at the end of "
        "the page.")


def floor_note_text(name: str, qs: Mapping, unit: str = "km/h") -> str:
    """A sentence for a figure whose interval starts at the floor of its search.

    Parameters
    ----------
    name : str
        What the bar shows (``'lift-off'``).
    qs : mapping
        Its censored quantiles (:func:`trackmodel.censored.quantiles`): ``n``, ``n_below``,
        ``below_bound`` and ``quantiles`` (0.05).
    unit : str
        Unit printed.

    Returns
    -------
    str
        ``''`` where the 5 % quantile is not at the floor, else e.g. ``'The lift-off bar starts at
        1 km/h, the lowest speed searched, where 204 of 256 draws (80 %) lie: that end is a
        bound, not a measurement.'``.
    """
    if qs["quantiles"][0.05].flag != "below":
        return ""
    n, nb = int(qs["n"]), int(qs["n_below"])
    return (f"The {name} bar starts at {qs['below_bound']:g} {unit}, the lowest speed searched, "
            f"where {nb} of {n} draws ({100 * nb / n:.0f} %) lie: that end is a bound, not a "
            "measurement.")


__all__ += ["dampers_windows_text"]


def dampers_windows_text(windows: Mapping[str, Sequence[tuple]], all_label: str | None,
                         floor_kmh: float, top_kmh: float) -> str:
    """The lift-off windows of the sets with a damper switched off, where there is more than one.

    Parameters
    ----------
    windows : mapping of str to sequence of tuple
        Per label (``'station 1'``, ``all_label``), :func:`lift_windows` of that set [km/h].
    all_label : str or None
        The label of the set with every damper off.
    floor_kmh, top_kmh : float
        The sweep's lowest and highest speed [km/h].

    Returns
    -------
    str
        One sentence per set with more than one window (:func:`lift_windows_text`), e.g.
        ``'With the dampers at all stations off, a wheel lifts in 2 separate windows ...'``;
        ``''`` where every set has at most one.
    """
    return " ".join(f"With the damper{'s' if lab == all_label else ''} at {lab} off, "
                    f"{lift_windows_text(w, floor_kmh, top_kmh)}."
                    for lab, w in windows.items() if len(w) > 1)


# ---- what the uncertainty and contact pages leave open (issue 20, item 5) ----------------------
# The Sobol ranking stated only where the bootstrap intervals separate the ranks; the discrete
# alternatives the priors leave out (the hill reading, the sign of the article's accelerations)
# against the width of the intervals over the priors; the wheel-envelope claim over a range of
# radii.

__all__ += ["SOBOL_RANKS", "sobol_rank_line", "uq_quantity_label", "alternative_move",
            "uq_alternative_text", "envelope_radius_verdict", "envelope_radius_text"]

SOBOL_RANKS = 2
"""How many ranks (first, second) a Sobol bullet states at most."""

_ORDINALS = ("first", "second", "third", "fourth")


def _names_text(names: Sequence[str]) -> str:
    """``'A'``, ``'A and B'``, ``'A, B and C'``."""
    names = list(names)
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + f" and {names[-1]}"


def sobol_rank_line(key: str, rows: Sequence[Mapping], qs: Mapping | None = None,
                    constant: str | None = None, ranks: int = SOBOL_RANKS,
                    unit: str = "km/h") -> str:
    """One bullet of the Sobol summary: the ranks of the total indices that their bootstrap
    intervals separate, and no order where they overlap.

    The factors are sorted by their total index ``ST``; each has the interval
    ``[ST - ST_conf, ST + ST_conf]`` (SALib's bootstrap 95 % half-width).  Rank ``i`` (first,
    second, ... up to ``ranks``) is stated only where every rank before it is stated and the
    ``i``-th factor's interval lies wholly above the interval of every factor after it.  At the
    first rank that is not separated, the factor there and every later factor whose interval
    reaches its interval's lower end are named in the order of ``rows`` (not by their index),
    as not separated: no order between them is stated.  A searched quantity (a speed) whose
    evaluations are mostly censored (:data:`SOBOL_MOSTLY_CENSORED`) gets no ranking at all
    (as :func:`sobol_censored_text` counts them).

    Parameters
    ----------
    key : str
        The quantity.
    rows : sequence of mapping
        Every factor of the quantity: ``factor``, ``ST`` and ``ST_conf`` [-], in the order of
        the priors (the order the names of a group that is not separated are printed in).
    qs : mapping, optional
        The censored counts of its Sobol evaluations (:func:`sobol_censored_text`); None for a
        quantity that is not searched (a hull acceleration extremum [m/s^2]).
    constant : str, optional
        Its value as text where it is the same in every evaluation; None otherwise.
    ranks : int
        The most ranks stated (default :data:`SOBOL_RANKS`, at most 4).
    unit : str
        Unit of the censored bounds (text only).

    Returns
    -------
    str
        e.g. ``'* x: first K_w (ST 0.82 ± 0.10), second M_o (0.30 ± 0.05), each separated
        from the unknowns after it by the bootstrap 95 % intervals.'``, ``'* x: first K_w (...);
        the next, M_o and x_c (...), are not separated by their bootstrap 95 % intervals, so no
        second is stated.'``, ``'* x: the largest total indices, M_o and x_c (...), are not
        separated by their bootstrap 95 % intervals, so no order between them is stated.'``,
        with the censored count of a searched quantity after a semicolon.
    """
    if not 1 <= int(ranks) <= len(_ORDINALS):
        raise field_error("ranks", ranks, f"an integer from 1 to {len(_ORDINALS)}")
    count = None if qs is None else sobol_censored_text(qs, unit)
    if qs is not None and int(qs["n_above"]) + int(qs["n_below"]) > SOBOL_MOSTLY_CENSORED * int(qs["n"]):
        return f"* {key}: {count}: its ranking is not meaningful."
    tail = "" if count is None else f"; {count}"
    if constant is not None:
        return f"* {key}: the same in every draw ({constant}), so no unknown moves it{tail}."
    order = sorted(range(len(rows)), key=lambda j: -float(rows[j]["ST"]))
    lo = {j: float(rows[j]["ST"]) - float(rows[j]["ST_conf"]) for j in order}
    hi = {j: float(rows[j]["ST"]) + float(rows[j]["ST_conf"]) for j in order}

    def cell(j, first=False):
        r = rows[j]
        return f"{r['factor']} ({'ST ' if first else ''}{float(r['ST']):.2f} ± {float(r['ST_conf']):.2f})"

    stated = []
    for i in range(min(int(ranks), len(order))):
        j, rest = order[i], order[i + 1:]
        group = [k for k in rest if hi[k] >= lo[j]]
        if not group:
            stated.append(f"{_ORDINALS[i]} {cell(j, not stated)}")
            continue
        members = sorted([j, *group])                     # the order of `rows`, not of ST
        names = _names_text([cell(k, not stated and k == members[0]) for k in members])
        if not stated:
            return (f"* {key}: the largest total indices, {names}, are not separated by their "
                    f"bootstrap 95 % intervals, so no order between them is stated{tail}.")
        return (f"* {key}: {', '.join(stated)}; the next, {names}, are not separated by their "
                f"bootstrap 95 % intervals, so no {_ORDINALS[i]} is stated{tail}.")
    return (f"* {key}: {', '.join(stated)}, each separated from the unknowns after it by the "
            f"bootstrap 95 % intervals{tail}.")


def uq_quantity_label(key: str) -> str:
    """A quantity of the uncertainty study in words.

    Parameters
    ----------
    key : str
        ``'hull_accel_max_v25'``, ``'hull_accel_min_v10'``, ``'critical_speed_3p2g_kmh'``,
        ``'lift_off_kmh'``, ``'ride_limited_kmh'`` (a decimal point written ``p``).

    Returns
    -------
    str
        ``'the maximum at 25 km/h'``, ``'the minimum at 10 km/h'``, ``'the 3.2 g critical
        speed'``, ``'the lift-off speed'``, ``'the ride-limited speed'``; any other key as given.
    """
    for side in ("max", "min"):
        pre = f"hull_accel_{side}_v"
        if key.startswith(pre):
            return f"the {side}imum at {key.removeprefix(pre).replace('p', '.')} km/h"
    if key.startswith("critical_speed_") and key.endswith("g_kmh"):
        lim = key.removeprefix("critical_speed_").removesuffix("g_kmh").replace("p", ".")
        return f"the {lim} g critical speed"
    return {"lift_off_kmh": "the lift-off speed",
            "ride_limited_kmh": "the ride-limited speed"}.get(key, key)


def alternative_move(ref: Censored, alt: Censored, lo: Censored, hi: Censored) -> dict:
    """How far an alternative moves a headline number, against the interval over the priors.

    Parameters
    ----------
    ref, alt : Censored
        The single value and the value under the alternative [the quantity's unit].
    lo, hi : Censored
        The 5 % and 95 % quantiles over the priors [same unit].

    Returns
    -------
    dict
        ``move``: ``|alt - ref|`` with each censored value at its bound (0 where both are the
        same censored value); ``at_least``: True where exactly one of the two is censored (the
        move is then at least ``move``), or both are, on different sides or bounds; ``width``:
        ``hi - lo``, None where either end is censored (no finite width); ``ratio``:
        ``move / width`` (None without a finite, positive width); ``outside``: True where the
        alternative lies outside ``[lo, hi]`` (a censored value beyond every found one, on its
        side, as :func:`position_word` of :attr:`Censored.number`).
    """
    same = ref.flag == alt.flag and ref.bound_or_value == alt.bound_or_value
    move = 0.0 if same else abs(alt.bound_or_value - ref.bound_or_value)
    at_least = (not same) and (ref.censored or alt.censored)
    width = None if (lo.censored or hi.censored) else hi.value - lo.value
    ratio = move / width if width else None
    return {"move": move, "at_least": bool(at_least), "width": width, "ratio": ratio,
            "outside": position_word(alt.number, lo.number, hi.number) != "inside"}


def uq_alternative_text(reading: str, rows: Sequence[Mapping], digits: int = 2) -> str:
    """How far one discrete alternative the priors leave out moves the headline numbers.

    Parameters
    ----------
    reading : str
        The alternative, completing ``'Read <reading>, ...'`` (``'on the 45-degree hill'``).
    rows : sequence of mapping
        One per headline number: ``key`` (:func:`uq_quantity_label`), ``ref``, ``alt``, ``lo``,
        ``hi`` (:class:`Censored`, [km/h] for a key ending in ``kmh``, else [m/s^2]; see
        :func:`alternative_move`).
    digits : int
        Decimals of the values quoted (speeds with one fewer, at least one).

    Returns
    -------
    str
        e.g. ``'Read on the 45-degree hill, the headline numbers move by up to 1.3 times the
        width of their 5-95 % intervals over the priors (the most: the 3.2 g critical speed,
        from 23.6 km/h to 18.1 km/h); 3 of the 10 move by more than that width and 4 of the 10
        lie outside the interval: the intervals over the priors leave this alternative out.'``,
        ``'... none lies outside its interval: ...'``, or ``'Read <reading>, none of the 10
        headline numbers moves.'``; a quantity that moves but whose interval has no finite
        width is named apart (``'; the 4 g critical speed moves too, but its interval reaches
        beyond the search, with no finite width to compare'``).
    """
    n = len(rows)
    mv = [(r, alternative_move(r["ref"], r["alt"], r["lo"], r["hi"])) for r in rows]
    moved = [(r, m) for r, m in mv if m["move"] > 0]
    if not moved:
        return f"Read {reading}, none of the {n} headline numbers moves."

    def val(r, c):
        speed = r["key"].endswith("kmh")
        return censored_text(c, "km/h" if speed else "m/s²", max(digits - 1, 1) if speed else digits)

    ranked = [(r, m) for r, m in moved if m["ratio"] is not None]
    n_out = sum(m["outside"] for _, m in mv)
    out = (f"{n_out} of the {n} lie outside their interval: the intervals over the priors leave "
           "this alternative out" if n_out else
           "none lies outside its interval: the intervals over the priors cover it")
    no_w = [r for r, m in moved if m["width"] is None]
    verb, whose = (("moves", "its interval reaches") if len(no_w) == 1
                   else ("move", "their intervals reach"))
    apart = (f"; {_names_text([uq_quantity_label(r['key']) for r in no_w])} {verb} too, but "
             f"{whose} beyond the search, with no finite width to compare" if no_w else "")
    if not ranked:
        return (f"Read {reading}, {len(moved)} of the {n} headline numbers "
                f"{'moves' if len(moved) == 1 else 'move'}, none with an interval of finite "
                f"width to compare; {out}.")
    r, m = max(ranked, key=lambda x: x[1]["ratio"])
    n_more = sum(mm["ratio"] > 1 for _, mm in ranked)
    more = (f"{n_more} of the {n} move by more than that width" if n_more
            else "none moves by more than that width")
    least = "at least " if m["at_least"] else ""
    return (f"Read {reading}, the headline numbers move by up to {least}{m['ratio']:.2f} times the "
            f"width of their 5-95 % intervals over the priors (the most: "
            f"{uq_quantity_label(r['key'])}, from {val(r, r['ref'])} to {val(r, r['alt'])})"
            f"{apart}; {more} and {out}.")


def envelope_radius_verdict(speeds: Sequence[Censored], claim_kmh: float) -> str:
    """A claimed safe speed judged over the critical speeds at several wheel radii.

    Parameters
    ----------
    speeds : sequence of Censored
        The critical speed at each radius [km/h].
    claim_kmh : float
        The claimed safe speed [km/h].

    Returns
    -------
    str
        ``'supported'`` or ``'contradicted'`` where :func:`safe_verdict` gives that word at
        every radius, else ``'undecided'`` (it depends on the radius, or a censored value
        leaves it open).
    """
    words = {safe_verdict(c, claim_kmh) for c in speeds}
    return words.pop() if len(words) == 1 else "undecided"


def envelope_radius_text(radii_m: Sequence[float], speeds: Sequence[Censored], own_m: float,
                         claim_kmh: float, limit_g: float = 3.2, model: str = "contact") -> str:
    """The wheel-envelope result over a range of road-wheel radii, and the claim judged on it.

    Parameters
    ----------
    radii_m : sequence of float
        The radii [m], increasing; one of them the set's own.
    speeds : sequence of Censored
        The critical speed at each radius [km/h].
    own_m : float
        The set's own ``wheel_radius`` [m].
    claim_kmh : float
        The claimed safe speed [km/h] (the article's 25 km/h).
    limit_g : float
        The limit [g] (text only).
    model : str
        The model's name (text only).

    Returns
    -------
    str
        e.g. ``'On the wheel envelope the contact model reaches 3.2 g at 29.9 km/h for R =
        0.25 m, 32.2 km/h for R = 0.305 m (the set's own) and 35.3 km/h for R = 0.35 m: the
        claim that 25 km/h is safe is supported at every radius from 0.25 to 0.35 m.'``; where
        the word differs between radii, ``'... is undecided over 0.25-0.35 m: supported at R =
        ..., contradicted at R = ...'``.
    """
    if len(radii_m) != len(speeds) or not len(radii_m):
        raise field_error("speeds", len(speeds), f"one per radius ({len(radii_m)})")
    cells = [f"{censored_text(c)} for R = {r:g} m" + (" (the set's own)" if r == own_m else "")
             for r, c in zip(radii_m, speeds)]
    word = envelope_radius_verdict(speeds, claim_kmh)
    span = f"{min(radii_m):g} to {max(radii_m):g} m"
    head = (f"On the wheel envelope the {model} model's {limit_g:g} g critical speed is "
            f"{_names_text(cells)}: the claim that {claim_kmh:g} km/h is safe is ")
    if word != "undecided":
        return head + f"{word} at every radius from {span}."
    each = "; ".join(f"{safe_verdict(c, claim_kmh)} at R = {r:g} m"
                     for r, c in zip(radii_m, speeds))
    return head + f"undecided over {span} ({each}): the radius, which no source gives, decides it."


# ---- results page: the envelope claim over the radii the contact page tried ----------------
def envelope_radii_clause(verdict: str | None, radii_m: Sequence[float] | None) -> str:
    """How the wheel-envelope claim fares over the road-wheel radii of the contact page, as a
    clause after the claim judged at the set's own radius.

    Parameters
    ----------
    verdict : str or None
        :func:`envelope_radius_verdict` over those radii (the contact page's
        ``envelope_radius/verdict``), or None where that page did not vary the radius.
    radii_m : sequence of float or None
        The radii [m].

    Returns
    -------
    str
        ``' at the set's own wheel radius; over radii of 0.25-0.35 m the contact page finds it
        supported at every radius'``, ``'... finds it undecided (it depends on the radius, or a
        censored value leaves it open)'``, or ``' at the set's own wheel radius (no other radius
        was tried)'``.
    """
    if not verdict or not radii_m:
        return " at the set's own wheel radius (no other radius was tried)"
    span = f"{min(radii_m):g}-{max(radii_m):g} m"
    if verdict == "undecided":
        return (f" at the set's own wheel radius; over radii of {span} the contact page finds it "
                "undecided (it depends on the radius, or a censored value leaves it open)")
    return (f" at the set's own wheel radius; over radii of {span} the contact page finds it "
            f"{verdict} at every radius")


__all__ += ["envelope_radii_clause"]


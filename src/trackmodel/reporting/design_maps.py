"""Design-map words (the design-maps page): the design point, the article's point, the grid, the
trends along the design point's row and column, which parameter moves the speed more, the
censored cells and the lift-off caveat.  Values in the unit printed (km/h, kN/m, kN s/m, g).
"""
from __future__ import annotations

import math
from typing import Sequence

from .._tools import field_error
from ._common import _join
from .numbers import stations_text
from .censoring import censored_text

__all__ = ["TREND_TOL", "DOMINANT_RATIO", "station_values_text", "design_point_text", "design_speeds_text",
           "article_point_text", "grid_text", "trend_text", "dominant_text", "censored_cells_text",
           "design_lift_off_text", "contact_search_text", "model_difference_text"]


TREND_TOL = 0.01
"""Relative change [-] below which a design-map line "stays" (1 %)."""

DOMINANT_RATIO = 1.5
"""Ratio of the speed's spans along k and along D above which one parameter "matters more"."""


def _num_text(x: float, digits: int) -> str:
    """A number with at most ``digits`` decimals, trailing zeros dropped."""
    t = f"{x:.{digits}f}"
    return t.rstrip("0").rstrip(".") if "." in t else t


def _signed1(x: float) -> str:
    """A difference with one decimal and its sign; ``0.0`` without one (never ``-0.0``)."""
    t = f"{x:+.1f}"
    return "0.0" if float(t) == 0 else t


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
        by at least 77.0 km/h, over k's (× 7.5) by 3.1 km/h.'``; a line whose every cell is
        censored at one bound reads ``'... over k's (× 7.5) it is not reached up to 100 km/h at
        every point'``.
    """
    sk, ck = _span(along_k)
    sD, cD = _span(along_D)

    def by(cells, s, c, first):
        if len({(x.flag, x.bound) for x in cells}) == 1 and cells[0].censored:
            # every cell of the line at one bound: no change can be measured along it
            return (f"{what if first else 'it'} is {censored_text(cells[0], unit, digits)} "
                    "at every point")
        return f"{what + ' changes ' if first else ''}by {'at least ' if c else ''}" \
               f"{s:.{digits}f} {unit}"

    rng = (f"over D's range (× {_num_text(D_factor, 1)}) {by(along_D, sD, cD, True)}, over "
           f"k's (× {_num_text(k_factor, 1)}) {by(along_k, sk, ck, False)}")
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
        The speed from which a wheel lifts off the hill at the design point [km/h] (exactly 0:
        even at rest).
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
    if lift.flag == "exact" and lift.value == 0:
        when = "even at rest on the block, from its geometry alone"
    elif lift.flag == "exact":
        when = f"from {censored_text(lift)}"
    else:
        when = f"already at {_num_text(lift.bound, 1)} km/h, the lowest speed searched"
    head = f"At the design point a wheel lifts off the hill {when} (validity page)"
    above = ("at every speed" if lift.flag == "exact" and lift.value == 0 else
             "above the lift-off speed")
    if crit.flag == "above":
        return (f"{head}, while 3.2 g is {censored_text(crit)}: {above} the map's values there "
                "belong to a model that no longer describes the vehicle.")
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
        where = ("none" if n_close == 0 else "all" if n_close == len(d) > 1 else str(n_close))
        out = (f"Both models find the 3.2 g speed below {top} km/h at {len(d)} of {n} points; "
               f"there the contact model's critical speed differs from the linear model's by "
               f"{_signed1(min(d))} to {_signed1(max(d))} km/h, by less than {close_kmh:g} km/h "
               f"at {where} of them.")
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

"""Censored values in words (:mod:`trackmodel.censored`): "not reached up to V", "at or below the
lowest speed searched", their quantile intervals, critical speeds and the claim "V is safe"
judged on them (the results page, its scorecard and the command line).
"""
from __future__ import annotations

import math
from typing import Mapping, Sequence

from .._tools import field_error
from ..censored import Censored, above, below, exact
from .intervals import claim_verdict

__all__ = ["censored_text", "censored_interval_text", "censored_of", "reached_text", "critical_speed_text",
           "safe_verdict", "safe_claim_text", "uq_interval_text", "uq_brackets"]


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
        ``'from at or below 1 km/h (the lowest speed searched) to 3.5 km/h'``, ``'at rest (0 km/h)
        in at least 95 % of the draws'`` (an exact 0: a wheel lifts at rest, whatever
        ``floor``), ``'from rest (0 km/h) to 3.5 km/h'`` or ``'not computed'``.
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
        if floor is not None and c.flag == "exact" and 0 < c.value <= floor:
            c = below(floor)                      # exactly 0 is a value: a wheel lifts at rest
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
    def rest_or(c):
        return "rest (0 km/h)" if c.flag == "exact" and c.value == 0 else censored_text(c, unit, digits)

    if a.flag == b.flag == "exact" and a.value == b.value == 0:
        return "at rest (0 km/h) in at least 95 % of the draws" + tail
    if a.flag == "exact" and a.value == 0:
        return f"from rest (0 km/h) to {rest_or(b)}" + tail
    if a.flag == b.flag == "exact":
        return f"between {a.value:.{digits}f} and {b.value:.{digits}f}{u}" + tail
    return f"from {censored_text(a, unit, digits)} to {censored_text(b, unit, digits)}" + tail


def safe_claim_text(c: Censored, claim_kmh: float, who: str, q: Mapping | None = None,
                    over: str = "over the priors") -> str:
    """The claim "``claim_kmh`` is safe" judged on one set's critical speed and an interval.

    The interval's word is :func:`~trackmodel.reporting.intervals.claim_verdict` (never stronger than the
    whole interval).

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

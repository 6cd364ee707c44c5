"""Paired model comparisons with their censored draws (the uncertainty page): the contact model's
change against the linear one's, counted over every draw (censored ones included), against the
width of the intervals over the priors, and the lift-off floor.
"""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..censored import Censored
from ._common import _join
from .compare import pct_range
from .censoring import censored_interval_text, censored_text

__all__ = ["ONE_PCT", "paired_counts", "paired_change_cell", "paired_change_clause",
           "paired_change_text",
           "uq_model_vs_unknowns_text", "uq_lift_floor_text", "uq_contact_paired_text", "floor_note_text",
           "uq_lift_rest_text"]


ONE_PCT = 1.0
"""Paired change [%] above which a draw counts as changed by the other model."""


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


def paired_change_cell(pc: Mapping, digits: int = 1,
                       labels: tuple[str, str] = ("contact only", "linear only")) -> str:
    """A table cell of paired changes: their range over the pairs both models give, then the
    censored pairs counted.

    Parameters
    ----------
    pc : mapping
        :func:`paired_counts`.
    digits : int
        Decimals (default 1).
    labels : tuple of str
        The words of the censored pairs in which only the second model's value is exact, and
        only the first's (default ``'contact only'``, ``'linear only'``).

    Returns
    -------
    str
        ``'-32.7 to +0.0 % (86 draws); 8 contact only, 6 neither'``, ``'+0.0 % (100 draws)'``,
        ``'no draw both reach; 3 linear only'``.
    """
    head = (f"{pct_range(pc['pct'], digits)} ({pc['n_exact']} draws)" if pc["n_exact"] else
            "no draw both reach")
    rest = [f"{pc[k]} {w}" for k, w in (("other_only", labels[0]),
                                       ("linear_only", labels[1]), ("neither", "neither"))
            if pc[k]]
    return head + ("; " + ", ".join(rest) if rest else "")


def paired_change_clause(pc: Mapping, what: str = "the limit", digits: int = 1) -> str:
    """The paired changes of :func:`paired_change_cell` as a clause of a sentence.

    Parameters
    ----------
    pc : mapping
        :func:`paired_counts` (the second model is the contact model).
    what : str
        What is reached (``'3.2 g'``).
    digits : int
        Decimals (default 1).

    Returns
    -------
    str
        ``'-20.9 to +54.8 % over the 27 draws in which both reach 3.2 g; of the others, 3 reach
        it only with the contact model, 14 only with the linear model and 56 with neither
        model'``; ``'nothing: no draw reaches 3.2 g with both models; of the draws, ...'`` where
        none does.
    """
    n = pc["n_exact"]
    head = (f"{pct_range(pc['pct'], digits)} over the {n} draw{'s' if n != 1 else ''} in which "
            f"both reach {what}" if n else f"nothing: no draw reaches {what} with both models")
    rest = [f"{pc[k]} {w}" for k, w in (("other_only", "only with the contact model"),
                                       ("linear_only", "only with the linear model"),
                                       ("neither", "with neither model")) if pc[k]]
    if not rest:
        return head
    first = rest[0].split(" ", 1)
    rest[0] = f"{first[0]} reach{'es' if first[0] == '1' else ''} it {first[1]}"
    return head + ("; of the others, " if n else "; of the draws, ") + _join(rest)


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
    at_rest = [c.flag == "exact" and c.value == 0 for c in (a, b)]
    if not nb:
        head = "The 5-95 % interval is "   # the page's sentence before says no draw is a bound
        if all(at_rest):
            return head + "0 (at rest): in at least 95 % of the draws a wheel lifts at rest."
        if at_rest[0]:
            return head + f"from 0 (at rest) to {censored_text(b, unit, digits)}."
        return head + f"{censored_interval_text(qs, unit, digits)}."
    fl = f"{qs['below_bound']:g} {unit}"
    head = (f"For the {nb} of {n} draws ({100 * nb / n:.0f} %) that lift a wheel at the lowest "
            f"speed searched the onset is at or below {fl}: a bound at the floor of the search, "
            "not a measurement")
    if b.flag == "below":
        return head + "; so is the 95 % quantile: the interval is the floor, not a measurement."
    lo = (f"at or below {fl} (the floor)" if a.flag == "below"
          else "0 (at rest)" if a.flag == "exact" and a.value == 0
          else censored_text(a, unit, digits))
    return head + f"; the 5-95 % interval runs from {lo} to {censored_text(b, unit, digits)}."


def uq_contact_paired_text(changes: Mapping[str, str], n: int, crit: Mapping[str, str],
                           verdicts: Sequence[str], no_width: Sequence[str],
                           overlap: Mapping[str, str]) -> str:
    """The contact model's paired changes over every draw, censored ones counted, and whether the
    model or the unknowns matter more, judged over every paired draw.

    Parameters
    ----------
    changes : mapping of str to str
        The range of the paired changes (:func:`~trackmodel.reporting.compare.pct_range`) of the ``'maxima'``
        and the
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
        Per quantity, :func:`~trackmodel.reporting.intervals.overlap_word` of the two models' intervals.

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


def uq_lift_rest_text(n_rest: int, n: int) -> str:
    """How many draws lift a wheel even at rest on the hill (lift-off speed 0, exact).

    Parameters
    ----------
    n_rest : int
        Draws whose vehicle at rest on the hill already has a track force below zero
        (:func:`trackmodel.validity.rest_minimum`).
    n : int
        Draws in all (>= 1).

    Returns
    -------
    str
        ``'In 59 of 256 draws (23 %) a wheel lifts even at rest on the block, from the geometry
        alone: their lift-off speed is 0.'``, or ``'In no draw does a wheel lift at rest on the
        block: every lift-off needs the motion.'``
    """
    if n_rest <= 0:
        return "In no draw does a wheel lift at rest on the block: every lift-off needs the motion."
    every = "every draw" if n_rest == n else f"{n_rest} of {n} draws ({100 * n_rest / n:.0f} %)"
    return (f"In {every} a wheel lifts even at rest on the block, from the geometry alone: "
            f"{'its' if n_rest == 1 else 'their'} lift-off speed is 0.")

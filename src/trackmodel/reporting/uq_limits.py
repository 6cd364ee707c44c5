"""Uncertainty-page words for the contact study with assumed damper limits and rebound stops: what
is assumed and relative to what, how each interval end moves from the contact study without
them (censored ends as bounds), and why no Sobol ranking is stated for these factors.
"""
from __future__ import annotations

from typing import Mapping, Sequence

from ..censored import Censored
from .assumed_limits import _not_set
from .censoring import censored_text

__all__ = ["uq_limits_assumed_text", "uq_limits_bases_text", "uq_end_change_cell",
           "uq_limits_change_text", "uq_limits_sobol_text"]


def uq_limits_assumed_text(set_name: str, has_damper_limit: bool, has_rebound_stop: bool,
                           damper_note: str | None, rebound_note: str | None, n: int,
                           n_crit: int) -> str:
    """That the damper limits and rebound stops of this study are assumed, and on which draws.

    Parameters
    ----------
    set_name : str
        The build's set.
    has_damper_limit, has_rebound_stop : bool
        Whether the set defines ``damper_knee_velocity`` / ``rebound_travel`` itself.
    damper_note, rebound_note : str or None
        The set's source notes of those keys (a note starting "NOT SET": no published value).
    n, n_crit : int
        Draws of the study (Table 1 peaks) and those with critical speeds.

    Returns
    -------
    str
        Two sentences (Markdown).
    """
    own = [w for w, h in (("a damper knee", has_damper_limit), ("a rebound stop",
                                                                  has_rebound_stop)) if h]
    if not own:
        head = f"The set '{set_name}' defines no damper knee and no rebound stop"
        head += (", and no published value was found for either (its sources: NOT SET)"
                 if _not_set(damper_note) and _not_set(rebound_note) else
                 ", and its sources give no value for either")
        head += ": every value below is assumed, none published"
    else:
        head = (f"The set '{set_name}' defines {' and '.join(own)} of its own; the draws below "
                "replace them by assumed values (and assume the rest), none of them published")
    crit = (f"and its critical speeds on the same {n_crit} draws" if n_crit == n else
            f"its critical speeds on the first {n_crit} of them")
    return (f"{head}. The study runs on the first {n} draws of the same seeded sample (draw *i* "
            f"has the unknowns of draw *i* above, and its own assumed values), the Table 1 peaks "
            f"on all {n}, {crit}.")


def uq_limits_bases_text(bases: Mapping[str, float], basis_speed_kmh: float,
                         wheel_radius_m: float, has_bump_stop: bool = True) -> str:
    """What the assumed ranges are relative to, with the set's values.

    Parameters
    ----------
    bases : mapping
        :func:`trackmodel.propagation.limit_bases`: ``damper_velocity`` [m/s], ``travel`` [m],
        ``k`` [N/m].
    basis_speed_kmh : float
        The speed of the damper velocity [km/h].
    wheel_radius_m : float
        The set's own wheel radius [m].
    has_bump_stop : bool
        Whether the set has a bump stop (its travel is then the set's own; else the default
        travel :func:`trackmodel.validity.station_travel` assumes).

    Returns
    -------
    str
        One sentence.
    """
    return (f"The ranges are relative to the set, so that they mean the same for any vehicle: "
            f"the knee is a fraction of {bases['damper_velocity']:.2f} m/s, the largest damper "
            f"velocity of the set's damped stations at {basis_speed_kmh:g} km/h on the hill "
            f"(contact model, without limits); the rebound travel a fraction of "
            + (f"its {bases['travel']:.3g} m suspension travel to the bump stop" if has_bump_stop
               else f"the {bases['travel']:.3g} m suspension travel the book assumes for a set "
               "without a bump stop")
            + "; the stop's stiffness a "
            f"multiple of its mean spring stiffness, {bases['k'] / 1e3:.4g} kN/m; and the "
            f"radius of the wheel envelope a fraction of its own {wheel_radius_m:.3g} m.")


def _txt(c: Censored, digits: int) -> str:
    return censored_text(c, unit="", digits=digits)


def uq_end_change_cell(a: Censored, b: Censored, digits: int = 1) -> str:
    """How one interval end moves from one study to another, a censored end as its bound.

    Parameters
    ----------
    a, b : Censored
        The end without and with the assumed limits (same unit).
    digits : int
        Decimals.

    Returns
    -------
    str
        ``'-12.3 %'`` (both exact; the book's convention, ``100 (b - a) / a``), ``'from 42.1 to
        not reached up to 60'`` where either is censored (or the first is 0), ``'not reached up
        to 60 (both)'`` where both are the same bound.
    """
    if a.flag == b.flag == "exact":
        if a.value == 0:
            return f"from {_txt(a, digits)} to {_txt(b, digits)}"
        return f"{100.0 * (b.value - a.value) / a.value:+.{digits}f} %"
    if a.flag == b.flag and a.bound == b.bound:
        return f"{_txt(a, digits)} (both)"
    return f"from {_txt(a, digits)} to {_txt(b, digits)}"


def uq_limits_change_text(rows: Sequence[Mapping]) -> str:
    """The headline quantities' intervals with the assumed limits against those without.

    Parameters
    ----------
    rows : sequence of mapping
        Per quantity: ``label`` (words), ``unit`` (text), ``lo_from``, ``hi_from`` (the 5 % and
        95 % quantiles without the limits), ``lo_to``, ``hi_to`` (with them), all
        :class:`~trackmodel.censored.Censored`, and ``n_above_from``, ``n_above_to`` (draws not
        reached without and with them; 0 for a quantity that is not searched), ``n`` (draws).

    Returns
    -------
    str
        One sentence per quantity: the two intervals, each end's change
        (:func:`uq_end_change_cell`), whether both ends fall, rise or neither, and the draws
        not reached where either study has some.
    """
    out = []
    for r in rows:
        lo, hi = r["lo_from"], r["hi_from"]
        lo2, hi2 = r["lo_to"], r["hi_to"]
        ends = [(a, b) for a, b in ((lo, lo2), (hi, hi2))]
        exact = all(a.flag == b.flag == "exact" for a, b in ends)
        mag = [abs(b.value) - abs(a.value) for a, b in ends] if exact else []
        wider = exact and abs(hi2.value - lo2.value) > abs(hi.value - lo.value)
        word = ("both ends fall in magnitude" if mag and all(m < 0 for m in mag) else
                "both ends rise in magnitude" if mag and all(m > 0 for m in mag) else
                f"one end rises and one falls in magnitude, the interval "
                f"{'widens' if wider else 'narrows'}" if mag else
                "an end is censored")
        u = f" {r['unit']}" if r["unit"] else ""
        s = (f"{r['label']}: from [{_txt(lo, 1)}, {_txt(hi, 1)}]{u} to [{_txt(lo2, 1)}, "
             f"{_txt(hi2, 1)}]{u} (5 % end {uq_end_change_cell(lo, lo2)}, 95 % end "
             f"{uq_end_change_cell(hi, hi2)}; {word})")
        if r["n_above_from"] or r["n_above_to"]:
            s += (f"; not reached in {r['n_above_to']} of {r['n']} draws with the limits, "
                  f"{r['n_above_from']} without")
        out.append(s)
    return "; ".join(out) + "." if out else ""


def uq_limits_sobol_text(d: int, n_base: int, s_per_draw: float, budget_s: float) -> str:
    """Why the page ranks none of the assumed factors (no Sobol indices for them).

    Parameters
    ----------
    d : int
        Factors of the study (the unknowns and the assumed ones).
    n_base : int
        The Saltelli base sample the page's linear Sobol indices use.
    s_per_draw : float
        Measured wall time of one draw of the study on this build [s].
    budget_s : float
        The time the page allows the study [s].

    Returns
    -------
    str
        One sentence: the evaluations a Sobol estimate would need, their time, and that no
        ranking of these factors is stated (also where it would fit: a base this small does
        not separate the ranks).
    """
    n_eval = n_base * (d + 2)
    t = n_eval * s_per_draw
    why = (f"about {t:.0f} s at the {s_per_draw:.2f} s a draw measured here, against the "
           f"{budget_s:.0f} s this study may take" if t > budget_s else
           f"about {t:.0f} s at the {s_per_draw:.2f} s a draw measured here, and a base of "
           f"{n_base} does not separate ranks by their bootstrap intervals")
    return (f"No Sobol index is computed for the assumed factors: with all {d} factors, "
            f"Saltelli's scheme at the base {n_base} of the linear indices needs {n_eval} "
            f"contact evaluations, {why}. So this page ranks none of the assumed factors, and "
            "does not say which of them decides an interval.")

"""Validity and contact words (the validity and contact pages): the lift-off onset and the
article's speeds beside it, the unloading of a station, bump stops, the off-axis check, tensile
forces, the contact model's critical speeds beside the linear model's, the counted effects, and
what the contact page's crossing and hull-acceleration figures show.
"""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from .._tools import check_choice
from ._common import _join
from .compare import pct_diff
from .censoring import censored_text

__all__ = ["set_stops_text", "more_terms_text", "contact_terms_text", "contact_model_terms_text",
           "model_text",
           "switches_text", "contact_effects_text",
           "onset_text", "article_speeds_text", "onset_span_text",
           "unloading_text", "rest_text", "bump_stop_text", "offaxis_text", "tensile_text",
           "critical_pair_text", "count_text",
           "crossing_switches_text", "crossing_look_text", "landing_look_text", "accel_look_text",
           "compare_phrase", "peak_pair_text"]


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
        speed searched)'``; an exact 0 (a wheel lifts at rest): ``'a wheel lifts already at
        rest: the onset is 0 km/h, exact'``.
    """
    u = f" {unit}" if unit else ""
    if c.flag == "exact" and c.value == 0:
        return f"{event} already at rest: the onset is 0{u}, exact"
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
    and only where at least two are. A parameter whose onset is 0 at every factor (a wheel lifts
    at rest) leaves it there, said as such, not as a spread of zero.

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
        if all(c.flag == "exact" and c.value == 0 for c in cs):
            other.append(f"`{name}` leaves it at 0 {unit} (a wheel lifts at rest) at every factor")
        elif all(c.flag == "exact" for c in cs):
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
                   preload_N: float, at_rest: bool = False) -> str:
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
    at_rest : bool
        Whether these are the forces of the vehicle at rest (the onset of a set that lifts a
        wheel at rest): then the quasi-static force is the whole force, and nothing moves.

    Returns
    -------
    str
        One or two sentences, forces in kN to two decimals.
    """
    def kn(x):
        return f"{x / 1e3:.2f} kN" if abs(x) >= 50 else f"{x:.1f} N"
    dyn = total_N - quasi_static_N
    where = ("in that position at rest" if at_rest
             else "at rest in the same position on the road")
    if quasi_static_N < 0:
        geo = (f"{where} station {station} would already pull "
               f"on the ground ({kn(quasi_static_N)} of a static load of {kn(static_N)}): the "
               "road's geometry alone lifts this wheel")
    elif quasi_static_N < static_N:
        geo = (f"{where} station {station} would carry "
               f"{kn(quasi_static_N)} of its static load of {kn(static_N)} (the geometry alone "
               f"unloads it by {kn(static_N - quasi_static_N)})")
    else:
        geo = (f"{where} station {station} would carry "
               f"{kn(quasi_static_N)}, more than its static load of {kn(static_N)}")
    dyn_txt = ("nothing moves at rest, so that is its whole force" if at_rest else
               f"the motion changes the force by {'+' if dyn >= 0 else '-'}{kn(abs(dyn))}, to "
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
        its worst position), so a wheel lifts at any speed however low: the lift-off onset is
        0 km/h, exact, and the searches' lowest speeds are floors, not resolution limits.'``
        or ``'At rest every wheel keeps at least 1.20 kN on the block (station 1), so the
        lift-off needs the motion.'``.
    """
    if min_force_N < 0:
        return (f"Even at rest on the block a wheel would pull on the ground (station {station}: "
                f"{min_force_N / 1e3:.2f} kN at its worst position), so a wheel lifts at any speed "
                "however low: the lift-off onset is 0 km/h, exact, and the searches' lowest speeds "
                "are floors, not resolution limits.")
    return (f"At rest every wheel keeps at least {min_force_N / 1e3:.2f} kN on the block (station "
            f"{station}), so the lift-off needs the motion.")


def set_stops_text(set_name: str, has_bump_stop: bool, has_rebound_stop: bool = False,
                   has_damper_limit: bool = False) -> str:
    """The parameter set a page runs, and which stops and damper limits it has.

    Parameters
    ----------
    set_name : str
        The set's name.
    has_bump_stop : bool
        The set defines ``bump_travel`` and ``bump_stiffness``.
    has_rebound_stop, has_damper_limit : bool, optional
        The set defines ``rebound_travel`` (a rebound stop), ``damper_knee_velocity`` (a damper
        blow-off knee); default ``False``.

    Returns
    -------
    str
        ``'the set `reference` and its bump stops'``, ``'the set `x`, which has no bump
        stop'``, ``'the set `x`, its bump and rebound stops and its dampers' blow-off knee'``
        or ``'the set `x` (no bump stop) and its rebound stops'``.
    """
    more = ([f"its {'bump and rebound' if has_bump_stop else 'rebound'} stops"]
            if has_rebound_stop else (["its bump stops"] if has_bump_stop else []))
    if has_damper_limit:
        more.append("its dampers' blow-off knee")
    head = f"the set `{set_name}`" + ("" if has_bump_stop or not more else " (no bump stop)")
    if not more:
        return f"{head}, which has no bump stop"
    return f"{head}, {_join(more)}" if len(more) > 1 else f"{head} and {more[0]}"


def more_terms_text(set_name: str, has_rebound_stop: bool, has_damper_limit: bool) -> str:
    """The contact model's terms beyond lift-off and the bump stop that a set defines.

    Parameters
    ----------
    set_name : str
        The set's name.
    has_rebound_stop, has_damper_limit : bool
        The set defines ``rebound_travel`` (a rebound stop), ``damper_knee_velocity`` (a damper
        blow-off knee).

    Returns
    -------
    str
        For a set with neither ``'The set `x` defines no rebound stop and no damper limit: a
        wheel off the ground may extend without limit and the dampers are linear.'``, else e.g.
        ``'The set `x` also defines a rebound stop and
        a damper blow-off knee: the model has them too (the last section gives their forces),
        and every number of this page includes them.'``
    """
    terms = [w for w, on in (("a rebound stop", has_rebound_stop),
                             ("a damper blow-off knee", has_damper_limit)) if on]
    if not terms:
        return (f"The set `{set_name}` defines no rebound stop and no damper limit: a wheel "
                "off the ground may extend without limit and the dampers are linear.")
    them, their = ("them", "their forces") if len(terms) > 1 else ("it", "its force")
    return (f"The set `{set_name}` also defines {_join(terms)}: the model has {them} too (the "
            f"last section gives {their}), and every number of this page includes {them}.")


def contact_terms_text(has_bump_stop: bool, has_rebound_stop: bool,
                       has_damper_limit: bool) -> tuple[str, str]:
    """What the contact model adds to the linear one for a set, and where the two can differ.

    Parameters
    ----------
    has_bump_stop, has_rebound_stop, has_damper_limit : bool
        The set defines a bump stop (``bump_travel``), a rebound stop (``rebound_travel``),
        a damper blow-off knee (``damper_knee_velocity``).

    Returns
    -------
    (str, str)
        The parenthesis after "lets a wheel lift off where the track would have to pull it",
        e.g. ``"(and adds the set's bump stops)"`` or ``"(and adds the set's bump and rebound
        stops and its dampers' blow-off knee)"``, ``"(the set has no stops and linear
        dampers, so it adds nothing else)"``; and where the models can differ, e.g. ``'a
        wheel lifts off or meets its bump stop'``, ``'a wheel lifts off, meets its bump or
        rebound stop or a damper passes its blow-off knee'``.
    """
    stops = [w for w, on in (("bump", has_bump_stop), ("rebound", has_rebound_stop)) if on]
    if stops and has_damper_limit:
        adds = f"(and adds the set's {_join(stops)} stops and its dampers' blow-off knee)"
    elif stops:
        adds = f"(and adds the set's {_join(stops)} stops)"
    elif has_damper_limit:
        adds = "(and adds the blow-off knee of the set's dampers)"
    else:
        adds = "(the set has no stops and linear dampers, so it adds nothing else)"
    events = ["a wheel lifts off"]
    if stops:
        events.append(f"meets its {' or '.join(stops)} stop")
    if has_damper_limit:
        events.append("a damper passes its blow-off knee")
    where = events[0] if len(events) == 1 else ", ".join(events[:-1]) + " or " + events[-1]
    return adds, where


def contact_model_terms_text(has_bump_stop: bool, has_rebound_stop: bool,
                             has_damper_limit: bool) -> str:
    """What acts in the contact model for a set, for a figure caption's parenthesis.

    Parameters
    ----------
    has_bump_stop, has_rebound_stop, has_damper_limit : bool
        The set defines a bump stop, a rebound stop, a damper blow-off knee.

    Returns
    -------
    str
        ``'wheels may leave the ground, bump stops act'`` (a set with bump stops only, as the
        shipped ones), ``"wheels may leave the ground; the set's bump and rebound stops and its
        dampers' blow-off knee act"`` or ``'wheels may leave the ground; the set has no stops
        and linear dampers'``.
    """
    if has_bump_stop and not (has_rebound_stop or has_damper_limit):
        return "wheels may leave the ground, bump stops act"
    if not (has_bump_stop or has_rebound_stop or has_damper_limit):
        return "wheels may leave the ground; the set has no stops and linear dampers"
    stops = [w for w, on in (("bump", has_bump_stop), ("rebound", has_rebound_stop)) if on]
    terms = [f"{_join(stops)} stops"] if stops else []
    if has_damper_limit:
        terms.append("its dampers' blow-off knee" if stops else "dampers' blow-off knee")
    verb = "act" if stops else "acts"          # "the set's dampers' blow-off knee acts"
    return f"wheels may leave the ground; the set's {_join(terms)} {verb}"


def switches_text(n_switches: int, bump_hits: int = 0, rebound_hits: int = 0,
                  damper_hits: int = 0) -> str:
    """How many switches a contact-model run has, and how many of them are stops or limits.

    Parameters
    ----------
    n_switches : int
        Every switch of the run (contact, stops and damper limits, on and off).
    bump_hits, rebound_hits, damper_hits : int
        Engagements of the bump stops, rebound stops and damper limits, all stations.

    Returns
    -------
    str
        ``'28 contact switches'`` when no stop or limit engages, else e.g. ``'64 switches,
        among them 3 bump-stop and 20 damper-limit engagements'``.
    """
    n = int(n_switches)
    hits = [f"{int(h)} {w} engagement{'s' if int(h) != 1 else ''}" for h, w in
            ((bump_hits, "bump-stop"), (rebound_hits, "rebound-stop"),
             (damper_hits, "damper-limit")) if int(h)]
    if not hits:
        return f"{n} contact switch{'es' if n != 1 else ''}"
    if len(hits) > 1:   # one plural noun at the end: '3 bump-stop and 20 damper-limit engagements'
        hits = [h.rsplit(" ", 1)[0] for h in hits[:-1]] + [hits[-1]]
        if hits[-1].endswith(" engagement"):
            hits[-1] += "s"
    return f"{n} switches, among them {_join(hits)}"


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


def crossing_switches_text(speed_kmh: float, n_switches: int, first, airborne_s: float,
                           bump_hits: int, rebound_hits: int | None = None,
                           damper_hits: int | None = None) -> str:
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
    rebound_hits, damper_hits : int, optional
        Number of rebound-stop and damper-limit engagements, all stations, for a set that
        defines them (``None``: the set has none, and the sentence does not name them).

    Returns
    -------
    str
        ``'At 10 km/h the crossing has **12 switches**; the first wheel to leave the ground is
        station 1, at t = 0.2000 s, +0.300 m from the foot of the block. The wheels are off the
        ground for 0.400 s in total (summed over the stations); the bump stops engage 0
        times.'``, or ``'...; no wheel leaves the ground. ...'``; with ``rebound_hits`` and
        ``damper_hits`` the last clause reads ``'the bump stops engage twice, the rebound
        stops 0 times and the damper limits 30 times.'``
    """
    head = f"At {speed_kmh:g} km/h the crossing has **{n_switches} switches**"
    if first is None:
        head += "; no wheel leaves the ground"
    else:
        st, t, x = first
        head += (f"; the first wheel to leave the ground is station {int(st)}, at t = {t:.4f} s, "
                 f"{x:+.3f} m from the foot of the block")
    def times(n):
        n = int(n)
        return {1: "once", 2: "twice"}.get(n, f"{n} times")

    hits = [f"the bump stops engage {times(bump_hits)}"]
    hits += [f"the {w} {times(h)}" for w, h in (("rebound stops", rebound_hits),
                                                ("damper limits", damper_hits)) if h is not None]
    return (head + f". The wheels are off the ground for {airborne_s:.3f} s in total (summed "
            f"over the stations); {_join(hits)}.")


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


def model_text(model: str, params) -> str:
    """How the book names a model of :data:`trackmodel.timeresp.MODELS` for a set.

    Parameters
    ----------
    model : {'linear', 'unilateral'}
        The model.
    params : VehicleParams
        The set the model runs (what acts in its contact model: its stops and damper limits).

    Returns
    -------
    str
        ``"the article's linear model (every wheel held on the ground)"``, or ``'the contact
        model (' + contact_model_terms_text(...) + ')'``, e.g. ``'the contact model (wheels may
        leave the ground, bump stops act)'`` for a set with bump stops only.
    """
    if model == "linear":
        return "the article's linear model (every wheel held on the ground)"
    check_choice(model, "model", ("linear", "unilateral"))
    terms = contact_model_terms_text(params.has_bump_stop, params.has_rebound_stop,
                                     params.has_damper_limit)
    return f"the contact model ({terms})"


def compare_phrase(ours: float, theirs: float, equal_pct: float = 0.01) -> str:
    """How one value compares with another, as the contact page says it.

    ``'equal (to 0.01 %) to'`` when the relative difference
    (:func:`trackmodel.reporting.compare.pct_diff`) is below ``equal_pct`` in magnitude, else
    ``'12 % above'`` or ``'3.4 % below'`` (two significant digits).

    Parameters
    ----------
    ours : float
        The value described, in any unit.
    theirs : float
        The value it is compared with, same unit.
    equal_pct : float
        Largest relative difference [%] called equal.

    Returns
    -------
    str
        The phrase, to be followed by the compared value (``'... the linear model's 2.1 g'``).
    """
    d = pct_diff(ours, theirs)
    if abs(d) < equal_pct:
        return f"equal (to {equal_pct:g} %) to"
    return f"{abs(d):.2g} % {'above' if d > 0 else 'below'}"


def peak_pair_text(speed_kmh: float, contact_mps2: float, linear_mps2: float) -> str:
    """The contact model's peak hull acceleration at one speed against the linear model's.

    Parameters
    ----------
    speed_kmh : float
        The speed [km/h].
    contact_mps2, linear_mps2 : float
        The peak ``|hull acceleration|`` of the contact and the linear model [m/s^2].

    Returns
    -------
    str
        e.g. ``"at 10 km/h the contact model's peak is 1.12 g, equal (to 0.01 %) to the linear
        model's 1.12 g"`` (the comparison by :func:`compare_phrase`; g = 9.80665 m/s^2).
    """
    from ..params import G

    return (f"at {speed_kmh:g} km/h the contact model's peak is {contact_mps2 / G:.2f} g, "
            f"{compare_phrase(contact_mps2, linear_mps2)} the linear model's "
            f"{linear_mps2 / G:.2f} g")

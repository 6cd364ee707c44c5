"""Lift-off claims judged over what they depend on (the validity page): where the stations are
at the onset, the fine search from near zero (what its grid resolves, every lift-off window it
brackets), what each damper switched off does, and the shares of a station's unloading.
"""
from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np

from ..censored import Censored
from .censoring import censored_text
from .contact_validity import count_text

__all__ = ["block_position_word", "onset_where_text", "onset_positions_text", "fine_sweep_text",
           "lift_windows", "lift_windows_text", "censored_order", "damper_off_text", "unloading_shares_text",
           "dampers_windows_text", "is_at_rest", "onset_source_text", "searched_onsets_text",
           "bracket_text", "onset_cell_text", "rest_sets_text", "lift_off_rest_words"]


def is_at_rest(c: Censored) -> bool:
    """Whether a lift-off onset is the exact 0 of a set that lifts a wheel at rest.

    Parameters
    ----------
    c : Censored
        A lift-off onset (the validity page sets it to ``exact(0.0)`` where
        :func:`trackmodel.validity.rest_minimum` gives a negative margin; a search never
        returns 0, its lowest speed is above it).

    Returns
    -------
    bool
    """
    return c.flag == "exact" and c.value == 0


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
        ``'1.061 km/h, just above the onset found'`` and the like; at 0 km/h with an exact onset
        (a wheel lifts at rest), that the forces are those of the vehicle standing still.
    """
    if flag == "exact" and v_kmh == 0:
        return ("0 km/h: a wheel lifts at rest, so these are the forces of the vehicle standing "
                "on the block where its track force is smallest; nothing moves, so the damper "
                "terms and the wheel's inertia term are zero")
    return f"{v_kmh:.3f} km/h, " + (
        "just above the onset found" if flag == "exact" else
        "just above the speed at which the search starts" if flag == "below" else
        "the top of the searched range, where no wheel lifts")


def onset_positions_text(station: int, t_s: float | None, positions_m: Mapping[int, float],
                         v_kmh: float) -> str:
    """Where the most tensile station and the other stations on the block are at that instant.

    Parameters
    ----------
    station : int
        The most tensile station (1-based).
    t_s : float or None
        The instant [s]; None for the vehicle at rest (no instant, a position).
    positions_m : mapping of int to float
        Per station, its distance from the foot of the block [m].
    v_kmh : float
        The speed [km/h].

    Returns
    -------
    str
        One sentence, e.g. ``'At 1.061 km/h the most tensile station is **station 1**, at
        t = 0.523 s, +0.160 m from the foot of the block (on the top), while station 2 is on
        the rise (+0.010 m). '`` (with a trailing space, for the next sentence); at rest
        ``'At rest the most tensile position puts **station 1** +0.817 m from the foot ...'``.
    """
    where = {i: block_position_word(x) for i, x in positions_m.items()}
    others = [i for i in where
              if i != station and where[i] not in ("before the block", "past the block")]
    head = (f"At rest the most tensile position puts **station {station}** "
            if t_s is None else
            f"At {v_kmh:.3f} km/h the most tensile station is **station {station}**, at "
            f"t = {t_s:.3f} s, ")
    return (head + f"{positions_m[station]:+.3f} m from the foot of the block "
            f"({where[station]}), while "
            + (", ".join(f"station {i} is {where[i]} ({positions_m[i]:+.3f} m)" for i in others)
               or "no other station is on the block") + ". ")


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
        ``tol``, else that the search cannot tell. Where every onset is 0 (a wheel lifts at
        rest with and without the dampers, :func:`is_at_rest`), that no damper can move it.
    """
    if not off:
        return "The set has no damper to switch off."

    def who(labs):
        nums = [lab.removeprefix("station ") for lab in labs if lab != all_label]
        parts = ([("the damper at station " if len(nums) == 1 else
                   "the damper at any one of stations ") + ", ".join(nums[:-1])
                  + (" or " if len(nums) > 1 else "") + nums[-1]] if nums else [])
        return ", or ".join(parts + (["every damper"] if all_label in labs else []))
    if is_at_rest(base) and all(is_at_rest(c) for c in off.values()):
        return (f"With every damper a wheel lifts at rest (0 {unit}), and so it does with "
                f"{who(list(off))} switched off: at rest nothing moves, so no damper carries a "
                "force and the dampers cannot move this onset.")
    said = {-1: "lowers it to {t}", 1: "raises it to {t}", 0: "leaves it at {t}",
            None: "gives {t}, which the search cannot order against the onset with every damper"}
    groups: dict = {}
    for lab, c in off.items():
        groups.setdefault((censored_order(c, base, tol), censored_text(c, unit, digits)),
                          []).append(lab)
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


def unloading_shares_text(static_N: float, quasi_static_N: float, total_N: float,
                          at_rest: bool = False) -> str:
    """How the unloading of a station at the onset splits into geometry and motion, in shares.

    Parameters
    ----------
    static_N : float
        The station's static track load [N] (spring preload plus the wheel's weight).
    quasi_static_N : float
        Its track force at rest in the same position on the road [N].
    total_N : float
        Its track force in the crossing [N] (at rest: ``quasi_static_N``).
    at_rest : bool
        Whether these are the forces of the vehicle at rest (the onset of a set that lifts a
        wheel at rest): then the whole unloading is the geometry's, and there is no motion.

    Returns
    -------
    str
        ``'Of the 7.85 kN the station loses from its static load, the road's geometry alone
        takes 6.26 kN (80 %) and the motion 1.60 kN (20 %).'``; where one part adds load
        instead, the signed parts without shares; where the station is not unloaded, that; at
        rest ``'At rest all of the 15.72 kN the station loses from its static load is the
        road's geometry (quasi-static), 3.95 kN more than its static load of 11.77 kN: at
        0 km/h there is no dynamic part.'``.
    """
    lost, geo, dyn = static_N - total_N, static_N - quasi_static_N, quasi_static_N - total_N
    if lost <= 0:
        return (f"The station is not unloaded: it carries {total_N / 1e3:.2f} kN, its static "
                f"load is {static_N / 1e3:.2f} kN.")
    if at_rest:
        beyond = (f", {-total_N / 1e3:.2f} kN more than its static load of "
                  f"{static_N / 1e3:.2f} kN" if total_N < 0 else "")
        return (f"At rest all of the {lost / 1e3:.2f} kN the station loses from its static load "
                f"is the road's geometry (quasi-static){beyond}: at 0 km/h there is no dynamic "
                "part.")
    if geo >= 0 and dyn >= 0:
        return (f"Of the {lost / 1e3:.2f} kN the station loses from its static load, the road's "
                f"geometry alone takes {geo / 1e3:.2f} kN ({100 * geo / lost:.0f} %) and the "
                f"motion {dyn / 1e3:.2f} kN ({100 * dyn / lost:.0f} %).")
    return (f"The station loses {lost / 1e3:.2f} kN from its static load: the road's geometry "
            f"alone changes its force by {-geo / 1e3:+.2f} kN and the motion by "
            f"{-dyn / 1e3:+.2f} kN, so the two parts do not split the loss into shares.")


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


def onset_source_text(at_rest: bool, station: int, min_force_N: float, static_N: float,
                      unit: str = "km/h") -> str:
    """Which onset the validity page uses on the rest of the page: the fine search's, or the
    exact 0 of a set that lifts a wheel at rest.

    Parameters
    ----------
    at_rest : bool
        Whether a wheel lifts at rest (``rest_minimum(p, road)["lifts_at_rest"]``,
        :func:`trackmodel.validity.rest_minimum`).
    station : int
        The station of the smallest track force at rest (1-5).
    min_force_N : float
        That force, at its worst position on the road [N].
    static_N : float
        That station's static track load [N].
    unit : str
        Unit printed (text only).

    Returns
    -------
    str
        ``'The fine onset replaces the coarse one on the rest of the page.'``, or, at rest,
        ``'On this set neither search decides the onset: a wheel (station 1) lifts off the
        hill at rest, 0 km/h; with the vehicle at its worst position on the block the hill's
        geometry alone unloads it by 15.72 kN, 3.95 kN more than its static load of 11.77 kN
        ...'``.
    """
    if not at_rest:
        return "The fine onset replaces the coarse one on the rest of the page."
    lost = static_N - min_force_N
    beyond = (f", {-min_force_N / 1e3:.2f} kN more than its static load of {static_N / 1e3:.2f} kN"
              if min_force_N < 0 else f" of its static load of {static_N / 1e3:.2f} kN")
    return (f"On this set neither search decides the onset: a wheel (station {station}) lifts off "
            f"the hill at rest, 0 {unit}; with the vehicle at its worst position on the block "
            f"the hill's geometry alone unloads it by {lost / 1e3:.2f} kN{beyond} (the zero-speed "
            "limit, computed exactly at the end of the section on the forces below). The onset "
            f"is 0 {unit}, exact, on the rest of the page, in place of both searches' bounds; the "
            "fine sweep below still shows how the margin changes with speed.")


def searched_onsets_text(coarse: Censored, fine: Censored, at_rest: bool, unit: str = "km/h",
                         digits: int = 3) -> str:
    """The hill's lift-off onset as the two searches found it, and, at rest, the exact 0.

    Parameters
    ----------
    coarse, fine : Censored
        The onsets of the coarse and the fine search [``unit``].
    at_rest : bool
        Whether a wheel lifts at rest (then the onset is 0, whatever the searches found).
    unit : str
        Unit printed.
    digits : int
        Decimals (default 3).

    Returns
    -------
    str
        ``'at or below 0.5 km/h (the lowest speed searched) by the coarse search above,
        1.055 km/h by the fine one'``, or, at rest, ``'0 km/h, exact, since a wheel lifts at
        rest; the searches start above zero: the coarse one above finds at or below 0.5 km/h
        (the lowest speed searched), the fine one ...'``.
    """
    c, f = censored_text(coarse, unit, digits), censored_text(fine, unit, digits)
    if at_rest:
        return (f"0 {unit}, exact, since a wheel lifts at rest; the searches start above zero: "
                f"the coarse one above finds {c}, the fine one {f}")
    return f"{c} by the coarse search above, {f} by the fine one"


def bracket_text(c: Censored, bracket: tuple | None, unit: str = "km/h", digits: int = 2) -> str:
    """A table cell for a lift-off onset: the sweep interval of its crossing, its bound in words,
    or that a wheel lifts at rest.

    Parameters
    ----------
    c : Censored
        The onset [``unit``].
    bracket : tuple of float or None
        ``(lo, hi)``, the sweep interval the refinement closed on [``unit``]; None where there
        is none (an onset at rest).
    unit : str
        Unit printed (for a bound).
    digits : int
        Decimals (default 2).

    Returns
    -------
    str
        ``'1.05-1.09'``, ``'at or below 0.2 km/h (the lowest speed searched)'`` or ``'none: a
        wheel lifts at rest'``.
    """
    if is_at_rest(c):
        return "none: a wheel lifts at rest"
    if c.flag == "exact":
        return f"{bracket[0]:.{digits}f}-{bracket[1]:.{digits}f}"
    return censored_text(c, unit, digits)


def onset_cell_text(c: Censored, unit: str = "km/h", digits: int = 3) -> str:
    """A lift-off onset as a table cell: :func:`~trackmodel.reporting.censoring.censored_text`,
    or an exact 0 (:func:`is_at_rest`) as a wheel lifting at rest.

    Parameters
    ----------
    c : Censored
        The onset [``unit``].
    unit : str
        Unit printed.
    digits : int
        Decimals (default 3).

    Returns
    -------
    str
        ``'1.055 km/h'``, ``'at or below 0.2 km/h (the lowest speed searched)'`` or ``'0 km/h
        (at rest)'``.
    """
    return f"0 {unit} (at rest)" if is_at_rest(c) else censored_text(c, unit, digits)


def rest_sets_text(n_rest: int, n_sets: int, what: str, unit: str = "km/h") -> str:
    """How many of a group of sets lift a wheel at rest, whose onset is then 0 and not the
    sweep's.

    Parameters
    ----------
    n_rest : int
        Sets that lift a wheel at rest.
    n_sets : int
        Sets in the group.
    what : str
        The group's name, plural (``'scaled sets'``).
    unit : str
        Unit printed.

    Returns
    -------
    str
        ``''`` where none does; else e.g. ``'At every one of the 8 scaled sets a wheel lifts at
        rest: there the onset is 0 km/h, exact (the zero-speed limit, not the sweep).'``.
    """
    if n_rest == 0:
        return ""
    who = count_text(n_rest, n_sets, what)
    return (f"{who[0].upper()}{who[1:]} a wheel lifts at rest: there the onset is 0 {unit}, "
            "exact (the zero-speed limit, not the sweep).")


def lift_off_rest_words(at_rest: bool) -> dict[str, str]:
    """The validity page's fixed phrases about the hill's onset, for a set that lifts a wheel at
    rest (no search decides its onset, and its forces belong to a position, not an instant).

    Parameters
    ----------
    at_rest : bool
        Whether a wheel lifts at rest (``rest_minimum(p, road)["lifts_at_rest"]``,
        :func:`trackmodel.validity.rest_minimum`).

    Returns
    -------
    dict of str
        ``limits``: how the limits table's values were found (``'Each limit as the search found
        it'``, at rest with the hill's lift-off excepted); ``when``: when the forces are taken
        (``'at that instant'``, at rest ``'in that position at rest'``); ``found``: the lead of
        the sensitivity's words (``'What the search found, in words:'``, at rest ``'In words:'``).
    """
    if not at_rest:
        return {"limits": "Each limit as the search found it", "when": "at that instant",
                "found": "What the search found, in words:"}
    return {"limits": "Each limit as the search found it, the hill's lift-off excepted (0 km/h, "
                      "exact: a wheel lifts at rest)",
            "when": "in that position at rest", "found": "In words:"}

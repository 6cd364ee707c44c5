"""Uncertainty-page words: the build's set and its priors, the quantile cells of the tables,
the Sobol summary with its censored evaluations counted, the article's speed among the draws,
the contact draws and whether the sample size has settled.
"""
from __future__ import annotations

import math
from typing import Mapping, Sequence

import pandas as pd

from ..censored import above, below
from .censoring import censored_text

__all__ = ["uq_priors_choice", "uq_fixed_text", "uq_factors_inside", "uq_reference_position",
           "uq_lift_off_text", "uq_quantile_cell", "uq_interval_cell", "SOBOL_MOSTLY_CENSORED",
           "sobol_censored_text", "uq_article_speed_text", "uq_contact_counts_text", "uq_settled_text",
           "uq_contact_settled_text"]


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
        :meth:`trackmodel.priors.Priors.frame`: ``factor``, ``unit``, ``low``, ``high``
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
            "On this hill no draw is a bound at the lowest speed searched")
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
        Its position against the 5-95 % interval (:func:`~trackmodel.reporting.intervals.position_word`:
        ``'inside'``,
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
        width [-] (:func:`~trackmodel.reporting.intervals.last_doubling_change`).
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
        the linear interval's width [-] (:func:`~trackmodel.reporting.intervals.end_gap_fraction`; infinite or
        NaN where an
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

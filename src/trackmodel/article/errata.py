"""The errata page's bookkeeping: one summary row per inconsistency, and how an effect is worded.

The errata page (``notebooks/errata.md``) computes the effect of every inconsistency of the article
with :mod:`trackmodel.article.printed` and the solver; this module holds what the page used to
define itself: the summary it fills as it goes (:class:`ErrataSummary`), the wording of a
peak change taken from its effects table (:func:`peak_change_text`), so that a change that is zero
in exact arithmetic reads "none (exactly)" and no other number is rounded to look like zero, and
each section's computation (a :class:`Finding`: the table the page shows and saves, and the
summary rows it adds), so that the page reads as text.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from .._tools import rule_error
from ..inputs import hill, reference_terrain
from ..params import G
from ..solver import simulate, simulate_ss
from .printed import (ERRATA_A, consistent_state_space, instability, literal_effect,
                      printed_state_space)
from .tables import (CRITICAL_SPEED_CLAIMS, HILL_TEXT, MPH, TABLE1, TABLE2,
                     TABLE2_TEXT_SPEEDS_KMH, table3_difference_assignment, table_critical_speed)

__all__ = ["ErrataSummary", "EXACTLY_NONE_PCT", "peak_change_text", "Finding", "PRINTED_ONLY",
           "printed_only", "eq3_instability", "printed_form_effects", "HYPOTHETICAL",
           "hypothetical_effects", "eqs6_14_finding", "printed_models_series", "damper_layouts",
           "hill_angles", "hill_geometry", "height_scaling", "speed_labels", "table2_facts",
           "terrain_peaks", "table3_columns", "limits_table1", "critical_speed_claims",
           "section9_checks"]

EXACTLY_NONE_PCT = 1e-9
"""Peak changes [%] below this are zero in exact arithmetic (round-off of two exact runs of
models that are the same), worded "none (exactly)"."""

COLUMNS = ("erratum", "where", "what", "numerical effect")
"""Columns of the summary table, in order."""


@dataclass
class Finding:
    """One section of the errata page: its table and the summary rows it adds.

    Attributes
    ----------
    table : pandas.DataFrame or None
        What the section shows (and saves), or None for an erratum without a computation.
    rows : list of tuple
        ``(erratum, where, what, numerical effect)`` per inconsistency, in the page's order.
    """

    table: pd.DataFrame | None
    rows: list[tuple[str, str, str, str]] = field(default_factory=list)


@dataclass
class ErrataSummary:
    """The summary table of the errata page, one row per inconsistency, in the page's order."""

    rows: list[dict] = field(default_factory=list)

    def note(self, key: str, where: str, what: str, effect: str) -> None:
        """Add one inconsistency.

        Parameters
        ----------
        key : str
            Short name of the inconsistency (unique on the page).
        where : str
            Where the article prints it (equations, sections, tables).
        what : str
            What is printed, and what is inconsistent about it.
        effect : str
            Its numerical effect, computed on the page (or ``'none'``).

        Raises
        ------
        ValueError
            If ``key`` was noted before.
        """
        if any(r["erratum"] == key for r in self.rows):
            raise rule_error("key", f"{key!r} noted twice", "a key not yet in the summary")
        self.rows.append(dict(zip(COLUMNS, (key, where, what, effect))))

    def add(self, finding: Finding) -> pd.DataFrame | None:
        """Note every summary row of one section of the page (see :meth:`note`).

        Parameters
        ----------
        finding : Finding
            The section's table and rows.

        Returns
        -------
        pandas.DataFrame or None
            The section's table, to save and show.
        """
        for row in finding.rows:
            self.note(*row)
        return finding.table

    def frame(self) -> pd.DataFrame:
        """The summary as a table, columns :data:`COLUMNS` (strings only)."""
        return pd.DataFrame(self.rows, columns=list(COLUMNS))

    def __len__(self) -> int:
        return len(self.rows)


def peak_change_text(effects: pd.DataFrame, setname: str, erratum: str,
                     column: str = "peak change at 25 km/h [%]") -> str:
    """The peak change of one erratum on one set, in words: ``'none (exactly)'`` or ``'3.1 %'``.

    Parameters
    ----------
    effects : pandas.DataFrame
        The errata page's effects table: columns ``set``, ``erratum`` and ``column`` (a peak
        change [%], >= 0).
    setname : str
        The parameter set's row label (e.g. ``'reference'``).
    erratum : str
        The erratum's row label (a key of :data:`trackmodel.article.printed.ERRATA_A`).
    column : str
        The column of peak changes [%] (default the 25 km/h one).

    Returns
    -------
    str
        ``'none (exactly)'`` below :data:`EXACTLY_NONE_PCT`, else the change to two significant
        digits with its unit.

    Raises
    ------
    KeyError
        If the table has no row (or more than one) for that set and erratum.
    """
    r = effects[(effects["set"] == setname) & (effects["erratum"] == erratum)][column]
    if len(r) != 1:
        raise rule_error("effects", f"{len(r)} rows for set {setname!r} and erratum {erratum!r}",
                         "exactly one", error=KeyError)
    c = float(r.iloc[0])
    return "none (exactly)" if c < EXACTLY_NONE_PCT else f"{c:.2g} %"


# -- the page's sections: each computes its table and its summary rows ------------------------
PRINTED_ONLY = {
    "outputs and symbols": ("eqs. (13)-(14), section 8, nomenclature",
                            "4 outputs printed, 6 compared; Y_i used twice; 1_i for l_i", "none"),
    "Table 2 = Table 1": ("section 7, Table 2",
                          "terrain table identical to the hill table; text names 10, 25, 40, 50 "
                          "km/h", "the table cannot be a terrain result; its own text contradicts "
                          "it (> 4 g, > 1.5 s)"),
    "missing parameters": ("sections 4, 11", "M_o, J_o, M_w, K_w, D_w, L not published",
                           "identified from Table 1: M_o, K_w fitted; J_o has no effect on the "
                           "hull bounce; M_w, D_w, L not determined"),
    "ACMP / AMCP": ("abstract, sections 1, 8-10, Table 3", "ACMP 4 times, AMCP 7 times", "none"),
}
"""Inconsistencies whose summary row is the article's text alone: key -> (where, what, effect)."""


def printed_only(key: str) -> Finding:
    """The summary row of an inconsistency without a computation (:data:`PRINTED_ONLY`).

    Parameters
    ----------
    key : str
        A key of :data:`PRINTED_ONLY`.

    Returns
    -------
    Finding
        One row, also as the table (columns :data:`COLUMNS`).
    """
    row = (key, *PRINTED_ONLY[key])
    return Finding(pd.DataFrame([row], columns=list(COLUMNS)), [row])


def eq3_instability(cases: dict) -> Finding:
    """Eq. (3)'s sign of the track spring: how fast the literal eqs. (1)-(3) diverge.

    Parameters
    ----------
    cases : dict
        Set name -> ``(VehicleParams, RoadProfile)`` (the road is not used).

    Returns
    -------
    Finding
        Per set: growth rate [1/s], doubling time [ms], number of unstable eigenvalues, and
        whether eqs. (1)-(3) are stable with every printed difference but eq. (3)'s sign; the
        summary row quotes the first set.
    """
    rows = []
    for name, (p, _) in cases.items():
        inst = instability(printed_state_space(p, "b"))
        rows.append({"set": name, "growth rate [1/s]": inst["growth_rate_per_s"],
                     "doubling time [ms]": 1000 * inst["doubling_time_s"],
                     "unstable eigenvalues": inst["n_unstable"],
                     "stable without eq. 3's sign": printed_state_space(
                         p, "b", errata=("station3_rear", "eq1_2_dampers_1_5")).stable})
    eq3 = pd.DataFrame(rows)
    effect = (f"unstable: growth {eq3['growth rate [1/s]'].iloc[0]:.0f} 1/s, doubling every "
              f"{eq3['doubling time [ms]'].iloc[0]:.1f} ms")
    return Finding(eq3, [("eq. (3) sign of K_w", "eq. (3) vs (9)-(14)",
                          "+K_w(y_w - a): negative wheel stiffness", effect)])


def _largest_change(df: pd.DataFrame) -> pd.Series:
    """Per row of a :func:`literal_effect` table, the larger |change| of the extrema [%]."""
    return df[["d_min_pct", "d_max_pct"]].abs().max(axis=1)


def printed_form_effects(cases: dict) -> pd.DataFrame:
    """Each printed difference of eqs. (6)-(14) alone, and all five, on each set's hill.

    Parameters
    ----------
    cases : dict
        Set name -> ``(VehicleParams, RoadProfile)``.

    Returns
    -------
    pandas.DataFrame
        Per set and erratum (keys of :data:`ERRATA_A`, then ``'all five (as printed)'``): the
        largest change of the hull-acceleration extrema at 10 and 25 km/h [%] and the largest
        gap of the time histories over the peak [-] (4 s, 1 ms step).
    """
    rows = []
    for name, (p, road) in cases.items():
        for e in list(ERRATA_A) + [None]:
            df = literal_effect(p, "a", errata=None if e is None else (e,), speeds_kmh=(10, 25),
                                road=road, t_end=4.0, dt=1e-3)
            ch = _largest_change(df)
            rows.append({"set": name, "erratum": "all five (as printed)" if e is None else e,
                         "peak change at 10 km/h [%]": ch.iloc[0],
                         "peak change at 25 km/h [%]": ch.iloc[1],
                         "largest gap / peak [-]": df["max_abs_diff_over_peak"].max()})
    return pd.DataFrame(rows)


HYPOTHETICAL = {
    "station3_front": ({"L": [1.3, 0.7, -0.1, -0.55, -1.1]}, "station 3 0.1 m behind the centroid"),
    "eq10_K1": ({"k": [110e3, 132e3, 110e3, 110e3, 110e3]}, "k_2 20 % stiffer than k_1"),
    "dampers_1_5_only": ({"D": [20e3, 5e3, 5e3, 5e3, 20e3]}, "5 kN s/m dampers at stations 2-4"),
    "common_wheel": ({"M_w": [60.7, 70, 80, 70, 60.7]}, "heavier middle wheels"),
}
"""Per printed difference that changes nothing on symmetric sets, a vehicle on which it would:
erratum -> (changes to the base set, in SI units, description)."""


def hypothetical_effects(base, road, speed_kmh: float = 25.0) -> pd.DataFrame:
    """Each misprint of :data:`HYPOTHETICAL` alone, on its hypothetical vehicle.

    Parameters
    ----------
    base : VehicleParams
        The set the hypothetical vehicles are changed from.
    road : RoadProfile
        The hill.
    speed_kmh : float
        Speed [km/h] (default 25).

    Returns
    -------
    pandas.DataFrame
        Per erratum: the vehicle's description, the largest change of the hull-acceleration
        extrema [%] and the largest gap over the peak [-] (4 s, 1 ms step).
    """
    col = f"peak change at {speed_kmh:g} km/h [%]"
    rows = []
    for e, (changes, what) in HYPOTHETICAL.items():
        df = literal_effect(base.replace(**changes), "a", errata=(e,), speeds_kmh=(speed_kmh,),
                            road=road, t_end=4.0, dt=1e-3)
        rows.append({"erratum": e, "hypothetical vehicle": what,
                     col: _largest_change(df).iloc[0],
                     "largest gap / peak [-]": df["max_abs_diff_over_peak"].iloc[0]})
    return pd.DataFrame(rows)


def eqs6_14_finding(effects: pd.DataFrame, hypothetical: pd.DataFrame) -> Finding:
    """The summary rows of the misprints of eqs. (6)-(14).

    Parameters
    ----------
    effects : pandas.DataFrame
        :func:`printed_form_effects` of the sets ``'reference'`` and ``'identified'``.
    hypothetical : pandas.DataFrame
        :func:`hypothetical_effects` (at 25 km/h).

    Returns
    -------
    Finding
        Table ``hypothetical``; one row per key of :data:`ERRATA_A`: the change of the hull
        peaks at 25 km/h on both sets (:func:`peak_change_text`) and on its hypothetical vehicle.
    """
    rows = []
    for e, txt in ERRATA_A.items():
        h = hypothetical[hypothetical.erratum == e]
        extra = (f"; {h['peak change at 25 km/h [%]'].iloc[0]:.2g} % with "
                 f"{h['hypothetical vehicle'].iloc[0]}" if len(h) else "")
        rows.append((e, "eqs. (6)-(14)", txt.split(":", 1)[1].strip() if ":" in txt else txt,
                     f"hull peaks at 25 km/h: reference "
                     f"{peak_change_text(effects, 'reference', e)}, "
                     f"identified {peak_change_text(effects, 'identified', e)}" + extra))
    return Finding(hypothetical, rows)


def printed_models_series(p, road, speed_kmh: float = 25.0):
    """The hull acceleration of both literal printed models and of the consistent one.

    Parameters
    ----------
    p : VehicleParams
        The set.
    road : RoadProfile
        The hill.
    speed_kmh : float
        Speed [km/h] (default 25).

    Returns
    -------
    a, b : pandas.DataFrame
        ``a``: ``t`` [s] (0-3 s, 1 ms), ``consistent`` and ``printed_6_14`` [m/s^2];
        ``b``: ``t`` (0-0.15 s, 0.1 ms), ``consistent`` and ``printed_1_3`` [m/s^2].
    """
    inp = road.at_speed(speed_kmh / 3.6, p.L)
    out = []
    for t_end, dt, variant, col in ((3.0, 1e-3, "a", "printed_6_14"),
                                    (0.15, 1e-4, "b", "printed_1_3")):
        t = np.arange(0, t_end + 1e-9, dt)
        out.append(pd.DataFrame({
            "t": t,
            "consistent": simulate_ss(consistent_state_space(p), inp, t_end=t_end, dt=dt).y[0, :, 2],
            col: simulate_ss(printed_state_space(p, variant), inp, t_end=t_end, dt=dt).y[0, :, 2]}))
    return tuple(out)


def damper_layouts() -> Finding:
    """Both damper layouts, each with ``M_o`` and ``K_w`` refitted to Table 1 (hill beta 45 deg).

    Returns
    -------
    Finding
        Per layout (:data:`~trackmodel.article.identify.DAMPER_LAYOUTS`): the dampers D
        [kN s/m], the Table 1 rms and largest residual [%], ``M_o`` [kg] and its bound if
        reached, and the held-out Table 3 rms error [%]; the summary row compares the rms.
    """
    from . import identify as idf

    rows = []
    for lay in idf.DAMPER_LAYOUTS:
        f = idf.fit_table1("beta45", "up", free=idf.IDENTIFIABLE, dampers=lay, n_starts=1)
        rows.append({"dampers": lay, "D [kN s/m]": ", ".join(f"{d / 1e3:g}" for d in f.params.D),
                     "Table 1 rms [%]": 100 * f.rms, "Table 1 largest [%]": 100 * f.max_abs,
                     "M_o [kg]": f.values["M_o"], "M_o at bound": f.at_bound["M_o"] or "",
                     "Table 3 rms [%] (held out)": idf.table3_error(f)[0]})
    damp = pd.DataFrame(rows)
    rms = damp.set_index("dampers")["Table 1 rms [%]"]
    return Finding(damp, [(
        "dampers", "eqs. (1)-(2), (6)-(14) vs eq. (3), section 4",
        "D at stations 1 and 5 only, or D_i = 20 kN s/m at every station",
        f"Table 1 refitted: rms {rms['all']:.1f} % with five dampers, {rms['1+5']:.1f} % with "
        "the printed two: the article most probably computed with five")])


def hill_angles() -> dict[str, float]:
    """What section 6's hill numbers imply through eq. (17), ``tan(beta) = h / x3``.

    Returns
    -------
    dict
        ``beta_from_x3_deg``: the fall's angle of the printed ``x3`` [deg];
        ``x3_from_beta45_m``: the ``x3`` of the printed 45 deg [m].
    """
    h = HILL_TEXT
    return {"beta_from_x3_deg": float(np.degrees(np.arctan(h["h_m"] / h["x3_m"]))),
            "x3_from_beta45_m": float(h["h_m"] / np.tan(np.radians(h["beta_deg"])))}


def _hull_extrema(p, road, speeds_kmh, t_end: float | None = 3.0) -> dict[str, np.ndarray]:
    kw = {} if t_end is None else {"t_end": t_end}
    return simulate(p, road, np.asarray(speeds_kmh, dtype=float) / 3.6, outputs=["y_o_ddot"],
                    **kw).extrema("y_o_ddot")


def hill_geometry(cases: dict, speeds_kmh=TABLE1.speeds_kmh) -> Finding:
    """The hull extrema on both readings of the hill (printed ``x3``, printed ``beta``).

    Parameters
    ----------
    cases : dict
        Set name -> ``(VehicleParams, RoadProfile)`` (the road is not used).
    speeds_kmh : sequence of float
        Speeds [km/h] (default Table 1's).

    Returns
    -------
    Finding
        Per set and speed: minimum and maximum [m/s^2] on each reading and Table 1's; the
        summary row gives the ratios of the extrema (beta 45 over x3 0.375 m).
    """
    rows = []
    for name, (p, _) in cases.items():
        ex = {lab: _hull_extrema(p, road, speeds_kmh)
              for lab, road in (("x3", hill()), ("beta 45", hill(beta_deg=45)))}
        for j, v in enumerate(speeds_kmh):
            rows.append({"set": name, "speed_kmh": v,
                         "min, x3 [m/s²]": ex["x3"]["min"][j],
                         "min, beta 45 [m/s²]": ex["beta 45"]["min"][j],
                         "max, x3 [m/s²]": ex["x3"]["max"][j],
                         "max, beta 45 [m/s²]": ex["beta 45"]["max"][j],
                         "Table 1 min": TABLE1.accel_min[j], "Table 1 max": TABLE1.accel_max[j]})
    geo = pd.DataFrame(rows)
    rmin = geo["min, beta 45 [m/s²]"] / geo["min, x3 [m/s²]"]
    rmax = geo["max, beta 45 [m/s²]"] / geo["max, x3 [m/s²]"]
    return Finding(geo, [(
        "hill x3 vs beta", "section 6, eq. (17)",
        f"x3 = 0.375 m gives beta = {hill_angles()['beta_from_x3_deg']:.1f} deg, not 45",
        f"with beta = 45 deg the hull minimum is x{rmin.min():.2f}-{rmin.max():.2f} deeper, the "
        f"maximum x{rmax.min():.2f}-{rmax.max():.2f}")])


def height_scaling(p, speed_kmh: float = 25.0) -> Finding:
    """The hull extrema on a 6 in (0.1524 m) hill over those on the printed 0.15 m one.

    Parameters
    ----------
    p : VehicleParams
        The set (beta 45 deg hill; the 6 in hill keeps its lengths).
    speed_kmh : float
        Speed [km/h] (default 25).

    Returns
    -------
    Finding
        Table: one row, the ratios ``max`` and ``min`` [-] (1.016 for a linear model); the
        summary row words the change of the maximum [%].
    """
    e15 = _hull_extrema(p, hill(h=0.15, beta_deg=45), [speed_kmh])
    e6in = _hull_extrema(p, hill(h=0.1524, x3=0.15), [speed_kmh])
    r = pd.DataFrame({"max": [e6in["max"][0] / e15["max"][0]],
                      "min": [e6in["min"][0] / e15["min"][0]]})
    return Finding(r, [("6 in = 15 cm", "section 6", "6 in = 0.1524 m",
                        f"{100 * (r['max'].iloc[0] - 1):+.1f} % on every response (linear)")])


def speed_labels(p, road) -> Finding:
    """The hull extrema at the speeds the article's labels name (5 and 15 mph and their km/h).

    Parameters
    ----------
    p : VehicleParams
        The set.
    road : RoadProfile
        The hill.

    Returns
    -------
    Finding
        Per speed (8.05, 10, 24.14, 24, 25 km/h): minimum and maximum [m/s^2]; the summary
        row: how much the minimum changes from 5 mph to "10 km/h" and 15 mph to "25 km/h" [%].
    """
    labels = [5 * MPH, 10.0, 15 * MPH, 24.0, 25.0]
    e = _hull_extrema(p, road, labels)
    d10 = 100 * (e["min"][1] / e["min"][0] - 1)
    d25 = 100 * (e["min"][4] / e["min"][2] - 1)
    return Finding(pd.DataFrame({"speed_kmh": labels, "min [m/s²]": e["min"],
                                 "max [m/s²]": e["max"]}),
                   [("speed labels", "sections 6-8, Table 3",
                     "5/15 mph called 8/24, 10/24 and 10/25 km/h",
                     f"10 vs 8.05 km/h: minimum {d10:+.0f} %; 25 vs 24.14 km/h: {d25:+.1f} %")])


def table2_facts() -> dict:
    """What Table 2 and its text say, computed from the printed tables.

    Returns
    -------
    dict
        ``'identical to Table 1'`` (every cell equal, bool), ``'terrain speeds of the text'``
        and ``'Table 2 columns'`` [km/h], ``'columns above 4 g'`` (the columns whose peak
        exceeds 4 g [km/h]) and ``'longest settling time'`` [s].
    """
    same = all(getattr(TABLE1, f) == getattr(TABLE2, f)
               for f in ("speeds_kmh", "accel_min", "accel_max", "settling_s"))
    return {"identical to Table 1": same,
            "terrain speeds of the text": list(TABLE2_TEXT_SPEEDS_KMH),
            "Table 2 columns": list(TABLE2.speeds_kmh),
            "columns above 4 g": [v for v, m in zip(TABLE2.speeds_kmh, TABLE2.peak_abs)
                                  if m > 4 * G],
            "longest settling time": float(max(TABLE2.settling_s))}


def terrain_peaks(p) -> Finding:
    """The hull extrema on the book's terrain at the terrain speeds of section 7's text.

    Parameters
    ----------
    p : VehicleParams
        The set.

    Returns
    -------
    Finding
        Per speed: minimum and maximum [m/s^2] (the whole profile); the summary row
        (:data:`PRINTED_ONLY` ``'Table 2 = Table 1'``).
    """
    tv = np.array(TABLE2_TEXT_SPEEDS_KMH)
    e = _hull_extrema(p, reference_terrain(), tv, t_end=None)
    return Finding(pd.DataFrame({"speed_kmh": tv, "min [m/s²]": e["min"], "max [m/s²]": e["max"]}),
                   printed_only("Table 2 = Table 1").rows)


def table3_columns() -> Finding:
    """Which computed difference each printed "Difference percentage" cell of Table 3 holds.

    Returns
    -------
    Finding
        :func:`~trackmodel.article.tables.table3_difference_assignment` with its label pairs
        joined by ``' / '``; the summary row lists the cells' computed values [%].
    """
    asg = pd.DataFrame(table3_difference_assignment())
    asg["printed_label"] = asg["printed_label"].map(" / ".join)
    asg["cell"] = asg["cell"].map(" / ".join)
    order = ", ".join(c.replace(" Mph", "").replace(" / ", "/") for c in asg["cell"])
    values = ", ".join(f"{v:.2f}" for v in asg["computed_pct"])
    return Finding(asg, [("Table 3 columns", "Table 3", "difference columns labelled Min, Max, "
                          "Min, Max over 5, 15, 5, 15 mph",
                          f"values are {order} mph: {values} %")])


def limits_table1() -> Finding:
    """Table 1's peaks against the article's three limits (2.3, 3.2 and 4 g).

    Returns
    -------
    Finding
        Per speed: the peak ``|a|`` [m/s^2] and [g] and whether it exceeds each limit; the summary
        row: the first speed over each limit [km/h].
    """
    lim = pd.DataFrame({"speed_kmh": TABLE1.speeds_kmh, "peak |a| [m/s²]": TABLE1.peak_abs,
                        "peak [g]": TABLE1.peak_abs / G})
    for name, gl in (("2.3 g", 2.3), ("3.2 g", 3.2), ("4 g", 4.0)):
        lim[f"over {name}"] = lim["peak |a| [m/s²]"] > gl * G
    first = {n: lim.loc[lim[f"over {n}"], "speed_kmh"].min() for n in ("2.3 g", "3.2 g", "4 g")}
    return Finding(lim, [("limits", "sections 3, 9", "4 g chosen for a medium size vehicle; 2.3 g "
                          "is the medium-speed limit; [14] vs [11]",
                          "Table 1 exceeds " + ", ".join(f"{n} from {v:g} km/h"
                                                         for n, v in first.items()))])


def critical_speed_claims() -> Finding:
    """The article's critical-speed conclusions against what its own tables imply.

    Returns
    -------
    Finding
        Per claim: the article's speed and the table's [km/h] (interpolated,
        :func:`~trackmodel.article.tables.table_critical_speed`); the summary row quotes the
        3.2 g speed of Table 1.
    """
    c = CRITICAL_SPEED_CLAIMS
    crit = pd.DataFrame([
        {"claim": "hill: safe at 3.2 g up to", "article [km/h]": c["hill_safe_at_3p2g_kmh"],
         "its Table 1 implies [km/h]": table_critical_speed(3.2 * G)},
        {"claim": "hill: maximum speed below", "article [km/h]": c["hill_max_kmh_below"],
         "its Table 1 implies [km/h]": table_critical_speed(4.0 * G)},
        {"claim": "terrain: limit at 3.2 g", "article [km/h]": c["terrain_safe_at_3p2g_kmh"],
         "its Table 1 implies [km/h]": table_critical_speed(3.2 * G, TABLE2)},
    ])
    return Finding(crit, [("critical speeds", "sections 9, 10",
                           "25 km/h safe at 3.2 g; terrain 40 km/h at 3.2 g",
                           f"Table 1 reaches 3.2 g at {crit.iloc[0, 2]:.1f} km/h; Table 2 "
                           "(= Table 1) too")])


def section9_checks(cases: dict, speeds_kmh=TABLE1.speeds_kmh) -> Finding:
    """Section 9's "1/3" bounce and section 2's permanent contact, checked on the model.

    Parameters
    ----------
    cases : dict
        Set name -> ``(VehicleParams, RoadProfile)``.
    speeds_kmh : sequence of float
        Speeds [km/h] (default Table 1's).

    Returns
    -------
    Finding
        Per set and speed: the peak hull bounce over the hill's height [-], the lowest total
        track force and the static one [kN]; summary rows for the settling times, the "1/3"
        claim and the tensile track forces.
    """
    outs = ["y_o"] + [f"P_tot_{i}" for i in range(1, 6)]
    rows = []
    for name, (p, road) in cases.items():
        r = simulate(p, road, np.asarray(speeds_kmh, dtype=float) / 3.6, t_end=3.0, outputs=outs)
        low = np.min([r[f"P_tot_{i}"].min(axis=1) for i in range(1, 6)], axis=0)
        for j, v in enumerate(speeds_kmh):
            rows.append({"set": name, "speed_kmh": v,
                         "peak y_o / h [-]": r["y_o"][j].max() / HILL_TEXT["h_m"],
                         "lowest track force [kN]": low[j] / 1000,
                         "static track force [kN]": p.static_load_N / 5 / 1000})
    chk = pd.DataFrame(rows)
    ratio = chk.pivot(index="speed_kmh", columns="set", values="peak y_o / h [-]")
    lift = chk[chk["lowest track force [kN]"] < 0]
    st = np.asarray(TABLE1.settling_s, dtype=float)
    return Finding(chk, [
        ("settling time", "Tables 1-2, sections 9-10", "undefined; 'average 2 s', 'less than 2 s'",
         f"mean {st.mean():.2f} s, largest {st.max():.2f} s; no usual definition reproduces them"),
        ("displacement 1/3", "section 9", "vertical displacement amplitude 1/3 of the input",
         "peak y_o/h " + "; ".join(f"{c}: {ratio[c].max():.2f} (10 km/h) to {ratio[c].min():.2f} "
                                   f"(40 km/h)" for c in ratio.columns)),
        ("tracks in contact", "section 2", "all wheels assumed in contact",
         f"linear track force negative (tension) in {len(lift)} of {len(chk)} cases, down to "
         f"{chk['lowest track force [kN]'].min():.0f} kN: the wheels would lift off")])

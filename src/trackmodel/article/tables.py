r"""The article's published numbers as data, and what its own tables imply.

Everything here is *from the article* (Elhami et al., "Analysis of Off-road Performance for a
Tracked Vehicle"), transcribed as printed, so that the book can put our numbers beside theirs:

* :data:`TABLE1`, :data:`TABLE2`, :data:`TABLE3`: Tables 1-3 exactly as printed (hull vertical
  acceleration extrema in m/s^2 and settling times in s).
* :data:`HILL_TEXT`: the hill geometry as stated in section 6 (which contradicts itself:
  ``x3 = 0.375 m`` and ``beta = 45 deg`` cannot both hold since ``tan(beta) = h/x3``, eq. 17).
* :data:`LIMITS_G` and :data:`CRITICAL_SPEED_CLAIMS`: the acceleration limits of sections 3 and
  9 and the speed limits the article concludes from them.
* :func:`table_critical_speed`, :func:`table3_differences`,
  :func:`table3_difference_assignment`: what the article's own tables imply.

The printed equations are in :mod:`trackmodel.article.printed`.  Units are SI (m, s, m/s^2);
km/h and g appear only in the names of table columns and of arguments ending in ``_kmh`` /
``_g``.
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._tools import first_crossing_sampled

__all__ = [
    "PeakTable", "TABLE1", "TABLE2", "TABLE2_TEXT_SPEEDS_KMH", "TABLE3", "TABLE3_DIFF_PRINTED",
    "HILL_TEXT", "LIMITS_G", "CRITICAL_SPEED_CLAIMS", "SPEED_LABELS", "NAME_SPELLINGS", "MPH",
    "table_critical_speed", "table3_differences", "table3_difference_assignment",
]

MPH = 1.609344
"""Kilometres per mile: 1 mph = 1.609344 km/h (exact, international mile)."""


# -- the tables ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class PeakTable:
    """A table of hull vertical acceleration extrema as printed.

    Attributes
    ----------
    speeds_kmh : tuple of float
        Column speeds as printed [km/h].
    accel_min, accel_max : tuple of float
        Minimum and maximum body hull acceleration [m/s^2], sign as printed.
    settling_s : tuple of float
        Settling time [s] (undefined in the article).
    caption : str
        The caption as printed.
    """

    speeds_kmh: tuple[float, ...]
    accel_min: tuple[float, ...]
    accel_max: tuple[float, ...]
    settling_s: tuple[float, ...]
    caption: str

    def frame(self):
        """The table as a :class:`pandas.DataFrame` (one row per speed)."""
        return pd.DataFrame({"speed_kmh": self.speeds_kmh, "accel_min_mps2": self.accel_min,
                             "accel_max_mps2": self.accel_max, "settling_s": self.settling_s})

    def by_speed(self) -> dict[float, dict[str, float]]:
        """``{speed [km/h]: {'hull_accel_min', 'hull_accel_max' [m/s^2], 'settling_time' [s]}}``,
        the keys of a run's saved metrics."""
        return {v: {"hull_accel_min": lo, "hull_accel_max": hi, "settling_time": ts}
                for v, lo, hi, ts in zip(self.speeds_kmh, self.accel_min, self.accel_max,
                                         self.settling_s)}

    @property
    def peak_abs(self) -> np.ndarray:
        """``max(|min|, |max|)`` per speed [m/s^2]."""
        return np.maximum(np.abs(self.accel_min), np.abs(self.accel_max))


TABLE1 = PeakTable(
    speeds_kmh=(10.0, 25.0, 30.0, 40.0),
    accel_min=(-15.79, -35.79, -44.60, -48.65),
    accel_max=(13.69, 32.64, 39.19, 45.95),
    settling_s=(3.53, 2.0, 1.69, 1.54),
    caption="Table 1 The maximum and minimum responses of vertical acceleration and settling "
            "time for hill input at different speeds")
"""Table 1 (section 6): hill (Belgian block) input, as printed."""

TABLE2 = PeakTable(
    speeds_kmh=(10.0, 25.0, 30.0, 40.0),
    accel_min=(-15.79, -35.79, -44.60, -48.65),
    accel_max=(13.69, 32.64, 39.19, 45.95),
    settling_s=(3.53, 2.0, 1.69, 1.54),
    caption="Table 2 The maximum and minimum responses of vertical acceleration and settling "
            "time against irregular terrain input at different speeds")
"""Table 2 (section 7): irregular terrain, as printed -- every cell equal to Table 1, while the
text of section 7 and Fig. 15 name the speeds 10, 25, 40 and 50 km/h (see
:data:`SPEED_LABELS`)."""

TABLE2_TEXT_SPEEDS_KMH = (10.0, 25.0, 40.0, 50.0)
"""Speeds section 7 says the terrain was run at (Fig. 15 a-d: 50, 40, 25, 10 km/h)."""


@dataclass(frozen=True)
class _Table3:
    speeds_mph: tuple[float, float]
    tosan_min: tuple[float, float]
    tosan_max: tuple[float, float]
    amcp_min: tuple[float, float]
    amcp_max: tuple[float, float]
    caption: str

    @property
    def speeds_kmh(self) -> tuple[float, float]:
        """The mph speeds in km/h (5 mph = 8.05 km/h, 15 mph = 24.14 km/h)."""
        return tuple(v * MPH for v in self.speeds_mph)

    def frame(self):
        rows = []
        for j, v in enumerate(self.speeds_mph):
            rows.append({"speed_mph": v, "speed_kmh": v * MPH,
                         "tosan_min_mps2": self.tosan_min[j], "tosan_max_mps2": self.tosan_max[j],
                         "amcp_min_mps2": self.amcp_min[j], "amcp_max_mps2": self.amcp_max[j]})
        return pd.DataFrame(rows)


TABLE3 = _Table3(
    speeds_mph=(5.0, 15.0),
    tosan_min=(-12.34, -35.5), tosan_max=(10.37, 31.1),
    amcp_min=(-12.56, -35.08), amcp_max=(10.29, 31.01),
    caption="Table 3 The comparison of maximum and minimum vertical acceleration in the 2 models "
            "TOSAN and ACMP at speed of 5 and 15 Mph")
"""Table 3 (section 8): hill input, TOSAN (the article's model) against the AMCP reference
model, hull acceleration [m/s^2] at 5 and 15 mph."""

TABLE3_DIFF_PRINTED = (
    (("Min", "5 Mph"), 2.0), (("Max", "15 Mph"), 1.2), (("Min", "5 Mph"), 1.0),
    (("Max", "15 Mph"), 0.3))
"""The four "Difference percentage" cells of Table 3 as printed, left to right, each with the
labels the printed header gives it: the column header row reads Min, Max, Min, Max and the row of
the TOSAN line under it reads 5 Mph, 15 Mph, 5 Mph, 15 Mph; the values are ~2 %, ~1.2 %, ~1 %,
~0.3 %.  Two cells carry the same label pair, so the labels cannot all be right; see
:func:`table3_difference_assignment`."""

HILL_TEXT = {
    "h_m": 0.15, "h_in": 6.0, "x1_m": 0.15, "x2_m": 0.15, "x3_m": 0.375,
    "alpha_deg": 45.0, "beta_deg": 45.0,
    "quote": "h = a = 6 in. = 15 cm, X_2 = X_1 = 0.15 m, X_3 = 0.375 m and beta = alpha = 45 deg",
}
"""Section 6's hill parameters as printed.  ``tan(alpha) = h/x1`` (eq. 16) gives 45 deg, but
``tan(beta) = h/x3`` (eq. 17) gives 21.8 deg for ``x3 = 0.375 m``; 45 deg would need
``x3 = 0.15 m``.  Also 6 in = 0.1524 m, not 0.15 m."""

LIMITS_G = {"chosen": 4.0, "margin_20pct": 3.2, "high_speed_asphalt": 4.0,
            "medium_speed_gravel": 2.3, "low_speed_terrain": 8.0}
"""Acceleration limits [g] of section 3 (from its reference [14], Table 8; section 9 cites [11]
for the same 4 g) and section 9's 3.2 g ("20 % less than permissible")."""

CRITICAL_SPEED_CLAIMS = {
    "hill_max_kmh_below": 30.0,          # section 9: "less than 30 km/h"
    "hill_safe_at_3p2g_kmh": 25.0,       # section 9: 3.2 g -> 25 km/h
    "terrain_safe_at_3p2g_kmh": 40.0,    # section 9: 3.2 g -> 40 km/h
    "hill_range_kmh": (25.0, 30.0),      # section 10
    "terrain_range_kmh": (40.0, 45.0),   # section 10
}
"""Speed limits the article concludes (sections 9 and 10) [km/h]."""

SPEED_LABELS = [
    ("section 6", "two standard speeds of 5 and 15 Mph, that are equal to 8 and 24 Km/h"),
    ("section 6", "These two speeds are considered as values of 10 and 24 Km/h for simplicity."),
    ("section 6", "Figs. 5 and 6 show inputs related to speeds of 10 and 25 Km/h"),
    ("section 7", "The response of the first tire ... at two standard speeds of 5 and 15 Mph "
                  "shown in Figs. 12 (a and b)  [Fig. 12 caption: 10 and 25 km/h]"),
    ("section 8", "response to the hill or Belgian block at speeds of 10 and 25 km/h"),
    ("section 8 / Table 3", "at two speeds of 5 and 15 Mph"),
    ("section 7 / Table 2", "Table 2 columns 10, 25, 30, 40 km/h; text and Fig. 15: 10, 25, 40, "
                            "50 km/h"),
]
"""Every place the article names the speeds of its standard cases (quoted)."""

NAME_SPELLINGS = {"ACMP": ["abstract", "section 8 (twice)", "Table 3 caption"],
                  "AMCP": ["section 1", "section 8 list (three times)", "Table 3 row",
                           "section 9", "section 10"]}
"""Where the reference model's name is spelled each way (AMCP 706-356 is the handbook)."""


# -- what the article's own tables imply -----------------------------------------------------
def table_critical_speed(limit_mps2: float, table: PeakTable = TABLE1,
                         column: str = "peak") -> float:
    """Speed [km/h] at which a table's acceleration reaches ``limit_mps2``, by linear
    interpolation between its columns.

    Parameters
    ----------
    limit_mps2 : float
        Limit [m/s^2] (3.2 g = 31.38, 4 g = 39.23).
    table : PeakTable
        A printed table of hull acceleration extrema [m/s^2] by speed [km/h] (default
        :data:`TABLE1`).
    column : {'peak', 'min', 'max'}
        Which magnitude: ``max(|min|, |max|)``, ``|min|`` or ``|max|``.

    Returns
    -------
    float
        The first crossing [km/h]; NaN if the table never reaches the limit, or its first speed
        if the limit is already exceeded there.
    """
    v = np.asarray(table.speeds_kmh, float)
    a = {"peak": table.peak_abs, "min": np.abs(table.accel_min),
         "max": np.abs(table.accel_max)}[column]
    return first_crossing_sampled(v, a, limit_mps2)


def table3_differences(relative_to: str = "tosan") -> dict[tuple[str, str], float]:
    """The four percentage differences computed from Table 3's own numbers.

    ``100 |AMCP - TOSAN| / |reference|`` with the reference TOSAN (default) or AMCP, keyed by
    ``('Min'|'Max', '5 Mph'|'15 Mph')``.

    Parameters
    ----------
    relative_to : {'tosan', 'amcp'}
        The reference of the relative difference (default ``'tosan'``; any other value means
        AMCP).

    Returns
    -------
    dict
        ``{(extremum, speed label): difference [%]}`` for the four cells.
    """
    out = {}
    for j, mph in enumerate(("5 Mph", "15 Mph")):
        for lab, tv, av in (("Min", TABLE3.tosan_min[j], TABLE3.amcp_min[j]),
                            ("Max", TABLE3.tosan_max[j], TABLE3.amcp_max[j])):
            ref = tv if relative_to == "tosan" else av
            out[(lab, mph)] = 100 * abs(av - tv) / abs(ref)
    return out


def table3_difference_assignment(relative_to: str = "tosan") -> list[dict]:
    """Which computed difference each printed "Difference percentage" cell holds.

    Tries every assignment of the four printed values (~2, ~1.2, ~1, ~0.3 %) to the four cells
    (Min/Max x 5/15 mph) and keeps the one whose values, computed from the table's own TOSAN and
    AMCP numbers, are closest in the log (relative) sense.

    Parameters
    ----------
    relative_to : {'tosan', 'amcp'}
        The reference of the computed differences (:func:`table3_differences`; default
        ``'tosan'``).

    Returns
    -------
    list of dict
        One per printed column, left to right: ``printed_value_pct``, ``printed_label`` (what the
        header says), ``cell`` (the cell whose computed value it is), ``computed_pct``,
        ``label_correct``.
    """
    comp = table3_differences(relative_to)
    cells = list(comp)
    printed = [v for _, v in TABLE3_DIFF_PRINTED]
    best, best_cost = None, math.inf
    for perm in itertools.permutations(cells):
        cost = sum(math.log(pv / comp[c]) ** 2 for pv, c in zip(printed, perm))
        if cost < best_cost:
            best, best_cost = perm, cost
    return [{"printed_value_pct": pv, "printed_label": lab, "cell": c,
             "computed_pct": comp[c], "label_correct": lab == c}
            for (lab, pv), c in zip(TABLE3_DIFF_PRINTED, best)]

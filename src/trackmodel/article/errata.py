"""The errata page's bookkeeping: one summary row per inconsistency, and how an effect is worded.

The errata page (``notebooks/errata.md``) computes the effect of every inconsistency of the article
with :mod:`trackmodel.article.printed` and the solver; this module holds what the page used to
define itself: the summary it fills as it goes (:class:`ErrataSummary`) and the wording of a
peak change taken from its effects table (:func:`peak_change_text`), so that a change that is zero
in exact arithmetic reads "none (exactly)" and no other number is rounded to look like zero.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import pandas as pd

from .._tools import rule_error

__all__ = ["ErrataSummary", "EXACTLY_NONE_PCT", "peak_change_text"]

EXACTLY_NONE_PCT = 1e-9
"""Peak changes [%] below this are zero in exact arithmetic (round-off of two exact runs of
models that are the same), worded "none (exactly)"."""

COLUMNS = ("erratum", "where", "what", "numerical effect")
"""Columns of the summary table, in order."""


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

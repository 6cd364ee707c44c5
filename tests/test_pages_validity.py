"""The validity page's lift-off onset (notebooks/pages/validity.py, issue 20 items 3-4) for a set
that lifts a wheel at rest and for one that lifts at speed: the onset at rest is an exact 0
(not the search's floor), its tables say so, and a set that needs the motion keeps the search's
onset unchanged."""
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "notebooks"))
from pages import validity as mv  # noqa: E402
from trackmodel import hill, validity as va  # noqa: E402
from trackmodel.censored import exact  # noqa: E402
from trackmodel.params import load_params  # noqa: E402


def test_a_set_that_lifts_at_rest_has_onset_exactly_zero():
    p = load_params("m113")                   # station 1 lifts at rest (margin about -0.34)
    f = mv.fine_lift_off([p], hill(), top_kmh=0.4, step_kmh=0.1, n_geometric=4)
    assert f.at_rest == [True] and f.rest[0] == va.rest_minimum(p, hill())
    assert f.outcome[0] == exact(0.0) and f.outcome[0].to_json() == {
        "value": 0.0, "bound": None, "censored": None}
    assert f.bracket_kmh[0] is None
    # the search itself ends at its floor, as it must when a wheel lifts at any low speed
    assert f.searched[0].flag == "below" and f.searched[0].bound == pytest.approx(mv.FINE_FLOOR_KMH)
    assert f.fails[0].all()
    tab = mv.fine_onset_table(f, ["build's set"])
    row = tab.iloc[0]
    assert row.lift_off_kmh == 0.0 and row.censored == "" and row.bound_kmh is None
    assert row.bracket_kmh == "none: a wheel lifts at rest"


def test_a_set_that_needs_the_motion_keeps_the_searched_onset():
    p = load_params("reference")              # at rest every wheel keeps 1.6 kN (margin +0.2)
    f = mv.fine_lift_off([p], hill(), top_kmh=1.5)
    assert f.at_rest == [False]
    assert f.outcome[0] == f.searched[0] and f.outcome[0].flag == "exact"
    lo, hi = f.bracket_kmh[0]
    assert lo <= f.outcome[0].value <= hi
    # the sweep's margins change sign across the bracket: no lift at lo, a lift at hi
    V = f.sweep_kmh
    assert f.margin[0][np.isclose(V, lo)][0] >= 0 > f.margin[0][np.isclose(V, hi)][0]


def test_limits_table_words_an_onset_at_rest():
    tab = mv.limits_table({("hill", "lift_off"): None, ("terrain", "lift_off"): (12.94, 17.08)},
                          {("hill", "lift_off"): exact(0.0), ("terrain", "lift_off"): exact(13.01)})
    assert list(tab.bracket_kmh) == ["none: a wheel lifts at rest", "12.94-17.08"]
    assert list(tab.speed_kmh) == [0.0, 13.01] and list(tab.censored) == ["", ""]

"""The uncertainty and validity pages' wording of the last reporting section ("Sobol censoring
and the pages' verdicts"): every branch, on hand-worked cases (the counts, bounds and words in
the expected sentences are worked out here from the inputs, not read from the code)."""
import math

import pytest

from trackmodel import reporting as rp


def _counts(n, n_above=0, n_below=0, top=60.0, bottom=1.0):
    return {"n": n, "n_above": n_above, "n_below": n_below,
            "above_bound": top if n_above else None, "below_bound": bottom if n_below else None}


def test_sobol_censored_text_counts_each_side_and_its_bound():
    assert rp.sobol_censored_text(_counts(288)) == "none of its 288 evaluations is censored"
    assert rp.sobol_censored_text(_counts(288, n_above=1)) == (
        "1 of its 288 evaluations is censored (1 not reached up to 60 km/h, each entering the "
        "estimate at 60 km/h)")
    t = rp.sobol_censored_text(_counts(288, n_above=100, n_below=20, top=60.0, bottom=10.0))
    assert t.startswith("120 of its 288 evaluations are censored (")
    assert "100 not reached up to 60 km/h, each entering the estimate at 60 km/h" in t
    assert ("20 at or below 10 km/h (the lowest speed searched), each entering the estimate at "
            "10 km/h") in t
    t = rp.sobol_censored_text(_counts(32, n_below=3, bottom=0.5))
    assert t == ("3 of its 32 evaluations are censored (3 at or below 0.5 km/h (the lowest speed "
                 "searched), each entering the estimate at 0.5 km/h)")


def test_article_speed_text_inside_or_outside():
    t = rp.uq_article_speed_text(25.0, "inside", 0.42, 3.46)
    assert t.startswith("The article's 25 km/h is inside that interval, and 42 % of the draws")
    assert "km/h depends on the unpublished" in t and "(3.46 g at 25 km/h, above 3.2 g)" in t
    t = rp.uq_article_speed_text(25.0, "below", 0.0, 3.1)
    assert "is below that interval" in t and "does not depend" in t and "below 3.2 g" in t


def test_contact_counts_text_same_or_fewer_draws():
    t = rp.uq_contact_counts_text(100, 100)
    assert t == ("The contact model's Table 1 peaks are computed on all 100 draws, and its "
                 "critical speeds on the same 100 draws.")
    t = rp.uq_contact_counts_text(100, 40)
    assert "on the first 40 only, so their intervals below rest on fewer draws" in t


def test_settled_texts():
    assert rp.uq_settled_text(0.1, 128, 256) == (
        "Over the last doubling of the sample (128 to 256 draws) the 5 % and 95 % quantiles "
        "move by at most 10 % of the interval's width: the intervals are settled to about a "
        "tenth of their width.")
    assert "still moving" in rp.uq_settled_text(0.3, 128, 256)
    sizes = {"a": [25, 50, 100], "b": [12, 25, 50]}
    t = rp.uq_contact_settled_text(0.2, sizes, {"a": 0.5, "b": math.inf}, {"a": 0.1, "b": 0.3})
    assert "(50 to 100 for a, 25 to 50 for b)" in t and "about a quarter" in t
    assert "50 % of the linear interval's width from the linear ends for a" in t
    assert "beyond the grid at one end (no width to compare) for b" in t
    assert t.endswith("larger than the sampling error of the interval for a, b.")  # inf > 0.3
    t = rp.uq_contact_settled_text(0.05, sizes, {"a": 0.5, "b": 0.1}, {"a": 0.1, "b": 0.3})
    assert "about a tenth" in t and t.endswith("interval for a, not for b.")
    t = rp.uq_contact_settled_text(0.5, sizes, {"a": 0.0, "b": math.nan}, {"a": 0.1, "b": 0.3})
    assert "still moving" in t and t.endswith("not larger than the sampling error of the "
                                              "interval for any of them.")


@pytest.mark.parametrize("x, word", [(-0.01, "before the block"), (0.0, "on the rise"),
                                     (0.15, "on the top"), (0.30, "on the top"),
                                     (0.31, "on the fall"), (0.675, "past the block")])
def test_block_position_word(x, word):
    assert rp.block_position_word(x) == word


def test_onset_where_and_positions():
    assert rp.onset_where_text(1.0615, "exact") == "1.062 km/h, just above the onset found"
    assert rp.onset_where_text(1.001, "below").endswith("the speed at which the search starts")
    assert rp.onset_where_text(150.0, "above").endswith("where no wheel lifts")
    t = rp.onset_positions_text(1, 0.5234, {1: 0.16, 2: 0.01, 3: -0.6}, 1.061)
    assert t == ("At 1.061 km/h the most tensile station is **station 1**, at t = 0.523 s, "
                 "+0.160 m from the foot of the block (on the top), while station 2 is on the "
                 "rise (+0.010 m). ")
    t = rp.onset_positions_text(2, 0.5, {1: 0.9, 2: 0.2, 3: -0.6}, 1.0)
    assert "(on the top), while no other station is on the block. " in t


def test_onset_where_and_positions_at_rest():
    assert rp.onset_where_text(0.0, "exact") == (
        "0 km/h: a wheel lifts at rest, so these are the forces of the vehicle standing on the "
        "block where its track force is smallest; nothing moves, so the damper terms and the "
        "wheel's inertia term are zero")
    t = rp.onset_positions_text(1, None, {1: 0.817, 2: 0.15, 3: -0.517}, 0.0)
    assert t == ("At rest the most tensile position puts **station 1** +0.817 m from the foot of "
                 "the block (past the block), while station 2 is on the top (+0.150 m). ")
    assert "t = " not in t

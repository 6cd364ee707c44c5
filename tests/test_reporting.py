"""Comparison words and page helpers (trackmodel.reporting).

Every expected value is worked by hand in the comment beside it (arithmetic on the inputs of the
test), never taken from the code under test.
"""
import math
import warnings

import numpy as np
import pandas as pd
import pytest

from trackmodel import reporting as rp


def _t1():
    """A compare_printed-style table: two speeds, min/max/settling rows."""
    runs = [{"speed_kmh": 10.0, "hull_accel_min": -9.0, "hull_accel_max": 11.0,
             "settling_time": 2.0, "contact": {"lift_off": False}},
            {"speed_kmh": 25.0, "hull_accel_min": -20.0, "hull_accel_max": 36.0,
             "settling_time": 1.0, "contact": {"lift_off": True}}]
    printed = {10.0: {"hull_accel_min": -10.0, "hull_accel_max": 10.0, "settling_time": 2.5},
               25.0: {"hull_accel_min": -25.0, "hull_accel_max": 40.0, "settling_time": 1.0}}
    return rp.compare_printed(runs, printed)


def test_pct_diff_and_words():
    assert rp.pct_diff(9.0, 10.0) == pytest.approx(-10.0)          # (9 - 10) / 10
    assert rp.pct_diff(-9.0, -10.0) == pytest.approx(-10.0)        # smaller in magnitude
    assert math.isnan(rp.pct_diff(1.0, 0.0)) and math.isnan(rp.pct_diff(None, 1.0))
    assert rp.within_text([-5.2, 3.1]) == "within 6 %"             # 5.2 rounded up
    assert rp.pct_range([-5.2, 3.1]) == "-5.2 to +3.1 %"
    # a difference that rounds to zero has no sign: "+0.0", never "-0.0"
    assert rp.pct_range([-0.04, -0.01]) == "+0.0 %"
    assert rp.pct_range([-0.04, 0.3]) == "+0.0 to +0.3 %"
    assert rp.holds_word(True) == "holds" and rp.holds_word(False) == "does **not** hold"


def test_diffs_of_selects_rows_by_prefix():
    t = _t1()
    d = rp.diffs_of(t, "max")
    # max: (11 - 10) / 10 = +10 %, (36 - 40) / 40 = -10 %
    np.testing.assert_allclose(d.to_numpy(), [10.0, -10.0])
    s = rp.diffs_of(t, "settling")                                 # (2 - 2.5) / 2.5 = -20 %
    np.testing.assert_allclose(s.to_numpy(), [-20.0, 0.0])


def test_model_gap_is_the_relative_gap_per_speed():
    src = {"TOSAN": {5.0: (-10.0, 20.0)}, "AMCP": {5.0: (-10.2, 19.8)}}
    g = rp.model_gap(src, [5.0])
    # |-10.2 - -10| / 10 = 2 %, |19.8 - 20| / 20 = 1 %
    assert g.loc["min [%]", "5 mph"] == pytest.approx(2.0)
    assert g.loc["max [%]", "5 mph"] == pytest.approx(1.0)


def test_crit_text_and_speed_words():
    assert rp.crit_text({"found": True, "critical_speed_kmh": 23.64}, 150) == "at 23.6 km/h"
    assert rp.crit_text({"found": False, "critical_speed_kmh": None}, 150) == \
        "nowhere up to 150 km/h"
    assert rp.kmh_text(23.64, 60) == "23.6 km/h"
    assert rp.kmh_text(math.inf, 60) == "above 60 km/h"
    assert rp.kmh_text(None, 60) == "above 60 km/h"
    assert rp.position_word(25, 19.3, 26.1) == "inside"
    assert rp.position_word(18, 19.3, 26.1) == "below"
    assert rp.position_word(30, 19.3, math.inf) == "inside"
    assert rp.position_word(27, 19.3, 26.1) == "above"


def test_quantity_text():
    # 35.61 m/s^2 / 9.80665 = 3.631 g
    assert rp.quantity_text("hull_accel_max_v25", 35.61, 60) == "35.61 (+3.63 g)"
    assert rp.quantity_text("hull_accel_min_v25", -19.6133, 60) == "-19.61 (-2.00 g)"
    assert rp.quantity_text("lift_off_kmh", 1.0, 60) == "1.0"
    assert rp.quantity_text("critical_speed_4g_kmh", math.inf, 60) == "above 60"
    assert rp.quantity_text("hull_accel_max_v25", math.nan, 60) == "-"


def test_change_range_from_a_reference_model():
    idx = pd.MultiIndex.from_tuples([(10, "linear"), (10, "contact"), (25, "linear"),
                                     (25, "contact")], names=["speed [km/h]", "model"])
    t = pd.DataFrame({"max": [10.0, 9.0, 20.0, 22.0]}, index=idx)
    # 10 km/h: (9 - 10) / 10 = -10 %; 25 km/h: (22 - 20) / 20 = +10 %
    assert rp.change_range(t, "max", "contact") == "-10.0 to +10.0 %"


def test_steps_along():
    runs = [{"v": 1.0}, {"v": 3.0}, {"v": 2.5}]
    np.testing.assert_allclose(rp.steps_along(runs, "v"), [2.0, -0.5])


def test_reproduced_verdict_and_safe_word():
    assert rp.reproduced_verdict([-5.2, 3.0], "the sourced set") == \
        "yes, within 6 %, by the sourced set"
    assert rp.reproduced_verdict([-12.0], "x") == "**no** by x"            # 12 > 10 %
    assert rp.safe_word(23.64, 25.0) == "contradicted (23.6 km/h)"
    assert rp.safe_word(25.0, 25.0) == "supported (25.0 km/h)"              # at the claim
    assert rp.safe_word(None, 25.0) == "supported (3.2 g never reached)"
    assert rp.safe_word(math.nan, 25.0) == "supported (3.2 g never reached)"


def test_interval_words_never_stronger_than_the_interval():
    assert rp.interval_text({"q5": 19.34, "q95": 26.12}) == "between 19.3 and 26.1 km/h"
    assert rp.interval_text({"q5": 19.34, "q95": None}) == \
        "from 19.3 km/h to beyond the searched speeds"
    assert rp.claim_verdict(19.3, 26.1, 25.0) == "undecided"     # 25 inside
    assert rp.claim_verdict(19.3, 24.0, 25.0) == "contradicted"  # all below 25
    assert rp.claim_verdict(25.5, None, 25.0) == "supported"     # all at or above 25
    assert rp.claim_verdict(19.3, None, 25.0) == "undecided"     # beyond the grid: could be
    assert rp.interval_brackets({"q5": 1.0, "q95": 2.345}) == "[1.00, 2.35]"
    assert rp.interval_brackets({"q5": 19.34, "q95": math.inf}, 1) == "[19.3, beyond]"
    assert rp.interval_brackets(None) == ""
    assert rp.claim_text(23.64, {"q5": 19.34, "q95": 26.12}, 25.0) == (
        "contradicted for the single sourced set (23.6 km/h), and over the priors undecided "
        "(5-95 %: between 19.3 and 26.1 km/h)")
    assert rp.claim_text(23.64, None, 25.0) == \
        "contradicted for the single sourced set (23.6 km/h)"


def test_table_intervals_and_interval_differences():
    t = _t1()
    assert rp.uq_key("min acceleration [m/s²]", 25.0) == "hull_accel_min_v25"
    assert rp.uq_key("max acceleration [m/s²]", 8.05) == "hull_accel_max_v8p05"
    assert rp.uq_key("settling time [s]", 25.0) is None
    quant = {"hull_accel_max_v10": {"q5": 9.0, "q95": 12.0},
             "hull_accel_max_v25": {"q5": 30.0, "q95": 44.0},
             "hull_accel_min_v25": {"q5": -30.0, "q95": -15.0}}
    got = rp.table_intervals(t, quant)
    # rows: (10, min) (10, max) (10, settling) (25, min) (25, max) (25, settling)
    assert got == ["", "[9.00, 12.00]", "", "[-30.00, -15.00]", "[30.00, 44.00]", ""]
    # max: 10 km/h (9 - 10)/10 = -10 %, (12 - 10)/10 = +20 %; 25 km/h (30 - 40)/40 = -25 %,
    # (44 - 40)/40 = +10 %
    np.testing.assert_allclose(rp.interval_pcts(t, quant, "max"), [-10, 20, -25, 10])
    assert rp.interval_pct_range(t, quant, "max") == "-25.0 to +20.0 %"
    # min at 25 km/h against -25: (-30 + 25)/-25 = +20 %, (-15 + 25)/-25 = -40 %
    assert rp.interval_pct_range(t, quant, "min") == "-40.0 to +20.0 %"
    # max: 10 km/h spans -10..+20 % (not all within 10 %), 25 km/h -25..+10 %: neither speed is
    # wholly beyond 10 % on one side -> depends; within 30 % -> yes
    assert rp.interval_reproduced(t, quant, "max") == "depends"
    assert rp.interval_reproduced(t, quant, "max", tol_pct=30) == "yes"
    # min at 25 km/h: -40..+20 % -> depends; a 25 km/h interval [-40, -32] gives +28..+60 %,
    # wholly beyond 10 % -> no
    assert rp.interval_reproduced(t, quant, "min") == "depends"
    quant["hull_accel_min_v25"] = {"q5": -40.0, "q95": -32.0}
    assert rp.interval_reproduced(t, quant, "min") == "no"


def test_last_doubling_change():
    conv = pd.DataFrame({"quantity": ["a", "a", "b", "b"], "n_samples": [8, 16, 8, 16],
                         "q5": [1.0, 1.2, 10.0, 10.0], "q95": [3.0, 3.2, 20.0, math.inf]})
    # a: moves 0.2 and 0.2 over a width 3.2 - 1.2 = 2 -> 0.1; b: q5 moves 0, q95 inf - 20 = inf
    # over an infinite width: inf / inf is NaN -> skipped; so the worst is 0.1
    with warnings.catch_warnings():
        warnings.simplefilter("error")        # the skipped NaN is no warning in a page
        assert rp.last_doubling_change(conv) == pytest.approx(0.1)


def test_overlap_word_and_end_gap_fraction_by_hand():
    a = {"q5": 1.0, "q95": 2.0}
    assert rp.overlap_word(a, {"q5": 2.5, "q95": 3.0}) == "apart"
    assert rp.overlap_word(a, {"q5": -1.0, "q95": 0.5}) == "apart"
    assert rp.overlap_word(a, {"q5": 2.0, "q95": 3.0}) == "overlap"       # touching ends
    # ends 1 and 2 against 0 and 4: gaps 1 and 2, reference width 4 -> 0.5
    assert rp.end_gap_fraction(a, {"q5": 0.0, "q95": 4.0}) == pytest.approx(0.5)
    # an end beyond the grid (inf) is left out: only |1 - 0| / ... remains, and no width -> NaN
    assert math.isnan(rp.end_gap_fraction(a, {"q5": 0.0, "q95": math.inf}))
    assert rp.end_gap_fraction({"q5": 1.0, "q95": math.nan}, {"q5": 0.0, "q95": 4.0}) == \
        pytest.approx(0.25)

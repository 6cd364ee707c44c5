"""The results page's words (reporting, section "results and censored words"): every branch,
with hand-worked expected values."""
import math

import pytest

from trackmodel import reporting as rp
from trackmodel.censored import above, below, exact, quantiles


# ---- a sampled crossing as a censored value ----------------------------------------------

def test_censored_of_a_sampled_crossing_every_branch():
    assert rp.censored_of(23.6) == exact(23.6)
    assert rp.censored_of(math.nan, top=100.0) == above(100.0)
    # reached at the lowest sample: at or below it
    assert rp.censored_of(5.0, top=100.0, floor=5.0) == below(5.0)
    assert rp.censored_of(5.1, top=100.0, floor=5.0) == exact(5.1)
    with pytest.raises(ValueError, match="top"):
        rp.censored_of(math.nan)


# ---- critical speeds in prose, in the CLI and against a claim -------------------------------

def test_reached_text_three_outcomes():
    assert rp.reached_text(exact(23.64)) == "reached at 23.6 km/h"
    assert rp.reached_text(above(150.0)) == "not reached up to 150 km/h"
    assert rp.reached_text(below(5.0)) == ("reached at or below 5 km/h (the lowest speed "
                                           "searched)")


def test_critical_speed_text_for_the_command_line():
    assert rp.critical_speed_text(exact(23.6372), [23.0, 24.0]) == ("23.637 km/h (bracket "
                                                                    "23.00-24.00 km/h)")
    assert rp.critical_speed_text(exact(23.6372)) == "23.637 km/h"
    assert rp.critical_speed_text(above(100.0)) == "not reached up to 100 km/h"
    assert rp.critical_speed_text(below(1.0)) == ("at or below 1 km/h (the lowest speed "
                                                  "searched)")


@pytest.mark.parametrize("c, claim, word", [
    (exact(25.0), 25.0, "supported"),          # at the claim: still safe
    (exact(24.9), 25.0, "contradicted"),
    (above(30.0), 25.0, "supported"),          # above 30 >= 25
    (above(20.0), 25.0, "undecided"),          # above 20: may be below or above 25
    (below(5.0), 25.0, "contradicted"),        # at or below 5 < 25
    (below(30.0), 25.0, "undecided"),          # at or below 30: either side of 25
])
def test_safe_verdict_every_branch(c, claim, word):
    assert rp.safe_verdict(c, claim) == word


def test_safe_claim_text_with_and_without_an_interval():
    assert rp.safe_claim_text(exact(21.94), 25.0, "the sourced set") == (
        "contradicted for the sourced set (21.9 km/h)")
    assert rp.safe_claim_text(below(5.0), 25.0, "this set") == (
        "contradicted for this set (at or below 5 km/h, the lowest speed searched)")
    q = {"q5": 19.3, "q95": 26.1}
    assert rp.safe_claim_text(above(150.0), 25.0, "this set", q) == (
        "supported for this set (not reached up to 150 km/h), and over the priors undecided: "
        "5-95 % between 19.3 and 26.1 km/h")


# ---- intervals over the priors ----------------------------------------------------------------

def test_uq_interval_text_every_form():
    assert rp.uq_interval_text(None) == "not computed"
    assert rp.uq_interval_text({"q5": 19.34, "q95": 26.06}) == "between 19.3 and 26.1 km/h"
    assert rp.uq_interval_text({"q5": 32.45, "q95": None, "n_not_reached": 130.0}) == (
        "from 32.5 km/h to beyond the searched speeds (130 draws not reached)")
    assert rp.uq_interval_text({"q5": math.inf, "q95": math.inf}) == (
        "beyond the searched speeds in at least 95 % of the draws")
    # ends at the lowest speed searched are a bound, not a value
    assert rp.uq_interval_text({"q5": 1.0, "q95": 1.0}, floor=1.0) == (
        "at or below 1 km/h (the lowest speed searched) in at least 95 % of the draws")
    assert rp.uq_interval_text({"q5": 1.0, "q95": 3.46}, floor=1.0) == (
        "from at or below 1 km/h (the lowest speed searched) to 3.5 km/h")
    assert rp.uq_interval_text({"q5": 1.0, "q95": None}, floor=1.0) == (
        "from at or below 1 km/h (the lowest speed searched) to beyond the searched speeds")
    # exactly 0 is a value, not the floor: a wheel lifts at rest (the m113 on the block)
    assert rp.uq_interval_text({"q5": 0.0, "q95": 0.0}, floor=0.2) == (
        "at rest (0 km/h) in at least 95 % of the draws")
    assert rp.uq_interval_text({"q5": 0.0, "q95": 0.93}, floor=0.2) == (
        "from rest (0 km/h) to 0.9 km/h")
    assert rp.uq_interval_text({"q5": 0.0, "q95": 0.1}, floor=0.2) == (
        "from rest (0 km/h) to at or below 0.2 km/h (the lowest speed searched)")
    # the strict-JSON form of each end
    q = {"q5": {"value": 20.0, "bound": None, "censored": None},
         "q95": {"value": None, "bound": 60.0, "censored": "above"}}
    assert rp.uq_interval_text(q) == "from 20.0 km/h to not reached up to 60 km/h"
    # trackmodel.censored.quantiles' result goes to censored_interval_text
    qs = quantiles([exact(10.0), exact(20.0)], (0.05, 0.95))
    assert rp.uq_interval_text(qs) == rp.censored_interval_text(qs)
    assert rp.uq_interval_text(qs) == "between 10.5 and 19.5 km/h (5-95 %)"  # 10 + 0.05 * 10


# ---- the wheel checks of a run ----------------------------------------------------------------

def _w(**kw):
    base = {"checked": True, "model": "linear", "lift_off": False, "lift_off_stations": [],
            "t_lift_off_s": None, "bump_stop": False, "bump_stop_stations": [],
            "t_bump_stop_s": None}
    return {**base, **kw}


def test_wheels_text_every_branch():
    assert rp.wheels_text(_w(checked=False)) == ("wheels: not checked (this model has no "
                                                 "track-force outputs)")
    assert rp.wheels_text(_w()) == ("wheels (linear model): every wheel stays on the ground; "
                                    "no bump stop is hit")
    assert rp.wheels_text(_w(lift_off=True, lift_off_stations=[1], t_lift_off_s=0.1234)) == (
        "wheels (linear model): the wheel at station 1 lifts off (first at t = 0.123 s); "
        "no bump stop is hit")
    assert rp.wheels_text(_w(model="unilateral", lift_off=True, lift_off_stations=[1, 2, 5],
                             bump_stop=True, bump_stop_stations=[3])) == (
        "wheels (contact model, unilateral): the wheels at stations 1, 2 and 5 lift off; "
        "the bump stop at station 3 is hit")
    assert rp.wheels_text(_w(bump_stop=True, bump_stop_stations=[2, 4], t_bump_stop_s=0.5)) == (
        "wheels (linear model): every wheel stays on the ground; the bump stops at stations 2 "
        "and 4 are hit (first at t = 0.500 s)")


def test_lift_off_text_three_outcomes():
    assert rp.lift_off_on_text("hill", exact(3.456)) == "on the hill above 3.46 km/h"
    assert rp.lift_off_on_text("terrain", above(100.0)) == "on the terrain at no speed up to 100 km/h"
    assert rp.lift_off_on_text("hill", below(0.5)) == (
        "on the hill at every speed shown (already at 0.5 km/h, the lowest speed searched)")


def test_runs_lift_text_every_branch():
    speeds = [10, 25, 30, 40]
    assert rp.runs_lift_text([], speeds) == "no hill speed of Table 1 lifts a wheel"
    assert rp.runs_lift_text(speeds, speeds) == "every hill speed of Table 1 lifts a wheel"
    assert rp.runs_lift_text([40], speeds) == ("the hill run at 40 km/h lifts a wheel (of 10, "
                                               "25, 30 and 40 km/h)")
    assert rp.runs_lift_text([30, 25], speeds) == ("the hill runs at 25 and 30 km/h lift a "
                                                   "wheel (of 10, 25, 30 and 40 km/h)")


def test_road_matters_text_every_branch():
    # |48 - 24| = 24 > |24 - 23| = 1: the road matters more
    assert rp.road_matters_text(exact(48.0), exact(24.0), exact(23.0)).startswith(
        ": what the wheel rolls on")
    # |25 - 24| = 1 < |24 - 14| = 10: leaving the ground matters more
    assert rp.road_matters_text(exact(25.0), exact(24.0), exact(14.0)).startswith(
        ": whether the wheel may leave the ground")
    assert rp.road_matters_text(exact(57.2), below(5.0), above(100.0)) == "."


# ---- tables and the scorecard -----------------------------------------------------------------

def test_markdown_table_and_its_checks():
    assert rp.markdown_table(("a", "b"), [("1", "x|y")]) == (
        "| a | b |\n|---|---|\n| 1 | x\\|y |\n")
    with pytest.raises(ValueError, match="rows"):
        rp.markdown_table(("a", "b"), [("1",)])


def test_parameter_differences_lists_only_what_differs():
    this = {"M_o": 4800.0, "k": [410e3, 410e3], "J_o": 7330.0, "bump_travel": None}
    ref = {"M_o": 3700.0, "k": [110e3, 110e3], "J_o": 7330.0, "bump_travel": [0.2, 0.2]}
    assert rp.parameter_differences(this, ref, {"M_o": "kg", "k": "N/m"}) == [
        ("M_o", "4800", "3700", "kg"), ("k", "410000, 410000", "110000, 110000", "N/m"),
        ("bump_travel", "none", "0.2, 0.2", "")]
    assert rp.parameter_differences(ref, ref) == []


@pytest.mark.parametrize("n, words", [(0, "no parameter"), (1, "the parameter"),
                                      (8, "the 8 parameters")])
def test_beside_reference_text_counts(n, words):
    t = rp.beside_reference_text("apc", n)
    assert t.startswith("This book was built for the set `apc`, not the article's vehicle")
    assert f"below, {words} in which it differs" in t


def test_scorecard_markdown_both_builds():
    ref_card = rp.scorecard_markdown([("a", "b", "c")])
    assert ref_card.startswith(rp.SCORECARD_LEAD + "\n\n| article's number | reproduced? |")
    assert ref_card.endswith("| a | b | c |\n")
    other = rp.scorecard_markdown(name="apc", differences=[("M_o", "4800", "3700", "kg")],
                                  headline=[("critical speed", "not reached up to 150 km/h",
                                             "23.6 km/h")])
    assert "reproduced?" not in other and "`apc`" in other
    assert "| M_o | 4800 | 3700 | kg |" in other
    assert "| critical speed | not reached up to 150 km/h | 23.6 km/h |" in other
    same = rp.scorecard_markdown(name="copy", differences=[], headline=[("x", "1", "1")])
    assert "| parameter |" not in same and "no parameter in which" in same


def _evidence(**kw):
    e = dict(who="the sourced set", d_max=[-5.0, 3.0], d_min=[-30.0, 12.0], d_set=[50.0],
             fit=[-2.0, 1.0], held=[4.0, -6.0], over={"max": [-4.0, 2.0], "min": [-40.0, 1.0]},
             over_verdict={"max": "yes", "min": "no"}, gap_art=[0.3, 2.0], gap_ours=[0.1, 0.2],
             claim_kmh=25.0, table_crit=22.0, crit=exact(23.6), q_crit={"q5": 19.3, "q95": 26.1},
             n_samples=256, terrain_crit=above(150.0), lift=below(0.5),
             q_lift={"q5": 1.0, "q95": 3.46}, lift_floor=1.0, slowest_kmh=10.0)
    return {**e, **kw}


def test_scorecard_rows_reference_build():
    rows = dict((r[0], r[1:]) for r in rp.scorecard_rows(_evidence()))
    mx = rows["Table 1, maximum hull acceleration"]
    assert mx[0].startswith("yes, within 5 %, by the sourced set (not fitted to it); over the "
                            "priors within 4 %")
    assert mx[1] == "-5.0 to +3.0 %; 5-95 % over the priors: -4.0 to +2.0 %"
    mn = rows["Table 1, minimum hull acceleration"][0]
    assert mn.startswith("**no** by the sourced set on the printed hill")
    assert "**no** over the priors either" in mn and "a fit within 2 %" in mn
    assert rows["Table 3, AMCP gap of 0.3-2 %"][0].startswith("**no**: our AMCP-style model "
                                                             "agrees with ours to 0.2 %")
    claim = rows["25 km/h safe at 3.2 g over the block"][0]
    assert claim.startswith("by the article's own Table 1 (interpolated): contradicted (22.0 "
                            "km/h); by our model with the sourced set: contradicted (23.6 km/h)")
    assert claim.endswith("(256 draws, 5-95 %) 3.2 g is reached between 19.3 and 26.1 km/h, so "
                          "our model alone cannot decide it")
    assert rows["40-45 km/h on the terrain"][0].endswith("3.2 g is not reached up to 150 km/h")
    lift = rows["all wheels stay on the ground"][0]
    assert lift == ("**no**: on the block a wheel lifts at every speed searched (at or below "
                    "0.5 km/h, the lowest speed searched), so every hill result of "
                    "Table 1 is outside the linear model; over the priors (5-95 %) a wheel lifts "
                    "from at or below 1 km/h (the lowest speed searched) to 3.5 km/h")


def test_scorecard_rows_other_branches():
    rows = dict((r[0], r[1:]) for r in rp.scorecard_rows(_evidence(
        fit=[-20.0], over_verdict={"max": "depends", "min": "not comparable"},
        gap_ours=[0.5, 3.0], q_crit={"q5": 26.0, "q95": None}, lift=exact(12.3),
        table_crit=None, crit=above(150.0))))
    assert "over the priors it depends on the unpublished values" in rows[
        "Table 1, maximum hull acceleration"][0]
    mn = rows["Table 1, minimum hull acceleration"][0]
    assert "not comparable over the priors" in mn and "**no**, even fitted" in mn
    assert rows["Table 3, AMCP gap of 0.3-2 %"][0].startswith("yes: ")
    claim = rows["25 km/h safe at 3.2 g over the block"][0]
    assert "Table 1 (interpolated): supported (3.2 g never reached)" in claim
    assert "with the sourced set: supported (not reached up to 150 km/h)" in claim
    assert claim.endswith("so our model decides it (supported whatever the unknowns)")
    # 12.3 km/h is above the slowest speed of Table 1 (10): not every hill result is invalid
    assert rows["all wheels stay on the ground"][0].startswith(
        "**no**: on the block a wheel lifts above 12 km/h; over the priors")
    rows = dict((r[0], r[1:]) for r in rp.scorecard_rows(_evidence(lift=above(100.0))))
    assert rows["all wheels stay on the ground"][0] == (
        "yes: no wheel lifts on the block up to 100 km/h")


def test_uq_brackets_every_form():
    assert rp.uq_brackets(None) == "not studied"
    assert rp.uq_brackets({"q5": 19.34, "q95": 26.06}) == "[19.3, 26.1]"
    assert rp.uq_brackets({"q5": 32.45, "q95": None}) == "[32.5, beyond]"
    assert rp.uq_brackets({"q5": math.inf, "q95": math.inf}, 2) == "[beyond, beyond]"
    q = {"q5": {"value": None, "bound": 1.0, "censored": "below"},
         "q95": {"value": None, "bound": 60.0, "censored": "above"}}
    assert rp.uq_brackets(q) == "[<= 1, beyond 60]"
    qs = quantiles([exact(10.0), exact(20.0), above(60.0)], (0.05, 0.95))
    assert rp.uq_brackets(qs) == "[11.0, beyond 60]"   # position 0.1: 10 + 0.1 * 10


# ---- the results and AMCP pages' clauses (formerly inline on the pages) ------------------------

def test_build_set_words_three_builds():
    assert rp.is_sourced_build("reference", "shipped")
    assert not rp.is_sourced_build("m113", "shipped")
    assert not rp.is_sourced_build("reference", "mine.toml")
    which, this = rp.build_set_words("reference", "shipped")
    assert this == "the sourced set" and which.startswith("use the *sourced* `reference` set")
    which, this = rp.build_set_words("m113", "shipped")
    assert this == "this build's set `m113`"
    assert which == ("use this build's set `m113`, not the shipped reference set; the "
                     "parameters page shows which values it sets")
    which, this = rp.build_set_words("reference", "mine.toml")     # a file named like the set
    assert this == "this build's set `reference`"
    assert which.startswith("use this build's set `reference`, read from the file `mine.toml`, ")


def test_lift_clauses_say_nothing_without_a_lift():
    assert rp.lift_validity_clause(False) == ""
    assert rp.lift_validity_clause(True).startswith(" (some station's total track force turns "
                                                    "tensile), so the linear model")
    assert rp.track_pull_clause(False) == ""
    assert rp.track_pull_clause(True) == ", so there its answers describe a vehicle whose track could pull"
    assert rp.lift_numbers_clause(False) == ""
    assert rp.lift_numbers_clause(True).startswith(", so every number to the right")


def test_unmatched_columns_text_every_case():
    assert rp.unmatched_columns_text([], []) == ""
    assert rp.unmatched_columns_text([30.0], []) == ("; the printed 30 km/h column(s) have no "
                                                     "terrain run")
    assert rp.unmatched_columns_text([], [50.0, 8.5]) == (", and our 50, 8.5 km/h run(s) have no "
                                                          "printed column")
    assert rp.unmatched_columns_text([30.0], [50.0]) == (
        "; the printed 30 km/h column(s) have no terrain run, and our 50 km/h run(s) have no "
        "printed column")


def test_contact_trends_text_each_trend():
    assert rp.contact_trends_text(True, True) == "hold too"
    assert rp.contact_trends_text(True, False) == ("do not both hold (peak grows: holds; settling "
                                                   "falls: does **not** hold)")
    assert rp.contact_trends_text(False, True) == ("do not both hold (peak grows: does **not** "
                                                   "hold; settling falls: holds)")


def test_priors_4g_clause_thresholds():
    assert rp.priors_4g_clause(0.0) == ""
    assert rp.priors_4g_clause(0.05) == ""                     # 5 % or fewer: no clause
    assert rp.priors_4g_clause(0.06) == ", so over the priors it depends on the unknowns"
    assert rp.priors_4g_clause(0.95) == ", so it does **not** hold over the priors either"
    assert rp.priors_4g_clause(1.0) == ", so it does **not** hold over the priors either"


def test_numerics_text_same_size_or_not():
    # sampling 10 ms lowers a peak by 1.2 %; the gaps are 0.29-1.78 %: 1.2 lies in [0.097, 5.3]
    same = rp.numerics_text(-1.2, -0.4, (0.1, -0.2), (0.29, 1.78), -9.6)
    assert "lowers the Table 3 peaks by up to 1.2 %, every 5 ms by up to 0.4 %" in same
    assert "rectangular pulses at 1 ms change them by 0.1 to -0.2 %" in same
    assert "gaps are 0.3 % to 1.8 % in magnitude: of the same size" in same
    assert "so the numerics alone can explain them" in same and "by 10 %" in same
    # a 10 ms drop of 8 % is more than three times the largest gap (5.3 %)
    other = rp.numerics_text(-8.0, -0.4, (0.1, -0.2), (0.29, 1.78), -9.6)
    assert "of another size" in other and "do not explain them" in other
    # a drop of 0.05 % is below a third of the smallest gap (0.097 %)
    assert "of another size" in rp.numerics_text(-0.05, -0.01, (0.0, 0.0), (0.29, 1.78), -9.6)
    assert "far more than any gap: the article's step was short" in same
    # 10 ms pulses moving a peak by 1 %, less than the largest gap (1.78 %)
    assert "no more than the largest gap" in rp.numerics_text(-1.2, -0.4, (0.1, -0.2),
                                                              (0.29, 1.78), -1.0)

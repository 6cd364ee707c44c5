"""The validity and contact words of `trackmodel.reporting`: every branch, hand-worked values."""
import pytest

from trackmodel import reporting as rp
from trackmodel.censored import above, below, exact


# -- onset_text ------------------------------------------------------------------------------
def test_onset_text_exact_above_below():
    assert rp.onset_text(exact(1.0554)) == "a wheel lifts from 1.06 km/h on"
    assert rp.onset_text(above(100.0)) == "no wheel lifts up to 100 km/h"
    assert rp.onset_text(below(0.5)) == (
        "a wheel lifts already at the lowest speed searched: the onset is at or below 0.5 km/h "
        "(the lowest speed searched)")
    assert rp.onset_text(exact(7.09), "the stop is met", "the stop is not met",
                         digits=1) == "the stop is met from 7.1 km/h on"
    assert rp.onset_text(above(100.0), "the stop is met", "the stop is not met",
                         digits=1) == "the stop is not met up to 100 km/h"


# -- article_speeds_text -----------------------------------------------------------------------
def test_article_speeds_text_every_branch():
    every = ("every hill speed of the article (10-40 km/h) lies above the onset, outside the "
             "linear model's validity")
    assert rp.article_speeds_text(below(0.5)) == every
    assert rp.article_speeds_text(exact(1.06)) == every
    assert rp.article_speeds_text(exact(10.0)) == every            # at the lowest speed: outside
    assert rp.article_speeds_text(exact(25.04)) == (
        "the article's hill speeds above 25.0 km/h (of 10-40 km/h) lie outside the linear "
        "model's validity, the lower ones inside")
    assert rp.article_speeds_text(exact(40.0)).startswith("the article's hill speeds above 40.0")
    none = "no hill speed of the article (10-40 km/h) reaches the onset"
    assert rp.article_speeds_text(exact(40.5)) == none
    assert rp.article_speeds_text(above(100.0)) == none
    assert rp.article_speeds_text(above(40.0)) == none
    assert rp.article_speeds_text(above(30.0)) == (
        "no hill speed of the article up to 30 km/h reaches the onset; above that the search "
        "did not look")


# -- onset_span_text ---------------------------------------------------------------------------
def test_onset_span_text_ranks_only_measured_spreads():
    txt = rp.onset_span_text({"D": [exact(1.211), exact(1.056), exact(0.761)],
                              "D_w": [exact(1.056), exact(1.056), exact(1.057)],
                              "J_o": [exact(1.106), exact(1.056), exact(1.609)]})
    # spreads by hand: D 1.211 - 0.761 = 0.450, J_o 1.609 - 1.056 = 0.553, D_w 0.001
    assert txt == ("Halving and doubling moves the onset by 0.553 km/h for `J_o` (from 1.056 to "
                   "1.609 km/h), the largest of the measured spreads; by 0.450 km/h for `D` "
                   "(from 0.761 to 1.211 km/h); by 0.001 km/h for `D_w` (from 1.056 to 1.057 "
                   "km/h), the smallest.")


def test_onset_span_text_single_measured_spread_is_not_ranked():
    txt = rp.onset_span_text({"D": [exact(1.0), exact(1.5)]})
    assert txt == "Halving and doubling moves the onset by 0.500 km/h for `D` (from 1.000 to 1.500 km/h)."
    assert "largest" not in txt and "smallest" not in txt


def test_onset_span_text_censored_at_a_floor_is_not_a_spread():
    floor = [below(0.2)] * 3
    txt = rp.onset_span_text({"D": floor, "M_w": floor})
    assert txt == ("Halving or doubling any of `D`, `M_w` leaves it at or below 0.2 km/h (the "
                   "lowest speed searched) at every factor.")
    assert "0.000" not in txt
    txt = rp.onset_span_text({"D": floor})
    assert txt == ("Halving and doubling: `D` leaves it at or below 0.2 km/h (the lowest speed "
                   "searched) at every factor.")
    txt = rp.onset_span_text({"D": floor, "M_w": [below(0.3)] * 3})
    assert txt == ("Halving and doubling: `D` leaves it at or below 0.2 km/h (the lowest speed "
                   "searched) at every factor; `M_w` leaves it at or below 0.3 km/h (the lowest "
                   "speed searched) at every factor.")


def test_onset_span_text_mixed_censored_and_exact():
    txt = rp.onset_span_text({"J_o": [below(0.2), exact(0.45), exact(0.9)],
                              "D": [exact(0.3), exact(0.4)]})
    assert txt == ("Halving and doubling moves the onset by 0.100 km/h for `D` (from 0.300 to "
                   "0.400 km/h). `J_o` moves it from at or below 0.2 km/h (the lowest speed "
                   "searched) to 0.900 km/h (a bound, not a measured spread).")
    up = rp.onset_span_text({"M_w": [exact(5.0), above(10.0)]})
    assert up == ("Halving and doubling: `M_w` moves it from 5.000 km/h to not reached up to 10 "
                  "km/h (a bound, not a measured spread).")


def test_onset_span_text_nothing():
    assert rp.onset_span_text({}) == "No parameter was varied."


# -- unloading_text ----------------------------------------------------------------------------
def test_unloading_text_geometry_alone_lifts():
    txt = rp.unloading_text(1, 10001.3, -10413.6, -11164.8, 8922.6)
    # the motion: -11164.8 - (-10413.6) = -751.2 N
    assert txt == ("At rest in the same position on the road station 1 would already pull on the "
                   "ground (-10.41 kN of a static load of 10.00 kN): the road's geometry alone "
                   "lifts this wheel; the motion changes the force by -0.75 kN, to -11.16 kN. "
                   "The static load it starts from is the suspension spring's static preload, "
                   "8.92 kN, plus the wheel's weight, 1.08 kN: a load the wheel carries at rest, "
                   "stated apart from the parts that unload it.")


def test_unloading_text_partly_unloaded_and_loaded():
    txt = rp.unloading_text(1, 7852.2, 1596.3, -1.7, 7256.9)
    assert txt.startswith("At rest in the same position on the road station 1 would carry "
                          "1.60 kN of its static load of 7.85 kN (the geometry alone unloads it "
                          "by 6.26 kN); the motion changes the force by -1.60 kN, to -1.7 N.")
    assert "cause" not in txt
    more = rp.unloading_text(3, 5000.0, 6000.0, 6500.0, 4000.0)
    assert more.startswith("At rest in the same position on the road station 3 would carry "
                           "6.00 kN, more than its static load of 5.00 kN; the motion changes "
                           "the force by +0.50 kN, to 6.50 kN.")


# -- bump_stop_text ----------------------------------------------------------------------------
def test_bump_stop_text_branches():
    t = rp.bump_stop_text([0.2] * 5, [1.1e6] * 5, "ASSUMPTION: a round value. ", "reference")
    assert t == ("The set `reference` puts the bump stop at 0.20 m of jounce above the static "
                 "position at every station (stiffness 1.1 MN/m). Its source note: "
                 "\"ASSUMPTION: a round value.\"")
    t = rp.bump_stop_text([0.15, 0.15, 0.15, 0.15, 0.12], [4.1e6] * 5, None, "apc")
    assert t == ("The set `apc` puts the bump stop at 0.15, 0.15, 0.15, 0.15, 0.12 m of jounce "
                 "above the static position at stations 1-5 (stiffness 4.1 MN/m). "
                 "The set gives no source for it.")
    t = rp.bump_stop_text([0.2] * 5, [1e6, 1e6, 2e6, 1e6, 1e6], None, "y")
    assert "(stiffness 1, 1, 2, 1, 1 MN/m)." in t
    assert rp.bump_stop_text(None, None, None, "bare", default_m=0.2) == (
        "The set `bare` defines no bump stop (the contact model has none). The validity check "
        "assumes 0.20 m.")
    assert rp.bump_stop_text(None, None, None, "bare") == (
        "The set `bare` defines no bump stop (the contact model has none).")
    assert rp.bump_stop_text([0.2] * 5, None, "", "x").endswith(
        "above the static position at every station. The set gives no source for it.")


def test_rest_text_both_branches():
    assert rp.rest_text(-10413.6, 1) == (
        "Even at rest on the block a wheel would pull on the ground (station 1: -10.41 kN at its "
        "worst position), so a wheel lifts at any speed however low: the lift-off onset is "
        "0 km/h, exact, and the searches' lowest speeds are floors, not resolution limits.")
    assert rp.rest_text(1203.0, 2) == (
        "At rest every wheel keeps at least 1.20 kN on the block (station 2), so the lift-off "
        "needs the motion.")
    assert rp.rest_text(0.0, 2).startswith("At rest every wheel keeps at least 0.00 kN")


# -- offaxis_text, tensile_text, count_text ----------------------------------------------------
def test_offaxis_text():
    assert rp.offaxis_text([0.5, 30, 60], [0.9, -5, -13.34], -8, "The hill's curve") == (
        "The hill's curve continues down to -13.3 at 60 km/h, off the axis.")
    assert rp.offaxis_text([0.5, 30, 60], [0.9, -5, -7.9], -8, "the hill's curve") == ""
    assert rp.offaxis_text([1, 2], [-8.0, -1.0], -8, "c") == ""            # on the axis' edge


def test_tensile_text():
    assert rp.tensile_text(True, 10) == "At 10 km/h the track forces of the hill already turn tensile."
    assert rp.tensile_text(False, 10) == "At 10 km/h every track force of the hill stays compressive."


def test_count_text():
    assert rp.count_text(4, 4, "speeds") == "at every one of the 4 speeds"
    assert rp.count_text(0, 4, "speeds") == "at none of the 4 speeds"
    assert rp.count_text(3, 4, "speeds") == "at 3 of the 4 speeds"


# -- critical_pair_text ------------------------------------------------------------------------
def test_critical_pair_text_branches():
    assert rp.critical_pair_text(3.2, exact(23.6), exact(23.6)) == (
        "at 3.2 g the critical speed is 23.6 km/h with both models (equal to 0.01 %)")
    # (21.0 - 21.5) / 21.5 = -2.33 %
    assert rp.critical_pair_text(3.2, exact(21.0), exact(21.5)) == (
        "at 3.2 g the critical speed is 21.0 km/h with the contact model, 2.3 % below the linear "
        "one's 21.5 km/h")
    assert rp.critical_pair_text(4, exact(44.0), exact(40.0)).endswith("10 % above the linear "
                                                                      "one's 40.0 km/h")
    assert rp.critical_pair_text(4, above(100.0), above(100.0)) == (
        "at 4 g the critical speed is not reached up to 100 km/h with both models")
    assert rp.critical_pair_text(4, above(100.0), exact(40.0), exact(45.04)) == (
        "at 4 g the critical speed is not reached up to 100 km/h with the contact model and "
        "40.0 km/h with the linear one; on the wheel envelope, 45.0 km/h")
    assert rp.critical_pair_text(4, above(100.0), above(60.0)) == (
        "at 4 g the critical speed is not reached up to 100 km/h with the contact model and not "
        "reached up to 60 km/h with the linear one")


def test_every_new_word_function_is_exported():
    for n in ("amcp_vehicle_text", "amcp_layout_text", "amcp_offset_text", "table3_which_text",
              "article_set_note", "amcp_conclusion_text", "set_stops_text",
              "contact_effects_text", "onset_text", "rest_text", "article_speeds_text",
              "onset_span_text", "unloading_text", "bump_stop_text", "offaxis_text",
              "tensile_text", "critical_pair_text", "count_text"):
        assert n in rp.__all__


@pytest.mark.parametrize("c", [exact(1.0), above(100.0), below(0.5)])
def test_no_nan_or_inf_in_any_onset_word(c):
    for t in (rp.onset_text(c), rp.article_speeds_text(c)):
        assert "nan" not in t and "inf" not in t


def test_set_stops_text():
    assert rp.set_stops_text("reference", True) == "the set `reference` and its bump stops"
    assert rp.set_stops_text("bare", False) == "the set `bare`, which has no bump stop"


def test_contact_effects_text_counts_and_reasons():
    t = rp.contact_effects_text(3, 4, 0, 4)
    assert t == ("The largest downward acceleration (the minimum) is smaller in magnitude with the "
                 "contact model at 3 of the 4 speeds: a wheel that leaves the ground cannot pull "
                 "the hull down. The upward peak comes before the first switch at every one of "
                 "the 4 speeds: until the first switch every wheel is on the ground and the two "
                 "models are the same model. The settling time is longer with the contact model "
                 "at none of the 4 speeds.")
    t = rp.contact_effects_text(0, 0, 4, 4)
    assert t == ("The largest downward acceleration (the minimum) is smaller in magnitude with the "
                 "contact model at none of the 4 speeds. The upward peak comes before the first "
                 "switch at none of the 4 speeds. The settling time is longer with the contact "
                 "model at every one of the 4 speeds.")


# -- the AMCP page's words -----------------------------------------------------------------------
def test_amcp_vehicle_text_both_branches():
    a = rp.amcp_vehicle_text("reference", True)
    assert a.startswith("this build's set, `reference`, is the article's vehicle, so the page "
                        "runs the **identified** set")
    b = rp.amcp_vehicle_text("apc", False)
    assert b.startswith("this build's set, `apc`, is not the article's vehicle, so the page runs "
                        "the AMCP-style model **of that set** against ours")
    assert "verdicts are not shown" in b and "identified" not in b


def test_amcp_layout_text_branches():
    t = rp.amcp_layout_text(True, 1.2e-5, 1e-12, 0.0031, 0.04)
    # theta^2 / 2 = 0.0008 -> 0.08 %
    assert t.startswith("With the gravity handled correctly the hull acceleration peaks of the "
                        "two models agree to within 1.2e-05 % (the resolution of the peak search "
                        "between grid points; the time histories agree to 1.0e-12 of the peak, the "
                        "integration tolerance), and the "
                        "pitch outputs by 0.0031 % at most. Two explanations are possible.")
    assert "0.040 rad" in t and "theta^2/2 = 0.08 %" in t and t.endswith("which breaks the symmetry:")
    u = rp.amcp_layout_text(False, 0.02, 3e-4, 0.5, 0.1)
    assert ("peaks of the two models differ by up to 2.0e-02 % (the time histories differ by up "
            "to 3.0e-04 of the peak), and the pitch outputs by 0.5 % at most.") in u
    assert "resolution" not in u
    assert "not symmetric" in u and "theta^2/2 = 0.5 %" in u
    assert u.endswith("shows how the gap changes with the layout:")


def test_amcp_offset_text_branches():
    # ratio 1e-6 / 1e-12 = 1e6 > 100
    t = rp.amcp_offset_text(True, 1e-12, 1e-6, 0.05, True)
    assert "1.0e-12 with the symmetric stations, 1.0e-06 with the centroid 0.25 m back, 1.0e+06 " \
           "times more; on the peaks, 0.05 %." in t
    assert "So the symmetric layout is what makes" in t
    assert t.endswith("In both layouts the peaks differ by far less than the 0.3 % to 2 % of Table 3.")
    t = rp.amcp_offset_text(True, 1e-6, 2e-6, 0.2, True)
    assert "Breaking the symmetry does not open the gap" in t and "by less than the 0.3" in t
    t = rp.amcp_offset_text(False, 1e-6, 2e-4, 1.0, True)                 # ratio 200
    assert "the set's own stations" in t and "opens the gap by more than a factor of 100." in t
    assert "as much as the 0.3 % to 2 %" in t
    t = rp.amcp_offset_text(False, 1e-4, 2e-4, 3.0, False)                # ratio 2
    assert t.endswith("Moving the centroid changes the gap by less than a factor of 100.")
    assert "Table 3" not in t
    assert "more than the 0.3 % to 2 %" in rp.amcp_offset_text(False, 1e-4, 2e-4, 3.0, True)


def test_table3_which_and_article_set_note():
    assert rp.table3_which_text("identified", True).startswith("the identified set, and below it")
    t = rp.table3_which_text("apc", False)
    assert t.startswith("the set `apc`, AMCP-style against TOSAN") and "not set beside it" in t
    assert rp.article_set_note("identified", "reference", True) == "(The `identified` set on its hill.)"
    assert rp.article_set_note("identified", "apc", False) == (
        "This section is about the article's own numbers, so it runs the `identified` set (the "
        "article's vehicle) whatever the build (this build: `apc`).")


def test_amcp_conclusion_text_article_and_other():
    a = rp.amcp_conclusion_text("identified", True, True, 1e-5, 0.01, 5.04, (1.04, 2.0, 3.0))
    assert "of `identified` by at most 1.0e-05 % (symmetric layout) or 0.01 %" in a
    assert "They cannot produce the 0.3 % to 2 % of Table 3." in a
    assert "differences of 1.0 % to 2.0 % and 3.0 % respectively" in a
    assert "up to 5.0 % on the acceleration peaks" in a
    assert a.count("\n* ") == 2 and "held-out prediction" in a
    assert "They can produce" in rp.amcp_conclusion_text("i", True, True, 1e-5, 0.5, 5, (1, 2, 3))
    b = rp.amcp_conclusion_text("apc", False, False, 0.02, 0.3, 4.0, (1, 2, 3))
    assert "of `apc` by at most 2.0e-02 % (its own layout) or 0.3 %" in b
    assert "Table 3 (0.3 % to 2 %) belongs to the article's vehicle" in b
    assert "numerics" not in b and "held-out" not in b and b.count("\n* ") == 1


# -- a set that lifts a wheel at rest (onset exactly 0 km/h) ------------------------------------
def test_onset_text_exact_zero_is_at_rest():
    assert rp.onset_text(exact(0.0)) == "a wheel lifts already at rest: the onset is 0 km/h, exact"
    assert rp.onset_text(exact(0.0), "the stop is met", "the stop is not met") == (
        "the stop is met already at rest: the onset is 0 km/h, exact")
    # an exact onset above zero is still a speed from which it happens
    assert rp.onset_text(exact(0.004)) == "a wheel lifts from 0.00 km/h on"
    # the article's speeds all lie above an onset at rest
    assert rp.article_speeds_text(exact(0.0)).startswith("every hill speed of the article")


def test_onset_span_text_at_rest_is_not_a_spread_of_zero():
    rest = [exact(0.0)] * 3
    txt = rp.onset_span_text({"D": rest, "M_w": rest})
    assert txt == ("Halving or doubling any of `D`, `M_w` leaves it at 0 km/h (a wheel lifts at "
                   "rest) at every factor.")
    assert "0.000" not in txt
    txt = rp.onset_span_text({"D": rest, "J_o": [exact(0.3), exact(0.4), exact(0.6)]})
    # J_o by hand: 0.6 - 0.3 = 0.300, the only measured spread (not ranked)
    assert txt == ("Halving and doubling moves the onset by 0.300 km/h for `J_o` (from 0.300 to "
                   "0.600 km/h). `D` leaves it at 0 km/h (a wheel lifts at rest) at every factor.")
    # one factor at rest and one not: both exact, a measured spread from 0
    assert rp.onset_span_text({"M_w": [exact(0.0), exact(0.0), exact(0.5)]}) == (
        "Halving and doubling moves the onset by 0.500 km/h for `M_w` (from 0.000 to 0.500 km/h).")


def test_unloading_text_at_rest_every_branch():
    # the m113's station 1: static 11767.2 N, preload 11103.3 N (weight 663.9 N), -3949.7 N
    txt = rp.unloading_text(1, 11767.2, -3949.7, -3949.7, 11103.3, at_rest=True)
    assert txt == ("In that position at rest station 1 would already pull on the ground (-3.95 kN "
                   "of a static load of 11.77 kN): the road's geometry alone lifts this wheel; "
                   "nothing moves at rest, so that is its whole force. The static load it starts "
                   "from is the suspension spring's static preload, 11.10 kN, plus the wheel's "
                   "weight, 0.66 kN: a load the wheel carries at rest, stated apart from the "
                   "parts that unload it.")
    assert "motion changes" not in txt
    txt = rp.unloading_text(2, 7852.2, 1596.3, 1596.3, 7256.9, at_rest=True)
    assert txt.startswith("In that position at rest station 2 would carry 1.60 kN of its static "
                          "load of 7.85 kN (the geometry alone unloads it by 6.26 kN); nothing "
                          "moves at rest, so that is its whole force.")
    txt = rp.unloading_text(3, 5000.0, 6000.0, 6000.0, 4000.0, at_rest=True)
    assert txt.startswith("In that position at rest station 3 would carry 6.00 kN, more than "
                          "its static load of 5.00 kN; nothing moves at rest, so that is its "
                          "whole force.")


def test_is_at_rest_only_an_exact_zero():
    assert rp.is_at_rest(exact(0.0))
    assert not rp.is_at_rest(exact(0.2))
    assert not rp.is_at_rest(below(0.2))
    assert not rp.is_at_rest(above(100.0))


def test_onset_source_text_both_branches():
    assert rp.onset_source_text(False, 2, 1596.3, 7852.2) == (
        "The fine onset replaces the coarse one on the rest of the page.")
    # 11767.2 - (-3949.7) = 15716.9 N unloaded, 3949.7 N beyond the static load
    assert rp.onset_source_text(True, 1, -3949.7, 11767.2) == (
        "On this set neither search decides the onset: a wheel (station 1) lifts off the hill at "
        "rest, 0 km/h; with the vehicle at its worst position on the block the hill's geometry "
        "alone unloads it by 15.72 kN, 3.95 kN more than its static load of 11.77 kN (the "
        "zero-speed limit, computed exactly at the end of the section on the forces below). The "
        "onset is 0 km/h, exact, on the rest of the page, in place of both searches' bounds; the "
        "fine sweep below still shows how the margin changes with speed.")
    # a force of exactly 0 at rest: unloaded by the whole static load, nothing beyond it
    t = rp.onset_source_text(True, 3, 0.0, 5000.0)
    assert "unloads it by 5.00 kN of its static load of 5.00 kN (the zero-speed" in t
    assert "more than" not in t


def test_searched_onsets_text_both_branches():
    assert rp.searched_onsets_text(exact(1.0554), exact(1.0551), False) == (
        "1.055 km/h by the coarse search above, 1.055 km/h by the fine one")
    assert rp.searched_onsets_text(below(0.5), exact(0.3), False) == (
        "at or below 0.5 km/h (the lowest speed searched) by the coarse search above, "
        "0.300 km/h by the fine one")
    assert rp.searched_onsets_text(below(0.5), below(0.2), True) == (
        "0 km/h, exact, since a wheel lifts at rest; the searches start above zero: the coarse "
        "one above finds at or below 0.5 km/h (the lowest speed searched), the fine one at or "
        "below 0.2 km/h (the lowest speed searched)")


def test_bracket_and_onset_cells():
    assert rp.bracket_text(exact(1.0554), (1.0512, 1.0893)) == "1.05-1.09"
    assert rp.bracket_text(exact(1.0554), (1.0512, 1.0893), digits=3) == "1.051-1.089"
    assert rp.bracket_text(exact(0.0), None) == "none: a wheel lifts at rest"
    assert rp.bracket_text(below(0.2), None, digits=3) == (
        "at or below 0.2 km/h (the lowest speed searched)")
    assert rp.bracket_text(above(100.0), (60.0, 100.0)) == "not reached up to 100 km/h"
    assert rp.onset_cell_text(exact(0.0)) == "0 km/h (at rest)"
    assert rp.onset_cell_text(exact(1.0554)) == "1.055 km/h"
    assert rp.onset_cell_text(below(0.2)) == "at or below 0.2 km/h (the lowest speed searched)"


def test_rest_sets_text_none_some_every():
    assert rp.rest_sets_text(0, 8, "scaled sets") == ""
    assert rp.rest_sets_text(3, 8, "scaled sets") == (
        "At 3 of the 8 scaled sets a wheel lifts at rest: there the onset is 0 km/h, exact (the "
        "zero-speed limit, not the sweep).")
    assert rp.rest_sets_text(8, 8, "scaled sets").startswith(
        "At every one of the 8 scaled sets a wheel lifts at rest")


def test_lift_off_rest_words_both_branches():
    assert rp.lift_off_rest_words(False) == {
        "limits": "Each limit as the search found it", "when": "at that instant",
        "found": "What the search found, in words:"}
    words = rp.lift_off_rest_words(True)
    assert words == {
        "limits": "Each limit as the search found it, the hill's lift-off excepted (0 km/h, "
                  "exact: a wheel lifts at rest)",
        "when": "in that position at rest", "found": "In words:"}
    assert "search found, in words" not in words["found"]

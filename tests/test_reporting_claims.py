"""The claim words of the validity and uncertainty pages judged over what they depend on
(issue 20, items 3, 4 and 6): hand-worked cases for every branch."""
import numpy as np
import pytest

from trackmodel import reporting as rp
from trackmodel.censored import above, below, exact


# -- fine_sweep_text ---------------------------------------------------------------------------
def test_fine_sweep_text_states_grid_and_blind_spots():
    t = rp.fine_sweep_text([0.2, 0.25, 0.3, 0.4], 0.0036, 0.2)
    assert t.startswith("The sweep runs over 4 speeds from 0.2 to 0.4 km/h, 0.050 km/h apart at "
                        "the bottom and never more than 0.100 km/h apart, and the first crossing "
                        "is refined to 0.0036 km/h.")
    assert "below 0.2 km/h, it does not see" in t


# -- lift_windows / lift_windows_text ----------------------------------------------------------
V = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7]


def test_lift_windows_runs_and_brackets():
    # fails at 0.3-0.4 and from 0.6 on: two windows, every end between two sweep speeds
    w = rp.lift_windows(V, [False, True, True, False, True, True])
    assert w == [((0.2, 0.3), (0.4, 0.5)), ((0.5, 0.6), None)]
    assert rp.lift_windows(V, [True, True, False, False, False, False]) == [(None, (0.3, 0.4))]
    assert rp.lift_windows(V, [False] * 6) == []
    assert rp.lift_windows(V, [True] * 6) == [(None, None)]


def test_lift_windows_text_branches():
    two = rp.lift_windows_text([((0.2, 0.3), (0.4, 0.5)), ((0.5, 0.6), None)], 0.2, 0.7)
    assert two == ("a wheel lifts in 2 separate windows of the sweep (the onset is not monotonic "
                   "in speed): from 0.20-0.30 to 0.40-0.50 km/h, and from 0.50-0.60 km/h to the "
                   "top of the sweep (0.7 km/h); windows this close together may hide narrower "
                   "ones between two speeds of the sweep, so the first is the lowest onset this "
                   "sweep sees, not necessarily the lowest there is")
    one = rp.lift_windows_text([((1.04, 1.09), None)], 0.2, 2.11)
    assert one == ("a wheel lifts in one window of the sweep: from 1.04-1.09 km/h to the top of "
                   "the sweep (2.11 km/h)")
    low = rp.lift_windows_text([(None, (0.3, 0.4))], 0.2, 0.7)
    assert low == ("a wheel lifts in one window of the sweep: from the bottom of the sweep "
                   "(0.2 km/h) to 0.30-0.40 km/h")
    assert rp.lift_windows_text([], 0.2, 2.0) == "no wheel lifts at any speed of the sweep (up to 2 km/h)"
    assert rp.lift_windows_text([(None, None)], 0.2, 1.0) == (
        "a wheel lifts at every speed of the sweep (0.2-1 km/h)")


# -- censored_order ----------------------------------------------------------------------------
def test_censored_order_decides_only_what_the_bounds_decide():
    assert rp.censored_order(exact(1.0), exact(2.0)) == -1
    assert rp.censored_order(exact(2.0), exact(1.0)) == 1
    assert rp.censored_order(exact(1.0), exact(1.0005), tol=1e-3) == 0
    assert rp.censored_order(below(0.2), exact(1.0)) == -1        # (0, 0.2] below 1.0
    assert rp.censored_order(exact(1.0), below(0.2)) == 1
    assert rp.censored_order(above(2.0), exact(1.0)) == 1         # beyond 2 above 1
    assert rp.censored_order(exact(3.0), above(2.0)) is None      # 3 may be below the unknown
    assert rp.censored_order(below(0.2), below(0.2)) is None
    assert rp.censored_order(above(60.0), above(60.0)) is None
    assert rp.censored_order(below(0.5), above(0.5)) == -1        # touching, open on both sides
    assert rp.censored_order(exact(0.1), below(0.2)) is None


# -- damper_off_text ---------------------------------------------------------------------------
def test_damper_off_text_delay_and_grouping():
    t = rp.damper_off_text(exact(1.055), {"station 1": exact(1.028), "station 5": exact(0.921),
                                          "all stations": exact(0.271)}, "all stations")
    assert t == ("With every damper the onset is 1.055 km/h; switching off the damper at station "
                 "1 lowers it to 1.028 km/h; switching off the damper at station 5 lowers it to "
                 "0.921 km/h; switching off every damper lowers it to 0.271 km/h. The dampers "
                 "delay lift-off on this set: without them a wheel lifts at a lower speed.")
    f = below(0.2)
    t = rp.damper_off_text(f, {"station 1": f, "station 2": f, "all stations": f}, "all stations")
    assert t == ("With every damper the onset is at or below 0.2 km/h (the lowest speed "
                 "searched); switching off the damper at any one of stations 1 or 2, or every "
                 "damper gives at or below 0.2 km/h (the lowest speed searched), which the search "
                 "cannot order against the onset with every damper. Whether the dampers delay "
                 "lift-off the search cannot tell: both onsets lie at the same bound of the "
                 "sweep.")


def test_damper_off_text_forward_equal_and_single():
    t = rp.damper_off_text(exact(1.0), {"station 1": exact(1.5)}, "station 1")
    assert "raises it to 1.500 km/h" in t and t.endswith(
        "The dampers bring lift-off forward on this set: without them it comes at a higher "
        "speed.")
    t = rp.damper_off_text(exact(1.0), {"station 1": exact(1.0004)}, "station 1")
    assert "leaves it at 1.000 km/h" in t
    assert t.endswith("The dampers do not move the onset on this set (within 0.001 km/h).")
    t = rp.damper_off_text(exact(1.0), {"station 2": exact(0.9)}, None)
    assert t == ("With every damper the onset is 1.000 km/h; switching off the damper at station "
                 "2 lowers it to 0.900 km/h.")
    assert rp.damper_off_text(exact(1.0), {}, None) == "The set has no damper to switch off."


def test_damper_off_text_at_rest():
    z = exact(0.0)
    t = rp.damper_off_text(z, {"station 1": z, "station 2": z, "all stations": z}, "all stations")
    assert t == ("With every damper a wheel lifts at rest (0 km/h), and so it does with the "
                 "damper at any one of stations 1 or 2, or every damper switched off: at rest "
                 "nothing moves, so no damper carries a force and the dampers cannot move this "
                 "onset.")
    # a set with one damper: its label is the set without any damper
    assert rp.damper_off_text(z, {"station 1": z}, "station 1").startswith(
        "With every damper a wheel lifts at rest (0 km/h), and so it does with every damper "
        "switched off:")
    # at rest with the dampers but not without one: the ordinary comparison, no at-rest claim
    t = rp.damper_off_text(z, {"station 1": exact(0.3)}, None)
    assert t == ("With every damper the onset is 0.000 km/h; switching off the damper at station "
                 "1 raises it to 0.300 km/h.")


# -- unloading_shares_text ---------------------------------------------------------------------
def test_unloading_shares_text_branches():
    # 7852.2 -> -1.7 N: lost 7853.9; geometry 7852.2 - 1596.3 = 6255.9 (80 %), motion 1598.0
    t = rp.unloading_shares_text(7852.2, 1596.3, -1.7)
    assert t == ("Of the 7.85 kN the station loses from its static load, the road's geometry "
                 "alone takes 6.26 kN (80 %) and the motion 1.60 kN (20 %).")
    t = rp.unloading_shares_text(5000.0, 6000.0, -100.0)      # the geometry loads it
    assert t == ("The station loses 5.10 kN from its static load: the road's geometry alone "
                 "changes its force by +1.00 kN and the motion by -6.10 kN, so the two parts do "
                 "not split the loss into shares.")
    assert rp.unloading_shares_text(5000.0, 5500.0, 6000.0).startswith(
        "The station is not unloaded: it carries 6.00 kN")


def test_unloading_shares_text_at_rest():
    # 11767.2 -> -3949.7 N: all 15716.9 N from the geometry, 3949.7 N beyond the static load
    t = rp.unloading_shares_text(11767.2, -3949.7, -3949.7, at_rest=True)
    assert t == ("At rest all of the 15.72 kN the station loses from its static load is the "
                 "road's geometry (quasi-static), 3.95 kN more than its static load of 11.77 kN: "
                 "at 0 km/h there is no dynamic part.")
    t = rp.unloading_shares_text(7852.2, 1596.3, 1596.3, at_rest=True)      # 6255.9 N, no more
    assert t == ("At rest all of the 6.26 kN the station loses from its static load is the "
                 "road's geometry (quasi-static): at 0 km/h there is no dynamic part.")
    assert rp.unloading_shares_text(5000.0, 5500.0, 5500.0, at_rest=True) == (
        "The station is not unloaded: it carries 5.50 kN, its static load is 5.00 kN.")


# -- paired_counts / paired_change_cell / paired_change_text -----------------------------------
def _pairs():
    lin = [exact(20.0), exact(30.0), above(60.0), above(60.0), exact(50.0)]
    con = [exact(19.0), exact(30.0), exact(45.0), above(60.0), above(60.0)]
    return lin, con


def test_paired_counts_counts_every_draw():
    pc = rp.paired_counts(*_pairs())
    assert pc["n"] == 5 and pc["n_exact"] == 2
    np.testing.assert_allclose(pc["pct"], [-5.0, 0.0])
    assert pc["n_changed"] == 1                          # -5 % only; 0 % is not above 1 %
    assert (pc["other_only"], pc["linear_only"], pc["neither"]) == (1, 1, 1)
    assert pc["other_only_values"] == [45.0] and pc["linear_only_values"] == [50.0]


def test_paired_change_cell_and_text():
    pc = rp.paired_counts(*_pairs())
    assert rp.paired_change_cell(pc) == ("-5.0 to +0.0 % (2 draws); 1 contact only, "
                                         "1 linear only, 1 neither")
    t = rp.paired_change_text(pc, "3.2 g")
    assert t == ("by -5.0 to +0.0 % over the 2 draws in which both models reach 3.2 g; in 1 the "
                 "contact model reaches it (at 45.0-45.0 km/h) where the linear model does not "
                 "(not reached up to 60 km/h); in 1 the linear model reaches it (at 50.0-50.0 "
                 "km/h) where the contact model does not (not reached up to 60 km/h); in 1 "
                 "neither gives a value (not reached up to 60 km/h for the linear model)")
    full = rp.paired_counts([exact(10.0), exact(20.0)], [exact(11.0), exact(20.0)])
    assert rp.paired_change_text(full) == "by +0.0 to +10.0 % over all 2 draws"
    assert rp.paired_change_cell(full) == "+0.0 to +10.0 % (2 draws)"
    none = rp.paired_counts([above(60.0)], [exact(40.0)])
    assert rp.paired_change_cell(none) == "no draw both reach; 1 contact only"
    assert rp.paired_change_text(none, "4 g").startswith(
        "in none of the 1 draws do both models reach 4 g; in 1 the contact model reaches it")


# -- uq_model_vs_unknowns_text -----------------------------------------------------------------
def test_model_vs_unknowns_judged_over_every_draw():
    pc = rp.paired_counts([exact(10.0)] * 4, [exact(10.0), exact(10.0), exact(10.05), exact(20)])
    t = rp.uq_model_vs_unknowns_text("q", [0.0, 0.0, 0.01, 2.0], pc)
    # one draw of four changes by more than 1 % (+100 %) and by more than the width
    assert t == ("q: 1 of 4 draws change by more than 1 %, 1 by more than the width of the "
                 "linear interval (largest: 2.00 widths): the model matters more than the unknowns "
                 "in 1 of 4 draws, not in the others")
    big = rp.paired_counts([exact(10.0)] * 2, [exact(20.0)] * 2)
    assert rp.uq_model_vs_unknowns_text("q", [1.5, 2.0], big).endswith(
        "the model matters more than the unknowns in every draw")
    small = rp.paired_counts([exact(10.0)] * 2, [exact(10.0)] * 2)
    t = rp.uq_model_vs_unknowns_text("q", [0.0, 1e-9], small)
    assert "(largest: under 0.01 widths)" in t
    assert t.endswith("the unknowns matter far more than the model in every draw")
    assert rp.uq_model_vs_unknowns_text("q", [0.0, 0.5], small).endswith(
        "the unknowns matter more in every draw")
    cens = rp.paired_counts([exact(10.0), above(60.0)], [exact(10.0), exact(40.0)])
    assert rp.uq_model_vs_unknowns_text("q", [0.0], cens).endswith(
        "(1 draws with a censored value not compared)")
    assert rp.uq_model_vs_unknowns_text("q", [], cens) == "q: no draw both models give"


# -- uq_lift_floor_text ------------------------------------------------------------------------
def _qs(n, nb, q5, q95):
    return {"n": n, "n_below": nb, "n_above": 0, "below_bound": 1.0, "above_bound": 10.0,
            "quantiles": {0.05: q5, 0.5: q5, 0.95: q95}}


def test_uq_lift_floor_text_branches():
    t = rp.uq_lift_floor_text(_qs(256, 204, below(1.0), exact(1.43)))
    assert t == ("For the 204 of 256 draws (80 %) that lift a wheel at the lowest speed searched "
                 "the onset is at or below 1 km/h: a bound at the floor of the search, not a "
                 "measurement; the 5-95 % interval runs from at or below 1 km/h (the floor) to "
                 "1.4 km/h.")
    t = rp.uq_lift_floor_text(_qs(100, 3, exact(1.2), exact(2.0)))
    assert t.endswith("the 5-95 % interval runs from 1.2 km/h to 2.0 km/h.")
    t = rp.uq_lift_floor_text(_qs(100, 99, below(1.0), below(1.0)))
    assert t.endswith("so is the 95 % quantile: the interval is the floor, not a measurement.")
    t = rp.uq_lift_floor_text(_qs(100, 0, exact(1.2), exact(2.0)))
    assert t == "The 5-95 % interval is between 1.2 and 2.0 km/h (5-95 %)."
    # wheels that lift at rest (lift-off speed 0, exact): said so, not "between 0.0 and 0.0"
    t = rp.uq_lift_floor_text(_qs(256, 0, exact(0.0), exact(0.0)))
    assert t.endswith("interval is 0 (at rest): in at least 95 % of the draws a wheel lifts at rest.")
    t = rp.uq_lift_floor_text(_qs(256, 0, exact(0.0), exact(1.44)))
    assert t.endswith("interval is from 0 (at rest) to 1.4 km/h.")


@pytest.mark.parametrize("name", rp.__all__[-15:])
def test_new_names_exported(name):
    assert hasattr(rp, name)


# -- uq_contact_paired_text / floor_note_text --------------------------------------------------
def test_uq_contact_paired_text():
    t = rp.uq_contact_paired_text({"maxima": "+0.0 to +95.6 %", "minima": "-67.1 to -4.6 %"}, 100,
                                  {"3.2 g": "by -1.0 to +0.0 % over all 100 draws"},
                                  ["a: 2 of 100 draws change by more than 1 %"], ["crit"],
                                  {"a": "apart", "b": "overlap"})
    assert t.startswith("Over these draws the contact model changes the maxima by +0.0 to +95.6 % "
                        "and the minima by -67.1 to -4.6 % (each over all 100 draws); the 3.2 g "
                        "critical speed changes by -1.0 to +0.0 % over all 100 draws. ")
    assert "(not compared for crit: the linear interval" in t
    assert "\n\n* a: 2 of 100 draws change by more than 1 %.\n\n" in t
    assert "shares no value with the linear model's over the same draws for a, and overlaps it " \
           "for the others." in t
    t = rp.uq_contact_paired_text({"maxima": "x", "minima": "y"}, 5, {}, ["v"], [],
                                  {"a": "overlap"})
    assert "(each over all 5 draws). Against" in t and "judged draw by draw over every paired " \
        "draw:\n\n" in t
    assert "for none of the quantities: every interval overlaps" in t
    t = rp.uq_contact_paired_text({"maxima": "x", "minima": "y"}, 5, {}, ["v"], [],
                                  {"a": "apart"})
    assert "over the same draws for a. Whether" in t
    t = rp.uq_contact_paired_text({"maxima": "x", "minima": "y"}, 5,
                                  {"4 g": "in none of the 5 draws do both models reach 4 g"},
                                  ["v"], [], {"a": "apart"})
    assert "(each over all 5 draws); for the 4 g critical speed, in none of the 5 draws do both " \
        "models reach 4 g. Against" in t


def test_floor_note_text():
    assert rp.floor_note_text("lift-off", _qs(256, 204, below(1.0), exact(1.4))) == (
        "The lift-off bar starts at 1 km/h, the lowest speed searched, where 204 of 256 draws "
        "(80 %) lie: that end is a bound, not a measurement.")
    assert rp.floor_note_text("lift-off", _qs(256, 3, exact(1.2), exact(1.4))) == ""


def test_dampers_windows_text():
    w2 = [((0.2, 0.3), (0.4, 0.5)), ((0.5, 0.6), None)]
    t = rp.dampers_windows_text({"station 1": [((1.0, 1.1), None)], "all stations": w2},
                                "all stations", 0.2, 0.7)
    assert t.startswith("With the dampers at all stations off, a wheel lifts in 2 separate "
                        "windows of the sweep")
    assert "station 1" not in t and t.endswith("not necessarily the lowest there is.")
    t = rp.dampers_windows_text({"station 2": w2}, None, 0.2, 0.7)
    assert t.startswith("With the damper at station 2 off, a wheel lifts in 2")
    assert rp.dampers_windows_text({"station 1": []}, None, 0.2, 0.7) == ""


def test_uq_lift_rest_text_branches():
    assert rp.uq_lift_rest_text(0, 256) == ("In no draw does a wheel lift at rest on the block: "
                                            "every lift-off needs the motion.")
    assert rp.uq_lift_rest_text(59, 256) == ("In 59 of 256 draws (23 %) a wheel lifts even at "
                                             "rest on the block, from the geometry alone: their "
                                             "lift-off speed is 0.")
    assert rp.uq_lift_rest_text(1, 256).endswith("its lift-off speed is 0.")
    assert rp.uq_lift_rest_text(8, 8).startswith("In every draw a wheel lifts")


def test_uq_lift_floor_text_starts_at_rest_where_the_5_pct_draw_lifts_at_rest():
    qs = {"n": 256, "n_below": 26, "below_bound": 0.2,
          "quantiles": {0.05: exact(0.0), 0.95: exact(1.44)}}
    assert rp.uq_lift_floor_text(qs).endswith("the 5-95 % interval runs from 0 (at rest) to "
                                              "1.4 km/h.")

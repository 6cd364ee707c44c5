"""The design-map words of trackmodel.reporting: every branch, with hand-worked expected text."""
import pytest

from trackmodel import reporting as rp
from trackmodel.censored import above, below, exact


def test_station_values_text_every_branch():
    assert rp.station_values_text([110.0] * 5, "kN/m") == "110 kN/m at every station"
    assert (rp.station_values_text([20.0, 0, 0, 0, 20.0], "kN s/m")
            == "20 kN s/m at stations 1 and 5 (none at stations 2-4)")
    assert (rp.station_values_text([5.0, 4.0, 4.0, 4.0, 6.25], "kN s/m")
            == "5, 4, 4, 4 and 6.2 kN s/m at stations 1 to 5")      # 6.25 -> 6.2 (half-even)
    assert rp.station_values_text([0.0] * 5, "kN s/m") == "none at any station"


def test_design_point_text_for_the_reference_and_an_all_damper_set():
    assert rp.design_point_text("reference", [110.0] * 5, [20.0, 0, 0, 0, 20.0]) == (
        "The design point (the star) is the set 'reference' itself: k = 110 kN/m at every "
        "station, D = 20 kN s/m at stations 1 and 5 (none at stations 2-4).")
    assert rp.design_point_text("apc", [410.0] * 5, [5.0] * 5) == (
        "The design point (the star) is the set 'apc' itself: k = 410 kN/m at every "
        "station, D = 5 kN s/m at every station.")


def test_design_speeds_text_reads_censored_values():
    assert rp.design_speeds_text([("critical speed on the hill", exact(23.637)),
                                  ("critical speed on the terrain", above(150.0)),
                                  ("ride-limited speed", below(1.0))]) == (
        "There, the critical speed on the hill is 23.6 km/h, the critical speed on the terrain "
        "is not reached up to 150 km/h and the ride-limited speed is at or below 1 km/h (the "
        "lowest speed searched).")
    assert rp.design_speeds_text([("x", exact(2.0))]) == "There, the x is 2.0 km/h."
    with pytest.raises(ValueError, match="^items"):
        rp.design_speeds_text([])


def test_article_point_text_every_branch():
    pt = ("the article's design point (section 4: k = 110 kN/m at all five stations, D = 20 "
          "kN s/m at stations 1 and 5)")
    assert rp.article_point_text(True, True, True, 110.0, 20.0) == (
        f"This set's suspension is {pt}, so the star marks both.")
    assert rp.article_point_text(False, True, True, 110.0, 20.0) == (
        f"The white circle marks {pt}: this set has the article's pattern of springs and "
        "dampers, so on these axes the point is the article's layout on this vehicle.")
    assert rp.article_point_text(False, True, False, 110.0, 20.0) == (
        "T" + pt[1:] + " is not marked: it lies outside this map's ranges, which are centred "
        "on this set's own suspension.")
    assert rp.article_point_text(False, False, True, 110.0, 20.0) == (
        "T" + pt[1:] + " is not marked: this set's springs and dampers have another pattern, so "
        "that point on these axes would be another suspension than the article's.")


def test_grid_text_even_and_uneven_sets():
    assert rp.grid_text(40, 40, (40.0, 300.0), (4.0, 60.0), [110.0] * 5,
                        [20.0, 0, 0, 0, 20.0]) == (
        "a grid of 40 × 40 points, k from 40 to 300 kN/m and D from 4 to 60 kN s/m (log-spaced), with "
        "this set's springs (at every station) and dampers (at stations 1 and 5) scaled "
        "together")
    assert rp.grid_text(9, 8, (149.09, 1118.18), (1.2, 18.0), [410.0] * 5,
                        [5.0, 4.0, 4.0, 4.0, 6.0]) == (
        "a grid of 8 × 9 points, k from 149 to 1118 kN/m and D from 1.2 to 18 kN s/m (log-spaced), with "
        "this set's springs (at every station) and dampers (at every station) scaled "
        "together, each station in proportion to its own value")


AX = [4.0, 8.0, 16.0]


@pytest.mark.parametrize("cells, expected", [
    ([exact(30.0), exact(20.0), exact(10.0)],
     "as D grows from 4 to 16 kN s/m it falls from 30.0 km/h to 10.0 km/h"),
    ([exact(10.0), exact(20.0), exact(30.0)],
     "as D grows from 4 to 16 kN s/m it rises from 10.0 km/h to 30.0 km/h"),
    ([above(100.0), exact(40.0), exact(21.0)],
     "as D grows from 4 to 16 kN s/m it falls from not reached up to 100 km/h to 21.0 km/h"),
    ([exact(20.0), exact(90.0), exact(30.0)],
     "as D grows from 4 to 16 kN s/m it rises from 20.0 km/h to 90.0 km/h at D = 8 kN s/m, "
     "then falls to 30.0 km/h"),
    ([exact(50.0), exact(10.0), exact(40.0)],
     "as D grows from 4 to 16 kN s/m it falls from 50.0 km/h to 10.0 km/h at D = 8 kN s/m, "
     "then rises to 40.0 km/h"),
    # 23.6 -> 23.8 is 0.84 % of 23.8: within 1 %
    ([exact(23.6), exact(23.7), exact(23.8)],
     "as D grows from 4 to 16 kN s/m it stays at 23.6 km/h (within 1 %)"),
    ([above(100.0)] * 3, "it is not reached up to 100 km/h anywhere along D from 4 to 16 kN s/m"),
    ([below(3.0), exact(5.0), exact(9.0)],
     "as D grows from 4 to 16 kN s/m it rises from at or below 3 km/h (the lowest speed "
     "searched) to 9.0 km/h"),
])
def test_trend_text_every_branch(cells, expected):
    assert rp.trend_text(AX, cells, "D", "kN s/m") == expected


def test_trend_text_two_points_other_units_and_bad_input():
    assert rp.trend_text([40.0, 300.0], [exact(0.48), exact(0.61)], "k", "kN/m", unit="g",
                         digits=2) == "as k grows from 40 to 300 kN/m it rises from 0.48 g to 0.61 g"
    with pytest.raises(ValueError, match="^cells"):
        rp.trend_text([1.0, 2.0], [exact(1.0)], "k", "kN/m")


def test_dominant_text_every_branch():
    k_line = [exact(22.0), exact(23.6), exact(25.1)]          # span 3.1
    D_line = [exact(99.1), exact(40.0), exact(21.0)]          # span 78.1
    tail = "over D's range (× 15) the speed changes by {}, over k's (× 7.5) by {}."
    assert rp.dominant_text(k_line, D_line, 7.5, 15.0) == (
        "On this map D matters more than k: " + tail.format("78.1 km/h", "3.1 km/h"))
    assert rp.dominant_text(D_line, k_line, 7.5, 15.0) == (
        "On this map k matters more than D: " + tail.format("3.1 km/h", "78.1 km/h"))
    # 10 against 12: ratio 1.2 < 1.5
    assert rp.dominant_text([exact(10.0), exact(20.0)], [exact(30.0), exact(42.0)],
                            7.5, 15.0) == (
        "On this map k and D matter about as much: " + tail.format("12.0 km/h", "10.0 km/h"))
    assert rp.dominant_text([exact(10.0), exact(10.0)], [exact(10.0), exact(10.0)],
                            7.5, 15.0) == (
        "On this map neither k nor D moves the value: " + tail.format("0.0 km/h", "0.0 km/h"))
    # a censored D line: its span (100 - 21 = 79) is a lower bound, and it still dominates
    assert rp.dominant_text(k_line, [above(100.0), exact(21.0)], 7.5, 15.0) == (
        "On this map D matters more than k: " + tail.format("at least 79.0 km/h", "3.1 km/h"))
    # the k line censored: its 79 is only a lower bound, D's 78.1 cannot be ranked against it
    assert rp.dominant_text([above(100.0), exact(21.0)], D_line, 7.5, 15.0) == (
        "This map cannot rank k and D: over D's range (× 15) the speed changes by 78.1 km/h, "
        "over k's (× 7.5) by at least 79.0 km/h, and a censored span is only a lower bound.")
    # the whole k line not reached (the fv432 on the hill): no span along k to quote
    assert rp.dominant_text([above(100.0), above(100.0)], D_line, 7.5, 15.0) == (
        "This map cannot rank k and D: over D's range (× 15) the speed changes by 78.1 km/h, "
        "over k's (× 7.5) it is not reached up to 100 km/h at every point, and a censored span "
        "is only a lower bound.")
    assert rp.dominant_text(D_line, [above(100.0), above(100.0)], 7.5, 15.0) == (
        "This map cannot rank k and D: over D's range (× 15) the speed is not reached up to "
        "100 km/h at every point, over k's (× 7.5) by 78.1 km/h, and a censored span is only a "
        "lower bound.")
    assert rp.dominant_text([exact(1.0), exact(2.0)], [exact(1.0), exact(1.5)], 2.0, 3.0,
                            unit="g", what="the peak") == (
        "On this map k matters more than D: over D's range (× 3) the peak changes by 0.5 g, "
        "over k's (× 2) by 1.0 g.")


def test_censored_cells_text_every_branch():
    assert rp.censored_cells_text(1600, 0, 0, 100.0, 3.0) == (
        "Every cell reaches the limit between 3 and 100 km/h.")
    assert rp.censored_cells_text(1600, 304, 0, 100.0, 3.0) == (
        "304 of 1600 cells do not reach the limit up to 100 km/h (grey); none is at or below "
        "3 km/h, the lowest speed searched.")
    assert rp.censored_cells_text(1600, 1, 2, 150.0, 1.0, what="6 W") == (
        "1 of 1600 cells does not reach 6 W up to 150 km/h (grey); 2 of 1600 cells are at or "
        "below 1 km/h, the lowest speed searched (dark red).")
    assert rp.censored_cells_text(1600, 1600, 0, 100.0, 20.0, what="3.2 g") == (
        "No cell reaches 3.2 g up to 100 km/h (grey); none is at or below 20 km/h, the lowest "
        "speed searched.")
    assert rp.censored_cells_text(1, 0, 1, 150.0, 1.0) == (
        "Every cell reaches the limit by 150 km/h; 1 of 1 cell is at or below 1 km/h, the "
        "lowest speed searched (dark red).")


def test_lift_off_text_every_branch():
    assert rp.design_lift_off_text(above(100.0), exact(23.6)) == (
        "At the design point no wheel lifts off the hill up to 100 km/h (validity page), so the "
        "linear model holds over the speeds searched there.")
    assert rp.design_lift_off_text(exact(5.2), above(150.0)) == (
        "At the design point a wheel lifts off the hill from 5.2 km/h (validity page), while "
        "3.2 g is not reached up to 150 km/h: above the lift-off speed the map's values there "
        "belong to a model that no longer describes the vehicle.")
    assert rp.design_lift_off_text(exact(5.2), exact(23.6)) == (
        "At the design point a wheel lifts off the hill from 5.2 km/h (validity page), below its "
        "critical speed of 23.6 km/h: the map compares designs by the article's criterion rather "
        "than predicting the vehicle's limits.")
    assert rp.design_lift_off_text(below(0.5), exact(23.6)) == (
        "At the design point a wheel lifts off the hill already at 0.5 km/h, the lowest speed "
        "searched (validity page), below its critical speed of 23.6 km/h: the map compares "
        "designs by the article's criterion rather than predicting the vehicle's limits.")
    # a wheel that lifts at rest (the m113 on the block): no speed is searched for it
    assert rp.design_lift_off_text(exact(0.0), above(150.0)) == (
        "At the design point a wheel lifts off the hill even at rest on the block, from its "
        "geometry alone (validity page), while 3.2 g is not reached up to 150 km/h: at every "
        "speed the map's values there belong to a model that no longer describes the vehicle.")
    assert rp.design_lift_off_text(exact(0.0), exact(23.6)).startswith(
        "At the design point a wheel lifts off the hill even at rest on the block")
    # the lift-off (30) above the critical speed (23.6)
    assert rp.design_lift_off_text(exact(30.0), exact(23.6)) == (
        "At the design point a wheel lifts off the hill from 30.0 km/h (validity page), at or "
        "above its critical speed of 23.6 km/h: the linear model holds up to the critical speed "
        "there.")


def test_contact_search_text():
    # spacing (100 - 5) / (30 - 1) = 3.2759 -> 3.3 km/h
    assert rp.contact_search_text(2, 2, [40.0, 300.0], [4.0, 60.0], 30, 5.0, 100.0, 1.0, 0.1,
                                  0.5) == (
        "The contact map's grid is 2 × 2: k = 40, 300 kN/m, D = 4, 60 kN s/m. At each point a "
        "sweep of 30 speeds from 5 to 100 km/h (a spacing of 3.3 km/h) with exact peaks, "
        "refined between output steps of 1 ms, then false position to 0.1 km/h, with 0.5 s "
        "simulated after the last wheel leaves the block. A window of speeds above 3.2 g "
        "narrower than the sweep's spacing is missed (as on the linear maps), so a cell's value "
        "is the first crossing that sweep sees.")


def test_model_difference_text_every_branch():
    # |0.2| and |0.4| < 0.5: 2 close of 3
    assert rp.model_difference_text([0.2, -1.3, 0.4], [], 0, 4, 100.0) == (
        "Both models find the 3.2 g speed below 100 km/h at 3 of 4 points; there the contact "
        "model's critical speed differs from the linear model's by -1.3 to +0.4 km/h, by less "
        "than 0.5 km/h at 2 of them.")
    assert rp.model_difference_text([], [exact(39.1)], 1, 4, 100.0) == (
        "No point has a 3.2 g speed found below 100 km/h by both models. At 1 point only the "
        "contact model reaches 3.2 g below 100 km/h (at 39.1 km/h); the linear model does not. "
        "At 1 point only the linear model reaches it.")
    assert rp.model_difference_text([], [exact(39.1), exact(45.0), below(5.0)], 2, 4, 100.0,
                                    n_low=1) == (
        "No point has a 3.2 g speed found below 100 km/h by both models. At 3 points only the "
        "contact model reaches 3.2 g below 100 km/h (at 39.1 to 45.0 km/h; 1 of them at or "
        "below 5 km/h, the lowest speed searched); the linear model does not. At 2 points only "
        "the linear model reaches it. At 1 point both reach it but at least one model already "
        "at its lowest speed searched, so no difference is given there.")
    assert rp.model_difference_text([1.0], [below(5.0), below(5.0)], 0, 4, 100.0,
                                    n_low=2).endswith(
        "At 2 points only the contact model reaches 3.2 g below 100 km/h (all at or below 5 "
        "km/h, the lowest speed searched); the linear model does not. At 2 points both reach it "
        "but at least one model already at its lowest speed searched, so no difference is given "
        "there.")


def test_model_difference_text_never_prints_minus_zero():
    # the m113 map: the smallest difference is -0.01 km/h, which rounds to 0.0, not -0.0
    text = rp.model_difference_text([-0.01, 67.9], [], 0, 81, 100.0)
    assert "by 0.0 to +67.9 km/h" in text and "-0.0" not in text

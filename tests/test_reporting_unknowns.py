"""The wording of what the uncertainty and contact pages leave open (issue 20, item 5):
Sobol ranks stated only where the bootstrap intervals separate them, discrete alternatives
against the intervals over the priors, the envelope claim over a range of radii.

Every expected value below is worked by hand from the intervals given."""
import pytest

from trackmodel import reporting as rp
from trackmodel.censored import above, below, exact


def _rows(*triples):
    return [{"factor": f, "ST": st, "ST_conf": c} for f, st, c in triples]


# ---- Sobol ranks --------------------------------------------------------------------------------
def test_two_ranks_separated():
    # intervals: K_w [0.72, 0.92], M_o [0.25, 0.35], x_c [0.0, 0.1]: 0.72 > 0.35 and 0.25 > 0.1
    rows = _rows(("M_o", 0.30, 0.05), ("K_w", 0.82, 0.10), ("x_c", 0.05, 0.05))
    assert rp.sobol_rank_line("q", rows) == (
        "* q: first K_w (ST 0.82 ± 0.10), second M_o (0.30 ± 0.05), each separated from the "
        "unknowns after it by the bootstrap 95 % intervals.")


def test_first_separated_second_not():
    # K_w [0.72, 0.92] above all; M_o [0.20, 0.40] and x_c [0.15, 0.25] overlap (0.25 >= 0.20);
    # D_w [0.0, 0.1] does not reach 0.20, so it is not in the group
    rows = _rows(("M_o", 0.30, 0.10), ("K_w", 0.82, 0.10), ("x_c", 0.20, 0.05),
                 ("D_w", 0.05, 0.05))
    assert rp.sobol_rank_line("q", rows) == (
        "* q: first K_w (ST 0.82 ± 0.10); the next, M_o (0.30 ± 0.10) and x_c (0.20 ± 0.05), "
        "are not separated by their bootstrap 95 % intervals, so no second is stated.")


def test_first_not_separated_named_in_priors_order():
    # issue 20's case at base 256: x_c 0.80 +/- 0.44 [0.36, 1.24], M_o 0.40 +/- 0.17 [0.23, 0.57]
    # overlap; K_w [0.0, 0.2] does not reach 0.36. Named in the priors' order, M_o first.
    rows = _rows(("M_o", 0.40, 0.17), ("K_w", 0.10, 0.10), ("x_c", 0.80, 0.44))
    t = rp.sobol_rank_line("lift_off_kmh", rows)
    assert t == ("* lift_off_kmh: the largest total indices, M_o (ST 0.40 ± 0.17) and "
                 "x_c (0.80 ± 0.44), are not separated by their bootstrap 95 % intervals, so "
                 "no order between them is stated.")
    assert "first" not in t and "second" not in t


def test_touching_intervals_overlap():
    # A [0.5, 0.7], B [0.3, 0.5]: they touch at 0.5, which is not a separation
    t = rp.sobol_rank_line("q", _rows(("A", 0.6, 0.1), ("B", 0.4, 0.1)), ranks=1)
    assert "not separated" in t and "first" not in t


def test_one_rank_asked():
    t = rp.sobol_rank_line("q", _rows(("A", 0.9, 0.05), ("B", 0.4, 0.3), ("C", 0.3, 0.3)),
                           ranks=1)
    assert t == ("* q: first A (ST 0.90 ± 0.05), each separated from the unknowns after it by "
                 "the bootstrap 95 % intervals.")


def test_constant_and_censored_counts():
    rows = _rows(("A", 0.0, 0.0), ("B", 0.0, 0.0))
    assert rp.sobol_rank_line("q", rows, constant="25 km/h") == (
        "* q: the same in every draw (25 km/h), so no unknown moves it.")
    qs = {"n": 288, "n_above": 3, "n_below": 0, "above_bound": 60.0, "below_bound": 10.0}
    t = rp.sobol_rank_line("v", _rows(("A", 0.9, 0.05), ("B", 0.1, 0.05)), qs=qs, ranks=1)
    assert t.endswith("intervals; 3 of its 288 evaluations are censored (3 not reached up to "
                      "60 km/h, each entering the estimate at 60 km/h).")
    qs["n_above"] = 145                                   # 145 > 288 / 2: no ranking
    assert rp.sobol_rank_line("v", _rows(("A", 0.9, 0.05), ("B", 0.1, 0.05)), qs=qs) == (
        "* v: 145 of its 288 evaluations are censored (145 not reached up to 60 km/h, each "
        "entering the estimate at 60 km/h): its ranking is not meaningful.")


def test_half_censored_still_ranked_all_censored_constant_not():
    rows = _rows(("A", 0.9, 0.05), ("B", 0.1, 0.05))
    half = {"n": 288, "n_above": 144, "n_below": 0, "above_bound": 60.0, "below_bound": None}
    t = rp.sobol_rank_line("v", rows, qs=half)               # 144 of 288 is half, not most
    assert t.startswith("* v: first A (ST 0.90 ± 0.05), second B") and "144 of its 288" in t
    every = {"n": 288, "n_above": 288, "n_below": 0, "above_bound": 60.0, "below_bound": None}
    t = rp.sobol_rank_line("v", rows, qs=every, constant="not reached up to 60 km/h")
    assert t.endswith("its ranking is not meaningful.") and "no unknown" not in t
    split = {"n": 10, "n_above": 2, "n_below": 4, "above_bound": 60.0, "below_bound": 1.0}
    assert rp.sobol_rank_line("v", rows, qs=split).endswith("not meaningful.")    # 6 of 10
    none = {"n": 8, "n_above": 0, "n_below": 0, "above_bound": None, "below_bound": None}
    assert rp.sobol_rank_line("v", rows, qs=none, constant="25 km/h") == (
        "* v: the same in every draw (25 km/h), so no unknown moves it; none of its 8 "
        "evaluations is censored.")


def test_ranks_out_of_range():
    with pytest.raises(Exception, match="ranks"):
        rp.sobol_rank_line("q", _rows(("A", 0.9, 0.05)), ranks=0)


# ---- labels and moves ----------------------------------------------------------------------------
@pytest.mark.parametrize("key, text", [
    ("hull_accel_max_v25", "the maximum at 25 km/h"), ("hull_accel_min_v10", "the minimum at 10 km/h"),
    ("hull_accel_max_v12p5", "the maximum at 12.5 km/h"),
    ("critical_speed_3p2g_kmh", "the 3.2 g critical speed"),
    ("critical_speed_4g_kmh", "the 4 g critical speed"), ("lift_off_kmh", "the lift-off speed"),
    ("ride_limited_kmh", "the ride-limited speed"), ("other", "other")])
def test_quantity_label(key, text):
    assert rp.uq_quantity_label(key) == text


def test_alternative_move_exact():
    # 23.6 -> 18.1 over [20, 25]: move 5.5, width 5, ratio 1.1, outside (below 20)
    m = rp.alternative_move(exact(23.6), exact(18.1), exact(20.0), exact(25.0))
    assert m["move"] == pytest.approx(5.5) and m["width"] == pytest.approx(5.0)
    assert m["ratio"] == pytest.approx(1.1) and m["outside"] and not m["at_least"]


def test_alternative_move_censored():
    # both not reached up to 60: no move, inside an interval open at its top
    m = rp.alternative_move(above(60.0), above(60.0), exact(40.0), above(60.0))
    assert m == {"move": 0.0, "at_least": False, "width": None, "ratio": None, "outside": False}
    # 50 -> not reached up to 60: at least 10; interval [40, 55]: width 15, outside above
    m = rp.alternative_move(exact(50.0), above(60.0), exact(40.0), exact(55.0))
    assert m["move"] == pytest.approx(10.0) and m["at_least"] and m["outside"]
    assert m["ratio"] == pytest.approx(10 / 15)
    # at or below 10 against an interval from 12: outside, below
    assert rp.alternative_move(exact(15.0), below(10.0), exact(12.0), exact(20.0))["outside"]


def _alt(key, ref, alt, lo, hi):
    return {"key": key, "ref": ref, "alt": alt, "lo": lo, "hi": hi}


def test_alternative_text_outside():
    rows = [_alt("critical_speed_3p2g_kmh", exact(23.6), exact(18.1), exact(20.0), exact(25.0)),
            _alt("hull_accel_max_v25", exact(30.0), exact(31.0), exact(28.0), exact(36.0))]
    # ratios 1.1 and 1/8: the largest is the speed's; one of two over the width and outside
    assert rp.uq_alternative_text("on the 45-degree hill", rows) == (
        "Read on the 45-degree hill, the headline numbers move by up to 1.10 times the width of "
        "their 5-95 % intervals over the priors (the most: the 3.2 g critical speed, from "
        "23.6 km/h to 18.1 km/h); 1 of the 2 move by more than that width and 1 of the 2 lie "
        "outside their interval: the intervals over the priors leave this alternative out.")


def test_alternative_text_inside_and_none():
    rows = [_alt("hull_accel_min_v10", exact(-12.0), exact(-12.5), exact(-14.0), exact(-10.0)),
            _alt("critical_speed_4g_kmh", above(60.0), above(60.0), exact(50.0), above(60.0))]
    # -12 -> -12.5 over a width of 4: 0.125; the speed does not move and has no finite width
    assert rp.uq_alternative_text("down-positive", rows) == (
        "Read down-positive, the headline numbers move by up to 0.12 times the width of their "
        "5-95 % intervals over the priors (the most: the minimum at 10 km/h, from -12.00 m/s² "
        "to -12.50 m/s²); none moves by more than that width and none lies outside its "
        "interval: the intervals over the priors cover it.")
    same = [_alt("hull_accel_min_v10", exact(-12.0), exact(-12.0), exact(-14.0), exact(-10.0))]
    assert rp.uq_alternative_text("x", same) == "Read x, none of the 1 headline numbers moves."


def test_alternative_text_at_least_and_no_width():
    rows = [_alt("critical_speed_4g_kmh", exact(50.0), above(60.0), exact(40.0), exact(55.0)),
            _alt("critical_speed_3p2g_kmh", exact(30.0), exact(35.0), exact(25.0), above(60.0))]
    t = rp.uq_alternative_text("x", rows)
    assert "by up to at least 0.67 times" in t and "to not reached up to 60 km/h" in t
    assert ("not reached up to 60 km/h); the 3.2 g critical speed moves too, but its interval "
            "reaches beyond the search, with no finite width to compare; none moves by more "
            "than that width and 1 of the 2 lie outside") in t
    two = rp.uq_alternative_text("x", rows + [
        _alt("critical_speed_4g_kmh", exact(30.0), exact(31.0), exact(25.0), above(60.0))])
    assert "; the 3.2 g critical speed and the 4 g critical speed move too, but their intervals reach" in two
    only = rp.uq_alternative_text("x", rows[1:])
    assert only == ("Read x, 1 of the 1 headline numbers moves, none with an interval of finite "
                    "width to compare; none lies outside its interval: the intervals over the "
                    "priors cover it.")


# ---- the envelope radius -------------------------------------------------------------------------
def test_envelope_verdict():
    assert rp.envelope_radius_verdict([exact(29.9), exact(35.3)], 25.0) == "supported"
    assert rp.envelope_radius_verdict([exact(20.0), exact(24.9)], 25.0) == "contradicted"
    assert rp.envelope_radius_verdict([exact(20.0), exact(30.0)], 25.0) == "undecided"
    assert rp.envelope_radius_verdict([above(100.0), exact(30.0)], 25.0) == "supported"
    assert rp.envelope_radius_verdict([below(30.0)], 25.0) == "undecided"   # at or below 30


def test_envelope_text_supported():
    t = rp.envelope_radius_text([0.25, 0.305, 0.35], [exact(29.9), exact(32.2), exact(35.3)],
                                0.305, 25.0)
    assert t == ("On the wheel envelope the contact model's 3.2 g critical speed is 29.9 km/h "
                 "for R = 0.25 m, 32.2 km/h for R = 0.305 m (the set's own) and 35.3 km/h for "
                 "R = 0.35 m: the claim that 25 km/h is safe is supported at every radius from "
                 "0.25 to 0.35 m.")


def test_envelope_text_undecided_and_bad():
    t = rp.envelope_radius_text([0.25, 0.35], [exact(24.0), above(100.0)], 0.3, 25.0)
    assert t.endswith("is undecided over 0.25 to 0.35 m (contradicted at R = 0.25 m; supported "
                      "at R = 0.35 m): the radius, which no source gives, decides it.")
    assert "(the set's own)" not in t and "not reached up to 100 km/h for R = 0.35 m" in t
    with pytest.raises(Exception, match="speeds"):
        rp.envelope_radius_text([0.25, 0.35], [exact(24.0)], 0.3, 25.0)


def test_envelope_radii_clause_every_branch():
    """Hand-worked clauses of the results page's envelope claim over the contact page's radii."""
    own = " at the set's own wheel radius"
    assert rp.envelope_radii_clause("supported", [0.25, 0.305, 0.35]) == (
        own + "; over radii of 0.25-0.35 m the contact page finds it supported at every radius")
    assert rp.envelope_radii_clause("contradicted", [0.35, 0.25]) == (
        own + "; over radii of 0.25-0.35 m the contact page finds it contradicted at every radius")
    assert rp.envelope_radii_clause("undecided", [0.25, 0.35]).endswith(
        "finds it undecided (it depends on the radius, or a censored value leaves it open)")
    assert rp.envelope_radii_clause(None, None) == own + " (no other radius was tried)"
    assert rp.envelope_radii_clause("supported", []) == own + " (no other radius was tried)"

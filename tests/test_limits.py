"""What damper force limits and rebound stops change (issue 20, items 2 and 5):
``trackmodel.limits`` and its words in ``trackmodel.reporting.assumed_limits``.

The physics checks need no reference values: a knee above every damper velocity reached, a
blow-off ratio of 1 and a rebound stop deeper than the largest extension reached each leave the
response unchanged, and a stiffer stop holds the extension closer to its travel (the overshoot
of a stiff stop scales as ``1/sqrt(k_r)``: the energy of the wheel's rebound stored in it).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from trackmodel import hill, load_params, reporting as rp, simulate
from trackmodel import limits as lm
from trackmodel.censored import above, below, exact

SPEEDS_KMH = (25.0, 40.0)


@pytest.fixture(scope="module")
def ref():
    p = load_params("reference")
    road = hill()
    return p, road, simulate(p, road, np.array(SPEEDS_KMH) / 3.6, model="unilateral")


def _peaks(resp):
    ex = resp.extrema("y_o_ddot")
    return np.maximum(np.abs(ex["min"]), np.abs(ex["max"]))


def _run(q, road):
    return simulate(q, road, np.array(SPEEDS_KMH) / 3.6, model="unilateral")


# -- physics: what leaves the response unchanged ------------------------------------------------
def test_a_knee_above_every_damper_velocity_reached_changes_nothing(ref):
    p, road, base = ref
    v = float(lm.damper_velocities(base).max())
    r = _run(lm.LimitVariant("k", lm.KINDS[1], 1.05 * v, 0.3).apply(p), road)
    assert r.damper_limit_hits.sum() == 0
    np.testing.assert_allclose(r["y_o_ddot"], base["y_o_ddot"], rtol=0, atol=1e-9)


def test_a_knee_just_below_the_largest_damper_velocity_engages(ref):
    p, road, base = ref
    damped = np.asarray(p.D) > 0                 # a knee acts only where there is a damper
    v = float(lm.damper_velocities(base)[:, damped].max())
    r = _run(lm.LimitVariant("k", lm.KINDS[1], 0.9 * v, 0.3).apply(p), road)
    assert r.damper_limit_hits.sum() > 0
    assert not np.allclose(r["y_o_ddot"], base["y_o_ddot"], rtol=0, atol=1e-6)


def test_a_blowoff_ratio_of_one_changes_nothing(ref):
    p, road, base = ref
    r = _run(lm.LimitVariant("k", lm.KINDS[1], 0.2, 1.0).apply(p), road)
    np.testing.assert_allclose(r["y_o_ddot"], base["y_o_ddot"], rtol=0, atol=1e-9)


def test_a_rebound_stop_deeper_than_the_largest_extension_changes_nothing(ref):
    p, road, base = ref
    e = float(lm.largest_extension(base).max())
    r = _run(lm.LimitVariant("s", lm.KINDS[2], rebound_travel_m=1.05 * e,
                             rebound_stiffness_Npm=1e7).apply(p), road)
    assert r.rebound_stop_hits.sum() == 0
    np.testing.assert_allclose(r["y_o_ddot"], base["y_o_ddot"], rtol=0, atol=1e-9)


def test_a_stiffer_stop_bounds_the_extension(ref):
    p, road, base = ref
    e0 = lm.largest_extension(base)
    s_r = 0.5 * float(e0.max())
    over = []
    for k_r in (1e6, 1e8):
        r = _run(lm.LimitVariant("s", lm.KINDS[2], rebound_travel_m=s_r,
                                 rebound_stiffness_Npm=k_r).apply(p), road)
        e = lm.largest_extension(r)
        assert np.all(e <= e0 + 1e-12)             # a stop never lets a wheel extend further
        over.append(float(e.max()) - s_r)
    assert 0 < over[1] < over[0]
    assert over[0] / over[1] > 10 ** 0.5 / 1.5    # ~ 1/sqrt(k_r): 100x stiffer, ~10x less


def test_damper_velocity_and_extension_are_those_of_the_outputs(ref):
    p, road, base = ref
    k = 1
    d1 = base["y_w1_dot"][k] - base["y_o_dot"][k] - p.L[0] * base["theta_dot"][k]
    assert lm.damper_velocities(base)[k, 0] == pytest.approx(np.abs(d1).max())
    d = np.stack([base[f"defl_{i}"][k] for i in range(1, 6)])
    assert lm.largest_extension(base)[k] == pytest.approx(max(0.0, -d.min()))


# -- the variants -------------------------------------------------------------------------------
def test_assumed_variants_are_fractions_of_the_sets_velocity_and_travel():
    p = load_params("reference")
    vs = lm.assumed_variants(p, 5.0, 0.2, knee_fractions=(0.1, 0.2, 0.4), blowoff_ratio=0.3,
                             stop_fractions=(0.4, 0.75), stiffness_factor=10.0)
    assert [v.name for v in vs] == ["set", "knee_0.1", "knee_0.2", "knee_0.4", "stop_0.4",
                                    "stop_0.75", "both"]
    assert [v.knee_mps for v in vs[1:4]] == pytest.approx([0.5, 1.0, 2.0])
    assert [v.rebound_travel_m for v in vs[4:6]] == pytest.approx([0.08, 0.15])
    assert vs[4].rebound_stiffness_Npm == pytest.approx(10 * 110e3)
    assert (vs[6].knee_mps, vs[6].rebound_travel_m) == pytest.approx((1.0, 0.08))
    assert vs[0].apply(p) is p
    q = vs[6].apply(p)
    assert q.has_damper_limit and q.has_rebound_stop and q.name == p.name
    assert q.damper_knee_velocity == (1.0,) * 5 and q.rebound_stiffness == (1.1e6,) * 5


def test_the_study_of_a_knee_above_every_velocity_repeats_the_set():
    p = load_params("reference")
    road = hill()
    vs = [lm.LimitVariant("set", lm.KINDS[0]), lm.LimitVariant("k", lm.KINDS[1], 50.0, 0.3)]
    s = lm.limits_study(p, road, speeds_kmh=(25.0,), variants=vs, n_sweep=12)
    a, b = s.row("set"), s.row("k")
    assert b.damper_limit_hits == 0 and a.peak_v25 == pytest.approx(b.peak_v25, abs=1e-9)
    assert a.c == b.c or abs(a.c.value - b.c.value) < 1e-6
    assert s.travel_basis == "bump_travel" and s.travel_m == pytest.approx(0.2)
    # the knees' basis: station 1's (or 5's) damper, the stations without one not counted
    assert s.v_damper_mps > 1.0


def test_a_set_without_bump_stop_takes_its_travel_from_its_extension():
    p = load_params("reference").replace(bump_travel=None, bump_stiffness=None, name="x")
    road = hill()
    s = lm.limits_study(p, road, speeds_kmh=(10.0, 25.0), variants=[lm.LimitVariant(
        "set", lm.KINDS[0])], n_sweep=12)
    assert s.travel_basis == "extension"
    assert s.travel_m == pytest.approx(s.row("set").extension_v25)


def test_the_set_as_it_is_row_is_its_own_run_at_the_speeds_in_their_order():
    """The study's 'set' row (taken from its basis run, speeds sorted there) is a run of the set
    itself at the study's speeds in the order given: peaks, extensions and hit counts."""
    p = load_params("reference")
    road = hill()
    speeds = (40.0, 10.0, 25.0)
    s = lm.limits_study(p, road, speeds_kmh=speeds, variants=[lm.LimitVariant("set",
                                                                              lm.KINDS[0])],
                        n_sweep=4)
    resp = simulate(p, road, np.array(speeds) / 3.6, model="unilateral")
    row = s.row("set")
    np.testing.assert_array_equal([row[f"peak_v{v:g}"] for v in speeds], _peaks(resp))
    np.testing.assert_array_equal([row[f"extension_v{v:g}"] for v in speeds],
                                  lm.largest_extension(resp))
    assert row.bump_stop_hits == int(resp.bump_stop_hits.sum())


# -- words -------------------------------------------------------------------------------------
def test_variant_labels():
    assert rp.limit_variant_label() == "the set as it is"
    assert rp.limit_variant_label(math.nan, math.nan, math.nan, math.nan) == "the set as it is"
    assert rp.limit_variant_label(1.15, 0.3) == ("an assumed damper knee at 1.15 m/s "
                                                 "(blow-off ratio 0.3)")
    assert rp.limit_variant_label(rebound_travel_m=0.08, rebound_stiffness_Npm=1.1e6) == \
        "an assumed rebound stop at 0.08 m (1.1 MN/m)"
    assert rp.limit_variant_label(1.0, 0.2, 0.12, 2e6) == (
        "an assumed damper knee at 1 m/s (blow-off ratio 0.2) with a rebound stop at 0.12 m "
        "(2 MN/m)")
    assert rp.limit_variant_label(short=True) == "the set as it is"
    assert rp.limit_variant_label(1.0, 0.2, short=True) == "assumed damper knee"
    assert rp.limit_variant_label(math.nan, math.nan, 0.1, 1e6, short=True) == \
        "assumed rebound stop"
    assert rp.limit_variant_label(1.0, 0.2, 0.1, 1e6, short=True) == \
        "assumed damper knee and rebound stop"


def test_limit_assumptions_follow_the_set():
    assert rp.limit_assumptions(False, False) == [
        "linear dampers at every velocity (no force limit)", "no rebound stop"]
    assert rp.limit_assumptions(True, True, (1.0,) * 5, (0.2,) * 5, (0.1, 0.12), (2e6,)) == [
        "dampers limited beyond the set's knee at 1 m/s (blow-off ratio 0.2)",
        "the set's rebound stop at 0.1-0.12 m (2 MN/m)"]


def test_limits_assumed_text_branches():
    cl = rp.limit_assumptions(False, False)
    t = rp.limits_assumed_text("reference", False, False, "NOT SET (no value)", "NOT SET", cl)
    assert t.startswith("Every other number of this page assumes linear dampers at every "
                        "velocity (no force limit) and no rebound stop: the set `reference` "
                        "defines neither, and no published value was found for either")
    assert t.endswith("The variants below are assumptions, not values of the vehicle.")
    t = rp.limits_assumed_text("m113", False, False, None, None, cl)
    assert "its sources give no value for either." in t
    cl = rp.limit_assumptions(True, False, 1.0, 0.2)
    t = rp.limits_assumed_text("x", True, False, "a source", "NOT SET", cl)
    assert ("the set `x` defines a damper force limit but not a rebound stop, and no published "
            "value was found for rebound stop") in t
    t = rp.limits_assumed_text("y", True, True, "s", "s", rp.limit_assumptions(
        True, True, 1.0, 0.2, 0.1, 1e6))
    assert "both are the set `y`'s own values." in t


def test_limits_basis_text_says_what_the_travel_is():
    t = rp.limits_basis_text(5.734, 25, (0.1, 0.2, 0.4), 0.3, 0.2, "bump_travel", (0.4, 0.75),
                             10, 40)
    assert t.startswith("The assumed damper knees are 10, 20 and 40 % of the largest damper "
                        "velocity the set reaches at 25 km/h (5.73 m/s), with a blow-off ratio "
                        "of 0.3; the assumed rebound stops are 40 and 75 % of its suspension "
                        "travel (0.2 m, the travel to its bump stop), 10 times as stiff")
    t = rp.limits_basis_text(5.0, 25, (0.2,), 0.3, 0.32, "extension", (0.5,), 10, 40)
    assert "(0.32 m, the largest extension below static it reaches at 40 km/h)" in t


BASE = {10.0: 13.46, 25.0: 32.87, 40.0: 43.57}


def test_limit_change_text_lowers_and_raises():
    lower = {10.0: 10.14, 25.0: 19.96, 40.0: 43.6}
    t = rp.limit_change_text("an assumed damper knee at 1.15 m/s (blow-off ratio 0.3)", 25.0,
                             BASE, lower, 3.2, exact(23.6), exact(44.6), 9)
    assert t == ("An assumed damper knee at 1.15 m/s (blow-off ratio 0.3) lowers the 25 km/h "
                 "peak from 32.9 to 20.0 m/s² (-39 %; -25 % at 10 km/h, unchanged at 40 km/h); "
                 "3.2 g is then reached at 44.6 km/h, a higher speed than with the set as it is "
                 "(reached at 23.6 km/h).")
    t = rp.limit_change_text("a", 25.0, BASE, {10.0: 13.46, 25.0: 42.0, 40.0: 43.57}, 3.2,
                             above(100.0), exact(47.6), 3)
    assert "A raises the 25 km/h peak from 32.9 to 42.0 m/s² (+28 %; unchanged at 10 km/h, " \
           "unchanged at 40 km/h)" in t
    assert t.endswith("3.2 g is then reached at 47.6 km/h, a lower speed than with the set as it "
                      "is (not reached up to 100 km/h).")


def test_limit_change_text_unchanged_peak_and_speed():
    t = rp.limit_change_text("b", 25.0, BASE, {10.0: 13.46, 25.0: 32.9, 40.0: 49.2}, 3.2,
                             exact(23.6), exact(23.62), 29)
    assert t == ("B leaves the 25 km/h peak at 32.9 m/s² (within 1 %; unchanged at 10 km/h, "
                 "+13 % at 40 km/h); 3.2 g is then reached at 23.6 km/h, as with the set as it "
                 "is.")


def test_limit_change_text_says_where_the_peak_turns_downward():
    t = rp.limit_change_text("b", 25.0, BASE, {10.0: 13.46, 25.0: 32.9, 40.0: 49.2}, 3.2,
                             exact(23.6), exact(23.62), 29, turned_down=[(40.0, -49.2)])
    assert ("(within 1 %; unchanged at 10 km/h, +13 % at 40 km/h), the peak turning downward at "
            "40 km/h (-49.2 m/s²); 3.2 g") in t


def test_limit_change_text_a_variant_that_never_engages():
    t = rp.limit_change_text("c", 25.0, BASE, BASE, 3.2, above(100.0), above(100.0), 0)
    assert t == ("C never engages at 10, 25 and 40 km/h, so the response there is that of the "
                 "set as it is; 3.2 g is then not reached up to 100 km/h, as with the set as it "
                 "is.")


def test_limit_change_text_a_speed_the_search_cannot_order():
    t = rp.limit_change_text("d", 25.0, BASE, BASE, 3.2, above(100.0), exact(120.0), 0)
    assert t.endswith("3.2 g is then reached at 120.0 km/h, which the search cannot order "
                      "against the set as it is (not reached up to 100 km/h).")
    t = rp.limit_change_text("d", 25.0, BASE, BASE, 3.2, below(5.0), below(5.0), 0)
    assert t.endswith("3.2 g is then reached at or below 5 km/h (the lowest speed searched), as "
                      "with the set as it is.")


def test_limits_unchanged_clause_branches():
    assert rp.limits_unchanged_clause([0.2, -0.5], [0, None], 25, 3.2, 1.0) == (
        "No assumed variant changes the 25 km/h peak by more than 1 % or moves the 3.2 g speed.")
    assert rp.limits_unchanged_clause([0.2, -0.5], [0, 1], 25, 3.2, 1.0) == (
        "No assumed variant changes the 25 km/h peak by more than 1 %, but some move the 3.2 g "
        "speed.")
    assert rp.limits_unchanged_clause([-45.0, -0.3, 12.0], [1, 0, 0], 25, 3.2, 1.0) == (
        "The assumed variants change the 25 km/h peak by up to 45 % (-45 to +12 %) and move "
        "the 3.2 g speed.")
    assert rp.limits_unchanged_clause([-0.2, 5.0], [0, 0], 25, 3.2, 1.0) == (
        "The assumed variants change the 25 km/h peak by up to 5 % (0 to +5 %), but none moves "
        "the 3.2 g speed.")


def test_limits_range_text():
    t = rp.limits_range_text(25, 32.87, [18.09, 32.87, 19.95], 3.2, exact(23.64),
                             [exact(44.8), exact(23.64), exact(45.47)])
    assert t == ("the assumed limits put the 25 km/h peak (32.9 m/s² without them) between 18.1 "
                 "and 32.9 m/s² (-45 to 0 %) and the 3.2 g speed (23.6 km/h without them) "
                 "between 23.6 km/h and 45.5 km/h")
    t = rp.limits_range_text(25, 13.1, [13.1], 3.2, above(100.0), [above(100.0)])
    assert t == ("the assumed limits put the 25 km/h peak (13.1 m/s² without them) at 13.1 m/s² "
                 "(0 to 0 %) and the 3.2 g speed (not reached up to 100 km/h without them) at "
                 "not reached up to 100 km/h")
    t = rp.limits_range_text(25, 13.1, [16.9, 13.1], 3.2, above(100.0),
                             [above(100.0), exact(47.6), below(5.0)])
    assert t.endswith("between at or below 5 km/h (the lowest speed searched) and not reached "
                      "up to 100 km/h")


def test_remaining_assumptions_text():
    cl = rp.limit_assumptions(False, False)
    t = rp.remaining_assumptions_text(cl, 0.305, None)
    assert t == ("These numbers still assume linear dampers at every velocity (no force limit), "
                 "no rebound stop, the rigid track of the article and point contact (or, where "
                 "stated, the envelope of a 0.305 m road wheel); the contact page has not studied "
                 "what damper limits and rebound stops change.")
    t = rp.remaining_assumptions_text(cl, 0.305, "the assumed limits put X")
    assert t.endswith("road wheel); on the contact page, the assumed limits put X.")


def test_limits_claim_text():
    t = rp.limits_claim_text(25, 3.2, exact(23.6), [exact(23.6), exact(24.0)])
    assert t == ("With every assumed variant the claim that 25 km/h is safe at 3.2 g is "
                 "contradicted, as for the set as it is.")
    t = rp.limits_claim_text(25, 3.2, exact(23.6), [exact(44.8), exact(23.6), above(100.0),
                                                    exact(38.8)])
    assert t == ("The claim that 25 km/h is safe at 3.2 g depends on these assumed values: "
                 "contradicted for the set as it is, supported with 3 of the 4 assumed variants "
                 "and contradicted with 1.")
    t = rp.limits_claim_text(25, 3.2, above(100.0), [below(30.0), exact(47.6)])
    assert t == ("The claim that 25 km/h is safe at 3.2 g depends on these assumed values: "
                 "supported for the set as it is, supported with 1 of the 2 assumed variants "
                 "and undecided with 1.")

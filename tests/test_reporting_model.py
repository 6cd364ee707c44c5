"""The vehicle and response words of the model pages (reporting, section "vehicle and response
words"), with frequency.overdamped_stations and inputs.last_knot_before.

Expected values are hand-worked (the strings), or come from closed forms: the damping ratio of
a single-degree-of-freedom oscillator, the overshoots of its free response, the hill's station
timing (L_1 - L_i)/V, and an isolated wheel's damping ratio far from 1.
"""
import math

import numpy as np
import pandas as pd
import pytest

from trackmodel import reporting as rp
from trackmodel.censored import above, below, exact
from trackmodel.frequency import overdamped_stations
from trackmodel.inputs import hill, last_knot_before
from trackmodel.params import reference_params

P = reference_params()


# -- damping words -------------------------------------------------------------------------
def _sdof_zeta(m, c, k):
    """Damping ratio from the eigenvalues of m x'' + c x' + k x = 0 (closed form c / 2 sqrt(km))."""
    lam = np.linalg.eigvals(np.array([[0.0, 1.0], [-k / m, -c / m]]))
    if np.all(np.abs(lam.imag) < 1e-12):          # real pair: the ratio is c / 2 sqrt(km) > 1
        return c / (2 * math.sqrt(k * m))
    lam = lam[lam.imag > 0][0]
    return -lam.real / abs(lam)


@pytest.mark.parametrize("c, word", [(0.2, "lightly damped"), (0.8, "moderately damped"),
                                     (1.6, "heavily damped"), (3.0, "overdamped"),
                                     (-0.2, "unstable")])
def test_damping_word_of_a_single_dof_oscillator(c, word):
    zeta = _sdof_zeta(1.0, c, 1.0)                # zeta = c / 2: 0.1, 0.4, 0.8, 1.5, -0.1
    assert zeta == pytest.approx(c / 2)
    assert rp.damping_word(zeta) == word


def test_damping_word_boundaries_and_bad_input():
    assert rp.damping_word(rp.DAMPING_LIGHT) == "moderately damped"
    assert rp.damping_word(rp.DAMPING_HEAVY) == "heavily damped"
    assert rp.damping_word(1.0) == "overdamped"
    with pytest.raises(ValueError, match="zeta"):
        rp.damping_word(float("nan"))
    assert "0.2" in rp.damping_thresholds_text() and "0.7" in rp.damping_thresholds_text()


def test_count_word():
    assert (rp.count_word(0), rp.count_word(4), rp.count_word(12)) == ("no", "four", "12")


# -- stations ------------------------------------------------------------------------------
@pytest.mark.parametrize("st, text", [([], "no station"), ([0, 1, 2, 3, 4], "every station"),
                                      ([2], "station 3"), ([4, 0, 0], "stations 1 and 5"),
                                      ([1, 2, 3], "stations 2-4"), ([0, 1], "stations 1 and 2"),
                                      ([0, 1, 2, 4], "stations 1-3 and 5"),
                                      ([0, 2, 4], "stations 1, 3 and 5")])
def test_stations_text(st, text):
    assert rp.stations_text(st) == text


def test_damper_stations_and_clause():
    assert rp.damper_stations(P.D) == [0, 4]                  # 20 kN s/m at stations 1 and 5
    tail = " and the track damping"
    assert rp.dampers_clause(P.D) == "the suspension dampers at stations 1 and 5" + tail
    assert rp.dampers_clause([0, 0, 5e3, 0, 0]) == "the suspension damper at station 3" + tail
    assert rp.dampers_clause([5e3] * 5) == "the suspension dampers at every station" + tail
    assert rp.dampers_clause([0] * 5).startswith("the track damping alone")


def test_range_text():
    assert rp.range_text([29.6734, 29.6753], 3, "Hz") == "29.7 Hz"
    assert rp.range_text([22.94, 23.56], 3, "Hz") == "22.9-23.6 Hz"
    with pytest.raises(ValueError, match="values"):
        rp.range_text([])


def test_stiffness_ratio_text():
    assert rp.stiffness_ratio_text(P.K_w, P.k) == "18 times"          # 2e6 / 110e3 = 18.2
    assert rp.stiffness_ratio_text([2e6] * 5, [110e3] * 4 + [410e3]) == "4.9-18 times"


# -- modes ---------------------------------------------------------------------------------
def _table(rows):
    return pd.DataFrame(rows, columns=["label", "f_n_Hz", "zeta"])


def test_modes_text_hand_worked():
    t = _table([("pitch", 1.1819, 0.5091), ("bounce", 1.9923, 0.4244),
                ("wheel hop", 29.6734, 0.08836), ("wheel hop", 29.6736, 0.08836),
                ("wheel hop", 29.6753, 0.08834)])
    assert rp.modes_text(t) == (
        "The pitch mode lies at 1.18 Hz (zeta = 0.51, moderately damped) and the bounce mode at "
        "1.99 Hz (zeta = 0.42, moderately damped); the wheels hop at 29.7 Hz in three modes "
        "(zeta = 0.088, lightly damped).")


def test_modes_text_other_branches():
    one_hop = _table([("bounce", 3.0, 0.096), ("wheel hop", 23.5, 0.19), ("wheel hop", 23.6, 0.21)])
    assert rp.modes_text(one_hop).endswith(
        "the wheels hop at 23.5-23.6 Hz in two modes (zeta = 0.19-0.21, lightly damped to "
        "moderately damped).")
    assert rp.modes_text(_table([("pitch", 1.0, 0.3)])).endswith("; no wheel-hop mode oscillates.")
    assert rp.modes_text(_table([("wheel hop", 30.0, 0.1)])) == (
        "No hull mode oscillates; the wheels hop at 30.0 Hz in one mode (zeta = 0.10, lightly damped).")


def test_overdamped_stations_of_a_heavily_damped_wheel():
    # station 3 alone: D = 100 kN s/m on 60.7 kg with k + K_w = 2.11 MN/m, an isolated damping
    # ratio (D + D_w) / (2 sqrt((k + K_w) M_w)) = 102e3 / 22.6e3 = 4.5: overdamped; the others
    # carry the track damping only (zeta ~ 0.09): oscillatory
    q = P.replace(D=(0.0, 0.0, 1e5, 0.0, 0.0))
    od = overdamped_stations(q)
    assert od["stations"] == [2] and len(od["real_eigenvalues"]) == 2
    assert rp.overdamped_text(od, q.D, q.M_w) == (
        "Station 3 is overdamped (two real eigenvalues): it carries a suspension damper, 100 kN "
        "s/m on a wheel of 60.7 kg.")
    none = overdamped_stations(P.replace(D=(0.0,) * 5))
    assert none["stations"] == [] and len(none["real_eigenvalues"]) == 0


def test_overdamped_text_branches():
    assert rp.overdamped_text({"real_eigenvalues": [], "stations": []}, P.D, P.M_w).startswith(
        "No motion is overdamped")
    assert rp.overdamped_text({"real_eigenvalues": [-5.0], "stations": []}, P.D, P.M_w) == (
        "The hull's motion is overdamped in one real eigenvalue; no station's wheel dominates them.")
    od = {"real_eigenvalues": [-1.0] * 4, "stations": [0, 4]}
    assert rp.overdamped_text(od, P.D, P.M_w) == (
        "Stations 1 and 5 are overdamped (four real eigenvalues): each carries a suspension "
        "damper, 20 kN s/m on a wheel of 60.7 kg.")
    od = {"real_eigenvalues": [-1.0] * 4, "stations": [0, 2]}
    assert rp.overdamped_text(od, P.D, P.M_w) == (
        "Stations 1 and 3 are overdamped (four real eigenvalues); station 3 without a suspension "
        "damper.")


def test_node_text_of_rigid_hull_lines():
    x = (2.2, -2.2)
    assert rp.node_text({"label": "pitch", "hull_x": x, "hull_y": (0.22, -0.22)}).endswith(
        "about a point at the centroid")
    # node at x0: y = x - x0
    assert rp.node_text({"label": "pitch", "hull_x": x, "hull_y": (1.7, -2.7)}).endswith(
        "0.50 m ahead of the centroid")
    assert rp.node_text({"label": "pitch", "hull_x": x, "hull_y": (2.7, -1.7)}).endswith(
        "0.50 m behind the centroid")
    assert rp.node_text({"label": "bounce", "hull_x": x, "hull_y": (0.25, 0.25)}).endswith(
        "evenly (its ends within 1 % of each other)")
    assert rp.node_text({"label": "bounce", "hull_x": x, "hull_y": (0.20, 0.25)}).endswith(
        "its front end 80 % as far as its rear end")
    assert rp.node_text({"label": "bounce", "hull_x": x, "hull_y": (0.0, 0.0)}).endswith("still")


def test_wheel_hop_text_and_mode_shapes_text():
    e = np.zeros((7, 2))
    e[:, 0] = [0.001, 0.0, 0.0, 0.5, 0.0, 0.499, 0.0]      # wheels 2 and 4
    e[:, 1] = [0.02, 0.0, 0.0, 0.0, 0.98, 0.0, 0.0]        # wheel 3
    m = {"label": ["wheel hop", "wheel hop"], "energy": e}
    assert rp.wheel_hop_text(m) == ("the wheel-hop modes moving stations 2-4 against a hull that "
                                    "holds at most 2 % of their kinetic energy")
    assert rp.wheel_hop_text({"label": ["bounce"], "energy": e[:, :1]}).startswith("no wheel-hop")
    shapes = [{"label": "pitch", "hull_x": (2.2, -2.2), "hull_y": (0.2, -0.2)},
              {"label": "wheel hop", "hull_x": (2.2, -2.2), "hull_y": (0.0, 0.0)}]
    assert rp.mode_shapes_text(shapes, m) == (
        "the pitch mode rotating about a point at the centroid and the wheel-hop modes moving "
        "stations 2-4 against a hull that holds at most 2 % of their kinetic energy")


# -- the set and the printed forms ----------------------------------------------------------
def test_set_features_text():
    assert rp.set_features_text(P) == (
        "its station 3 sits under the centroid ({math}`L_3 = 0`), its springs are equal, its dampers "
        "are at stations 1 and 5 and its wheels are alike (equal {math}`M_w`, {math}`K_w` and {math}`D_w`)")
    q = P.replace(L=(1.235, 0.635, 0.035, -0.565, -1.165), k=(110e3,) * 4 + (120e3,),
                  M_w=(60.7,) * 4 + (70.0,))
    assert rp.set_features_text(q) == (
        "its station 3 sits 0.035 m ahead of the centroid, its springs are unequal, its dampers "
        "are at stations 1 and 5 and its wheels are not alike (unequal {math}`M_w`, "
        "{math}`K_w` and {math}`D_w`)")
    assert "behind the centroid" in rp.set_features_text(P.replace(L=(1.1, 0.5, -0.1, -0.7, -1.3)))


def test_printed_effects_text():
    t = pd.DataFrame({"stable": ["yes", "yes", "no, grows at 161 1/s", "yes"],
                      "min accel change [%]": [0.0, 0.15, np.nan, 0.01],
                      "max accel change [%]": [0.0, -0.01, np.nan, 0.0]})
    assert rp.printed_effects_text(t) == (
        "2 of the 4 printed differences change neither peak by more than 0.05 %, 1 changes them "
        "by up to 0.15 % and 1 makes the model unstable")
    t2 = pd.DataFrame({"stable": ["yes", "yes"], "min accel change [%]": [21.9, -3.0],
                       "max accel change [%]": [-3.4, 15.7]})
    assert rp.printed_effects_text(t2) == (
        "0 of the 2 printed differences change neither peak by more than 0.05 % and 2 change "
        "them by up to 22 %")


# -- road timing and the peak ---------------------------------------------------------------
def test_last_knot_before_hill_timing():
    V = 10 / 3.6                                   # station i meets the rise (L1 - Li)/V later
    si = hill().at_speed(V, P.L)                   # knots: 0, 0.054, 0.108, 0.243 s (+ delay)
    assert last_knot_before(si, -0.01) is None
    assert last_knot_before(si, 0.02) == (0, 0, 0.0)
    st, k, tk = last_knot_before(si, 0.25)        # station 1 off the block at 0.243 s, after
    assert (st, k) == (0, 3) and tk == pytest.approx(0.675 / V)   # station 2 met it at 0.216 s
    st, k, tk = last_knot_before(si, 0.30)        # station 2 on top since 0.216 + 0.054 s
    assert (st, k) == (1, 1) and tk == pytest.approx((0.6 + 0.15) / V)
    # a peak found 1e-9 s before a corner counts the corner
    st, k, _ = last_knot_before(si, 0.15 / V - 1e-9)
    assert (st, k) == (0, 1)


def test_knot_event_text():
    assert rp.knot_event_text(None, 0.1).startswith("before any station")
    assert rp.knot_event_text((0, 1, 0.0216), 0.0215999992) == "as station 1 reaches the top"
    assert rp.knot_event_text((1, 1, 0.2952), 0.2994) == "4 ms after station 2 reaches the top"


def test_wheel_follow_text():
    assert rp.wheel_follow_text(0.054, 29.67, 0.0257, 0.15) == (
        "the rise lasts 54 ms at this speed, 1.6 periods of the wheel hop (29.7 Hz), and the "
        "wheel and the road come up to 26 mm apart (17 % of the block's height)")
    assert "(no wheel-hop mode oscillates)" in rp.wheel_follow_text(0.054, None, 0.01, 0.15)


# -- how the hull settles --------------------------------------------------------------------
def _free_response(zeta, t):
    """x(0) = 1, x'(0) = 0 of a unit oscillator (wn = 1): the closed-form solution."""
    wd = math.sqrt(1 - zeta ** 2)
    return np.exp(-zeta * t) * (np.cos(wd * t) + zeta / wd * np.sin(wd * t))


def test_overshoots_of_an_underdamped_oscillator():
    # extrema at t_k = k pi / wd, value (-1)^k exp(-k pi zeta / wd): for zeta = 0.2 the ratio
    # per half swing is 0.5266; above 5 %: k = 1..4
    zeta = 0.2
    t = np.linspace(0, 40, 400001)
    ov = rp.overshoots(_free_response(zeta, t))
    r = math.exp(-math.pi * zeta / math.sqrt(1 - zeta ** 2))
    assert ov == pytest.approx([-r, r ** 2, -r ** 3, r ** 4], rel=1e-6)
    assert len(rp.overshoots(_free_response(zeta, t), band=0.3)) == 1      # r^2 = 0.277 < 0.3


def test_overshoots_of_an_overdamped_oscillator_are_none():
    t = np.linspace(0, 40, 40001)
    s1, s2 = -1.5 + math.sqrt(1.25), -1.5 - math.sqrt(1.25)    # zeta = 1.5, wn = 1
    x = (s2 * np.exp(s1 * t) - s1 * np.exp(s2 * t)) / (s2 - s1)
    assert rp.overshoots(x) == []


def test_settling_text():
    assert rp.settling_text([], 0.1) == ("comes back without overshooting by more than 5 % of its "
                                         "100 mm release")
    assert rp.settling_text([-0.0228], 0.1) == ("overshoots once (-22.8 mm) before it stays "
                                                "within 5 % of its 100 mm release")
    assert rp.settling_text([-0.0228, 0.0052], 0.1).startswith("overshoots twice (-22.8, +5.2 mm)")
    five = [-0.073, 0.054, -0.040, 0.030, -0.022]
    assert rp.settling_text(five, 0.1).startswith("overshoots 5 times (-73.0, +54.0, -40.0, "
                                                  "+30.0 mm, ...)")


def test_step_kick_text():
    t = np.arange(0, 0.1, 0.001)
    da = 100.0 * np.exp(-t / 0.01)                 # below 5 % after 0.01 ln 20 = 30 ms
    assert rp.step_kick_text(0.012, 1.0, t, da) == (
        "The two displacements differ by at most 1.2 % of the step; the accelerations differ by "
        "up to 100 m/s² at first, and by less than 5 % of that after 29 ms")


# -- geometry and validity -----------------------------------------------------------------
def test_spacing_text():
    assert rp.spacing_text(P.L) == ("for five stations 0.6 m apart, road wavelengths {math}`V/f` "
                                    "near {math}`3/k` m, {math}`k` not a multiple of 5")
    assert rp.spacing_text([1.2, 0.7, 0.0, -0.6, -1.2]) == (
        "for five stations 0.5 to 0.7 m apart (unevenly, so only approximately: the mean "
        "spacing is 0.6 m), road wavelengths {math}`V/f` near {math}`3/k` m, {math}`k` not a "
        "multiple of 5")


def test_lift_off_text():
    assert rp.lift_off_text(below(1.0)) == ("at every speed shown (already at 1 km/h, the lowest "
                                            "speed searched)")
    assert rp.lift_off_text(above(60.0)) == "at no speed up to 60 km/h"
    assert rp.lift_off_text(exact(0.0)) == "at every speed, even at rest on it (its geometry alone)"
    assert rp.lift_off_text(exact(23.41)) == "above 23.4 km/h"


def test_same_word():
    assert rp.same_word([1.0, 1.0, 1.0]) and not rp.same_word([1.0, 1.0, 1.1])


def test_notch_frequencies_of_five_equal_delayed_inputs():
    # |sum_i exp(-j 2 pi f i tau)| / 5 vanishes at f = k / (5 tau), k = 1..4 (Dirichlet kernel)
    tau = 0.1
    f = np.linspace(0.01, 12, 11991)
    ratio = np.abs(np.exp(-2j * np.pi * np.outer(f, np.arange(5)) * tau).sum(axis=1)) / 5
    got = rp.notch_frequencies(f, ratio, f_max=9.0)
    assert got == pytest.approx([2.0, 4.0, 6.0, 8.0], abs=2e-3)
    assert rp.notch_frequencies(f, ratio, below=0.0) == []
    assert rp.notches_text(got, 2.0) == ("equal stations would put them at the multiples of 2.00 "
                                         "Hz; this set's lie at 2.00, 4.00, 6.00 and 8.00 Hz")
    assert rp.notches_text([], 2.31).endswith("this set shows none that deep")


def test_after_text():
    assert rp.after_text(2.8679, 2.5) == "0.37 s after"
    assert rp.after_text(2.3, 2.5) == "0.20 s before"
    assert rp.after_text(2.501, 2.5) == "at the same time as"


def test_limits_text():
    assert rp.limits_text(1.37, (3.2, 4.0)) == "below 3.2 and 4 g"
    assert rp.limits_text(3.35, (3.2, 4.0)) == "at or above 3.2 g but below 4 g"
    assert rp.limits_text(4.0, (3.2, 4.0)) == "at or above 3.2 and 4 g"


def test_contact_text():
    assert rp.contact_text([False] * 5, None, [5100.0, 9000.0, 9500.0, 9000.0, 6000.0], 25.0) == (
        "Every wheel stays on the ground at 25 km/h: the smallest total track force, 5.1 kN, is "
        "at station 1.")
    assert rp.contact_text([True, True, False, False, False], 0.1234, [-1e3, -5.0, 1, 2, 3], 40.0) == (
        "Wheels lift off at 40 km/h, at stations 1 and 2, the first at t = 0.123 s; from then on "
        "the linear model does not hold.")
    assert rp.contact_text([False, False, True, False, False], None, [1, 2, -3, 4, 5], 10.0) == (
        "A wheel lifts off at 10 km/h, at station 3; from then on the linear model does not hold.")
    assert rp.contact_text([False, False, True, False, False], 0.5, [1, 2, -3, 4, 5], 10.0).startswith(
        "A wheel lifts off at 10 km/h, at station 3 at t = 0.500 s;")


def test_wheel_hop_text_of_a_single_mode_and_a_step_without_gap():
    e = np.zeros((7, 1))
    e[:, 0] = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]
    assert rp.wheel_hop_text({"label": ["wheel hop"], "energy": e}) == (
        "the wheel-hop mode moving station 3 against a hull that holds at most 0 % of its kinetic "
        "energy")
    t = np.arange(0, 0.01, 0.001)
    assert rp.step_kick_text(0.0, 1.0, t, np.zeros_like(t)).endswith(
        "differ by up to 0 m/s² at first, and by less than 5 % of that after 0 ms")

"""Validity of the linear model: lift-off, bump stop, their limit speeds, the crossing search.

Independent checks: the quasi-static solution K q = F(a) (linear algebra, no dynamics) as the
zero-speed limit of the simulated track forces; linearity of the model in the road height;
closed-form functions for the batched crossing search.
"""
import numpy as np
import pytest

from trackmodel import validity as va
from trackmodel.search import first_crossing
from trackmodel.inputs import hill, reference_terrain
from trackmodel.model import mass_damping_stiffness, static_equilibrium
from trackmodel.params import reference_params
from trackmodel.solver import simulate

P = reference_params()


def quasi_static_min_force(p, road, n=8001):
    """Smallest track force of a vehicle pushed over the road infinitely slowly: for each
    position, the static solution K q = F_a a with the road heights a under the stations."""
    _, _, K = mass_damping_stiffness(p)
    L, Kw = np.array(p.L), np.array(p.K_w)
    S = static_equilibrium(p)["track_load_N"]
    xs = np.linspace(-0.01, road.x[-1] + (L[0] - L[-1]) + 0.01, n)
    a = np.stack([road.height(xs - (L[0] - L[i])) for i in range(5)], axis=1)   # (n, 5)
    F = np.zeros((n, 7))
    F[:, 2:] = Kw * a
    q = np.linalg.solve(K, F.T).T
    return float((S + Kw * (a - q[:, 2:])).min())


def test_track_forces_tend_to_the_quasi_static_solution_at_low_speed():
    # the dynamic part of the force grows linearly with the speed (D_w V and the wheel-hop
    # ring after each corner scale with V), so the gap to the static solution halves with V
    qs = quasi_static_min_force(P, hill())
    gaps = []
    for v_kmh in (0.1, 0.05):
        r = simulate(P, hill(), v_kmh / 3.6, dt=2e-3, outputs=va.VALIDITY_OUTPUTS)
        gaps.append(va.check_response(r).min_force_N.min() - qs)
    assert abs(gaps[1]) < 0.05 * qs
    assert gaps[0] / gaps[1] == pytest.approx(2.0, rel=0.05)


def test_check_response_flags_exactly_the_tensile_and_overtravel_samples():
    r = simulate(P, hill(), np.array([0.5, 10.0, 40.0]) / 3.6, outputs=va.VALIDITY_OUTPUTS)
    rep = va.check_response(r, travel_m=0.2)
    Pt = np.stack([r[f"P_tot_{i}"] for i in range(1, 6)], axis=1)
    d = np.stack([r[f"defl_{i}"] for i in range(1, 6)], axis=1)
    np.testing.assert_array_equal(rep.invalid, ((Pt < 0) | (d > 0.2)).any(axis=1))
    np.testing.assert_array_equal(rep.lift_off, (Pt < 0).any(axis=2))
    np.testing.assert_allclose(rep.min_force_N, Pt.min(axis=2))
    assert list(rep.valid) == [True, False, False]
    assert np.isnan(rep.t_lift_off[0]) and rep.t_lift_off[1] > 0
    assert rep.bump_stop[2].any() and not rep.bump_stop[1].any()


def test_track_force_is_linear_in_the_hill_height():
    # P_tot = static + P_dyn and P_dyn is linear in h: P_tot(h/2) = (static + P_tot(h)) / 2
    r1 = simulate(P, hill(h=0.15), 12 / 3.6, outputs=va.FORCE_OUTPUTS)
    r2 = simulate(P, hill(h=0.075), 12 / 3.6, outputs=va.FORCE_OUTPUTS)
    S = static_equilibrium(P)["track_load_N"]
    for i in range(5):
        np.testing.assert_allclose(r2[f"P_tot_{i + 1}"], (S[i] + r1[f"P_tot_{i + 1}"]) / 2,
                                   rtol=1e-10, atol=1e-6)


def test_lift_off_speed_brackets_the_change_of_validity():
    lim = va.validity_limit_speed(P, hill(), "lift_off", n_sweep=20)
    v = float(lim.speed_mps[0])
    assert lim.found[0] and lim.below_at_v_min[0]
    assert lim.bracket_lo[0] <= v <= lim.bracket_hi[0]
    r = simulate(P, hill(), np.array([v * 0.99, v * 1.01]), outputs=va.VALIDITY_OUTPUTS)
    rep = va.check_response(r)
    assert not rep.lift_off[0].any() and rep.lift_off[1].any()
    # well below 40 km/h, as issue 6 expects for the 45-degree ramp
    assert v * 3.6 < 40


def test_bump_stop_speed_for_a_travel_set_to_a_known_deflection():
    # choose the travel = the largest deflection at 30 km/h: the root has max defl = travel
    v0 = 30 / 3.6
    r = simulate(P, hill(), v0, outputs=va.DEFL_OUTPUTS)
    travel = max(r[n].max() for n in va.DEFL_OUTPUTS)
    lim = va.validity_limit_speed(P, hill(), "bump_stop", travel_m=travel, n_sweep=30)
    v = float(lim.speed_mps[0])
    assert v <= v0 + 1e-3
    m = va.validity_margins(P, hill(), v, travel_m=travel)
    assert abs(m["travel_margin_m"][0]) < 1e-4


def test_travel_comes_from_each_sets_own_bump_stop_per_station():
    # a set whose station 3 has a travel equal to its own largest deflection at 30 km/h, the
    # others 1 m: the bump-stop criterion must find station 3 just at its travel at 30 km/h
    # (the margins by hand from the simulated deflections), and the lift-off margin must not
    # depend on the travel at all
    from dataclasses import replace
    v0 = 30 / 3.6
    r = simulate(P, hill(), v0, outputs=va.DEFL_OUTPUTS)
    dmax = np.array([r[n].max() for n in va.DEFL_OUTPUTS])
    trav = np.full(5, 1.0)
    trav[2] = dmax[2]
    q = replace(P, bump_travel=tuple(trav))
    np.testing.assert_array_equal(va.station_travel(q), trav)
    np.testing.assert_array_equal(va.station_travel(q, 0.3), np.full(5, 0.3))   # override
    np.testing.assert_array_equal(va.station_travel(replace(P, bump_travel=None,
                                                            bump_stiffness=None)),
                                  np.full(5, va.BUMP_STOP_TRAVEL_M))            # no stop: default
    m = va.validity_margins(q, hill(), v0)
    np.testing.assert_allclose(m["travel_margin_m"], (trav - dmax).min(), atol=1e-12)
    np.testing.assert_allclose(m["travel_margin_frac"], (1 - dmax / trav).min(), atol=1e-12)
    assert abs(m["travel_margin_m"][0]) < 1e-12
    m0 = va.validity_margins(P, hill(), v0)
    np.testing.assert_array_equal(m["force_margin"], m0["force_margin"])
    rep = va.check_response(simulate(q, hill(), v0, outputs=va.VALIDITY_OUTPUTS))
    np.testing.assert_array_equal(rep.travel_m, trav[None, :])


def test_a_gentle_road_stays_valid():
    lim = va.validity_limit_speed(P, hill(h=0.002), "either", n_sweep=8)
    assert not lim.found[0] and np.isnan(lim.speed_mps[0])
    assert np.all(lim.sweep_margin[0] > 0)


def test_terrain_lifts_off_later_than_the_hill():
    hl = va.validity_limit_speed(P, hill(), "lift_off", n_sweep=8, v_max=30 / 3.6)
    tl = va.validity_limit_speed(P, reference_terrain(), "lift_off", n_sweep=8,
                                 v_min=5 / 3.6, v_max=30 / 3.6)
    assert hl.found[0] and tl.found[0] and tl.speed_mps[0] > hl.speed_mps[0]


def test_lift_off_speed_does_not_depend_on_the_output_step():
    # the track force has a feed-through of the road rate, so its minimum is taken on the grid;
    # documented: the lift-off speed moves by well under 0.1 km/h between dt = 1 ms and 0.25 ms
    v = [va.validity_limit_speed(P, hill(), "lift_off", v_min=0.9 / 3.6, v_max=1.3 / 3.6,
                                 n_sweep=3, dt=dt).speed_mps[0] for dt in (1e-3, 2.5e-4)]
    assert abs(v[0] - v[1]) * 3.6 < 0.01


# -- the batched crossing search on closed forms ----------------------------------------------
def test_first_crossing_finds_linear_roots_exactly():
    c = np.array([1.3, 2.7, 4.05, 9.5])
    r = first_crossing(lambda i, v: v - c[i], 4, 0.5, 8.0, n_sweep=6, xtol=1e-10)
    np.testing.assert_allclose(r.speed_mps[:3], c[:3], rtol=1e-12)
    assert list(r.found) == [True, True, True, False] and np.isnan(r.speed_mps[3])


def test_first_crossing_takes_the_earliest_of_several_crossings():
    # g = sin(v) - 0.5 crosses at pi/6 + 2 pi k; a sweep dense enough sees the first one
    def g(i, v):
        return np.sin(v + 0.0 * i) - 0.5
    r = first_crossing(g, 1, 0.1, 20.0, n_sweep=60, xtol=1e-9)
    assert r.speed_mps[0] == pytest.approx(np.pi / 6, rel=1e-7)


def test_first_crossing_over_at_v_min_and_progressive_sweep():
    r = first_crossing(lambda i, v: v - 0.2, 1, 1.0, 2.0)
    assert r.found[0] and not r.below_at_v_min[0] and r.speed_mps[0] == 1.0
    c = np.array([2.0, 5.0])
    calls = []

    def g(i, v):
        calls.append(len(i))
        return np.exp(v) - np.exp(c[i])           # non-linear, monotonic

    r = first_crossing(g, 2, 1.0, 10.0, n_sweep=10, xtol=1e-9, progressive=True,
                          max_step=0.5)
    np.testing.assert_allclose(r.speed_mps, c, rtol=1e-9)
    assert np.all(np.diff(r.sweep_v) <= 0.5 + 1e-12)
    assert sum(calls[:len(r.sweep_v)]) < 2 * len(r.sweep_v)   # crossed ones dropped


@pytest.mark.parametrize("call,match", [
    (lambda: va.check_response(simulate(P, hill(), 3.0, outputs=["y_o"])), "missing outputs"),
    (lambda: va.check_response(simulate(P, hill(), 3.0, outputs=va.VALIDITY_OUTPUTS),
                               travel_m=0.0), "travel_m"),
    (lambda: va.validity_limit_speed(P, hill(), "wobble"), "criterion"),
    (lambda: first_crossing(lambda i, v: v, 1, 2.0, 1.0), "v_min"),
    (lambda: first_crossing(lambda i, v: v, 1, 1.0, 2.0, n_sweep=1), "n_sweep"),
    (lambda: va.validity_margins(P, hill(), [-1.0]), "speeds_mps"),
])
def test_bad_input_raises_value_error_naming_the_parameter(call, match):
    with pytest.raises(ValueError, match=match):
        call()


# -- censored outcome of the limit search ----------------------------------------------------------
def test_limit_speed_outcome_exact_below_and_above():
    from trackmodel.censored import Censored
    # the reference set lifts a wheel on the hill near 1.06 km/h (the bracket test above): a
    # search from 5 km/h finds it failing at once, i.e. at or below 5 km/h
    lim = va.validity_limit_speed(P, hill(), "lift_off", v_min=5 / 3.6, v_max=20 / 3.6, n_sweep=4)
    assert lim.outcome() == Censored("below", bound=5 / 3.6)
    # the terrain's bump stop is never met up to 100 km/h (the reference run), so neither up to 10
    lim = va.validity_limit_speed(P, reference_terrain(), "bump_stop", v_min=2 / 3.6,
                                  v_max=10 / 3.6, n_sweep=4)
    assert lim.outcome() == Censored("above", bound=10 / 3.6)
    lim = va.validity_limit_speed(P, hill(), "lift_off", v_min=0.5 / 3.6, v_max=5 / 3.6, n_sweep=6)
    o = lim.outcome()
    assert o.flag == "exact" and lim.bracket_lo[0] <= o.value <= lim.bracket_hi[0]
    assert o.to_json()["censored"] is None and o.scaled(3.6).value == pytest.approx(
        float(lim.speed_kmh[0]))


# -- the vehicle at rest on the road ---------------------------------------------------------------
def _flat(h):
    from trackmodel.inputs import RoadProfile
    return RoadProfile(np.array([-10.0, 10.0]), np.array([h, h]), name="flat")


@pytest.mark.parametrize("h", [0.0, 0.15])
def test_quasi_static_force_on_a_level_road_is_the_static_load(h):
    # a road raised by h everywhere lifts the whole vehicle rigidly: no force changes
    S = static_equilibrium(P)["track_load_N"]
    F = va.quasi_static_track_force(P, _flat(h), [-1.0, 0.0, 2.0])
    np.testing.assert_allclose(F, np.tile(S, (3, 1)), rtol=1e-12, atol=1e-8)


def test_quasi_static_forces_balance_the_weight_and_the_moment():
    # at rest the changes of the track forces carry no net force and no net moment about the
    # centroid (hull and wheels in equilibrium: sum dP = 0, sum L_i dP_i = 0), on any set
    for p in (P, P.replace(L=[1.375, 0.705, 0.035, -0.635, -1.305], k=[4.1e5, 3e5, 2e5, 3e5, 4e5])):
        S = static_equilibrium(p)["track_load_N"]
        xs = np.linspace(-0.2, 3.5, 200)
        dP = va.quasi_static_track_force(p, hill(), xs) - S
        assert np.abs(dP).max() > 1e3                  # the block does load and unload stations
        np.testing.assert_allclose(dP.sum(axis=1), 0.0, atol=1e-6 * np.abs(dP).max())
        np.testing.assert_allclose(dP @ np.asarray(p.L), 0.0, atol=1e-6 * np.abs(dP).max())


def test_onset_forces_split_adds_up_and_is_tensile_just_above_the_onset():
    lim = va.validity_limit_speed(P, hill(), "lift_off", n_sweep=20)
    of = va.onset_forces(P, hill(), float(lim.speed_mps[0]) * 1.001)
    assert sum(of["wheel_terms"].values()) == pytest.approx(of["total_N"], abs=1e-6)
    assert sum(of["track_terms"].values()) == pytest.approx(of["total_N"], abs=1e-6)
    assert of["quasi_static_N"] + of["dynamic_N"] == pytest.approx(of["total_N"], abs=1e-9)
    # just above the onset the smallest force is just below zero, small against the static load
    assert -0.01 * of["static_N"] < of["total_N"] < 0
    S = static_equilibrium(P)
    assert of["static_N"] == pytest.approx(S["track_load_N"][of["station"] - 1])
    assert of["preload_N"] == pytest.approx(S["spring_load_N"][of["station"] - 1])
    # the quasi-static part at the same position is the vehicle at rest there
    x1 = of["position_m"][1]
    assert of["quasi_static_N"] == pytest.approx(
        va.quasi_static_track_force(P, hill(), x1)[0, of["station"] - 1])


@pytest.mark.parametrize("change", [{}, {"k": [60e3] * 5},
                                    {"K_w": [0.6e6] * 5, "L": [1.4, 0.5, 0.1, -0.7, -1.3]}])
def test_rest_minimum_is_the_minimum_over_every_position(ref, change):
    """The quasi-static force is piecewise linear in the position: its minimum at the knot
    positions equals the minimum of a dense scan (0.1 mm), never above it."""
    import trackmodel as tm
    from trackmodel.validity import quasi_static_track_force, rest_minimum
    p = ref.replace(**change)
    road = tm.hill()
    r = rest_minimum(p, road)
    xs = np.arange(-0.5, road.x[-1] + p.L[0] - p.L[-1] + 0.5, 1e-4)
    dense = quasi_static_track_force(p, road, xs)
    scale = float(np.abs(dense).max())
    assert r["force_N"] <= dense.min() + 1e-9 * scale
    assert r["force_N"] == pytest.approx(dense.min(), abs=1e-3 * scale)
    # the station named attains the minimum (several may, on a symmetric vehicle)
    assert dense.min(axis=0)[r["station"] - 1] == pytest.approx(dense.min(), abs=1e-3 * scale)
    static = tm.static_equilibrium(p)["track_load_N"]
    assert r["margin"] == pytest.approx((dense / static).min(), abs=1e-3)


# -- the onset of a set that lifts a wheel at rest: the forces at 0 km/h ---------------------------
def test_onset_forces_at_rest_is_the_vehicle_standing_at_its_worst_position():
    """At 0 km/h nothing is simulated: the station, position and force are rest_minimum's, the
    damper terms are zero, and the wheel stands in equilibrium: its suspension spring's total
    force plus its weight M_w g equals the track force found from the track side (K_w), an
    identity of the static solution that the two sides satisfy only if the terms are right."""
    from trackmodel.params import G, load_params
    for p in (load_params("m113"), P):
        rest = va.rest_minimum(p, hill())
        of = va.onset_forces(p, hill(), 0.0)
        i = of["station"] - 1
        assert of["station"] == rest["station"] and of["t_s"] is None
        assert of["position_m"][1] == pytest.approx(rest["x_front_m"], abs=1e-12)
        assert of["total_N"] == pytest.approx(rest["force_N"], abs=1e-6)
        assert of["quasi_static_N"] == of["total_N"] and of["dynamic_N"] == 0.0
        assert of["wheel_terms"]["suspension damper D"] == 0.0
        assert of["track_terms"]["track damper D_w"] == 0.0
        assert of["wheel_terms"]["inertia and weight M_w (y_w'' + g)"] == pytest.approx(
            p.M_w[i] * G)
        spring = of["wheel_terms"]["suspension spring k (static + dynamic)"]
        assert spring + p.M_w[i] * G == pytest.approx(of["total_N"], abs=1e-6 * of["static_N"])
        # the station's position relative to station 1 is the wheelbase offset
        assert of["position_m"][5] == pytest.approx(rest["x_front_m"] - (p.L[0] - p.L[4]))
    # the shipped APC lifts station 1 at rest (margin < 0); the reference set does not
    assert va.rest_minimum(load_params("m113"), hill())["margin"] < 0 < va.rest_minimum(
        P, hill())["margin"]


def test_onset_forces_rejects_a_negative_speed():
    with pytest.raises(ValueError, match="speed_mps"):
        va.onset_forces(P, hill(), -1.0)


def test_lift_off_speed_is_zero_where_a_wheel_lifts_at_rest_and_searched_from_the_one_floor():
    # the m113 on the block: the quasi-static track force at rest is already negative, so its
    # lift-off speed is 0 (exact), not the lowest speed searched; the reference set lifts only
    # when moving, found by the validity page's search from the one floor (0.2 km/h)
    from trackmodel.constants import LIFT_OFF_FLOOR_KMH
    from trackmodel.inputs import hill
    from trackmodel.params import load_params
    from trackmodel.validity import lift_off_speed, rest_minimum, validity_limit_speed

    m = lift_off_speed("m113", hill())
    assert rest_minimum(load_params("m113"), hill())["margin"] < 0
    assert (m.flag, m.value) == ("exact", 0.0)
    r = lift_off_speed("reference", hill())
    want = validity_limit_speed(load_params("reference"), hill(), "lift_off",
                                v_min=LIFT_OFF_FLOOR_KMH / 3.6, v_max=100 / 3.6,
                                n_sweep=25).outcome()
    assert r.flag == "exact" and r.value == want.value > LIFT_OFF_FLOOR_KMH / 3.6

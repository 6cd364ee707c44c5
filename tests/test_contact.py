"""The contact model (issue 11) against independent methods.

* solve_ivp (DOP853, rtol 1e-10) with event location, written force by force from the equations
  (tests/contact_ivp.py): states on the grid and every switching instant;
* the linear solver, where no switch happens (1 km/h over the hill: every wheel stays down);
* physics: the static loads of a rigid hull on series springs (closed form), conservation of
  the number of landings and lift-offs, free flight of a wheel.
"""
import sys
from pathlib import Path

import numpy as np
import pytest

import trackmodel as tm
from trackmodel.params import G

sys.path.insert(0, str(Path(__file__).parent))
from contact_ivp import reference  # noqa: E402


def closed_form_static_loads(p):
    """Rigid hull on series springs k_s = k K_w/(k + K_w); each wheel's weight adds below.

    Wheel i: P_i = F_i + M_w,i g; spring in series: F_i = -k_s,i (u_i + M_w,i g / K_w,i) with the
    hull point's displacement u_i = y_o + L_i theta.  Hull: sum F_i = M_o g, sum L_i F_i = 0.
    """
    k, Kw, Mw, L = (np.asarray(v) for v in (p.k, p.K_w, p.M_w, p.L))
    ks = k * Kw / (k + Kw)
    off = Mw * G / Kw
    A = np.array([[ks.sum(), (ks * L).sum()], [(ks * L).sum(), (ks * L * L).sum()]])
    b = -np.array([p.M_o * G + (ks * off).sum(), (ks * L * off).sum()])
    yo, th = np.linalg.solve(A, b)
    F = -ks * (yo + L * th + off)
    return F + Mw * G


@pytest.mark.parametrize("change", [{}, {"M_w": [50.0, 60.0, 70.0, 80.0, 90.0],
                                         "k": [1e5, 1.2e5, 1.1e5, 0.9e5, 1.3e5],
                                         "K_w": [1e6, 2e6, 3e6, 2e6, 1.5e6],
                                         "L": [1.5, 0.7, 0.1, -0.6, -1.1]}])
def test_static_loads_are_the_rigid_hull_on_series_springs(ref, change):
    p = ref.replace(**change)
    got = tm.static_equilibrium(p)["track_load_N"]
    np.testing.assert_allclose(got, closed_form_static_loads(p), rtol=1e-12)
    assert got.sum() == pytest.approx((p.M_o + sum(p.M_w)) * G, rel=1e-13)


def test_no_switch_equals_the_linear_solver(ref):
    v = 1.0 / 3.6                               # slow enough that no wheel leaves the ground
    r = tm.simulate(ref, tm.hill(), v, model="unilateral")
    lin = tm.simulate(ref, tm.hill(), v, t_end=r.t[-1])
    assert r.n_switches[0] == 0 and not r.lift_off[0]
    # at a grid point that is a road corner (within round-off) the rate input is a matter of
    # convention (left or right slope), which the track damper's force carries: skip those
    off = np.asarray(ref.L[0]) - np.asarray(ref.L)
    corners = np.concatenate([(tm.hill().x + o) / v for o in off])
    far = np.abs(r.t[:, None] - corners[None, :]).min(axis=1) > 1e-9
    for name in ("y_o_ddot", "theta_ddot", "y_w1", "P_tot_2", "defl_5"):
        scale = np.abs(lin[name][0]).max()
        np.testing.assert_allclose(r[name][0][far], lin[name][0][far], rtol=0,
                                   atol=1e-10 * scale)
    e, el = r.extrema("y_o_ddot"), lin.extrema("y_o_ddot")
    for key in ("min", "max"):
        assert e[key][0] == pytest.approx(el[key][0], rel=1e-9)


@pytest.mark.parametrize("speed_kmh, params_change", [
    (10.0, {}),
    pytest.param(25.0, {"bump_travel": 0.06},    # a short travel so that the stops engage
                 marks=pytest.mark.slow),
    # issue 20: the damper's blow-off knee (1 m/s, a fifth of the slope beyond) and a rebound
    # stop 0.12 m below static; at 25 km/h both act (each is checked to engage below)
    (25.0, {"damper_knee_velocity": 1.0, "damper_blowoff_ratio": 0.2}),
    pytest.param(25.0, {"rebound_travel": 0.05, "rebound_stiffness": 1.1e6},
                 marks=pytest.mark.slow),
    pytest.param(40.0, {"damper_knee_velocity": [1.0, 0.8, 1.2, 0.9, 1.1],
                        "damper_blowoff_ratio": 0.3, "rebound_travel": 0.12,
                        "rebound_stiffness": 2e6, "D": [20e3, 5e3, 0.0, 8e3, 20e3]},
                 marks=pytest.mark.slow),
])
def test_agrees_with_solve_ivp_with_events(ref, speed_kmh, params_change):
    p = ref.replace(**params_change)
    v = speed_kmh / 3.6
    r = tm.simulate(p, tm.hill(), v, t_end=1.0, model="unilateral")
    Z, sw = reference(p, tm.hill(), v, r.t)
    sw = np.array(sw)
    mine = r.switches[0]
    assert len(mine) == len(sw) > 0
    np.testing.assert_array_equal(mine[:, 1:], sw[:, 1:])        # same stations, kinds, order
    np.testing.assert_allclose(mine[:, 0], sw[:, 0], rtol=0, atol=1e-8)
    X = r._exact.x_grid[0]          # the states at the grid points (private)
    scale = np.abs(Z).max(axis=0)
    assert np.all(np.abs(X - Z) <= 1e-6 * scale + 1e-12)
    if "bump_travel" in params_change:
        assert r.bump_stop_hits[0].sum() > 0
    if "rebound_travel" in params_change:
        assert r.rebound_stop_hits[0].sum() > 0
    if "damper_knee_velocity" in params_change:
        assert r.damper_limit_hits[0].sum() > 0


def test_lift_offs_and_landings_pair_up_and_airborne_time_is_consistent(ref):
    r = tm.simulate(ref, tm.hill(), [10 / 3.6, 25 / 3.6], model="unilateral")
    for c in range(2):
        sw = r.switches[c]
        contact = sw[sw[:, 2] == 0]
        for st in range(1, 6):
            rows = contact[contact[:, 1] == st, 3]
            assert np.all(rows[0::2] == 0) and np.all(rows[1::2] == 1)  # off, on, off, ...
        # the grid's contact flag integrates to the airborne time (within one step per span)
        off_grid = (1 - np.stack([r[f"in_contact_{i}"][c] for i in range(1, 6)])).sum(1) * 1e-3
        n_spans = np.array([sum(1 for s in r.airborne_intervals(c) if s[0] == st)
                            for st in range(1, 6)])
        assert np.all(np.abs(off_grid - r.airborne_s[c]) <= (n_spans + 1) * 1e-3)
        # off the ground the track force is zero; on it, non-negative
        P = np.stack([r[f"P_tot_{i}"][c] for i in range(1, 6)])
        assert P.min() >= -1e-6 * np.abs(P).max()


def test_an_airborne_wheel_has_no_track_force_and_follows_its_springs(ref):
    r = tm.simulate(ref, tm.hill(), 25 / 3.6, model="unilateral")
    st, t0, t1 = max(r.airborne_intervals(0), key=lambda s: s[2] - s[1])
    inside = (r.t > t0 + 2e-3) & (r.t < t1 - 2e-3)
    assert inside.sum() > 10
    assert np.all(r[f"P_tot_{st}"][0][inside] == 0.0)
    c = r[f"c_{st}"][0][inside]
    assert np.all(c < 1e-9) or np.all(r["in_contact_%d" % st][0][inside] == 0)


# -- what the wheel rolls on ------------------------------------------------------------------
def test_envelope_of_a_wheel_over_the_hill_is_geometry():
    R = 0.305
    h = tm.hill()
    e = h.envelope(R)
    sh = e.meta["wheel_path"]["x_shift_m"]
    assert sh == R and e.x[0] == pytest.approx(h.x[0])
    # flat top: the wheel rests on it; far away: on the ground
    assert e.height(0.225 + sh)[0] == pytest.approx(0.15, abs=1e-12)
    assert e.height(-0.5 + sh)[0] == 0.0
    # centre 0.1 m before the foot of the 45-degree rise: tangent to the slope z = u (tangent
    # point x + R/sqrt(2) = 0.116 m lies on it), centre sqrt(2) R above the line
    assert e.height(-0.1 + sh)[0] == pytest.approx(-0.1 + (np.sqrt(2) - 1) * R, abs=1e-5)
    # centre over the foot: the top corner (0.15, 0.15) carries the wheel
    assert e.height(0.0 + sh)[0] == pytest.approx(0.15 + np.sqrt(R**2 - 0.15**2) - R, abs=1e-5)
    # the envelope never dips below the road under the wheel
    u = np.linspace(-0.5, 1.5, 801)
    assert np.all(e.height(u + sh) >= h.height(u) - 1e-12)


def test_bridging_is_the_moving_average():
    from scipy.integrate import quad
    h = tm.hill()
    S = 0.6
    b = h.bridged(S)
    for x in np.linspace(-0.4, 1.2, 9):
        exact = quad(lambda u: float(h.height(u)[0]), x - S / 2, x + S / 2, points=list(h.x),
                     limit=200)[0] / S
        assert b.height(x + S / 2)[0] == pytest.approx(exact, abs=1e-12)


@pytest.mark.parametrize("kw, fragment", [
    ({"envelope": -0.3}, "envelope: got -0.3; allowed: finite and > 0"),
    ({"bridging": 3.0, "max_span_m": 2.4}, "bridging: got 3 m; allowed: 0 < span <= 2.4 m"),
    ({"bridging": 0.0}, "bridging: got 0.0; allowed: finite and > 0"),
])
def test_wheel_path_bad_input(kw, fragment):
    from trackmodel.inputs import InputError, wheel_path
    with pytest.raises(InputError) as e:
        wheel_path(tm.hill(), **kw)
    assert fragment in str(e.value) and "\n" not in str(e.value)


# -- the library entry: simulate(..., model=, envelope=, bridging=) ---------------------------
def test_both_models_return_the_one_response_type(ref):
    V = [10 / 3.6, 25 / 3.6]
    got = tm.simulate(ref, tm.hill(), V, model="unilateral")
    lin = tm.simulate(ref, tm.hill(), V)
    assert type(got) is type(lin) is tm.Response
    assert (got.model, lin.model) == ("unilateral", "linear")
    assert got["y_o_ddot"].shape == lin["y_o_ddot"].shape == (2, got.t.size)
    assert got.n_switches.min() > 0 and got.lift_off.all()      # the hill lifts a wheel
    # the linear model: nothing switches, every count zero, every wheel down throughout
    assert lin.n_switches.tolist() == [0, 0] and not lin.lift_off.any()
    assert lin.airborne_intervals(1) == [] and lin.switch_table(0).empty
    assert not lin.bump_stop_hits.any() and not lin.damper_limit_hits.any()
    assert (lin.mode == tm.timeresp.ALL_ON).all()
    # before the first switch the two models are one (same equations, module docstring)
    j = np.searchsorted(got.t, got.switches[0][0, 0])
    np.testing.assert_allclose(got["y_o"][0, :j], lin["y_o"][0, :j], rtol=0, atol=1e-12)


def test_simulate_wheel_path_options_are_road_properties(ref):
    v = 25 / 3.6
    R = 0.305
    env = tm.hill().envelope(R)
    got = tm.simulate(ref, tm.hill(), v, model="unilateral", envelope=R, outputs=["y_o_ddot"])
    want = tm.simulate(ref, env, v, outputs=["y_o_ddot"], model="unilateral")
    np.testing.assert_array_equal(got.y, want.y)
    lin = tm.simulate(ref, tm.hill(), v, envelope=R)
    np.testing.assert_array_equal(lin.y, tm.simulate(ref, env, v).y)
    br = tm.simulate(ref, tm.hill(), v, bridging=0.6, outputs=["y_o_ddot"])
    np.testing.assert_array_equal(br.y, tm.simulate(ref, tm.hill().bridged(0.6), v,
                                                    outputs=["y_o_ddot"]).y)


@pytest.mark.parametrize("kw, fragment", [
    ({"model": "rigid"}, "model: got 'rigid'; allowed: linear, unilateral"),
    ({"model": "unilateral", "envelope": -0.3}, "envelope: got -0.3; allowed: finite and > 0"),
    ({"envelope": 0.0}, "envelope: got 0.0; allowed: finite and > 0"),
    ({"bridging": 10.0}, "bridging: got 10 m; allowed: 0 < span <= "),
    ({"model": "unilateral", "bridging": 10.0}, "bridging: got 10 m; allowed: 0 < span <= "),
    ({"envelope": 0.3, "bridging": 0.5}, "envelope, bridging: give one of them at most"),
    ({"model": "unilateral", "method": "zoh"}, "method: not supported with model="),
    ({"model": "unilateral", "x0": np.zeros(14)}, "x0: not supported with model="),
])
def test_simulate_contact_options_bad_input(ref, kw, fragment):
    with pytest.raises(ValueError) as e:
        tm.simulate(ref, tm.hill(), 10 / 3.6, **kw)
    assert type(e.value).__name__ in ("SolverError", "InputError")
    assert fragment in str(e.value) and "\n" not in str(e.value)


def test_simulate_contact_needs_a_road_profile_and_one_set(ref):
    with pytest.raises(ValueError, match=r"^road: model='unilateral'"):
        tm.simulate(ref, None, model="unilateral")
    with pytest.raises(ValueError, match=r"^params: model='unilateral' takes one parameter set"):
        tm.simulate([ref, ref], tm.hill(), 10 / 3.6, model="unilateral")


def test_contact_critical_speed_has_the_censored_outcome(monkeypatch):
    """The contact model's critical speed: the same result type and rule as the linear one.

    A fake sweep whose peak is 10 V (m/s^2 at V m/s) makes each outcome hand-workable: the limit
    25 is crossed at 2.5 m/s, 1000 is not reached up to v_max, 1 is already over at v_min."""
    from trackmodel import metrics
    from trackmodel.censored import above, below
    from trackmodel.metrics import CriticalSpeed

    def fake_sweep(p, road, speeds, **kw):
        a = 10.0 * np.asarray(speeds, float)
        return {"extrema": {"y_o_ddot": {"min": -a, "max": a}}}

    monkeypatch.setattr(metrics, "sweep", fake_sweep)
    from trackmodel.metrics import critical_speed
    out = critical_speed(None, tm.hill(), [25.0, 1000.0, 1.0], v_min=1.0, v_max=5.0,
                         n_sweep=5, xtol=1e-9, model="unilateral")
    assert all(isinstance(c, CriticalSpeed) for c in out)
    assert out[0].outcome.flag == "exact" and out[0].outcome.value == pytest.approx(2.5, abs=1e-8)
    assert out[1].outcome == above(5.0) and out[1].to_dict()["bracket_kmh"] is None
    assert out[2].outcome == below(1.0)
    assert out[2].to_dict()["critical_speed_kmh"] == {"value": None, "bound": 3.6,
                                                      "censored": "below"}


def test_damper_force_follows_the_blow_off_curve_at_every_grid_point(ref):
    """Issue 20: the damper force of the switched model is the piecewise-linear curve
    f(v) = D v (|v| <= v_k), sign(v) (D v_k + r D (|v| - v_k)) beyond, evaluated from the
    damper velocity of the state itself (so every grid point's mode is the right segment)."""
    vk, r = 0.6, 0.25
    p = ref.replace(damper_knee_velocity=vk, damper_blowoff_ratio=r)
    res = tm.simulate(p, tm.hill(), 25 / 3.6, t_end=1.5, model="unilateral")
    assert res.damper_limit_hits[0][[0, 4]].min() > 0
    D = np.asarray(p.D)
    for i in (1, 5):
        v = (res[f"y_w{i}_dot"][0] - res["y_o_dot"][0] - p.L[i - 1] * res["theta_dot"][0])
        want = np.where(np.abs(v) <= vk, D[i - 1] * v,
                        np.sign(v) * (D[i - 1] * vk + r * D[i - 1] * (np.abs(v) - vk)))
        scale = D[i - 1] * np.abs(v).max()
        assert np.abs(v).max() > 2 * vk                       # well beyond the knee
        np.testing.assert_allclose(res[f"F_damper_{i}"][0], want, rtol=0, atol=1e-9 * scale)
    lin = tm.simulate(ref, tm.hill(), 25 / 3.6, t_end=1.5, model="unilateral")
    # a limited damper passes less force: the peak hull acceleration falls
    assert np.abs(res["y_o_ddot"][0]).max() < np.abs(lin["y_o_ddot"][0]).max()


def test_a_stiff_rebound_stop_bounds_the_extension(ref):
    """Issue 20: with a rebound stop the compression d_i stays above -s_r - F/k_r (the stop's
    own deflection under its largest force F), where without one it falls far below -s_r."""
    s_r, k_r = 0.05, 5e7
    p = ref.replace(rebound_travel=s_r, rebound_stiffness=k_r)
    free = tm.simulate(ref, tm.hill(), 40 / 3.6, t_end=2.0, model="unilateral")
    res = tm.simulate(p, tm.hill(), 40 / 3.6, t_end=2.0, model="unilateral")
    d_free = np.min([free[f"defl_{i}"][0].min() for i in range(1, 6)])
    assert d_free < -2 * s_r
    F = np.abs(np.stack([res[f"F_rebound_{i}"][0] for i in range(1, 6)]))
    d = np.min([res[f"defl_{i}"][0].min() for i in range(1, 6)])
    assert res.rebound_stop_hits[0].sum() > 0 and F.max() > 0
    assert -s_r - F.max() / k_r - 1e-9 <= d < -s_r
    # the stop's force is k_r (d + s_r) where engaged and zero elsewhere (sign: pulls down)
    for i in range(1, 6):
        di = res[f"defl_{i}"][0]
        want = np.where(di < -s_r, k_r * (di + s_r), 0.0)
        np.testing.assert_allclose(res[f"F_rebound_{i}"][0], want, rtol=0, atol=1e-6 * k_r * 1e-3)


@pytest.mark.parametrize("speed_kmh", [48.0, 68.0, 76.0, 80.0])
def test_damper_limits_do_not_chatter_on_round_off(ref, speed_kmh):
    """At these speeds a damper velocity meets its knee where the stops' threshold (1e-13)
    let round-off of the propagated rates switch the limit on and off without end (found by a
    sweep of 2-80 km/h); the damper limits' own threshold (1e-10 m/s) resolves each crossing
    once."""
    p = ref.replace(damper_knee_velocity=1.0, damper_blowoff_ratio=0.2, rebound_travel=0.12,
                    rebound_stiffness=2e6)
    r = tm.simulate(p, tm.hill(), speed_kmh / 3.6, model="unilateral")
    kinds = r.switches[0][:, 2]
    assert ((kinds == 3) | (kinds == 4)).sum() == 2 * r.damper_limit_hits[0].sum() or \
        ((kinds == 3) | (kinds == 4)).sum() == 2 * r.damper_limit_hits[0].sum() - 1

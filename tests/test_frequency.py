"""Frequency domain: station responses, wheel-base filtering, spectral route, modes.

Independent methods: a direct complex solve of (jwI - A) x = B (against the modal evaluation),
the exact time-domain solver (harmonic steady state; random-profile RMS), static equilibrium
(the zero-frequency limit) and a separate quadrature over spatial frequency.
"""
import math

import numpy as np
import pytest

from trackmodel import comfort, frequency as fr, roughness as ro
from trackmodel.censored import above
from trackmodel.inputs import RoadProfile
from trackmodel.model import OUTPUT_NAMES, state_space
from trackmodel.params import reference_params
from trackmodel.solver import simulate

P = reference_params()


def test_station_responses_match_a_direct_complex_solve():
    f = np.array([0.0, 0.3, 1.2, 7.0, 29.7, 80.0])
    outs = ("y_o", "y_o_ddot", "theta_ddot", "P_dyn_3")
    H = fr.station_responses(P, f, outs)[0]
    ss = state_space(P)
    rows = [OUTPUT_NAMES.index(o) for o in outs]
    for j, fj in enumerate(f):
        s = 2j * np.pi * fj
        X = np.linalg.solve(s * np.eye(14) - ss.A, ss.B)
        Y = ss.C[rows] @ X + ss.D[rows]
        ref = Y[:, 0::2] + s * Y[:, 1::2]             # height + rate (j w a) channels
        np.testing.assert_allclose(H[:, :, j], ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


def test_zero_frequency_limit_is_the_static_solution():
    # a constant road height h under all stations displaces every body by h (issue 2's
    # invariant): the station responses of y_o sum to 1 at f = 0, accelerations to 0
    H = fr.station_responses(P, [0.0], ("y_o", "theta", "y_o_ddot"))[0, :, :, 0]
    assert H[0].sum().real == pytest.approx(1.0, abs=1e-12)
    assert abs(H[1].sum()) < 1e-12 and abs(H[2].sum()) < 1e-9


def test_transmissibility_at_very_high_speed_is_the_in_phase_sum():
    f = np.geomspace(0.1, 50, 30)
    Hs = fr.station_responses(P, f)[0, 0].sum(axis=0)
    Ht = fr.transmissibility(P, f, 1e9)[0, 0]
    np.testing.assert_allclose(Ht, Hs, rtol=1e-6)


@pytest.mark.parametrize("V,n", [(5.0, 0.4), (12.0, 0.15), (20.0, 1.1)])
def test_transmissibility_predicts_the_steady_state_of_the_time_solver(V, n):
    # a harmonic road z = A sin(2 pi n x), sampled 400 points per wavelength (the polyline
    # loses (pi/400)^2/6 ~ 1e-5 of the amplitude), simulated by the exact solver; after the
    # transient the hull acceleration is a sine of amplitude |H(j 2 pi V n; V)| A
    A, lam = 0.01, 1.0 / n
    f = V * n
    t_end = 8.0 + 10 / f                                  # transients gone (slowest ~0.3 s)
    n_lam = int(math.ceil((V * t_end + 3.0) / lam))
    x = np.linspace(0, n_lam * lam, n_lam * 400 + 1)
    road = RoadProfile(x, A * np.sin(2 * np.pi * n * x))
    resp = simulate(P, road, V, t_end=t_end, dt=1e-3, outputs=["y_o_ddot"])
    t = resp.t
    keep = t > t_end - 10 / f - 1e-9                      # the last 10 periods
    a = resp["y_o_ddot"][0, keep]
    M = np.stack([np.sin(2 * np.pi * f * t[keep]), np.cos(2 * np.pi * f * t[keep])], axis=1)
    coef, *_ = np.linalg.lstsq(M, a, rcond=None)
    amp = math.hypot(*coef)
    H = abs(fr.transmissibility(P, [f], V)[0, 0, 0])
    assert amp == pytest.approx(H * A, rel=2e-3)


def test_driver_position_transmissibility_is_rigid_body_kinematics():
    f = np.geomspace(0.2, 40, 25)
    H0 = fr.transmissibility(P, f, 8.0)
    Hth = fr.transmissibility(P, f, 8.0, output="theta_ddot")
    Hd = fr.transmissibility(P, f, 8.0, x_d=1.5)
    np.testing.assert_allclose(Hd, H0 + 1.5 * Hth, rtol=0, atol=1e-12 * np.abs(Hd).max())


@pytest.mark.parametrize("V", [5.0, 20.0])
def test_spectral_route_matches_the_time_domain_on_a_random_profile(V):
    # Independent route: the exact time response to a synthesised ISO 8608 class D profile.
    # The profile is periodic (period V T) and laid twice; the first period lets the transient
    # die out and the metrics are averaged over exactly the second one, where the mean square
    # is the spectral sum over the harmonics with no cross terms.  What is left: the polyline
    # between the 1 cm samples (power loss <= (pi n dx)^2/3 ~ 0.3 % at n = 2.83, less on
    # average) and the quadrature of the spectral integral; we allow 0.5 %.
    T = 20.0
    prof = ro.iso8608_profile("D", length=V * T, dx=0.01, seed=5, repeat=2)
    td = fr.time_domain_ride(P, prof, V, t_settle=T, t_measure=T, dt=1e-3)
    for w, key in ((None, "rms"), ("Wk", "Wk"), ("Wd", "Wd"), ("absorbed", "absorbed")):
        sp = fr.spectral_ride(P, V, "D", weighting=w)[0, 0]
        assert td[key][0] == pytest.approx(sp, rel=5e-3), w


def test_spectral_quadrature_against_a_separate_spatial_frequency_quadrature():
    # separate method: trapezoid over a fine spatial-frequency grid, H evaluated at f = V n
    V = 9.0
    n = np.geomspace(0.011, 2.83, 20001)
    Hn = fr.transmissibility(P, V * n, V)[0, 0]
    Sa = np.abs(Hn) ** 2 * ro.road_psd(n, "E")                 # (m/s^2)^2 per cycle/m
    ms = np.trapezoid(Sa * comfort.weighting_gain("Wk", V * n) ** 2, n)
    pa = np.trapezoid(Sa * comfort.absorbed_power_gain(V * n), n)
    assert fr.spectral_ride(P, V, "E", "Wk")[0, 0] == pytest.approx(math.sqrt(ms), rel=1e-3)
    assert fr.spectral_ride(P, V, "E", "absorbed")[0, 0] == pytest.approx(pa, rel=1e-3)


def test_spectral_metrics_scale_with_the_class():
    # linear model: mean squares scale with Gd(n0); one class up = x4 in power
    pc = fr.spectral_ride(P, [4.0, 12.0], "C", "absorbed")
    pd_ = fr.spectral_ride(P, [4.0, 12.0], "D", "absorbed")
    np.testing.assert_allclose(pd_, 4 * pc, rtol=1e-12)


def test_ride_limited_speed_is_a_root_of_the_absorbed_power():
    r = fr.ride_limited_speed([P, P.replace(D=[5e3, 0, 0, 0, 5e3])], "D")
    assert np.all(r.found) and np.all(r.below_at_v_min)
    for i, p in enumerate([P, P.replace(D=[5e3, 0, 0, 0, 5e3])]):
        v = r.speed_mps[i]
        assert fr.spectral_ride(p, v, "D")[0, 0] == pytest.approx(6.0, rel=1e-3)
        sweep = np.geomspace(1 / 3.6, v, 50)[:-1]
        assert np.all(fr.spectral_ride(p, sweep, "D")[0] < 6.0)
    # a smooth road is never limited below 150 km/h
    assert fr.ride_limited_speed(P, "A").outcome() == above(fr.MAX_SPEED_MPS)


def test_hat_weights_integrate_linear_functions_exactly():
    x = np.linspace(0.0, 1.0, 11)
    W = fr._hat_weights(x, np.array([0.13, 0.0]), np.array([0.77, 1.0]))
    g = 3 * x + 2
    exact = [1.5 * (0.77 ** 2 - 0.13 ** 2) + 2 * 0.64, 1.5 + 2]
    np.testing.assert_allclose(W @ g, exact, rtol=1e-12)


def test_modes_labels_and_drawing():
    m = fr.modes(P)
    # two hull modes first; then wheel hop (the damped stations 1 and 5 are overdamped in the
    # reference set: zeta = (D + D_w) / (2 sqrt((k + K_w) M_w)) ~ 0.97 ... > 1 with coupling)
    assert m["label"][:2] in (["bounce", "pitch"], ["pitch", "bounce"])
    assert len(m["label"]) >= 3 and set(m["label"][2:]) == {"wheel hop"}
    assert m["real_eigenvalues"].size == 2 * (7 - len(m["label"]))
    np.testing.assert_allclose(m["energy"].sum(axis=0), 1.0)
    d = fr.mode_shape_on_vehicle(P, 0, scale=0.3)
    assert max(np.abs(d["hull_y"]).max(), np.abs(d["wheel_y"]).max()) == pytest.approx(0.3)
    # rigid hull: the attachment points lie on the hull line
    slope = (d["hull_y"][0] - d["hull_y"][1]) / (d["hull_x"][0] - d["hull_x"][1])
    np.testing.assert_allclose(d["attach_y"], d["hull_y"][1] + slope * (d["wheel_x"] - d["hull_x"][1]),
                               atol=1e-12)


@pytest.mark.parametrize("call,match", [
    (lambda: fr.station_responses(P, [-1.0]), "f:"),
    (lambda: fr.station_responses(P, [1.0], ("nope",)), "outputs"),
    (lambda: fr.transmissibility(P, [1.0], 0.0), "speed_mps"),
    (lambda: fr.spectral_ride(P, 5.0, "Q"), "road_class"),
    (lambda: fr.spectral_ride(P, 5.0, "C", weighting="Wq"), "weighting"),
    (lambda: fr.ride_limited_speed(P, "C", limit_w=-1.0), "limit_w"),
    (lambda: fr.mode_shape_on_vehicle(P, 99), "mode"),
    (lambda: fr.time_domain_ride(P, ro.iso8608_profile("C", 50.0), 5.0, t_measure=0.0), "t_measure"),
])
def test_bad_input_raises_value_error_naming_the_parameter(call, match):
    with pytest.raises(ValueError, match=match):
        call()

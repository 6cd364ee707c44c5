"""The exact batched solver against an independent tight-tolerance integration, and physics."""
import numpy as np
import pytest

import trackmodel as tm
from conftest import ivp_response

OUT = list(tm.OUTPUT_NAMES)


@pytest.mark.parametrize("kmh", [3.0, 17.0, 40.0, 97.0])
def test_hill_matches_solve_ivp(ref, kmh):
    road = tm.hill()
    v = kmh / 3.6
    r = tm.simulate(ref, road, v, t_end=2.5, dt=1e-3)
    y_ref = ivp_response(ref, road.at_speed(v, ref.L), r.t)
    y = r.y[0]
    scale = np.abs(y_ref).max(axis=0) + 1e-30
    err = (np.abs(y - y_ref) / scale).max(axis=0)
    assert err.max() < 1e-7, dict(zip(OUT, err))


def test_terrain_matches_solve_ivp(ref):
    road = tm.reference_terrain(spacing=0.05)
    v = 25 / 3.6
    r = tm.simulate(ref, road, v, t_end=3.0, dt=2e-3)
    y_ref = ivp_response(ref, road.at_speed(v, ref.L), r.t)
    k = OUT.index("y_o_ddot")
    err = np.abs(r.y[0, :, k] - y_ref[:, k]).max() / np.abs(y_ref[:, k]).max()
    assert err < 1e-7


def test_batch_equals_single_runs(ref):
    road = tm.hill()
    V = np.array([5.0, 12.0, 33.0]) / 3.6
    soft = ref.replace(k=[80e3] * 5)
    rb = tm.simulate([ref, soft, ref], road, V, t_end=3)
    for c, (p, v) in enumerate(zip([ref, soft, ref], V)):
        r1 = tm.simulate(p, road, v, t_end=3)
        assert np.allclose(rb.y[c], r1.y[0], rtol=0, atol=1e-9 * np.abs(r1.y[0]).max())


@pytest.mark.parametrize("kmh", [1.0, 8.0, 24.0, 40.0, 63.0, 100.0])
def test_exact_peak_within_0p1_percent(ref, kmh):
    # Independent reference: solve_ivp sampled every 20 us around the peak.
    road = tm.hill()
    v = kmh / 3.6
    r = tm.simulate(ref, road, v, dt=1e-3, t_end=None)
    e = r.extrema("y_o_ddot")
    tpk = e["t_max"][0]
    t_fine = np.arange(max(0.0, tpk - 0.004), tpk + 0.004, 2e-5)
    # integrate from 0 to the window with the reference method
    t_all = np.concatenate([np.arange(0.0, t_fine[0], 1e-3), t_fine])
    y = ivp_response(ref, road.at_speed(v, ref.L), t_all)[:, OUT.index("y_o_ddot")]
    assert e["max"][0] == pytest.approx(y.max(), rel=1e-3)
    assert e["max"][0] >= y.max() * (1 - 1e-9)   # never below a sampled value


def test_linear_in_bump_height(ref):
    v = 20 / 3.6
    r1 = tm.simulate(ref, tm.hill(h=0.15), v, t_end=3)
    r2 = tm.simulate(ref, tm.hill(h=0.05), v, t_end=3)
    y1, y2 = r1.y[0, :, :OUT.index("P_tot_1")], r2.y[0, :, :OUT.index("P_tot_1")]
    assert np.allclose(y1, 3 * y2, rtol=0, atol=1e-10 * np.abs(y1).max())


def test_station_i_sees_station_1_delayed(ref):
    # V = 5 m/s: the 0.6 m station spacing is exactly 120 steps of 1 ms.
    road = tm.hill()
    r = tm.simulate(ref, road, 5.0, t_end=2.0, dt=1e-3)
    u = r.u[0]
    a1 = u[:, 0]
    for i in range(1, 5):
        lag = int(round((ref.L[0] - ref.L[i]) / 5.0 / 1e-3))
        assert np.allclose(u[lag:, 2 * i], a1[:-lag], atol=1e-12)
        assert np.all(u[:lag, 2 * i] == 0)


def test_constant_height_step_settles_at_h(ref):
    h = 0.02
    r = tm.simulate(ref, tm.step_input(h), t_end=8)
    for name in ("y_o", "y_w1", "y_w3", "y_w5"):
        assert r[name][0, -1] == pytest.approx(h, rel=1e-6)
    assert abs(r["theta"][0, -1]) < 1e-9


def test_symmetric_vehicle_on_symmetric_input_does_not_pitch(ref):
    sym = ref.replace(D=[20e3, 0, 0, 0, 20e3], L=[1.2, 0.6, 0.0, -0.6, -1.2])
    r = tm.simulate(sym, tm.step_input(0.1), t_end=3)
    assert np.abs(r["theta"]).max() < 1e-12
    assert np.abs(r["y_o"]).max() > 0.05


def test_step_rate_impulse(ref):
    # The physical step has a Dirac rate: each wheel jumps to velocity D_w h / M_w at t = 0+.
    h = 0.01
    r = tm.simulate(ref, tm.step_input(h), t_end=0.01, dt=1e-4, outputs=None)
    x0_expected = ref.D_w[0] * h / ref.M_w[0]
    tm.state_space(ref)
    # the wheel velocity is not an output: reconstruct from the wheel displacement slope
    yw = r["y_w1"][0]
    assert (yw[1] - yw[0]) / 1e-4 == pytest.approx(x0_expected, rel=0.05)
    r2 = tm.simulate(ref, tm.step_input(h, rate_impulse=False), t_end=0.01, dt=1e-4)
    assert abs((r2["y_w1"][0][1] - r2["y_w1"][0][0]) / 1e-4) < 0.2 * x0_expected


def test_free_response_decays_from_initial_state(ref):
    x0 = tm.initial_state(y_o=0.1)
    r = tm.simulate(ref, None, x0=x0, t_end=6)
    y = r["y_o"][0]
    assert y[0] == pytest.approx(0.1)
    assert abs(y[-1]) < 1e-3 * 0.1
    y_ref = ivp_response(ref, tm.StationInputs(tuple(np.array([0.0]) for _ in range(5)),
                                               tuple(np.array([0.0]) for _ in range(5))),
                         r.t, x0=x0)[:, OUT.index("y_o")]
    assert np.abs(y - y_ref).max() < 1e-9


def test_zoh_converges_to_exact_as_dt_shrinks(ref):
    road, v = tm.hill(), 25 / 3.6
    ex = tm.simulate(ref, road, v, t_end=2, dt=1e-4, outputs=["y_o_ddot"]).extrema("y_o_ddot")
    errs = []
    for dt in (2e-3, 5e-4):
        z = tm.simulate(ref, road, v, t_end=2, dt=dt, method="zoh", outputs=["y_o_ddot"])
        errs.append(abs(z["y_o_ddot"].max() - ex["max"][0]))
    assert errs[1] < errs[0]


def test_undamped_set_is_rejected_as_not_asymptotically_stable(ref):
    # With no damping anywhere the modes sit on the imaginary axis (energy is conserved), so
    # the set is not asymptotically stable and the solver must refuse it with a clear message.
    undamped = ref.replace(D=[0.0] * 5, D_w=[0.0] * 5)
    lam = np.linalg.eigvals(tm.state_space(undamped).A)
    assert np.abs(lam.real).max() < 1e-6 * np.abs(lam).max()
    with pytest.raises(tm.SolverError, match="not asymptotically stable"):
        tm.simulate(undamped, tm.hill(), 5.0)


def test_bad_solver_arguments(ref):
    with pytest.raises(tm.SolverError, match="dt"):
        tm.simulate(ref, None, dt=0.0)
    with pytest.raises(tm.InputError, match="speed"):
        tm.simulate(ref, tm.hill(), -1.0)
    with pytest.raises(tm.SolverError, match="method"):
        tm.simulate(ref, None, method="rk4")


def test_hill_geometry_alternatives():
    pub = tm.hill()
    sym = tm.hill(beta_deg=45)
    assert pub.meta["x3"] == 0.375 and pub.meta["beta_deg"] == pytest.approx(21.80, abs=0.01)
    assert sym.meta["x3"] == pytest.approx(0.15)
    with pytest.raises(tm.InputError):
        tm.hill(x3=0.2, beta_deg=30)

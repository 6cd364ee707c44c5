"""The linear model's time loop (the compiled kernel, its only implementation) against
independent references.

Expected values come from methods that share no code with the kernel: ``solve_ivp`` (DOP853,
rtol 1e-10, broken at every input corner: ``tests/conftest.py``), ``scipy.signal.lsim`` (a
zero-order hold, and a first-order hold where every corner is on the grid), the matrix
exponential of ``A``, closed forms of a single degree of freedom (its step response and its
energy balance) and the static gain ``-C A^-1 B``.  Where a property of the kernel itself is
tested (a case's numbers do not depend on its chunk; states rebuilt from checkpoints equal the
states it keeps), the comparison is bit for bit and the reference is the same kernel run
another way, never a second implementation.
"""
import math
from types import SimpleNamespace

import numpy as np
import pytest
from scipy import linalg, signal

import trackmodel as tm
from conftest import ivp_response
from trackmodel import _exact
from trackmodel.inputs import StationInputs
from trackmodel.model import OUTPUT_NAMES
from trackmodel.solver import _stream, simulate_ss
from trackmodel.timeresp import Reduction

IVP_RTOL = 1e-7        # kernel vs solve_ivp, relative to each output's largest value
T_TOL = 2e-8           # the zoom's resolution [s]: its last bracket is 2 dt / 12^5


def _close_ivp(y, y_ref, rtol=IVP_RTOL):
    scale = np.abs(y_ref).max(axis=0) + 1e-30
    err = (np.abs(y - y_ref) / scale).max(axis=0)
    assert err.max() < rtol, err


def _ivp(p, road, v, t, names, x0=None):
    inputs = road.at_speed(v, p.L) if isinstance(road, tm.RoadProfile) else road
    return ivp_response(p, inputs, t, x0=x0)[:, [OUTPUT_NAMES.index(n) for n in names]]


def _ramp(h=0.05):
    # a steep ramp up by h under every station, 10 ms later at each (solve_ivp in conftest
    # integrates piecewise-linear inputs; a jump's rate impulse is tested in closed form below)
    return StationInputs(tuple(np.array([0.2, 0.23]) + 0.01 * i for i in range(5)),
                         tuple(np.array([0.0, h]) for _ in range(5)), name="ramp")


@pytest.fixture(scope="module")
def soft(ref):
    return ref.replace(k=[80e3] * 5, D=[30e3, 0, 0, 0, 30e3])


def test_batch_full_response_matches_solve_ivp(ref, soft):
    # a batch of two parameter sets (case-wise gains) at four speeds on the hill, and the
    # shared-parameter layout on the terrain: every case against its own integration
    V = np.array([3.0, 17.0, 40.0, 97.0]) / 3.6
    plist = [ref, soft, ref, soft]
    r = tm.simulate(plist, tm.hill(), V, t_end=2.0)
    for c, (p, v) in enumerate(zip(plist, V)):
        _close_ivp(r.y[c], _ivp(p, tm.hill(), v, r.t, OUTPUT_NAMES))
    road = tm.reference_terrain(spacing=0.05)
    V = np.array([20.0, 60.0]) / 3.6
    r = tm.simulate(ref, road, V, t_end=1.5, dt=2e-3, outputs=["y_o_ddot", "theta", "P_dyn_3"])
    for c, v in enumerate(V):
        _close_ivp(r.y[c], _ivp(ref, road, v, r.t, r.output_names))


def test_road_terms_every_layout(ref, soft):
    # the kernel carries the road terms (G_A h + G_R s, and the offset) between knot events as
    # value + rate * (t - t_event): a road per case with case-wise gains (the hill), shared
    # station inputs with case-wise gains, shared inputs with shared gains, and outputs with
    # large road terms (the track forces, a direct feed-through)
    outs = ["y_o_ddot", "P_dyn_1", "P_tot_3", "defl_5"]
    step = _ramp()
    for plist, road, V in (([ref, soft, ref], tm.hill(), np.array([4.0, 19.0, 55.0]) / 3.6),
                           ([ref, soft, soft], step, None),
                           ([ref], step, None)):
        r = tm.simulate(plist, road, V, t_end=1.5, outputs=outs)
        for c, p in enumerate(plist):
            _close_ivp(r.y[c], _ivp(p, road, None if V is None else V[c], r.t, outs))


def test_initial_condition_is_the_matrix_exponential(ref):
    # the free response x(t) = e^{A t} x0, through C (and the offset)
    x0 = tm.initial_state(y_o=0.1, theta=0.02)
    r = tm.simulate(ref, None, t_end=3.0, x0=x0)
    ss = tm.state_space(ref)
    for j in (0, 1, 7, 150, 999, 2500, r.t.size - 1):
        y = ss.C @ (linalg.expm(ss.A * r.t[j]) @ x0) + ss.y_offset
        scale = np.abs(r.y[0]).max(axis=0) + 1e-30
        assert (np.abs(r.y[0, j] - y) / scale).max() < 1e-10, j


def test_initial_condition_with_a_step(ref):
    x0 = tm.initial_state(y_o=0.1, theta=0.02)
    step = _ramp()
    r = tm.simulate(ref, step, t_end=2.0, x0=x0)
    _close_ivp(r.y[0], _ivp(ref, step, None, r.t, OUTPUT_NAMES, x0=x0))


def test_static_deflection_under_a_step(ref, soft):
    # long after a step of the road the model rests at the static gain -C A^-1 B u
    h = 0.05
    r = tm.simulate([ref, soft], tm.step_input(h, rate_impulse=False), t_end=40.0, dt=2e-3)
    u = np.zeros(10)
    u[0::2] = h
    for c, p in enumerate((ref, soft)):
        ss = tm.state_space(p)
        y_static = -ss.C @ np.linalg.solve(ss.A, ss.B @ u) + ss.D @ u + ss.y_offset
        # round-off of each output's transient (an output that stays ~0, theta of this
        # symmetric set, against an absolute 1e-12 in its SI unit)
        tol = 1e-9 * np.abs(r.y[c]).max(axis=0) + 1e-12
        assert np.all(np.abs(r.y[c, -1] - y_static) <= tol)


def _sdof(m=2.0, k=800.0, c=8.0):
    # a mass on a spring and damper over station 1: x'' = (k (h - x) + c (h' - x')) / m
    A = np.array([[0.0, 1.0], [-k / m, -c / m]])
    B = np.zeros((2, 10))
    B[1, 0], B[1, 1] = k / m, c / m
    return SimpleNamespace(A=A, B=B, C=np.eye(2), D=np.zeros((2, 10)),
                           output_names=("x", "v")), m, k, c


def test_single_dof_step_response_closed_form():
    # a step h of the base with its rate impulse: x'' + 2 z w x' + w^2 x = w^2 h + 2 z w h delta
    sys, m, k, c = _sdof()
    h = 0.03
    r = simulate_ss(sys, tm.step_input(h, t_step=0.0), t_end=3.0, dt=1e-3)
    w = math.sqrt(k / m)
    z = c / (2 * math.sqrt(k * m))
    wd = w * math.sqrt(1 - z * z)
    t = r.t
    e = np.exp(-z * w * t)
    x = h * (1 - e * (np.cos(wd * t) + z * w / wd * np.sin(wd * t))) \
        + 2 * z * w * h / wd * e * np.sin(wd * t)
    assert np.abs(r["x"][0] - x).max() < 1e-12 * h * 1e3
    # the exact maximum (overshoot) between grid points: at the first zero of the velocity
    ext = r.extrema("x")
    tp = np.linspace(0, 0.3, 300001)
    ep = np.exp(-z * w * tp)
    xp = h * (1 - ep * (np.cos(wd * tp) + z * w / wd * np.sin(wd * tp))) \
        + 2 * z * w * h / wd * ep * np.sin(wd * tp)
    assert ext["max"][0] == pytest.approx(xp.max(), rel=1e-9)
    assert ext["t_max"][0] == pytest.approx(tp[np.argmax(xp)], abs=2e-6)


def test_single_dof_energy_decay():
    # free response: E = (m v^2 + k x^2) / 2 falls by the energy the damper takes, int c v^2 dt
    sys, m, k, c = _sdof()
    r = simulate_ss(sys, None, t_end=2.0, dt=1e-4, x0=np.array([0.02, 0.0]))
    x, v = r["x"][0], r["v"][0]
    E = 0.5 * (m * v * v + k * x * x)
    assert np.all(np.diff(E) <= 1e-15 * E[0])
    diss = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] ** 2 + v[:-1] ** 2) * np.diff(r.t))]) * c
    assert np.abs(E[0] - E - diss).max() < 1e-6 * E[0]     # trapezoid error, O(dt^2)


def test_zoh_is_lsim_with_a_zero_order_hold(ref, soft):
    # method='zoh' holds the sampled inputs (heights and right slopes) over each step: exactly
    # scipy.signal.lsim(interp=False) on those samples
    V = np.array([25.0, 60.0]) / 3.6
    outs = ["y_o_ddot", "theta", "P_dyn_2", "defl_1"]
    r = tm.simulate([ref, soft], tm.hill(), V, t_end=1.5, method="zoh", outputs=outs)
    rows = [OUTPUT_NAMES.index(n) for n in outs]
    for c, p in enumerate((ref, soft)):
        ss = tm.state_space(p)
        _, y, _ = signal.lsim((ss.A, ss.B, ss.C[rows], ss.D[rows]), r.u[c], r.t, interp=False)
        _close_ivp(r.y[c], y + ss.y_offset[rows], rtol=1e-9)


def test_exact_is_lsim_with_a_first_order_hold_for_corners_on_the_grid(ref):
    # heights piecewise linear with every knot on the grid and no rate input: the exact
    # method is the first-order hold of lsim(interp=True)
    dt = 1e-3
    tk = np.array([0.0, 0.1, 0.25, 0.3, 0.6])
    zk = np.array([0.0, 0.04, 0.01, 0.05, 0.0])
    inp = StationInputs(tuple(tk + 0.02 * i for i in range(5)), tuple(zk for _ in range(5)),
                        include_rate=False)
    r = tm.simulate(ref, inp, t_end=1.5, dt=dt)
    ss = tm.state_space(ref)
    _, y, _ = signal.lsim((ss.A, ss.B, ss.C, ss.D), r.u[0], r.t, interp=True)
    _close_ivp(r.y[0], y + ss.y_offset, rtol=1e-9)


def test_streaming_reduction_matches_solve_ivp(ref, soft):
    # the streaming run (candidates tracked in the kernel, states rebuilt from checkpoints):
    # grid minima and RMS against the integration at the grid points, exact maxima against it
    # sampled finely around the peak
    V = np.array([8.0, 30.0, 70.0]) / 3.6
    plist = [ref, soft, ref]
    red = Reduction(extrema=("y_o_ddot",), minima=("P_tot_1",), rms=("y_o_ddot",))
    out = _stream(plist, tm.hill(), V, red, t_end=2.5, chunk=2)
    for c, (p, v) in enumerate(zip(plist, V)):
        t = 1e-3 * np.arange(2501)
        y = _ivp(p, tm.hill(), v, t, ["y_o_ddot", "P_tot_1"])
        assert out["rms"]["y_o_ddot"][c] == pytest.approx(np.sqrt(np.mean(y[:, 0] ** 2)), rel=1e-7)
        assert out["extrema"]["P_tot_1"]["min"][c] == pytest.approx(y[:, 1].min(), rel=1e-7)
        tpk = out["extrema"]["y_o_ddot"]["t_max"][c]
        t_fine = np.arange(max(0.0, tpk - 0.003), tpk + 0.003, 2e-5)
        t_all = np.concatenate([np.arange(0.0, t_fine[0], 1e-3), t_fine])
        yf = _ivp(p, tm.hill(), v, t_all, ["y_o_ddot"])[:, 0]
        assert out["extrema"]["y_o_ddot"]["max"][c] == pytest.approx(yf.max(), rel=1e-4)
        assert out["extrema"]["y_o_ddot"]["max"][c] >= yf.max() * (1 - 1e-9)


def test_case_independent_of_its_chunk(ref, soft):
    # each case gets the same numbers, bit for bit, whatever other cases share its chunk (the
    # dask runs rely on it): a road slot is refreshed at its own events only, whichever of the
    # kernel's two refresh loops runs (it depends on how many cases have events in a step)
    plist = [ref, soft, soft, ref, soft, ref]
    V = np.array([5.0, 12.0, 30.0, 47.0, 66.0, 90.0]) / 3.6
    for road, dt in ((tm.hill(), 1e-3), (tm.reference_terrain(spacing=0.05), 2e-3)):
        batch = tm.simulate(plist, road, V, t_end=1.5, dt=dt, outputs=["y_o_ddot", "P_dyn_2"])
        for c in range(len(plist)):
            one = tm.simulate(plist[c], road, V[c], t_end=1.5, dt=dt,
                              outputs=["y_o_ddot", "P_dyn_2"])
            assert np.array_equal(one.y[0], batch.y[c]), (road.name, c)


def test_response_inputs_are_the_roads(ref):
    # Response.u, evaluated from the knots: the road's own values under each station
    V = np.array([10.0, 30.0]) / 3.6
    r = tm.simulate(ref, tm.hill(), V, t_end=2.0)
    for c, v in enumerate(V):
        a, s = tm.hill().at_speed(v, ref.L).values(r.t)
        assert np.allclose(r.u[c, :, 0::2], a.T, rtol=0, atol=1e-15)
        assert np.allclose(r.u[c, :, 1::2], s.T, rtol=0, atol=1e-12)


def test_checkpoint_states_rebuilt(monkeypatch, ref, soft):
    # a full response keeps the modal states every CHECKPOINT_EVERY grid indices and rebuilds
    # the others with the kernel's own operations: bit for bit the states the kernel keeps
    # when told to keep every one
    V = np.array([5.0, 23.0, 61.0]) / 3.6
    plist = [ref, soft, ref]
    a = tm.simulate(plist, tm.hill(), V, t_end=2.0, chunk=2)
    K = _exact.CHECKPOINT_EVERY
    monkeypatch.setattr(_exact, "CHECKPOINT_EVERY", 1)
    b = tm.simulate(plist, tm.hill(), V, t_end=2.0, chunk=2)
    assert np.array_equal(a.y, b.y)
    n_t = a.t.size
    steps = np.array([0, 1, K - 1, K, K + 1, 3 * K + 17, n_t - 2, n_t - 1])
    cs = np.repeat(np.arange(3), steps.size)
    st = np.tile(steps, 3)
    qa, ha, sa = a._exact._stored_state(cs, st)
    qb, hb, sb = b._exact._stored_state(cs, st)
    assert np.array_equal(qa, qb)
    assert np.array_equal(ha, hb) and np.array_equal(sa, sb)


def test_streaming_equals_full_response(ref, soft):
    # the streaming reduction gives the extrema of the full response's extrema()
    V = np.linspace(5, 70, 9) / 3.6
    plist = [ref, soft, soft, ref, ref, soft, ref, soft, ref]
    full = tm.simulate(plist, tm.hill(), V, t_end=5.0, outputs=["y_o_ddot", "theta"])
    red = _stream(plist, tm.hill(), V, Reduction(extrema=("y_o_ddot", "theta")), t_end=5.0,
                  chunk=4)
    for nm in ("y_o_ddot", "theta"):
        for key, a in full.extrema(nm).items():
            b = red["extrema"][nm][key]
            if key.startswith("t_"):
                assert np.abs(a - b).max() < T_TOL, key
            else:
                assert np.abs(a - b).max() <= 1e-12 * np.abs(a).max(), key


def test_results_do_not_depend_on_the_chunk_size(ref):
    V = np.linspace(3, 80, 37) / 3.6
    red = Reduction(extrema=("y_o_ddot",), rms=("y_o_ddot",))
    a = tm.simulate(ref, tm.hill(), V, t_end=3.0, outputs=["y_o_ddot"])
    b = tm.simulate(ref, tm.hill(), V, t_end=3.0, outputs=["y_o_ddot"], chunk=8)
    assert np.array_equal(a.y, b.y)
    for key in ("max", "min"):
        assert np.array_equal(a.extrema("y_o_ddot")[key], b.extrema("y_o_ddot")[key])
    ra = _stream(ref, tm.hill(), V, red)
    rb = _stream(ref, tm.hill(), V, red, chunk=8)
    for key in ("max", "t_max", "min", "t_min"):
        assert np.array_equal(ra["extrema"]["y_o_ddot"][key], rb["extrema"]["y_o_ddot"][key])
    assert np.array_equal(ra["rms"]["y_o_ddot"], rb["rms"]["y_o_ddot"])


def test_spectral_ride_sum_against_the_phase_table(ref):
    # SpectralRide.evaluate with cases (the compiled sum) against the sum written out here:
    # sum_f W_f |sum_s H_s(f) e^{-j w_f d_s / v}|^2, with W_f read from a one-set evaluation
    # (the shared-delay route, a phase table per speed)
    from trackmodel.frequency import SpectralRide

    soft = ref.replace(k=[80e3] * 5)
    longer = ref.replace(L=[x * 1.1 for x in ref.L])
    V = np.array([3.0, 11.0, 29.0, 41.0])
    ev = SpectralRide([ref, soft, longer], "D", (1.0, 42.0))
    cases = np.array([0, 1, 2, 1])
    got = ev.evaluate(V, "absorbed", cases=cases)
    for c, (p, v) in enumerate(zip(cases, V)):
        one = SpectralRide([[ref, soft, longer][p]], "D", (1.0, 42.0))
        assert got[c] == pytest.approx(one.evaluate(np.array([v]), "absorbed")[0, 0],
                                       rel=1e-12)

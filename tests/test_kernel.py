"""The compiled kernel (numba) against the pure-numpy reference path of the solver.

Both paths do the same arithmetic in another order, so they agree to round-off: the expected
values here come from the numpy path (the reference, itself tested against solve_ivp in
tests/test_solver.py), the tolerance is 1e-12 of each output's scale.  Extremum times agree to
the resolution of the zoom (its last bracket is ``2 dt / 12^5``, 1.6e-8 s at dt = 2 ms: a smooth
peak is flat to round-off over several zoom points, so the point picked may differ).
"""
import numpy as np
import pytest

import trackmodel as tm
from trackmodel import _kernel
from trackmodel.solver import Reduction

numba = pytest.importorskip("numba")
RTOL = 1e-12
T_TOL = 2e-8


def _both(monkeypatch, fn):
    monkeypatch.setenv("TRACKMODEL_KERNEL", "numpy")
    assert _kernel.backend() == "numpy"
    ref = fn()
    monkeypatch.setenv("TRACKMODEL_KERNEL", "numba")
    assert _kernel.backend() == "numba"
    return ref, fn()


def _close_y(a, b):
    scale = np.abs(a).max(axis=(0, 1)) + 1e-300
    err = (np.abs(a - b).max(axis=(0, 1)) / scale).max()
    assert err < RTOL, err


def _close_ext(ea, eb):
    for key in ea:
        if key.startswith("t_"):
            assert np.abs(ea[key] - eb[key]).max() < T_TOL, key
        else:
            scale = np.abs(ea[key]).max()
            assert np.abs(ea[key] - eb[key]).max() <= RTOL * scale, key


def test_hill_batch_full_response_and_extrema(monkeypatch, ref):
    soft = ref.replace(k=[80e3] * 5)
    V = np.array([3.0, 17.0, 40.0, 97.0]) / 3.6

    def run():
        r = tm.simulate([ref, soft, ref, soft], tm.hill(), V, t_end=3.0)
        return r, r.extrema("y_o_ddot"), r.extrema("theta")

    (ra, *ea), (rb, *eb) = _both(monkeypatch, run)
    _close_y(ra.y, rb.y)
    for a, b in zip(ea, eb):
        _close_ext(a, b)


def test_terrain_shared_params(monkeypatch, ref):
    road = tm.reference_terrain(spacing=0.05)
    V = np.array([20.0, 35.0, 60.0]) / 3.6

    def run():
        r = tm.simulate(ref, road, V, t_end=2.0, dt=2e-3)
        return r, r.extrema("y_o_ddot")

    (ra, ea), (rb, eb) = _both(monkeypatch, run)
    _close_y(ra.y, rb.y)
    _close_ext(ea, eb)


def test_initial_condition_and_step(monkeypatch, ref):
    x0 = tm.initial_state(y_o=0.1, theta=0.02)

    def run():
        r1 = tm.simulate(ref, None, t_end=3.0, x0=x0)
        r2 = tm.simulate(ref, tm.step_input(0.05, t_step=0.2), t_end=2.0, x0=x0)
        return r1, r1.extrema("y_o"), r2, r2.extrema("y_o_ddot")

    a, b = _both(monkeypatch, run)
    _close_y(a[0].y, b[0].y)
    _close_ext(a[1], b[1])
    _close_y(a[2].y, b[2].y)
    _close_ext(a[3], b[3])


def test_road_terms_every_layout(monkeypatch, ref):
    # the kernel carries the road terms (G_A h + G_R s, and the offset) between knot events as
    # value + rate * (t - t_event); every layout of lanes and gains against the numpy path:
    # a road per case with case-wise gains (the hill: few events, slot by slot; the terrain:
    # knots at most steps, the vectorised refresh), shared station inputs with case-wise
    # gains, and shared inputs with shared gains; outputs with large road terms (the track
    # forces) and the blocks of a streaming run
    soft = ref.replace(k=[80e3] * 5, D=[30e3, 0, 0, 0, 30e3])
    outs = ["y_o_ddot", "P_dyn_1", "P_tot_3", "defl_5"]   # (not theta: 0 under the step)
    V = np.array([4.0, 19.0, 55.0]) / 3.6
    step = tm.step_input(0.05, t_step=0.2)

    def run():
        return (tm.simulate([ref, soft, ref], tm.hill(), V, t_end=3.0, outputs=outs),
                tm.simulate([ref, soft, soft], step, t_end=2.0, outputs=outs),
                tm.simulate(ref, step, t_end=2.0, outputs=outs),
                tm.simulate([soft, ref, soft], tm.reference_terrain(spacing=0.05), V * 3,
                            t_end=1.5, dt=2e-3, outputs=outs),
                tm.simulate([soft, ref, soft], tm.hill(), V, t_end=3.0, chunk=2,
                            reduce=Reduction(minima=("P_tot_1",), rms=("P_dyn_1",), block=41)))

    a, b = _both(monkeypatch, run)
    for ra, rb in zip(a[:4], b[:4]):
        assert ra.y.shape == rb.y.shape
        _close_y(ra.y, rb.y)
    ma, mb = a[4].extrema["P_tot_1"]["min"], b[4].extrema["P_tot_1"]["min"]
    assert np.abs(ma - mb).max() <= RTOL * np.abs(ma).max()
    assert np.abs(a[4].rms["P_dyn_1"] - b[4].rms["P_dyn_1"]).max() \
        <= RTOL * np.abs(a[4].rms["P_dyn_1"]).max()


def test_case_independent_of_its_chunk(monkeypatch, ref):
    # the compiled path gives each case the same numbers, bit for bit, whatever other cases
    # share its chunk (the dask runs rely on it): a road slot is refreshed at its own events
    # only, whichever of the kernel's two refresh loops runs (it depends on how many cases
    # have events in a step)
    monkeypatch.setenv("TRACKMODEL_KERNEL", "numba")
    soft = ref.replace(k=[80e3] * 5, D=[30e3, 0, 0, 0, 30e3])
    plist = [ref, soft, soft, ref, soft, ref]
    V = np.array([5.0, 12.0, 30.0, 47.0, 66.0, 90.0]) / 3.6
    for road, dt in ((tm.hill(), 1e-3), (tm.reference_terrain(spacing=0.05), 2e-3)):
        batch = tm.simulate(plist, road, V, t_end=1.5, dt=dt, outputs=["y_o_ddot", "P_dyn_2"])
        for c in range(len(plist)):
            one = tm.simulate(plist[c], road, V[c], t_end=1.5, dt=dt,
                              outputs=["y_o_ddot", "P_dyn_2"])
            assert np.array_equal(one.y[0], batch.y[c]), (road.name, c)


def test_streaming_reduction(monkeypatch, ref):
    V = np.linspace(4, 80, 13) / 3.6
    red = Reduction(extrema=("y_o_ddot", "theta_ddot"), minima=("P_tot_1",), rms=("y_o_ddot",),
                    block=37)

    def run():
        return tm.simulate(ref, tm.hill(), V, reduce=red, chunk=5)

    a, b = _both(monkeypatch, run)
    for nm in a.extrema:
        _close_ext(a.extrema[nm], b.extrema[nm])
    for nm in a.rms:
        assert np.abs(a.rms[nm] - b.rms[nm]).max() <= RTOL * np.abs(a.rms[nm]).max()


def test_fallback_without_numba(monkeypatch, ref):
    # numba not importable: the numpy path runs, no error
    monkeypatch.setenv("TRACKMODEL_KERNEL", "auto")
    monkeypatch.setitem(_kernel._STATE, "recur", None)
    assert _kernel.backend() == "numpy"
    r = tm.simulate(ref, tm.hill(), 20 / 3.6, t_end=1.0)
    assert np.isfinite(r.y).all()


def test_spectral_ride_sum(monkeypatch, ref):
    # SpectralRide.evaluate with cases: the compiled sum against the numpy phase table
    from trackmodel.frequency import SpectralRide

    soft = ref.replace(k=[80e3] * 5)
    longer = ref.replace(L=[x * 1.1 for x in ref.L])
    V = np.array([3.0, 11.0, 29.0, 41.0])

    def run():
        ev = SpectralRide([ref, soft, longer], "D", (1.0, 42.0))
        return ev.evaluate(V, "absorbed", cases=np.array([0, 1, 2, 1]))

    a, b = _both(monkeypatch, run)
    assert np.abs(a - b).max() <= RTOL * np.abs(a).max()


def test_response_inputs(monkeypatch, ref):
    # Response.u: stored by the numpy path, evaluated from the knots by the compiled one
    V = np.array([10.0, 30.0]) / 3.6

    def run():
        return tm.simulate(ref, tm.hill(), V, t_end=2.0).u

    a, b = _both(monkeypatch, run)
    assert np.array_equal(a, b)


def test_fallback_when_numba_cannot_be_imported():
    # a fresh process in which `import numba` fails: the numpy path, no error, same numbers
    import os
    import subprocess
    import sys

    code = (
        "import sys; sys.modules['numba'] = None\n"
        "import numpy as np, trackmodel as tm\n"
        "from trackmodel import _kernel\n"
        "r = tm.simulate(tm.reference_params(), tm.hill(), np.linspace(5, 20, 30), t_end=4.0)\n"
        "print(_kernel.backend(), repr(float(np.abs(r['y_o_ddot']).max())))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={**os.environ, "TRACKMODEL_KERNEL": "numba"})
    assert out.returncode == 0, out.stderr
    backend, peak = out.stdout.split()
    assert backend == "numpy"
    ref = tm.simulate(tm.reference_params(), tm.hill(), np.linspace(5, 20, 30), t_end=4.0)
    assert abs(float(peak) - np.abs(ref["y_o_ddot"]).max()) <= RTOL * float(peak)


def test_checkpoint_states_rebuilt(monkeypatch, ref):
    # the compiled path keeps the modal states every CHECKPOINT_EVERY grid indices and rebuilds
    # the others on demand; they equal the states the numpy path stores at every index
    from trackmodel.solver import CHECKPOINT_EVERY as K

    soft = ref.replace(k=[80e3] * 5)
    V = np.array([5.0, 23.0, 61.0]) / 3.6

    def run():
        return tm.simulate([ref, soft, ref], tm.hill(), V, t_end=2.0, chunk=2)

    a, b = _both(monkeypatch, run)
    n_t = a.t.size
    steps = np.array([0, 1, K - 1, K, K + 1, 3 * K + 17, n_t - 2, n_t - 1])
    cs = np.repeat(np.arange(3), steps.size)
    st = np.tile(steps, 3)
    qa, ha, sa = a._stored_state(cs, st)
    qb, hb, sb = b._stored_state(cs, st)
    scale = np.abs(qa).max(axis=0) + 1e-300
    assert (np.abs(qa - qb) / scale).max() < RTOL
    assert np.array_equal(ha, hb) and np.array_equal(sa, sb)


def test_streaming_equals_full_response(monkeypatch, ref):
    # on the compiled path the streaming reduction (candidates tracked in the kernel, states
    # rebuilt from checkpoints) gives the extrema of the full response's extrema()
    soft = ref.replace(k=[80e3] * 5, D=[30e3, 0, 0, 0, 30e3])
    V = np.linspace(5, 70, 9) / 3.6
    plist = [ref, soft, soft, ref, ref, soft, ref, soft, ref]
    monkeypatch.setenv("TRACKMODEL_KERNEL", "numba")
    full = tm.simulate(plist, tm.hill(), V, t_end=5.0, outputs=["y_o_ddot", "theta"])
    red = tm.simulate(plist, tm.hill(), V, t_end=5.0, chunk=4,
                      reduce=Reduction(extrema=("y_o_ddot", "theta")))
    for nm in ("y_o_ddot", "theta"):
        _close_ext(full.extrema(nm), red.extrema[nm])


def test_results_do_not_depend_on_the_chunk_size(monkeypatch, ref):
    # auto decides once per simulate call, from the call's work: a small last chunk takes the
    # same path as the others (it used to take numpy on its own and differ by round-off)
    monkeypatch.setenv("TRACKMODEL_KERNEL", "auto")
    V = np.linspace(3, 80, 37) / 3.6
    n_t = 3001
    assert 37 * n_t >= _kernel.AUTO_MIN_WORK > 5 * n_t     # a last chunk of 5 is below
    red = Reduction(extrema=("y_o_ddot",), rms=("y_o_ddot",))
    a = tm.simulate(ref, tm.hill(), V, t_end=3.0, outputs=["y_o_ddot"])
    b = tm.simulate(ref, tm.hill(), V, t_end=3.0, outputs=["y_o_ddot"], chunk=8)
    assert np.array_equal(a.y, b.y)
    for key in ("max", "min"):
        assert np.array_equal(a.extrema("y_o_ddot")[key], b.extrema("y_o_ddot")[key])
    ra = tm.simulate(ref, tm.hill(), V, reduce=red)
    rb = tm.simulate(ref, tm.hill(), V, reduce=red, chunk=8)
    for key in ("max", "t_max", "min", "t_min"):
        assert np.array_equal(ra.extrema["y_o_ddot"][key], rb.extrema["y_o_ddot"][key])
    assert np.array_equal(ra.rms["y_o_ddot"], rb.rms["y_o_ddot"])


def test_unit_of_work_decides_once(monkeypatch):
    # auto: a unit of work large enough takes the compiled path for all its calls, however
    # small; a small unit stays on numpy for all, however large a call; outside, call by call
    monkeypatch.setenv("TRACKMODEL_KERNEL", "auto")
    small, large = 10, 10 * _kernel.AUTO_MIN_WORK
    assert _kernel.backend(small) == "numpy" and _kernel.backend(large) == "numba"
    with _kernel.unit_of_work(large):
        assert _kernel.backend(small) == "numba"
    with _kernel.unit_of_work(small):
        assert _kernel.backend(large) == "numpy"
    assert _kernel.backend(small) == "numpy"
    monkeypatch.setenv("TRACKMODEL_KERNEL", "numpy")
    with _kernel.unit_of_work(large):
        assert _kernel.backend(small) == "numpy"

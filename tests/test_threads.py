"""Threads of one solver call (``simulate(..., threads=N)``): the same numbers, bit for bit.

A large call on the compiled path is cut into chunks of cases run side by side; a case's
numbers do not depend on the other cases of its chunk (tests/test_kernel.py), so the expected
values here are those of the same call on one thread, compared with ``array_equal`` (an
invariant, not a tolerance).  The pieces run in a copy of the caller's context: the unit of
work that decides the compiled path travels with them.
"""
import numpy as np
import pytest

import trackmodel as tm
from trackmodel import _kernel, _tools, parallel
from trackmodel.solver import Reduction, SolverError
from trackmodel.solver import _split_cases as _split

pytest.importorskip("numba")

KEYS = ("max", "t_max", "min", "t_min")


def _cases(ref):
    soft = ref.replace(k=[80e3] * 5, D=[30e3, 0, 0, 0, 30e3])
    V = np.linspace(4, 90, 40) / 3.6
    return [ref if i % 3 else soft for i in range(V.size)], V


@pytest.mark.parametrize("road", ["hill", "terrain"])
def test_threads_do_not_change_a_bit(monkeypatch, ref, road):
    monkeypatch.setenv("TRACKMODEL_KERNEL", "auto")
    plist, V = _cases(ref)
    rd = tm.hill() if road == "hill" else tm.reference_terrain(spacing=0.05)
    # 40 cases x 8001 steps: room for 3 chunks of at least AUTO_MIN_WORK case-steps
    kw = dict(t_end=4.0, dt=5e-4, outputs=["y_o_ddot", "theta", "P_dyn_2"])
    assert V.size * 8001 >= 3 * _kernel.AUTO_MIN_WORK
    one = tm.simulate(plist, rd, V, threads=1, **kw)
    assert one._threads == 1 and one._chunk == V.size
    for th in (2, 3):
        many = tm.simulate(plist, rd, V, threads=th, **kw)
        assert many._threads == th and many._chunk < V.size     # the call was cut
        assert np.array_equal(one.y, many.y), th
        for name in ("y_o_ddot", "theta", "P_dyn_2"):
            a, b = one.extrema(name), many.extrema(name)
            for key in KEYS:
                assert np.array_equal(a[key], b[key]), (th, name, key)


def test_threads_streaming_reduction(monkeypatch, ref):
    monkeypatch.setenv("TRACKMODEL_KERNEL", "auto")
    plist, V = _cases(ref)
    red = Reduction(extrema=("y_o_ddot",), minima=("P_tot_1",), rms=("y_o_ddot",))
    # each case its own t_end (the default with reduce=): a chunk's grid is its longest one
    one = tm.simulate(plist, tm.hill(), V, reduce=red, dt=5e-4, threads=1)
    two = tm.simulate(plist, tm.hill(), V, reduce=red, dt=5e-4, threads=2)
    for nm in one.extrema:
        for key in one.extrema[nm]:
            assert np.array_equal(one.extrema[nm][key], two.extrema[nm][key]), (nm, key)
    assert np.array_equal(one.rms["y_o_ddot"], two.rms["y_o_ddot"])


def test_split_cases_rule():
    work = 1e9
    assert _split(200, 256, 1, work) == (200, 1)
    assert _split(200, 256, 2, work) == (100, 2)
    assert _split(600, 256, 2, work) == (150, 2)            # 4 chunks, not 3
    assert _split(3, 256, 8, work) == (1, 3)                # no more threads than cases
    # too little work for two chunks of AUTO_MIN_WORK: one thread
    assert _split(200, 256, 2, 1.5 * _kernel.AUTO_MIN_WORK) == (200, 1)


def test_pieces_carry_the_unit_of_work(monkeypatch):
    monkeypatch.setenv("TRACKMODEL_KERNEL", "auto")
    big = 10 * _kernel.AUTO_MIN_WORK
    with _kernel.unit_of_work(10):          # a small unit: numpy for all its calls
        assert _tools.thread_map(lambda _: _kernel.backend(big), range(4), 2) == ["numpy"] * 4
    with _kernel.unit_of_work(big):
        assert _tools.thread_map(lambda _: _kernel.backend(10), range(4), 2) == ["numba"] * 4
    # a piece may not start threads of its own
    assert _tools.thread_map(lambda _: _tools.resolve_threads(4), range(3), 3) == [1, 1, 1]
    assert _tools.resolve_threads(4) == 4


def test_thread_map_order_and_errors():
    assert _tools.thread_map(lambda x: x * x, range(7), 3) == [x * x for x in range(7)]

    def boom(x):
        if x == 2:
            raise KeyError("piece 2")
        return x

    with pytest.raises(KeyError, match="piece 2"):
        _tools.thread_map(boom, range(5), 2)

    # every piece has ended when the error reaches the caller (none left writing)
    import threading
    import time
    done = []
    lock = threading.Lock()

    def slow_or_boom(x):
        if x == 0:
            raise KeyError("piece 0")
        time.sleep(0.2)
        with lock:
            done.append(x)

    with pytest.raises(KeyError, match="piece 0"):
        _tools.thread_map(slow_or_boom, range(4), 2)
    assert sorted(done) == [1, 2, 3]


def test_dask_tasks_run_single_threaded(monkeypatch):
    monkeypatch.delenv(_tools.THREADS_ENV, raising=False)
    assert parallel._one_thread(_tools.resolve_threads, 5) == 1
    assert _tools.resolve_threads(5) == 5


def test_default_threads_from_environment(monkeypatch):
    monkeypatch.setenv(_tools.THREADS_ENV, "3")
    assert _tools.resolve_threads(None) == 3
    monkeypatch.delenv(_tools.THREADS_ENV)
    assert _tools.resolve_threads(None) == _tools.available_cores()


@pytest.mark.parametrize("bad", [0, -1, 1.5, True, "2"])
def test_bad_threads(ref, bad):
    with pytest.raises(SolverError) as e:
        tm.simulate(ref, tm.hill(), 5.0, t_end=0.1, threads=bad)
    msg = str(e.value)
    assert msg.startswith("threads: got ") and "allowed: an integer >= 1" in msg
    assert "\n" not in msg


def test_bad_threads_environment(monkeypatch, ref):
    monkeypatch.setenv(_tools.THREADS_ENV, "two")
    with pytest.raises(SolverError, match=r"^TRACKMODEL_THREADS: got 'two'; allowed: an integer"):
        tm.simulate(ref, tm.hill(), 5.0, t_end=0.1)


def _square_on_threads(x):
    return _tools.thread_map(lambda v: v * v, range(x), 2)


def test_pool_after_fork():
    # a process forked after the pool started has none of its threads: it makes its own pool
    # (the inherited one would take the work and never run it)
    import multiprocessing as mp
    if "fork" not in mp.get_all_start_methods():
        pytest.skip("no fork on this system")
    assert _square_on_threads(4) == [0, 1, 4, 9]          # the pool of this process exists
    with mp.get_context("fork").Pool(1) as pool:
        res = pool.map_async(_square_on_threads, [5])
        assert res.get(timeout=60) == [[0, 1, 4, 9, 16]]

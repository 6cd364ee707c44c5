"""Benchmark: the batched exact solver against a loop of ``scipy.signal.lsim``, the streaming
sweep's time and peak memory, the arithmetic floor, and the book's design maps.

Measured in one run, on the same machine, each method as the best of ``--repeat`` runs (both
sides alike); the sweep (3) runs first, while this process is still small (see ``run_sweep``):

1. The 200-speed Belgian-block hill sweep (2-80 km/h, 6 s of response each, 1 ms, four outputs):
   trackmodel's batched exact solver **with the exact extrema** of the hull acceleration,
   against a loop of ``scipy.signal.lsim`` (first-order hold, one call per speed, which gives
   grid values only); a ``solve_ivp`` loop (RK45, broken at the corners) on a subset, scaled.
   Checks that they agree; prints the ratios (target: lsim loop / batched >= 100), with the
   ratio of CPU times (the comparison core for core; both run in one thread).
2. The numpy arithmetic floor of (1): the same number of complex multiply-adds (the modal
   recurrence) and real flops (the outputs) done as a few large numpy calls, no Python loop;
   the batched solver's distance from it (the compiled kernel, which fuses them, is below it).
3. A 10,000-speed streaming hill sweep (``trackmodel sweep``, exact extrema and contact margins)
   in a subprocess: wall time on one process and on ``--workers`` dask worker processes, and
   the peak resident memory (``resource.getrusage``: the process itself for the single-process
   run, the largest descendant for the dask run).  Targets: < 20 s on 2 cores, < 1.5 GiB.
   A short sweep in a fresh process runs first, untimed, so that numba's on-disk cache is
   filled (after a code change the first process would otherwise compile, seconds).
4. The book's three 40 x 40 design maps (notebooks/design_maps.md settings, one process).
   Target: < 30 s.
5. Small calls, the pages' and the maps' refinement calls: one speed on the hill for 0.5, 2
   and 6 s (full response with its exact extrema, and streaming), the time per call as the
   best of ``--repeat`` loops of ``--small-calls`` calls.  Run it with ``PYTHONPATH`` set to
   another checkout's ``src`` to compare two versions of the library side by side.

0. The compiled kernel (numba, :mod:`trackmodel._kernel`, the linear model's only time loop):
   its compile time on a cold cache and its load time from the cache, each the first call in a
   fresh subprocess; both are excluded from the best-of timings (which are taken after a
   warm-up call).

The load average of the machine (``os.getloadavg``) is printed before and after: on a shared
machine the times are upper bounds of what the code does alone.  Each target is printed with
"met" or "not met" computed from this run.  Not a test: nothing is asserted.

Usage: python benchmarks/bench_solver.py [--n-speeds 200] [--repeat 3] [--sweep-n 10000]
                                         [--workers 2] [--skip-sweep]
                                         [--skip-maps] [--small-calls 200] [--only-small]
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy import integrate, signal

import trackmodel as tm
from trackmodel.solver import _stream   # the streaming path of trackmodel.sweep.sweep
from trackmodel.timeresp import Reduction

OUTS = ["y_o", "y_o_ddot", "theta", "theta_ddot"]

_CHILD = r"""
import resource, sys, time
from trackmodel.cli import main
t0 = time.perf_counter()
rc = main(sys.argv[1:])
wall = time.perf_counter() - t0
own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
kids = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
hwm = 0
try:   # this process's own high-water mark (Linux), without what exec inherited
    for ln in open("/proc/self/status"):
        if ln.startswith("VmHWM:"):
            hwm = int(ln.split()[1])
except OSError:
    pass
print(f"RESULT {rc} {wall:.3f} {own} {kids} {hwm}")
"""


_FIRST_CALL = r"""
import time
t0 = time.perf_counter()
import numpy as np
import trackmodel as tm
from trackmodel.solver import _stream   # the streaming path of trackmodel.sweep.sweep
from trackmodel.timeresp import Reduction
t1 = time.perf_counter()
import numba
t2 = time.perf_counter()
tm.simulate(tm.reference_params(), tm.hill(), np.linspace(5.0, 10.0, 64), t_end=2.0)
t3 = time.perf_counter()
print(f"FIRST {t1 - t0:.3f} {t2 - t1:.3f} {t3 - t2:.3f}")
"""


def first_call(cache_dir: str) -> tuple[float, float, float]:
    """(import trackmodel [s], import numba [s], first simulate, which loads or compiles the
    kernel [s]) in a fresh subprocess whose numba cache is ``cache_dir``."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    p = subprocess.run([sys.executable, "-c", _FIRST_CALL], capture_output=True, text=True,
                       env=env)
    line = [ln for ln in p.stdout.splitlines() if ln.startswith("FIRST")]
    if p.returncode or not line:
        raise RuntimeError(f"first call failed: {p.stderr[-2000:]}")
    _, a, c, d = line[0].split()
    return float(a), float(c), float(d)


def verdict(ok: bool) -> str:
    return "met" if ok else "NOT MET"


CPU = {}
"""Best CPU time [s] (``time.process_time``) of each function timed by :func:`best_of`, by name:
on a shared machine whose load exceeds its cores, wall time also counts the time spent
waiting for a core, CPU time does not (both are printed)."""


def best_of(fn, repeat: int):
    """(best wall time [s], last result) of ``repeat`` calls; the best CPU time goes to
    ``CPU[fn.__name__]``."""
    best, out = np.inf, None
    cpu = CPU.get(fn.__name__, np.inf)
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        best = min(best, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    CPU[fn.__name__] = cpu
    return best, out


def load() -> str:
    return "load average %.2f %.2f %.2f" % os.getloadavg() + f" on {os.cpu_count()} cores"


def run_sweep(n: int, workers: int) -> tuple[float, float, float, float]:
    """Wall time [s], own peak RSS [MiB] (getrusage; on Linux it includes what the process
    inherited at exec from this one, hence run first, while this process is small), largest
    descendant's peak RSS [MiB] and own VmHWM [MiB] of ``trackmodel sweep hill --n n`` in a
    fresh subprocess."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "sweep.csv")
        cmd = [sys.executable, "-c", _CHILD, "sweep", "hill", "--speed-min", "2",
               "--speed-max", "80", "--n", str(n), "--out", out, "--quiet",
               "--workers", str(workers)]
        p = subprocess.run(cmd, capture_output=True, text=True)
        line = [ln for ln in p.stdout.splitlines() if ln.startswith("RESULT")]
        if p.returncode or not line:
            raise RuntimeError(f"sweep failed: {p.stderr[-2000:]}")
        _, rc, wall, own, kids, hwm = line[0].split()
        rows = sum(1 for _ in open(out)) - 1
        assert rows == n, rows
    return float(wall), int(own) / 1024, int(kids) / 1024, int(hwm) / 1024


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-speeds", type=int, default=200)
    ap.add_argument("--ivp-speeds", type=int, default=10,
                    help="solve_ivp is slow: time this many speeds and scale to --n-speeds")
    ap.add_argument("--repeat", type=int, default=3, help="best of this many runs, each method")
    ap.add_argument("--sweep-n", type=int, default=10000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--skip-sweep", action="store_true")
    ap.add_argument("--skip-maps", action="store_true")
    ap.add_argument("--small-calls", type=int, default=200,
                    help="calls per loop of part (5), small calls; 0 skips it")
    ap.add_argument("--only-small", action="store_true", help="run part (5) only")
    a = ap.parse_args()
    print(f"[before] {load()}")
    print(f"trackmodel from {os.path.dirname(tm.__file__)}")
    if a.only_small:
        tm.simulate(None, tm.hill(), np.linspace(1.0, 2.0, 64), t_end=0.5)      # warm-up
        small_calls(tm.reference_params(), tm.hill(), a.small_calls, a.repeat)
        return
    import numba
    with tempfile.TemporaryDirectory() as cdir:
        t_imp, t_cold, s_cold = first_call(cdir)
        _, t_warm, s_warm = first_call(cdir)
    print(f"\nfirst call in a fresh process (import trackmodel {t_imp:.2f} s), numba "
          f"{numba.__version__}, 64 speeds x 2 s:")
    print(f"  cold cache: import numba {t_cold:5.2f} s + first simulate (compiles) "
          f"{s_cold:5.2f} s")
    print(f"  cached:     import numba {t_warm:5.2f} s + first simulate (loads)    "
          f"{s_warm:5.2f} s")
    print("  (excluded from the timings below, taken after a warm-up call)")
    if not a.skip_sweep:
        print(f"\nstreaming sweep: trackmodel sweep hill --n {a.sweep_n} (2-80 km/h, exact "
              "extrema and contact margins), fresh subprocess")
        # the timed sweeps load the compiled kernels from numba's on-disk cache; after a change
        # of the code that cache is stale and the first process would compile (seconds):
        # a short sweep in a fresh process first fills it, untimed
        t0 = time.perf_counter()
        run_sweep(200, 1)
        print(f"  (warm-up: a 200-speed sweep in a fresh process, {time.perf_counter() - t0:.2f} s, "
              "fills numba's cache; excluded)")
        w1, own1, _, hwm1 = run_sweep(a.sweep_n, 1)
        print(f"  1 process                  {w1:8.2f} s   peak RSS {own1:5.0f} MiB "
              f"(VmHWM {hwm1:.0f} MiB)")
        wn, ownn, kidsn, hwmn = run_sweep(a.sweep_n, a.workers)
        print(f"  {a.workers} dask worker processes   {wn:8.2f} s   peak RSS client "
              f"{ownn:5.0f} MiB (VmHWM {hwmn:.0f} MiB), largest worker/nanny {kidsn:5.0f} MiB")
        best = min(w1, wn)
        peak = max(own1, ownn, kidsn)
        print(f"  target < 20 s on 2 cores: best {best:.2f} s -> {verdict(best < 20)};  "
              f"target peak < 1536 MiB: {peak:.0f} MiB -> {verdict(peak < 1536)}")
        print(f"[after the sweep] {load()}")

    p = tm.reference_params()
    road = tm.hill()
    V = np.linspace(2, 80, a.n_speeds) / 3.6
    t_end, dt = 6.0, 1e-3
    ss = tm.state_space(p)
    rows = [tm.OUTPUT_NAMES.index(o) for o in OUTS]
    sys_ = signal.StateSpace(ss.A, ss.B, ss.C[rows], ss.D[rows])

    # (1) batched exact solver, outputs and exact extrema (best of --repeat)
    def batched():
        r = tm.simulate(p, road, V, t_end=t_end, dt=dt, outputs=OUTS)
        return r, r.extrema("y_o_ddot")

    tm.simulate(p, road, V[:2], t_end=0.1, dt=dt, outputs=OUTS)     # warm the modal cache
    red = Reduction(extrema=("y_o_ddot",))

    def stream():
        return _stream(p, road, V, red, t_end=t_end, dt=dt)

    t_batch, (resp, ext) = best_of(batched, a.repeat)
    t_stream, rr = best_of(stream, a.repeat)
    y_batch = resp["y_o_ddot"]
    t = resp.t
    d_stream = max(np.abs(rr["extrema"]["y_o_ddot"][k] - ext[k]).max() /
                   np.abs(ext[k]).max() for k in ("max", "min"))

    # (2) loop of lsim (best of --repeat, like the batched solver)
    def lsim_loop():
        y = np.empty_like(y_batch)
        for c, v in enumerate(V):
            inp = road.at_speed(v, p.L)
            a_, ad = inp.values(t)
            u = np.empty((t.size, 10))
            u[:, 0::2], u[:, 1::2] = a_.T, ad.T
            _, yout, _ = signal.lsim(sys_, u, t, interp=True)
            y[c] = yout[:, 1]
        return y

    t_lsim, y_lsim = best_of(lsim_loop, a.repeat)

    # (3) loop of solve_ivp on a subset, broken at the corners (once: it is only a check)
    n_ivp = min(a.ivp_speeds, V.size)
    idx = np.linspace(0, V.size - 1, n_ivp).astype(int)
    t0 = time.perf_counter()
    err_ivp = 0.0
    k_acc = tm.OUTPUT_NAMES.index("y_o_ddot")
    for c in idx:
        inp = road.at_speed(V[c], p.L)
        brk = np.unique(np.concatenate([[0.0], inp.corner_times(), [t_end]]))
        brk = brk[(brk >= 0) & (brk <= t_end)]
        x = np.zeros(14)
        ys = np.empty(t.size)
        for lo, hi in zip(brk[:-1], brk[1:]):
            mid = 0.5 * (lo + hi)
            a_m, ad_m = inp.values([mid])

            def f(tt, xx, a_m=a_m[:, 0], s=ad_m[:, 0], mid=mid):
                u = np.empty(10)
                u[0::2] = a_m + s * (tt - mid)
                u[1::2] = s
                return ss.A @ xx + ss.B @ u

            sel = (t >= lo) & (t < hi)
            sol = integrate.solve_ivp(f, (lo, hi), x, method="RK45", rtol=1e-8, atol=1e-10,
                                      t_eval=np.concatenate([t[sel], [hi]]))
            ys[sel] = ss.C[k_acc] @ sol.y[:, :-1]
            x = sol.y[:, -1]
        ys[t >= brk[-1]] = ss.C[k_acc] @ x
        err_ivp = max(err_ivp, np.abs(ys - y_batch[c]).max() / np.abs(y_batch[c]).max())
    t_ivp = (time.perf_counter() - t0) * V.size / n_ivp

    # (4) the arithmetic floor: the same multiply-adds as a few large vectorised calls
    nx = 9
    n_cm = V.size * t.size * nx
    qa = (np.random.default_rng(0).standard_normal((V.size * t.size, nx))
          + 1j * np.random.default_rng(1).standard_normal((V.size * t.size, nx)))
    phi = qa[:1].copy()
    W = np.random.default_rng(2).standard_normal((2 * nx, len(OUTS)))

    def floor():
        qb = qa * phi                     # one complex multiply per mode and step
        qb += qa                          # ... and the add
        return qb.view(np.float64) @ W    # the outputs: one real matmul

    t_floor, _ = best_of(floor, a.repeat)

    err_lsim = np.abs(y_lsim - y_batch).max() / np.abs(y_batch).max()
    print(f"\nhill sweep: {V.size} speeds, {t_end:g} s each, dt = {dt * 1e3:g} ms, "
          f"{len(OUTS)} outputs; best of {a.repeat}")
    print(f"  batched exact + exact extrema   {t_batch:8.3f} s")
    print(f"  streaming exact extrema only    {t_stream:8.3f} s   (sweep's streaming path; same extrema to "
          f"{d_stream:.0e})")
    print(f"  lsim loop (FOH, grid values)    {t_lsim:8.3f} s   max rel. diff {err_lsim:.1e}")
    print(f"  solve_ivp loop (RK45)           {t_ivp:8.3f} s   max rel. diff {err_ivp:.1e}"
          f"   (timed once on {n_ivp} speeds, scaled)")
    print(f"  ratio lsim / batched+extrema    {t_lsim / t_batch:8.1f} x   (target >= 100: "
          f"{verdict(t_lsim / t_batch >= 100)})")
    c_ratio = CPU["lsim_loop"] / CPU["batched"]
    note = ("; lsim's CPU time exceeds its wall time: its BLAS calls ran on more than one "
            "thread, so this ratio flatters the batched solver" if CPU["lsim_loop"] > t_lsim
            else "")
    print(f"  the same in CPU time            {c_ratio:8.1f} x   (lsim {CPU['lsim_loop']:.3f} s, "
          f"batched {CPU['batched']:.3f} s: core for core; for information, "
          f"the target is on wall time{note})")
    print(f"  ratio lsim / streaming          {t_lsim / t_stream:8.1f} x")
    print(f"  ratio solve_ivp / batched       {t_ivp / t_batch:8.1f} x")
    print(f"  numpy arithmetic floor          {t_floor:8.3f} s   ({n_cm / 1e6:.1f} M complex "
          f"multiply-adds + {V.size * t.size * 2 * nx * len(OUTS) * 2 / 1e6:.0f} M flops as "
          f"a few large numpy calls); batched / numpy floor {t_batch / t_floor:.2f} x "
          "(below 1: the fused kernel does more work in less time than numpy's bare arithmetic)")
    gap = np.abs(np.maximum(np.abs(ext["max"]), np.abs(ext["min"]))
                 - np.abs(y_batch).max(axis=1)) / np.abs(y_batch).max(axis=1)
    print(f"  exact peak vs 1 ms grid peak: up to {gap.max() * 100:.2f} % higher")
    print(f"[after the 200-speed comparison] {load()}")

    if not a.skip_maps:
        from trackmodel import design

        k, D = design.default_grid(40, 40)
        print("\ndesign maps 40 x 40 (notebooks/design_maps.md settings, one process, once "
              "each)")
        total = total_cpu = 0.0
        for name, kw in (("hill", dict(road="hill")),
                         ("terrain", dict(road=tm.reference_terrain(spacing=0.05), peak="grid",
                                          dt=2e-3, v_min=20 / 3.6, n_sweep=5, max_step=None)),
                         ("ride", dict(quantity="ride_limited_speed", road_class="D"))):
            q = kw.pop("quantity", "critical_speed")
            t0, c0 = time.perf_counter(), time.process_time()
            design.design_map(k, D, q, progress=False, **kw)
            el = time.perf_counter() - t0
            total += el
            total_cpu += time.process_time() - c0
            print(f"  {name:8s} {el:7.1f} s   (CPU {time.process_time() - c0:5.1f} s)")
        print(f"  total    {total:7.1f} s   (CPU {total_cpu:5.1f} s; target < 30 s wall: "
              f"{verdict(total < 30)})")
        print(f"[after the maps] {load()}")

    if a.small_calls > 0:
        small_calls(p, road, a.small_calls, a.repeat)


def small_calls(p, road, n_calls: int, repeat: int) -> None:
    """(5) Time per call of single-speed runs on the hill (the pages' runs and the maps'
    refinement calls), full response with exact extrema and streaming."""
    red = Reduction(extrema=("y_o_ddot",))
    speeds = np.linspace(5.0, 25.0, n_calls)
    print(f"\nsmall calls: one speed on the hill, best of {repeat} loops of {n_calls} calls "
          "(ms per call)")
    for t_end in (0.5, 2.0, 6.0):
        def full():
            for v in speeds:
                tm.simulate(p, road, v, t_end=t_end, outputs=OUTS).extrema("y_o_ddot")

        def streaming():
            for v in speeds:
                _stream(p, road, v, red, t_end=t_end)

        tf, _ = best_of(full, repeat)
        ts, _ = best_of(streaming, repeat)
        cf, cs = CPU.pop("full"), CPU.pop("streaming")
        print(f"  t_end {t_end:3.1f} s ({int(round(t_end / 1e-3)) + 1:5d} steps): full + "
              f"extrema {1e3 * tf / n_calls:6.2f} ms (CPU {1e3 * cf / n_calls:6.2f}), "
              f"streaming {1e3 * ts / n_calls:6.2f} ms (CPU {1e3 * cs / n_calls:6.2f})")
    print(f"[after the small calls] {load()}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""(Historical: the threads it compares were removed after this measurement, at c2c5be5, and the
design chunk's unit of work it also timed (``--unit``) with the numpy twin of the time loop,
issue 21 item 1; nothing it compares is live any more.)

Do the solver's threads pay on a user's path?  One solver thread against two, side by side.

    .venv/bin/python benchmarks/bench_threads.py [--repeat 3] [--sweep-n 10000]
                                                 [--draws 300] [--map-n 40] [--skip ...]

Written for issue 21, item 2, on the tree that still had the threads (``simulate(...,
threads=N)``, default ``$TRACKMODEL_THREADS``, else the cores; the chunks of a call on a
:class:`concurrent.futures.ThreadPoolExecutor`, the output in an ``mmap`` buffer).  Each user
path below runs in this one process with ``TRACKMODEL_THREADS=1`` and ``=2`` alternately
(the order swapped every repeat, so that a change of the machine's load hits both), after an
untimed warm-up of each (numba's cache, the modal caches); the best wall time and the CPU time
of each are printed with the ratio one thread / two threads and whether the two gave the same
numbers.  The removal rule of the issue: keep the threads only where the ratio is >= 2.

* ``200 speeds + extrema``: the 200-speed hill sweep of ``bench_solver.py`` (2-80 km/h, 6 s,
  1 ms, four outputs) and the exact extrema of the hull acceleration;
* ``sweep N``: :func:`trackmodel.sweep.sweep` of the hill over ``--sweep-n`` speeds in this
  process (what ``trackmodel sweep hill --n N`` runs, exact extrema and contact margins);
* ``hill map`` / ``terrain map``: the book's critical-speed maps (notebooks/design_maps.md
  settings) on an ``--map-n`` x ``--map-n`` grid in this process (the ride map never calls
  the time-domain solver);
* ``uncertainty``: :func:`trackmodel.uncertainty.monte_carlo` of ``--draws`` draws (seed 0,
  the page's linear settings) in this process.

The book itself (``make book``) runs every notebook with ``TRACKMODEL_THREADS=1`` (Makefile):
the threads never run there, by construction.  The load average is printed before and after:
on a shared machine the times are upper bounds.  Not a test: nothing is asserted.  Once the
threads are removed (they were: see benchmarks/RESULTS-threads.md) the script still runs and
prints ratios near 1, which is the check that nothing reads the variable any more.
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np

import trackmodel as tm
from trackmodel import design
from trackmodel.sweep import sweep
from trackmodel.validity import SWEEP_REDUCTION, sweep_table
from trackmodel import priors as tp, propagation as pg, uncertainty as uq

ENV = "TRACKMODEL_THREADS"


def load() -> str:
    a = os.getloadavg()
    return f"load average {a[0]:.2f} {a[1]:.2f} {a[2]:.2f} on {os.cpu_count()} cores"


def timed(fn, threads: int):
    os.environ[ENV] = str(threads)
    t0, c0 = time.perf_counter(), time.process_time()
    out = fn()
    return time.perf_counter() - t0, time.process_time() - c0, out


def same(a, b) -> bool:
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    return bool(np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True))


def compare(name: str, fn, repeat: int) -> tuple[str, float]:
    fn()                                             # warm-up, untimed
    best = {1: [np.inf, np.inf], 2: [np.inf, np.inf]}
    outs = {}
    for r in range(repeat):
        for th in ((1, 2) if r % 2 == 0 else (2, 1)):
            w, c, outs[th] = timed(fn, th)
            best[th] = [min(best[th][0], w), min(best[th][1], c)]
    ratio = best[1][0] / best[2][0]
    line = (f"{name:24s} 1 thread {best[1][0]:7.2f} s (CPU {best[1][1]:7.2f})   "
            f"2 threads {best[2][0]:7.2f} s (CPU {best[2][1]:7.2f})   ratio {ratio:5.2f}x   "
            f"same numbers: {same(outs[1], outs[2])}")
    print(line, flush=True)
    return line, ratio


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--sweep-n", type=int, default=10_000)
    ap.add_argument("--draws", type=int, default=300)
    ap.add_argument("--map-n", type=int, default=40)
    ap.add_argument("--skip", nargs="*", default=[],
                    choices=["batch", "sweep", "hill", "terrain", "uq"])
    a = ap.parse_args(argv)
    old = os.environ.get(ENV)
    print(f"[before] {load()}; OPENBLAS_NUM_THREADS="
          f"{os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}", flush=True)
    p = tm.reference_params()
    hill = tm.hill()
    runs = []
    if "batch" not in a.skip:
        V = np.linspace(2, 80, 200) / 3.6

        def batch():
            r = tm.simulate(p, hill, V, t_end=6.0, dt=1e-3,
                            outputs=["y_o", "y_o_ddot", "theta", "theta_ddot"])
            return r.extrema("y_o_ddot")
        runs.append(("200 speeds + extrema", batch))
    if "sweep" not in a.skip:
        Vs = np.linspace(2, 80, a.sweep_n) / 3.6
        runs.append((f"sweep {a.sweep_n}", lambda: sweep_table(
            sweep(p, hill, Vs, reduce=SWEEP_REDUCTION), p).to_dict("list")))
    k, D = design.default_grid(a.map_n, a.map_n, base=p)
    if "hill" not in a.skip:
        runs.append((f"hill map {a.map_n}x{a.map_n}", lambda: design.design_map(
            k, D, "critical_speed", road="hill", base=p, progress=False,
            design_point=None).speed_mps))
    if "terrain" not in a.skip:
        terr = tm.reference_terrain(spacing=0.05)
        runs.append((f"terrain map {a.map_n}x{a.map_n}", lambda: design.design_map(
            k, D, "critical_speed", road=terr, peak="grid", dt=2e-3, v_min=20 / 3.6,
            n_sweep=5, max_step=None, base=p, progress=False, design_point=None).speed_mps))
    if "uq" not in a.skip:
        pr, s = tp.load_priors(), pg.UQSettings()
        runs.append((f"uncertainty {a.draws} draws",
                     lambda: uq.monte_carlo(a.draws, 0, pr, s).results))
    try:
        for name, fn in runs:
            compare(name, fn, a.repeat)
    finally:
        if old is None:
            os.environ.pop(ENV, None)
        else:
            os.environ[ENV] = old
    print("the book (make book)       TRACKMODEL_THREADS=1 in the Makefile: no thread runs, "
          "ratio 1 by construction")
    print(f"[after] {load()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

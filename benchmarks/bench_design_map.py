#!/usr/bin/env python3
"""How long do design maps take, and how does that grow with the grid size?

    .venv/bin/python benchmarks/bench_design_map.py [--sizes 5 10 20] [--workers N]
                                                    [--quantity critical_speed ride_limited_speed]

For each quantity and each n, times one n x n map (``trackmodel.design.design_map`` with its
defaults: the hill at 3.2 g for the critical speed, class D at 6 W for the ride-limited speed)
and prints, side by side, the time, the time per grid point, and the growth of the time against
the growth of the number of points relative to the smallest grid.  A linear algorithm keeps the
ratio ``time ratio / points ratio`` near 1; below 1 means the fixed costs are being amortised.

``--workers N`` (N > 1) runs the chunks on a dask ``LocalCluster`` of N worker processes
(``design_map(..., workers=N)``, :func:`trackmodel.parallel.run_chunks`; the cluster's start-up
is included in the time), ``--scheduler tcp://HOST:PORT`` on an existing cluster, to show the
parallel speed-up without any change to the model code.  Not a test; nothing is asserted.
"""
from __future__ import annotations

import argparse
import os
import sys
import time


from trackmodel import design


def time_map(quantity: str, n: int, workers: int, scheduler) -> tuple[float, object]:
    k, D = design.default_grid(n, n)
    t0 = time.perf_counter()
    m = design.design_map(k, D, quantity, workers=workers, scheduler=scheduler, progress=False,
                          design_point=None)
    return time.perf_counter() - t0, m


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--sizes", type=int, nargs="+", default=[5, 10, 20],
                    help="grid sizes n (n x n points), default 5 10 20; add 40 for the book's map")
    ap.add_argument("--workers", type=int, default=1,
                    help="dask worker processes (default 1: this process)")
    ap.add_argument("--scheduler", default=None, help="address of an existing dask scheduler")
    ap.add_argument("--quantity", nargs="+", default=list(design.QUANTITIES),
                    choices=design.QUANTITIES)
    a = ap.parse_args(argv)
    if any(n < 2 for n in a.sizes) or a.workers < 1:
        print("bench_design_map: sizes must be >= 2 and workers >= 1", file=sys.stderr)
        return 2
    sizes = sorted(set(a.sizes))
    print(f"design maps: cpu_count={os.cpu_count()}, workers={a.workers}, "
          f"default chunk of 100 grid points, load average {os.getloadavg()[0]:.2f}")
    for q in a.quantity:
        print(f"\n{q}")
        print(f"{'grid':>7} {'points':>7} {'time [s]':>9} {'ms/point':>9} "
              f"{'points x':>9} {'time x':>8} {'time x / points x':>18} {'found':>6}")
        base = None
        for n in sizes:
            t, m = time_map(q, n, a.workers, a.scheduler)
            pts = n * n
            if base is None:
                base = (pts, t)
            px, tx = pts / base[0], t / base[1]
            print(f"{n:>3} x{n:<3} {pts:>7} {t:>9.2f} {1e3 * t / pts:>9.2f} {px:>9.1f} "
                  f"{tx:>8.2f} {tx / px:>18.2f} {int(m.found.sum()):>6}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

#!/usr/bin/env python3
"""How fast is the uncertainty study, batched and chunked, against a per-sample scalar loop?

    .venv/bin/python benchmarks/bench_uncertainty.py [--samples 2000] [--workers 2]
                                                     [--scalar 6] [--chunk 100] [--contact 4]

Times the Monte Carlo of ``trackmodel.uncertainty`` (``--samples`` draws of the shipped priors,
seed 0): the Table 1 peaks at 10, 25, 30, 40 km/h, the 3.2 g and 4 g critical speeds, the
lift-off speed and the ride-limited speed of every sample, with the chunks handed to
``--workers`` processes (a dask LocalCluster, ``trackmodel.parallel``, through ``map_fn``).
Beside it, the same
quantities for the first ``--scalar`` samples by the scalar routines, one sample at a time
(``simulate`` per sample, ``metrics.critical_speed`` per limit, ``validity.validity_limit_speed``
and ``frequency.ride_limited_speed`` per sample), serially, and their largest difference.  Prints
the time, the samples per second and the ratio.  The issue's target: >= 2000 samples in < 60 s
on the 2-core machine.

The contact part: the first ``--contact`` of the same draws through the contact model
(``UQSettings(model="unilateral")``, the settings of the uncertainty page: Table 1 peaks and
critical speeds refined to 0.25 km/h by the same search as the linear model's), one draw per
chunk on the same engine; prints the time, draws per second, the ratio of the time per draw to
the linear study's, and how much the peaks of the first draw (refined between grid points,
``Response.extrema``, as the study takes them) exceed the 1 ms grid values.  (A second
search of the contact critical speeds, started from the linear draw's answer, was removed: it
saved no contact runs, 84 against 83 on 8 draws when measured, and where a draw's peak crosses
a limit, falls back and crosses again inside one grid interval it returned another crossing:
24.80 against 24.10 km/h at 4 g on draw 1, the 0.696 km/h it printed.)  Not a test; nothing is asserted.
"""
from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

from trackmodel import simulate
from trackmodel import priors as tp, propagation as pg, uncertainty as uq


def scalar_loop(priors, values, s: pg.UQSettings) -> dict:
    from trackmodel.frequency import ride_limited_speed
    from trackmodel.metrics import critical_speed
    from trackmodel.solver import simulate
    from trackmodel.validity import validity_limit_speed

    out = {k: [] for k in s.names}
    for p in priors.to_params(values):
        e = simulate(p, s.road, np.asarray(s.speeds_kmh) / 3.6, outputs=["y_o_ddot"]
                     ).extrema("y_o_ddot")
        for j, v in enumerate(s.speeds_kmh):
            out[f"hull_accel_min_v{v:g}"].append(e["min"][j])
            out[f"hull_accel_max_v{v:g}"].append(e["max"][j])
        for lg in s.limits_g:
            c = critical_speed(p, s.road, lg * 9.80665, v_min=s.crit_v[0] / 3.6,
                               v_max=s.crit_v[-1] / 3.6, n_sweep=len(s.crit_v), xtol=1e-4)
            out[f"critical_speed_{lg:g}g_kmh".replace(".", "p")].append(
                c.speed_kmh if c.found else np.nan)
        lo = validity_limit_speed(p, s.road, "lift_off", v_min=s.lift_v[0] / 3.6,
                                  v_max=s.lift_v[-1] / 3.6, n_sweep=len(s.lift_v))
        out["lift_off_kmh"].append(lo.speed_kmh[0])
        r = ride_limited_speed(p, s.ride_class, s.ride_limit_w, None, s.ride_v[0] / 3.6,
                               s.ride_v[1] / 3.6)
        out["ride_limited_kmh"].append(r.speed_mps[0] * 3.6)
    return {k: np.array(v, float) for k, v in out.items()}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--samples", type=int, default=2000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--scalar", type=int, default=6, help="samples for the scalar loop (0: skip)")
    ap.add_argument("--chunk", type=int, default=100, help="samples per chunk")
    ap.add_argument("--contact", type=int, default=4,
                    help="draws through the contact model (0: skip)")
    a = ap.parse_args(argv)
    if a.samples < 1 or a.workers < 1 or a.scalar < 0 or a.chunk < 1 or a.contact < 0:
        print("bench_uncertainty: samples, workers, chunk >= 1 and scalar, contact >= 0",
              file=sys.stderr)
        return 2
    pr = tp.load_priors()
    s = pg.UQSettings()
    print(f"machine: {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f}; "
          f"{a.samples} samples, {a.workers} worker(s), chunks of {a.chunk}")
    import resource

    ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    c0 = time.process_time()
    t0 = time.perf_counter()
    if a.workers > 1:
        from trackmodel.parallel import run_chunks

        def map_fn(func, chunks):       # a dask LocalCluster of a.workers processes
            return run_chunks(func, list(chunks), workers=a.workers)

        mc = uq.monte_carlo(a.samples, 0, pr, s, map_fn=map_fn, chunk_size=a.chunk,
                            progress=True)
    else:
        mc = uq.monte_carlo(a.samples, 0, pr, s, chunk_size=a.chunk, progress=True)
    t_b = time.perf_counter() - t0
    ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (time.process_time() - c0) + (ru1.ru_utime + ru1.ru_stime) - (ru0.ru_utime
                                                                        + ru0.ru_stime)
    rate_b = a.samples / t_b
    print(f"batched: {t_b:8.2f} s  {rate_b:8.2f} samples/s  "
          f"(target: 2000 samples in < 60 s = 33.3 samples/s)")
    print(f"CPU time (parent + workers): {cpu:8.2f} s = {1e3 * cpu / a.samples:.1f} ms/sample;"
          f" on {a.workers} otherwise idle core(s) about {cpu / a.workers:.1f} s, "
          f"{a.samples * a.workers / cpu:.1f} samples/s (other sessions share this machine)")
    if a.scalar:
        vals = mc.values[:a.scalar]
        t0 = time.perf_counter()
        sc = scalar_loop(pr, vals, s)
        t_s = time.perf_counter() - t0
        rate_s = a.scalar / t_s
        diff = {k: np.nanmax(np.abs(sc[k] - mc.results[k][:a.scalar])) for k in s.names}
        print(f"scalar loop ({a.scalar} samples, 1 process): {t_s:8.2f} s  {rate_s:8.3f} "
              f"samples/s")
        print(f"ratio batched/scalar: {rate_b / rate_s:6.1f}x ({a.workers} worker(s) against 1)")
        worst = max(diff, key=lambda k: diff[k] if np.isfinite(diff[k]) else -1)
        print(f"largest difference batched vs scalar: {diff[worst]:.2e} ({worst}; m/s^2 or km/h)")
    if a.contact:
        contact_part(pr, a, t_b / a.samples)
    return 0


def contact_part(pr, a, t_linear_per_draw: float) -> None:

    cs = pg.UQSettings(model="unilateral", xtol_kmh=0.25)
    print(f"contact model: load average {os.getloadavg()[0]:.1f}", flush=True)
    t0 = time.perf_counter()
    mcc = uq.monte_carlo(a.contact, 0, pr, cs, chunk_size=1,
                         map_fn=uq.chunk_map(a.workers, progress=True))
    t_c = time.perf_counter() - t0
    print(f"  {a.contact} draws, chunks of 1, {a.workers} worker(s): {t_c:8.2f} s  "
          f"{a.contact / t_c:8.3f} draws/s  ({t_c / a.contact:.1f} s per draw, "
          f"{t_c / a.contact / t_linear_per_draw:.0f}x the linear study's time per draw)")
    p = pr.to_params(mcc.values[:1])[0]
    V = np.asarray(cs.speeds_kmh) / 3.6
    r = simulate(p, cs.road, V, dt=cs.contact_dt, outputs=["y_o_ddot"], model="unilateral")
    grid = np.stack([r.y[:, :, 0].min(axis=1), r.y[:, :, 0].max(axis=1)], axis=1)
    e = r.extrema("y_o_ddot")
    ex = np.stack([e["min"], e["max"]], axis=1)
    rel = np.abs(ex - grid) / np.abs(ex)
    print(f"contact peaks of draw 0 refined between grid points (the study's) vs the "
          f"{1e3 * cs.contact_dt:g} ms grid values: largest relative difference {rel.max():.2e}")


if __name__ == "__main__":
    raise SystemExit(main())

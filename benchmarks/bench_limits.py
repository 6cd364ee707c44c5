"""Benchmark: the contact model with damper force limits and rebound stops against the contact
model without them, per case, side by side in one run (issue 20: the fullest model within 2x).

Both run :func:`trackmodel.sweep.sweep` (``model='unilateral'``) over the same speeds of the
hill (exact, batched, refined extrema) on the reference set; the "fullest" set adds a blow-off
knee at 1 m/s with a fifth of the slope beyond (``damper_knee_velocity = 1.0``,
``damper_blowoff_ratio = 0.2``) and
a rebound stop 0.12 m below static (``rebound_travel = 0.12``, ``rebound_stiffness = 2e6``), the
values of issue 20's example.  Each side is warmed up once (numba's cached kernel, the mode
tables of the set), then timed ``--repeat`` times alternately; the best time of each is kept.
Printed: the time per case of each, their ratio against the 2x target ("met" / "NOT MET"), the
switches per case of each (the extra work: more switches and more modes), and the load average
before and after.  Not a test: timings depend on the machine; the ratio is what to read.

Usage: python benchmarks/bench_limits.py [--n-speeds 60] [--repeat 3]
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np

import trackmodel as tm
from trackmodel.sweep import sweep


def peak(r: dict) -> np.ndarray:
    """Peak |hull acceleration| [m/s^2] per speed of a sweep's result."""
    e = r["extrema"]["y_o_ddot"]
    return np.maximum(np.abs(e["min"]), np.abs(e["max"]))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-speeds", type=int, default=60)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    print(f"load average at start: {os.getloadavg()[0]:.2f} ({os.cpu_count()} cpus)")
    ref = tm.load_params("reference")
    full = ref.replace(damper_knee_velocity=1.0, damper_blowoff_ratio=0.2, rebound_travel=0.12,
                       rebound_stiffness=2e6, name="fullest")
    road = tm.hill()
    V = np.linspace(2.0, 80.0, a.n_speeds) / 3.6
    sets = {"contact": ref, "fullest": full}
    best = {k: np.inf for k in sets}
    out = {}
    for name, p in sets.items():          # warm-up: kernel load, mode tables
        sweep(p, road, V[::10], model="unilateral", settle=1.5)
    for _ in range(a.repeat):
        for name, p in sets.items():
            t0 = time.perf_counter()
            out[name] = sweep(p, road, V, model="unilateral", settle=1.5)
            best[name] = min(best[name], time.perf_counter() - t0)
    n = V.size
    for name in sets:
        print(f"{name:8s}: {1e3 * best[name] / n:7.2f} ms per case (best of {a.repeat}), "
              f"{out[name]['n_switches'].mean():6.1f} switches per case, peak at 25 km/h "
              f"{np.interp(25 / 3.6, V, peak(out[name])):.1f} m/s^2")
    ratio = best["fullest"] / best["contact"]
    print(f"fullest / contact: {ratio:.2f}x per case (target <= 2x: "
          f"{'met' if ratio <= 2.0 else 'NOT MET'})")
    print(f"load average at end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()

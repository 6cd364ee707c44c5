"""Compile the library's numba kernels once, into numba's on-disk cache, before the book's runs.

On a fresh clone the cache is empty and every page process that starts before it is filled
compiles the same kernels again (about 11 s of CPU for each model's kernels; two pages starting
together each paid the whole ~21 s: ``benchmarks/RESULTS.md``, "numba compilation on an empty
cache").  ``make book`` runs this script first, once per model and both at once (one core
each), so that every page loads the compiled code from the cache (about 1 s).

    python scripts/warm_kernels.py linear|contact

runs small cases through the public entry points that reach each compiled kernel of that model
(the same specialisations the pages use: one per kernel) and prints one line.  It computes
nothing the book keeps; ``benchmarks/bench_compile.py`` times the same cases (``CASES``).
Exit status 2, with one line, if the model's kernels cannot be compiled.
"""
from __future__ import annotations

import sys
import time

import numpy as np

MODELS = ("linear", "contact")


def cases(model: str) -> list[tuple[str, object]]:
    """The ``(name, call)`` pairs that reach every compiled kernel of ``model``
    (``'linear'`` or ``'contact'``)."""
    import trackmodel as tm
    from trackmodel import metrics
    from trackmodel.frequency import SpectralRide
    from trackmodel.sweep import sweep
    from trackmodel.validity import SWEEP_REDUCTION

    ref = tm.reference_params()
    if model == "linear":
        return [
            ("linear simulate, hill 25 km/h", lambda: tm.simulate(ref, tm.hill(), 25 / 3.6)),
            ("exact peak |a| (metrics.peak_abs_accel)",
             lambda: metrics.peak_abs_accel(ref, tm.hill(), [25 / 3.6])),
            ("streaming sweep + reductions",
             lambda: sweep(None, tm.hill(), np.linspace(5, 40, 8) / 3.6, reduce=SWEEP_REDUCTION)),
            ("spectral ride, per case (the compiled sum)",
             lambda: SpectralRide(ref).evaluate([10 / 3.6], cases=np.zeros(1, int))),
        ]
    lim = ref.replace(damper_knee_velocity=1.0, damper_blowoff_ratio=0.2, rebound_travel=0.12,
                      rebound_stiffness=2e6)
    return [
        ("contact simulate, hill 25 km/h",
         lambda: tm.simulate(ref, tm.hill(), 25 / 3.6, model="unilateral")),
        ("contact simulate with limits",
         lambda: tm.simulate(lim, tm.hill(), 25 / 3.6, model="unilateral")),
        ("contact critical speed (progressive)",
         lambda: metrics.critical_speed(ref, tm.hill(), 3.2, model="unilateral",
                                        progressive=True)),
    ]


def main(argv: list[str]) -> int:
    if len(argv) != 1 or argv[0] not in MODELS:
        print(f"warm_kernels: model: got {' '.join(argv) or 'nothing'}; allowed: one of "
              f"{', '.join(MODELS)}", file=sys.stderr)
        return 2
    t0 = time.process_time()
    try:
        for _, call in cases(argv[0]):
            call()
    except Exception as exc:                      # one line, whatever the cause
        print(f"warm_kernels: {argv[0]} kernels: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 2
    print(f"[env] numba kernels of the {argv[0]} model compiled or loaded from the cache "
          f"({time.process_time() - t0:.1f} s CPU)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

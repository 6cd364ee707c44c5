#!/usr/bin/env python3
"""The book pages' heavy steps, each timed the old way and the new way side by side (issue 21,
"Speed": the clean book within 150 s on 2 cores).

    .venv/bin/python benchmarks/bench_pages.py [--repeat 2] [--only contact_map ...]

Each case is one step of a page (e.g. the design-maps page's 9 x 9 contact-model map) computed
by the path the page used before a speed-up (``old``) and by the path it uses now (``new``), in
one process, alternating old/new ``--repeat`` times (the machine is shared: alternating keeps a
load change from favouring one side), each cold: the library's in-memory caches (modal data of
parameter sets, the contact model's mode tables) are emptied before every run, as in a fresh
page run.  It prints, per case, the best wall time and the best CPU time of this process of each
path (on a loaded machine the CPU time is the steadier measure), their ratio, and the largest
difference of the results (the speed-ups must not move a number beyond
round-off: ``0`` means bit for bit).  The load average is printed before and after.  Not a
test; nothing is asserted.
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np


def _contact_map(progressive: bool):
    """The design-maps page's 9 x 9 contact-model map (``design.contact_critical_speed_map``),
    its per-point sweep run all at once (old) or one speed at a time up to the crossing (new)."""
    from trackmodel import design, metrics
    from trackmodel.design import maps

    k, D = design.default_grid(9, 9)
    orig = metrics.critical_speed

    def cs(*a, **kw):
        kw["progressive"] = progressive
        return orig(*a, **kw)

    maps.critical_speed = cs             # the name the contact map calls
    try:
        m = design.contact_critical_speed_map(k, D, road="hill")
    finally:
        maps.critical_speed = orig
    return np.concatenate([m.speed_mps.ravel(), m.found.ravel(), m.below_at_v_min.ravel()])


def _limits_study(new: bool, params: str = "reference"):
    """The contact page's limits study (``limits.limits_study`` on the hill at 10, 25 and 40
    km/h): old, the set as it is run again as the study's first variant and each variant's
    contact critical speed swept over all 30 speeds; new, the basis run reused and the sweeps
    stopped at the first speed over the limit."""
    from trackmodel import inputs, limits

    speeds = (10.0, 25.0, 40.0)
    orig_cs, orig_take = limits.critical_speed, limits._take
    if not new:
        def cs(*a, **kw):
            kw["progressive"] = False
            return orig_cs(*a, **kw)

        def take(r, idx):                       # run the set again instead
            return limits._run(r["resp"].params[0], r["resp"].road, [speeds[i] for i in idx])

        limits.critical_speed, limits._take = cs, take
    try:
        st = limits.limits_study(params, inputs.hill(), speeds_kmh=speeds)
    finally:
        limits.critical_speed, limits._take = orig_cs, orig_take
    t = st.table.drop(columns=["variant", "kind", "censored", "c"])
    return t.to_numpy(float).ravel()


BEFORE = "00d682c"
"""The commit before these speed-ups: its modules are the ``old`` paths that :func:`_old_module`
loads beside the current ones."""


def _old_module(name: str, rev: str = BEFORE):
    """Module ``name`` (e.g. ``'trackmodel.article.identify'``) as it was at commit ``rev``,
    loaded from git beside the current one (same package, so its relative imports resolve to
    the current library; only the module itself is old)."""
    import importlib.util
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    path = "src/" + name.replace(".", "/") + ".py"
    src = subprocess.run(["git", "-C", str(root), "show", f"{rev}:{path}"], check=True,
                         capture_output=True, text=True).stdout
    pkg, _, leaf = name.rpartition(".")
    full = f"{pkg}._old_{leaf}"
    if full in sys.modules:
        return sys.modules[full]
    spec = importlib.util.spec_from_loader(full, loader=None, origin=str(root / path))
    mod = importlib.util.module_from_spec(spec)
    mod.__package__ = pkg
    sys.modules[full] = mod
    exec(compile(src, str(root / path), "exec"), mod.__dict__)
    return mod


def _fits(new: bool):
    """The identification page's eight two-quantity fits (``identify.compare_candidates``,
    one start each): old, every Jacobian re-ran the point ``fun`` had just run and the fit's
    end point was run once more; new, those peaks are kept from ``fun``."""
    from trackmodel.article import identify

    mod = identify if new else _old_module("trackmodel.article.identify")
    fits, _ = mod.compare_candidates(n_starts=1, free=identify.IDENTIFIABLE)
    return np.concatenate([np.concatenate([list(f.values.values()), f.model.ravel(),
                                           [f.nfev]]) for f in fits])


def _ride_map(new: bool, n: int = 40):
    """The design-maps page's 40 x 40 ride-limited-speed map (class D, 6 W): old, the spectral
    weight row computed for every case of a batch; new, once per distinct speed."""
    from trackmodel import design, frequency

    old_mod = None if new else _old_module("trackmodel.frequency")
    k, D = design.default_grid(n, n)
    orig = frequency.SpectralRide.evaluate
    if old_mod is not None:
        frequency.SpectralRide.evaluate = old_mod.SpectralRide.evaluate
    try:
        m = design.design_map(k, D, "ride_limited_speed", road_class="D", progress=False)
    finally:
        frequency.SpectralRide.evaluate = orig
    return np.concatenate([m.speed_mps.ravel(), [m.design["speed_mps"]]])


def _contact_draws(new: bool, n: int = 20):
    """The uncertainty page's contact study on its first ``n`` draws (Table 1 peaks and both
    critical speeds per draw, through the contact model): old, the suspension-only matrices of
    a set rebuilt for every mode met and every output computed (commit ``b5b73d4``); new, those
    matrices kept per set and only ``y_o_ddot`` computed."""
    from trackmodel import contact, contact_modes
    from trackmodel import priors as tp, propagation as pg, uncertainty as uq

    saved = contact_modes._base, contact._base, contact._outputs
    if not new:
        old = _old_module("trackmodel.contact", "b5b73d4")
        raw = contact_modes._base.__wrapped__
        contact_modes._base = contact._base = old._base = raw
        contact._outputs = old._outputs
    try:
        pr = tp.load_priors("reference", base="reference")
        m = uq.monte_carlo(n, 20241, pr, pg.UQSettings(model="unilateral", xtol_kmh=0.25),
                           chunk_size=1, critical_on=n)
    finally:
        contact_modes._base, contact._base, contact._outputs = saved
    return np.concatenate([np.asarray(v, float).ravel() for v in m.results.values()])


CASES = {
    "contact_draws": (lambda: _contact_draws(False), lambda: _contact_draws(True)),
    "ride_map": (lambda: _ride_map(False), lambda: _ride_map(True)),
    "fits": (lambda: _fits(False), lambda: _fits(True)),
    "limits_study": (lambda: _limits_study(False), lambda: _limits_study(True)),
    "contact_map": (lambda: _contact_map(False), lambda: _contact_map(True)),
}


def _clear_caches() -> None:
    """Empty every ``functools.lru_cache`` of the library's modules (a fresh page run's state)."""
    import sys

    for name, mod in list(sys.modules.items()):
        if not name.startswith("trackmodel"):
            continue
        for obj in list(vars(mod).values()):
            if callable(getattr(obj, "cache_clear", None)):
                obj.cache_clear()


def _diff(a, b) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape:
        return float("inf")
    same_nan = np.isnan(a) == np.isnan(b)
    if not same_nan.all():
        return float("inf")
    ok = ~np.isnan(a)
    return float(np.max(np.abs(a[ok] - b[ok]), initial=0.0))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--only", nargs="*", choices=sorted(CASES), default=sorted(CASES))
    a = ap.parse_args(argv)
    print(f"[before] load average {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f} on "
          f"{os.cpu_count()} cores")
    for name in a.only:
        old, new = CASES[name]
        new()                                   # warm-up: compiled kernels, caches of data
        wall = {"old": [], "new": []}
        cpu = {"old": [], "new": []}
        res = {}
        for _ in range(a.repeat):
            for key, f in (("old", old), ("new", new)):
                _clear_caches()
                t, c = time.perf_counter(), time.process_time()
                res[key] = f()
                wall[key].append(time.perf_counter() - t)
                cpu[key].append(time.process_time() - c)
        wo, wn, co, cn = (min(x[k]) for x in (wall, cpu) for k in ("old", "new"))
        print(f"{name:16s} wall old {wo:6.2f} s new {wn:6.2f} s ({wo / wn:4.2f}x)  cpu old "
              f"{co:6.2f} s new {cn:6.2f} s ({co / cn:4.2f}x)  largest difference "
              f"{_diff(res['old'], res['new']):.3g}", flush=True)
    print(f"[after]  load average {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

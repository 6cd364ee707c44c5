"""Benchmark: the contact model's hill sweep (200 speeds, 2-80 km/h) against solve_ivp.

Times, in one run on the same machine, (1) :func:`trackmodel.sweep.sweep`
(``model='unilateral'``, exact, batched over speeds in groups of similar simulated length) and
(2) loops of ``scipy.integrate.solve_ivp``
(DOP853, rtol 1e-10, terminal events at every contact/stop switch, restarted at every road
corner: ``tests/contact_ivp.py``), in two variants:

* **uncapped** (solve_ivp's own step control): the plain reference the issue asks for; it may
  step over a brief contact (two switches within one of its steps: e.g. a 1.3 ms landing of
  station 3 at 13 km/h), so its switch counts can differ;
* **capped** at 1 ms steps, like the contact solver's grid check: sees those brief contacts, and
  costs more.

Agreement is printed for both (the number of switches per case, and the peak hull acceleration
on the 1 ms output grid), and the ratio of each loop to the sweep.  The sweep is timed after a
warm-up run that loads numba and the compiled kernel from its cache (that load, about 0.5 s
once per process, is printed apart).  Also timed: one contact critical speed
(:func:`trackmodel.metrics.critical_speed`, 3.2 g, its defaults) and one point of the contact
design map (:func:`trackmodel.design.contact_critical_speed_map` on a 1 x 1 grid, its
defaults).  The load average of the machine (``os.getloadavg``) is printed at the start and
the end (other work on the machine slows both sides of a ratio, not necessarily alike).
solve_ivp costs seconds per case, so by default it runs on ``--ivp-speeds`` speeds spread over
the range and its time is scaled to the full sweep (printed as such); ``--ivp-speeds 200`` runs
all of them.  Target: ratio >= 50x against the uncapped loop; "met" or "NOT MET" is printed
from the measured ratio.
Not a test: timings depend on the machine (and on what else runs on it); the ratio is what to
read.

Usage: python benchmarks/bench_contact.py [--n-speeds 200] [--ivp-speeds 8]
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

import trackmodel as tm
from trackmodel.metrics import critical_speed
from trackmodel.sweep import sweep
from trackmodel.params import G

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from contact_ivp import reference  # noqa: E402


def hull_accel(p, Z):
    """Hull acceleration [m/s^2] from states (n_t, 14), written from the equations."""
    L = np.asarray(p.L)
    d = Z[:, 4::2] - Z[:, :1] - L * Z[:, 2:3]
    dd = Z[:, 5::2] - Z[:, 1:2] - L * Z[:, 3:4]
    stop = p.bump_travel is not None
    F = np.asarray(p.k) * d + np.asarray(p.D) * dd
    if stop:
        F = F + np.asarray(p.bump_stiffness) * np.maximum(d - np.asarray(p.bump_travel), 0)
    return F.sum(axis=1) / p.M_o


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n-speeds", type=int, default=200)
    ap.add_argument("--ivp-speeds", type=int, default=8)
    a = ap.parse_args()
    p = tm.reference_params()
    road = tm.hill()
    V = np.linspace(2, 80, a.n_speeds) / 3.6
    print("[bench] load average (1, 5, 15 min): "
          + ", ".join(f"{x:.2f}" for x in os.getloadavg()), flush=True)
    t0 = time.perf_counter()
    tm.simulate(p, road, 30 / 3.6, t_end=0.5, model="unilateral")
    print(f"[bench] warm-up (numba and the compiled kernel loaded, one short run): "
          f"{time.perf_counter() - t0:.2f} s", flush=True)
    print(f"[bench] contact sweep: {a.n_speeds} speeds 2-80 km/h over the hill, dt = 1 ms",
          flush=True)
    t0 = time.perf_counter()
    sw = sweep(p, road, V, model="unilateral", settle=1.5)
    t_sweep = time.perf_counter() - t0
    e = sw["extrema"]["y_o_ddot"]
    sw["peak"] = np.maximum(np.abs(e["min"]), np.abs(e["max"]))
    print(f"[bench] trackmodel.sweep.sweep(model='unilateral'): {t_sweep:.2f} s "
          f"({1e3 * t_sweep / V.size:.1f} ms per speed)", flush=True)

    pick = np.unique(np.linspace(0, V.size - 1, a.ivp_speeds).round().astype(int))
    how = "measured" if pick.size == V.size else f"scaled from {pick.size} speeds"
    ratios = {}
    for label, max_step in (("uncapped", np.inf), ("capped at 1 ms", 1e-3)):
        t_ivp, worst_peak, sw_ok = 0.0, 0.0, 0
        for n, k in enumerate(pick):
            t_eval = 1e-3 * np.arange(int(round(sw["t_end"][k] / 1e-3)) + 1)
            t1 = time.perf_counter()
            Z, switches = reference(p, road, V[k], t_eval, max_step=max_step)
            t_ivp += time.perf_counter() - t1
            acc = hull_accel(p, Z)
            peak_ivp = np.abs(acc).max()
            rel = abs(sw["peak"][k] / peak_ivp - 1)
            worst_peak = max(worst_peak, rel)
            sw_ok += int(len(switches) == sw["n_switches"][k])
            print(f"[bench] solve_ivp {label} {n + 1}/{pick.size}: {V[k] * 3.6:5.1f} km/h, "
                  f"{len(switches)} switches (trackmodel {sw['n_switches'][k]}), grid peak "
                  f"{peak_ivp:.6f} vs {sw['peak'][k]:.6f} m/s^2 (rel. diff {rel:.1e}), "
                  f"{time.perf_counter() - t1:.1f} s", flush=True)
        per_case = t_ivp / pick.size
        scaled = per_case * V.size
        ratios[label] = scaled / t_sweep
        print(f"[bench] agreement, solve_ivp {label}: switch counts equal in {sw_ok}/{pick.size} "
              f"cases; largest relative difference of the grid peak {worst_peak:.1e}")
        print(f"[bench] solve_ivp {label} loop: {per_case:.2f} s per speed, {scaled:.0f} s for "
              f"{V.size} speeds ({how}); ratio to the contact sweep {ratios[label]:.1f}x",
              flush=True)
    t0 = time.perf_counter()
    cs = critical_speed(p, road, 3.2 * G, model="unilateral")
    t_cs = time.perf_counter() - t0
    print(f"[bench] one contact critical speed (3.2 g, hill, its defaults: "
          f"{cs.sweep_speed_mps.size}-speed sweep, xtol 1e-4 m/s): "
          f"{cs.speed_mps * 3.6:.4f} km/h in {t_cs:.2f} s", flush=True)
    from trackmodel import design
    t0 = time.perf_counter()
    m = design.contact_critical_speed_map([p.k[0]], [p.D[0]], road="hill", base=p)
    t_pt = time.perf_counter() - t0
    print(f"[bench] one contact design-map point (defaults: {m.settings['n_sweep']}-speed sweep, "
          f"xtol {m.settings['xtol'] * 3.6:g} km/h): {m.speed_kmh[0, 0]:.2f} km/h in {t_pt:.2f} s",
          flush=True)
    r = ratios["uncapped"]
    print(f"[bench] ratio solve_ivp loop / contact sweep: {r:.1f}x uncapped, "
          f"{ratios['capped at 1 ms']:.1f}x capped at 1 ms; target >= 50x against the uncapped "
          f"loop: {'met' if r >= 50 else 'NOT MET'}")
    print("[bench] load average (1, 5, 15 min): "
          + ", ".join(f"{x:.2f}" for x in os.getloadavg()))


if __name__ == "__main__":
    main()

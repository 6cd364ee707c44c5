"""Speed sweeps of either model: what each case reduces to, for thousands of cases, in bounded
memory, on one core, several, or a dask cluster.

::

    from trackmodel.sweep import sweep
    r = sweep(None, tm.hill(), np.linspace(2, 80, 10000) / 3.6)   # the reference set
    r["extrema"]["y_o_ddot"]["max"]                                # exact, one per speed

:func:`sweep` takes its arguments in the order of :func:`trackmodel.simulate` (parameter sets,
road, speeds) and runs the cases in units of work: for the linear model with a
:class:`~trackmodel.timeresp.Reduction` and no ``settle``, chunks of ``chunk`` consecutive
cases, each case simulated for its own :func:`trackmodel.timeresp.default_t_end` at ``dt``
exactly as ``trackmodel run`` simulates it alone, by the streaming solver, which keeps only
the reductions, never the histories (memory bounded by the chunk, not by the number of
cases); otherwise groups of cases of similar speed (and, for the contact model, of one
parameter set), each simulated for its slowest case's length (``settle`` after station 5
leaves the road's last knot, or that speed's ``default_t_end``), whose full responses are
reduced.  Units depend on the speeds and the options only, so the result is identical, bit
for bit, whatever engine runs them (:func:`trackmodel.parallel.run_chunks`).
:func:`trackmodel.validity.sweep_table` writes a result as the ``trackmodel sweep`` table.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._tools import check_int, check_number, field_error, rule_error
from .inputs import InputError, RoadProfile
from .params import N_STATIONS, load_params
from .parallel import run_chunks
from .solver import _as_list, _stream, broadcast_cases, simulate
from .timeresp import MODELS, Reduction, SolverError, default_t_end

__all__ = ["sweep", "DEFAULT_CHUNK", "EVENT_KEYS"]

DEFAULT_CHUNK = 256
"""Cases per unit of work (simulated together)."""
EVENT_KEYS = ("n_switches", "lift_off", "airborne_s", "bump_stop_hits", "rebound_stop_hits",
              "damper_limit_hits")
"""The keys of a sweep's result that count the contact model's events (zero for the linear
model): as the :class:`~trackmodel.timeresp.Response` properties of the same names."""


@dataclass(frozen=True)
class _Unit:
    """One unit of work (picklable): cases ``sel`` of the sweep, their sets and speeds [m/s]."""

    sel: np.ndarray
    params: tuple
    road: RoadProfile
    speeds: np.ndarray
    t_end: "float | None"
    dt: float
    model: str
    reduce: object
    outputs: "tuple | None"


def _run_unit(u: _Unit):
    """The reductions of one unit: a dict (a Reduction) or an array (a callable)."""
    if u.model == "linear" and isinstance(u.reduce, Reduction):
        r = _stream(list(u.params), u.road, u.speeds, u.reduce, t_end=u.t_end, dt=u.dt,
                    chunk=max(u.speeds.size, 1))
        n = u.speeds.size
        r.update({"n_switches": np.zeros(n, int), "lift_off": np.zeros(n, bool),
                  "airborne_s": np.zeros((n, N_STATIONS))})
        for key in EVENT_KEYS[3:]:
            r[key] = np.zeros((n, N_STATIONS), int)
        return r
    params = u.params[0] if u.model == "unilateral" else list(u.params)
    outputs = u.reduce.outputs() if isinstance(u.reduce, Reduction) else u.outputs
    resp = simulate(params, u.road, u.speeds, model=u.model, t_end=u.t_end, dt=u.dt,
                    outputs=None if outputs is None else list(outputs),
                    chunk=max(u.speeds.size, 1))
    if not isinstance(u.reduce, Reduction):
        return np.asarray(u.reduce(resp), float)
    red = u.reduce
    ext = {}
    for nm in red.outputs():
        if nm in red.extrema or nm in red.minima:
            e = resp.extrema(nm, n_candidates=red.n_candidates, margin=red.margin)
            keys = ("max", "t_max", "min", "t_min") if nm in red.extrema else ("min", "t_min")
            ext[nm] = {k: e[k] for k in keys}
    out = {"speed_mps": resp.speed_mps, "t_end": np.full(resp.n_cases, float(u.t_end)),
           "extrema": ext, "rms": {nm: np.sqrt(np.mean(resp[nm] ** 2, axis=1))
                                   for nm in red.rms}}
    out.update({key: getattr(resp, key) for key in EVENT_KEYS})
    return out


def _units(plist, road, V, *, model, reduce, settle, dt, max_ratio, chunk, outputs):
    """The units of work of a sweep (the module docstring)."""
    n = V.size
    if model == "linear" and isinstance(reduce, Reduction) and settle is None:
        return [_Unit(np.arange(s, min(s + chunk, n)), tuple(plist[s:s + chunk]), road,
                      V[s:s + chunk], None, dt, model, reduce, outputs)
                for s in range(0, n, chunk)]
    base = max(p.L[0] - p.L[-1] for p in plist)           # the longest wheelbase [m]
    span = float(road.x[-1]) + base

    def t_end(v):
        return default_t_end(road, np.array([v]), (base, 0.0)) if settle is None \
            else span / v + settle

    # the contact model takes one set per run: the cases of one set (object) together
    groups: dict = {}
    for j, p in enumerate(plist):
        groups.setdefault(id(p) if model == "unilateral" else 0, []).append(j)
    units = []
    for idx in map(np.array, groups.values()):
        order = idx[np.argsort(V[idx], kind="stable")]
        s = 0
        while s < order.size:
            v0 = V[order[s]]
            e = s + 1
            while e < order.size and e - s < chunk and t_end(v0) <= max_ratio * t_end(V[order[e]]):
                e += 1
            sel = order[s:e]
            units.append(_Unit(sel, tuple(plist[j] for j in sel), road, V[sel], t_end(v0), dt,
                               model, reduce, outputs))
            s = e
    return units


def sweep(params, road: RoadProfile, speeds_mps, *, model: str = "linear",
          reduce=None, outputs=None, settle: float | None = None, dt: float = 1e-3,
          max_ratio: float = 1.5, chunk: int = DEFAULT_CHUNK, workers: int = 1,
          scheduler: str | None = None, progress: bool = False,
          connect_timeout_s: float | None = None):
    """Simulate many cases and keep what each reduces to (see the module docstring).

    Parameters
    ----------
    params : VehicleParams, shipped set name or file, or sequence of them
        Parameter set(s) (``None``: the reference set), broadcast against ``speeds_mps``
        (equal lengths or length 1).
    road : RoadProfile
        Road height over distance [m] (continuous for the contact model).
    speeds_mps : array_like
        Speeds [m/s], each finite and > 0 (sorted ascending keeps units' run lengths alike).
    model : {'linear', 'unilateral'}
        The model (as :func:`trackmodel.simulate`).
    reduce : Reduction or callable, optional
        What is kept of each case: a :class:`~trackmodel.timeresp.Reduction` (default
        ``Reduction()``: the hull acceleration's exact extrema), or ``reduce(resp) -> array
        (n_cases, ...)`` applied to each group's :class:`~trackmodel.timeresp.Response` (any
        trailing shape, the same for all; run in this process).
    outputs : sequence of str, optional
        With a callable ``reduce``: the outputs simulated (default all).
    settle : float, optional
        Each group is simulated until ``settle`` [s] after station 5 leaves the road's last
        knot at the group's lowest speed.  ``None`` (default): each case its own
        :func:`~trackmodel.timeresp.default_t_end` where the linear model streams a
        Reduction, else the group's lowest speed's.
    dt : float
        Output step [s] (default 1 ms, as ``trackmodel run``).
    max_ratio : float
        Largest ratio of simulated lengths within one group (>= 1; ``inf``: one group).
    chunk : int
        Largest number of cases in one unit of work (memory; results do not depend on the
        engine).
    workers : int
        Local worker processes (see :func:`trackmodel.parallel.run_chunks`; default 1).
    scheduler : str, optional
        Address of an existing dask scheduler (see :func:`trackmodel.parallel.run_chunks`).
    progress : bool
        Progress bar on stderr.
    connect_timeout_s : float, optional
        How long [s] to wait for the scheduler (see :func:`trackmodel.parallel.run_chunks`).

    Returns
    -------
    dict or ndarray
        With a Reduction, a dict in the order of the cases: ``speed_mps`` (n,) [m/s],
        ``t_end`` (n,) the time simulated [s], ``extrema`` (per output a dict of arrays (n,)
        ``max``, ``t_max``, ``min``, ``t_min`` [unit, s]; only ``min``, ``t_min`` for the
        minima), ``rms`` (per output (n,) [unit]), and the event counts of
        :data:`EVENT_KEYS` (``n_switches`` (n,), ``lift_off`` (n,), ``airborne_s`` (n, 5) [s],
        ``bump_stop_hits``, ``rebound_stop_hits``, ``damper_limit_hits`` (n, 5)).  With a
        callable, its values (n, ...) in the order of the cases.
    """
    if not isinstance(model, str) or model not in MODELS:
        raise field_error("model", model, ", ".join(MODELS), error=SolverError)
    plist = [load_params(q) for q in _as_list(params)]
    V = np.atleast_1d(np.asarray(speeds_mps, float))
    if V.ndim != 1 or V.size == 0 or not np.all(np.isfinite(V) & (V > 0)):
        raise rule_error("speeds", None, "one or more finite speeds > 0", error=InputError)
    plist, V = broadcast_cases(plist, V)
    check_int(chunk, "chunk", lo=1, integral_float=False)
    check_number(dt, "dt", lo=0.0, unit="s")
    if settle is not None:
        check_number(settle, "settle", lo=0.0, lo_open=False, unit="s")
    if not max_ratio >= 1:            # inf allowed: one group
        raise field_error("max_ratio", max_ratio, ">= 1 (inf: one group)")
    red = Reduction() if reduce is None else reduce
    units = _units(plist, road, V, model=model, reduce=red, settle=settle, dt=float(dt),
                   max_ratio=max_ratio, chunk=int(chunk),
                   outputs=None if outputs is None else tuple(outputs))
    if (workers == 1 and scheduler is None) or not isinstance(red, Reduction):
        parts = [_run_unit(u) for u in units]
    else:
        parts = run_chunks(_run_unit, units, workers=workers, scheduler=scheduler,
                           progress=progress, desc=f"sweep {road.name} ({V.size} speeds)",
                           connect_timeout_s=connect_timeout_s)
    return _gather(units, parts, V.size)


def _gather(units, parts, n):
    """The units' results scattered back into the order of the cases."""
    if not isinstance(parts[0], dict):
        out = np.empty((n,) + parts[0].shape[1:])
        for u, r in zip(units, parts):
            out[u.sel] = r
        return out

    def alloc(x):
        return {k: alloc(v) for k, v in x.items()} if isinstance(x, dict) else \
            np.empty((n,) + np.shape(x)[1:], np.asarray(x).dtype)

    def fill(dst, src, sel):
        for k, v in src.items():
            if isinstance(v, dict):
                fill(dst[k], v, sel)
            else:
                dst[k][sel] = v

    out = alloc(parts[0])
    for u, r in zip(units, parts):
        fill(out, r, u.sel)
    return out

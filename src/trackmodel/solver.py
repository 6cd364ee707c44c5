r"""Exact, batched time response of the linear model to piecewise-linear road inputs.

Method
------
The model is diagonalised, ``A = V diag(lambda) V^-1`` (modal coordinates ``q = V^-1 x``; one
mode of each complex-conjugate pair is kept and counted twice in the outputs).  Between two
corners of the road every station input is linear in time, ``a(t) = a_j + r_j (t - t_j)`` with
the rate input ``r_j``, and each mode obeys ``q' = lambda q + f_a + f_r (t - t_j)`` with
``f_a = B_a a_j + B_v r_j`` and ``f_r = B_a r_j``.  Its exact solution splits into

* a particular (polynomial) part that follows the input,
  ``q_p(t) = -f_a/lambda - f_r/lambda^2 - f_r (t - t_j)/lambda``, evaluated at the grid points
  through real gains (the static gain ``-C A^-1 B`` and its rate counterpart), and
* a homogeneous part ``q_h = q - q_p`` that decays freely, ``q_h(t + dt) = e^{lambda dt} q_h(t)``,
  and receives a kick wherever the input's slope or height changes, so that ``q`` stays
  continuous: a slope change ``s`` at ``t_c`` kicks it by ``s (B_v/lambda + B_a/lambda^2)``, a
  height jump ``Delta`` (whose rate is a Dirac impulse) by ``Delta (B_v + B_a/lambda)``, each
  propagated by ``e^{lambda (t_{j+1} - t_c)}`` to the next grid point.

So the response at the grid points is exact to round-off wherever the corners fall, and costs one
complex multiply per mode and step plus one kick per corner.  Peaks between grid points are found
by evaluating the same split inside a step: the homogeneous part decays from its stored value
(and from the kicks of the corners passed), the particular part is linear between corners
(:meth:`~trackmodel.timeresp.Response.extrema`, :class:`_StepEvaluator`).

Batching and the time loop: one call simulates many speeds and/or parameter sets at once, in
chunks of ``chunk`` cases, each chunk one call of the compiled kernel (:mod:`trackmodel._kernel`,
numba: the one implementation of the time loop).  The kernel advances every case of the chunk
step by step (decay, corner kicks, outputs through the modal output matrix plus the particular
part through real gains, road heights evaluated from each station's knots) and keeps the modal
states only every ``CHECKPOINT_EVERY`` (64) grid indices (:mod:`trackmodel._exact`);
:meth:`Response.extrema` rebuilds the states it needs from them (bit for bit) and refines the
extrema inside the steps, also compiled.

Streaming (:func:`trackmodel.sweep.sweep` with a :class:`~trackmodel.timeresp.Reduction`): the
kernel tracks the reductions itself (grid extremes, the best grid local maxima, sums of squares)
and keeps no history, so a sweep of any number of cases needs the memory of one chunk's
checkpoints; the candidates are refined exactly at the end, as :meth:`Response.extrema` does
(the same values).

The one entry point of both models, :func:`simulate`, is here: ``model='unilateral'`` runs the
contact model (:mod:`trackmodel.contact`, which does not import this module), and both return
the one :class:`~trackmodel.timeresp.Response`, to which this module hands its exact-extrema
strategy (:class:`_LinearExact`).

One call runs in one thread, its chunks one after the other; a case's numbers do not depend on
how the cases are chunked (bit for bit).  Parallelism comes from processes (make's jobs, dask
workers: :mod:`trackmodel.parallel`); threads in one process paid less than 2x on every user's
path measured (``benchmarks/bench_threads.py``, ``benchmarks/RESULTS-threads.md``).

The article's "rectangular pulse series" (section 7: the input held constant over each step, a
zero-order hold) is ``method="zoh"``; it is not exact and is offered for comparison.  It runs on
the same kernel with other coefficients (the particular part of the sampled recurrence,
:class:`_Engine`), and equals ``scipy.signal.lsim(..., interp=False)`` on the sampled inputs.
"""
from __future__ import annotations

import functools
import math
from typing import Iterable, Sequence

import numpy as np

from . import contact
from ._exact import _LinearExact, _reduce_chunk, _run_chunk, _shared_modal
from ._tools import check_choice, check_number, field_error, rule_error
from .inputs import InputError, RoadProfile, StationInputs, wheel_path
from .modal import ModalBatch as _Modal, ModalForm, real_modes, stack
from .model import OUTPUT_NAMES, state_space
from .params import N_STATIONS, VehicleParams, load_params
from .roadgrid import Corners
from .timeresp import MODELS, Reduction, Response, SolverError, default_t_end

__all__ = ["simulate", "broadcast_cases"]


@functools.lru_cache(maxsize=4096)
def _modal_one(p: VehicleParams, rows: tuple[int, ...]) -> ModalForm:
    """The modal form of one parameter set (:func:`trackmodel.modal.real_modes`), stable.

    Cached across calls (parameter sets are immutable and hashable), so sweeps that simulate
    the same set many times decompose it once.
    """
    ss = state_space(p)
    rows = list(rows)
    md = real_modes(ss.A, ss.B, ss.C[rows], ss.D[rows], ss.y_offset[rows],
                    field=f"params {p.name!r}")
    if np.any(md.lam.real >= 0):
        worst = md.lam[np.argmax(md.lam.real)]
        raise rule_error(f"params {p.name!r}", "the model is not asymptotically stable (eigenvalue "
                         f"{worst.real:.3g}{worst.imag:+.3g}j has real part >= 0)",
                         "all eigenvalues with negative real part", error=SolverError)
    return md


def _modal(params: Sequence[VehicleParams], rows: np.ndarray) -> _Modal:
    """The modal data of the cases' parameter sets (one decomposition per distinct object: a
    sweep passes one set many times)."""
    key = tuple(int(r) for r in rows)
    first: dict = {}
    which = np.array([first.setdefault(id(p), len(first)) for p in params], dtype=np.intp)
    md = stack([_modal_one(p, key) for p in {id(p): p for p in params}.values()])
    return md if len(first) == len(params) else md.take(which)


def broadcast_cases(plist: list, speeds) -> tuple[list, np.ndarray]:
    """Broadcast parameter sets against speeds pairwise (equal lengths or length 1).

    Parameters
    ----------
    plist : list of VehicleParams
        Parameter sets (SI units), one per case or a single one for all.
    speeds : float or array_like (n,)
        Speeds [m/s] (or NaN for inputs not met at a speed), one per case or a single one.

    Returns
    -------
    (list of VehicleParams, ndarray (n,))
        One parameter set and one speed [m/s] per case.
    """
    speeds = np.atleast_1d(np.asarray(speeds, float))
    n = max(len(plist), speeds.size)
    if len(plist) not in (1, n) or speeds.size not in (1, n):
        raise SolverError(f"params ({len(plist)}) and speed_mps ({speeds.size}) must have equal "
                          "lengths or length 1")
    return (plist * n if len(plist) == 1 else list(plist),
            np.repeat(speeds, n) if speeds.size == 1 else speeds)


def _as_list(x) -> list:
    if x is None:
        return [None]
    if isinstance(x, (VehicleParams, str, RoadProfile, StationInputs)) or np.ndim(x) == 0:
        return [x]
    return list(x)


def simulate(params: "VehicleParams | Sequence[VehicleParams] | str | None" = None,
             road: "RoadProfile | StationInputs | None" = None,
             speed_mps: "float | Iterable[float] | None" = None, *, model: str = "linear",
             t_end: float | None = None, dt: float = 1e-3, t0: float = 0.0,
             x0: np.ndarray | None = None, method: str = "exact",
             outputs: Sequence[str] | None = None, chunk: int = 256,
             envelope: float | None = None, bridging: float | None = None) -> Response:
    """Simulate either model for one or many cases: the package's one entry point.

    Parameters
    ----------
    params : VehicleParams, name, or sequence of them
        Parameter set(s); default the reference set (``model='unilateral'``: one set).
    road : RoadProfile, StationInputs or None
        A road over distance (needs ``speed_mps``), time histories under the stations (speed
        ignored), or ``None`` for the free response from ``x0`` (``'unilateral'``: a
        continuous RoadProfile).
    speed_mps : float or sequence of float
        Vehicle speed(s) [m/s]; broadcast against ``params`` (equal lengths or length 1).
    model : {'linear', 'unilateral'}
        ``'linear'`` (default): every wheel held on the ground, the article's model (this
        solver).  ``'unilateral'``: wheels may leave the ground and stops act
        (:mod:`trackmodel.contact`; ``t0``, ``x0``, ``method`` at their defaults, ``chunk``
        unused).
    t_end : float, optional
        Simulated time [s] (default :func:`~trackmodel.timeresp.default_t_end` at the lowest
        speed).
    dt : float
        Output step [s] (default 1 ms).  Results at the grid points are exact for any ``dt``.
    t0 : float
        Time at which station 1 reaches ``x = 0`` of the road [s].
    x0 : array (14,) or (n_cases, 14), optional
        Initial state in the order of :data:`trackmodel.model.STATE_NAMES` (default rest).
        The road is taken as it is at ``t = 0``: features before ``t = 0`` are ignored, and a
        jump of the road exactly at ``t = 0`` acts on ``x0`` (the unit step).
    method : {'exact', 'zoh'}
        ``'zoh'`` holds the inputs constant over each step (the article's rectangular pulses).
    outputs : sequence of str, optional
        Subset of :data:`trackmodel.model.OUTPUT_NAMES` to compute (default all;
        ``'unilateral'``: of :data:`trackmodel.contact.ALL_OUTPUTS`).
    chunk : int
        At most this many cases are simulated together, in ``ceil(n / chunk)`` chunks of nearly
        equal size (each one kernel call; memory beyond the outputs: the modal states every
        64 grid points, :mod:`trackmodel._exact`).  The results do not depend on it, bit for
        bit.
    envelope : float, optional
        Roll on the envelope of a wheel of this radius [m] (> 0) instead of the road itself
        (:meth:`trackmodel.inputs.RoadProfile.envelope`); needs a RoadProfile.
    bridging : float, optional
        Roll on the track-bridging average of the road over this span [m] (0 < span <=
        ``L_1 - L_5``, :meth:`trackmodel.inputs.RoadProfile.bridged`); not with ``envelope``.

    Returns
    -------
    Response
        Named outputs with exact extrema (:class:`trackmodel.timeresp.Response`); the
        contact model's also with its switches.
    """
    check_choice(model, "model", MODELS, error=SolverError)
    plist = [load_params(p) for p in _as_list(params)]
    if envelope is not None or bridging is not None or model != "linear":
        if not isinstance(road, RoadProfile):
            raise InputError(f"road: model={model!r}, envelope and bridging need a "
                             f"RoadProfile; got {type(road).__name__}")
        road = wheel_path(road, envelope, bridging,
                          max_span_m=min(q.L[0] - q.L[-1] for q in plist))
    if model == "unilateral":
        return _unilateral(plist, road, speed_mps, t_end=t_end, dt=dt, t0=t0, x0=x0,
                           method=method, outputs=outputs)
    if method not in ("exact", "zoh"):
        raise field_error("method", method, "'exact' or 'zoh'", error=SolverError)
    cs = _Cases(plist, road, speed_mps, t_end, dt, t0, x0, chunk, outputs, None)
    n = len(cs.plist)
    n_t = int(cs.nt_case[0])
    t = dt * np.arange(n_t)
    Y = np.empty((n, n_t, len(cs.names)))
    Qs, Ks, crs = [], [], []
    for s in range(0, n, cs.chunk):   # the chunks are independent (each writes its rows of Y)
        sl = slice(s, min(s + cs.chunk, n))
        ck, knots, corners = _run_chunk(cs.modal.take(sl), road, cs.plist[sl], cs.speeds[sl],
                                        t, t0, cs.x0_of(sl), cs.include_rate[sl], method,
                                        _shared_modal(cs.plist[sl]), Y[sl])
        Qs.append(ck)
        Ks.append(knots)
        crs.append(corners)
    corners = Corners.concat(crs, range(0, n, cs.chunk))
    return Response(t=t, y=Y, output_names=cs.names, speed_mps=cs.speeds, params=cs.plist,
                    model="linear", method=method, road=road,
                    switches=[_NO_SWITCHES] * n,
                    _exact=_LinearExact(cs.modal, Qs, Ks, cs.chunk, corners, cs.include_rate,
                                        method))


_NO_SWITCHES = np.zeros((0, 4))
_NO_SWITCHES.setflags(write=False)


def _unilateral(plist, road, speed_mps, *, t_end, dt, t0, x0, method, outputs) -> Response:
    """The options of :func:`simulate` that the contact model takes, checked, then its run."""
    if len(plist) != 1:
        raise SolverError(f"params: model='unilateral' takes one parameter set; got "
                          f"{len(plist)} (one call per set)")
    for name, bad, allowed in (("t0", t0 != 0.0, "0 s"), ("method", method != "exact", "'exact'"),
                               ("x0", x0 is not None, "None (rest)")):
        if bad:
            raise rule_error(name, "not supported with model='unilateral'", allowed,
                             error=SolverError)
    if speed_mps is None:
        raise InputError("speed: required for a road profile")
    if t_end is not None and np.ndim(t_end) != 0:
        raise SolverError("t_end: allowed with model='unilateral': one value [s]")
    return contact._simulate(plist[0], road, speed_mps,
                             t_end=None if t_end is None else float(t_end), dt=dt,
                             outputs=outputs)


class _Cases:
    """The cases of a linear run, checked: parameter sets and speeds broadcast, each case's
    grid length, the outputs, the initial states, the inputs' rate switch and the modal data.
    ``per_case``: a :class:`~trackmodel.timeresp.Reduction` (each case may have its own
    ``t_end``, by default its own :func:`default_t_end`), or None (one grid for all)."""

    def __init__(self, plist, road, speed_mps, t_end, dt, t0, x0, chunk, outputs, per_case):
        if isinstance(chunk, bool) or not isinstance(chunk, (int, np.integer)) or chunk < 1:
            raise field_error("chunk", chunk, "an integer >= 1", error=SolverError)
        if isinstance(road, RoadProfile):
            if speed_mps is None:
                raise InputError("speed: required for a road profile")
            speeds = np.atleast_1d(np.asarray(speed_mps, dtype=float))
            for v in speeds:
                check_number(v, "speed", lo=0.0, unit="m/s", error=InputError)
        elif road is None or isinstance(road, StationInputs):
            speeds = np.array([np.nan]) if speed_mps is None else np.atleast_1d(
                np.asarray(speed_mps, dtype=float))
        else:
            raise InputError(f"road: expected a RoadProfile, StationInputs or None, got "
                             f"{type(road)}")
        self.plist, self.speeds = broadcast_cases(plist, speeds)
        n = len(self.plist)
        check_number(dt, "dt", lo=0.0, unit="s", error=SolverError)
        self.t_case = self._t_case(road, t_end, dt, t0, per_case is not None)
        self.nt_case = np.rint(self.t_case / dt).astype(np.int64) + 1
        if np.any(self.nt_case < 2):
            raise SolverError(f"t_end: {self.t_case.min()!r} s is shorter than one step "
                              f"dt={dt!r} s")
        if per_case is not None:
            names = per_case.outputs()
            if not names:
                raise SolverError("reduce: names no output (extrema=..., rms=...)")
        else:
            names = OUTPUT_NAMES if outputs is None else tuple(outputs)
        for nm in names:
            if nm not in OUTPUT_NAMES:
                raise rule_error("outputs", f"unknown output {nm!r}", ', '.join(OUTPUT_NAMES),
                                 error=SolverError)
        self.names = tuple(names)
        if x0 is not None:
            x0 = np.asarray(x0, float)
            if x0.shape[-1] != 14 or x0.ndim > 2 or (x0.ndim == 2 and x0.shape[0] not in (1, n)):
                raise SolverError(f"x0: expected shape (14,) or ({n}, 14), got {x0.shape}")
            x0 = np.broadcast_to(x0, (n, 14))
        self.x0 = x0
        rate = float(road.include_rate) if isinstance(road, StationInputs) else 1.0
        self.include_rate = np.full(n, rate)
        rows = np.array([OUTPUT_NAMES.index(nm) for nm in self.names], dtype=int)
        self.modal = _modal(self.plist, rows)
        self.chunk = -(-n // -(-n // int(chunk)))       # equal chunks of at most `chunk` cases

    def x0_of(self, sl):
        return None if self.x0 is None else self.x0[sl]

    def _t_case(self, road, t_end, dt, t0, per_case: bool) -> np.ndarray:
        """Each case's simulated time [s]."""
        plist, speeds, n = self.plist, self.speeds, len(self.plist)
        is_road = isinstance(road, RoadProfile)
        if t_end is None and per_case:
            t_case = np.array([default_t_end(road if is_road else None,
                                             np.array([v]) if is_road else None,
                                             (p.L[0], p.L[-1]), t0)
                               for p, v in zip(plist, speeds)])
        else:
            if t_end is None:
                Ls = (max(p.L[0] for p in plist), min(p.L[-1] for p in plist))
                t_end = default_t_end(road if is_road else None, speeds if is_road else None,
                                      Ls, t0)
            t_case = np.atleast_1d(np.asarray(t_end, dtype=float))
            if t_case.size != 1 and (not per_case or t_case.size != n):
                raise rule_error("t_end", f"got {t_case.size} values",
                                 "one" + (f" or one per case ({n})" if per_case else ""),
                                 error=SolverError)
            t_case = np.broadcast_to(t_case, (n,))
        for te in np.unique(t_case):
            check_number(te, "t_end", lo=0.0, unit="s", error=SolverError)
        return t_case


def _stream(params, road, speed_mps, red: Reduction, *, t_end=None, dt: float = 1e-3,
            t0: float = 0.0, chunk: int = 256) -> dict:
    """The linear model's streamed reductions (what :func:`trackmodel.sweep.sweep` keeps):
    the kernel tracks them itself and keeps no history, so memory is bounded by ``chunk``,
    not by the number of cases.  Cases of a chunk share one grid up to the longest ``t_end``
    of the chunk; each case's reductions cover its own ``t_end`` only (by default its own
    :func:`default_t_end`), so a case's result does not depend on the other cases.

    Returns ``{"speed_mps", "t_end", "extrema", "rms"}``: arrays (n,) [m/s, s], per output
    ``{"max", "t_max", "min", "t_min"}`` (only ``min``, ``t_min`` for the minima) and the
    RMS per output [unit]."""
    plist = [load_params(p) for p in _as_list(params)]
    cs = _Cases(plist, road, speed_mps, t_end, dt, t0, None, chunk, None, red)
    n = len(cs.plist)
    signs = {nm: ((1.0, "max"), (-1.0, "min")) for nm in red.extrema}
    for nm in red.minima:
        signs.setdefault(nm, ((-1.0, "min"),))
    ext_out = {nm: {key: np.empty(n) for lab in (lb for _, lb in sg)
                    for key in (lab, "t_" + lab)} for nm, sg in signs.items()}
    rms_out = {nm: np.empty(n) for nm in red.rms}
    for s in range(0, n, cs.chunk):   # the chunks are independent
        sl = slice(s, min(s + cs.chunk, n))
        _reduce_chunk(cs.modal.take(sl), cs.plist[sl], road, cs.speeds[sl], cs.nt_case[sl], dt,
                      t0, None, cs.include_rate[sl], cs.names, red, signs, sl, ext_out,
                      rms_out)
    return {"speed_mps": cs.speeds, "t_end": np.asarray(cs.t_case, float), "extrema": ext_out,
            "rms": rms_out}


# -- a given state-space system ------------------------------------------------------------------
__all__ += ["simulate_ss"]


def _modal_system(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray,
                  y_offset: np.ndarray) -> _Modal:
    """Modal data of one given system, as :func:`_modal_one` builds it from a parameter set, but
    without the stability check (an unstable mode grows, exactly)."""
    lam = np.linalg.eigvals(A)
    if np.any(np.abs(lam) <= 1e-12 * np.abs(A).max()):
        raise rule_error("sys", "A has an eigenvalue at zero (a free integrator)",
                         "nonzero eigenvalues", error=SolverError)
    return stack([real_modes(A, B, C, D, y_offset, field="sys")])


def simulate_ss(sys, road: "RoadProfile | StationInputs | None" = None,
                speed_mps: float | None = None, *, L: Sequence[float] | None = None,
                t_end: float | None = None, dt: float = 1e-3, t0: float = 0.0,
                x0: np.ndarray | None = None,
                outputs: Sequence[str] | None = None) -> Response:
    """Exact response of a given state-space system, on the machinery of :func:`simulate`.

    :func:`simulate` builds the consistent model from parameter sets; this runs any system
    ``x' = A x + B u``, ``y = C x + D u (+ y_offset)`` whose inputs are the station heights and
    rates of :data:`trackmodel.model.INPUT_NAMES` (e.g. the article's literal printed models,
    :func:`trackmodel.article.printed_state_space`), as python-control's ``forced_response``
    takes a system.  Same method (modal, first-order hold with every road corner placed
    exactly), so the outputs at the grid points are exact to round-off; unlike :func:`simulate`
    an unstable system is allowed (it grows, just as exactly).  One case per call.

    Parameters
    ----------
    sys : object with ``A``, ``B``, ``C``, ``D``
        ``A`` (n, n) [1/s], ``B`` (n, 10) for the inputs of
        :data:`trackmodel.model.INPUT_NAMES` (SI), ``C`` (ny, n), ``D`` (ny, 10); optional
        ``output_names`` (default ``'y0'``, ``'y1'``, ...) and ``y_offset`` (ny,) [output unit].
        ``A`` must be diagonalisable with no eigenvalue at zero.
    road : RoadProfile, StationInputs or None
        A road over distance [m] (needs ``speed_mps`` and ``L``), time histories under the
        stations, or ``None`` for the free response from ``x0``.
    speed_mps : float, optional
        Vehicle speed [m/s], > 0, for a road profile.
    L : sequence of 5 float, optional
        Station positions [m], forward positive, for a road profile.
    t_end : float, optional
        Simulated time [s], >= ``dt`` (default :func:`default_t_end`: for a road profile long
        enough for every station to cross it and settle, else 6 s).
    dt : float
        Output step [s] (default 1 ms).
    t0 : float
        Time at which station 1 reaches ``x = 0`` of a road profile [s].
    x0 : array (n,), optional
        Initial state (default rest).
    outputs : sequence of str, optional
        Subset of the system's output names (default all).

    Returns
    -------
    Response
        One case: ``t`` [s], ``y`` (1, n_t, n_outputs), named outputs; its ``extrema`` are exact
        between grid points for outputs without feed-through.
    """
    A, B, C, D = (np.atleast_2d(np.asarray(getattr(sys, k), float)) for k in "ABCD")
    nx = A.shape[0]
    if A.shape != (nx, nx) or B.shape != (nx, 2 * N_STATIONS) or C.shape[1] != nx or \
            D.shape != (C.shape[0], 2 * N_STATIONS):
        raise rule_error("sys", f"shapes A {A.shape}, B {B.shape}, C {C.shape}, D {D.shape}",
                         f"A (n, n), B (n, {2 * N_STATIONS}), C (ny, n), D (ny, {2 * N_STATIONS})",
                         error=SolverError)
    all_names = tuple(getattr(sys, "output_names", None) or
                      (f"y{k}" for k in range(C.shape[0])))
    off = np.asarray(getattr(sys, "y_offset", None) if getattr(sys, "y_offset", None) is not None
                     else np.zeros(C.shape[0]), float)
    names = all_names if outputs is None else tuple(outputs)
    for nm in names:
        if nm not in all_names:
            raise rule_error("outputs", f"unknown output {nm!r}", ', '.join(all_names), error=SolverError)
    rows = [all_names.index(nm) for nm in names]
    speed = math.nan
    if isinstance(road, RoadProfile):
        if speed_mps is None or L is None:
            raise InputError("speed, L: required for a road profile")
        speed = float(speed_mps)
        if t_end is None:
            t_end = default_t_end(road, np.array([speed]), (L[0], L[-1]), t0)
        road = road.at_speed(speed, L, t0)
    elif road is not None and not isinstance(road, StationInputs):
        raise InputError(f"road: expected a RoadProfile, StationInputs or None, got {type(road)}")
    if t_end is None:
        t_end = default_t_end(None, None, ())
    check_number(dt, "dt", lo=0.0, unit="s", error=SolverError)
    if not (math.isfinite(t_end) and t_end >= dt):
        raise field_error("t_end", t_end, f"finite and >= one step dt={dt!r} s", unit="s", error=SolverError)
    n_t = int(np.rint(t_end / dt)) + 1
    if x0 is not None:
        x0 = np.asarray(x0, float)
        if x0.shape != (nx,):
            raise SolverError(f"x0: expected shape ({nx},), got {x0.shape}")
        x0 = x0[None]
    t = dt * np.arange(n_t)
    md = _modal_system(A, B, C[rows], D[rows], off[rows])
    include_rate = np.array([float(road.include_rate) if road is not None else 1.0])
    Y = np.empty((1, n_t, len(names)))
    ck, knots, corners = _run_chunk(md, road, [None], np.array([speed]), t, t0, x0,
                                    include_rate, "exact", True, Y)
    return Response(t=t, y=Y, output_names=names, speed_mps=np.array([speed]), params=[sys],
                    model="linear", method="exact", road=road, switches=[_NO_SWITCHES],
                    _exact=_LinearExact(md, [ck], [knots], 1, corners, include_rate, "exact"))

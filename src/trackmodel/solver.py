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
states only every :data:`CHECKPOINT_EVERY` grid indices; :meth:`Response.extrema` rebuilds the
states it needs from them (bit for bit) and refines the extrema inside the steps, also compiled.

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
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from . import _kernel, contact
from ._tools import check_choice, check_number, field_error, rule_error
from .inputs import InputError, RoadProfile, StationInputs, wheel_path
from .model import OUTPUT_NAMES, state_space
from .params import N_STATIONS, VehicleParams, load_params
from .timeresp import ALL_ON, MODELS, Reduction, Response, SolverError, default_t_end

__all__ = ["simulate", "broadcast_cases"]


def _phis(z: np.ndarray):
    """``(e^z, phi1(z), phi2(z))`` with ``phi1 = (e^z - 1)/z`` and ``phi2 = (e^z - 1 - z)/z^2``.

    Differences of ``e^z`` are used where ``|z|`` is large enough for their cancellation error
    (about ``1e-16/|z|`` and ``1e-16/|z|^2``) to stay below 1e-13; Taylor series elsewhere.
    """
    z = np.asarray(z, complex)
    e = np.exp(z)
    with np.errstate(divide="ignore", invalid="ignore"):
        p1 = (e - 1.0) / z
        p2 = (e - 1.0 - z) / (z * z)
    s1 = np.abs(z) < 1e-3
    if np.any(s1):
        zs = z[s1]
        p1[s1] = 1 + zs * (0.5 + zs * (1 / 6 + zs / 24))
    s2 = np.abs(z) < 0.05
    if np.any(s2):
        zs = z[s2]
        p2[s2] = 0.5 + zs * (1 / 6 + zs * (1 / 24 + zs * (1 / 120 + zs * (
            1 / 720 + zs * (1 / 5040 + zs / 40320)))))
    return e, p1, p2


def _phi1(z: np.ndarray) -> np.ndarray:
    """(e^z - 1)/z, accurate near 0 (complex)."""
    return _phis(z)[1]


@dataclass
class _Modal:
    """Modal data of a batch: eigenvalues, input and output matrices in modal coordinates."""

    lam: np.ndarray   # (n, nx)
    Vinv: np.ndarray  # (n, nx, nx)
    Ba: np.ndarray    # (n, nx, 5)  modal input of the height channels
    Bv: np.ndarray    # (n, nx, 5)  modal input of the rate channels
    CV: np.ndarray    # (n, ny, nx) output matrix acting on modal coordinates
    D: np.ndarray     # (n, ny, 10)
    offset: np.ndarray  # (n, ny)

    def take(self, sl) -> "_Modal":
        """The modal data of a subset of cases."""
        return _Modal(*(getattr(self, f)[sl] for f in
                        ("lam", "Vinv", "Ba", "Bv", "CV", "D", "offset")))


@functools.lru_cache(maxsize=4096)
def _modal_one(p: VehicleParams, rows: tuple[int, ...]) -> tuple:
    """Eigen-decomposition of one parameter set, reduced to one mode per conjugate pair.

    Cached across calls (parameter sets are immutable and hashable), so sweeps that simulate
    the same set many times decompose it once.
    """
    ss = state_space(p)
    lam, V = np.linalg.eig(ss.A)
    if np.any(lam.real >= 0):
        worst = lam[np.argmax(lam.real)]
        raise rule_error(f"params {p.name!r}", "the model is not asymptotically stable (eigenvalue "
                         f"{worst.real:.3g}{worst.imag:+.3g}j has real part >= 0)",
                         "all eigenvalues with negative real part", error=SolverError)
    Vinv = np.linalg.inv(V)
    err = np.abs(V @ (lam[:, None] * Vinv) - ss.A).max() / np.abs(ss.A).max()
    if not err < 1e-8:
        raise SolverError(f"params {p.name!r}: state matrix is (nearly) defective; modal "
                          f"reconstruction error {err:.1e} (allowed < 1e-8)")
    # keep one mode of each complex-conjugate pair (weight 2 in the outputs) and the real
    # modes (weight 1): for real inputs the partner's state is the conjugate.
    keep = lam.imag >= 0
    if np.count_nonzero(lam.imag > 0) != np.count_nonzero(lam.imag < 0):
        raise SolverError(f"params {p.name!r}: eigenvalues not in conjugate pairs")
    w = np.where(lam.imag[keep] > 0, 2.0, 1.0)
    rows = list(rows)
    CV = (ss.C[rows] @ V)[:, keep] * w[None, :]
    out = (lam[keep], Vinv[keep], Vinv[keep] @ ss.B, CV, ss.D[rows], ss.y_offset[rows])
    for a in out:
        a.setflags(write=False)
    return out


def _modal(params: Sequence[VehicleParams], rows: np.ndarray) -> _Modal:
    key = tuple(int(r) for r in rows)
    # one decomposition per distinct object (a sweep passes one set many times), then taken
    # per case
    first: dict = {}
    which = np.array([first.setdefault(id(p), len(first)) for p in params], dtype=np.intp)
    uniq = list({id(p): p for p in params}.values())
    if len(uniq) < len(params):
        md = _modal(uniq, rows)
        return _Modal(*(getattr(md, f)[which] for f in
                        ("lam", "Vinv", "Ba", "Bv", "CV", "D", "offset")))
    lam_l = []
    for p in params:
        lam_l.append(_modal_one(p, key))
    # pad to a common number of kept modes with inert modes (lam = -1, no input, no output)
    nk = max(c[0].size for c in lam_l)
    nx = lam_l[0][1].shape[1]
    out = []
    for lam, Vinv, Bm, CV, Dm, off in lam_l:
        pad = nk - lam.size
        if pad:
            lam = np.concatenate([lam, -np.ones(pad)])
            Vinv = np.concatenate([Vinv, np.zeros((pad, nx))])
            Bm = np.concatenate([Bm, np.zeros((pad, Bm.shape[1]))])
            CV = np.concatenate([CV, np.zeros((CV.shape[0], pad))], axis=1)
        out.append((lam, Vinv, Bm, CV, Dm, off))
    lam, Vinv, Bm, CV, Dm, off = (np.array(x) for x in zip(*out))
    return _Modal(lam.astype(complex), Vinv.astype(complex), Bm[:, :, 0::2].astype(complex),
                  Bm[:, :, 1::2].astype(complex), CV.astype(complex), Dm, off)


@dataclass
class _Corners:
    """Corners and jumps of the station inputs of a batch, flattened over cases."""

    case: np.ndarray     # (m,) int   which case
    station: np.ndarray  # (m,) int   which station
    t: np.ndarray        # (m,) time [s]
    ds: np.ndarray       # (m,) slope change [m/s]
    jump: np.ndarray     # (m,) height jump [m]
    step: np.ndarray     # (m,) grid step j with t in (t_j, t_{j+1}]

    @classmethod
    def empty(cls) -> "_Corners":
        i, f = np.zeros(0, int), np.zeros(0)
        return cls(i, i, f, f, f, i)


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


class _LinearExact:
    """The linear model's exact extrema, grid inputs and modes (the strategy a
    :class:`~trackmodel.timeresp.Response` of this solver holds): per chunk of cases, the modal
    states kept as checkpoints (:class:`_Checkpoints`: the homogeneous part of the state) and
    the knots of the road inputs (:class:`_Knots`)."""

    def __init__(self, modal: _Modal, q: list, knots: list, chunk: int, corners: _Corners,
                 include_rate: np.ndarray, method: str):
        self._modal, self._q, self._h, self._chunk = modal, q, knots, chunk
        self._corners, self._include_rate, self.method = corners, include_rate, method

    def u(self, resp) -> np.ndarray:
        """Road inputs (n, n_t, 10) at the grid points, evaluated from the knots."""
        u = np.empty((resp.n_cases, resp.t.size, 2 * N_STATIONS))
        for c, kn in enumerate(self._h):
            h, s, _ = kn.fill(0, resp.t.size)
            h = np.broadcast_to(h, (resp.t.size, s.shape[1], N_STATIONS)) \
                if s.shape[1] > h.shape[1] else h
            sl = slice(c * self._chunk, c * self._chunk + max(h.shape[1], s.shape[1]))
            u[sl, :, 0::2] = np.swapaxes(h, 0, 1)
            u[sl, :, 1::2] = np.swapaxes(s, 0, 1) * self._include_rate[sl, None, None]
        return u

    def mode(self, resp) -> np.ndarray:
        """Every wheel on the ground at every grid point: nothing switches."""
        return np.full((resp.n_cases, resp.t.size), ALL_ON, dtype=np.int64)

    def extrema(self, resp, k: int, n_candidates: int, margin: float) -> dict:
        """:meth:`Response.extrema <trackmodel.timeresp.Response.extrema>` of output column
        ``k``, chunk by chunk of cases (each independent)."""
        n = resp.n_cases
        out = {lab: np.empty(n) for lab in ("max", "t_max", "min", "t_min")}
        for c0 in range(0, n, self._chunk):
            self._extrema_cases(resp, k, c0, min(c0 + self._chunk, n), n_candidates, margin,
                                out)
        return out

    def _extrema_cases(self, resp, k: int, c0: int, c1: int, n_candidates: int,
                       margin: float, out: dict) -> None:
        """Extrema of output column ``k`` for the cases ``c0 <= c < c1``, written in their
        rows of ``out``."""
        m = c1 - c0
        exact = self.method == "exact" and not np.any(self._modal.D[:, k, :])
        t = resp.t
        n_t = t.size
        # one compiled pass over the grid for both signs (rows 0: +y, 1: -y)
        nc = min(int(n_candidates), n_t)
        g_v = np.empty((2, m))
        g_j = np.empty((2, m), np.int64)
        c_v = np.empty((2, m, nc))
        c_j = np.empty((2, m, nc), np.int64)
        _kernel.peaks(resp.y[c0:c1], int(k), np.full(m, n_t, np.int64), g_v, g_j, c_v, c_j)
        for i, (sign, label) in enumerate(((1.0, "max"), (-1.0, "min"))):
            best_v, j = g_v[i].copy(), g_j[i]
            best_t = t[j].copy()
            if exact and n_t > 2:
                cs, st, _, _ = _refine_steps(c_j[i], c_v[i], best_v, margin, np.full(m, n_t))
                if cs.size:
                    qh, h, s = self._stored_state(cs + c0, st)
                    tv, vv = _zoom(self._modal, self._corners, self._include_rate, t,
                                   k, cs + c0, st, sign, qh, h, s)
                    _keep_best(cs, tv, vv, best_v, best_t)
            out[label][c0:c1] = sign * best_v
            out["t_" + label][c0:c1] = best_t

    def _stored_state(self, cs: np.ndarray, step: np.ndarray):
        """Stored modal state, heights and slopes at (cases ``cs``, grid indices ``step``)."""
        nx = self._modal.lam.shape[1]
        q = np.empty((cs.size, nx), complex)
        h = np.empty((cs.size, N_STATIONS))
        s = np.empty((cs.size, N_STATIONS))
        blk, loc = np.divmod(cs, self._chunk)
        for b in np.unique(blk):
            m = blk == b
            q[m] = self._q[b].at(loc[m], step[m])
            h[m], s[m] = self._h[b].at(loc[m], step[m])
        return q, h, s


def _refine_steps(cand, cval, best_v, margin, n_t_case):
    """Virtual cases (case, step) to refine: steps ``cand-1`` and ``cand`` around each candidate
    within ``margin`` of the best grid value (the exact peak exceeds the 1 ms grid peak by about
    1 %), inside the case's own grid ``[0, n_t_case - 1)``.  Also returns, for each, the
    candidate's column and the side (0: the step before the candidate, 1: the one after)."""
    n, nc = cand.shape
    close = cval >= (best_v - margin * np.abs(best_v))[:, None]
    cs = np.repeat(np.arange(n), 2 * nc)
    st = np.stack([cand - 1, cand], axis=2).reshape(-1)
    col = np.tile(np.repeat(np.arange(nc), 2), n)
    side = np.tile([0, 1], n * nc)
    valid = (st >= 0) & (st < n_t_case[cs] - 1) & np.repeat(close.reshape(-1), 2)
    return cs[valid], st[valid], col[valid], side[valid]


def _keep_best(cs, tv, vv, best_v, best_t):
    """Replace the grid best of each case by its best refined value where that is larger."""
    order = np.lexsort((-vv, cs))                   # best first per case
    first = np.unique(cs[order], return_index=True)[1]
    win_c, win_v, win_t = cs[order][first], vv[order][first], tv[order][first]
    better = win_v > best_v[win_c]
    best_v[win_c[better]] = win_v[better]
    best_t[win_c[better]] = win_t[better]


def _zoom(md, cr, include_rate, t, k, cs, step, sign, qh, h, s, n_pts: int = 25,
          n_iter: int = 5):
    """Maximise sign*output k inside steps (virtual cases ``cs``, ``step``) by zooming, in the
    compiled kernel (:func:`trackmodel._kernel.zoom`): ``n_iter`` passes over ``n_pts``
    uniform points, each narrowing the bracket to two spacings around the best point, then
    the best of the last bracket's ends and middle.

    ``qh``, ``h``, ``s`` are the stored homogeneous modal state, heights and slopes at the
    steps' starts.  Returns the times [s] and values of the maxima.
    """
    dt = t[step + 1] - t[step]
    m = cs.size
    frac = np.linspace(0.0, 1.0, n_pts)
    ev = _StepEvaluator(md, cr, include_rate, t, k, cs, step, qh, h, s)
    if ev.hits is None:
        hs = he = np.zeros(m, np.int64)
        e0, e1 = np.zeros(0), np.zeros((0, ev.lam.shape[1]), complex)
        hit = (e0, e0, e0, e0, e0, e1)
    else:
        vi, tau_c, ga, gr, ds, jump = ev.hits
        o = np.argsort(vi, kind="stable")
        hs = np.searchsorted(vi[o], np.arange(m)).astype(np.int64)
        he = np.searchsorted(vi[o], np.arange(m), side="right").astype(np.int64)
        hit = tuple(np.ascontiguousarray(a[o]) for a in (tau_c, ga, gr, ds, jump, ev.u))
    tau_out, val_out = np.empty(m), np.empty(m)
    _kernel.zoom(np.ascontiguousarray(ev.lam), np.ascontiguousarray(ev.w), ev.ya, ev.yr,
                 np.ascontiguousarray(dt, dtype=float), float(sign), frac,
                 int(n_iter), hs, he, *hit, tau_out, val_out)
    return t[step] + tau_out, val_out


class _StepEvaluator:
    """What the compiled zoom (:func:`_zoom`) needs to evaluate a state-only output k exactly at
    ``t_step + tau`` inside steps, for virtual cases.

    Inside a step the state is the homogeneous part, decaying freely from the stored ``q_h``
    and kicked by the corners passed, plus the particular part, linear in time between
    corners (the same split as on the grid, so values at tau = 0 are the grid values)::

        y(tau) = Re sum_m e^{lambda_m tau} (CV_km q_h,m
                                            + sum_c CV_km kick_c,m e^{lambda_m (t_j - t_c)})
                 + G_a (h + s tau + sum_c (ds_c (tau - tau_c) + jump_c)) + G_r (s + sum_c ds_c)

    over the corners c of the step with ``tau > tau_c = t_c - t_j``; ``G_a``, ``G_r`` are the
    particular (static and rate) gains of output k.  One complex exponential per mode and
    point.
    """

    def __init__(self, md, cr, include_rate, t, k, cs, step, qh, h, s):
        # the particular gains ga, gr of output k are per case: computed once per case (a
        # case has several virtual cases, candidates and sides), then spread
        uc, inv = np.unique(cs, return_inverse=True)
        lam_u = md.lam[uc]                                          # (u, nx)
        cv_u = md.CV[uc, k, :]                                      # (u, nx)
        Ba = md.Ba[uc]                                              # (u, nx, 5)
        BvE = md.Bv[uc] * include_rate[uc, None, None]
        lam, cv = lam_u[inv], cv_u[inv]                             # (m, nx)
        self.lam = lam
        self.w = cv * qh                                            # (m, nx)
        ga = (np.einsum("cm,cms->cs", cv_u, -Ba / lam_u[:, :, None])).real[inv]   # (m, 5)
        gr = (np.einsum("cm,cms->cs", cv_u, -BvE / lam_u[:, :, None]
                        - Ba / (lam_u * lam_u)[:, :, None])).real[inv]
        self.ya = np.einsum("cs,cs->c", ga, h) + np.einsum("cs,cs->c", gr, s)   # at tau = 0
        self.yr = np.einsum("cs,cs->c", ga, s)                                  # d/dtau
        self.hits = None
        if cr.case.size:
            n_t = t.size
            key_c = cr.case * n_t + cr.step
            order = np.argsort(key_c, kind="stable")
            key_sorted = key_c[order]
            key_v = cs * n_t + step
            lo = np.searchsorted(key_sorted, key_v, side="left")
            hi = np.searchsorted(key_sorted, key_v, side="right")
            cnt = hi - lo
            if cnt.sum():
                vi = np.repeat(np.arange(cs.size), cnt)             # virtual case of each hit
                ci = order[np.repeat(lo - (np.cumsum(cnt) - cnt), cnt) + np.arange(cnt.sum())]
                c_real, st = cr.case[ci], cr.station[ci]
                lam_c = md.lam[c_real]
                Ba_c = md.Ba[c_real, :, st]
                Bv_c = md.Bv[c_real, :, st] * include_rate[c_real, None]
                ds, jump = cr.ds[ci], cr.jump[ci]
                kick = (ds[:, None] * (Bv_c / lam_c + Ba_c / (lam_c * lam_c))
                        + jump[:, None] * (Bv_c + Ba_c / lam_c))
                tau_c = cr.t[ci] - t[step[vi]]                      # corner inside the step
                self.u = cv[vi] * kick * np.exp(-lam_c * tau_c[:, None])
                self.hits = (vi, tau_c, ga[vi, st], gr[vi, st], ds, jump)


# -- road inputs at the grid points -------------------------------------------------------------
class _Knots:
    """Knots of the station inputs of a chunk of cases and where they fall on the output grid.

    ``TK`` (m, 5, K) knot times [s] with m = n (a road met at each case's speed) or m = 1 (time
    histories shared by all cases), ``ZK`` (5, K) heights [m]; ``jk`` the first grid index with
    ``t_j >= TK`` (a knot acts from that index on, as the corner kicks assume).  Values at grid
    points are computed only inside each station's window of knots, with the arithmetic of
    :func:`trackmodel._tools.pwl_eval` (so they do not depend on how the grid is blocked).
    """

    def __init__(self, t: np.ndarray, n: int, TK: np.ndarray | None, ZK: np.ndarray | None):
        self.t, self.n = t, n
        self.TK, self.ZK = TK, ZK
        if TK is None:
            self.m = 1
            return
        self.m, _, self.K = TK.shape
        self.jk = np.searchsorted(t, TK.reshape(-1)).reshape(TK.shape)   # side='left'
        self.j0 = self.jk[:, :, 0]
        self.j1 = np.searchsorted(t, TK[:, :, -1].reshape(-1), side="right").reshape(
            TK.shape[:2])
        self.z0 = np.broadcast_to(ZK[None, :, 0], self.j0.shape)
        self.ze = np.broadcast_to(ZK[None, :, -1], self.j0.shape)
        self.const = bool(np.any(ZK[:, 0]) or np.any(ZK[:, -1]))
        P = self.m * N_STATIONS
        self._keys = (self.jk.reshape(P, self.K)
                      + (np.arange(P) * (t.size + 1))[:, None]).reshape(-1)
        self._TKf = TK.reshape(P, self.K)

    def _eval(self, p: np.ndarray, j: np.ndarray):
        """Value and right slope of pairs ``p`` (flat (case, station)) at grid indices ``j``
        inside their window of knots."""
        K = self.K
        if K == 1:
            zk = self.ZK[p % N_STATIONS, 0]
            return zk, np.zeros(p.size)
        g = np.searchsorted(self._keys, p * (self.t.size + 1) + j, side="right") - 1
        k = g - p * K                                   # last knot <= t_j
        inside = k < K - 1
        kk = np.minimum(k, K - 2)
        i = p % N_STATIONS
        tk0, tk1 = self._TKf[p, kk], self._TKf[p, kk + 1]
        z0, z1 = self.ZK[i, kk], self.ZK[i, kk + 1]
        dt = tk1 - tk0
        with np.errstate(divide="ignore", invalid="ignore"):
            slope = np.where(dt > 0, (z1 - z0) / np.where(dt > 0, dt, 1.0), 0.0)
        slope = np.where(inside, slope, 0.0)
        val = np.where(inside, z0 + slope * (self.t[j] - tk0), self.ZK[i, K - 1])
        return val, slope

    def fill(self, b0: int, b1: int):
        """Heights and right slopes (b1-b0, n, 5) at grid indices b0..b1-1 (step-major), and
        whether any of them can be nonzero."""
        B, n, m = b1 - b0, self.n, self.m
        H = np.zeros((B, m, N_STATIONS))
        S = np.zeros((B, m, N_STATIONS))
        if self.TK is None:
            return np.broadcast_to(H, (B, n, N_STATIONS)), S, False
        nonzero = False
        if self.const:
            j = np.arange(b0, b1)[:, None, None]
            H = np.where(j < self.j0[None], self.z0[None],
                         np.where(j >= self.j1[None], self.ze[None], 0.0))
            nonzero = True
        lo = np.maximum(self.j0, b0).reshape(-1)
        hi = np.minimum(self.j1, b1).reshape(-1)
        cnt = np.maximum(hi - lo, 0)
        tot = int(cnt.sum())
        if tot:
            p = np.repeat(np.arange(cnt.size), cnt)
            jj = np.repeat(lo - (np.cumsum(cnt) - cnt), cnt) + np.arange(tot)
            v, s = self._eval(p, jj)
            c, i = np.divmod(p, N_STATIONS)
            H[jj - b0, c, i] = v
            S[jj - b0, c, i] = s
            nonzero = True
        if m == 1 and n > 1:
            H = np.ascontiguousarray(np.broadcast_to(H, (B, n, N_STATIONS)))
            S = np.ascontiguousarray(np.broadcast_to(S, (B, n, N_STATIONS)))
        return H, S, nonzero

    def at(self, cs: np.ndarray, js: np.ndarray):
        """Heights and right slopes (m, 5) at (cases ``cs``, grid indices ``js``)."""
        h = np.zeros((cs.size, N_STATIONS))
        s = np.zeros((cs.size, N_STATIONS))
        if self.TK is None or cs.size == 0:
            return h, s
        c = cs if self.m > 1 else np.zeros_like(cs)
        p = (c[:, None] * N_STATIONS + np.arange(N_STATIONS)).reshape(-1)
        j = np.repeat(js, N_STATIONS)
        j0, j1 = self.j0.reshape(-1)[p], self.j1.reshape(-1)[p]
        hf, sf = h.reshape(-1), s.reshape(-1)
        before, after = j < j0, j >= j1
        hf[before] = self.z0.reshape(-1)[p[before]]
        hf[after] = self.ze.reshape(-1)[p[after]]
        ins = ~before & ~after
        hf[ins], sf[ins] = self._eval(p[ins], j[ins])
        return h, s


def _chunk_knots(road, plist, speeds, t, t0) -> tuple[_Knots, _Corners]:
    """Knots of the inputs of a chunk and their corners."""
    n = len(plist)
    if road is None:
        return _Knots(t, n, None, None), _Corners.empty()
    if isinstance(road, RoadProfile):
        L = np.array([p.L for p in plist])                       # (n, 5)
        d = L[:, :1] - L                                         # distance behind station 1
        K = road.x.size
        TK = t0 + (road.x[None, None, :] + d[:, :, None]) / speeds[:, None, None]   # (n, 5, K)
        ZK = np.broadcast_to(road.z, (N_STATIONS, K))
    else:
        # shared time histories: evaluated once per station
        TKs = [road.t[i] for i in range(N_STATIONS)]
        ZKs = [road.z[i] for i in range(N_STATIONS)]
        K = max(tk.size for tk in TKs)
        TK = np.empty((1, N_STATIONS, K))
        ZK = np.empty((N_STATIONS, K))
        for i in range(N_STATIONS):   # pad by repeating the last knot (no corner, no jump)
            TK[0, i] = np.concatenate([TKs[i], np.full(K - TKs[i].size, TKs[i][-1])])
            ZK[i] = np.concatenate([ZKs[i], np.full(K - ZKs[i].size, ZKs[i][-1])])
    return _Knots(t, n, TK, ZK), _knot_corners(TK, ZK[None], t, n)


def _knot_corners(TK: np.ndarray, ZK: np.ndarray, t: np.ndarray, n: int) -> _Corners:
    """Corners of piecewise-linear histories with knots TK (m, 5, K), ZK (1, 5, K)."""
    m, _, K = TK.shape
    if K == 1:
        return _Corners.empty()
    ZKb = np.broadcast_to(ZK, TK.shape)
    # corners: slope change and jump at every knot, per (case, station)
    with np.errstate(divide="ignore", invalid="ignore"):
        hk = np.diff(TK, axis=2)
        seg = np.where(hk > 0, np.diff(ZKb, axis=2) / np.where(hk > 0, hk, 1.0), 0.0)
    zero = np.zeros(TK.shape[:2] + (1,))
    is_jump_seg = hk == 0
    # left and right slope at each knot: slope of the nearest positive-length segment
    left = np.concatenate([zero, seg], axis=2)      # segment ending at knot k
    right = np.concatenate([seg, zero], axis=2)     # segment starting at knot k
    jump = np.concatenate([np.where(is_jump_seg, np.diff(ZKb, axis=2), 0.0), zero], axis=2)
    # a jump is two knots at one time: its first knot carries the jump and the left slope, its
    # second the right slope; give the whole change to the first knot.
    first_of_jump = np.concatenate([is_jump_seg, np.zeros_like(zero, bool)], axis=2)
    second_of_jump = np.concatenate([np.zeros_like(zero, bool), is_jump_seg], axis=2)
    nxt_right = np.concatenate([right[:, :, 1:], zero], axis=2)
    ds = np.where(first_of_jump, nxt_right - left, np.where(second_of_jump, 0.0, right - left))
    keep = (TK > t[0]) & (TK <= t[-1]) & ((ds != 0) | (jump != 0))
    keep |= (TK == t[0]) & (jump != 0)
    cc, ss, kk = np.nonzero(keep)
    tc = TK[cc, ss, kk]
    dsk = np.where(tc == t[0], 0.0, ds[cc, ss, kk])   # the slope at t = 0 is in ar already
    jk = jump[cc, ss, kk]
    step = np.searchsorted(t, tc, side="left") - 1
    if m == 1 and n > 1:   # shared inputs: repeat for every case
        reps = len(cc)
        cc = np.repeat(np.arange(n), reps)
        ss, tc, dsk, jk, step = (np.tile(a, n) for a in (ss, tc, dsk, jk, step))
    return _Corners(cc, ss, tc, dsk, jk, step)


# -- the recurrence ------------------------------------------------------------------------------
def _shared_modal(plist: Sequence[VehicleParams]) -> bool:
    p0 = plist[0]
    return all(p is p0 or p == p0 for p in plist[1:])


_NO_REDUCTION = (np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 1)),
                 np.zeros((0, 1), np.int64), np.zeros(0, np.int64), np.zeros((0, 1)))
_NO_STATES = np.zeros((1, 1, 1))
_NO_TRACK = (np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 1)), np.zeros((0, 1)),
             np.zeros((0, 1, 1)), np.zeros((0, 1, 1), np.int64))
_NO_KNOTS = (np.zeros((1, N_STATIONS, 1)), np.zeros((N_STATIONS, 1)),
             np.zeros((1, N_STATIONS, 1), np.int64), np.zeros((1, N_STATIONS), np.int64))

CHECKPOINT_EVERY = 64
"""Grid indices between the modal states a response keeps (the states in between are rebuilt
on demand by :class:`_Checkpoints`, bit for bit)."""


@dataclass
class _Checkpoints:
    """Modal states of a chunk kept every ``every`` grid indices, and what it takes to rebuild
    the state at any grid index from them: the same decay, flush and corner kicks as the
    kernel, in the same order (:func:`trackmodel._kernel.restate`), so the same numbers, bit
    for bit, as a state stored at every grid index (which for the 200-speed, 6 s, 1 ms sweep
    would be 173 MB written per call; these are 2.7 MB)."""

    Q: np.ndarray            # (n_t // every + 1, n, 2 nx) float: re, im of each mode
    every: int
    t: np.ndarray
    modal: tuple             # the kernel's modal coefficients (_Engine.kmodal)
    c_start: np.ndarray      # each case's first corner
    corners: tuple           # the kernel's corners (_Engine.kcorners)

    def at(self, cs: np.ndarray, step: np.ndarray) -> np.ndarray:
        """Modal states (m, nx) complex at (cases ``cs`` of the chunk, grid indices ``step``)."""
        out = np.empty((cs.size, self.Q.shape[2]))
        _kernel.restate(self.Q, int(self.every), np.ascontiguousarray(cs, dtype=np.int64),
                        np.ascontiguousarray(step, dtype=np.int64), self.t, self.modal,
                        self.c_start, self.corners, out)
        return out.view(complex)


class _Engine:
    """The kernel's data for one chunk of cases (:func:`trackmodel._kernel.recur_outputs`).

    ``exact`` and ``zoh`` run the same recurrence with other coefficients: the state is split
    into a particular part that follows the local linear input, through real gains, and a
    homogeneous part that decays freely, ``q_j = e^{lambda dt} q_{j-1}``, and is kicked where
    the input's slope or height changes (module docstring).  For ``exact`` the particular
    part is the polynomial solution of the differential equation and a corner at ``t_c``
    kicks by ``(ds K_S + jump K_J) e^{lambda (t_j - t_c)}``.  For ``zoh`` (the input sampled
    at ``t_{j-1}`` and held over the step, ``q_j = e^{lambda dt} q_{j-1} + dt phi1(lambda dt)
    B u_{j-1}``) the particular part of that recurrence for samples of a line of slope ``s``
    is ``-(B_a h + B_v s)/lambda - B_a s/(lambda^2 phi1(lambda dt))`` (the exact one with
    ``phi1`` set to 1), and a corner inside ``(t_{j-1}, t_j]`` kicks at ``t_j`` by the change of
    that particular part there: ``ds K_S' + (jump + ds (t_j - t_c)) K_J'`` with ``K_S' = B_v /
    lambda + B_a / (lambda^2 phi1)`` and ``K_J' = B_a/lambda`` (no rate impulse: the held rate
    input is the slope, not the derivative of the held height).
    """

    def __init__(self, md: _Modal, knots: _Knots, corners: _Corners, include_rate, t, x0,
                 method: str, shared: bool):
        n, nx = md.lam.shape
        self.knots, self.t, self.n = knots, t, n
        dt = float(t[1] - t[0])
        lam = md.lam
        BvE = md.Bv * include_rate[:, None, None]   # rate input switched off if asked
        phi = np.exp(lam * dt)
        cc = corners.case
        ss, tc, dc, jc, step = corners.station, corners.t, corners.ds, corners.jump, corners.step
        q = np.zeros((n, nx), complex)
        if x0 is not None:
            q += np.einsum("cmk,ck->cm", md.Vinv, x0)
        at0 = step < 0
        if np.any(at0):   # a jump at t = 0: its rate impulse acts on x0
            np.add.at(q, cc[at0], BvE[cc[at0], :, ss[at0]] * jc[at0][:, None])
        h0, s0 = knots.at(np.arange(n), np.zeros(n, int))
        inside = ~at0
        ci, si = cc[inside], ss[inside]
        fa0 = (np.einsum("cms,cs->cm", md.Ba, h0) + np.einsum("cms,cs->cm", BvE, s0))
        fr0 = np.einsum("cms,cs->cm", md.Ba, s0)
        c_t, c_jump = tc[inside], jc[inside]
        if method == "exact":
            # x = x_p + x_h: x_p follows the local linear input (polynomial), x_h decays freely
            # between corners and is kicked at each corner so that x stays continuous.
            q = q - _particular(lam, fa0, fr0)
            # kick of a unit slope change and of a unit jump, per (case, mode, station)
            KS = BvE / lam[:, :, None] + md.Ba / (lam * lam)[:, :, None]
            KJ = BvE + md.Ba / lam[:, :, None]
            # outputs: homogeneous part through the modal output matrix, particular part
            # through real gains (static gain -C A^-1 B for the heights, its rate counterpart)
            GA = (md.CV @ (-md.Ba / lam[:, :, None])).real                        # (n, ny, 5)
            GR = (md.CV @ (-BvE / lam[:, :, None] - md.Ba / (lam * lam)[:, :, None])).real
        else:
            # zero-order hold: the particular part of the sampled recurrence (class docstring);
            # a corner acts at the grid point after it, with the height change there
            l2p = lam * lam * _phi1(lam * dt)
            q = q + fa0 / lam + fr0 / l2p
            KS = BvE / lam[:, :, None] + md.Ba / l2p[:, :, None]
            KJ = md.Ba / lam[:, :, None]
            GA = (md.CV @ (-md.Ba / lam[:, :, None])).real
            GR = (md.CV @ (-BvE / lam[:, :, None] - md.Ba / l2p[:, :, None])).real
            t_next = t[step[inside] + 1]
            c_jump = c_jump + dc[inside] * (t_next - c_t)
            c_t = t_next
        # the kernel computes the kicks itself, corner by corner in (case, step) order
        order = np.lexsort((step[inside], ci))
        self.c_step = np.ascontiguousarray(step[inside][order], dtype=np.int64)
        self.c_st = np.ascontiguousarray(si[order], dtype=np.int64)
        self.c_ds = np.ascontiguousarray(dc[inside][order], dtype=float)
        self.c_jump = np.ascontiguousarray(c_jump[order], dtype=float)
        self.c_t = np.ascontiguousarray(c_t[order], dtype=float)
        cs_sorted = ci[order]
        self.c_start = np.searchsorted(cs_sorted, np.arange(n)).astype(np.int64)
        self.c_ptr = self.c_start.copy()       # advanced by the kernel as it goes
        self.c_end = np.searchsorted(cs_sorted, np.arange(n), side="right").astype(np.int64)
        self.KS = (np.ascontiguousarray(KS.real), np.ascontiguousarray(KS.imag))
        self.KJ = (np.ascontiguousarray(KJ.real), np.ascontiguousarray(KJ.imag))
        self.lam_ri = (np.ascontiguousarray(lam.real), np.ascontiguousarray(lam.imag))
        # the kernel's layout: cases innermost, (modes, cases)
        self.phi_T = (np.ascontiguousarray(phi.real.T), np.ascontiguousarray(phi.imag.T))
        GA = GA + md.D[:, :, 0::2]                       # direct feed-through (track forces)
        GR = GR + md.D[:, :, 1::2] * include_rate[:, None, None]
        W = np.empty((n, 2 * nx, md.CV.shape[1]))
        W[:, 0::2, :] = np.swapaxes(md.CV.real, 1, 2)
        W[:, 1::2, :] = -np.swapaxes(md.CV.imag, 1, 2)
        # cases last (innermost in the kernel's loops): (2 nx, ny, nw), (5, ny, nw), (ny, nw),
        # with nw = 1 for parameters shared by all cases
        sh = slice(0, 1) if shared else slice(None)
        self.kW = np.ascontiguousarray(np.transpose(W[sh], (1, 2, 0)))
        self.kGA = np.ascontiguousarray(np.transpose(GA[sh], (2, 1, 0)))
        self.kGR = np.ascontiguousarray(np.transpose(GR[sh], (2, 1, 0)))
        self.koff = np.ascontiguousarray(np.asarray(md.offset[sh], dtype=float).T)
        # the rows of W that are not zero for some output and case, and the modes that are
        # complex in some case or whose imaginary part some output reads: the kernel keeps the
        # imaginary part of the others at 0 (for a real mode it is round-off of the complex
        # eigenvectors, read by no output and, as the zoom's e^{lambda tau} is real, by no
        # extremum) and skips the exact zeros of W
        self.k_rows = np.flatnonzero(np.any(self.kW != 0.0, axis=(1, 2))).astype(np.int64)
        self.k_cplx = np.ascontiguousarray(np.any(self.phi_T[1] != 0.0, axis=1)
                                           | np.any(self.kW[1::2] != 0.0, axis=(1, 2)))
        # the kernel's data as tuples (_kernel_jit.recur): the modal coefficients and the
        # corners (sorted by case, then step)
        self.kmodal = (*self.phi_T, *self.KS, *self.KJ, *self.lam_ri, self.k_cplx)
        self.kcorners = (self.c_end, self.c_step, self.c_st, self.c_ds, self.c_jump, self.c_t)
        # the running state, (2 nx, n): rows re, im of each mode, cases innermost
        self.qcur = np.ascontiguousarray(np.ascontiguousarray(q).view(np.float64).T)
        self.qcur[1::2][~self.k_cplx] = 0.0
        ny = md.CV.shape[1]
        self.ybuf = np.empty((max(1, min(32, 32768 // max(ny * n, 1))), ny, n))

    def run(self, Yc: np.ndarray | None, b0: int, Q: np.ndarray | None = None, every: int = 1,
            red=None, nsteps: int | None = None, track=None) -> None:
        """Advance the grid indices b0..b0+B-1 (B = ``Yc.shape[1]``), writing
        ``Yc`` (n, B, ny) with the outputs, continuing from the previous call's states (blocks
        in order from b0 = 0).  The road inputs are evaluated in the kernel from the knots.
        ``Q`` receives states: with ``every = 1``, (B, n, nx) complex, the states of the block;
        with ``every = K > 1``, (n_t // K + 1, n, nx), the states at the grid indices that are
        multiples of K (checkpoints, :class:`_Checkpoints`); ``None``: no states kept.
        ``red``: running reductions updated in place, ``(k, sign, best_v, best_j, rms_k,
        sumsq, n_t_case)`` (output columns and signs of grid extremes, their best values and
        indices (m, n), output columns of sums of squares and the sums (r, n), each case's
        grid length).  ``Yc`` ``None``: no outputs written (``nsteps`` grid indices advanced).
        ``track``: ``(k, sign, P1, P2, CV, CJ)``, output columns and signs (p,) whose ``nc``
        largest grid local maxima per case are kept in ``CV``, ``CJ`` (p, nc, n) (values,
        grid indices; ``P1``, ``P2`` (p, n) the last two values, ``-inf`` at the start)."""
        if red is None:
            if not hasattr(self, "_ntc_all"):
                self._ntc_all = np.full(self.n, np.iinfo(np.int64).max)
            red = _NO_REDUCTION[:6] + (self._ntc_all,)
        kn = self.knots
        has_input = kn.TK is not None
        if not hasattr(self, "kroad"):
            if has_input:
                nl, _, K = kn.TK.shape
                ZK = np.ascontiguousarray(kn.ZK, dtype=float)
                # events: each (station, lane) at its knots' grid indices and past its last
                # knot, sorted by grid index (the segment can change only there)
                evj = np.concatenate([kn.jk, kn.j1[:, :, None]], axis=2)   # (nl, 5, K + 1)
                evl, evs, _ = np.indices(evj.shape)
                o = np.argsort(evj.reshape(-1), kind="stable")
                self.kroad = (np.ascontiguousarray(kn.TK, dtype=float), ZK,
                              np.ascontiguousarray(kn.jk, dtype=np.int64),
                              np.ascontiguousarray(kn.j1, dtype=np.int64),
                              np.full((N_STATIONS, nl), -1, np.int64),     # knot index
                              np.repeat(ZK[:, :1], nl, axis=1),            # z0 (before knots)
                              np.zeros((N_STATIONS, nl)), np.zeros((N_STATIONS, nl)),  # slope, t0
                              np.zeros((N_STATIONS, nl), np.int64),        # [0, 0]: next event
                              np.ascontiguousarray(evj.reshape(-1)[o], dtype=np.int64),
                              np.ascontiguousarray(evs.reshape(-1)[o], dtype=np.int64),
                              np.ascontiguousarray(evl.reshape(-1)[o], dtype=np.int64),
                              *self._road_terms(max(nl, self.kW.shape[2])))
            else:
                ev = np.zeros(0, np.int64)
                self.kroad = _NO_KNOTS + (np.full((N_STATIONS, 1), -1, np.int64),
                                          *np.zeros((3, N_STATIONS, 1)),
                                          np.zeros((N_STATIONS, 1), np.int64), ev, ev, ev,
                                          *self._road_terms(1))
        qmode = 0 if Q is None else int(every)
        Qv = _NO_STATES if Q is None else Q.view(np.float64)
        if nsteps is None:
            nsteps = Yc.shape[1]
        if track is None:
            track = _NO_TRACK
        _kernel.recur_outputs(_NO_STATES if Yc is None else Yc, Qv, qmode, self.t, int(b0),
                              int(nsteps), int(self.t.size), Yc is not None, bool(has_input),
                              self.ybuf, (self.qcur, self.c_ptr), self.kmodal, self.kcorners,
                              (self.kW, self.kGA, self.kGR, self.koff, self.k_rows),
                              self.kroad, red, track)

    def _road_terms(self, na: int) -> tuple:
        """The kernel's road terms between events (:func:`trackmodel._kernel.recur_outputs`,
        step 5), per output and slot (a case, or one slot shared by all cases): their value at
        the slot's last event ``RA`` (road terms and offset), their rate ``RS`` and the
        event's time ``TR`` [s]."""
        ny = self.kW.shape[1]
        return np.zeros((ny, na)), np.zeros((ny, na)), np.zeros(na)

    def checkpoints(self, Qck: np.ndarray, every: int) -> "_Checkpoints":
        """What :meth:`Response.extrema` needs to rebuild the states from the checkpoints
        ``Qck`` (every ``every`` grid indices) written by :meth:`run`."""
        return _Checkpoints(Qck.view(np.float64), every, self.t, self.kmodal, self.c_start,
                            self.kcorners)


def _as_list(x) -> list:
    if x is None:
        return [None]
    if isinstance(x, (VehicleParams, str, RoadProfile, StationInputs)) or np.ndim(x) == 0:
        return [x]
    return list(x)


def _particular(lam: np.ndarray, fa: np.ndarray, fr: np.ndarray) -> np.ndarray:
    """Modal particular solution for an input linear in time.

    For ``q' = lam q + fa + fr (t - t_j)`` (``fa`` the modal input at ``t_j``, ``fr`` its
    slope) the polynomial solution at ``t_j`` is ``-fa/lam - fr/lam^2``.
    """
    return -fa / lam - fr / (lam * lam)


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
        :data:`CHECKPOINT_EVERY` grid points).  The results do not depend on it, bit for bit.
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
        corners.case = corners.case + s
        Qs.append(ck)
        Ks.append(knots)
        crs.append(corners)
    corners = _Corners(*(np.concatenate([getattr(c, f) for c in crs])
                         for f in ("case", "station", "t", "ds", "jump", "step")))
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


def _run_chunk(md, road, pl, speeds, t, t0, x0, include_rate, method, shared, Y):
    """One kernel call over the whole grid ``t`` for a chunk of cases: writes the outputs in
    ``Y`` (n, n_t, ny) and returns the modal states kept as checkpoints, the knots and the
    corners of the inputs (what :class:`_LinearExact` reads)."""
    knots, corners = _chunk_knots(road, pl, speeds, t, t0)
    eng = _Engine(md, knots, corners, include_rate, t, x0, method, shared)
    K = CHECKPOINT_EVERY
    Q = np.empty(((t.size - 1) // K + 1, len(pl), md.lam.shape[1]), complex)
    eng.run(Y, 0, Q, K)
    return eng.checkpoints(Q, K), knots, corners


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


def _reduce_chunk(md, pl, road, speeds, ntc, dt, t0, x0, ir, names, red, signs, sl, ext_out,
                  rms_out) -> None:
    """One kernel call over a chunk's grid: grid extremes of every (output, sign), the ``nc``
    largest grid local maxima of the exact ones and the sums of squares, tracked in the
    kernel; the modal states kept as checkpoints only, rebuilt where the candidates are
    refined exactly (as :meth:`Response.extrema` does).  Writes the rows ``sl`` of
    ``ext_out`` and ``rms_out``."""
    m = len(pl)
    nc = int(red.n_candidates)
    n_t = int(ntc.max())
    t = dt * np.arange(n_t)
    knots, corners = _chunk_knots(road, pl, speeds, t, t0)
    eng = _Engine(md, knots, corners, ir, t, x0, "exact", _shared_modal(pl))
    # (output name, column, exact, sign, label) of every tracked extremum
    pairs = []
    for nm, sg in signs.items():
        k = names.index(nm)
        exact = not np.any(md.D[:, k, :]) and n_t > 2
        pairs += [(nm, k, exact, sign, label) for sign, label in sg]
    ex = [i for i, pr in enumerate(pairs) if pr[2]]
    kred = (np.array([pr[1] for pr in pairs], np.int64),
            np.array([pr[3] for pr in pairs], float),
            np.full((len(pairs), m), -np.inf),
            np.zeros((len(pairs), m), np.int64),
            np.array([names.index(nm) for nm in red.rms], np.int64),
            np.zeros((len(red.rms), m)),
            np.ascontiguousarray(ntc, dtype=np.int64))
    track = (np.array([pairs[i][1] for i in ex], np.int64),
             np.array([pairs[i][3] for i in ex], float),
             np.full((len(ex), m), -np.inf),
             np.full((len(ex), m), -np.inf),
             np.full((len(ex), nc, m), -np.inf),
             np.zeros((len(ex), nc, m), np.int64))
    K = CHECKPOINT_EVERY
    Qck = np.empty(((n_t - 1) // K + 1, m, md.lam.shape[1]), complex)
    eng.run(None, 0, Qck, K, red=kred, nsteps=n_t, track=track)
    ck = eng.checkpoints(Qck, K)
    rows = np.arange(m)
    for i, (nm, k, exact, sign, label) in enumerate(pairs):
        best_v = kred[2][i].copy()
        best_t = t[kred[3][i]]
        if exact:
            e = ex.index(i)
            cand, cval = track[5][e].T.copy(), track[4][e].T.copy()
            # fewer than nc local maxima: repeat the best one (as _kernel.peaks)
            bi = np.argmax(cval, axis=1)
            fin = np.isfinite(cval)
            cand = np.where(fin, cand, cand[rows, bi][:, None])
            cval = np.where(fin, cval, cval[rows, bi][:, None])
            cs, st, _, _ = _refine_steps(cand, cval, best_v, red.margin, ntc)
            if cs.size:
                qh = ck.at(cs, st)             # the state at st, rebuilt from a checkpoint
                h, s_ = knots.at(cs, st)
                tv, vv = _zoom(md, corners, ir, t, k, cs, st, sign, qh, h, s_)
                _keep_best(cs, tv, vv, best_v, best_t)
        ext_out[nm][label][sl] = sign * best_v
        ext_out[nm]["t_" + label][sl] = best_t
    for i, nm in enumerate(red.rms):
        rms_out[nm][sl] = np.sqrt(kred[5][i] / ntc)


# -- a given state-space system ------------------------------------------------------------------
__all__ += ["simulate_ss"]


def _modal_system(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray,
                  y_offset: np.ndarray) -> _Modal:
    """Modal data of one given system, as :func:`_modal_one` builds it from a parameter set, but
    without the stability check (an unstable mode grows, exactly)."""
    lam, V = np.linalg.eig(A)
    scale = np.abs(A).max()
    if np.any(np.abs(lam) <= 1e-12 * scale):
        raise rule_error("sys", "A has an eigenvalue at zero (a free integrator)",
                         "nonzero eigenvalues", error=SolverError)
    Vinv = np.linalg.inv(V)
    err = np.abs(V @ (lam[:, None] * Vinv) - A).max() / scale
    if not err < 1e-8:
        raise SolverError(f"sys: A is (nearly) defective; modal reconstruction error {err:.1e} "
                          "(allowed < 1e-8)")
    if np.count_nonzero(lam.imag > 0) != np.count_nonzero(lam.imag < 0):
        raise SolverError("sys: eigenvalues of A not in conjugate pairs")
    keep = lam.imag >= 0
    w = np.where(lam.imag[keep] > 0, 2.0, 1.0)
    Bm = (Vinv[keep] @ B)[None]
    return _Modal(lam[keep][None].astype(complex), Vinv[keep][None].astype(complex),
                  Bm[:, :, 0::2].astype(complex), Bm[:, :, 1::2].astype(complex),
                  ((C @ V)[:, keep] * w[None, :])[None].astype(complex), D[None],
                  y_offset[None])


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

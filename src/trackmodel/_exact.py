"""The linear model's exact engine: the station inputs on the output grid (from
:mod:`trackmodel.roadgrid`), the modal recurrence's data for the compiled kernel
(:mod:`trackmodel._kernel`), the checkpoints it keeps, and the exact extrema between grid
points (the zoom inside a step).

Private: :mod:`trackmodel.solver` (the method is in its docstring) builds its responses and
streamed reductions on it, from the modal data of the cases (``md``, a
:class:`trackmodel.modal.ModalBatch`: eigenvalues, modal input and output matrices, one row per
case); it imports no model.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from . import _kernel
from .inputs import RoadProfile
from .modal import phis
from .params import N_STATIONS, VehicleParams
from .roadgrid import Corners, GridKnots, history_knots, knot_corners, knot_times, \
    station_offsets
from .timeresp import ALL_ON

class _LinearExact:
    """The linear model's exact extrema, grid inputs and modes (the strategy a
    :class:`~trackmodel.timeresp.Response` of this solver holds): per chunk of cases, the modal
    states kept as checkpoints (:class:`_Checkpoints`: the homogeneous part of the state) and
    the knots of the road inputs (:class:`GridKnots`)."""

    def __init__(self, modal, q: list, knots: list, chunk: int, corners: Corners,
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
        vi, ci = cr.in_steps(cs, step, t.size)     # the corners inside the steps
        if vi.size:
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


def _chunk_knots(road, plist, speeds, t, t0) -> tuple[GridKnots, Corners]:
    """Knots of the inputs of a chunk and their corners."""
    n = len(plist)
    if road is None:
        return GridKnots(t, n, None, None), Corners.empty()
    if isinstance(road, RoadProfile):
        off = station_offsets([p.L for p in plist])                     # (n, 5)
        TK = knot_times(road.x, off, speeds, t0)                        # (n, 5, K)
        ZK = np.broadcast_to(road.z, (N_STATIONS, road.x.size))
    else:   # shared time histories: evaluated once per station
        TK, ZK = history_knots(road.t, road.z)
    return GridKnots(t, n, TK, ZK), knot_corners(TK, ZK[None], t, n)


# -- the recurrence ------------------------------------------------------------------------------
def _shared_modal(plist: Sequence[VehicleParams]) -> bool:
    p0 = plist[0]
    return all(p is p0 or p == p0 for p in plist[1:])


_NO_REDUCTION = (np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 1)),
                 np.zeros((0, 1), np.int64), np.zeros(0, np.int64), np.zeros((0, 1)))
_NO_STATES = np.zeros((1, 1, 1))
_NO_TRACK = (np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 1)), np.zeros((0, 1)),
             np.zeros((0, 1, 1)), np.zeros((0, 1, 1), np.int64))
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

    def __init__(self, md, knots: GridKnots, corners: Corners, include_rate, t, x0,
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
            l2p = lam * lam * phis(lam * dt)[1]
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
            nl = kn.m if has_input else 1
            self.kroad = kn.kernel_road() + self._road_terms(max(nl, self.kW.shape[2])
                                                             if has_input else 1)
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


def _particular(lam: np.ndarray, fa: np.ndarray, fr: np.ndarray) -> np.ndarray:
    """Modal particular solution for an input linear in time.

    For ``q' = lam q + fa + fr (t - t_j)`` (``fa`` the modal input at ``t_j``, ``fr`` its
    slope) the polynomial solution at ``t_j`` is ``-fa/lam - fr/lam^2``.
    """
    return -fa / lam - fr / (lam * lam)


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

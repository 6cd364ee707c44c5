r"""Compiled kernel (numba) of the solver's modal recurrence, fused with its outputs.

The same arithmetic as :class:`trackmodel.solver._Engine` (``states`` then ``outputs``), case by
case instead of step by step, in real arithmetic (a complex mode as two reals):

* ``q_j = e^{lambda dt} q_{j-1} + sum_c (ds_c K_S + jump_c K_J) e^{lambda (t_j - t_c)}`` over
  the corners ``c`` of the step ``(t_{j-1}, t_j]`` (the kicks of the module docstring of
  :mod:`trackmodel.solver`, computed here on the fly instead of as a (corners, modes) array);
* ``y_j = W^T [Re q_j, Im q_j] + G_A^T h_j + G_R^T s_j + offset``.

Results equal the numpy path's to round-off (the sums run in another order); the tests compare
them (``tests/test_kernel.py``).

Which path runs (:func:`backend`): ``TRACKMODEL_KERNEL=numpy`` (environment) forces the
pure-numpy reference path; ``numba`` uses this kernel whenever numba can be imported; ``auto``
(default) uses it for calls large enough to pay for loading numba (:data:`AUTO_MIN_WORK`, a
rule on the call alone, so results never depend on what a process ran before).  Without numba,
the numpy path runs, silently.  numba is imported lazily, so importing trackmodel does not pay for it.

Compilation is cached on disk (``cache=True``): in ``NUMBA_CACHE_DIR`` if set, else in
``__pycache__`` next to this file when that directory is writable (an editable install), else
in numba's user-wide cache (``~/.cache/numba`` for a read-only site-packages); where no cache
can be written it compiles in memory on each process's first call (4-17 s measured).
"""
from __future__ import annotations

import os

import numpy as np

__all__ = ["backend", "recur_outputs", "ride_power"]

_STATE: dict = {}
TILE = 16
FLUSH = 1e-250
"""A decayed modal state below this [state unit] is set to zero.  Without it a decaying mode
sinks into subnormal numbers and stays at the smallest one (5e-324 times a factor above 1/2
rounds back to itself), and every operation on it costs about a hundred cycles: 12 % of the
states of the 200-speed hill sweep, and most of the kernel's time.  The change is below 1e-250
absolute, far below round-off of any output."""
"""Cases advanced together, step by step (a tile's rows of the state are 2.3 kB)."""


def _build():
    """Compile (or load from the cache) the kernel; ``None`` if numba is not importable."""
    try:
        import numba
    except Exception:          # not installed or broken: the numpy path is the fallback
        return None

    def make(cache: bool):
        @numba.njit(cache=cache, nogil=True, boundscheck=False)
        def recur(Qf, Yc, qcur, phr, phi, ptr, cend, cstep, cst, cds, cjump, ctc,
                  KSr, KSi, KJr, KJi, lamr, lami, t, b0, W, GA, GR, off, H, S, has_input,
                  TK, ZK, JK, J1, kp, write_hs, red_k, red_sign, best_v, best_j, rms_k,
                  sumsq, ntc):
            B = Qf.shape[0]
            n = Qf.shape[1]
            nx = phr.shape[1]
            ny = W.shape[2]
            nw = W.shape[0]
            ns = GA.shape[1]
            yb = np.empty(ny)
            hv = np.empty(ns)
            sv = np.empty(ns)
            nk = ZK.shape[1]
            mk = TK.shape[0]
            # tiles of TILE cases, step by step inside a tile: the rows of the step-major
            # arrays (Q, H, S) a tile touches are contiguous, so memory is read in order
            for c0 in range(0, n, TILE):
                c1 = min(c0 + TILE, n)
                for r in range(B):
                    j = b0 + r
                    for c in range(c0, c1):
                        if j >= ntc[c]:
                            # past this case's own grid (streaming: a chunk's grid is its
                            # longest case's): nothing of it is used, skip the work
                            continue
                        w = c if nw > 1 else 0
                        if j > 0:
                            for m in range(nx):
                                a = qcur[c, 2 * m]
                                b = qcur[c, 2 * m + 1]
                                qr = a * phr[c, m] - b * phi[c, m]
                                qi = a * phi[c, m] + b * phr[c, m]
                                if abs(qr) < FLUSH:
                                    qr = 0.0
                                if abs(qi) < FLUSH:
                                    qi = 0.0
                                qcur[c, 2 * m] = qr
                                qcur[c, 2 * m + 1] = qi
                        p = ptr[c]
                        while p < cend[c] and cstep[p] + 1 == j:
                            s = cst[p]
                            rel = t[j] - ctc[p]
                            ds = cds[p]
                            jp = cjump[p]
                            for m in range(nx):
                                kr = ds * KSr[c, m, s] + jp * KJr[c, m, s]
                                ki = ds * KSi[c, m, s] + jp * KJi[c, m, s]
                                mag = np.exp(lamr[c, m] * rel)
                                if lami[c, m] != 0.0:
                                    er = mag * np.cos(lami[c, m] * rel)
                                    ei = mag * np.sin(lami[c, m] * rel)
                                else:      # a real mode
                                    er = mag
                                    ei = 0.0
                                qcur[c, 2 * m] += kr * er - ki * ei
                                qcur[c, 2 * m + 1] += kr * ei + ki * er
                            p += 1
                        ptr[c] = p
                        for k in range(ny):
                            yb[k] = 0.0
                        for m in range(2 * nx):
                            qm = qcur[c, m]
                            Qf[r, c, m] = qm
                            for k in range(ny):
                                yb[k] += qm * W[w, m, k]
                        if has_input:
                            # road height and right slope under each station, as
                            # solver._Knots.fill (the same arithmetic as inputs._pwl_eval)
                            cm = c if mk > 1 else 0
                            for s in range(ns):
                                g = kp[c, s]
                                while g + 1 < nk and JK[cm, s, g + 1] <= j:
                                    g += 1
                                kp[c, s] = g
                                if g < 0:
                                    hs = ZK[s, 0]
                                    ss = 0.0
                                elif j >= J1[cm, s] or g >= nk - 1:
                                    hs = ZK[s, nk - 1]
                                    ss = 0.0
                                else:
                                    tk0 = TK[cm, s, g]
                                    dtk = TK[cm, s, g + 1] - tk0
                                    z0 = ZK[s, g]
                                    ss = (ZK[s, g + 1] - z0) / dtk if dtk > 0 else 0.0
                                    hs = z0 + ss * (t[j] - tk0)
                                hv[s] = hs
                                sv[s] = ss
                                if hs != 0.0 or ss != 0.0:
                                    for k in range(ny):
                                        yb[k] += hs * GA[w, s, k] + ss * GR[w, s, k]
                            if write_hs:
                                for s in range(ns):
                                    H[r, c, s] = hv[s]
                                    S[r, c, s] = sv[s]
                        for k in range(ny):
                            yb[k] += off[w, k]
                            Yc[c, r, k] = yb[k]
                        if j < ntc[c]:
                            # streaming reductions: grid extremes (first occurrence) and sums
                            # of squares over the case's own grid
                            for i in range(red_k.size):
                                v = red_sign[i] * yb[red_k[i]]
                                if v > best_v[i, c]:
                                    best_v[i, c] = v
                                    best_j[i, c] = j
                            for i in range(rms_k.size):
                                sumsq[i, c] += yb[rms_k[i]] * yb[rms_k[i]]
        @numba.njit(cache=cache, nogil=True, boundscheck=False)
        def ride(Hr, Hi, idx, delays, vv, w, SW, out):
            # out[c] = sum_f SW[c, f] |sum_s H[idx[c], s, f] e^{-j w_f d_s / v_c}|^2
            n = idx.size
            ns = Hr.shape[1]
            nf = w.size
            for c in range(n):
                ip = idx[c]
                tot = 0.0
                for f in range(nf):
                    ar = 0.0
                    ai = 0.0
                    for s in range(ns):
                        hr = Hr[ip, s, f]
                        hi = Hi[ip, s, f]
                        ph = w[f] * delays[ip, s] / vv[c]
                        if ph == 0.0:
                            ar += hr
                            ai += hi
                        else:
                            cr = np.cos(ph)
                            si = np.sin(ph)
                            ar += hr * cr + hi * si
                            ai += hi * cr - hr * si
                    tot += (ar * ar + ai * ai) * SW[c, f]
                out[c] = tot
        return {"recur": recur, "ride": ride}

    try:
        return make(True)
    except Exception:          # no writable cache location: compile in memory
        return make(False)


AUTO_MIN_WORK = 100_000
"""Work of one call (case-steps of a solver chunk; cases times frequencies of a spectral sum)
from which ``auto`` takes the compiled path.  A rule on the call alone, never on the process's
history, so that a chunk gives the same numbers (bit for bit) in any process, whatever ran
before it (the dask runs are compared bit for bit with the single-process ones).  Below it
(single-speed runs, most pages of the book) numba is not even imported: loading it and its
compiled code from the cache costs about 1 s, more than such a run takes on the numpy path."""


def backend(work: float | None = None) -> str:
    """``'numba'`` or ``'numpy'``: the path :func:`trackmodel.simulate` takes.

    Chosen by the environment variable ``TRACKMODEL_KERNEL``: ``numpy`` forces the reference
    path; ``numba`` uses the kernel whenever numba can be imported; ``auto`` (the default) uses
    it for calls of at least :data:`AUTO_MIN_WORK` (a rule on the call only).  Without numba,
    numpy, silently.

    Parameters
    ----------
    work : float, optional
        Work of the call about to run (case-steps, or cases times frequencies); ``None``:
        large.

    Returns
    -------
    str
    """
    choice = os.environ.get("TRACKMODEL_KERNEL", "auto").strip().lower()
    if choice == "numpy":
        return "numpy"
    if choice != "numba" and work is not None and work < AUTO_MIN_WORK:
        return "numpy"
    if "recur" not in _STATE:
        _STATE["recur"] = _build()
    return "numpy" if _STATE["recur"] is None else "numba"


def ride_power(*args) -> None:
    """Run the compiled spectral sum of :meth:`trackmodel.frequency.SpectralRide.evaluate`
    (arguments as ``ride`` in :func:`_build`); needs :func:`backend` to have returned
    ``'numba'``."""
    _STATE["recur"]["ride"](*args)


def recur_outputs(*args) -> None:
    """Run the compiled kernel (arguments as ``recur`` in :func:`_build`); needs
    :func:`backend` to have returned ``'numba'``."""
    _STATE["recur"]["recur"](*args)

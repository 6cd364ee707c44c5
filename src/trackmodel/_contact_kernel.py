r"""Compiled kernel (numba) of the contact model's time loop (:mod:`trackmodel.contact`): the
model's one time loop.

Case by case, each output step is taken by the cached ``expm`` blocks of the case's mode; where
a road corner lies inside the step or a switching function disagrees with the mode at the
step's end, the step is redone by the exact within-step propagation (:func:`advance`) through
corners and switches.  The switching instants are located by Brent's method (Brent 1973, as in
``brentq.c`` of scipy, with ``xtol`` 1e-15 s and ``rtol`` 4 eps).  Verified against an
event-located :func:`scipy.integrate.solve_ivp` written force by force (``tests/contact_ivp.py``).

Switching functions (bit ``b``, station ``i = b % 5``, kind ``b // 5``; > 0 means 'on'): kind 0
the track contact, ``min(c_i, c_i + (D_w/K_w) c_i')``; kinds 1-4 the stops and damper limits,
``LS[b] u - LT[b]`` with ``u`` the suspension compression ``d_i`` (``LV[b] == 0``) or its rate
(``LV[b] == 1``).  Only the bits listed in ``ACT`` (the ones the set defines) are checked, each
against its threshold ``TB[b]`` (``sd = (c0, r, L, LV, LS, LT, ACT, TB)``).

The mode tables (step blocks and modal decompositions, one slot per mode met) are filled lazily
by the caller: a mode is found in the open-addressing table ``KEYS``/``SLOTS`` (:func:`find`);
when the kernel meets a mode without a slot it returns that mode, with the case rolled back to
the start of its step (the step is recomputed after the slot is filled, so the result does not
depend on the order in which modes were met).

Compiled with :mod:`trackmodel._numba`'s decorators (its on-disk cache rule).
"""
from __future__ import annotations

import numpy as np

from . import modal as _modal
from ._numba import jit, jit_inline

NEED_LOG = -1
"""Status: the case's switch log is full (the caller enlarges it and calls again)."""
CHATTER = -2
"""Status: more than 10000 switches within one output step."""
NS = 5
NX = 14
NK = 5
"""Kinds of switch per station: contact, bump stop, rebound stop, damper limit in jounce and
in rebound."""
EPS4 = 4 * np.finfo(np.float64).eps



def get():
    """The compiled functions (``{'run': ..., 'advance_many': ...}``)."""
    return {"run": run, "advance_many": advance_many}


def hash_of(mode: int, size: int) -> int:
    """First probe of ``mode`` in a table of ``size`` slots (a power of 2): the same in
    Python and in :func:`find`."""
    return (mode ^ (mode >> 11) ^ (mode >> 22)) & (size - 1)


@jit
def road(rx, rz, rm, V, off, t, ts, a, s):
    """Heights (5,) at ``t`` and slopes (5,) [m/s] at ``ts`` (as
    :meth:`trackmodel.roadgrid.RoadGrid.values`)."""
    nx = rx.size
    for i in range(NS):
        xs = V * t - off[i]
        j = np.searchsorted(rx, xs, side="right") - 1
        j = min(max(j, 0), nx - 1)
        if xs <= rx[0]:
            a[i] = rz[0]
        elif xs >= rx[nx - 1]:
            a[i] = rz[nx - 1]
        else:
            a[i] = rz[j] + rm[j] * (xs - rx[j])
        xm = V * ts - off[i]
        k = np.searchsorted(rx, xm, side="right") - 1
        if k >= 0 and k < nx - 1:
            s[i] = rm[k] * V
        else:
            s[i] = 0.0

@jit_inline
def find(keys, slots, mode):
    """Slot of ``mode`` in the open-addressing table, or -1 if it has none."""
    n = keys.size
    h = (mode ^ (mode >> 11) ^ (mode >> 22)) & (n - 1)
    while True:
        k = keys[h]
        if k == mode:
            return slots[h]
        if k < 0:
            return -1
        h = (h + 1) & (n - 1)

@jit_inline
def sigma(x, a, s, c0, r, L, LV, LS, LT, b):
    """Switching function ``b`` (module docstring) [m, or m/s for a damper limit]."""
    if b < NS:
        c = c0[b] + a[b] - x[4 + 2 * b]
        c2 = c + r[b] * (s[b] - x[5 + 2 * b])
        return c if c < c2 else c2
    i = b % NS
    o = LV[b]          # 0: the compression d_i, 1: its rate (the next state of each pair)
    # indexing, not a branch: a branch here made the step check 30 times slower (measured)
    return LS[b] * (x[4 + o + 2 * i] - x[o] - L[i] * x[2 + o]) - LT[b]

@jit_inline
def bad(x, a, s, c0, r, L, LV, LS, LT, TB, mode, b):
    sg = sigma(x, a, s, c0, r, L, LV, LS, LT, b)
    if (mode >> b) & 1:
        return sg < -TB[b]
    return sg > TB[b]

@jit_inline
def any_bad(x, a, s, sd, mode):
    c0, r, L, LV, LS, LT, ACT, TB = sd
    for u in range(ACT.size):
        if bad(x, a, s, c0, r, L, LV, LS, LT, TB, mode, ACT[u]):
            return True
    return False

phi012 = jit_inline(_modal.phi012)
"""The functions phi_0, phi_1, phi_2 (:func:`trackmodel.modal.phi012`, compiled here)."""
PHI012_DIGEST = "40ecda838711acc2"
"""Digest of :func:`trackmodel.modal.phi012`'s source and constants, checked by
``tests/test_modal.py``.  numba's on-disk cache is keyed on this file alone and does not see a
change of ``modal.py``: updating this digest when ``phi012`` changes edits this file, which is
what invalidates the cached kernel."""

@jit
def prep(VI, VG, x, a, s, qx, g0, g1):
    """Modal coordinates of ``x`` and of the affine input (``_propagator``)."""
    for k in range(NX):
        acc = 0j
        for m in range(NX):
            acc += VI[k, m] * x[m]
        qx[k] = acc
        acc0 = VG[k, 2 * NS]
        acc1 = 0j
        for i in range(NS):
            acc0 += VG[k, i] * a[i] + VG[k, NS + i] * s[i]
            acc1 += VG[k, i] * s[i]
        g0[k] = acc0
        g1[k] = acc1

@jit
def prop(lam, VV, JP, nj, x, qx, g0, g1, tau, q, out):
    """The exact state after ``tau`` [s] (the modal formula; a Jordan pair ``(ia, ib)``
    of a rigid-body mode adds ``tau qb + tau^2/2 gb0 + tau^3/6 gb1`` to ``qa``)."""
    if tau == 0.0:
        for k in range(NX):
            out[k] = x[k]
        return
    for k in range(NX):
        e, p1, p2 = phi012(lam[k] * tau)
        q[k] = e * qx[k] + tau * p1 * g0[k] + tau * tau * p2 * g1[k]
    for u in range(nj):
        ia = JP[u, 0]
        ib = JP[u, 1]
        q[ia] += tau * qx[ib] + 0.5 * tau * tau * g0[ib] + tau * tau * tau / 6.0 * g1[ib]
    for r_ in range(NX):
        acc = 0.0
        for k in range(NX):
            acc += (VV[r_, k] * q[k]).real
        out[r_] = acc

@jit
def fb(tau, lam, VV, JP, nj, x, qx, g0, g1, q, xt, a, s, at, sd, b, thr):
    prop(lam, VV, JP, nj, x, qx, g0, g1, tau, q, xt)
    for i in range(NS):
        at[i] = a[i] + s[i] * tau
    c0, r, L, LV, LS, LT, ACT, TB = sd
    return sigma(xt, at, s, c0, r, L, LV, LS, LT, b) - thr

@jit
def brent(xa, xb, xtol, rtol, lam, VV, JP, nj, x, qx, g0, g1, q, xt, a, s, at, sd, b, thr):
    """scipy's brentq.c (iter 100) on ``fb``."""
    xpre = xa
    xcur = xb
    xblk = 0.0
    fblk = 0.0
    spre = 0.0
    scur = 0.0
    fpre = fb(xpre, lam, VV, JP, nj, x, qx, g0, g1, q, xt, a, s, at, sd, b, thr)
    fcur = fb(xcur, lam, VV, JP, nj, x, qx, g0, g1, q, xt, a, s, at, sd, b, thr)
    if fpre == 0:
        return xpre
    if fcur == 0:
        return xcur
    if (fpre < 0) == (fcur < 0):
        return -1.0
    for _ in range(100):
        if fpre != 0 and fcur != 0 and ((fpre < 0) != (fcur < 0)):
            xblk = xpre
            fblk = fpre
            spre = xcur - xpre
            scur = spre
        if abs(fblk) < abs(fcur):
            xpre = xcur
            xcur = xblk
            xblk = xpre
            fpre = fcur
            fcur = fblk
            fblk = fpre
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):
                spre = scur
                scur = stry
            else:
                spre = sbis
                scur = sbis
        else:
            spre = sbis
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0 else -delta
        fcur = fb(xcur, lam, VV, JP, nj, x, qx, g0, g1, q, xt, a, s, at, sd, b, thr)
    return xcur

@jit
def advance(x, mode, ta, tb, kn, V, rd, sd, tabs, lt, lb, ln, nlog):
    """The exact propagation of one case from ``ta`` to ``tb`` through road corners and
    switches: ``x`` (14,) is updated in place; returns ``(mode, status)``, status 0 done,
    ``m + 1 > 0`` for the mode ``m`` whose tables are needed, :data:`NEED_LOG` or
    :data:`CHATTER`.  Switches go to ``lt, lb, ln[nlog[0]...]``.

    ``rd = (rx, rz, rm, off)`` the road (knots, heights, slopes) and the stations' offsets
    behind station 1 [m]; ``sd`` the switching data (:func:`sigma`); ``tabs`` the mode tables
    ``(KEYS, SLOTS, PHI, GAM, LAM, VV, VI, VG, JP, NJ)``."""
    rx, rz, rm, off = rd
    c0, r, L, LV, LS, LT, ACT, TB = sd
    KEYS, SLOTS, PHI, GAM, LAM, VV, VI, VG, JP, NJ = tabs
    a = np.empty(NS)
    s = np.empty(NS)
    at = np.empty(NS)
    qx = np.empty(NX, np.complex128)
    g0 = np.empty(NX, np.complex128)
    g1 = np.empty(NX, np.complex128)
    q = np.empty(NX, np.complex128)
    xe = np.empty(NX)
    xt = np.empty(NX)
    maxlog = lt.size
    t = ta
    guard = 0
    while True:
        j = np.searchsorted(kn, t, side="right")
        te = min(tb, kn[j]) if j < kn.size else tb
        h = te - t
        road(rx, rz, rm, V, off, t, t + 0.5 * h if h > 0 else t, a, s)
        m0 = mode
        for u in range(ACT.size):
            b = ACT[u]
            if bad(x, a, s, c0, r, L, LV, LS, LT, TB, m0, b):
                if nlog[0] >= maxlog:
                    return mode, NEED_LOG
                mode ^= 1 << b
                lt[nlog[0]] = t
                lb[nlog[0]] = b
                ln[nlog[0]] = (mode >> b) & 1
                nlog[0] += 1
        if h <= 0:
            return mode, 0
        k = find(KEYS, SLOTS, mode)
        if k < 0:
            return mode, mode + 1
        lam = LAM[k]
        VVm = VV[k]
        JPm = JP[k]
        nj = NJ[k]
        prep(VI[k], VG[k], x, a, s, qx, g0, g1)
        prop(lam, VVm, JPm, nj, x, qx, g0, g1, h, q, xe)
        for i in range(NS):
            at[i] = a[i] + s[i] * h
        if not any_bad(xe, at, s, sd, mode):
            for kk in range(NX):
                x[kk] = xe[kk]
            t = te
            continue
        best = h
        bbit = -1
        for u in range(ACT.size):
            b = ACT[u]
            if not bad(xe, at, s, c0, r, L, LV, LS, LT, TB, mode, b):
                continue
            on = (mode >> b) & 1
            thr = -0.5 * TB[b] if on else 0.5 * TB[b]
            f0 = sigma(x, a, s, c0, r, L, LV, LS, LT, b) - thr
            if (f0 > 0) != (on == 1):
                best = 0.0
                bbit = b
                break
            rt = brent(0.0, h, 1e-15, EPS4, lam, VVm, JPm, nj, x, qx, g0, g1, q, xt, a,
                       s, at, sd, b, thr)
            if rt < 0:        # no sign change (not expected): switch at the step's end
                rt = h
            if rt < best or bbit < 0:
                best = rt
                bbit = b
        if nlog[0] >= maxlog:
            return mode, NEED_LOG
        prop(lam, VVm, JPm, nj, x, qx, g0, g1, best, q, xt)
        for kk in range(NX):
            x[kk] = xt[kk]
        t = t + best
        mode ^= 1 << bbit
        lt[nlog[0]] = t
        lb[nlog[0]] = bbit
        ln[nlog[0]] = (mode >> bbit) & 1
        nlog[0] += 1
        guard += 1
        if guard > 10000:
            return mode, CHATTER

@jit
def run(c_lo, c_hi, Xg, Mg, jstart, t, Ag, Sg, corner, kn_all, kn_ptr, Vs, rd, sd, tabs,
        LT, LB, LN, NLOG):
    """The time loop of cases ``c_lo <= c < c_hi`` from their ``jstart``; ``Xg[:, 0]``,
    ``Mg[:, 0]`` hold the (resolved) initial states.  Returns ``(status, case)``: status 0 all
    done, else as :func:`advance` for that case (whose ``jstart`` is the step to redo)."""
    KEYS, SLOTS, PHI, GAM = tabs[0], tabs[1], tabs[2], tabs[3]
    n_t = t.size
    x = np.empty(NX)
    xn = np.empty(NX)
    an = np.empty(NS)
    nl = np.empty(1, np.int64)
    for c in range(c_lo, c_hi):
        kn = kn_all[kn_ptr[c]:kn_ptr[c + 1]]
        V = Vs[c]
        m_last = -1
        sl = -1
        for j in range(jstart[c], n_t - 1):
            mode = Mg[c, j]
            if mode != m_last:
                sl = find(KEYS, SLOTS, mode)
                m_last = mode
            if sl < 0:
                jstart[c] = j
                return mode + 1, c
            a = Ag[c, j]
            s = Sg[c, j]
            h = t[j + 1] - t[j]
            Phi = PHI[sl]
            Gam = GAM[sl]
            for k in range(NX):
                acc = Gam[k, 2 * NS]
                for m in range(NX):
                    acc += Phi[k, m] * Xg[c, j, m]
                for i in range(NS):
                    acc += Gam[k, i] * a[i] + Gam[k, NS + i] * s[i]
                xn[k] = acc
            for i in range(NS):
                an[i] = a[i] + s[i] * h
            if corner[c, j] or any_bad(xn, an, s, sd, mode):
                for k in range(NX):
                    x[k] = Xg[c, j, k]
                nl[0] = NLOG[c]
                mode, st = advance(x, mode, t[j], t[j + 1], kn, V, rd, sd, tabs, LT[c],
                                   LB[c], LN[c], nl)
                if st != 0:
                    jstart[c] = j
                    return st, c
                NLOG[c] = nl[0]
                for k in range(NX):
                    xn[k] = x[k]
            for k in range(NX):
                Xg[c, j + 1, k] = xn[k]
            Mg[c, j + 1] = mode
        jstart[c] = n_t - 1
    return 0, -1


@jit
def advance_many(x0, mode0, ta, taus, X, M, kn, V, rd, sd, tabs, lt, lb, ln, nlog):
    """:func:`advance` of one case from ``(x0, mode0)`` at ``ta`` to each of ``taus``
    (independently, the switch log restarted each time); states into ``X`` (k, 14), modes into
    ``M`` (k,).  Returns ``(i, status)``: ``status`` 0 all done, else :func:`advance`'s status
    for ``taus[i]``."""
    x = np.empty(NX)
    for i in range(taus.size):
        for k in range(NX):
            x[k] = x0[k]
        nlog[0] = 0
        m, st = advance(x, mode0, ta, taus[i], kn, V, rd, sd, tabs, lt, lb, ln, nlog)
        if st != 0:
            return i, st
        for k in range(NX):
            X[i, k] = x[k]
        M[i] = m
    return taus.size, 0

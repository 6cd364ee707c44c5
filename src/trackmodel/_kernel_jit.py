"""The compiled functions of :mod:`trackmodel._kernel` (numba), imported on first use.

Their design, layout and arithmetic are described in :mod:`trackmodel._kernel`; this module
only holds them, so that numba is imported when a kernel is first needed, not with trackmodel.
The time loop :func:`recur` takes its data as a few tuples of arrays (the running state, the
modal coefficients, the corners, the output matrices, the road, the reductions), each unpacked
by the step it serves (:func:`_decay`, :func:`_kicks`, :func:`_keep_states`, :func:`_outputs`,
:func:`_road_terms`, :func:`_stage`, :func:`_reduce`, :func:`_track`); :func:`restate` repeats
its decay and kicks (the same :func:`_kick` for each corner), so the same numbers, bit for bit.
"""
from __future__ import annotations

import numpy as np

from ._numba import jit, jit_inline

FLUSH = 1e-250
"""A decayed modal state below this [state unit] is set to zero.  Without it a decaying mode
sinks into subnormal numbers and stays at the smallest one (5e-324 times a factor above 1/2
rounds back to itself), and every operation on it costs about a hundred cycles: 12 % of the
states of the 200-speed hill sweep, and most of the kernel's time.  The change is below 1e-250
absolute, far below round-off of any output."""




# -- the time loop ------------------------------------------------------------------------------
@jit_inline
def _decay(Q, PR, PI, cplx):
    # 1. free decay of every mode of every case (cases innermost: vectorised)
    n = Q.shape[1]
    for m in range(Q.shape[0] // 2):
        qr_ = Q[2 * m]
        qi_ = Q[2 * m + 1]
        pr = PR[m]
        pi = PI[m]
        if cplx[m]:
            for c in range(n):
                a = qr_[c]
                b = qi_[c]
                x = a * pr[c] - b * pi[c]
                y = a * pi[c] + b * pr[c]
                qr_[c] = 0.0 if abs(x) < FLUSH else x
                qi_[c] = 0.0 if abs(y) < FLUSH else y
        else:
            # a real mode in every case whose imaginary part no output reads (``cplx``
            # False): that part is kept at 0, and the real part is the same as with it (it
            # enters only times pi = 0)
            for c in range(n):
                x = qr_[c] * pr[c] - qi_[c] * pi[c]
                qr_[c] = 0.0 if abs(x) < FLUSH else x


@jit_inline
def _kick(p, c, m, tj, cst, cds, cjump, ctc, KSr, KSi, KJr, KJi, lamr, lami):
    # the kick of corner p of case c on mode m, propagated to t_j: (re, im) to add
    s = cst[p]
    rel = tj - ctc[p]
    ds = cds[p]
    jp = cjump[p]
    kr = ds * KSr[c, m, s] + jp * KJr[c, m, s]
    ki = ds * KSi[c, m, s] + jp * KJi[c, m, s]
    mag = np.exp(lamr[c, m] * rel)
    if lami[c, m] != 0.0:
        er = mag * np.cos(lami[c, m] * rel)
        ei = mag * np.sin(lami[c, m] * rel)
    else:      # a real mode
        er = mag
        ei = 0.0
    return kr * er - ki * ei, kr * ei + ki * er


@jit_inline
def _kicks(Q, ptr, j, t, cend, cstep, cst, cds, cjump, ctc, KSr, KSi, KJr, KJi, lamr, lami,
           cplx):
    # 2. corner kicks of the step (t_{j-1}, t_j]: a sparse pass, few per case
    nx = Q.shape[0] // 2
    for c in range(Q.shape[1]):
        p = ptr[c]
        while p < cend[c] and cstep[p] + 1 == j:
            for m in range(nx):
                dr, di = _kick(p, c, m, t[j], cst, cds, cjump, ctc, KSr, KSi, KJr, KJi, lamr,
                               lami)
                Q[2 * m, c] += dr
                if cplx[m]:
                    Q[2 * m + 1, c] += di
            p += 1
        ptr[c] = p


@jit_inline
def _keep_states(Q, Qout, qmode, r, j):
    # 3. the states kept: every step (streaming blocks) or every qmode-th (checkpoints of a
    #    full response)
    nq, n = Q.shape
    if qmode == 1:
        for c in range(n):
            for m in range(nq):
                Qout[r, c, m] = Q[m, c]
    elif qmode > 1 and j % qmode == 0:
        row = j // qmode
        for c in range(n):
            for m in range(nq):
                Qout[row, c, m] = Q[m, c]


@jit_inline
def _outputs(Y, Q, Wt, rows):
    # 4. outputs: y = W^T q (the sum over m in order), cases innermost, over the rows of W
    #    that are not zero for every output and case (``rows``: the imaginary parts of real
    #    modes are skipped; adding their exact zeros changes no value)
    n = Q.shape[1]
    nw = Wt.shape[2]
    nr = rows.size
    for k in range(Y.shape[0]):
        yk = Y[k]
        for c in range(n):
            yk[c] = 0.0
        i = 0
        if nw == 1:
            # three rows per pass (the same additions in the same order, a third of the
            # loads and stores of yk)
            while i + 3 <= nr:
                m0 = rows[i]
                m1 = rows[i + 1]
                m2 = rows[i + 2]
                q0 = Q[m0]
                q1 = Q[m1]
                q2 = Q[m2]
                w0 = Wt[m0, k, 0]
                w1 = Wt[m1, k, 0]
                w2 = Wt[m2, k, 0]
                for c in range(n):
                    yk[c] = ((yk[c] + q0[c] * w0) + q1[c] * w1) + q2[c] * w2
                i += 3
        while i < nr:
            m = rows[i]
            qm = Q[m]
            if nw > 1:
                wv = Wt[m, k]
                for c in range(n):
                    yk[c] += qm[c] * wv[c]
            else:
                w0 = Wt[m, k, 0]
                for c in range(n):
                    yk[c] += qm[c] * w0
            i += 1


@jit_inline
def _road_events(j, TK, ZK, JK, J1, G, Z0, SL, T0, NX, EVJ, EVS, EVL):
    # the (station, lane) pairs whose segment may change at j: events at their knots' grid
    # indices (and past the last knot), sorted by index; NX[0, 0] is the next event.  Updates
    # each pair's segment (Z0 + SL (t - T0)) with the arithmetic of roadgrid.GridKnots.fill;
    # returns the first and one past the last event at j
    nk = ZK.shape[1]
    e0 = NX[0, 0]
    e = e0
    while e < EVJ.size and EVJ[e] <= j:
        s = EVS[e]
        l = EVL[e]
        g = G[s, l]
        while g + 1 < nk and JK[l, s, g + 1] <= j:
            g += 1
        G[s, l] = g
        if g < 0:
            Z0[s, l] = ZK[s, 0]
            SL[s, l] = 0.0
            T0[s, l] = 0.0
        elif j >= J1[l, s] or g >= nk - 1:
            Z0[s, l] = ZK[s, nk - 1]
            SL[s, l] = 0.0
            T0[s, l] = 0.0
        else:
            tk0 = TK[l, s, g]
            dtk = TK[l, s, g + 1] - tk0
            z0 = ZK[s, g]
            SL[s, l] = (ZK[s, g + 1] - z0) / dtk if dtk > 0 else 0.0
            Z0[s, l] = z0
            T0[s, l] = tk0
        e += 1
    NX[0, 0] = e
    return e0, e


@jit_inline
def _refresh_all(tj, j, e0, nev, GAt, GRt, offt, Z0, SL, T0, EVL, RA, RS, TR, ACC, ACS, FL):
    # the road terms of the slots flagged (all at the first step and for shared inputs, else
    # the lanes with events), in vectorised loops over all slots that keep the others
    nl = Z0.shape[1]
    na = TR.shape[0]
    nw = GAt.shape[2]
    ns = GAt.shape[0]
    if j == 0 or nl == 1:
        for a_ in range(na):
            FL[a_] = True
    else:
        for u in range(nev):
            FL[EVL[e0 + u]] = True
    for a_ in range(na):
        TR[a_] = tj if FL[a_] else TR[a_]
    for k in range(RA.shape[0]):
        for a_ in range(na):
            ACC[a_] = 0.0
            ACS[a_] = 0.0
        for s in range(ns):
            z0v = Z0[s]
            slv = SL[s]
            t0v = T0[s]
            if nl > 1 and nw > 1:
                ga = GAt[s, k]
                gr = GRt[s, k]
                for a_ in range(na):
                    sl = slv[a_]
                    hh = z0v[a_] + sl * (tj - t0v[a_])
                    ACC[a_] = ACC[a_] + (hh * ga[a_] + sl * gr[a_])
                    ACS[a_] = ACS[a_] + sl * ga[a_]
            elif nl > 1:
                ga0 = GAt[s, k, 0]
                gr0 = GRt[s, k, 0]
                for a_ in range(na):
                    sl = slv[a_]
                    hh = z0v[a_] + sl * (tj - t0v[a_])
                    ACC[a_] = ACC[a_] + (hh * ga0 + sl * gr0)
                    ACS[a_] = ACS[a_] + sl * ga0
            else:
                sl = slv[0]
                hh = z0v[0] + sl * (tj - t0v[0])
                for a_ in range(na):
                    wi = a_ if nw > 1 else 0
                    ACC[a_] = ACC[a_] + (hh * GAt[s, k, wi] + sl * GRt[s, k, wi])
                    ACS[a_] = ACS[a_] + sl * GAt[s, k, wi]
        ra = RA[k]
        rs = RS[k]
        if nw > 1:
            ov = offt[k]
            for a_ in range(na):
                ra[a_] = ACC[a_] + ov[a_] if FL[a_] else ra[a_]
                rs[a_] = ACS[a_] if FL[a_] else rs[a_]
        else:
            o0 = offt[k, 0]
            for a_ in range(na):
                ra[a_] = ACC[a_] + o0 if FL[a_] else ra[a_]
                rs[a_] = ACS[a_] if FL[a_] else rs[a_]
    for a_ in range(na):
        FL[a_] = False


@jit_inline
def _refresh_lanes(tj, e0, nev, GAt, GRt, offt, Z0, SL, T0, EVL, RA, RS, TR):
    # the road terms of the slots of the lanes with events (a slot per case), one by one
    nw = GAt.shape[2]
    for u in range(nev):
        l = EVL[e0 + u]
        if u > 0 and EVL[e0 + u - 1] == l:
            continue        # this lane's other stations (sorted by lane)
        wi = l if nw > 1 else 0
        TR[l] = tj
        for k in range(RA.shape[0]):
            acc = 0.0
            acs = 0.0
            for s in range(GAt.shape[0]):
                sl = SL[s, l]
                hh = Z0[s, l] + sl * (tj - T0[s, l])
                acc = acc + (hh * GAt[s, k, wi] + sl * GRt[s, k, wi])
                acs = acs + sl * GAt[s, k, wi]
            RA[k, l] = acc + offt[k, wi]
            RS[k, l] = acs


@jit_inline
def _offsets(Y, offt):
    # 5'. without road inputs: the offsets only
    n = Y.shape[1]
    nw = offt.shape[1]
    for k in range(Y.shape[0]):
        yk = Y[k]
        if nw > 1:
            ov = offt[k]
            for c in range(n):
                yk[c] += ov[c]
        else:
            o0 = offt[k, 0]
            for c in range(n):
                yk[c] += o0


@jit_inline
def _road_terms(Y, j, tj, nev, e0, GAt, GRt, offt, Z0, SL, T0, EVL, RA, RS, TR, ACC, ACS, FL):
    # 5. road terms: sum_s G_A h_s + G_R s_s, with the road height h_s piecewise linear and
    #    its right slope s_s constant between the knots' grid indices, so the whole term (and
    #    the offset) is linear in time between two events of a lane: RA + RS (t_j - TR), RA,
    #    RS and TR updated at the events only
    #    (the events at j already applied: _road_events, from e0, nev of them)
    n = Y.shape[1]
    nl = Z0.shape[1]               # lanes of the road state: n, or 1 (shared inputs)
    # the slots to update: those of the lanes with events (a slot is a case, or the one slot
    # of inputs and gains shared by all cases), one by one when they are few, else in
    # vectorised loops over all slots that keep the others (the first step, inputs shared by
    # all cases, roads with knots at most steps); the same numbers either way: a slot is
    # refreshed at its own lane's events only, with the same additions in the same order
    if j == 0 or (nev > 0 and (nl == 1 or 8 * nev >= nl)):
        _refresh_all(tj, j, e0, nev, GAt, GRt, offt, Z0, SL, T0, EVL, RA, RS, TR, ACC, ACS, FL)
    else:
        _refresh_lanes(tj, e0, nev, GAt, GRt, offt, Z0, SL, T0, EVL, RA, RS, TR)
    na = TR.shape[0]
    for k in range(Y.shape[0]):
        yk = Y[k]
        ra = RA[k]
        rs = RS[k]
        if na > 1:
            for c in range(n):
                yk[c] += ra[c] + rs[c] * (tj - TR[c])
        else:
            add = ra[0] + rs[0] * (tj - TR[0])
            for c in range(n):
                yk[c] += add


@jit_inline
def _stage(Yc, Ys, r, rr):
    # the staged steps, case by case: contiguous runs of Yc (writing each step's (case,
    # output) values straight into Yc, whose rows are n_t * ny apart, thrashes the caches)
    r0 = r - rr
    ny = Ys.shape[1]
    for c in range(Ys.shape[2]):
        for q in range(rr + 1):
            for k in range(ny):
                Yc[c, r0 + q, k] = Ys[q, k, c]


@jit_inline
def _reduce(Y, j, red_k, red_sign, best_v, best_j, rms_k, sumsq, ntc):
    # 6. streaming reductions over each case's own grid: grid extremes (first occurrence)
    #    and sums of squares
    n = Y.shape[1]
    for i in range(red_k.size):
        yk = Y[red_k[i]]
        sg = red_sign[i]
        bv = best_v[i]
        bj = best_j[i]
        for c in range(n):      # branch-free (selects), so it vectorises
            v = sg * yk[c]
            better = (v > bv[c]) & (j < ntc[c])
            bv[c] = v if better else bv[c]
            bj[c] = j if better else bj[c]
    for i in range(rms_k.size):
        yk = Y[rms_k[i]]
        sq = sumsq[i]
        for c in range(n):
            sq[c] += yk[c] * yk[c] if j < ntc[c] else 0.0


@jit_inline
def _track(Y, j, n_grid, ntc, trk_k, trk_sign, P1, P2, CV, CJ):
    # 7. the nc largest grid local maxima of sign * y_k per case (ends included, ties: the
    #    earlier one, as peaks): the value at j - 1 is a local maximum once the value at j is
    #    known (-inf past the case's grid)
    n = Y.shape[1]
    nc = CV.shape[1]
    for i in range(trk_k.size):
        yk = Y[trk_k[i]]
        sg = trk_sign[i]
        p1 = P1[i]
        p2 = P2[i]
        worst = CV[i, nc - 1]
        for pas in range(2 if j == n_grid - 1 else 1):
            for c in range(n):
                v = sg * yk[c] if (j < ntc[c]) & (pas == 0) else -np.inf
                pm = p1[c]
                if (pm > worst[c]) & (pm >= p2[c]) & (pm >= v):   # rare
                    q = nc - 1
                    while q > 0 and pm > CV[i, q - 1, c]:
                        CV[i, q, c] = CV[i, q - 1, c]
                        CJ[i, q, c] = CJ[i, q - 1, c]
                        q -= 1
                    CV[i, q, c] = pm
                    CJ[i, q, c] = j - 1 + pas
                p2[c] = pm
                p1[c] = v


@jit
def recur(Yc, Qout, qmode, t, b0, nsteps, n_grid, write_y, has_input, Ys, state, md, cr, om,
          road, red, trk):
    """Advance the grid indices ``b0 .. b0 + nsteps - 1``: decay, kicks, the states kept,
    outputs, road terms, staged writes of ``Yc``, reductions and tracked maxima, step by step
    (the argument tuples: :meth:`trackmodel.solver._Engine.run`)."""
    # the tuples unpacked once, outside the loop (an array taken from a tuple in the loop
    # costs a reference count each time)
    Q, ptr = state
    PR, PI, KSr, KSi, KJr, KJi, lamr, lami, cplx = md
    cend, cstep, cst, cds, cjump, ctc = cr
    Wt, GAt, GRt, offt, rows = om
    TK, ZK, JK, J1, G, Z0, SL, T0, NX, EVJ, EVS, EVL, RA, RS, TR = road
    red_k, red_sign, best_v, best_j, rms_k, sumsq, ntc = red
    trk_k, trk_sign, P1, P2, CV, CJ = trk
    RB = Ys.shape[0]               # steps of outputs staged before written to Yc
    na = TR.shape[0]               # slots of the road terms: n, or 1 (shared)
    ACC = np.empty(na)             # scratch of the vectorised refresh (step 5)
    ACS = np.empty(na)
    FL = np.zeros(na, np.bool_)
    for r in range(nsteps):
        j = b0 + r
        rr = r % RB
        Y = Ys[rr]
        if j > 0:
            _decay(Q, PR, PI, cplx)
        _kicks(Q, ptr, j, t, cend, cstep, cst, cds, cjump, ctc, KSr, KSi, KJr, KJi, lamr, lami,
               cplx)
        _keep_states(Q, Qout, qmode, r, j)
        _outputs(Y, Q, Wt, rows)
        if has_input:
            e0, e = _road_events(j, TK, ZK, JK, J1, G, Z0, SL, T0, NX, EVJ, EVS, EVL)
            _road_terms(Y, j, t[j], e - e0, e0, GAt, GRt, offt, Z0, SL, T0, EVL, RA, RS, TR,
                        ACC, ACS, FL)
        else:
            _offsets(Y, offt)
        if write_y and (rr == RB - 1 or r == nsteps - 1):
            _stage(Yc, Ys, r, rr)
        _reduce(Y, j, red_k, red_sign, best_v, best_j, rms_k, sumsq, ntc)
        _track(Y, j, n_grid, ntc, trk_k, trk_sign, P1, P2, CV, CJ)


@jit
def restate(Qck, K, cs, st, t, md, cstart, cr, out):
    """The state at (case ``cs[i]``, grid index ``st[i]``): from the checkpoint at or before
    it, the same operations as :func:`recur` (decay, flush, kicks in the same order), so the
    same numbers, bit for bit, as recur had there."""
    PR, PI, KSr, KSi, KJr, KJi, lamr, lami, cplx = md
    cend, cstep, cst, cds, cjump, ctc = cr
    nq = Qck.shape[2]
    nx = nq // 2
    for i in range(cs.size):
        c = cs[i]
        j1 = st[i]
        j0 = (j1 // K) * K
        for m in range(nq):
            out[i, m] = Qck[j1 // K, c, m]
        p = cstart[c]
        while p < cend[c] and cstep[p] + 1 <= j0:
            p += 1
        for j in range(j0 + 1, j1 + 1):
            for m in range(nx):
                a = out[i, 2 * m]
                b = out[i, 2 * m + 1]
                x = a * PR[m, c] - b * PI[m, c]
                out[i, 2 * m] = 0.0 if abs(x) < FLUSH else x
                if cplx[m]:
                    y = a * PI[m, c] + b * PR[m, c]
                    out[i, 2 * m + 1] = 0.0 if abs(y) < FLUSH else y
            while p < cend[c] and cstep[p] + 1 == j:
                for m in range(nx):
                    dr, di = _kick(p, c, m, t[j], cst, cds, cjump, ctc, KSr, KSi, KJr, KJi,
                                   lamr, lami)
                    out[i, 2 * m] += dr
                    if cplx[m]:
                        out[i, 2 * m + 1] += di
                p += 1


# -- extremes, refinement, spectral sum --------------------------------------------------------

@jit
def peaks(y, k, ntc, best_v, best_j, cand_v, cand_j):
    # per case c, for +y (row 0 of the outputs) and -y (row 1) of y[c, :ntc[c], k]:
    # the grid maximum (first occurrence) and the nc largest grid local maxima (ends
    # included; ties: the earlier one), as solver._top_local_maxima; both signs in
    # one pass over the grid (the scan is bound by reading y, whose rows interleave
    # the outputs)
    n = y.shape[0]
    nc = cand_v.shape[2]
    for c in range(n):
        nt = ntc[c]
        cv0 = cand_v[0, c]
        cj0 = cand_j[0, c]
        cv1 = cand_v[1, c]
        cj1 = cand_j[1, c]
        for q in range(nc):
            cv0[q] = -np.inf
            cj0[q] = -1
            cv1[q] = -np.inf
            cj1[q] = -1
        b0 = -np.inf
        b1 = -np.inf
        j0 = 0
        j1 = 0
        prev0 = -np.inf
        prev1 = -np.inf
        cur = y[c, 0, k]
        for j in range(nt):
            has = j + 1 < nt
            nxt = y[c, j + 1, k] if has else 0.0
            u = cur
            w = -cur
            un = nxt if has else -np.inf
            wn = -nxt if has else -np.inf
            if u > b0:
                b0 = u
                j0 = j
            if w > b1:
                b1 = w
                j1 = j
            # the same insertion for each sign, written out: a loop over the two
            # signs, with their running values in arrays, was 6x slower (measured)
            if u >= prev0 and u >= un and u > cv0[nc - 1]:
                q = nc - 1
                while q > 0 and u > cv0[q - 1]:
                    cv0[q] = cv0[q - 1]
                    cj0[q] = cj0[q - 1]
                    q -= 1
                cv0[q] = u
                cj0[q] = j
            if w >= prev1 and w >= wn and w > cv1[nc - 1]:
                q = nc - 1
                while q > 0 and w > cv1[q - 1]:
                    cv1[q] = cv1[q - 1]
                    cj1[q] = cj1[q - 1]
                    q -= 1
                cv1[q] = w
                cj1[q] = j
            prev0 = u
            prev1 = w
            cur = nxt
        best_v[0, c] = b0
        best_j[0, c] = j0
        best_v[1, c] = b1
        best_j[1, c] = j1
        for i in range(2):           # fewer than nc local maxima: repeat the best
            cv = cand_v[i, c]
            cj = cand_j[i, c]
            for q in range(nc):
                if cj[q] < 0:
                    cj[q] = cj[0] if cj[0] >= 0 else best_j[i, c]
                    cv[q] = cv[0] if cj[0] >= 0 else best_v[i, c]


@jit
def zoom(lam, w, ya, yr, dt, sign, frac, n_iter, hs, he, tau_c, ga, gr, ds, jump, u,
         out_tau, out_val):
    # solver._zoom with solver._StepEvaluator, virtual case by virtual case: the
    # same formulas (e^{lambda tau_p} as e^{lambda lo} (e^{lambda h})^p)
    m, nx = lam.shape
    P = frac.size
    E = np.empty(nx, np.complex128)
    Eh = np.empty(nx, np.complex128)
    vals = np.empty(P)
    taus = np.empty(P)
    for i in range(m):
        lo = 0.0
        hi = dt[i]
        for it in range(n_iter + 1):
            last = it == n_iter
            npt = 3 if last else P
            if last:
                taus[0] = lo
                taus[1] = (lo + hi) / 2
                taus[2] = hi
            else:
                for p in range(P):
                    taus[p] = lo + (hi - lo) * frac[p]
            hstep = (hi - lo) / (npt - 1)
            for q in range(nx):
                E[q] = np.exp(lam[i, q] * lo)
                Eh[q] = np.exp(lam[i, q] * hstep)
            for p in range(npt):
                if p > 0:
                    for q in range(nx):
                        E[q] = E[q] * Eh[q]
                acc = 0.0 + 0.0j
                for q in range(nx):
                    acc += E[q] * w[i, q]
                v = acc.real + ya[i] + yr[i] * taus[p]
                for h in range(hs[i], he[i]):
                    rel = taus[p] - tau_c[h]
                    if rel > 0:
                        a2 = 0.0 + 0.0j
                        for q in range(nx):
                            a2 += E[q] * u[h, q]
                        v += a2.real + ga[h] * (ds[h] * rel + jump[h]) + gr[h] * ds[h]
                vals[p] = sign * v
            b = 0
            for p in range(1, npt):
                if vals[p] > vals[b]:
                    b = p
            if last:
                out_tau[i] = taus[b]
                out_val[i] = vals[b]
            else:
                wd = (hi - lo) / (P - 1)
                centre = taus[b]
                lo = max(centre - wd, 0.0)
                hi = min(centre + wd, dt[i])


@jit
def ride(Hr, Hi, idx, delays, vv, w, SW, out):
    # out[c] = sum_f SW[c, f] |sum_s H[idx[c], s, f] e^{-j w_f d_s / v_c}|^2
    n = idx.size
    ns = Hr.shape[1]
    nf = w.size
    for c in range(n):
        ip = idx[c]
        tot = 0.0
        for f in range(nf):
            if SW[c, f] == 0.0:
                # outside the speed's band (hat weights zero): its term is exactly
                # +0.0, and tot + 0.0 == tot, so skipping it changes no bit
                continue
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

"""An independent reference for the contact model: scipy's solve_ivp with event location.

Written from the equations of motion (issue 11, :mod:`trackmodel.contact` docstring) directly,
force by force, not from the contact module's mode matrices: the damper's force is the
piecewise-linear curve of issue 20 itself (``D v`` within the knee, ``D v_k + r D (|v| - v_k)``
beyond), the stops add ``k (d - travel)`` and ``k (d + travel)``.  The contact and stop states are
held fixed inside each integration and switched at terminal events (the hybrid automaton);
integration restarts at every road corner, where the rate input jumps.  Used by
tests/test_contact.py and benchmarks/bench_contact.py.
"""
from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from trackmodel.model import static_equilibrium


def reference(p, road, V, t_eval, rtol=1e-10, atol=1e-13, method="DOP853",
              max_step=np.inf):
    """States on ``t_eval`` and the switch list ``[(t, station 1-5, kind, new_state)]``.

    solve_ivp sees an event only where the event function changes sign between two of its
    steps; ``max_step`` bounds the steps so that a brief contact (two switches close together)
    is not stepped over (the contact module checks on its 1 ms output grid).
    """
    Fs = static_equilibrium(p)["track_load_N"]
    L = np.asarray(p.L)
    k, D = np.asarray(p.k), np.asarray(p.D)
    Kw, Dw, Mw = np.asarray(p.K_w), np.asarray(p.D_w), np.asarray(p.M_w)
    stop = p.bump_travel is not None
    tr = np.asarray(p.bump_travel) if stop else np.full(5, np.inf)
    kb = np.asarray(p.bump_stiffness) if stop else np.zeros(5)
    reb = p.rebound_travel is not None
    sr = np.asarray(p.rebound_travel) if reb else np.full(5, np.inf)
    kr = np.asarray(p.rebound_stiffness) if reb else np.zeros(5)
    lim = p.damper_knee_velocity is not None
    vk = np.asarray(p.damper_knee_velocity) if lim else np.full(5, np.inf)
    ratio = np.asarray(p.damper_blowoff_ratio) if lim else np.ones(5)
    # a knee only where a damper is (D = 0: no force to limit, no switch)
    vk = np.where(D > 0, vk, np.inf)
    n_sw = 25
    tr_f, sr_f = (np.where(np.isfinite(v), v, 0.0) for v in (tr, sr))   # force terms: kb, kr 0
    off = L[0] - L

    def damper(dd, seg):
        """The damper force: D v within the knee; D v_k + r D (|v| - v_k) beyond (signed),
        in the segment the hybrid state holds (+1 beyond in jounce, -1 in rebound, 0 within)."""
        v_k = np.where(np.isfinite(vk), vk, 0.0)
        beyond = np.sign(seg) * (D * v_k + ratio * D * (np.abs(dd) - v_k))
        return np.where(seg == 0, D * dd, beyond)

    def road_at(t, seg_mid):
        x = V * t - off
        xm = V * seg_mid - off
        return road.height(x), V * road.slope(xm)

    def rhs(t, z, on, eng, rb, seg, seg_mid):
        a, s = road_at(t, seg_mid)
        yo, yod, th, thd = z[0], z[1], z[2], z[3]
        yw, ywd = z[4::2], z[5::2]
        d = yw - yo - L * th
        dd = ywd - yod - L * thd
        F = k * d + damper(dd, seg) + eng * kb * (d - tr_f) + rb * kr * (d + sr_f)
        T = on * (Kw * (Fs / Kw + a - yw) + Dw * (s - ywd))
        out = np.empty(14)
        out[0], out[2] = yod, thd
        out[1] = F.sum() / p.M_o
        out[3] = (L * F).sum() / p.J_o
        out[4::2] = ywd
        out[5::2] = (T - Fs - F) / Mw
        return out

    def sig(t, z, seg_mid):
        a, s = road_at(t, seg_mid)
        yw, ywd = z[4::2], z[5::2]
        c = Fs / Kw + a - yw
        sc = np.minimum(c, c + Dw / Kw * (s - ywd))
        d = yw - z[0] - L * z[2]
        dd = ywd - z[1] - L * z[3]
        return np.concatenate([sc, d - tr, -d - sr, dd - vk, -dd - vk])

    last = {}

    def sig_at(t, z, seg_mid):
        """``sig``, computed once for the n_sw event functions solve_ivp calls at one point."""
        key = (t, seg_mid, z.tobytes())
        if last.get("key") != key:
            last["key"], last["sig"] = key, sig(t, z, seg_mid)
        return last["sig"]

    knots = np.unique(np.concatenate([(road.x + o) / V for o in off]))
    t_end = t_eval[-1]
    bps = np.concatenate([[t_eval[0]], knots[(knots > t_eval[0]) & (knots < t_end)], [t_end]])
    state = np.zeros(n_sw, bool)
    state[:5] = True
    z = np.zeros(14)
    Z = np.full((t_eval.size, 14), np.nan)
    Z[0] = z
    switches = []
    for ta, tb in zip(bps[:-1], bps[1:]):
        mid = 0.5 * (ta + tb)
        # re-check the states at a corner (the rate input jumps)
        sg = sig(ta, z, mid)
        for b in range(n_sw):
            want = sg[b] > 0
            if want != state[b] and np.isfinite(sg[b]) and abs(sg[b]) > 1e-12:
                state[b] = want
                switches.append((ta, b % 5 + 1, b // 5, int(want)))
        t = ta
        while t < tb:
            on, eng, rb = (state[i:i + 5].astype(float) for i in (0, 5, 10))
            seg = state[15:20].astype(float) - state[20:25].astype(float)
            evs = []
            for b in range(n_sw):
                def f(tt, zz, *args, b=b):
                    return sig_at(tt, zz, mid)[b]
                f.terminal = True
                f.direction = -1.0 if state[b] else 1.0
                evs.append(f)
            te_mask = (t_eval > t) & (t_eval <= tb)
            sol = solve_ivp(rhs, (t, tb), z, method=method, rtol=rtol, atol=atol,
                            max_step=max_step, args=(on, eng, rb, seg, mid), events=evs,
                            dense_output=True)
            t_stop = sol.t[-1]
            idx = np.nonzero(te_mask & (t_eval <= t_stop))[0]
            if idx.size:
                Z[idx] = sol.sol(t_eval[idx]).T
            z = sol.y[:, -1]
            if sol.status == 1:
                hit = [b for b in range(n_sw) if sol.t_events[b].size]
                b = min(hit, key=lambda b: sol.t_events[b][0])
                state[b] = not state[b]
                switches.append((t_stop, b % 5 + 1, b // 5, int(state[b])))
            t = t_stop
    return Z, switches

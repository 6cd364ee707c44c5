r"""The road grid of the linear and the contact model: where the road's knots fall for each
station at each speed, and on the output grid.

A vehicle at constant speed :math:`V` [m/s] rolls over a piecewise-linear road, knots
:math:`x_k` [m] and heights :math:`z_k` [m] (a repeated :math:`x_k` makes a jump).  Station
:math:`i` trails station 1 by :math:`d_i = L_1 - L_i` [m] (:func:`station_offsets`), so it meets
knot :math:`k` at

.. math::  t_{ik} = t_0 + (x_k + d_i)/V

(:func:`knot_times`; station 1 is at :math:`x = 0` at :math:`t_0`, article eqs. 19-22).  Each
station's height is then piecewise linear in time with the same heights; its slope on a
segment is :math:`(z_{k+1} - z_k)/(t_{i,k+1} - t_{ik})` [m/s] (:func:`segment_slopes`, 0 on a
zero-length segment, a jump).  At each knot the slope changes by ``ds`` and the height jumps by
``jump``: the *corners* (:class:`Corners`, :func:`knot_corners`), each in the grid step
:math:`(t_j, t_{j+1}]` that holds it.

The two models' compiled kernels evaluate the road each with its own arithmetic, and this
module gives each the same numbers as its kernel, bit for bit:

* the linear model (:mod:`trackmodel._exact`) in time, from the knot times of each case and
  station: :class:`GridKnots` (values and right slopes at grid points, the kernel's knot
  events);
* the contact model (:mod:`trackmodel.contact`) in space, :math:`z(V (t - t_0) - d_i)`:
  :class:`RoadGrid` (values and slopes at given times, the grid steps with a knot inside, the
  road as its kernel reads it).

This module imports no model (both are built on it).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from ._tools import chord_slope, pwl_eval
from .params import N_STATIONS

__all__ = ["station_offsets", "knot_times", "segment_slopes", "knot_corners",
           "history_knots", "Corners", "GridKnots", "RoadGrid"]


def station_offsets(L) -> np.ndarray:
    """Distance of each station behind station 1.

    Parameters
    ----------
    L : array_like (..., 5)
        Station positions ahead of the centroid [m], one row per parameter set.

    Returns
    -------
    ndarray (..., 5)
        ``L_1 - L_i`` [m] (0 for station 1).
    """
    L = np.asarray(L, float)
    return L[..., :1] - L


def knot_times(x: np.ndarray, off: np.ndarray, V: np.ndarray, t0: float = 0.0) -> np.ndarray:
    """Times at which each station of each case meets each knot of the road.

    Parameters
    ----------
    x : ndarray (K,)
        Road knots [m], non-decreasing.
    off : ndarray (n, 5) or (5,)
        Distance of each station behind station 1 [m] (:func:`station_offsets`), per case or
        shared by all cases.
    V : ndarray (n,)
        Speeds [m/s], > 0.
    t0 : float
        Time at which station 1 is at ``x = 0`` [s].

    Returns
    -------
    ndarray (n, 5, K)
        ``t0 + (x_k + off_i) / V`` [s].
    """
    off = np.broadcast_to(off, (V.size, N_STATIONS))
    return t0 + (x[None, None, :] + off[:, :, None]) / V[:, None, None]


def segment_slopes(tk: np.ndarray, zk: np.ndarray) -> np.ndarray:
    """Slopes of the segments of piecewise-linear functions, along the last axis.

    Parameters
    ----------
    tk : ndarray (..., K)
        Knots, non-decreasing along the last axis (s or m).
    zk : ndarray (..., K)
        Values at the knots (e.g. m), broadcastable to ``tk``.

    Returns
    -------
    ndarray (..., K - 1)
        ``(z_{k+1} - z_k) / (t_{k+1} - t_k)`` (e.g. m/s or m/m); 0 on a zero-length segment
        (a jump).
    """
    return chord_slope(np.diff(zk, axis=-1), np.diff(tk, axis=-1))


def history_knots(ts, zs) -> tuple[np.ndarray, np.ndarray]:
    """Knot arrays of five station histories, padded to one length.

    Parameters
    ----------
    ts, zs : sequence of 5 ndarray
        Knot times [s] and heights [m] of each station (e.g. those of a
        :class:`~trackmodel.inputs.StationInputs`).

    Returns
    -------
    TK, ZK : ndarray (1, 5, K), (5, K)
        The knots, each history padded by repeating its last knot (no corner, no jump).
    """
    K = max(tk.size for tk in ts)

    def pad(a):
        return np.concatenate([a, np.full(K - a.size, a[-1])])
    return np.array([[pad(tk) for tk in ts]], float), np.array([pad(zk) for zk in zs], float)


@dataclass
class Corners:
    """Corners and jumps of the station inputs of a batch, flattened over cases.

    Attributes: ``case``, ``station`` (m,) int, which case and station (0-based); ``t`` (m,)
    time [s]; ``ds`` (m,) slope change [m/s]; ``jump`` (m,) height jump [m]; ``step`` (m,) int,
    the grid step ``j`` with ``t`` in ``(t_j, t_{j+1}]`` (-1 for a jump at ``t_0``).
    """

    case: np.ndarray
    station: np.ndarray
    t: np.ndarray
    ds: np.ndarray
    jump: np.ndarray
    step: np.ndarray

    @classmethod
    def empty(cls) -> "Corners":
        """No corner."""
        i, f = np.zeros(0, int), np.zeros(0)
        return cls(i, i, f, f, f, i)

    @classmethod
    def concat(cls, parts, first_case) -> "Corners":
        """The corners of consecutive chunks of cases, ``parts[i]``'s cases numbered from
        ``first_case[i]``."""
        return cls(np.concatenate([c.case + s for c, s in zip(parts, first_case)]),
                   *(np.concatenate([getattr(c, f) for c in parts])
                     for f in ("station", "t", "ds", "jump", "step")))

    def in_steps(self, cs: np.ndarray, step: np.ndarray, n_t: int):
        """The corners inside grid steps: for (case ``cs[v]``, step ``step[v]``) pairs on a
        grid of ``n_t`` points, ``(v, c)``, each corner ``c`` with the pair ``v`` it lies in,
        pairs in order, corners in order within a pair."""
        key_c = self.case * n_t + self.step
        order = np.argsort(key_c, kind="stable")
        key_sorted, key_v = key_c[order], cs * n_t + step
        lo = np.searchsorted(key_sorted, key_v, side="left")
        cnt = np.searchsorted(key_sorted, key_v, side="right") - lo
        vi = np.repeat(np.arange(cs.size), cnt)
        return vi, order[np.repeat(lo - (np.cumsum(cnt) - cnt), cnt) + np.arange(cnt.sum())]


def knot_corners(TK: np.ndarray, ZK: np.ndarray, t: np.ndarray, n: int) -> Corners:
    """Corners of piecewise-linear station histories on an output grid.

    Parameters
    ----------
    TK : ndarray (m, 5, K)
        Knot times [s] per case (m = n) or shared by all cases (m = 1).
    ZK : ndarray (1, 5, K)
        Heights at the knots [m].
    t : ndarray (n_t,)
        Output grid [s], increasing.
    n : int
        Number of cases (shared histories are repeated for each).

    Returns
    -------
    Corners
        Every knot in ``(t_0, t_end]`` where the slope changes or the height jumps, and a jump
        at ``t_0`` (its slope change is in the initial slope); a jump (two knots at one time)
        carries the whole change on its first knot.
    """
    m, _, K = TK.shape
    if K == 1:
        return Corners.empty()
    ZKb = np.broadcast_to(ZK, TK.shape)
    # corners: slope change and jump at every knot, per (case, station)
    seg = segment_slopes(TK, ZKb)
    zero = np.zeros(TK.shape[:2] + (1,))
    is_jump_seg = np.diff(TK, axis=2) == 0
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
    return Corners(cc, ss, tc, dsk, jk, step)


class GridKnots:
    """Knots of the station inputs of a chunk of cases and where they fall on the output grid
    (the linear model's road, evaluated in time).

    ``TK`` (m, 5, K) knot times [s] with m = n (a road met at each case's speed) or m = 1 (time
    histories shared by all cases), ``ZK`` (5, K) heights [m]; ``jk`` the first grid index with
    ``t_j >= TK`` (a knot acts from that index on, as the corner kicks assume).  Values at grid
    points are computed only inside each station's window of knots, with the arithmetic of
    :func:`trackmodel._tools.pwl_eval` (so they do not depend on how the grid is blocked).
    ``TK`` None: no road input.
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
        tk0, z0 = self._TKf[p, kk], self.ZK[i, kk]
        slope = np.where(inside, chord_slope(self.ZK[i, kk + 1] - z0, self._TKf[p, kk + 1] - tk0),
                         0.0)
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

    def kernel_road(self) -> tuple:
        """The knots and the running road state as the linear kernel reads them
        (:func:`trackmodel._kernel.recur_outputs`): ``TK``, ``ZK``, ``jk``, ``j1``, each
        (station, lane)'s knot index (-1 before its knots), height at its knot, slope and knot
        time [m, m/s, s], the next event, and the events (grid index, station, lane) sorted by
        grid index: each pair at its knots' grid indices and past its last knot (its segment
        can change only there).  A lane is a case (m = n) or one shared by all (m = 1)."""
        if self.TK is None:
            ev = np.zeros(0, np.int64)
            return (np.zeros((1, N_STATIONS, 1)), np.zeros((N_STATIONS, 1)),
                    np.zeros((1, N_STATIONS, 1), np.int64), np.zeros((1, N_STATIONS), np.int64),
                    np.full((N_STATIONS, 1), -1, np.int64), *np.zeros((3, N_STATIONS, 1)),
                    np.zeros((N_STATIONS, 1), np.int64), ev, ev, ev)
        nl = self.m
        ZK = np.ascontiguousarray(self.ZK, dtype=float)
        evj = np.concatenate([self.jk, self.j1[:, :, None]], axis=2)   # (nl, 5, K + 1)
        evl, evs, _ = np.indices(evj.shape)
        o = np.argsort(evj.reshape(-1), kind="stable")
        return (np.ascontiguousarray(self.TK, dtype=float), ZK,
                np.ascontiguousarray(self.jk, dtype=np.int64),
                np.ascontiguousarray(self.j1, dtype=np.int64),
                np.full((N_STATIONS, nl), -1, np.int64),     # knot index
                np.repeat(ZK[:, :1], nl, axis=1),            # z0 (before knots)
                np.zeros((N_STATIONS, nl)), np.zeros((N_STATIONS, nl)),  # slope, t0
                np.zeros((N_STATIONS, nl), np.int64),        # [0, 0]: next event
                np.ascontiguousarray(evj.reshape(-1)[o], dtype=np.int64),
                np.ascontiguousarray(evs.reshape(-1)[o], dtype=np.int64),
                np.ascontiguousarray(evl.reshape(-1)[o], dtype=np.int64))


class RoadGrid:
    """One road met by the stations of one parameter set at each case's speed (the contact
    model's road, evaluated in space; station 1 at ``x = 0`` at ``t = 0``).

    Parameters
    ----------
    x, z : ndarray (K,)
        Road knots [m] (non-decreasing) and heights [m].
    off : ndarray (5,)
        Distance of each station behind station 1 [m] (:func:`station_offsets`).
    V : ndarray (n,)
        Speeds [m/s], > 0.

    ``slopes`` (K,) is the slope of the road after each knot [m/m] (0 after the last).
    """

    def __init__(self, x: np.ndarray, z: np.ndarray, off: np.ndarray, V: np.ndarray):
        self.x, self.z, self.off, self.V = x, z, np.asarray(off, float), np.asarray(V, float)
        self.slopes = np.concatenate([segment_slopes(x, z), [0.0]])

    @functools.cached_property
    def case_knots(self) -> list:
        """Per case, the sorted distinct times [s] at which its stations meet the knots
        (:func:`knot_times`)."""
        return [np.unique(knot_times(self.x, self.off, self.V[c:c + 1]))
                for c in range(self.V.size)]

    def _positions(self, t: np.ndarray, V: np.ndarray) -> np.ndarray:
        """(n, n_t, 5) road position [m] under each station at times ``t`` [s]."""
        return V[:, None, None] * t.reshape(1, -1, 1) - self.off[None, None, :]

    def values(self, t):
        """Heights and right slopes [m, m/s] at time ``t`` [s]: (n, 5) for a scalar ``t``,
        (n, n_t, 5) for an array."""
        tt = np.asarray(t, float)
        xs = self._positions(tt, self.V)
        z, sl = pwl_eval(self.x, self.z, xs.ravel())
        z = z.reshape(xs.shape)
        sl = sl.reshape(xs.shape) * self.V[:, None, None]
        if tt.ndim == 0:
            return z[:, 0], sl[:, 0]
        return z, sl

    def corner_steps(self, t: np.ndarray) -> np.ndarray:
        """(n, n_t - 1) True where a road knot lies inside grid step ``(t_j, t_{j+1})`` for
        some station (a knot within round-off of a grid point counts as inside)."""
        xs = self._positions(t, self.V)
        eps = 1e-12 * max(1.0, float(np.abs(self.x).max()))
        ia = np.searchsorted(self.x, xs[:, :-1] - eps, side="right")
        ib = np.searchsorted(self.x, xs[:, 1:] + eps, side="left")
        return (ib > ia).any(axis=2)

    def kernel_road(self) -> tuple:
        """``(x, z, slopes, offsets)`` as :mod:`trackmodel._contact_kernel` reads the road."""
        return (self.x, self.z, self.slopes, self.off)

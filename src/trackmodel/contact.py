r"""Contact that can separate: the piecewise-linear model with unilateral track contact and
bump stops, solved exactly (trackride issue 11).

The article's model (section 2, "all tires are in contact with the ground") lets the track pull
a wheel down.  This model keeps every equation of :mod:`trackmodel.model` and changes only the
two forces that cannot be linear:

Model (deviations from static equilibrium, as in :mod:`trackmodel.model`)
-------------------------------------------------------------------------
* **Track contact, unilateral.**  The compression of the track/tyre under station *i* is
  :math:`c_i = F_{s,i}/K_{w,i} + a_i - y_{wi}`, with :math:`F_{s,i}` the static track load
  (:func:`trackmodel.model.static_equilibrium`: the hull weight at the centroid shared by the
  rigid hull through the series springs, plus each wheel's weight, :math:`g` = 9.80665 m/s^2).
  The total track force is

  .. math::

     T_i = K_{w,i}\,c_i + D_{w,i}\,\dot c_i \quad\text{if } c_i > 0 \text{ and that sum is } > 0,
     \qquad T_i = 0 \text{ otherwise}

  (the wheel is off the ground, or the track damper would pull).  In contact,
  :math:`T_i - F_{s,i}` is the linear model's dynamic force :math:`P_i`; off the ground the wheel
  feels :math:`-F_{s,i}` instead (its weight and the static spring preload).
* **Bump stop.**  With the suspension compression :math:`d_i = y_{wi} - y_o - L_i\theta`, the stop
  adds :math:`k_{b,i}(d_i - d_{b,i})` to the suspension force where :math:`d_i > d_{b,i}`
  (``bump_travel``, ``bump_stiffness`` of :class:`~trackmodel.params.VehicleParams`; none if
  ``bump_travel`` is None).

The equations of motion are those of :mod:`trackmodel.model` with these forces:
:math:`M_o\ddot y_o = \sum F_i`, :math:`J_o\ddot\theta = \sum L_i F_i`,
:math:`M_{wi}\ddot y_{wi} = (T_i - F_{s,i}) - F_i`, with
:math:`F_i = k_i d_i + D_i\dot d_i + k_{b,i}\max(d_i - d_{b,i}, 0)`.

Exact solution
--------------
A *mode* is one combination of the 5 contact states and the 5 stop states (a 10-bit integer).
Within a mode the model is LTI, :math:`\dot x = A_m x + G_m w`, with the road vector
:math:`w = [a_1..a_5, \dot a_1..\dot a_5, 1]` affine in time between the corners of the road
(:math:`\dot w = N w`).  So the state is propagated exactly:

* over an output step ``dt`` by the cached blocks of :math:`\exp([[A_m, G_m],[0, N]]\,dt)`
  (:func:`scipy.linalg.expm`), batched over the cases that share a mode and have no road corner
  inside the step;
* inside a step (to a corner, to a switching instant, or to evaluate a switching function) by
  the cached eigen-decomposition of :math:`A_m`,
  :math:`q(\tau) = e^{\Lambda\tau}q_0 + \tau\varphi_1(\Lambda\tau)g_0
  + \tau^2\varphi_2(\Lambda\tau)g_1`,
  or, for a defective :math:`A_m` (one wheel or none on the ground: a rigid-body mode), by
  the same formula on a basis that completes the eigenvectors with the Jordan chains of the
  rigid-body modes (:func:`_modal_jordan`, closed form), ``expm`` of the augmented matrix only
  where that basis fails its check.

The switching functions are, per station,
:math:`\sigma_i = \min(c_i, c_i + (D_{w,i}/K_{w,i})\dot c_i)` [m] (contact iff > 0) and
:math:`d_i - d_{b,i}` [m] (stop engaged iff > 0).  At the end of each step they are checked
against the mode; where one disagrees, its root inside the step is found by
:func:`scipy.optimize.brentq` on the exact within-step solution (``xtol`` 1e-15 s), the state is
propagated to the earliest root, the mode switches and the step continues.  The root is that of
:math:`\sigma = \mp\epsilon/2` with :math:`\epsilon` = :data:`SIGMA_TOL` = 1e-13 m (so that a
switch just made is not found again), which places each instant within about
:math:`\epsilon/|\dot\sigma|` of the exact root, i.e. to round-off.  At a road corner the rate
input jumps, so the contact function of a station can jump; the mode is re-checked there.

Two paths run this same algorithm: a compiled kernel (:mod:`trackmodel._contact_kernel`,
numba, case by case; scipy's ``brentq`` ported line by line), used for calls of at least
:data:`CONTACT_MIN_WORK` case-steps where numba is importable, and the numpy reference path
(batched over cases; ``TRACKMODEL_KERNEL=numpy`` forces it).  They agree to round-off
(``tests/test_contact_kernel.py``).  The per-mode tables are built once per parameter set and
output step, with BLAS limited to one thread (:func:`_one_blas_thread`).

Like the grid check of :func:`trackmodel.metrics.critical_speed`, a switching function that
crosses zero twice within one output step (1 ms by default) is not seen; the wheel-hop period of
the reference set is about 30 ms.

The outputs are those of :data:`trackmodel.model.OUTPUT_NAMES` (``P_tot_i`` is :math:`T_i`,
``P_dyn_i`` is :math:`T_i - F_{s,i}`), plus :data:`EXTRA_OUTPUTS`.  Verified against
:func:`scipy.integrate.solve_ivp` with event location (``tests/test_contact.py``) and against the
linear solver where no switch happens.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import numpy as np
import pandas as pd
from scipy.linalg import expm
from scipy.optimize import brentq

from ._tools import check_number, field_error, pwl_eval, rule_error
from .inputs import InputError, RoadProfile, wheel_path
from .model import OUTPUT_NAMES, _second_order_to_states, mass_damping_stiffness, \
    static_equilibrium
from .params import N_STATIONS, VehicleParams, load_params
from .reporting import pct_diff
from .search import first_crossing
from .solver import OutputTable, SolverError, default_t_end

__all__ = ["CONTACT_MODELS", "EXTRA_OUTPUTS", "ALL_OUTPUTS", "SIGMA_TOL", "ContactResponse",
           "simulate_contact", "contact_metrics", "mode_matrices", "ALL_ON", "sweep",
           "critical_speed", "simulate_entry", "compare_phrase", "model_of",
           "MODEL_TEXT"]

CONTACT_MODELS = ("linear", "unilateral")
"""``linear``: the article's model (:func:`trackmodel.solver.simulate`); ``unilateral``: this
one."""
MODEL_TEXT = {"linear": "the article's linear model (every wheel held on the ground)",
              "unilateral": "the contact model (wheels may leave the ground, bump stops act)"}
"""How the book names each model of :data:`CONTACT_MODELS`."""
NS = N_STATIONS
NX = 2 * (2 + NS)
NW = 2 * NS + 1
ALL_ON = (1 << NS) - 1
"""Mode of every wheel on the ground and no stop engaged (bits 0-4: contact, 5-9: stop)."""
SIGMA_TOL = 1e-13
"""Threshold of the switching functions [m] (see the module docstring)."""
_ST = range(1, NS + 1)
EXTRA_OUTPUTS: tuple[str, ...] = (tuple(f"a_{i}" for i in _ST) + tuple(f"c_{i}" for i in _ST)
                                  + tuple(f"F_bump_{i}" for i in _ST)
                                  + tuple(f"in_contact_{i}" for i in _ST))
"""Road height under station i [m], track compression c_i [m], bump-stop force [N] (on the hull,
up positive) and contact state (1 on the ground, 0 off) of each station."""
ALL_OUTPUTS = OUTPUT_NAMES + EXTRA_OUTPUTS


# -- mode matrices ---------------------------------------------------------------------------
@functools.lru_cache(maxsize=256)
def _chattering() -> SolverError:
    """The error of a contact problem that switches without end within one output step."""
    return rule_error("contact", "more than 10000 switches within one output step (chattering)",
                      "a well-posed contact problem", error=SolverError)


def _base(p: VehicleParams):
    """Second-order matrices without the track (suspension only) and the static loads."""
    n = 2 + NS
    M, C, K = mass_damping_stiffness(p)
    for i in range(NS):  # remove the track terms: they depend on the mode
        K[2 + i, 2 + i] -= p.K_w[i]
        C[2 + i, 2 + i] -= p.D_w[i]
    E = np.zeros((NS, n))  # suspension compression d_i = E[i] . q
    for i in range(NS):
        E[i, 0], E[i, 1], E[i, 2 + i] = -1.0, -p.L[i], 1.0
    Fs = static_equilibrium(p)["track_load_N"]
    return M, C, K, E, Fs


@functools.lru_cache(maxsize=8192)
def mode_matrices(p: VehicleParams, mode: int) -> tuple[np.ndarray, np.ndarray]:
    """``(A, G)`` of one mode: ``x' = A x + G w``, ``w = [a_1..a_5, a_1'..a_5', 1]``.

    Parameters
    ----------
    p : VehicleParams
        Parameter set (its bump stops included).
    mode : int
        Mode, a 10-bit integer: bit ``i`` (0-4) set means station ``i+1`` on the ground, bit
        ``5+i`` its bump stop engaged (:data:`ALL_ON`: every wheel down, no stop).

    Returns
    -------
    A : ndarray (14, 14)
        State matrix [1/s, 1/s^2] of the states of :data:`trackmodel.model.STATE_NAMES`.
    G : ndarray (14, 11)
        Input matrix of ``w``: road heights [m], their rates [m/s] and the constant 1 (the
        off-ground static load and the stop's preload, as accelerations [m/s^2]).
    """
    M, C, K, E, Fs = _base(p)
    n = M.shape[0]
    K = K.copy()
    C = C.copy()
    Fa = np.zeros((n, NS))
    Fv = np.zeros((n, NS))
    f = np.zeros(n)
    for i in range(NS):
        if mode >> i & 1:
            K[2 + i, 2 + i] += p.K_w[i]
            C[2 + i, 2 + i] += p.D_w[i]
            Fa[2 + i, i] = p.K_w[i]
            Fv[2 + i, i] = p.D_w[i]
        else:
            f[2 + i] -= Fs[i]
        if mode >> (NS + i) & 1:
            kb, tr = p.bump_stiffness[i], p.bump_travel[i]
            K += kb * np.outer(E[i], E[i])
            f += kb * tr * E[i]
    A, B = _second_order_to_states(M, C, K, Fa, Fv)
    Gm = np.zeros((NX, NW))
    Gm[:, :NS] = B[:, 0::2]
    Gm[:, NS:2 * NS] = B[:, 1::2]
    Gm[1::2, -1] = f / np.diag(M)
    A.setflags(write=False)
    Gm.setflags(write=False)
    return A, Gm


def _aug(p, mode):
    A, Gm = mode_matrices(p, mode)
    Z = np.zeros((NX + NW, NX + NW))
    Z[:NX, :NX] = A
    Z[:NX, NX:] = Gm
    Z[NX + np.arange(NS), NX + NS + np.arange(NS)] = 1.0  # a' = rate
    return Z


@functools.lru_cache(maxsize=8192)
def _step_mats(p: VehicleParams, mode: int, dt: float):
    E = expm(_aug(p, mode) * dt)
    Phi, Gam = E[:NX, :NX].copy(), E[:NX, NX:].copy()
    Phi.setflags(write=False)
    Gam.setflags(write=False)
    return Phi, Gam


@functools.lru_cache(maxsize=8192)
def _modal(p: VehicleParams, mode: int):
    """Eigen-decomposition of a mode's A, or None where A is (nearly) defective."""
    A, Gm = mode_matrices(p, mode)
    lam, V = np.linalg.eig(A)
    try:
        Vinv = np.linalg.inv(V)
    except np.linalg.LinAlgError:
        return None
    err = np.abs(V @ (lam[:, None] * Vinv) - A).max() / np.abs(A).max()
    if not (err < 1e-13 and np.linalg.cond(V) < 1e5):
        return None
    return lam, V, Vinv, Vinv @ Gm


@functools.lru_cache(maxsize=8192)
def _modal_jordan(p: VehicleParams, mode: int):
    """Modal data ``(lam, V, Vinv, Vinv G, pairs)`` of a mode's A, with the Jordan pairs of its
    rigid-body modes, or None where that fails its check.

    With one wheel or none on the ground, A has a zero eigenvalue of algebraic multiplicity
    ``2 r`` and geometric ``r`` (``r`` = 1 or 2 rigid-body motions ``u`` of the hull and wheels
    on the suspension springs, ``K u = 0``; then ``C u = 0`` too, since every damper is in
    parallel with a spring).  In the states of :data:`trackmodel.model.STATE_NAMES`
    (displacement, rate interleaved) ``x_a = [u; 0]`` has ``A x_a = 0`` and ``x_b = [0; u]``
    has ``A x_b = x_a``: a Jordan chain.  ``V`` holds the eigenvectors of the ``14 - 2 r``
    largest eigenvalues and the chains; ``A = V J Vinv`` with ``J`` diagonal except
    ``J[a, b] = 1`` for each pair ``(a, b)``.  Then, with the modal inputs ``g0 + tau g1``,
    coordinate ``a`` gains ``tau q_b + tau^2/2 g0_b + tau^3/6 g1_b`` over the diagonal formula
    (integrate ``q_a' = q_b + g0_a + tau g1_a``).  Checked: ``|V J Vinv - A| < 1e-12 |A|`` and
    ``cond(V) < 1e6``.  A mode without rigid-body motion whose eigenvectors failed
    :func:`_modal`'s check by round-off only is accepted here with a looser one (below).
    """
    md = _modal(p, mode)
    no_pairs = np.zeros((0, 2), np.int64)
    if md is not None:
        return (*md, no_pairs)
    A, Gm = mode_matrices(p, mode)
    lam, V = np.linalg.eig(A)
    _, sv, Vt = np.linalg.svd(A)
    r = int((sv < 1e-9 * sv.max()).sum())
    if r == 0:
        # no rigid-body mode: :func:`_modal`'s check (1e-13) failed by round-off only, e.g. a
        # reconstruction error of 2e-13 with cond(V) 2e3 (two close real eigenvalues); a
        # basis with cond(V) < 1e5 and error < 1e-11 is accurate to far below the outputs'
        # tolerances
        try:
            Vinv = np.linalg.inv(V)
        except np.linalg.LinAlgError:
            return None
        err = np.abs(V @ (lam[:, None] * Vinv) - A).max() / np.abs(A).max()
        if err < 1e-11 and np.linalg.cond(V) < 1e5:
            return lam, V, Vinv, Vinv @ Gm, no_pairs
        return None
    if 2 * r > NX:
        return None
    keep = np.argsort(-np.abs(lam), kind="stable")[:NX - 2 * r]
    cols = [V[:, keep]]
    pairs = []
    for k in range(r):
        xa = Vt[NX - 1 - k].copy()
        xa[1::2] = 0.0
        xb = np.zeros(NX)
        xb[1::2] = xa[0::2]
        cols += [xa[:, None], xb[:, None]]
        pairs.append((NX - 2 * r + 2 * k, NX - 2 * r + 2 * k + 1))
    VV = np.concatenate(cols, axis=1).astype(complex)
    lam = np.concatenate([lam[keep], np.zeros(2 * r)])
    J = np.diag(lam)
    for ia, ib in pairs:
        J[ia, ib] = 1.0
    try:
        Vinv = np.linalg.inv(VV)
    except np.linalg.LinAlgError:
        return None
    err = np.abs(VV @ J @ Vinv - A).max() / np.abs(A).max()
    if not (err < 1e-12 and np.linalg.cond(VV) < 1e6):
        return None
    return lam, VV, Vinv, Vinv @ Gm, np.array(pairs, np.int64)


def _phis(z):
    """``(e^z, phi1, phi2)`` with ``phi1 = (e^z - 1)/z``, ``phi2 = (e^z - 1 - z)/z^2`` (complex):
    from ``expm1`` where ``|z| >= 0.05``, a Taylor series (error < 1e-16) below."""
    small = np.abs(z) < 0.05
    em1 = np.expm1(z)
    if not small.any():
        return em1 + 1.0, em1 / z, (em1 - z) / (z * z)
    zs = np.where(small, 1.0, z)
    p1 = em1 / zs
    p2 = (em1 - z) / (zs * zs)
    zz = z[small]      # the same series, evaluated only where used
    p1[small] = 1 + zz * (0.5 + zz * (1 / 6 + zz * (1 / 24 + zz * (1 / 120 + zz / 720))))
    p2[small] = 0.5 + zz * (1 / 6 + zz * (1 / 24 + zz * (1 / 120 + zz * (
        1 / 720 + zz * (1 / 5040 + zz / 40320)))))
    return em1 + 1.0, p1, p2


def _propagator(p: VehicleParams, mode: int, x: np.ndarray, w: np.ndarray):
    """``tau -> state``: the exact state after ``tau`` [s] in one mode from ``x`` with the
    affine road ``w`` (the modal formula of the module docstring, its ``tau``-independent
    products computed once; ``expm`` of the augmented matrix where the mode has no
    eigen-decomposition)."""
    md = _modal_jordan(p, mode)
    if md is None:
        Z = _aug(p, mode)

        def prop(tau):
            if tau == 0.0:
                return x.copy()
            E = expm(Z * tau)
            return E[:NX, :NX] @ x + E[:NX, NX:] @ w
        return prop
    lam, V, Vinv, Gm, pairs = md
    qx = Vinv @ x
    g0 = Gm @ w
    g1 = Gm[:, :NS] @ w[NS:2 * NS]
    ia, ib = pairs[:, 0], pairs[:, 1]

    def prop(tau):
        if tau == 0.0:
            return x.copy()
        e, p1, p2 = _phis(lam * tau)
        q = e * qx + tau * p1 * g0 + tau * tau * p2 * g1
        if ia.size:
            q[ia] += tau * qx[ib] + 0.5 * tau * tau * g0[ib] + tau ** 3 / 6.0 * g1[ib]
        return (V @ q).real
    return prop


# -- switching functions ---------------------------------------------------------------------
@functools.lru_cache(maxsize=256)
def _sigma_data(p: VehicleParams):
    Fs = static_equilibrium(p)["track_load_N"]
    Kw = np.asarray(p.K_w)
    r = np.asarray(p.D_w) / Kw
    L = np.asarray(p.L)
    tr = np.asarray(p.bump_travel) if p.has_bump_stop else np.full(NS, np.inf)
    return Fs / Kw, r, L, tr


def _sigmas(p: VehicleParams, x: np.ndarray, a: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Switching functions (..., 10) [m]: contact (0-4) and stop (5-9); > 0 means 'on'."""
    c0, r, L, tr = _sigma_data(p)
    yw, ywd = x[..., 4::2], x[..., 5::2]
    c = c0 + a - yw
    cd = s - ywd
    sc = np.minimum(c, c + r * cd)
    d = yw - x[..., :1] - L * x[..., 2:3]
    return np.concatenate([sc, d - tr], axis=-1)


def _sigma_one(p: VehicleParams, x: np.ndarray, a: np.ndarray, s: np.ndarray, b: int) -> float:
    """Switching function ``b`` (0-9) of one state [m] (see :func:`_sigmas`)."""
    c0, r, L, tr = _sigma_data(p)
    if b < NS:
        c = c0[b] + a[b] - x[4 + 2 * b]
        return min(c, c + r[b] * (s[b] - x[5 + 2 * b]))
    i = b - NS
    return x[4 + 2 * i] - x[0] - L[i] * x[2] - tr[i]


_BITS = (np.arange(1 << (2 * NS))[:, None] >> np.arange(2 * NS)) & 1
_BITS.setflags(write=False)
_ON = _BITS.astype(bool)
_ON.setflags(write=False)


def _bits(mode) -> np.ndarray:
    return _BITS[mode]


def _inconsistent(sig: np.ndarray, mode) -> np.ndarray:
    on = _ON[mode]
    return (on & (sig < -SIGMA_TOL)) | (~on & (sig > SIGMA_TOL))


# -- the road of each case -------------------------------------------------------------------
@dataclass
class _Roads:
    road: RoadProfile
    V: np.ndarray        # (n,) speeds [m/s]
    off: np.ndarray      # (5,) distance of station i behind station 1 [m]
    knots: list          # per case: sorted knot times [s] of all stations

    def w(self, t, cases=None):
        """Heights and right slopes [m, m/s] at time ``t``: (n, 5) for a scalar ``t``,
        (n, n_t, 5) for an array."""
        V = self.V if cases is None else self.V[np.asarray(cases)]
        tt = np.asarray(t, float)
        xs = V[:, None, None] * tt.reshape(1, -1, 1) - self.off[None, None, :]
        z, sl = pwl_eval(self.road.x, self.road.z, xs.ravel())
        z = z.reshape(xs.shape)
        sl = sl.reshape(xs.shape) * V[:, None, None]
        if tt.ndim == 0:
            return z[:, 0], sl[:, 0]
        return z, sl

    def w1(self, c: int, t: float, t_slope: float) -> tuple[np.ndarray, np.ndarray]:
        """Case ``c``: heights (5,) at ``t`` and slopes (5,) [m/s] at ``t_slope``."""
        x, z, m = self.road.x, self.road.z, self._m
        V = self.V[c]
        xs = V * t - self.off
        j = np.minimum(np.maximum(np.searchsorted(x, xs, side="right") - 1, 0), x.size - 1)
        a = np.where(xs <= x[0], z[0], np.where(xs >= x[-1], z[-1], z[j] + m[j] * (xs - x[j])))
        xm = V * t_slope - self.off
        k = np.searchsorted(x, xm, side="right") - 1
        s = np.where((k >= 0) & (k < x.size - 1), m[np.minimum(np.maximum(k, 0), x.size - 1)],
                     0.0) * V
        return a, s

    def __post_init__(self):
        x, z = self.road.x, self.road.z
        dx = np.diff(x)
        m = np.where(dx > 0, np.diff(z) / np.where(dx > 0, dx, 1.0), 0.0)
        self._m = np.concatenate([m, [0.0]])

    def corner_steps(self, t: np.ndarray) -> np.ndarray:
        """(n, n_t - 1) True where a road corner lies inside grid step (t_j, t_j+1) for some
        station (a corner within round-off of a grid point counts as inside)."""
        xs = self.V[:, None, None] * t[None, :, None] - self.off[None, None, :]
        eps = 1e-12 * max(1.0, float(np.abs(self.road.x).max()))
        ia = np.searchsorted(self.road.x, xs[:, :-1] - eps, side="right")
        ib = np.searchsorted(self.road.x, xs[:, 1:] + eps, side="left")
        return (ib > ia).any(axis=2)


def _wvec(a, s):
    return np.concatenate([a, s, np.ones(a.shape[:-1] + (1,))], axis=-1)


# -- the single-case exact propagator with events --------------------------------------------
def _advance(p, roads: _Roads, c: int, x, mode: int, ta: float, tb: float, log: list):
    """Propagate case ``c`` exactly from ``ta`` to ``tb`` through corners and switches.

    Appends ``(t, bit, new_state)`` to ``log`` for every switch.  Returns ``(x, mode)``.
    """
    kn = roads.knots[c]
    t = ta
    guard = 0
    while True:
        j = np.searchsorted(kn, t, side="right")
        te = min(tb, kn[j]) if j < kn.size else tb
        h = te - t
        a, s = roads.w1(c, t, t + 0.5 * h if h > 0 else t)     # s: the slope of this piece
        # instantaneous switches at t (a corner can make the rate input, hence sigma, jump)
        bad = _inconsistent(_sigmas(p, x, a, s), mode)
        for b in np.nonzero(bad)[0]:
            mode ^= 1 << int(b)
            log.append((t, int(b), int(mode >> int(b) & 1)))
        if h <= 0:
            return x, mode
        w = _wvec(a, s)
        prop = _propagator(p, mode, x, w)
        xe = prop(h)
        sig_e = _sigmas(p, xe, a + s * h, s)
        bad = _inconsistent(sig_e, mode)
        if not bad.any():
            x, t = xe, te
            continue
        on = _bits(mode).astype(bool)
        best, bbit = h, -1
        for b in np.nonzero(bad)[0]:
            thr = -0.5 * SIGMA_TOL if on[b] else 0.5 * SIGMA_TOL

            def fb(tau, b=b, thr=thr, a=a, s=s):
                return _sigma_one(p, prop(tau), a + s * tau, s, b) - thr

            f0 = fb(0.0)
            if (f0 > 0) != bool(on[b]):      # already across the threshold: switch now
                best, bbit = 0.0, int(b)
                break
            r = brentq(fb, 0.0, h, xtol=1e-15, rtol=4 * np.finfo(float).eps)
            if r < best or bbit < 0:
                best, bbit = r, int(b)
        x = prop(best)
        t = t + best
        mode ^= 1 << bbit
        log.append((t, bbit, int(mode >> bbit & 1)))
        guard += 1
        if guard > 10000:
            raise _chattering()


# -- response --------------------------------------------------------------------------------
@dataclass
class ContactResponse(OutputTable):
    """Response of the contact model, batched over cases (speeds).

    Attributes
    ----------
    t : (n_t,) time [s];  y : (n_cases, n_t, n_outputs) outputs named in ``output_names``.
    params : VehicleParams;  speed_mps : (n_cases,) [m/s];  road : RoadProfile.
    switches : list of arrays (one per case), rows ``(t [s], station 1-5, kind, new_state)``,
        kind 0 = track contact, 1 = bump stop; new_state 1 = on the ground / stop engaged.
    mode : (n_cases, n_t) int mode at each grid point (bits: contact 0-4, stop 5-9).
    """

    t: np.ndarray
    y: np.ndarray
    output_names: tuple
    params: VehicleParams
    speed_mps: np.ndarray
    road: RoadProfile
    switches: list = field(repr=False)
    mode: np.ndarray = field(repr=False)
    x_grid: np.ndarray = field(repr=False)
    contact: str = "unilateral"

    @property
    def n_cases(self) -> int:
        return self.y.shape[0]

    @property
    def n_switches(self) -> np.ndarray:
        """Number of switches (contact and stop) per case."""
        return np.array([len(s) for s in self.switches])

    def airborne_intervals(self, case: int = 0) -> list[tuple[int, float, float]]:
        """``(station 1-5, t_off, t_on)`` of every span a wheel is off the ground [s]
        (``t_on`` = end of record if it has not landed)."""
        out = []
        sw = self.switches[case]
        for st in range(1, NS + 1):
            rows = sw[(sw[:, 1] == st) & (sw[:, 2] == 0)] if sw.size else sw
            t_off = None
            for tt, _, _, new in rows:
                if new == 0 and t_off is None:
                    t_off = tt
                elif new == 1 and t_off is not None:
                    out.append((st, float(t_off), float(tt)))
                    t_off = None
            if t_off is not None:
                out.append((st, float(t_off), float(self.t[-1])))
        return sorted(out, key=lambda r: r[1])

    @property
    def airborne_s(self) -> np.ndarray:
        """(n_cases, 5) total time each wheel is off the ground [s] (exact switch instants)."""
        out = np.zeros((self.n_cases, NS))
        for c in range(self.n_cases):
            for st, t0, t1 in self.airborne_intervals(c):
                out[c, st - 1] += t1 - t0
        return out

    @property
    def lift_off(self) -> np.ndarray:
        """(n_cases,) some wheel left the ground."""
        return self.airborne_s.sum(axis=1) > 0

    @property
    def bump_stop_hits(self) -> np.ndarray:
        """(n_cases, 5) number of times each bump stop engaged."""
        out = np.zeros((self.n_cases, NS), int)
        for c, sw in enumerate(self.switches):
            if sw.size:
                m = (sw[:, 2] == 1) & (sw[:, 3] == 1)
                np.add.at(out[c], sw[m, 1].astype(int) - 1, 1)
        return out

    def switch_table(self, case: int = 0):
        """Every switch of one case as a :class:`pandas.DataFrame`, in time order.

        Parameters
        ----------
        case : int
            Case index (0-based).

        Returns
        -------
        pandas.DataFrame
            ``t_s`` the switching instant [s], ``station`` (1-5), ``kind`` (``'track
            contact'`` or ``'bump stop'``), ``event`` (``'lands'``, ``'leaves the ground'``,
            ``'stop engages'``, ``'stop releases'``) and ``road_position_m`` the distance of
            that station from the road's start at that instant [m] (``V t - (L_1 - L_i)``).
        """
        sw = self.switches[case]
        contact = sw[:, 2] == 0
        on = sw[:, 3] == 1
        df = pd.DataFrame({"t_s": sw[:, 0], "station": sw[:, 1].astype(int),
                           "kind": np.where(contact, "track contact", "bump stop"),
                           "event": np.where(contact,
                                             np.where(on, "lands", "leaves the ground"),
                                             np.where(on, "stop engages", "stop releases"))})
        L = np.asarray(self.params.L)
        df["road_position_m"] = self.speed_mps[case] * df.t_s - (L[0] - L[df.station - 1])
        return df

    def crossing_table(self, case: int = 0, linear=None, t_max: float | None = None):
        """Road, wheel and track-force histories of one case (what the contact page plots).

        Parameters
        ----------
        case : int
            Case index (0-based).
        linear : Response, optional
            A linear-model response on the same time grid; adds its total track forces.
        t_max : float, optional
            Last time kept [s] (default: the whole record).

        Returns
        -------
        pandas.DataFrame
            ``t`` [s] and per station ``i``: ``a_i`` road height [m], ``y_wi`` wheel height
            [m], ``T_i`` total track force [N], ``P_tot_linear_i`` the linear model's [N]
            (with ``linear``) and ``in_contact_i`` (1 on the ground, 0 off).
        """
        keep = self.t <= (self.t[-1] if t_max is None else t_max)
        cols = {"t": self.t[keep]}
        for i in range(1, NS + 1):
            cols[f"a_{i}"] = self[f"a_{i}"][case][keep]
            cols[f"y_w{i}"] = self[f"y_w{i}"][case][keep]
            cols[f"T_{i}"] = self[f"P_tot_{i}"][case][keep]
            if linear is not None:
                cols[f"P_tot_linear_{i}"] = linear[f"P_tot_{i}"][case][keep]
            cols[f"in_contact_{i}"] = self[f"in_contact_{i}"][case][keep]
        return pd.DataFrame(cols)

    def crossing_end_s(self, case: int = 0, factor: float = 1.3, settle_s: float = 0.6
                       ) -> float:
        """End of the plotted window of a crossing [s]: ``factor`` times the time the vehicle
        takes to cross the road (its last knot plus the wheelbase ``L_1 - L_5``), plus
        ``settle_s``, at most the end of the record.

        Parameters
        ----------
        case : int
            Case index (0-based).
        factor : float
            Multiple of the crossing time (dimensionless).
        settle_s : float
            Time added [s].

        Returns
        -------
        float
            Time [s].
        """
        span = float(self.road.x[-1]) + self.params.L[0] - self.params.L[-1]
        return float(min(self.t[-1], factor * span / self.speed_mps[case] + settle_s))

    def extrema(self, name: str = "y_o_ddot", n_pts: int = 41) -> dict[str, np.ndarray]:
        """Min and max of an output per case, refined between grid points.

        The grid extremum's two neighbouring steps are re-evaluated at ``n_pts`` points each
        with the exact propagator (corners and switches included), then the best of those is
        refined by a bounded scalar search on the exact solution.  Only the outputs that are
        functions of the state (hull and wheel motion, suspension forces) are refined; others
        are the grid values.
        """
        k = self.index(name)
        Y = self.y[:, :, k]
        res = {"min": np.empty(self.n_cases), "max": np.empty(self.n_cases),
               "t_min": np.empty(self.n_cases), "t_max": np.empty(self.n_cases)}
        roads = _make_roads(self.road, self.params, self.speed_mps)
        for c in range(self.n_cases):
            for key, sign in (("max", 1.0), ("min", -1.0)):
                j = int(np.argmax(sign * Y[c]))
                v, tv = Y[c, j], self.t[j]
                if name in _STATE_OUTPUTS and 0 < j < self.t.size - 1:
                    v2, t2 = _refine(self, roads, c, j, k, sign, n_pts)
                    if sign * v2 > sign * v:
                        v, tv = v2, t2
                res[key][c], res["t_" + key][c] = v, tv
        return res


_STATE_OUTPUTS = ("y_o", "y_o_dot", "y_o_ddot", "theta", "theta_dot", "theta_ddot")


def _refine(resp, roads, c, j, k, sign, n_pts):
    """Extremum of output ``k`` of case ``c`` near grid point ``j``: a scan of the two
    neighbouring steps at ``n_pts`` points each, then a bounded Brent search, both on the exact
    solution (propagated from the grid state at ``t[j-1]`` through corners and switches)."""
    from scipy.optimize import minimize_scalar

    p = resp.params
    t = resp.t
    x0 = resp.x_grid[c, j - 1].copy()
    m0 = int(resp.mode[c, j - 1])
    out = _state_output(p, resp.output_names[k])
    states = _advance_many_fn(p, roads, c, x0, m0, t[j - 1], t[1] - t[0])

    def val(tt):
        X, M = states(np.array([tt]))
        return float(out(X, M)[0])

    taus = np.linspace(t[j - 1], t[j + 1], 2 * n_pts - 1)
    vals = out(*states(taus))
    i = int(np.argmax(sign * vals))
    lo, hi = taus[max(i - 1, 0)], taus[min(i + 1, taus.size - 1)]
    r = minimize_scalar(lambda tt: -sign * val(tt), bounds=(lo, hi), method="bounded",
                        options={"xatol": 1e-12})
    if -r.fun > sign * vals[i]:
        return sign * -r.fun, float(r.x)
    return vals[i], taus[i]


def _state_output(p: VehicleParams, name: str):
    """``(X (k, 14), modes (k,)) -> (k,)``: one output of :data:`_STATE_OUTPUTS` (the same
    arithmetic as :func:`_outputs`, for few states at a time)."""
    col = {"y_o": 0, "y_o_dot": 1, "theta": 2, "theta_dot": 3}
    if name in col:
        return lambda X, M: X[:, col[name]]
    L, k, D = np.asarray(p.L), np.asarray(p.k), np.asarray(p.D)
    kb = np.asarray(p.bump_stiffness) if p.has_bump_stop else None
    tr = np.asarray(p.bump_travel) if p.has_bump_stop else None
    w, div = (np.ones(NS), p.M_o) if name == "y_o_ddot" else (L, p.J_o)

    def f(X, M):
        d = X[:, 4::2] - X[:, :1] - L * X[:, 2:3]
        dd = X[:, 5::2] - X[:, 1:2] - L * X[:, 3:4]
        F = k * d + D * dd
        if kb is not None:
            F = F + _BITS[M][:, NS:] * kb * (d - tr)
        return (F * w).sum(-1) / div
    return f


def _advance_many_fn(p, roads, c, x0, m0, ta, dt):
    """``taus -> (X, modes)``: case ``c`` advanced exactly from ``(x0, m0)`` at ``ta`` to each
    time of ``taus`` (the compiled kernel where it runs, else :func:`_advance`)."""
    kern = _kernel_for(CONTACT_MIN_WORK)
    tab = _tables(p, float(dt)) if kern is not None else None

    def slow(taus):
        res = [_advance(p, roads, c, x0, m0, ta, float(tt), []) for tt in taus]
        return np.array([r[0] for r in res]), np.array([r[1] for r in res], np.int64)

    if tab is None or not tab.ok:
        return slow
    from ._contact_kernel import CHATTER, NEED_LOG
    rd = roads.road
    fixed = (roads.knots[c], float(roads.V[c]), roads.off, rd.x, rd.z, roads._m,
             *_sigma_data(p), tab.ready, tab.LAM, tab.VV, tab.VI, tab.VG, tab.JP, tab.NJ)
    logs = [np.zeros(64), np.zeros(64, np.int64), np.zeros(64, np.int64)]
    x0 = np.array(x0, float)

    def fast(taus):
        taus = np.asarray(taus, float)
        X = np.empty((taus.size, NX))
        M = np.empty(taus.size, np.int64)
        nl = np.zeros(1, np.int64)
        while True:
            i, st = kern["advance_many"](x0, int(m0), float(ta), taus, X, M, *fixed, *logs, nl)
            if st == 0:
                return X, M
            if st == NEED_LOG:
                size = 4 * logs[0].size
                logs[:] = [np.zeros(size), np.zeros(size, np.int64), np.zeros(size, np.int64)]
            elif st == CHATTER:
                raise _chattering()
            elif not tab.fill(int(st) - 1):
                return slow(taus)
    return fast


def _outputs(p: VehicleParams, X: np.ndarray, a: np.ndarray, s: np.ndarray, mode: np.ndarray,
             names: Sequence[str]) -> np.ndarray:
    """Outputs (..., n_names) from states X (..., 14), road a, s (..., 5) and modes (...)."""
    M, C, K, E, Fs = _base(p)
    yo, yod, th, thd = X[..., 0], X[..., 1], X[..., 2], X[..., 3]
    yw, ywd = X[..., 4::2], X[..., 5::2]
    L = np.asarray(p.L)
    d = yw - yo[..., None] - L * th[..., None]
    dd = ywd - yod[..., None] - L * thd[..., None]
    bits = _bits(mode)
    on = bits[..., :NS].astype(float)
    stop = bits[..., NS:].astype(float)
    if p.has_bump_stop:
        Fb = stop * np.asarray(p.bump_stiffness) * (d - np.asarray(p.bump_travel))
    else:
        Fb = np.zeros_like(d)
    F = np.asarray(p.k) * d + np.asarray(p.D) * dd + Fb
    Kw, Dw = np.asarray(p.K_w), np.asarray(p.D_w)
    c = Fs / Kw + a - yw
    T = on * (Kw * c + Dw * (s - ywd))
    out = {"y_o": yo, "y_o_dot": yod, "y_o_ddot": F.sum(-1) / p.M_o, "theta": th,
           "theta_dot": thd, "theta_ddot": (F * L).sum(-1) / p.J_o}
    for i in range(NS):
        out[f"y_w{i + 1}"] = yw[..., i]
        out[f"y_w{i + 1}_dot"] = ywd[..., i]
        out[f"defl_{i + 1}"] = d[..., i]
        out[f"P_dyn_{i + 1}"] = T[..., i] - Fs[i]
        out[f"P_tot_{i + 1}"] = T[..., i]
        out[f"a_{i + 1}"] = a[..., i]
        out[f"c_{i + 1}"] = c[..., i]
        out[f"F_bump_{i + 1}"] = Fb[..., i]
        out[f"in_contact_{i + 1}"] = on[..., i]
    return np.stack([np.broadcast_to(out[n], X.shape[:-1]) for n in names], axis=-1)


def _make_roads(road: RoadProfile, p: VehicleParams, V: np.ndarray) -> _Roads:
    z = road.z
    dx = np.diff(road.x)
    if np.any((dx == 0) & (np.diff(z) != 0)):
        raise rule_error(road.name, "the contact model needs a continuous road (this one has a jump)",
                         "a road without jumps, e.g. with --envelope R", error=InputError)
    off = np.asarray(p.L[0]) - np.asarray(p.L)
    knots = [np.unique(((road.x[None, :] + off[:, None]) / v).ravel()) for v in V]
    return _Roads(road, np.asarray(V, float), off, knots)


def simulate_contact(params: "VehicleParams | str | None", road: RoadProfile,
                     speed_mps: "float | Iterable[float]", *, t_end: float | None = None,
                     dt: float = 1e-3, outputs: Sequence[str] | None = None,
                     progress: bool = False) -> ContactResponse:
    """Simulate the contact model exactly for one parameter set and one or many speeds.

    Parameters
    ----------
    params : VehicleParams, name or path
        Parameter set; its ``bump_travel`` / ``bump_stiffness`` define the bump stops.
    road : RoadProfile
        What the wheels roll on (point contact, or :meth:`~trackmodel.inputs.RoadProfile.envelope`
        / :meth:`~trackmodel.inputs.RoadProfile.bridged`); must be continuous.
    speed_mps : float or sequence
        Speeds [m/s], one case each (batched).
    t_end : float, optional
        Simulated time [s]; default :func:`trackmodel.solver.default_t_end` for the slowest.
    dt : float
        Output step [s] (1 ms).  Grid values are exact to round-off.
    outputs : sequence of str, optional
        Subset of :data:`ALL_OUTPUTS` (default all).
    progress : bool
        Print the progress of the time loop (every 10 %) on stdout.

    Returns
    -------
    ContactResponse
    """
    p = load_params(params)
    V = np.atleast_1d(np.asarray(speed_mps, float))
    if not np.all(np.isfinite(V) & (V > 0)):
        raise rule_error("speed", None, "finite speeds > 0 m/s", error=InputError)
    check_number(dt, "dt", lo=0.0, unit="s", error=SolverError)
    if t_end is None:
        t_end = default_t_end(road, V, p.L)
    names = ALL_OUTPUTS if outputs is None else tuple(outputs)
    unknown = [n for n in names if n not in ALL_OUTPUTS]
    if unknown:
        raise rule_error("outputs", f"unknown {unknown[0]!r}", ', '.join(ALL_OUTPUTS), error=SolverError)
    n_t = int(round(t_end / dt)) + 1
    t = dt * np.arange(n_t)
    n = V.size
    roads = _make_roads(road, p, V)
    X = np.zeros((n, NX))
    mode = np.full(n, ALL_ON, dtype=np.int64)
    Xg = np.empty((n, n_t, NX))
    Mg = np.empty((n, n_t), dtype=np.int64)
    Ag = np.empty((n, n_t, NS))
    Sg = np.empty((n, n_t, NS))
    logs: list[list] = [[] for _ in range(n)]
    # the road under every station on the grid: heights and right-hand slopes
    # (right-hand slopes: the slope of the step that starts at t_j; a step with a corner
    # inside, or within round-off of its ends, is propagated by _advance)
    Ag[:], Sg[:] = roads.w(t)
    corner = roads.corner_steps(t)
    a, s = Ag[:, 0], Sg[:, 0]
    # resolve the initial mode (e.g. a road that starts above zero)
    for c in np.nonzero(_inconsistent(_sigmas(p, X, a, s), mode).any(axis=1))[0]:
        X[c], mode[c] = _advance(p, roads, c, X[c], int(mode[c]), 0.0, 0.0, logs[c])
    Xg[:, 0], Mg[:, 0] = X, mode
    kern = _kernel_for(n * n_t)
    if kern is None or not _run_compiled(kern, p, roads, t, dt, Xg, Mg, Ag, Sg, corner, logs,
                                         progress):
        _run_numpy(p, roads, t, dt, Xg, Mg, Ag, Sg, corner, logs, progress)
    Y = _outputs(p, Xg, Ag, Sg, Mg, names)
    sw = []
    for lg in logs:
        arr = np.array([(tt, b % NS + 1, b // NS, new) for tt, b, new in lg], float)
        sw.append(arr.reshape(-1, 4))
    return ContactResponse(t=t, y=Y, output_names=names, params=p, speed_mps=V, road=road,
                           switches=sw, mode=Mg, x_grid=Xg)


def _run_numpy(p, roads, t, dt, Xg, Mg, Ag, Sg, corner, logs, progress):
    """The time loop, batched over cases (the reference path): the grid step of every case by
    its mode's cached ``expm`` blocks, then :func:`_advance` for the cases with a road corner
    inside the step or a switching function that disagrees with the mode at its end."""
    n_t = t.size
    X, mode = Xg[:, 0].copy(), Mg[:, 0].copy()
    Phis = {}
    for j in range(n_t - 1):
        Xg[:, j], Mg[:, j] = X, mode
        a, s = Ag[:, j], Sg[:, j]
        ta, tb = t[j], t[j + 1]
        h = tb - ta
        W = _wvec(a, s)
        Xn = np.empty_like(X)
        for m in np.unique(mode):
            sel = mode == m
            m = int(m)
            if m not in Phis:
                Phis[m] = _step_mats(p, m, float(dt))
            Phi, Gam = Phis[m]
            Xn[sel] = X[sel] @ Phi.T + W[sel] @ Gam.T
        slow = corner[:, j] | _inconsistent(_sigmas(p, Xn, a + s * h, s), mode).any(axis=1)
        for c in np.nonzero(slow)[0]:
            Xn[c], mode[c] = _advance(p, roads, c, X[c], int(mode[c]), ta, tb, logs[c])
        X = Xn
        if progress and j % max(n_t // 10, 1) == 0:
            print(f"[contact] {100 * j / n_t:.0f} %", flush=True)
    Xg[:, -1], Mg[:, -1] = X, mode


CONTACT_MIN_WORK = 500
"""Case-steps of a :func:`simulate_contact` call from which the compiled kernel
(:mod:`trackmodel._contact_kernel`) runs, when :func:`trackmodel._kernel.backend` allows numba
(``TRACKMODEL_KERNEL=numpy`` forces the numpy path).  A rule on the call alone, as for the
linear solver: loading numba and the cached kernel costs about 0.5 s, what the numpy path
takes for some 500 case-steps."""


def _kernel_for(work: int):
    """The compiled contact kernel for a call of ``work`` case-steps, or None (numpy path)."""
    import os

    from . import _contact_kernel
    from ._kernel import backend
    if os.environ.get("TRACKMODEL_KERNEL", "auto").strip().lower() == "numpy":
        return None
    if work < CONTACT_MIN_WORK or backend(None) != "numba":
        return None
    return _contact_kernel.get()


class _Tables:
    """Per-mode rows the compiled kernel reads (step blocks for ``dt``, modal data), filled on
    demand; ``ok`` turns False if a mode has no modal basis (then the numpy path runs)."""

    def __init__(self, p: VehicleParams, dt: float):
        nm = 1 << (2 * NS)
        self.p, self.dt, self.ok = p, dt, True
        self.ready = np.zeros(nm, np.bool_)
        self.PHI = np.zeros((nm, NX, NX))
        self.GAM = np.zeros((nm, NX, NW))
        self.LAM = np.zeros((nm, NX), complex)
        self.VV = np.zeros((nm, NX, NX), complex)
        self.VI = np.zeros((nm, NX, NX), complex)
        self.VG = np.zeros((nm, NX, NW), complex)
        self.JP = np.zeros((nm, 2, 2), np.int64)
        self.NJ = np.zeros(nm, np.int64)

    def fill(self, m: int) -> bool:
        with _one_blas_thread():
            md = _modal_jordan(self.p, m)
            if md is None:
                self.ok = False
                return False
            lam, V, Vinv, VG, pairs = md
            self.PHI[m], self.GAM[m] = _step_mats(self.p, m, self.dt)
        self.LAM[m], self.VV[m], self.VI[m], self.VG[m] = lam, V, Vinv, VG
        self.NJ[m] = pairs.shape[0]
        self.JP[m, :pairs.shape[0]] = pairs
        self.ready[m] = True
        return True

    def args(self):
        return (self.ready, self.PHI, self.GAM, self.LAM, self.VV, self.VI, self.VG, self.JP,
                self.NJ)


_BLAS: dict = {}


def _one_blas_thread():
    """A context that limits BLAS/LAPACK to one thread (:mod:`threadpoolctl`).

    A mode's decompositions are a few calls on 14 x 14 matrices: with two BLAS threads they ran
    2.3 times slower on the 2-core machine (one contact critical speed of a new parameter set,
    0.65 s against 1.5 s, ``OPENBLAS_NUM_THREADS`` 1 and 2), the threads' start and wait
    costing more than the work.  The controller (which finds the loaded BLAS libraries) is
    built once per process."""
    if "c" not in _BLAS:
        from threadpoolctl import ThreadpoolController
        _BLAS["c"] = ThreadpoolController()
    return _BLAS["c"].limit(limits=1, user_api="blas")


@functools.lru_cache(maxsize=4)
def _tables(p: VehicleParams, dt: float) -> _Tables:
    """The kernel's tables of one parameter set and output step (about 12 MB each, all 1024
    modes' rows allocated; a few kept, so that a study over many sets stays small)."""
    return _Tables(p, dt)


def _run_compiled(kern, p, roads, t, dt, Xg, Mg, Ag, Sg, corner, logs, progress) -> bool:
    """The time loop by the compiled kernel; False (nothing to use) if some mode met has no
    modal basis.  Switch logs are appended to ``logs``."""
    from ._contact_kernel import CHATTER, NEED_LOG
    tab = _tables(p, float(dt))
    if not tab.ok:
        return False
    n, n_t = Mg.shape
    kn_ptr = np.zeros(n + 1, np.int64)
    kn_ptr[1:] = np.cumsum([k.size for k in roads.knots])
    kn_all = np.concatenate(roads.knots) if n else np.zeros(0)
    rd = roads.road
    sd = _sigma_data(p)
    size = 256
    LT, LB, LN = np.zeros((n, size)), np.zeros((n, size), np.int64), np.zeros((n, size),
                                                                              np.int64)
    NLOG = np.zeros(n, np.int64)
    jstart = np.zeros(n, np.int64)
    groups = np.array_split(np.arange(n), min(n, 10)) if progress else [np.arange(n)]
    for gi, grp in enumerate(groups):
        while True:
            st, c = kern["run"](int(grp[0]), int(grp[-1]) + 1, Xg, Mg, jstart, t, Ag, Sg, corner,
                                kn_all, kn_ptr, roads.V, roads.off, rd.x, rd.z, roads._m, *sd,
                                *tab.args(), LT, LB, LN, NLOG)
            if st == 0:
                break
            if st == NEED_LOG:
                size *= 4
                LT, LB, LN = (np.concatenate([A, np.zeros((n, size - A.shape[1]), A.dtype)],
                                             axis=1) for A in (LT, LB, LN))
            elif st == CHATTER:
                raise _chattering()
            elif not tab.fill(int(st) - 1):
                return False
        if progress:
            print(f"[contact] {100 * (gi + 1) / len(groups):.0f} % of the cases", flush=True)
    for c in range(n):
        k = int(NLOG[c])
        logs[c].extend(zip(LT[c, :k].tolist(), LB[c, :k].tolist(), LN[c, :k].tolist()))
    return True


def contact_metrics(resp: ContactResponse, case: int = 0) -> dict:
    """The contact keys of one case, as ``trackmodel run --json`` prints them.

    Parameters
    ----------
    resp : ContactResponse
        A contact-model response.
    case : int
        Case index (0-based).

    Returns
    -------
    dict
        ``contact`` (the model's name), ``lift_off`` (bool), ``airborne_s`` (per station, time
        off the ground [s]), ``bump_stop_hits`` (per station, count), ``n_switches`` (count).
    """
    return {"contact": resp.contact, "lift_off": bool(resp.lift_off[case]),
            "airborne_s": [float(v) for v in resp.airborne_s[case]],
            "bump_stop_hits": [int(v) for v in resp.bump_stop_hits[case]],
            "n_switches": int(resp.n_switches[case])}


# -- sweeps over speed -----------------------------------------------------------------------
def sweep(params: "VehicleParams | str | None", road: RoadProfile, speeds_mps, *,
          settle: float = 1.5, dt: float = 1e-3, max_ratio: float = 1.5, chunk: int = 256,
          refine: bool = False, output: str = "y_o_ddot") -> dict:
    """Contact-model runs of many speeds, batched in groups of similar simulated length.

    Speeds are sorted and grouped so that within a group the slowest case's length
    ``(x_end + L_1 - L_5)/V + settle`` is at most ``max_ratio`` times the fastest one's (one
    :func:`simulate_contact` call per group).

    Parameters
    ----------
    params : VehicleParams, name or path
        Parameter set.
    road : RoadProfile
        What the wheels roll on (continuous).
    speeds_mps : array_like
        Speeds [m/s], any order.
    settle : float
        Time simulated after station 5 leaves the road's last knot [s].
    dt : float
        Output step [s].
    max_ratio : float
        Largest ratio of simulated lengths within one group (dimensionless, >= 1).
    chunk : int
        Largest number of speeds in one group.
    refine : bool
        Refine the extrema between grid points (:meth:`ContactResponse.extrema`).
    output : str
        Output whose extrema are taken (a name of :data:`ALL_OUTPUTS`; default the hull
        acceleration [m/s^2]).

    Returns
    -------
    dict of arrays (n,) in the order of ``speeds_mps``
        ``min``, ``max`` of ``output`` (grid values, or refined between grid points with
        ``refine``), ``peak`` (largest absolute value), ``n_switches``, ``lift_off``,
        ``airborne_s`` (n, 5), ``bump_stop_hits`` (n, 5), and ``t_end`` the simulated length.
    """
    p = load_params(params)
    V = np.atleast_1d(np.asarray(speeds_mps, float))
    span = float(road.x[-1]) + (p.L[0] - p.L[-1])

    def t_end(v):
        return span / v + settle

    order = np.argsort(V, kind="stable")
    n = V.size
    out = {"min": np.empty(n), "max": np.empty(n), "n_switches": np.empty(n, int),
           "lift_off": np.empty(n, bool), "airborne_s": np.empty((n, NS)),
           "bump_stop_hits": np.empty((n, NS), int), "t_end": np.empty(n)}
    s = 0
    while s < n:
        e = s + 1
        while e < n and e - s < chunk and t_end(V[order[s]]) <= max_ratio * t_end(V[order[e]]):
            e += 1
        sel = order[s:e]
        te = t_end(V[sel].min())
        r = simulate_contact(p, road, V[sel], t_end=te, dt=dt, outputs=[output])
        if refine:
            ex = r.extrema(output)
            lo, hi = ex["min"], ex["max"]
        else:
            lo, hi = r.y[:, :, 0].min(axis=1), r.y[:, :, 0].max(axis=1)
        out["min"][sel], out["max"][sel] = lo, hi
        out["n_switches"][sel] = r.n_switches
        out["lift_off"][sel] = r.lift_off
        out["airborne_s"][sel] = r.airborne_s
        out["bump_stop_hits"][sel] = r.bump_stop_hits
        out["t_end"][sel] = te
        s = e
    out["peak"] = np.maximum(np.abs(out["min"]), np.abs(out["max"]))
    out["speed_mps"] = V
    return out


def critical_speed(params: "VehicleParams | str | None", road: RoadProfile, limit_mps2,
                   v_min: float = 5.0 / 3.6, v_max: float = 100.0 / 3.6, n_sweep: int = 30,
                   xtol: float = 1e-4, dt: float = 1e-3, settle: float = 1.5):
    """Lowest speed at which the contact model's peak ``|hull acceleration|`` reaches a limit.

    As :func:`trackmodel.metrics.critical_speed` (first sweep point over the limit, then false
    position on the refined peak inside that sweep interval: the package's one speed search,
    :func:`trackmodel.search.first_crossing`, for all limits at once), with a coarser default
    sweep (30 speeds from 5 to 100 km/h, a spacing of 3.3 km/h: the contact runs cost more, and
    the slow speeds most, since a run lasts the time to cross the road; on the reference set
    this takes a seventh of the time of 50 speeds from 2 km/h and moves the critical speeds by
    less than 1e-4 km/h).  A crossing of the limit and back between two sweep speeds is missed,
    as in :func:`trackmodel.metrics.critical_speed`.  Returns a
    :class:`trackmodel.metrics.CriticalSpeed` (the same result type and search rule,
    :meth:`~trackmodel.metrics.CriticalSpeed.from_crossing`: its ``outcome`` is the crossing
    speed, ``above(v_max)`` or ``below(v_min)``), or a list of them if ``limit_mps2`` is a
    sequence (one sweep shared by all limits).

    Parameters
    ----------
    params : VehicleParams, name or path
        Parameter set.
    road : RoadProfile
        What the wheels roll on (continuous).
    limit_mps2 : float or sequence of float
        Peak hull acceleration limit(s) [m/s^2] (> 0).
    v_min, v_max : float
        Speed range of the sweep [m/s] (0 < v_min < v_max).
    n_sweep : int
        Number of sweep speeds (evenly spaced).
    xtol : float
        Largest width of the final bracket of the speed [m/s].
    dt : float
        Output step [s].
    settle : float
        Time simulated after station 5 leaves the road's last knot [s] (:func:`sweep`).

    Returns
    -------
    CriticalSpeed or list of CriticalSpeed
        Each with its censored ``outcome`` [m/s].
    """
    p = load_params(params)
    lims = np.atleast_1d(np.asarray(limit_mps2, float))
    if not np.all(np.isfinite(lims) & (lims > 0)):
        raise field_error("limit", limit_mps2, "finite and > 0", unit="m/s^2", error=InputError)
    if not (0 < v_min < v_max):
        raise rule_error("speed range", f"got [{v_min!r}, {v_max!r}] m/s", "0 < v_min < v_max",
                         error=InputError)
    from .metrics import CriticalSpeed

    def g(idx, v):          # one contact run per distinct speed, shared by the limits
        u, inv = np.unique(v, return_inverse=True)
        peak = sweep(p, road, u, dt=dt, refine=True, settle=settle)["peak"]
        return peak[inv] - lims[idx]

    r = first_crossing(g, lims.size, v_min, v_max, n_sweep=int(n_sweep), xtol=xtol)
    out = [CriticalSpeed.from_crossing(r, j, float(lim)) for j, lim in enumerate(lims)]
    return out if np.ndim(limit_mps2) else out[0]


# -- the library entry: trackmodel.simulate(..., contact=, envelope=, bridging=) ---------------
def simulate_entry(params, road, speed_mps, contact: str = "linear",
                   envelope: float | None = None, bridging: float | None = None, *,
                   t_end=None, dt: float = 1e-3, t0: float = 0.0, x0=None,
                   method: str = "exact", outputs: Sequence[str] | None = None,
                   reduce=None) -> "tuple[RoadProfile | None, ContactResponse | None]":
    """The contact and wheel-path options of :func:`trackmodel.solver.simulate`.

    Checks ``contact``, applies the wheel path (:func:`trackmodel.inputs.wheel_path`) and, for
    ``contact='unilateral'``, runs :func:`simulate_contact`.

    Parameters
    ----------
    params : VehicleParams, name, or sequence of them
        Parameter set(s) as given to ``simulate``; ``'unilateral'`` takes one set.
    road : RoadProfile, StationInputs or None
        The road as given to ``simulate``; a wheel path and ``'unilateral'`` need a
        :class:`~trackmodel.inputs.RoadProfile`.
    speed_mps : float or sequence of float
        Speed(s) [m/s].
    contact : {'linear', 'unilateral'}
        ``'linear'``: every wheel held on the ground (the article's model);
        ``'unilateral'``: this module's model.
    envelope : float, optional
        Radius [m] (> 0) of the wheel whose envelope the wheels roll on.
    bridging : float, optional
        Track-bridging span [m], at most the vehicle's wheelbase ``L_1 - L_5`` (of the
        shortest set given).
    t_end : float, optional
        Simulated time [s] (``'unilateral'``: one value).
    dt : float
        Output step [s].
    t0 : float
        Time station 1 reaches the road's start [s]; ``'unilateral'``: 0 only.
    x0 : array, optional
        Initial state; ``'unilateral'``: rest only (None).
    method : {'exact', 'zoh'}
        ``'unilateral'``: ``'exact'`` only.
    outputs : sequence of str, optional
        Outputs to compute (``'unilateral'``: names of :data:`ALL_OUTPUTS`).
    reduce : Reduction, optional
        ``'unilateral'``: None only.

    Returns
    -------
    (RoadProfile or None, ContactResponse or None)
        The road the wheels roll on, and the contact model's response (None for
        ``'linear'``: the linear solver goes on with that road).

    Raises
    ------
    SolverError, InputError
        One line naming the option and what is allowed.
    """
    if not isinstance(contact, str) or contact not in CONTACT_MODELS:
        raise field_error("contact", contact, ", ".join(map(repr, CONTACT_MODELS)), error=SolverError)
    plist = [load_params(q) for q in (params if isinstance(params, (list, tuple)) else [params])]
    if envelope is not None or bridging is not None or contact != "linear":
        if not isinstance(road, RoadProfile):
            raise InputError(f"road: contact={contact!r}, envelope and bridging need a "
                             f"RoadProfile; got {type(road).__name__}")
        road = wheel_path(road, envelope, bridging,
                          max_span_m=min(q.L[0] - q.L[-1] for q in plist))
    if contact == "linear":
        return road, None
    if len(plist) != 1:
        raise SolverError(f"params: contact='unilateral' takes one parameter set; got "
                          f"{len(plist)} (one call per set)")
    for name, bad, allowed in (("t0", t0 != 0.0, "0 s"), ("method", method != "exact", "'exact'"),
                               ("x0", x0 is not None, "None (rest)"),
                               ("reduce", reduce is not None, "None")):
        if bad:
            raise rule_error(name, "not supported with contact='unilateral'", allowed, error=SolverError)
    if speed_mps is None:
        raise InputError("speed: required for a road profile")
    if t_end is not None and np.ndim(t_end) != 0:
        raise SolverError("t_end: allowed with contact='unilateral': one value [s]")
    return road, simulate_contact(plist[0], road, speed_mps,
                                  t_end=None if t_end is None else float(t_end), dt=dt,
                                  outputs=outputs)


def compare_phrase(ours: float, theirs: float, equal_pct: float = 0.01) -> str:
    """How one value compares with another, as the contact page says it.

    ``'equal (to 0.01 %) to'`` when the relative difference
    (:func:`trackmodel.reporting.pct_diff`) is below ``equal_pct`` in magnitude, else
    ``'12 % above'`` or ``'3.4 % below'`` (two significant digits).

    Parameters
    ----------
    ours : float
        The value described, in any unit.
    theirs : float
        The value it is compared with, same unit.
    equal_pct : float
        Largest relative difference [%] called equal.

    Returns
    -------
    str
        The phrase, to be followed by the compared value (``'... the linear model's 2.1 g'``).
    """
    d = pct_diff(ours, theirs)
    if abs(d) < equal_pct:
        return f"equal (to {equal_pct:g} %) to"
    return f"{abs(d):.2g} % {'above' if d > 0 else 'below'}"


def peak_pair_text(speed_kmh: float, contact_mps2: float, linear_mps2: float) -> str:
    """The contact model's peak hull acceleration at one speed against the linear model's.

    Parameters
    ----------
    speed_kmh : float
        The speed [km/h].
    contact_mps2, linear_mps2 : float
        The peak ``|hull acceleration|`` of the contact and the linear model [m/s^2].

    Returns
    -------
    str
        e.g. ``"at 10 km/h the contact model's peak is 1.12 g, equal (to 0.01 %) to the linear
        model's 1.12 g"`` (the comparison by :func:`compare_phrase`; g = 9.80665 m/s^2).
    """
    from .params import G

    return (f"at {speed_kmh:g} km/h the contact model's peak is {contact_mps2 / G:.2f} g, "
            f"{compare_phrase(contact_mps2, linear_mps2)} the linear model's "
            f"{linear_mps2 / G:.2f} g")


__all__ += ["peak_pair_text"]


def model_of(resp) -> str:
    """Which model produced a response: ``'unilateral'`` for a :class:`ContactResponse`,
    ``'linear'`` for the linear solver's responses.

    Parameters
    ----------
    resp : Response, ReducedResponse or ContactResponse
        A response of :func:`trackmodel.solver.simulate` or :func:`simulate_contact`.

    Returns
    -------
    str
        A key of :data:`MODEL_TEXT`.
    """
    from_solver = ("Response", "ReducedResponse")
    if isinstance(resp, ContactResponse):
        return resp.contact
    if type(resp).__name__ in from_solver and type(resp).__module__ == "trackmodel.solver":
        return "linear"
    raise rule_error("resp", f"got {type(resp).__name__}", "a response of trackmodel.solver.simulate "
                     "or trackmodel.contact.simulate_contact", error=TypeError)

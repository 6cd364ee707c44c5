r"""The modes of the contact model (:mod:`trackmodel.contact`): the linear system of each
combination of switched states, its exact step and modal basis, its switching data, and the
table of the modes a run meets as the compiled kernel reads it.

A *mode* is an integer: bit ``b`` is station ``b % 5 + 1``, kind ``b // 5`` of
:data:`SWITCH_KINDS` (the track contact, the bump stop, the rebound stop, the damper limit in
jounce and in rebound).  In a mode the model is LTI, :math:`\dot x = A_m x + G_m w`
(:func:`mode_matrices`), with the road vector :math:`w = [a_1..a_5, \dot a_1..\dot a_5, 1]`
affine in time between corners; its exact step is :func:`trackmodel.modal.step_matrices` and
its basis :func:`trackmodel.modal.decompose` (with the Jordan chains of the rigid-body modes
where one wheel or none is on the ground).
"""
from __future__ import annotations

import functools

import numpy as np

from .model import _second_order_to_states, mass_damping_stiffness, static_equilibrium
from .modal import augmented, decompose, step_matrices
from .params import N_STATIONS, VehicleParams
from .timeresp import SWITCH_KINDS

__all__ = ["SIGMA_TOL", "SIGMA_TOL_VELOCITY", "mode_matrices",
           "mode_basis"]

NS = N_STATIONS
NX = 2 * (2 + NS)
NW = 2 * NS + 1
NB = len(SWITCH_KINDS) * NS
SIGMA_TOL = 1e-13
"""Threshold of the switching functions of the contacts and stops [m] (module docstring)."""
SIGMA_TOL_VELOCITY = 1e-10
"""Threshold of the damper limits' switching functions [m/s]: a damper velocity is the
difference of rates of up to some 20 m/s, which the exact propagation carries to about 1e-13
m/s, so that the threshold of the stops (1e-13) would let round-off switch a limit on and off
without end; 1e-10 m/s changes the damper force by at most 1e-10 D (2e-6 N at 20 kN s/m)."""


# -- mode matrices ---------------------------------------------------------------------------
@functools.lru_cache(maxsize=256)
def _base(p: VehicleParams):
    """Second-order matrices without the track (suspension only) and the static loads (kept
    per set: every mode of it starts from them; read-only)."""
    n = 2 + NS
    M, C, K = mass_damping_stiffness(p)
    for i in range(NS):  # remove the track terms: they depend on the mode
        K[2 + i, 2 + i] -= p.K_w[i]
        C[2 + i, 2 + i] -= p.D_w[i]
    E = np.zeros((NS, n))  # suspension compression d_i = E[i] . q
    for i in range(NS):
        E[i, 0], E[i, 1], E[i, 2 + i] = -1.0, -p.L[i], 1.0
    Fs = static_equilibrium(p)["track_load_N"]
    for arr in (M, C, K, E, Fs):
        arr.setflags(write=False)
    return M, C, K, E, Fs


@functools.lru_cache(maxsize=256)
def _limits(p: VehicleParams):
    """The stops and damper limits of a set as switched terms, one per bit ``b >= 5``.

    Returns ``(LV, LS, LT, LC, ACT)``: ``LV[b]`` 1 where the term acts on the compression's
    rate, 0 on the compression; switching function ``LS[b] u - LT[b]``; the term adds
    ``LC[b] (u - LS[b] LT[b])`` to the suspension force where it is engaged; ``ACT`` the bits
    that are checked (the contacts, and the terms the set defines with ``LC != 0``).
    """
    LV = np.zeros(NB, np.int64)
    LS = np.zeros(NB)
    LT = np.zeros(NB)
    LC = np.zeros(NB)
    act = list(range(NS))
    D = np.asarray(p.D)
    terms = []
    if p.has_bump_stop:
        terms.append((1, 0, 1.0, np.asarray(p.bump_travel), np.asarray(p.bump_stiffness)))
    if p.has_rebound_stop:
        terms.append((2, 0, -1.0, np.asarray(p.rebound_travel),
                      np.asarray(p.rebound_stiffness)))
    if p.has_damper_limit:
        vk = np.asarray(p.damper_knee_velocity)
        coef = (np.asarray(p.damper_blowoff_ratio) - 1.0) * D
        terms += [(3, 1, 1.0, vk, coef), (4, 1, -1.0, vk, coef)]
    for kind, vel, sign, thr, coef in terms:
        for i in range(NS):
            b = kind * NS + i
            if coef[i] != 0.0:
                LV[b], LS[b], LT[b], LC[b] = vel, sign, thr[i], coef[i]
                act.append(b)
    out = (LV, LS, LT, LC, np.array(sorted(act), np.int64))
    for arr in out:
        arr.setflags(write=False)
    return out


@functools.lru_cache(maxsize=8192)
def mode_matrices(p: VehicleParams, mode: int) -> tuple[np.ndarray, np.ndarray]:
    """``(A, G)`` of one mode: ``x' = A x + G w``, ``w = [a_1..a_5, a_1'..a_5', 1]``.

    Parameters
    ----------
    p : VehicleParams
        Parameter set (its bump stops included).
    mode : int
        Mode: bit ``i`` (0-4) set means station ``i+1`` on the ground, bit ``5 k + i`` the
        switched term of kind ``k`` of :data:`SWITCH_KINDS` engaged at that station
        (:data:`ALL_ON`: every wheel down, nothing engaged).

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
    LV, LS, LT, LC, ACT = _limits(p)
    for b in ACT[ACT >= NS]:
        if mode >> int(b) & 1:
            e = E[b % NS]
            if LV[b]:
                C += LC[b] * np.outer(e, e)
            else:
                K += LC[b] * np.outer(e, e)
            f += LC[b] * LS[b] * LT[b] * e
    A, B = _second_order_to_states(M, C, K, Fa, Fv)
    Gm = np.zeros((NX, NW))
    Gm[:, :NS] = B[:, 0::2]
    Gm[:, NS:2 * NS] = B[:, 1::2]
    Gm[1::2, -1] = f / np.diag(M)
    A.setflags(write=False)
    Gm.setflags(write=False)
    return A, Gm


# the road vector w = [a_1..a_5, a_1'..a_5', 1] is affine in time between corners: w' = N w
_ROAD_GENERATOR = np.zeros((NW, NW))
_ROAD_GENERATOR[np.arange(NS), NS + np.arange(NS)] = 1.0      # a' = rate
_ROAD_GENERATOR.setflags(write=False)


def _aug(p: VehicleParams, mode: int) -> np.ndarray:
    """The augmented matrix ``[[A, G], [0, N]]`` of a mode (:func:`trackmodel.modal.augmented`)."""
    return augmented(*mode_matrices(p, mode), _ROAD_GENERATOR)


@functools.lru_cache(maxsize=8192)
def _step_mats(p: VehicleParams, mode: int, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """The exact step ``(Phi, Gamma)`` of a mode over ``dt`` [s], for a road without corner
    inside the step (:func:`trackmodel.modal.step_matrices`)."""
    return step_matrices(*mode_matrices(p, mode), _ROAD_GENERATOR, dt)


@functools.lru_cache(maxsize=8192)
def mode_basis(p: VehicleParams, mode: int) -> tuple:
    """The modal basis of a mode's state matrix, as the compiled kernel reads it.

    :func:`trackmodel.modal.decompose` with the Jordan chains of a zero eigenvalue: a mode with
    one wheel or none on the ground has one or two rigid-body motions of the hull and wheels on
    the suspension springs.

    Parameters
    ----------
    p : VehicleParams
        Parameter set.
    mode : int
        Mode (:func:`mode_matrices`).

    Returns
    -------
    (lam, V, Vinv, VG, pairs)
        Eigenvalues [1/s] (complex, 14), the basis and its inverse (14 x 14 complex), the modal
        input matrix ``Vinv G`` (14 x 11) and the Jordan pairs (r x 2 int, r = 0, 1 or 2).

    Raises
    ------
    trackmodel.timeresp.SolverError
        The mode has no accurate modal basis, one line naming its switched states.
    """
    A, Gm = mode_matrices(p, mode)
    on = [b for b in range(NB) if mode >> b & 1]
    d = decompose(A, jordan=True, field="contact",
                  what=f"the mode with switched states {on}")
    return d.lam, d.V, d.Vinv, d.Vinv @ Gm, d.pairs


# -- switching functions ---------------------------------------------------------------------
@functools.lru_cache(maxsize=256)
def _sigma_data(p: VehicleParams):
    """The kernel's switching data ``(c0, r, L, LV, LS, LT, ACT, TB)``: static track
    compression ``F_s/K_w`` [m], ``D_w/K_w`` [s], station positions [m], :func:`_limits` and
    each bit's threshold (:data:`SIGMA_TOL`, :data:`SIGMA_TOL_VELOCITY` for a damper limit)."""
    Fs = static_equilibrium(p)["track_load_N"]
    Kw = np.asarray(p.K_w)
    LV, LS, LT, LC, ACT = _limits(p)
    TB = np.where(LV == 1, SIGMA_TOL_VELOCITY, SIGMA_TOL)
    # writable copies: numba compiles read-only arrays as another type (and slower code)
    return (Fs / Kw, np.asarray(p.D_w) / Kw, np.array(p.L, float), LV.copy(), LS.copy(),
            LT.copy(), ACT.copy(), TB)


def _mode_bits(mode, kind: int = 0) -> np.ndarray:
    """The 5 bits of one kind of switch (:data:`SWITCH_KINDS`) of modes: (..., 5) of 0/1."""
    return (np.asarray(mode, np.int64)[..., None] >> np.arange(kind * NS, (kind + 1) * NS)) & 1



# -- the table of the modes met ------------------------------------------------------------
class _Tables:
    """Per-mode rows the compiled kernel reads (step blocks for ``dt``, modal data), one slot
    per mode met, filled on demand, found by the kernel in the open-addressing table
    ``keys``/``slots`` (:func:`trackmodel._contact_kernel.find`)."""

    def __init__(self, p: VehicleParams, dt: float, capacity: int = 32):
        self.p, self.dt, self.n = p, dt, 0
        self.keys = np.full(4 * capacity, -1, np.int64)
        self.slots = np.zeros(4 * capacity, np.int64)
        self.PHI = np.zeros((capacity, NX, NX))
        self.GAM = np.zeros((capacity, NX, NW))
        self.LAM = np.zeros((capacity, NX), complex)
        self.VV = np.zeros((capacity, NX, NX), complex)
        self.VI = np.zeros((capacity, NX, NX), complex)
        self.VG = np.zeros((capacity, NX, NW), complex)
        self.JP = np.zeros((capacity, 2, 2), np.int64)
        self.NJ = np.zeros(capacity, np.int64)

    _ROWS = ("PHI", "GAM", "LAM", "VV", "VI", "VG", "JP", "NJ")

    def _insert(self, mode: int, slot: int) -> None:
        from ._contact_kernel import hash_of
        size = self.keys.size
        h = hash_of(mode, size)
        while self.keys[h] >= 0:
            h = (h + 1) & (size - 1)
        self.keys[h], self.slots[h] = mode, slot

    def _grow(self) -> None:
        cap = 2 * self.PHI.shape[0]
        for name in self._ROWS:
            old = getattr(self, name)
            new = np.zeros((cap,) + old.shape[1:], old.dtype)
            new[:old.shape[0]] = old
            setattr(self, name, new)
        keys, slots = self.keys, self.slots
        self.keys = np.full(4 * cap, -1, np.int64)
        self.slots = np.zeros(4 * cap, np.int64)
        for k, sl in zip(keys, slots):
            if k >= 0:
                self._insert(int(k), int(sl))

    def fill(self, m: int) -> None:
        """Fill the slot of mode ``m`` (SolverError if its state matrix has no modal basis:
        :func:`mode_basis`)."""
        with _one_blas_thread():
            lam, V, Vinv, VG, pairs = mode_basis(self.p, m)
            if self.n == self.PHI.shape[0]:
                self._grow()
            k = self.n
            self.PHI[k], self.GAM[k] = _step_mats(self.p, m, self.dt)
        self.LAM[k], self.VV[k], self.VI[k], self.VG[k] = lam, V, Vinv, VG
        self.NJ[k] = pairs.shape[0]
        self.JP[k, :pairs.shape[0]] = pairs
        self._insert(m, k)
        self.n += 1

    def args(self) -> tuple:
        """The tables as the kernel reads them."""
        return (self.keys, self.slots, self.PHI, self.GAM, self.LAM, self.VV, self.VI,
                self.VG, self.JP, self.NJ)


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
    """The kernel's tables of one parameter set and output step (a few kept, so that a study
    over many sets stays small)."""
    return _Tables(p, dt)



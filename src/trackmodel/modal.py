r"""The modal core of the linear and the contact model: the exact discretisation of a
piecewise-linear input, the functions :math:`\varphi_k`, the eigendecomposition with its one
accuracy test, and the Jordan basis of a zero eigenvalue.

Both models integrate, between two corners of the road, an LTI system whose input is affine in
time.  This module holds what they share; it imports neither of them (:mod:`trackmodel.solver`
and :mod:`trackmodel.contact` are built on it).

Exact discretisation of a piecewise-linear input
------------------------------------------------
For :math:`\dot x = A x + G w` with :math:`\dot w = N w` (``w`` the road heights, their rates and
a constant: affine in time between corners), the state and input together obey
:math:`\dot z = Z z` with the augmented matrix :math:`Z = [[A, G], [0, N]]`, so over a step
``dt``

.. math::  \begin{bmatrix} x(t+dt) \\ w(t+dt) \end{bmatrix} = e^{Z\,dt}
           \begin{bmatrix} x(t) \\ w(t) \end{bmatrix},

and the blocks ``Phi = e^{A dt}`` and ``Gamma`` (the top-right block) give
:math:`x(t+dt) = \Phi x(t) + \Gamma w(t)` exactly (C. F. Van Loan, "Computing integrals involving
the matrix exponential", IEEE Trans. Autom. Control 23 (3), 1978, 395-404, section 1):
:func:`augmented`, :func:`step_matrices`.

In modal coordinates :math:`q = V^{-1} x` (``A = V \Lambda V^{-1}``) with the modal input
:math:`g_0 + g_1\tau` (:math:`g_0 = V^{-1} G w(t)`, :math:`g_1 = V^{-1} G N w(t)`), each mode
solves :math:`\dot q = \lambda q + g_0 + g_1 \tau` in closed form:

.. math::  q(\tau) = e^{\lambda\tau} q(0) + \tau\,\varphi_1(\lambda\tau)\,g_0
           + \tau^2\varphi_2(\lambda\tau)\,g_1,

with :math:`\varphi_0(z) = e^z`, :math:`\varphi_1(z) = (e^z - 1)/z`,
:math:`\varphi_2(z) = (e^z - 1 - z)/z^2`, i.e. :math:`\varphi_k(z) = \sum_{j\ge0} z^j/(j+k)!`
(M. Hochbruck, A. Ostermann, "Exponential integrators", Acta Numerica 19, 2010, 209-286,
section 2.1).  The linear model (:mod:`trackmodel.solver`) writes the same solution as a
particular part plus a freely decaying homogeneous part (its module docstring); the contact
model evaluates this formula inside a step (:mod:`trackmodel._contact_kernel`).

The functions phi_k (:func:`phi012`, :func:`phis`)
--------------------------------------------------
:math:`\varphi_0 = e^x(\cos y + i \sin y)` (:math:`z = x + iy`).  For
:math:`|z| <` :data:`PHI_SERIES_RADIUS` = 0.05, :math:`\varphi_1` and :math:`\varphi_2` by
their Taylor series to :math:`z^7`: the first term left out is below
:math:`0.05^8/9! = 1.1\times10^{-16}` of :math:`\varphi_1` (:math:`0.05^8/10! = 1.1\times
10^{-17}` for :math:`\varphi_2`, about 1/2).  Beyond,
directly from :math:`e^z - 1`, computed without cancellation as
:math:`\operatorname{expm1}(x)\cos y - 2\sin^2(y/2) + i\,e^x\sin y`:
:math:`\varphi_1` to a few units of round-off, :math:`\varphi_2` to about
:math:`2\epsilon/|z| \le 9\times10^{-15}` relative (the cancellation of :math:`e^z - 1 - z`).
So the two branches meet within about 1e-14 at the radius (``tests/test_modal.py``).

The eigendecomposition and its accuracy test (:func:`decompose`)
----------------------------------------------------------------
``A = V J V^{-1}`` with ``J`` diagonal (the eigenvalues of :func:`numpy.linalg.eig`), or with
ones above the diagonal for the Jordan pairs of a zero eigenvalue.  One test decides whether a
basis may be used, for both models: it is accepted when

* its reconstruction error :math:`\max|V J V^{-1} - A| / \max|A|` is below
  :data:`RECONSTRUCTION_TOL` = 1e-10: the basis is then exact for a matrix within 1e-10 of ``A``
  (relative), so the responses move by about that much, four orders below the figure data's
  relative tolerance (1e-6, ``scripts/figdata.py``), and
* the condition number of ``V`` in the 1-norm, :math:`\kappa_1 = |V|_1 |V^{-1}|_1` (cheap:
  both matrices are at hand), is below :data:`CONDITION_MAX` = 1e9: the round-off of the modal
  coordinates, about :math:`\kappa\,\epsilon`, stays below 2.2e-7, below the figure data's
  relative tolerance (the 2-norm condition number is within a factor ``n`` of it).

Where a Jordan basis may be used (the contact model, ``jordan=True``) it is preferred as soon as
the basis of ``eig`` has :math:`\kappa_1` above :data:`JORDAN_PREFERRED` = 1e6 and the Jordan
basis passes: there the zero eigenvalue is defective, and the Jordan basis is far better
conditioned.

The test is one of accuracy, not of defectiveness in exact arithmetic: a nearly defective
matrix whose basis passes is as accurate as that.  Measured on the reference set and the M113
class (``m113``): the linear model's state matrix over each design map's grid (100 x 100,
:func:`trackmodel.design.default_grid`) has errors up to 6e-14 and :math:`\kappa_1` up to
3.9e4 (near critical damping of a mode); the article's printed model (a) (the errata page), an
unstable matrix, error 1.7e-11 and :math:`\kappa_1` 5.5e7; the contact model's modes with two
wheels or more on the ground (3,000 random modes of each set, the rebound stop and damper limit
defined) errors up to 3e-13 and :math:`\kappa_1` up to 4.0e3; the modes with one wheel or none
on the ground, whose zero eigenvalue is defective, have :math:`\kappa_1` of 2.3e6 and more (up
to 1e16) in the basis of ``eig``, and take the Jordan basis.

Where a basis fails, the linear model stops with a one-line error (its state matrix, every wheel
on the ground, has no rigid-body motion and is never defective in practice); the contact model
asks for the Jordan basis (``jordan=True``): the rigid-body motions (hull and wheels moving on
the suspension springs, ``K u = 0``) give a zero eigenvalue of algebraic multiplicity ``2 r``
and geometric ``r``.  The null vectors ``x_a`` of ``A`` (the right singular vectors of its
``r`` singular values below :data:`ZERO_SINGULAR_TOL` times the largest) each head a chain
``A x_b = x_a`` (``x_b`` the least-squares solution, for a second-order system in the states of
:data:`trackmodel.model.STATE_NAMES` the rate ``[0; u]`` of the displacement ``x_a = [u; 0]``);
``V`` holds the eigenvectors of the ``n - 2 r`` eigenvalues of largest modulus and the chains,
``J`` the eigenvalues with ``J[a, b] = 1`` for each pair.  With the modal input
:math:`g_0 + g_1\tau`, coordinate ``a`` of a pair gains
:math:`\tau q_b + \tau^2/2\,g_{0,b} + \tau^3/6\,g_{1,b}` over the diagonal formula (integrate
:math:`\dot q_a = q_b + g_{0,a} + \tau g_{1,a}` with :math:`\lambda = 0`).  The Jordan basis
passes the same test (``tests/test_modal.py``, ``tests/test_contact_kernel.py``).

The real systems of the linear model (:func:`real_modes`, :func:`stack`)
------------------------------------------------------------------------
For a real ``A`` the modes come in conjugate pairs; for real inputs the state of the partner of a
mode is its conjugate, so one mode of each pair is kept and counted twice in the outputs
(``C V`` weighted by 2), the real modes once.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, Sequence

import numpy as np
from scipy.linalg import expm

from ._tools import rule_error
from .timeresp import SolverError

__all__ = ["PHI_SERIES_RADIUS", "RECONSTRUCTION_TOL", "CONDITION_MAX", "ZERO_SINGULAR_TOL",
           "phi012", "phis", "augmented", "step_matrices", "Decomposition", "decompose",
           "ModalForm", "real_modes", "ModalBatch", "stack"]

PHI_SERIES_RADIUS = 0.05
"""Below this ``|z|`` the functions phi_1 and phi_2 are summed from their series (module
docstring)."""
RECONSTRUCTION_TOL = 1e-10
"""Largest relative reconstruction error ``max|V J V^-1 - A| / max|A|`` of an accepted basis."""
CONDITION_MAX = 1e9
"""Largest condition number of an accepted basis ``V``."""
JORDAN_PREFERRED = 1e6
"""Above this condition number of the basis of ``eig``, a passing Jordan basis is used instead
(``decompose(..., jordan=True)``)."""
ZERO_SINGULAR_TOL = 1e-9
"""A singular value of ``A`` below this times the largest counts as zero (a rigid-body motion).
Over 1,500 random contact modes of each shipped set (stops and damper limits defined) the
smallest nonzero one is 4.6e-6 of the largest and the zero ones at most 1.3e-16 of it."""

# 1/(j+1)! and 1/(j+2)!, j = 7 .. 0 (Horner's order)
_PHI1_SERIES = tuple(1.0 / math.factorial(j + 1) for j in range(7, -1, -1))
_PHI2_SERIES = tuple(1.0 / math.factorial(j + 2) for j in range(7, -1, -1))


def phi012(z: complex) -> tuple[complex, complex, complex]:
    """``(phi_0(z), phi_1(z), phi_2(z))`` of one complex number.

    The one implementation of the functions phi_k (module docstring): series below
    :data:`PHI_SERIES_RADIUS`, ``e^z - 1`` without cancellation beyond.  Written on
    :mod:`math` only, so that the compiled kernels compile this very function (numba).

    Parameters
    ----------
    z : complex
        Argument, ``lambda tau`` (an eigenvalue [1/s] times a time [s]: dimensionless).

    Returns
    -------
    (complex, complex, complex)
        ``e^z``, ``(e^z - 1)/z`` and ``(e^z - 1 - z)/z^2`` (dimensionless).
    """
    x = z.real
    y = z.imag
    ex = math.exp(x)
    cy = math.cos(y)
    sy = math.sin(y)
    sh = math.sin(0.5 * y)
    em1 = complex(math.expm1(x) * cy - 2.0 * sh * sh, ex * sy)
    if abs(z) < PHI_SERIES_RADIUS:
        p1 = 0j
        for c in _PHI1_SERIES:
            p1 = p1 * z + c
        p2 = 0j
        for c in _PHI2_SERIES:
            p2 = p2 * z + c
    else:
        p1 = em1 / z
        p2 = (em1 - z) / (z * z)
    return complex(ex * cy, ex * sy), p1, p2


def phis(z) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`phi012` of an array, element by element (each distinct value once).

    Parameters
    ----------
    z : array_like of complex
        Arguments ``lambda tau`` (dimensionless).

    Returns
    -------
    (ndarray, ndarray, ndarray)
        ``phi_0``, ``phi_1`` and ``phi_2`` of ``z`` (complex, the shape of ``z``; dimensionless).
    """
    z = np.asarray(z, complex)
    u, inv = np.unique(z.ravel(), return_inverse=True)
    vals = np.array([phi012(complex(v)) for v in u], complex).reshape(-1, 3)
    return tuple(vals[inv.ravel(), k].reshape(z.shape) for k in range(3))


def augmented(A: np.ndarray, G: np.ndarray, N: np.ndarray) -> np.ndarray:
    """The augmented matrix ``[[A, G], [0, N]]`` of ``x' = A x + G w``, ``w' = N w``.

    Parameters
    ----------
    A : ndarray (n, n)
        State matrix [1/s and 1/s^2, as the states' units ask].
    G : ndarray (n, m)
        Input matrix of ``w``.
    N : ndarray (m, m)
        Generator of the input, ``w' = N w`` [1/s] (e.g. a road height's rate is its slope).

    Returns
    -------
    ndarray (n + m, n + m)
        The matrix whose exponential is the exact step (module docstring, Van Loan 1978).
    """
    n, m = G.shape
    Z = np.zeros((n + m, n + m))
    Z[:n, :n] = A
    Z[:n, n:] = G
    Z[n:, n:] = N
    return Z


def step_matrices(A: np.ndarray, G: np.ndarray, N: np.ndarray, dt: float
                  ) -> tuple[np.ndarray, np.ndarray]:
    """``(Phi, Gamma)`` of the exact step ``x(t + dt) = Phi x(t) + Gamma w(t)``.

    The blocks of ``expm(augmented(A, G, N) dt)`` (:func:`scipy.linalg.expm`), for an input that
    obeys ``w' = N w`` over the step (affine in time: no road corner inside it).

    Parameters
    ----------
    A, G, N : ndarray
        As for :func:`augmented`.
    dt : float
        Step [s].

    Returns
    -------
    Phi : ndarray (n, n)
        ``e^{A dt}`` (read-only).
    Gamma : ndarray (n, m)
        The input's contribution (read-only).
    """
    n = A.shape[0]
    E = expm(augmented(A, G, N) * dt)
    Phi, Gam = E[:n, :n].copy(), E[:n, n:].copy()
    Phi.setflags(write=False)
    Gam.setflags(write=False)
    return Phi, Gam


class Decomposition(NamedTuple):
    """A modal basis ``A = V J Vinv`` (:func:`decompose`)."""

    lam: np.ndarray
    """(n,) complex: the diagonal of ``J``, the eigenvalues [1/s]."""
    V: np.ndarray
    """(n, n) complex: the basis (eigenvectors, then the Jordan chains)."""
    Vinv: np.ndarray
    """(n, n) complex: its inverse."""
    pairs: np.ndarray
    """(r, 2) int64: the Jordan pairs ``(a, b)`` of the zero eigenvalue, ``J[a, b] = 1``."""
    error: float
    """Relative reconstruction error ``max|V J Vinv - A| / max|A|``."""
    cond: float
    """Condition number of ``V`` in the 1-norm, ``|V|_1 |Vinv|_1``."""


def _tested(A: np.ndarray, lam: np.ndarray, V: np.ndarray, pairs) -> Decomposition | None:
    """The basis with its test measures, or None where ``V`` is singular."""
    try:
        Vinv = np.linalg.inv(V)
    except np.linalg.LinAlgError:
        return None
    J = np.diag(lam)
    for a, b in pairs:
        J[a, b] = 1.0
    err = float(np.abs(V @ J @ Vinv - A).max() / np.abs(A).max())
    cond = float(np.abs(V).sum(axis=0).max() * np.abs(Vinv).sum(axis=0).max())
    return Decomposition(lam, V, Vinv, np.asarray(pairs, np.int64).reshape(-1, 2), err, cond)


def _accepted(d: Decomposition | None) -> bool:
    """The one accuracy test of a basis (module docstring)."""
    return d is not None and d.error < RECONSTRUCTION_TOL and d.cond < CONDITION_MAX


def _jordan(A: np.ndarray, lam: np.ndarray, V: np.ndarray) -> Decomposition | None:
    """The basis with the Jordan chains of a zero eigenvalue (module docstring), or None where
    ``A`` has no zero singular value (or too many)."""
    n = A.shape[0]
    _, sv, Vt = np.linalg.svd(A)
    r = int((sv < ZERO_SINGULAR_TOL * sv.max()).sum())
    if r == 0 or 2 * r > n:
        return None
    keep = np.argsort(-np.abs(lam), kind="stable")[:n - 2 * r]
    cols = [V[:, keep]]
    pairs = []
    heads = Vt[n - r:][::-1].T                      # (n, r): the null vectors x_a
    tails = np.linalg.lstsq(A, heads, rcond=ZERO_SINGULAR_TOL)[0]  # A x_b = x_a
    for k in range(r):
        cols += [heads[:, k:k + 1], tails[:, k:k + 1]]
        pairs.append((n - 2 * r + 2 * k, n - 2 * r + 2 * k + 1))
    VV = np.concatenate(cols, axis=1).astype(complex)
    return _tested(A, np.concatenate([lam[keep], np.zeros(2 * r)]).astype(complex), VV, pairs)


def decompose(A: np.ndarray, *, jordan: bool = False, field: str = "A",
              what: str = "the state matrix") -> Decomposition:
    """The modal basis of ``A`` that passes the one accuracy test (module docstring).

    Parameters
    ----------
    A : ndarray (n, n)
        Real state matrix [1/s, 1/s^2].
    jordan : bool
        Where the basis of eigenvectors fails or has a condition number above
        :data:`JORDAN_PREFERRED`, use the basis with the Jordan chains of a zero eigenvalue if
        it passes (the contact model's modes with one wheel or none on the ground).  Without,
        a failing basis is an error (the linear model).
    field, what : str
        Who the one-line error names: ``"<field>: <what> has no accurate modal basis ..."``.

    Returns
    -------
    Decomposition
        ``lam``, ``V``, ``Vinv``, ``pairs`` (empty without Jordan pairs), ``error``, ``cond``.

    Raises
    ------
    SolverError
        No basis passes: ``max|V J Vinv - A| / max|A| <`` :data:`RECONSTRUCTION_TOL` and
        ``cond(V) <`` :data:`CONDITION_MAX`.
    """
    A = np.asarray(A, float)
    lam, V = np.linalg.eig(A)
    d = _tested(A, lam.astype(complex), V.astype(complex), ())
    if jordan and not (_accepted(d) and d.cond < JORDAN_PREFERRED):
        dj = _jordan(A, lam, V)
        if _accepted(dj):
            return dj
    if _accepted(d):
        return d
    got = ("a singular basis" if d is None else
           f"reconstruction error {d.error:.1e}, condition number {d.cond:.1e}")
    raise rule_error(field, f"{what} has no accurate modal basis (a (nearly) defective matrix"
                     f"{', also with Jordan chains' if jordan else ''}: {got})",
                     f"a basis with reconstruction error < {RECONSTRUCTION_TOL:g} and condition "
                     f"number < {CONDITION_MAX:g}, e.g. a damping changed by 1e-6",
                     error=SolverError)


@dataclass(frozen=True)
class ModalForm:
    """One real system ``x' = A x + B u``, ``y = C x + D u + offset`` in modal coordinates, one
    mode of each conjugate pair (:func:`real_modes`); the arrays are read-only."""

    lam: np.ndarray     # (nk,) eigenvalues kept [1/s]
    Vinv: np.ndarray    # (nk, nx) rows of V^-1 of the modes kept
    VB: np.ndarray      # (nk, nu) modal input matrix
    CV: np.ndarray      # (ny, nk) output matrix on the modes kept, weighted 2 for a pair
    D: np.ndarray       # (ny, nu)
    offset: np.ndarray  # (ny,)


def real_modes(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray,
               offset: np.ndarray, *, field: str = "A") -> ModalForm:
    """The modal form of a real system, one mode of each complex-conjugate pair.

    Parameters
    ----------
    A, B, C, D : ndarray
        The real system [SI units of its states, inputs and outputs].
    offset : ndarray (ny,)
        Constant added to the outputs (e.g. static loads [N]).
    field : str
        Who a one-line error names (:func:`decompose`).

    Returns
    -------
    ModalForm
        Eigenvalues kept (``Im >= 0``), ``V^-1`` rows, ``V^-1 B``, ``C V`` (weight 2 for a
        complex mode, 1 for a real one), ``D`` and ``offset``.

    Raises
    ------
    SolverError
        No accurate basis (:func:`decompose`), or eigenvalues not in conjugate pairs.
    """
    dec = decompose(A, field=field)
    lam, V, Vinv = dec.lam, dec.V, dec.Vinv
    if np.count_nonzero(lam.imag > 0) != np.count_nonzero(lam.imag < 0):
        raise rule_error(field, "the eigenvalues of its state matrix are not in conjugate pairs",
                         "a real state matrix", error=SolverError)
    keep = lam.imag >= 0
    w = np.where(lam.imag[keep] > 0, 2.0, 1.0)
    out = ModalForm(lam[keep], Vinv[keep], Vinv[keep] @ B, (C @ V)[:, keep] * w[None, :],
                    np.asarray(D, float), np.asarray(offset, float))
    for a in (out.lam, out.Vinv, out.VB, out.CV, out.D, out.offset):
        a.setflags(write=False)
    return out


_BATCH_FIELDS = ("lam", "Vinv", "Ba", "Bv", "CV", "D", "offset")


@dataclass
class ModalBatch:
    """The modal forms of a batch of cases, padded to one number of modes (:func:`stack`)."""

    lam: np.ndarray   # (n, nk)
    Vinv: np.ndarray  # (n, nk, nx)
    Ba: np.ndarray    # (n, nk, 5)  modal input of the height channels
    Bv: np.ndarray    # (n, nk, 5)  modal input of the rate channels
    CV: np.ndarray    # (n, ny, nk) output matrix acting on modal coordinates
    D: np.ndarray     # (n, ny, 10)
    offset: np.ndarray  # (n, ny)

    def take(self, sl) -> "ModalBatch":
        """The modal data of a subset of cases (an index, slice or index array)."""
        return ModalBatch(*(getattr(self, f)[sl] for f in _BATCH_FIELDS))


def stack(forms: Sequence[ModalForm]) -> ModalBatch:
    """The modal forms of the cases of a batch, one per case, as one :class:`ModalBatch`.

    Cases with fewer modes kept (more real eigenvalues) are padded with inert modes
    (``lambda = -1`` [1/s], no input, no output).  The inputs are those of
    :data:`trackmodel.model.INPUT_NAMES`, height and rate interleaved per station: ``B``'s even
    columns become ``Ba``, its odd ones ``Bv``.

    Parameters
    ----------
    forms : sequence of ModalForm
        One per case (the same object may repeat).

    Returns
    -------
    ModalBatch
        Complex ``lam``, ``Vinv``, ``Ba``, ``Bv``, ``CV``; real ``D`` and ``offset``.
    """
    nk = max(f.lam.size for f in forms)
    nx = forms[0].Vinv.shape[1]
    cols = []
    for f in forms:
        pad = nk - f.lam.size
        lam, Vinv, VB, CV = f.lam, f.Vinv, f.VB, f.CV
        if pad:
            lam = np.concatenate([lam, -np.ones(pad)])
            Vinv = np.concatenate([Vinv, np.zeros((pad, nx))])
            VB = np.concatenate([VB, np.zeros((pad, VB.shape[1]))])
            CV = np.concatenate([CV, np.zeros((CV.shape[0], pad))], axis=1)
        cols.append((lam, Vinv, VB, CV, f.D, f.offset))
    lam, Vinv, VB, CV, D, off = (np.array(x) for x in zip(*cols))
    return ModalBatch(lam.astype(complex), Vinv.astype(complex), VB[:, :, 0::2].astype(complex),
                      VB[:, :, 1::2].astype(complex), CV.astype(complex), D, off)

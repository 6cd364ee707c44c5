r"""The 7-DOF half-vehicle model (article section 2-3), derived from Newton's laws.

Sign convention (used everywhere in trackride)
----------------------------------------------
Vertical displacements, velocities, accelerations and forces on the hull are **up positive**;
pitch :math:`\theta` is **nose-up positive**; ``L[i]`` is the signed distance of station ``i``
from the hull centroid, **forward positive** (station 1 at the front, so ``L[0] > 0``).  All
coordinates are measured from the static equilibrium on a flat road, so gravity and the static
spring preload cancel (the static loads are added back only in the ``P_tot_i`` outputs).

Equations of motion
-------------------
The hull attachment point of station *i* moves by :math:`y_o + L_i\theta`.  The suspension
deflection (compression positive, wheel up relative to hull) and the suspension force on the hull
(up positive) are

.. math::

   \delta_i = y_{wi} - y_o - L_i\theta, \qquad F_i = k_i\,\delta_i + D_i\,\dot\delta_i ,

and the dynamic track/tyre force on wheel *i* (compression positive) is
:math:`P_i = K_{wi}(a_i - y_{wi}) + D_{wi}(\dot a_i - \dot y_{wi})`.  Newton's laws give

.. math::

   M_o\ddot y_o = \sum_i F_i, \qquad J_o\ddot\theta = \sum_i L_i F_i, \qquad
   M_{wi}\ddot y_{wi} = P_i - F_i \quad (i = 1\dots 5).

The stiffness and damping matrices of the 7 coordinates are symmetric (reciprocal coupling), so
the hull-to-wheel and wheel-to-hull terms carry the same lever arm and the same sign.

States, inputs and outputs
--------------------------
States follow eq. (4): ``Z = [y_o, y_o_dot, theta, theta_dot, y_w1, y_w1_dot, ..., y_w5,
y_w5_dot]`` (m, m/s, rad, rad/s).  Inputs follow eq. (5): ``U = [a_1, a_1_dot, a_2, a_2_dot, ...,
a_5, a_5_dot]`` (road height under each station, m, and its rate, m/s).  Outputs are listed in
:data:`OUTPUT_NAMES` with their units in :data:`OUTPUT_UNITS`; the article's four (eqs. 13-14)
are ``y_o``, ``y_o_ddot``, ``theta`` and ``theta_ddot``.

Differences between the printed equations and this model
---------------------------------------------------------
The article prints the model twice (eqs. 1-3, and the state-space form eqs. 6-14) and the two
disagree with each other in places.  Each item: what is printed, what we use, and why.

1. **Eq. (3), sign of the track stiffness.**  Printed :math:`+\frac{K_{wi}}{M_{wi}}(y_{wi}-a_i)`;
   eqs. (9)-(14) print :math:`-K_w(Z-a)`.  We use the restoring sign: with ``+`` the wheel
   has a negative stiffness ``-(K_w - k)`` and the model is unstable.
2. **Eq. (2) against eq. (8), station 3.**  Eq. (2) gives station 3 the rear sign
   (:math:`+K_3L_3`), eqs. (7)-(8) treat it as a front station (:math:`Z_1 + l_3Z_3`,
   :math:`+k_3l_3`).  With signed ``L`` this ambiguity disappears; it has no numerical effect
   when ``L[2] = 0`` (station 3 under the centroid, as in the reference set).
3. **Eq. (10), station 2 spring.**  Printed ``K_1``; we use ``k_2`` (a typo: it has no effect while
   all ``k_i`` are equal, as in the article).
4. **Eq. (12), station 4 lever arm.**  Printed :math:`k_4(Z_1 + l_4Z_3 - Z_{11})`, but eqs. (7)
   and (8) use :math:`Z_1 - l_4Z_3` for the same spring.  We use :math:`y_o + L_4\theta` with
   ``L_4 < 0`` everywhere: the printed form breaks reciprocity (the spring would push the wheel
   as if it sat at the front while pushing the hull at the rear).
5. **Dampers.**  Eqs. (1), (7), (8), (9), (14) have dampers at stations 1 and 5 only, eq. (3) has
   :math:`D_i` at every station.  We keep ``D_i`` at every station as a parameter; the reference
   set puts 20 kN.s/m at stations 1 and 5 and 0 elsewhere, which makes both printed forms agree.
6. **Lever arms.**  Eqs. (6)-(14) use unsigned lengths :math:`l_i` (typeset ``1_i``) with ``+`` for
   stations 1-3 and ``-`` for 4-5; we use one signed ``L_i`` (forward positive).
7. **Per-station wheel parameters.**  Eq. (3) has :math:`M_{wi}, K_{wi}, D_{wi}`, eqs. (9)-(14) one
   common :math:`M_w, K_w, D_w`; we keep them per station (lists of 5).
8. **Outputs.**  Eqs. (13)-(14) define four outputs, section 8 speaks of six (displacement,
   velocity and acceleration of bounce and pitch); we provide all six and more.

:func:`trackmodel.article.printed_state_space` builds the literal printed forms so that the effect
of each difference can be computed (see the book's errata page).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .params import G, N_STATIONS, VehicleParams

__all__ = [
    "STATE_NAMES",
    "INPUT_NAMES",
    "OUTPUT_NAMES",
    "OUTPUT_UNITS",
    "StateSpace",
    "state_space",
    "mass_damping_stiffness",
    "static_equilibrium",
    "modal_analysis",
    "canonical_shape",
    "mode_clusters",
]

STATE_NAMES: tuple[str, ...] = ("y_o", "y_o_dot", "theta", "theta_dot") + tuple(
    n for i in range(1, N_STATIONS + 1) for n in (f"y_w{i}", f"y_w{i}_dot"))
"""Names of the 14 states, in the order of the article's eq. (4)."""

INPUT_NAMES: tuple[str, ...] = tuple(
    n for i in range(1, N_STATIONS + 1) for n in (f"a_{i}", f"a_{i}_dot"))
"""Names of the 10 inputs, in the order of the article's eq. (5)."""

_ST = range(1, N_STATIONS + 1)
OUTPUT_NAMES: tuple[str, ...] = (
    ("y_o", "y_o_dot", "y_o_ddot", "theta", "theta_dot", "theta_ddot")
    + tuple(f"y_w{i}" for i in _ST)
    + tuple(f"y_w{i}_dot" for i in _ST)
    + tuple(f"defl_{i}" for i in _ST)
    + tuple(f"P_dyn_{i}" for i in _ST)
    + tuple(f"P_tot_{i}" for i in _ST)
)
"""Output names: hull bounce, velocity, acceleration; pitch, its rate and acceleration; wheel
displacements ``y_w{i}`` and velocities ``y_w{i}_dot``; suspension deflections ``defl_{i}``
(compression positive); dynamic track forces ``P_dyn_{i}`` and total track forces ``P_tot_{i}``
(static share + dynamic, compression positive: a negative value means the wheel would lift
off)."""

OUTPUT_UNITS: dict[str, str] = {
    "y_o": "m", "y_o_dot": "m/s", "y_o_ddot": "m/s^2",
    "theta": "rad", "theta_dot": "rad/s", "theta_ddot": "rad/s^2",
    **{f"y_w{i}": "m" for i in _ST}, **{f"y_w{i}_dot": "m/s" for i in _ST},
    **{f"defl_{i}": "m" for i in _ST},
    **{f"P_dyn_{i}": "N" for i in _ST}, **{f"P_tot_{i}": "N" for i in _ST},
}


@dataclass(frozen=True)
class StateSpace:
    """Continuous LTI model ``x' = A x + B u``, ``y = C x + D u + y_offset``.

    ``y_offset`` holds the static track loads for the ``P_tot_*`` outputs (zero elsewhere); all
    other outputs are measured from static equilibrium.  Names and order: :data:`STATE_NAMES`,
    :data:`INPUT_NAMES`, :data:`OUTPUT_NAMES`.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    y_offset: np.ndarray
    state_names: tuple[str, ...] = STATE_NAMES
    input_names: tuple[str, ...] = INPUT_NAMES
    output_names: tuple[str, ...] = OUTPUT_NAMES

    def output_index(self, name: str) -> int:
        """Index of output ``name`` in :data:`OUTPUT_NAMES` (``KeyError`` if unknown)."""
        try:
            return self.output_names.index(name)
        except ValueError:
            raise KeyError(f"unknown output {name!r}; known: {', '.join(self.output_names)}")


def mass_damping_stiffness(p: VehicleParams) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Second-order matrices of the 7 coordinates ``q = [y_o, theta, y_w1..y_w5]``.

    Returns ``(M, C, K)`` with ``M q'' + C q' + K q = f(road)``; ``C`` and ``K`` are symmetric,
    built from the suspension geometry: the deflection of station *i* is ``e_i . q`` with
    ``e_i = [-1, -L_i, 0, .., 1 (wheel i), .., 0]``.  Units: kg, kg m^2; N s/m; N/m.
    These are the equations of motion of the module docstring (Newton's laws, the consistent
    form of the article's eqs. 1-3).

    Parameters
    ----------
    p : VehicleParams
        Parameter set (SI units: masses [kg], inertia [kg m^2], stiffnesses [N/m], damping
        [N s/m], lever arms ``L`` [m], forward positive).

    Returns
    -------
    M, C, K : ndarray (7, 7)
        Mass [kg, kg m^2], damping [N s/m] and stiffness [N/m] matrices (rotational entries in
        the matching rad-based units).
    """
    n = 2 + N_STATIONS
    M = np.diag([p.M_o, p.J_o, *p.M_w])
    C = np.zeros((n, n))
    K = np.zeros((n, n))
    for i in range(N_STATIONS):
        e = np.zeros(n)
        e[0], e[1], e[2 + i] = -1.0, -p.L[i], 1.0
        K += p.k[i] * np.outer(e, e)
        C += p.D[i] * np.outer(e, e)
        K[2 + i, 2 + i] += p.K_w[i]
        C[2 + i, 2 + i] += p.D_w[i]
    return M, C, K


def _second_order_to_states(M, C, K, F_a, F_v):
    """Map q-form to the interleaved state order of eq. (4) (position, velocity per DOF)."""
    n = M.shape[0]
    Minv = np.diag(1.0 / np.diag(M))
    A = np.zeros((2 * n, 2 * n))
    B = np.zeros((2 * n, F_a.shape[1] * 2))
    pos = np.arange(n) * 2
    vel = pos + 1
    A[pos, vel] = 1.0
    A[np.ix_(vel, pos)] = -Minv @ K
    A[np.ix_(vel, vel)] = -Minv @ C
    B[np.ix_(vel, np.arange(F_a.shape[1]) * 2)] = Minv @ F_a
    B[np.ix_(vel, np.arange(F_a.shape[1]) * 2 + 1)] = Minv @ F_v
    return A, B


def state_space(p: VehicleParams) -> StateSpace:
    """State-space matrices of the consistent model for parameter set ``p``.

    The states follow the article's eq. (4), the inputs eq. (5); the outputs include the four
    of eqs. (13)-(14) (see the module docstring for the differences from the printed eqs. 6-14).

    Parameters
    ----------
    p : VehicleParams
        Parameter set (SI units: masses [kg], inertia [kg m^2], stiffnesses [N/m], damping
        [N s/m], lever arms ``L`` [m], forward positive).

    Returns
    -------
    StateSpace
        ``A`` (14x14), ``B`` (14x10), ``C`` (36x14), ``D`` (36x10) and ``y_offset`` (36,), in the
        order of :data:`STATE_NAMES`, :data:`INPUT_NAMES` and :data:`OUTPUT_NAMES`.
    """
    M, Cd, K = mass_damping_stiffness(p)
    n = M.shape[0]
    ns = N_STATIONS
    F_a = np.zeros((n, ns))
    F_v = np.zeros((n, ns))
    for i in range(ns):
        F_a[2 + i, i] = p.K_w[i]
        F_v[2 + i, i] = p.D_w[i]
    A, B = _second_order_to_states(M, Cd, K, F_a, F_v)

    nx, nu = A.shape[0], B.shape[1]
    rows_C: list[np.ndarray] = []
    rows_D: list[np.ndarray] = []

    def sel(j: int) -> np.ndarray:
        r = np.zeros(nx)
        r[j] = 1.0
        return r

    z = np.zeros(nu)
    # hull bounce, velocity, acceleration; pitch, rate, acceleration
    rows_C += [sel(0), sel(1), A[1].copy(), sel(2), sel(3), A[3].copy()]
    rows_D += [z, z, B[1].copy(), z, z, B[3].copy()]
    for i in range(ns):  # wheel displacements
        rows_C.append(sel(4 + 2 * i))
        rows_D.append(z)
    for i in range(ns):  # wheel velocities
        rows_C.append(sel(5 + 2 * i))
        rows_D.append(z)
    for i in range(ns):  # suspension deflection, compression positive
        r = np.zeros(nx)
        r[4 + 2 * i], r[0], r[2] = 1.0, -1.0, -p.L[i]
        rows_C.append(r)
        rows_D.append(z)
    P_rows_C, P_rows_D = [], []
    for i in range(ns):  # dynamic track force, compression positive
        r = np.zeros(nx)
        r[4 + 2 * i], r[5 + 2 * i] = -p.K_w[i], -p.D_w[i]
        d = np.zeros(nu)
        d[2 * i], d[2 * i + 1] = p.K_w[i], p.D_w[i]
        P_rows_C.append(r)
        P_rows_D.append(d)
    rows_C += P_rows_C + P_rows_C
    rows_D += P_rows_D + P_rows_D
    Cm = np.array(rows_C)
    Dm = np.array(rows_D)
    offset = np.zeros(len(OUTPUT_NAMES))
    offset[OUTPUT_NAMES.index("P_tot_1"):] = static_equilibrium(p)["track_load_N"]
    return StateSpace(A=A, B=B, C=Cm, D=Dm, y_offset=offset)


def static_equilibrium(p: VehicleParams, g: float = G) -> dict[str, np.ndarray]:
    """Static sag and load share on a flat road under gravity ``g`` [m/s^2].

    Solves ``K q = -g m`` for the 7 coordinates (statically indeterminate: the share depends on
    the stiffnesses and the station positions).

    Parameters
    ----------
    p : VehicleParams
        Parameter set (SI units: masses [kg], inertia [kg m^2], stiffnesses [N/m], damping
        [N s/m], lever arms ``L`` [m], forward positive).
    g : float
        Gravitational acceleration [m/s^2] (default :data:`trackmodel.params.G`).

    Returns
    -------
    dict
        ``q`` (7,) static displacements [m, rad, m...] (negative = sag); ``track_load_N`` (5,)
        static track force at each station, compression positive [N]; ``spring_load_N`` (5,)
        static suspension force [N].  ``track_load_N`` sums to ``(M_o + sum M_w) g``.
    """
    M, _, K = mass_damping_stiffness(p)
    w = -g * np.array([p.M_o, 0.0, *p.M_w])
    q = np.linalg.solve(K, w)
    yw = q[2:]
    track = -np.asarray(p.K_w) * yw
    defl = yw - q[0] - np.asarray(p.L) * q[1]
    return {"q": q, "track_load_N": track, "spring_load_N": np.asarray(p.k) * defl}


MODE_TIE_RTOL = 1e-6
"""Components of a mode shape whose moduli agree to this relative tolerance count as equal
when the reference component of the shape is chosen (:func:`canonical_shape`)."""

MODE_CLUSTER_RTOL = 1e-3
"""Oscillatory modes whose natural frequencies differ by less than this fraction form a
cluster (:func:`modal_analysis`): their order and shapes inside the cluster are reported, but a
page should name the cluster rather than rely on an order inside it."""


def canonical_shape(shape: np.ndarray, tie_rtol: float = MODE_TIE_RTOL) -> np.ndarray:
    """A complex mode shape scaled by the documented rule, so round-off cannot flip it.

    The rule: the reference component is the **first** coordinate, in the order
    ``[y_o, theta, y_w1..y_w5]``, whose modulus is within ``tie_rtol`` of the largest modulus
    (so that two components of equal modulus, as wheels 2 and 4 of a symmetric layout, are
    not chosen between by round-off); the shape is divided by that component, which becomes
    exactly ``1 + 0j``.  Every other component is then fixed in sign and phase.

    Parameters
    ----------
    shape : ndarray (n_dof,) or (n_dof, n_modes), complex
        Eigenvector(s), any scaling, in the unit of the coordinates (m, rad).
    tie_rtol : float
        Relative tolerance for equal moduli [-], >= 0 (default :data:`MODE_TIE_RTOL`).

    Returns
    -------
    ndarray
        Complex, same shape as ``shape``: the normalised shape(s), relative to the reference
        component [-] (largest modulus 1 up to ``tie_rtol``).
    """
    s = np.asarray(shape, complex)
    one = s.ndim == 1
    s2 = s[:, None] if one else s
    mod = np.abs(s2)
    ref = np.argmax(mod >= (1.0 - tie_rtol) * mod.max(axis=0, keepdims=True), axis=0)
    out = s2 / s2[ref, np.arange(s2.shape[1])]
    out[ref, np.arange(s2.shape[1])] = 1.0
    return out[:, 0] if one else out


def mode_clusters(f_n_Hz: np.ndarray, rtol: float = MODE_CLUSTER_RTOL) -> np.ndarray:
    """Cluster number (1, 2, ...) of each mode in ascending frequency order [-].

    Consecutive modes (sorted by frequency) whose natural frequencies differ by less than
    ``rtol`` times the higher one share a cluster; a well-separated mode is a cluster alone.

    Parameters
    ----------
    f_n_Hz : ndarray (n_modes,)
        Natural frequencies [Hz], sorted ascending.
    rtol : float
        Relative frequency difference [-] below which two consecutive modes share a cluster
        (default :data:`MODE_CLUSTER_RTOL`).

    Returns
    -------
    ndarray of int (n_modes,)
        1-based cluster number of each mode [-].
    """
    f = np.asarray(f_n_Hz, float)
    if f.size == 0:
        return np.zeros(0, int)
    new = np.r_[True, np.diff(f) > rtol * f[1:]]
    return np.cumsum(new)


def modal_analysis(p: VehicleParams) -> dict[str, np.ndarray]:
    """Natural frequencies, damping ratios and mode shapes of the consistent model.

    Round-off cannot change what this returns beyond its own size: the oscillatory modes are
    sorted by natural frequency, each shape is scaled by :func:`canonical_shape` (sign and
    phase fixed by a documented rule), near-equal frequencies are grouped by
    :func:`mode_clusters`, and eigenvalues whose imaginary part is below ``1e-9`` of their
    modulus are real (overdamped).

    Parameters
    ----------
    p : VehicleParams
        Parameter set (SI units: masses [kg], inertia [kg m^2], stiffnesses [N/m], damping
        [N s/m], lever arms ``L`` [m], forward positive).

    Returns
    -------
    dict
        ``eigenvalues`` (14,) complex [1/s], sorted by (modulus, imaginary part);
        for each oscillatory mode (one per conjugate pair, sorted by frequency) ``f_n_Hz``
        undamped natural frequency [Hz], ``f_d_Hz`` damped frequency [Hz], ``zeta`` damping
        ratio [-], ``cluster`` (int, 1-based, see :func:`mode_clusters`) and ``shape``
        (7, n_modes) complex displacement shape of ``[y_o, theta, y_w1..y_w5]`` [m, rad, m..]
        normalised by :func:`canonical_shape`.  Overdamped real eigenvalues [1/s], ascending,
        in ``real_eigenvalues``.
    """
    ss = state_space(p)
    lam, vec = np.linalg.eig(ss.A)
    scale = np.abs(lam)
    is_real = np.abs(lam.imag) <= 1e-9 * np.maximum(scale, 1e-300)
    osc = np.where(~is_real & (lam.imag > 0))[0]
    osc = osc[np.argsort(np.abs(lam[osc]), kind="stable")]
    wn = np.abs(lam[osc])
    zeta = -lam[osc].real / wn
    shapes = canonical_shape(vec[0::2][:, osc])
    real = np.sort(lam[is_real].real)
    order = np.lexsort((lam.imag, np.abs(lam)))
    f_n = wn / (2 * np.pi)
    return {"eigenvalues": lam[order], "f_n_Hz": f_n, "f_d_Hz": lam[osc].imag / (2 * np.pi),
            "zeta": zeta, "cluster": mode_clusters(f_n), "shape": shapes,
            "real_eigenvalues": real}

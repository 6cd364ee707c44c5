r"""The article's printed equations built literally, and their numerical effect.

The article (Elhami et al.) prints its model twice: the equations of motion (1)-(3) and their
state-space form (6)-(14), each different from the consistent model of :mod:`trackmodel.model`
in a few places (:data:`ERRATA_A`, :data:`ERRATA_B`).  Here:

* :func:`printed_state_space`: the two printed forms, (a) eqs. (6)-(14) and (b) eqs. (1)-(3),
  with each printed difference from the consistent model as a switch, so each can be turned on
  alone; :func:`consistent_state_space`: the consistent model in the same form.
* their exact response to station inputs is the library's one solver's,
  :func:`trackmodel.solver.simulate_ss`, which takes any ``(A, B, C, D)``, stable or not.
* :func:`literal_effect`: the printed model against the consistent one on the hill: peak
  differences where the literal model is stable, growth rate where it is not
  (:func:`instability`).

Units are SI (m, s, kg, N, m/s^2); km/h appears only in arguments ending in ``_kmh``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np
import pandas as pd

from .._tools import field_error, rule_error
from ..inputs import RoadProfile, hill
from ..model import OUTPUT_NAMES, state_space
from ..params import N_STATIONS, VehicleParams, load_params
from ..solver import simulate_ss

__all__ = [
    "HULL_OUTPUTS", "ERRATA_A", "ERRATA_B", "PrintedModel", "printed_state_space",
    "consistent_state_space", "instability", "literal_effect",
]


# -- the printed state-space models -----------------------------------------------------------
HULL_OUTPUTS = ("y_o", "y_o_dot", "y_o_ddot", "theta", "theta_dot", "theta_ddot")
"""Outputs of :func:`printed_state_space`: the six hull outputs of section 8 (m, m/s, m/s^2, rad,
rad/s, rad/s^2); eqs. (13)-(14) print four of them (``y_o``, ``y_o_ddot``, ``theta``,
``theta_ddot``)."""

ERRATA_A = {
    "station3_front": "eqs. (7), (8), (11): station 3 enters as a front station, Z1 + l3*Z3 with "
                      "the unsigned l3, while eq. (2) treats it as a rear one",
    "eq10_K1": "eq. (10): the station-2 wheel is coupled through K_1 instead of k_2",
    "eq12_l4_sign": "eq. (12): Z1 + l4*Z3 in the station-4 wheel equation, where eqs. (7)-(8) "
                    "use Z1 - l4*Z3 for the same spring (breaks reciprocity)",
    "dampers_1_5_only": "eqs. (7)-(14): suspension dampers at stations 1 and 5 only, whatever "
                        "D_2..D_4 are (eq. 3 and section 4 give every station a D_i)",
    "common_wheel": "eqs. (9)-(14): one M_w, K_w, D_w for all stations (station 1's values are "
                    "used), where eq. (3) has M_wi, K_wi, D_wi",
}
"""Printed differences of eqs. (6)-(14) from the consistent model (variant ``'a'``)."""

ERRATA_B = {
    "eq3_Kw_sign": "eq. (3): +K_wi/M_wi (y_wi - a_i), a track force that pushes the wheel away "
                   "from the road (negative stiffness: unstable)",
    "station3_rear": "eq. (2): station 3 with the rear sign (+K_3 L_3), while eqs. (7)-(8) treat "
                     "it as a front one",
    "eq1_2_dampers_1_5": "eqs. (1)-(2): dampers D_1 and D_5 only on the hull, while eq. (3) puts "
                         "D_i on every wheel",
}
"""Printed differences of eqs. (1)-(3) from the consistent model (variant ``'b'``)."""


@dataclass(frozen=True)
class PrintedModel:
    """A literal printed model: ``x' = A x + B u``, ``y = C x + D u``.

    States, inputs: the article's eqs. (4), (5) (:data:`trackmodel.model.STATE_NAMES`,
    :data:`trackmodel.model.INPUT_NAMES`); outputs :data:`HULL_OUTPUTS`.  Coordinates from the
    static equilibrium, up positive, pitch nose-up positive.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    variant: str
    errata: tuple[str, ...]
    output_names: tuple[str, ...] = HULL_OUTPUTS

    @property
    def eigenvalues(self) -> np.ndarray:
        return np.linalg.eigvals(self.A)

    @property
    def stable(self) -> bool:
        """True if every eigenvalue has a negative real part."""
        return bool(np.all(self.eigenvalues.real < 0))


def _build(M_o, J_o, M_w, K_w, D_w, hull_lever, wheel_lever, k_hull, k_wheel, D_hull, D_wheel,
           Kw_sign=-1.0) -> tuple[np.ndarray, np.ndarray]:
    r"""A, B of the 7-DOF model written force by force (not from M, C, K matrices).

    Station i's spring acts on the hull through the hull-side deflection
    :math:`y_o + h_i\theta - y_{wi}` (``hull_lever`` h_i, stiffness ``k_hull``, damper ``D_hull``)
    with pitch moment arm h_i, and on wheel i through :math:`y_o + w_i\theta - y_{wi}`
    (``wheel_lever`` w_i, ``k_wheel``, ``D_wheel``).  The track force on wheel i is
    ``Kw_sign*K_w*(y_wi - a_i) - D_w*(y_wi' - a_i')`` (``Kw_sign = -1`` restoring).
    """
    A = np.zeros((14, 14))
    B = np.zeros((14, 10))
    A[0, 1] = A[2, 3] = 1.0
    for i in range(N_STATIONS):
        zw, vw = 4 + 2 * i, 5 + 2 * i
        A[zw, vw] = 1.0
        h, w = hull_lever[i], wheel_lever[i]
        # hull bounce (eq. 7) and pitch (eq. 8): -(1/M)[k (Z1 + h Z3 - Zw) + D (Z2 + h Z4 - Zw')]
        for row, inv, arm in ((1, 1.0 / M_o, 1.0), (3, 1.0 / J_o, h)):
            A[row, 0] -= inv * arm * k_hull[i]
            A[row, 2] -= inv * arm * k_hull[i] * h
            A[row, zw] += inv * arm * k_hull[i]
            A[row, 1] -= inv * arm * D_hull[i]
            A[row, 3] -= inv * arm * D_hull[i] * h
            A[row, vw] += inv * arm * D_hull[i]
        # wheel (eqs. 9-14): (1/M_w)[Kw_sign K_w (Zw - a) - D_w (Zw' - a') + k (Z1 + w Z3 - Zw)
        #                              + D (Z2 + w Z4 - Zw')]
        m = M_w[i]
        A[vw, zw] += Kw_sign * K_w[i] / m
        B[vw, 2 * i] -= Kw_sign * K_w[i] / m
        A[vw, vw] -= D_w[i] / m
        B[vw, 2 * i + 1] += D_w[i] / m
        A[vw, 0] += k_wheel[i] / m
        A[vw, 2] += k_wheel[i] * w / m
        A[vw, zw] -= k_wheel[i] / m
        A[vw, 1] += D_wheel[i] / m
        A[vw, 3] += D_wheel[i] * w / m
        A[vw, vw] -= D_wheel[i] / m
    return A, B


def _hull_outputs(A: np.ndarray, B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    C = np.zeros((6, 14))
    D = np.zeros((6, 10))
    C[0, 0] = C[1, 1] = C[3, 2] = C[4, 3] = 1.0
    C[2], D[2] = A[1], B[1]      # eq. (14): Y_2 = Z2'
    C[5], D[5] = A[3], B[3]      # eq. (14): Y_4 = Z4'
    return C, D


def printed_state_space(p: "VehicleParams | str | None" = None, variant: str = "a",
                        errata: Iterable[str] | None = None) -> PrintedModel:
    r"""The article's printed model, literally, with chosen printed differences switched on.

    Parameters
    ----------
    p : VehicleParams, set name, or None
        Parameter set (SI units; ``None`` for the reference set).  The printed equations use
        the unsigned lengths :math:`l_i = |L_i|` [m].
    variant : {'a', 'b'}
        ``'a'``: the state-space form, eqs. (6)-(14).  ``'b'``: the equations of motion,
        eqs. (1)-(3), with the hull-point displacements :math:`y_i` that eq. (2)'s signs imply
        (:math:`y_o + l_i\theta` at stations 1-2, :math:`y_o - l_i\theta` at 3-5).
    errata : iterable of str, optional
        Which printed differences to include: keys of :data:`ERRATA_A` (variant a) or
        :data:`ERRATA_B` (variant b).  Default: all of them, i.e. the equations exactly as
        printed.  ``errata=()`` gives the consistent model of :mod:`trackmodel.model` (signed
        ``L``, reciprocal coupling), built independently here, force by force.

    Returns
    -------
    PrintedModel
        Its ``A`` (14x14), ``B`` (14x10), and ``C``, ``D`` for :data:`HULL_OUTPUTS`.

    Notes
    -----
    Variant ``'a'`` as printed:

    .. math::

       \dot Z_2 = -\tfrac{1}{M_o}\Big[\sum_{i=1}^{3} k_i(Z_1 + l_iZ_3 - Z_{w,i})
                  + \sum_{i=4}^{5} k_i(Z_1 - l_iZ_3 - Z_{w,i})
                  + D_1(Z_2 + l_1Z_4 - Z_6) + D_5(Z_2 - l_5Z_4 - Z_{14})\Big]

    (eq. 7; eq. 8 the same with arms :math:`\pm l_i` over :math:`J_o`), and wheel equations
    (9)-(14) with ``K_1`` at station 2 (eq. 10) and :math:`Z_1 + l_4Z_3` at station 4 (eq. 12).
    Variant ``'b'``: eq. (3) with :math:`+K_{wi}(y_{wi} - a_i)`.

    Each switch acts alone: ``'eq12_l4_sign'`` gives the station-4 wheel the lever ``+l_4`` for
    its spring and, if ``D_4 != 0``, its damper (eq. 12 prints no damper, which is the separate
    switch ``'dampers_1_5_only'``).
    """
    p = load_params(p)
    L = np.asarray(p.L, float)
    l = np.abs(L)
    k = np.asarray(p.k, float)
    Dd = np.asarray(p.D, float)
    M_w, K_w, D_w = (np.asarray(v, float) for v in (p.M_w, p.K_w, p.D_w))
    if variant == "a":
        table = ERRATA_A
    elif variant == "b":
        table = ERRATA_B
    else:
        raise field_error("variant", variant, "'a' (eqs. 6-14) or 'b' (eqs. 1-3)")
    err = tuple(table) if errata is None else tuple(errata)
    for e in err:
        if e not in table:
            raise rule_error("errata", f"{e!r} is not a printed difference of variant {variant!r}",
                             ", ".join(table))
    hull = L.copy()
    wheel = L.copy()
    k_h, k_w = k.copy(), k.copy()
    D_h, D_wh = Dd.copy(), Dd.copy()
    Kw_sign = -1.0
    if variant == "a":
        if "station3_front" in err:
            hull[2] = wheel[2] = +l[2]
        if "eq12_l4_sign" in err:
            wheel[3] = +l[3]
        if "eq10_K1" in err:
            k_w[1] = k[0]
        if "dampers_1_5_only" in err:
            D_h[1:4] = 0.0
            D_wh[1:4] = 0.0
        if "common_wheel" in err:
            M_w, K_w, D_w = (np.full(N_STATIONS, v[0]) for v in (M_w, K_w, D_w))
    else:
        if "station3_rear" in err:
            hull[2] = wheel[2] = -l[2]
        if "eq1_2_dampers_1_5" in err:
            D_h[1:4] = 0.0
        if "eq3_Kw_sign" in err:
            Kw_sign = +1.0
    A, B = _build(p.M_o, p.J_o, M_w, K_w, D_w, hull, wheel, k_h, k_w, D_h, D_wh, Kw_sign)
    C, D = _hull_outputs(A, B)
    return PrintedModel(A, B, C, D, variant, err)


def consistent_state_space(p: "VehicleParams | str | None" = None) -> PrintedModel:
    """The consistent model's hull outputs in :class:`PrintedModel` form (from
    :func:`trackmodel.model.state_space`, for running on
    :func:`trackmodel.solver.simulate_ss`).

    Parameters
    ----------
    p : VehicleParams, name, or None
        Parameter set (see :func:`trackmodel.params.load_params`; SI units); ``None`` for the
        reference set.

    Returns
    -------
    PrintedModel
        ``A`` (14x14), ``B`` (14x10), and ``C``, ``D`` for :data:`HULL_OUTPUTS`; variant
        ``'consistent'``, no errata.
    """
    ss = state_space(load_params(p))
    rows = [OUTPUT_NAMES.index(n) for n in HULL_OUTPUTS]
    return PrintedModel(ss.A, ss.B, ss.C[rows], ss.D[rows], "consistent", ())


def instability(model: PrintedModel) -> dict:
    """Growth of an unstable model: the eigenvalue of largest real part.

    Parameters
    ----------
    model : PrintedModel
        A model of :func:`printed_state_space` or :func:`consistent_state_space` (``A`` in 1/s).

    Returns
    -------
    dict
        ``stable`` (bool), ``eigenvalue`` (complex) [1/s], ``growth_rate_per_s`` (its real part),
        ``doubling_time_s`` (ln 2 / growth rate; inf if stable), ``n_unstable`` (count of
        eigenvalues with real part >= 0).
    """
    lam = model.eigenvalues
    j = int(np.argmax(lam.real))
    s = float(lam[j].real)
    return {"stable": bool(s < 0), "eigenvalue": complex(lam[j]), "growth_rate_per_s": s,
            "doubling_time_s": math.log(2) / s if s > 0 else math.inf,
            "n_unstable": int(np.count_nonzero(lam.real >= 0))}


# -- numerical effect of each printed difference ------------------------------------------------
def literal_effect(p: "VehicleParams | str | None" = None, variant: str = "a",
                   errata: Iterable[str] | None = None, speeds_kmh: Sequence[float] = (10, 25),
                   road: RoadProfile | None = None, t_end: float = 6.0, dt: float = 5e-4,
                   output: str = "y_o_ddot"):
    """The hill response of a literal printed model against the consistent one.

    Both are run on the same exact integrator (:func:`trackmodel.solver.simulate_ss`) and
    grid, so every
    difference is the model's.  Where the literal model is unstable, no peak is meaningful: the
    row reports the growth rate instead (and NaN peaks).

    Parameters
    ----------
    p : VehicleParams, name, or None
        Parameter set (see :func:`trackmodel.params.load_params`; SI units); ``None`` for the
        reference set.
    variant : {'a', 'b'}
        The printed form (see :func:`printed_state_space`): ``'a'`` eqs. (6)-(14), ``'b'``
        eqs. (1)-(3).
    errata : iterable of str, optional
        Printed differences to include, keys of :data:`ERRATA_A` or :data:`ERRATA_B` (default
        all: the model as printed; see :func:`printed_state_space`).
    speeds_kmh : sequence of float
        Speeds [km/h], > 0 (default 10 and 25 km/h).
    road : RoadProfile, optional
        Road height over distance [m] (default the article's hill with ``x3 = 0.375 m``).
    t_end, dt : float
        Simulated time and output step [s] (defaults 6 s and 0.5 ms).
    output : str
        One of :data:`HULL_OUTPUTS` (default ``'y_o_ddot'``, hull acceleration [m/s^2]).

    Returns
    -------
    pandas.DataFrame
        One row per speed: ``speed_kmh``, ``consistent_min``, ``consistent_max``,
        ``literal_min``, ``literal_max`` [unit of ``output``], ``d_min_pct``, ``d_max_pct``
        (literal relative to consistent, %), ``max_abs_diff_over_peak`` (largest
        ``|y_lit - y_cons|`` over the consistent peak ``|y|``; NaN with the other comparisons
        where the literal form is unstable: it has no finite deviation), ``stable``,
        ``growth_rate_per_s``, ``errata``.
    """
    p = load_params(p)
    road = hill() if road is None else road
    lit = printed_state_space(p, variant, errata)
    cons = consistent_state_space(p)
    inst = instability(lit)
    k = HULL_OUTPUTS.index(output)
    rows = []
    for v in speeds_kmh:
        inp = road.at_speed(v / 3.6, p.L)
        yc = simulate_ss(cons, inp, t_end=t_end, dt=dt).y[0, :, k]
        row = {"speed_kmh": float(v), "consistent_min": yc.min(), "consistent_max": yc.max()}
        if inst["stable"]:
            yl = simulate_ss(lit, inp, t_end=t_end, dt=dt).y[0, :, k]
            peak = np.abs(yc).max()
            row.update(literal_min=yl.min(), literal_max=yl.max(),
                       d_min_pct=100 * (yl.min() / yc.min() - 1),
                       d_max_pct=100 * (yl.max() / yc.max() - 1),
                       max_abs_diff_over_peak=float(np.abs(yl - yc).max() / peak))
        else:
            row.update(literal_min=math.nan, literal_max=math.nan, d_min_pct=math.nan,
                       d_max_pct=math.nan, max_abs_diff_over_peak=math.nan)
        row.update(stable=inst["stable"], growth_rate_per_s=inst["growth_rate_per_s"],
                   errata="+".join(lit.errata) or "none")
        rows.append(row)
    return pd.DataFrame(rows)

r"""The article's published numbers as data, and its printed equations built literally.

Everything here is *from the article* (Elhami et al., "Analysis of Off-road Performance for a
Tracked Vehicle"), transcribed as printed, so that the book can put our numbers beside theirs and
compute the numerical effect of each printed inconsistency:

* :data:`TABLE1`, :data:`TABLE2`, :data:`TABLE3`: Tables 1-3 exactly as printed (hull vertical
  acceleration extrema in m/s^2 and settling times in s).
* :data:`HILL_TEXT`: the hill geometry as stated in section 6 (which contradicts itself:
  ``x3 = 0.375 m`` and ``beta = 45 deg`` cannot both hold since ``tan(beta) = h/x3``, eq. 17).
* :data:`LIMITS_G` and :data:`CRITICAL_SPEED_CLAIMS`: the acceleration limits of sections 3 and
  9 and the speed limits the article concludes from them.
* :func:`printed_state_space`: the two printed forms of the model, (a) eqs. (6)-(14) and (b)
  eqs. (1)-(3), with each printed difference from the consistent model
  (:mod:`trackmodel.model`) as a switch, so each can be turned on alone.
* :func:`simulate_lti`: an exact (first-order-hold, broken at every input corner) integrator for
  any ``(A, B, C, D)``, used to run the literal printed models, which
  :func:`trackmodel.solver.simulate` cannot (it builds the consistent model from parameters).
* :func:`literal_effect`: the printed model against the consistent one on the hill: peak
  differences where the literal model is stable, growth rate where it is not.
* :func:`table_critical_speed`, :func:`table3_difference_assignment`: what the article's own
  tables imply.

Units are SI (m, s, kg, N, m/s^2); km/h and g appear only in the names of table columns and of
arguments ending in ``_kmh`` / ``_g``.
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np
from scipy.linalg import expm

from .inputs import RoadProfile, StationInputs, hill
from .params import N_STATIONS, VehicleParams, load_params

__all__ = [
    "PeakTable", "TABLE1", "TABLE2", "TABLE3", "TABLE3_DIFF_PRINTED", "HILL_TEXT",
    "LIMITS_G", "CRITICAL_SPEED_CLAIMS", "SPEED_LABELS", "NAME_SPELLINGS", "MPH",
    "ERRATA_A", "ERRATA_B", "HULL_OUTPUTS", "PrintedModel", "printed_state_space",
    "consistent_state_space", "simulate_lti", "literal_effect", "instability",
    "table_critical_speed", "table3_differences",
    "table3_difference_assignment",
]

MPH = 1.609344
"""Kilometres per mile: 1 mph = 1.609344 km/h (exact, international mile)."""


# -- the tables ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class PeakTable:
    """A table of hull vertical acceleration extrema as printed.

    Attributes
    ----------
    speeds_kmh : tuple of float
        Column speeds as printed [km/h].
    accel_min, accel_max : tuple of float
        Minimum and maximum body hull acceleration [m/s^2], sign as printed.
    settling_s : tuple of float
        Settling time [s] (undefined in the article).
    caption : str
        The caption as printed.
    """

    speeds_kmh: tuple[float, ...]
    accel_min: tuple[float, ...]
    accel_max: tuple[float, ...]
    settling_s: tuple[float, ...]
    caption: str

    def frame(self):
        """The table as a :class:`pandas.DataFrame` (one row per speed)."""
        import pandas as pd

        return pd.DataFrame({"speed_kmh": self.speeds_kmh, "accel_min_mps2": self.accel_min,
                             "accel_max_mps2": self.accel_max, "settling_s": self.settling_s})

    def by_speed(self) -> dict[float, dict[str, float]]:
        """``{speed [km/h]: {'hull_accel_min', 'hull_accel_max' [m/s^2], 'settling_time' [s]}}``,
        the keys of a run's saved metrics."""
        return {v: {"hull_accel_min": lo, "hull_accel_max": hi, "settling_time": ts}
                for v, lo, hi, ts in zip(self.speeds_kmh, self.accel_min, self.accel_max,
                                         self.settling_s)}

    @property
    def peak_abs(self) -> np.ndarray:
        """``max(|min|, |max|)`` per speed [m/s^2]."""
        return np.maximum(np.abs(self.accel_min), np.abs(self.accel_max))


TABLE1 = PeakTable(
    speeds_kmh=(10.0, 25.0, 30.0, 40.0),
    accel_min=(-15.79, -35.79, -44.60, -48.65),
    accel_max=(13.69, 32.64, 39.19, 45.95),
    settling_s=(3.53, 2.0, 1.69, 1.54),
    caption="Table 1 The maximum and minimum responses of vertical acceleration and settling "
            "time for hill input at different speeds")
"""Table 1 (section 6): hill (Belgian block) input, as printed."""

TABLE2 = PeakTable(
    speeds_kmh=(10.0, 25.0, 30.0, 40.0),
    accel_min=(-15.79, -35.79, -44.60, -48.65),
    accel_max=(13.69, 32.64, 39.19, 45.95),
    settling_s=(3.53, 2.0, 1.69, 1.54),
    caption="Table 2 The maximum and minimum responses of vertical acceleration and settling "
            "time against irregular terrain input at different speeds")
"""Table 2 (section 7): irregular terrain, as printed -- every cell equal to Table 1, while the
text of section 7 and Fig. 15 name the speeds 10, 25, 40 and 50 km/h (see
:data:`SPEED_LABELS`)."""

TABLE2_TEXT_SPEEDS_KMH = (10.0, 25.0, 40.0, 50.0)
"""Speeds section 7 says the terrain was run at (Fig. 15 a-d: 50, 40, 25, 10 km/h)."""


@dataclass(frozen=True)
class _Table3:
    speeds_mph: tuple[float, float]
    tosan_min: tuple[float, float]
    tosan_max: tuple[float, float]
    amcp_min: tuple[float, float]
    amcp_max: tuple[float, float]
    caption: str

    @property
    def speeds_kmh(self) -> tuple[float, float]:
        """The mph speeds in km/h (5 mph = 8.05 km/h, 15 mph = 24.14 km/h)."""
        return tuple(v * MPH for v in self.speeds_mph)

    def frame(self):
        import pandas as pd

        rows = []
        for j, v in enumerate(self.speeds_mph):
            rows.append({"speed_mph": v, "speed_kmh": v * MPH,
                         "tosan_min_mps2": self.tosan_min[j], "tosan_max_mps2": self.tosan_max[j],
                         "amcp_min_mps2": self.amcp_min[j], "amcp_max_mps2": self.amcp_max[j]})
        return pd.DataFrame(rows)


TABLE3 = _Table3(
    speeds_mph=(5.0, 15.0),
    tosan_min=(-12.34, -35.5), tosan_max=(10.37, 31.1),
    amcp_min=(-12.56, -35.08), amcp_max=(10.29, 31.01),
    caption="Table 3 The comparison of maximum and minimum vertical acceleration in the 2 models "
            "TOSAN and ACMP at speed of 5 and 15 Mph")
"""Table 3 (section 8): hill input, TOSAN (the article's model) against the AMCP reference
model, hull acceleration [m/s^2] at 5 and 15 mph."""

TABLE3_DIFF_PRINTED = (
    (("Min", "5 Mph"), 2.0), (("Max", "15 Mph"), 1.2), (("Min", "5 Mph"), 1.0),
    (("Max", "15 Mph"), 0.3))
"""The four "Difference percentage" cells of Table 3 as printed, left to right, each with the
labels the printed header gives it: the column header row reads Min, Max, Min, Max and the row of
the TOSAN line under it reads 5 Mph, 15 Mph, 5 Mph, 15 Mph; the values are ~2 %, ~1.2 %, ~1 %,
~0.3 %.  Two cells carry the same label pair, so the labels cannot all be right; see
:func:`table3_difference_assignment`."""

HILL_TEXT = {
    "h_m": 0.15, "h_in": 6.0, "x1_m": 0.15, "x2_m": 0.15, "x3_m": 0.375,
    "alpha_deg": 45.0, "beta_deg": 45.0,
    "quote": "h = a = 6 in. = 15 cm, X_2 = X_1 = 0.15 m, X_3 = 0.375 m and beta = alpha = 45 deg",
}
"""Section 6's hill parameters as printed.  ``tan(alpha) = h/x1`` (eq. 16) gives 45 deg, but
``tan(beta) = h/x3`` (eq. 17) gives 21.8 deg for ``x3 = 0.375 m``; 45 deg would need
``x3 = 0.15 m``.  Also 6 in = 0.1524 m, not 0.15 m."""

LIMITS_G = {"chosen": 4.0, "margin_20pct": 3.2, "high_speed_asphalt": 4.0,
            "medium_speed_gravel": 2.3, "low_speed_terrain": 8.0}
"""Acceleration limits [g] of section 3 (from its reference [14], Table 8; section 9 cites [11]
for the same 4 g) and section 9's 3.2 g ("20 % less than permissible")."""

CRITICAL_SPEED_CLAIMS = {
    "hill_max_kmh_below": 30.0,          # section 9: "less than 30 km/h"
    "hill_safe_at_3p2g_kmh": 25.0,       # section 9: 3.2 g -> 25 km/h
    "terrain_safe_at_3p2g_kmh": 40.0,    # section 9: 3.2 g -> 40 km/h
    "hill_range_kmh": (25.0, 30.0),      # section 10
    "terrain_range_kmh": (40.0, 45.0),   # section 10
}
"""Speed limits the article concludes (sections 9 and 10) [km/h]."""

SPEED_LABELS = [
    ("section 6", "two standard speeds of 5 and 15 Mph, that are equal to 8 and 24 Km/h"),
    ("section 6", "These two speeds are considered as values of 10 and 24 Km/h for simplicity."),
    ("section 6", "Figs. 5 and 6 show inputs related to speeds of 10 and 25 Km/h"),
    ("section 7", "The response of the first tire ... at two standard speeds of 5 and 15 Mph "
                  "shown in Figs. 12 (a and b)  [Fig. 12 caption: 10 and 25 km/h]"),
    ("section 8", "response to the hill or Belgian block at speeds of 10 and 25 km/h"),
    ("section 8 / Table 3", "at two speeds of 5 and 15 Mph"),
    ("section 7 / Table 2", "Table 2 columns 10, 25, 30, 40 km/h; text and Fig. 15: 10, 25, 40, "
                            "50 km/h"),
]
"""Every place the article names the speeds of its standard cases (quoted)."""

NAME_SPELLINGS = {"ACMP": ["abstract", "section 8 (twice)", "Table 3 caption"],
                  "AMCP": ["section 1", "section 8 list (three times)", "Table 3 row",
                           "section 9", "section 10"]}
"""Where the reference model's name is spelled each way (AMCP 706-356 is the handbook)."""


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
        raise ValueError(f"variant: got {variant!r}; allowed: 'a' (eqs. 6-14) or 'b' (eqs. 1-3)")
    err = tuple(table) if errata is None else tuple(errata)
    for e in err:
        if e not in table:
            raise ValueError(f"errata: {e!r} is not a printed difference of variant {variant!r}; "
                             f"allowed: {', '.join(table)}")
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
    :func:`trackmodel.model.state_space`, for running on :func:`simulate_lti`).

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
    from .model import OUTPUT_NAMES, state_space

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


# -- an exact integrator for any LTI model and piecewise-linear station inputs ---------------------
def _augmented(A: np.ndarray, B: np.ndarray, tau: float):
    n, m = B.shape
    Z = np.zeros((n + 2 * m, n + 2 * m))
    Z[:n, :n] = A * tau
    Z[:n, n:n + m] = B * tau
    Z[n:n + m, n + m:] = np.eye(m) * tau
    E = expm(Z)
    return E[:n, :n], E[:n, n:n + m], E[:n, n + m:]


def simulate_lti(model: PrintedModel, inputs: StationInputs, t: np.ndarray,
                 x0: np.ndarray | None = None) -> np.ndarray:
    r"""Exact response of ``x' = A x + B u`` to continuous piecewise-linear station inputs.

    Between consecutive break points (the output grid and every knot of every station) the road
    heights are linear and their rates constant, so with
    :math:`u(\tau) = u_0 + u_1\tau` the step is exact:
    :math:`x(\tau) = e^{A\tau}x_0 + \Gamma_1 u_0 + \Gamma_2 u_1`, with :math:`\Gamma_1, \Gamma_2`
    from the exponential of the augmented matrix ``[[A, B, 0], [0, 0, I], [0, 0, 0]]`` (Van
    Loan).  Unstable models are integrated just as exactly (they grow).

    Parameters
    ----------
    model : PrintedModel
        The LTI model (``A``, ``B``, ``C``, ``D``; states and inputs in the order of the
        article's eqs. (4)-(5), SI units).
    inputs : StationInputs
        Continuous (no jumps) piecewise-linear heights under the stations [m] over time [s].
    t : array (n_t,)
        Output times [s], increasing, uniform or not.
    x0 : array (14,), optional
        Initial state in the order of eq. (4) [m, m/s, rad, rad/s, m, m/s...] (default rest).

    Returns
    -------
    ndarray (n_t, n_outputs)
        ``C x + D u`` at ``t`` (rates are right-hand slopes).
    """
    t = np.asarray(t, float)
    for i in range(N_STATIONS):
        tk = inputs.t[i]
        if np.any(np.diff(tk) == 0) and np.any(np.diff(inputs.z[i])[np.diff(tk) == 0] != 0):
            raise ValueError("simulate_lti: station inputs with jumps are not supported")
    knots = np.unique(np.concatenate(inputs.t))
    knots = knots[(knots > t[0]) & (knots < t[-1])]
    tb = np.unique(np.concatenate([t, knots]))
    is_out = np.isin(tb, t)
    a, ad = inputs.values(tb)                      # (5, n_b): height and right slope
    U0 = np.empty((tb.size, 10))
    U0[:, 0::2] = a.T
    U0[:, 1::2] = ad.T
    U1 = np.zeros_like(U0)
    U1[:, 0::2] = ad.T
    A, B = model.A, model.B
    cache: dict[float, tuple] = {}
    x = np.zeros(A.shape[0]) if x0 is None else np.asarray(x0, float).copy()
    X = np.empty((tb.size, A.shape[0]))
    X[0] = x
    for j in range(tb.size - 1):
        tau = tb[j + 1] - tb[j]
        key = round(tau, 15)
        if key not in cache:
            cache[key] = _augmented(A, B, tau)
        Phi, G1, G2 = cache[key]
        x = Phi @ x + G1 @ U0[j] + G2 @ U1[j]
        X[j + 1] = x
    Y = X @ model.C.T + U0 @ model.D.T
    return Y[is_out]


# -- numerical effect of each printed difference ------------------------------------------------
def literal_effect(p: "VehicleParams | str | None" = None, variant: str = "a",
                   errata: Iterable[str] | None = None, speeds_kmh: Sequence[float] = (10, 25),
                   road: RoadProfile | None = None, t_end: float = 6.0, dt: float = 5e-4,
                   output: str = "y_o_ddot"):
    """The hill response of a literal printed model against the consistent one.

    Both are run on the same exact integrator (:func:`simulate_lti`) and grid, so every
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
        ``|y_lit - y_cons|`` over the consistent peak ``|y|``), ``stable``,
        ``growth_rate_per_s``, ``errata``.
    """
    import pandas as pd

    p = load_params(p)
    road = hill() if road is None else road
    lit = printed_state_space(p, variant, errata)
    cons = consistent_state_space(p)
    inst = instability(lit)
    k = HULL_OUTPUTS.index(output)
    t = np.arange(int(round(t_end / dt)) + 1) * dt
    rows = []
    for v in speeds_kmh:
        inp = road.at_speed(v / 3.6, p.L)
        yc = simulate_lti(cons, inp, t)[:, k]
        row = {"speed_kmh": float(v), "consistent_min": yc.min(), "consistent_max": yc.max()}
        if inst["stable"]:
            yl = simulate_lti(lit, inp, t)[:, k]
            peak = np.abs(yc).max()
            row.update(literal_min=yl.min(), literal_max=yl.max(),
                       d_min_pct=100 * (yl.min() / yc.min() - 1),
                       d_max_pct=100 * (yl.max() / yc.max() - 1),
                       max_abs_diff_over_peak=float(np.abs(yl - yc).max() / peak))
        else:
            row.update(literal_min=math.nan, literal_max=math.nan, d_min_pct=math.nan,
                       d_max_pct=math.nan, max_abs_diff_over_peak=math.inf)
        row.update(stable=inst["stable"], growth_rate_per_s=inst["growth_rate_per_s"],
                   errata="+".join(lit.errata) or "none")
        rows.append(row)
    return pd.DataFrame(rows)


# -- what the article's own tables imply -----------------------------------------------------
def table_critical_speed(limit_mps2: float, table: PeakTable = TABLE1,
                         column: str = "peak") -> float:
    """Speed [km/h] at which a table's acceleration reaches ``limit_mps2``, by linear
    interpolation between its columns.

    Parameters
    ----------
    limit_mps2 : float
        Limit [m/s^2] (3.2 g = 31.38, 4 g = 39.23).
    table : PeakTable
        A printed table of hull acceleration extrema [m/s^2] by speed [km/h] (default
        :data:`TABLE1`).
    column : {'peak', 'min', 'max'}
        Which magnitude: ``max(|min|, |max|)``, ``|min|`` or ``|max|``.

    Returns
    -------
    float
        The first crossing [km/h]; NaN if the table never reaches the limit, or its first speed
        if the limit is already exceeded there.
    """
    v = np.asarray(table.speeds_kmh, float)
    a = {"peak": table.peak_abs, "min": np.abs(table.accel_min),
         "max": np.abs(table.accel_max)}[column]
    over = np.nonzero(a >= limit_mps2)[0]
    if over.size == 0:
        return math.nan
    i = int(over[0])
    if i == 0:
        return float(v[0])
    return float(v[i - 1] + (limit_mps2 - a[i - 1]) * (v[i] - v[i - 1]) / (a[i] - a[i - 1]))


def table3_differences(relative_to: str = "tosan") -> dict[tuple[str, str], float]:
    """The four percentage differences computed from Table 3's own numbers.

    ``100 |AMCP - TOSAN| / |reference|`` with the reference TOSAN (default) or AMCP, keyed by
    ``('Min'|'Max', '5 Mph'|'15 Mph')``.

    Parameters
    ----------
    relative_to : {'tosan', 'amcp'}
        The reference of the relative difference (default ``'tosan'``; any other value means
        AMCP).

    Returns
    -------
    dict
        ``{(extremum, speed label): difference [%]}`` for the four cells.
    """
    out = {}
    for j, mph in enumerate(("5 Mph", "15 Mph")):
        for lab, tv, av in (("Min", TABLE3.tosan_min[j], TABLE3.amcp_min[j]),
                            ("Max", TABLE3.tosan_max[j], TABLE3.amcp_max[j])):
            ref = tv if relative_to == "tosan" else av
            out[(lab, mph)] = 100 * abs(av - tv) / abs(ref)
    return out


def table3_difference_assignment(relative_to: str = "tosan") -> list[dict]:
    """Which computed difference each printed "Difference percentage" cell holds.

    Tries every assignment of the four printed values (~2, ~1.2, ~1, ~0.3 %) to the four cells
    (Min/Max x 5/15 mph) and keeps the one whose values, computed from the table's own TOSAN and
    AMCP numbers, are closest in the log (relative) sense.

    Parameters
    ----------
    relative_to : {'tosan', 'amcp'}
        The reference of the computed differences (:func:`table3_differences`; default
        ``'tosan'``).

    Returns
    -------
    list of dict
        One per printed column, left to right: ``printed_value_pct``, ``printed_label`` (what the
        header says), ``cell`` (the cell whose computed value it is), ``computed_pct``,
        ``label_correct``.
    """
    comp = table3_differences(relative_to)
    cells = list(comp)
    printed = [v for _, v in TABLE3_DIFF_PRINTED]
    best, best_cost = None, math.inf
    for perm in itertools.permutations(cells):
        cost = sum(math.log(pv / comp[c]) ** 2 for pv, c in zip(printed, perm))
        if cost < best_cost:
            best, best_cost = perm, cost
    return [{"printed_value_pct": pv, "printed_label": lab, "cell": c,
             "computed_pct": comp[c], "label_correct": lab == c}
            for (lab, pv), c in zip(TABLE3_DIFF_PRINTED, best)]

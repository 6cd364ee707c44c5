r"""An AMCP-706-356-style reference model, formulated independently of :mod:`trackmodel.model`.

The article validates its linear model (TOSAN) against "the AMCP reference model" (its ref. [2],
the U.S. Army handbook AMCP 706-356, *Automotive Suspensions*, 1967), saying the two differ in how
the spring and damper forces are computed and that the AMCP equations "wrongly added" the
gravitational acceleration, which the authors removed for the comparison (section 8).  Neither set
of AMCP equations is printed.  This module is our own formulation in that classical style, built
to differ from TOSAN in exactly the ways such a model does, and nothing else:

* **absolute coordinates**: hull centroid height :math:`Y` and wheel-centre heights
  :math:`y_{wi}` above the road datum, pitch :math:`\theta` (nose up), not displacements from the
  static equilibrium;
* **gravity and static preload**: springs have free lengths; the weight acts on every body and
  is carried by the preload of the springs at the static equilibrium, which is *computed* (a
  nonlinear root solve), not assumed;
* **exact pitch geometry**: hull attachment point *i* sits at body coordinate ``L_i`` and moves
  to height :math:`Y + L_i\sin\theta`; its vertical force acts at the horizontal arm
  :math:`L_i\cos\theta` (no small-angle approximation);
* **wheel forces from the station geometry**: the suspension force from the spring's current
  length, the track force from the wheel-centre height above the road under its station.

Equations (one side of the vehicle, forces up positive, SI units):

.. math::

   \ell_i = Y + L_i\sin\theta - y_{wi},\qquad
   F_i = k_i(\ell_{0} - \ell_i) - D_i\dot\ell_i \quad\text{(suspension, on the hull)}

   c_i = r_{0} - (y_{wi} - a_i),\qquad P_i = K_{wi} c_i + D_{wi}\dot c_i
   \quad\text{(track/tyre, on the wheel)}

   M_o\ddot Y = \sum_i F_i - M_o g_e,\qquad
   J_o\ddot\theta = \sum_i F_i L_i\cos\theta,\qquad
   M_{wi}\ddot y_{wi} = P_i - F_i - M_{wi} g_e .

With ``gravity='correct'`` the effective gravity is :math:`g_e = g`.  With ``gravity='double'``
(the error the article says it fixed) :math:`g_e = 2g`: the weight is added on top of equations
whose spring preload already carries it -- the mistake of adding :math:`-g` to equations written
about the static equilibrium.  Started from the true static equilibrium (the vehicle at rest on
the road), that variant drops: its hull acceleration starts at :math:`-g` and rings at the bounce
frequency, superposed on the road response.  (Started from its own, doubly sagged equilibrium, a
linear model would show no difference in acceleration at all: the error matters through the
initial state.)

Linearised about the static equilibrium with :math:`\theta_s = 0` these equations are exactly the
consistent TOSAN model, so the two must agree for small inputs (tested with a 1 mm hill); for the
15 cm hill the differences measure the geometric nonlinearity.

Integration: :func:`scipy.integrate.solve_ivp` (DOP853, ``rtol = 1e-10``), restarted at every knot
of the road inputs so that the right-hand side is smooth on each piece; height jumps (the unit
step) are applied exactly, with the Dirac impulse of the rate giving each wheel the velocity jump
:math:`D_{wi}\Delta/M_{wi}`.  Irregular terrain is integrated through its cubic spline (smooth),
restarted only where a station enters and leaves the profile.

Outputs have the names of :data:`trackmodel.model.OUTPUT_NAMES`: displacements, deflections and
dynamic forces measured from the static equilibrium, accelerations absolute (zero at rest), and
``P_tot_i`` the total track force (compression positive).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

from .._tools import field_error
from ..inputs import InputError, RoadProfile, StationInputs, hill, initial_state, step_input
from ..metrics import SETTLING_BAND
from ..model import OUTPUT_NAMES
from ..params import G, N_STATIONS, VehicleParams, load_params
from ..pipeline import CaseResult, case_metrics, prepare_case
from ..solver import simulate
from ..timeresp import OutputTable, default_t_end
from .tables import MPH, TABLE3, table3_differences

__all__ = ["GRAVITY_VARIANTS", "SPRING_FREE_LENGTH", "TRACK_FREE_LENGTH", "AmcpModel",
           "AmcpResponse", "simulate_amcp", "run_case", "compare_models", "table3_rebuild",
           "SIX_OUTPUTS"]

GRAVITY_VARIANTS = ("correct", "double")
"""``'correct'``: weight once, carried by the spring preload.  ``'double'``: the weight added a
second time (the article's "gravitational acceleration wrongly added")."""

SPRING_FREE_LENGTH = 0.60
"""Free length of each suspension spring, hull attachment to wheel centre [m].  An arbitrary
datum: with vertical springs only differences of heights enter the forces."""
TRACK_FREE_LENGTH = 0.30
"""Free height of each wheel centre above the road (free track/tyre spring) [m]; arbitrary too."""

SIX_OUTPUTS = ("y_o", "y_o_dot", "y_o_ddot", "theta", "theta_dot", "theta_ddot")
"""The six outputs section 8 compares: hull bounce and pitch displacement, velocity and
acceleration (m, m/s, m/s^2; rad, rad/s, rad/s^2)."""

_I_Y, _I_TH = 0, 2
_IW = np.arange(N_STATIONS) * 2 + 4     # wheel positions in the state vector
_IWV = _IW + 1


class AmcpModel:
    """The AMCP-style nonlinear model for one parameter set (see the module docstring).

    Parameters
    ----------
    p : VehicleParams or set name
    gravity : {'correct', 'double'}
    g : float
        Gravitational acceleration [m/s^2].
    """

    def __init__(self, p: "VehicleParams | str | None" = None, gravity: str = "correct",
                 g: float = G):
        if gravity not in GRAVITY_VARIANTS:
            raise field_error("gravity", gravity, ', '.join(GRAVITY_VARIANTS), error=InputError)
        self.p = load_params(p)
        self.gravity = gravity
        self.g = float(g)
        self.g_eff = self.g * (2.0 if gravity == "double" else 1.0)
        pp = self.p
        self.M_o, self.J_o = pp.M_o, pp.J_o
        self.L = np.asarray(pp.L, float)
        self.k = np.asarray(pp.k, float)
        self.D = np.asarray(pp.D, float)
        self.M_w = np.asarray(pp.M_w, float)
        self.K_w = np.asarray(pp.K_w, float)
        self.D_w = np.asarray(pp.D_w, float)
        self._static: np.ndarray | None = None

    # -- forces and right-hand side ----------------------------------------------------------
    def forces(self, x: np.ndarray, a: np.ndarray, ad: np.ndarray):
        """Suspension forces ``F`` (on the hull, up) and track forces ``P`` (on the wheels, up,
        = compression) [N] at absolute state ``x`` (14,) and road heights/rates ``a, ad`` (5,)."""
        Y, Yd, th, thd = x[0], x[1], x[2], x[3]
        yw, ywd = x[_IW], x[_IWV]
        s, c = math.sin(th), math.cos(th)
        ell = Y + self.L * s - yw
        elld = Yd + self.L * c * thd - ywd
        F = self.k * (SPRING_FREE_LENGTH - ell) - self.D * elld
        P = self.K_w * (TRACK_FREE_LENGTH - (yw - a)) + self.D_w * (ad - ywd)
        return F, P

    def rhs(self, x: np.ndarray, a: np.ndarray, ad: np.ndarray, g_eff: float | None = None
            ) -> np.ndarray:
        """Time derivative of the absolute state (the equations of the module docstring)."""
        g_e = self.g_eff if g_eff is None else g_eff
        F, P = self.forces(x, a, ad)
        dx = np.empty(14)
        dx[0::2] = x[1::2]
        dx[1] = F.sum() / self.M_o - g_e
        dx[3] = float(F @ self.L) * math.cos(x[2]) / self.J_o
        dx[_IWV] = (P - F) / self.M_w - g_e
        return dx

    # -- static equilibrium ------------------------------------------------------------------
    def static_state(self) -> np.ndarray:
        """Absolute state (14,) at rest on a flat road (``a = 0``) under the *true* weight.

        Solved from the nonlinear force balance (``fsolve``, tolerance 1e-14), started from the
        free geometry; it does not use the linear model.  For the ``'double'`` variant this is
        still the true equilibrium (where the real vehicle sits), not the variant's own.
        """
        if self._static is None:
            zero = np.zeros(N_STATIONS)

            def f(q):
                x = np.zeros(14)
                x[0], x[2], x[_IW] = q[0], q[1], q[2:]
                d = self.rhs(x, zero, zero, g_eff=self.g)
                return np.concatenate([[d[1] * self.M_o, d[3] * self.J_o], d[_IWV] * self.M_w])

            q0 = np.concatenate([[SPRING_FREE_LENGTH + TRACK_FREE_LENGTH, 0.0],
                                 np.full(N_STATIONS, TRACK_FREE_LENGTH)])
            q, info, ier, msg = fsolve(f, q0, xtol=1e-14, full_output=True)
            if ier != 1 and np.abs(f(q)).max() > 1e-6:
                raise RuntimeError(f"static equilibrium not found: {msg}")
            x = np.zeros(14)
            x[0], x[2], x[_IW] = q[0], q[1], q[2:]
            self._static = x
        return self._static.copy()

    def outputs(self, x: np.ndarray, a: np.ndarray, ad: np.ndarray) -> np.ndarray:
        """All :data:`trackmodel.model.OUTPUT_NAMES` at absolute states.

        ``x`` (14,) or (n, 14); ``a``, ``ad`` (5,) or (n, 5).  Returns (36,) or (n, 36).
        """
        X = np.atleast_2d(x)
        A_ = np.atleast_2d(a)
        AD = np.atleast_2d(ad)
        xs = self.static_state()
        Fs, Ps = self.forces(xs, np.zeros(N_STATIONS), np.zeros(N_STATIONS))
        th = X[:, 2:3]
        s, c = np.sin(th), np.cos(th)
        yw, ywd = X[:, _IW], X[:, _IWV]
        ell = X[:, 0:1] + self.L * s - yw
        elld = X[:, 1:2] + self.L * c * X[:, 3:4] - ywd
        F = self.k * (SPRING_FREE_LENGTH - ell) - self.D * elld
        P = self.K_w * (TRACK_FREE_LENGTH - (yw - A_)) + self.D_w * (AD - ywd)
        acc = F.sum(axis=1) / self.M_o - self.g_eff
        pacc = (F @ self.L) * c[:, 0] / self.J_o
        ell_s = xs[0] + self.L * math.sin(xs[2]) - xs[_IW]
        out = np.concatenate([
            np.stack([X[:, 0] - xs[0], X[:, 1], acc, X[:, 2] - xs[2], X[:, 3], pacc], axis=1),
            yw - xs[_IW],
            ywd,
            ell_s - ell,          # deflection from static, compression positive
            P - Ps,
            P,
        ], axis=1)
        return out[0] if np.ndim(x) == 1 else out


# -- inputs as smooth pieces ------------------------------------------------------------------
class _PiecewiseInputs:
    """Station inputs as pieces on which the right-hand side is smooth.

    ``pieces`` is a list of ``(t_start, t_end)``; ``jumps[k]`` the height jump (5,) at the start of
    piece ``k``; ``value(t, k)`` gives heights and rates (5,) inside piece ``k``.
    """

    def __init__(self, t_end: float, inputs: StationInputs | None = None,
                 road: RoadProfile | None = None, speed_mps: float | None = None,
                 L: Sequence[float] | None = None, t0: float = 0.0):
        self.include_rate = True
        self.spline = None
        if road is not None and road.meta.get("spline") is not None:
            cs = road.meta["spline"]
            self.spline, self.dspline = cs, cs.derivative()
            self.x_lo, self.x_hi = float(road.x[0]), float(road.x[-1])
            self.z_lo, self.z_hi = float(road.z[0]), float(road.z[-1])
            self.V = float(speed_mps)
            self.lag = float(L[0]) - np.asarray(L, float)     # metres behind station 1
            self.t0 = t0
            knots = np.concatenate([t0 + (self.x_lo + self.lag) / self.V,
                                    t0 + (self.x_hi + self.lag) / self.V])
            self.jump_at = {}
        else:
            if inputs is None:
                inputs = road.at_speed(speed_mps, L, t0)
            self.inputs = inputs
            self.include_rate = inputs.include_rate
            knots = inputs.corner_times()
        knots = np.unique(knots[(knots > 0.0) & (knots < t_end)])
        edges = np.concatenate([[0.0], knots, [t_end]])
        self.pieces = list(zip(edges[:-1], edges[1:]))
        self.starts = edges[:-1]
        if self.spline is None:
            # values just after each piece start (right-continuous) and the slope on the piece
            mid = 0.5 * (edges[:-1] + edges[1:])
            a_mid, sl = self.inputs.values(mid)
            self._a0 = a_mid - sl * (mid - edges[:-1])[None, :]
            self._sl = sl
            # height jumps at piece starts (including t = 0)
            left = np.array([self._left_value(tc) for tc in edges[:-1]]).T
            self.jumps = (self._a0 - left).T
            self.jumps[np.abs(self.jumps) < 1e-15] = 0.0
        else:
            self.jumps = np.zeros((len(self.pieces), N_STATIONS))

    def _left_value(self, tc: float) -> np.ndarray:
        out = np.empty(N_STATIONS)
        for i in range(N_STATIONS):
            tk, zk = self.inputs.t[i], self.inputs.z[i]
            j = np.searchsorted(tk, tc, side="left")   # first knot >= tc
            if j == 0:
                out[i] = zk[0]
            elif j >= tk.size:
                out[i] = zk[-1]
            else:
                t1, t2 = tk[j - 1], tk[j]
                out[i] = zk[j - 1] + (zk[j] - zk[j - 1]) * (tc - t1) / (t2 - t1) if t2 > t1 \
                    else zk[j - 1]
        return out

    def value(self, t, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Heights and rates at time ``t`` (scalar: (5,); array (n,): (5, n)) in piece ``k``."""
        if np.ndim(t) == 1:
            t = np.asarray(t, float)[None, :]
            a, ad = self._value(t, k, col=True)
            return a, ad
        return self._value(t, k, col=False)

    def _value(self, t, k: int, col: bool):
        if self.spline is not None:
            lag = self.lag[:, None] if col else self.lag
            x = self.V * (t - self.t0) - lag
            inside = (x >= self.x_lo) & (x <= self.x_hi)
            xc = np.clip(x, self.x_lo, self.x_hi)
            a = np.where(inside, self.spline(xc), np.where(x < self.x_lo, self.z_lo, self.z_hi))
            ad = np.where(inside, self.V * self.dspline(xc), 0.0)
            return a, ad
        sl = self._sl[:, k]
        a0 = self._a0[:, k]
        if col:
            sl, a0 = sl[:, None], a0[:, None]
        return a0 + sl * (t - self.starts[k]), sl * self.include_rate + 0.0 * t


# -- simulation -------------------------------------------------------------------------------
@dataclass
class AmcpResponse(OutputTable):
    """Result of :func:`simulate_amcp`, shaped like :class:`trackmodel.timeresp.Response` for one
    case: ``t`` (n_t,) [s], ``y`` (1, n_t, n_outputs) named by ``output_names``."""

    t: np.ndarray
    y: np.ndarray
    output_names: tuple[str, ...]
    speed_mps: np.ndarray
    params: list
    gravity: str
    method: str = "amcp"
    _model: AmcpModel | None = field(default=None, repr=False)
    _segments: list = field(default_factory=list, repr=False)
    _plan: _PiecewiseInputs | None = field(default=None, repr=False)

    @property
    def n_cases(self) -> int:
        return 1

    def value_at(self, name: str, tq: np.ndarray) -> np.ndarray:
        """Output ``name`` at arbitrary times ``tq`` [s] from the solver's dense output."""
        k = OUTPUT_NAMES.index(name)
        tq = np.atleast_1d(np.asarray(tq, float))
        starts = np.array([s[0] for s in self._segments])
        seg = np.clip(np.searchsorted(starts, tq, side="right") - 1, 0, len(starts) - 1)
        out = np.empty(tq.size)
        for m in np.unique(seg):
            idx = np.nonzero(seg == m)[0]
            t_a, t_b, sol, piece = self._segments[m]
            tt = np.clip(tq[idx], t_a, t_b)
            a, ad = self._plan.value(tt, piece)
            out[idx] = self._model.outputs(sol(tt).T, a.T, ad.T)[:, k]
        return out

    def extrema(self, name: str = "y_o_ddot") -> dict[str, np.ndarray]:
        """Minimum and maximum of an output with their times, refined between grid points on
        the dense output (two zooms of 41 points around the best grid sample)."""
        yk = self[name][0]
        out = {}
        dt = float(self.t[1] - self.t[0])
        for sign, label in ((1.0, "max"), (-1.0, "min")):
            j = int(np.argmax(sign * yk))
            best_t, best_v = float(self.t[j]), float(sign * yk[j])
            lo, hi = max(self.t[0], best_t - dt), min(self.t[-1], best_t + dt)
            for _ in range(2):
                tq = np.linspace(lo, hi, 41)
                v = sign * self.value_at(name, tq)
                i = int(np.argmax(v))
                if v[i] > best_v:
                    best_v, best_t = float(v[i]), float(tq[i])
                w = (hi - lo) / 40
                lo, hi = max(self.t[0], best_t - w), min(self.t[-1], best_t + w)
            out[label] = np.array([sign * best_v])
            out["t_" + label] = np.array([best_t])
        return out


def simulate_amcp(p: "VehicleParams | str | None" = None,
                  road: "RoadProfile | StationInputs | None" = None,
                  speed_mps: float | None = None, *, t_end: float = 6.0, dt: float = 1e-3,
                  gravity: str = "correct", x0_rel: np.ndarray | None = None, t0: float = 0.0,
                  rtol: float = 1e-10, atol: float = 1e-12,
                  outputs: Sequence[str] | None = None) -> AmcpResponse:
    """Simulate the AMCP-style model from the (true) static equilibrium.

    Parameters
    ----------
    p : VehicleParams, name, or None
        Parameter set (see :func:`trackmodel.params.load_params`; SI units); ``None`` for the
        reference set.
    road : RoadProfile, StationInputs or None
        A road height over distance [m] (needs ``speed_mps``), road heights [m] and rates
        [m/s] under the stations over time, or ``None`` for the free response from ``x0_rel``.
    speed_mps : float
        Speed [m/s], finite and > 0, for a road profile (ignored otherwise).
    t_end, dt : float
        Simulated time and output step [s] (defaults 6 s and 1 ms).
    gravity : {'correct', 'double'}
        Effective gravity ``g`` or ``2 g`` (module docstring; see :data:`GRAVITY_VARIANTS`).
    x0_rel : array (14,), optional
        Initial offset from the static equilibrium in the order of the article's eq. (4)
        ([m, m/s, rad, rad/s, m, m/s...]), e.g. the hull lifted 0.1 m.
    t0 : float
        Time at which station 1 reaches ``x = 0`` of the road [s].
    rtol, atol : float
        Relative [-] and absolute (in the state's units) tolerances of ``solve_ivp`` (DOP853).
    outputs : sequence of str, optional
        Subset of :data:`trackmodel.model.OUTPUT_NAMES` (default all).

    Returns
    -------
    AmcpResponse
    """
    model = AmcpModel(p, gravity)
    pp = model.p
    if isinstance(road, RoadProfile):
        if speed_mps is None or not (math.isfinite(speed_mps) and speed_mps > 0):
            raise field_error("speed", speed_mps, "finite and > 0", unit="m/s", error=InputError)
        plan = _PiecewiseInputs(t_end, road=road, speed_mps=speed_mps, L=pp.L, t0=t0)
    elif isinstance(road, StationInputs):
        plan = _PiecewiseInputs(t_end, inputs=road)
    elif road is None:
        flat = StationInputs(tuple(np.array([0.0]) for _ in range(N_STATIONS)),
                             tuple(np.array([0.0]) for _ in range(N_STATIONS)), name="none")
        plan = _PiecewiseInputs(t_end, inputs=flat)
    else:
        raise InputError(f"road: expected a RoadProfile, StationInputs or None, got {type(road)}")
    n_t = int(round(t_end / dt)) + 1
    t = dt * np.arange(n_t)
    x = model.static_state()
    if x0_rel is not None:
        x = x + np.asarray(x0_rel, float)
    names = OUTPUT_NAMES if outputs is None else tuple(outputs)
    cols = [OUTPUT_NAMES.index(n) for n in names]
    Y = np.empty((n_t, len(OUTPUT_NAMES)))
    segments = []
    for k, (ta, tb) in enumerate(plan.pieces):
        jump = plan.jumps[k]
        if np.any(jump):   # height jump: wheel velocity jump from the rate impulse
            x = x.copy()
            x[_IWV] += plan.include_rate * model.D_w * jump / model.M_w

        def fun(tt, xx, k=k):
            a, ad = plan.value(tt, k)
            return model.rhs(xx, a, ad)

        sel = np.nonzero((t >= ta) & ((t < tb) | ((k == len(plan.pieces) - 1) & (t <= tb))))[0]
        sol = solve_ivp(fun, (ta, tb), x, method="DOP853", rtol=rtol, atol=atol,
                        dense_output=True)
        if not sol.success:
            raise RuntimeError(f"solve_ivp failed on [{ta}, {tb}]: {sol.message}")
        if sel.size:
            a, ad = plan.value(t[sel], k)
            Y[sel] = model.outputs(sol.sol(t[sel]).T, np.atleast_2d(a.T), np.atleast_2d(ad.T))
        segments.append((ta, tb, sol.sol, k))
        x = sol.y[:, -1]
    v = np.array([np.nan if speed_mps is None else float(speed_mps)])
    return AmcpResponse(t=t, y=Y[None, :, cols], output_names=names, speed_mps=v, params=[pp],
                        gravity=gravity, _model=model, _segments=segments, _plan=plan)


# -- command-line entry point -------------------------------------------------------------------
def run_case(kind: str, speed_kmh: float | None = None,
             params: "VehicleParams | str | Path | None" = None, *,
             terrain: "str | Path | RoadProfile | None" = None, hill_kw: dict | None = None,
             t_end: float | None = None, dt: float = 1e-3, gravity: str = "correct",
             settling_band: float | None = None, step_height: float = 1.0):
    """Run one study case with the AMCP-style model (``trackmodel run ... --model amcp``).

    The arguments of :func:`trackmodel.pipeline.run_case` less ``method`` and ``x0``, plus
    ``gravity``, and the same ``metrics`` keys
    (``hull_accel_min``/``max`` [m/s^2, up positive], their times [s], ``hull_accel_peak_g``,
    ``settling_time`` [s], ...), plus ``model = 'amcp'`` and ``gravity``.  ``method`` is
    ``'amcp-dop853'``.

    Parameters
    ----------
    kind : {'step', 'initial', 'hill', 'terrain'}
        Unit step under all stations, free response from the hull lifted 0.1 m, the
        Belgian-block hill, or irregular terrain.
    speed_kmh : float, optional
        Vehicle speed [km/h], required for ``hill`` and ``terrain`` (0 < speed <= 150).
    params : VehicleParams, shipped set name, file path or None
        Parameter set (SI units); ``None`` for the reference set.
    terrain : str, path, RoadProfile or None
        For ``kind='terrain'``: the shipped profile (``None``), a CSV path of heights [m] over
        distance [m], or a road profile (see :func:`trackmodel.pipeline.make_road`).
    hill_kw : dict, optional
        For ``kind='hill'``: keyword arguments of :func:`trackmodel.inputs.hill` (heights and
        lengths [m], angles [deg]).
    t_end : float, optional
        Simulated time [s] (default: long enough for the road to pass every station and settle,
        :func:`trackmodel.timeresp.default_t_end`; 6 s for ``step`` and ``initial``).
    dt : float
        Output step [s] (default 1 ms).
    gravity : {'correct', 'double'}
        See :data:`GRAVITY_VARIANTS`.
    settling_band : float, optional
        Relative band [-] of :func:`trackmodel.metrics.settling_time` (default
        :data:`trackmodel.metrics.SETTLING_BAND`, 5 %).
    step_height : float
        Height of the step for ``kind='step'`` [m] (default 1 m, the unit step).

    Returns
    -------
    trackmodel.pipeline.CaseResult
        With an :class:`AmcpResponse` as ``response``; ``frame()`` gives the time series.
    """
    band = SETTLING_BAND if settling_band is None else settling_band
    p, v, road = prepare_case(kind, speed_kmh, params, terrain=terrain, hill_kw=hill_kw)
    if road is not None:
        te = default_t_end(road, np.array([v / 3.6]), p.L) if t_end is None else t_end
        resp = simulate_amcp(p, road, v / 3.6, t_end=te, dt=dt, gravity=gravity)
    else:
        te = 6.0 if t_end is None else t_end
        if kind == "step":
            resp = simulate_amcp(p, step_input(step_height), t_end=te, dt=dt, gravity=gravity)
        else:
            resp = simulate_amcp(p, None, t_end=te, dt=dt, gravity=gravity,
                                 x0_rel=initial_state())
    metrics = case_metrics(kind, v, p, resp, "amcp-dop853", band)
    metrics.update(model="amcp", gravity=gravity)
    return CaseResult(kind, v, p, resp, metrics, road)


# -- comparison with TOSAN ------------------------------------------------------------------------
def compare_models(p: "VehicleParams | str | None" = None, speeds_kmh: Sequence[float] = (10, 25),
                   road: RoadProfile | None = None, t_end: float = 6.0, dt: float = 1e-3,
                   gravity_variants: Sequence[str] = GRAVITY_VARIANTS,
                   outputs: Sequence[str] = SIX_OUTPUTS, return_responses: bool = False):
    """Extrema of the six hull outputs: TOSAN (exact linear solver) against the AMCP model.

    With ``return_responses=True`` also returns the TOSAN :class:`~trackmodel.timeresp.Response`
    (one case per speed) and a dict ``{(speed_kmh, gravity): AmcpResponse}``.

    Parameters
    ----------
    p : VehicleParams, name, or None
        Parameter set (see :func:`trackmodel.params.load_params`; SI units); ``None`` for the
        reference set.
    speeds_kmh : sequence of float
        Speeds [km/h], > 0 (default 10 and 25 km/h).
    road : RoadProfile, optional
        Road height over distance [m] (default the article's hill, :func:`trackmodel.inputs.hill`).
    t_end, dt : float
        Simulated time and output step [s] (defaults 6 s and 1 ms).
    gravity_variants : sequence of {'correct', 'double'}
        AMCP gravity variants to run (default both, :data:`GRAVITY_VARIANTS`).
    outputs : sequence of str
        Output names of :data:`trackmodel.model.OUTPUT_NAMES` (default :data:`SIX_OUTPUTS`).
    return_responses : bool
        Also return the responses (default False).

    Returns
    -------
    pandas.DataFrame
        One row per (speed, output, gravity variant): ``speed_kmh`` [km/h], ``tosan_min``,
        ``tosan_max``, ``amcp_min``, ``amcp_max`` [unit of the output], ``d_min_pct``,
        ``d_max_pct`` (AMCP relative to TOSAN, %), ``max_abs_diff_over_peak`` (largest
        ``|AMCP - TOSAN|`` on the grid over TOSAN's peak ``|y|``) [-].  With
        ``return_responses=True`` a tuple ``(table, Response, dict)``.
    """
    p = load_params(p)
    road = hill() if road is None else road
    V = np.asarray(speeds_kmh, float) / 3.6
    tos = simulate(p, road, V, t_end=t_end, dt=dt, outputs=list(outputs))
    rows = []
    resp = {}
    for c, v in enumerate(V):
        for gv in gravity_variants:
            am = simulate_amcp(p, road, v, t_end=t_end, dt=dt, gravity=gv, outputs=outputs)
            resp[(float(speeds_kmh[c]), gv)] = am
            for name in outputs:
                et = tos.extrema(name)
                ea = am.extrema(name)
                yt, ya = tos[name][c], am[name][0]
                tmin, tmax = float(et["min"][c]), float(et["max"][c])
                amin, amax = float(ea["min"][0]), float(ea["max"][0])
                rows.append({"speed_kmh": v * 3.6, "output": name, "gravity": gv,
                             "tosan_min": tmin, "tosan_max": tmax, "amcp_min": amin,
                             "amcp_max": amax, "d_min_pct": 100 * (amin / tmin - 1),
                             "d_max_pct": 100 * (amax / tmax - 1),
                             "max_abs_diff_over_peak":
                                 float(np.abs(ya - yt).max() / np.abs(yt).max())})
    df = pd.DataFrame(rows)
    return (df, tos, resp) if return_responses else df


def table3_rebuild(p: "VehicleParams | str | None" = None,
                   speeds_kmh: Sequence[float] | None = None, road: RoadProfile | None = None,
                   t_end: float = 6.0, dt: float = 1e-3):
    """Table 3 rebuilt: hull acceleration min/max of TOSAN and of the corrected AMCP model and
    their percentage differences, beside the article's printed values.

    ``speeds_kmh`` default: 5 and 15 mph (8.05 and 24.14 km/h).  Differences are
    ``100 |AMCP - TOSAN| / |TOSAN|``; the article's are taken from
    :func:`trackmodel.article.tables.table3_differences` (computed from its own printed extrema, which
    is how its scrambled difference columns are resolved).

    Parameters
    ----------
    p : VehicleParams, name, or None
        Parameter set (see :func:`trackmodel.params.load_params`; SI units); ``None`` for the
        reference set.
    speeds_kmh : sequence of float, optional
        Speeds [km/h], > 0 (default the article's 5 and 15 mph).  Article values are attached
        to the first two speeds only.
    road : RoadProfile, optional
        Road height over distance [m] (default the article's hill).
    t_end, dt : float
        Simulated time and output step [s] (defaults 6 s and 1 ms).

    Returns
    -------
    pandas.DataFrame
        One row per (speed, Min|Max): ``speed_kmh`` [km/h], ``extremum``, ``tosan_mps2``,
        ``amcp_mps2`` [m/s^2], ``diff_pct`` [%], and for the article's two speeds
        ``article_tosan_mps2``, ``article_amcp_mps2`` [m/s^2] and ``article_diff_pct`` [%].
    """
    if speeds_kmh is None:
        speeds_kmh = (5 * MPH, 15 * MPH)
    df = compare_models(p, speeds_kmh, road, t_end, dt, gravity_variants=("correct",),
                        outputs=("y_o_ddot",))
    art = table3_differences()
    rows = []
    for j, (_, r) in enumerate(df.iterrows()):
        mph_label = ("5 Mph", "15 Mph")[j] if j < 2 else None
        for lab in ("Min", "Max"):
            t_ = r["tosan_min"] if lab == "Min" else r["tosan_max"]
            a_ = r["amcp_min"] if lab == "Min" else r["amcp_max"]
            row = {"speed_kmh": r["speed_kmh"], "extremum": lab, "tosan_mps2": t_,
                   "amcp_mps2": a_, "diff_pct": 100 * abs(a_ - t_) / abs(t_)}
            if mph_label is not None:
                jj = ("5 Mph", "15 Mph").index(mph_label)
                row.update(
                    article_tosan_mps2=(TABLE3.tosan_min if lab == "Min" else TABLE3.tosan_max)[jj],
                    article_amcp_mps2=(TABLE3.amcp_min if lab == "Min" else TABLE3.amcp_max)[jj],
                    article_diff_pct=art[(lab, mph_label)])
            rows.append(row)
    return pd.DataFrame(rows)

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
* **Rebound stop.**  It adds :math:`k_{r,i}(d_i + s_{r,i})` where :math:`d_i < -s_{r,i}`
  (``rebound_travel`` :math:`s_r`, ``rebound_stiffness`` :math:`k_r`; none if absent): the
  wheel's extension below its static position is limited.
* **Damper force limit.**  The damper force is :math:`f(v) = D_i v` for
  :math:`|v| \le v_k` and :math:`\operatorname{sign}(v)\,(D_i v_k + r D_i(|v| - v_k))` beyond,
  with :math:`v = \dot d_i` (``damper_knee_velocity`` :math:`v_k`, ``damper_blowoff_ratio``
  :math:`r`; none if absent): the knee of a damper's blow-off valve.  Written as two switched
  terms, :math:`(r - 1) D_i (v - v_k)` where :math:`v > v_k` and :math:`(r - 1) D_i (v + v_k)`
  where :math:`v < -v_k`.

The equations of motion are those of :mod:`trackmodel.model` with these forces:
:math:`M_o\ddot y_o = \sum F_i`, :math:`J_o\ddot\theta = \sum L_i F_i`,
:math:`M_{wi}\ddot y_{wi} = (T_i - F_{s,i}) - F_i`, with :math:`F_i = k_i d_i + D_i\dot d_i`
plus the stop and damper-limit terms that are engaged.

Exact solution
--------------
A *mode* is one combination of the switched states: bit ``b`` of an integer, station
``b % 5 + 1``, kind ``b // 5`` of :data:`SWITCH_KINDS` (the track contact, the bump stop, the
rebound stop, the damper limit in jounce and in rebound).  Each stop and limit term is linear
in the state plus a constant, so each mode is linear.
Within a mode the model is LTI, :math:`\dot x = A_m x + G_m w`, with the road vector
:math:`w = [a_1..a_5, \dot a_1..\dot a_5, 1]` affine in time between the corners of the road
(:math:`\dot w = N w`).  So the state is propagated exactly:

* over an output step ``dt`` by the cached blocks of :math:`\exp([[A_m, G_m],[0, N]]\,dt)`
  (:func:`trackmodel.modal.step_matrices`, Van Loan's augmented matrix), batched over the cases
  that share a mode and have no road corner inside the step;
* inside a step (to a corner, to a switching instant, or to evaluate a switching function) by
  the cached modal basis of :math:`A_m` (:func:`trackmodel.contact_modes.mode_basis`),
  :math:`q(\tau) = e^{\Lambda\tau}q_0 + \tau\varphi_1(\Lambda\tau)g_0
  + \tau^2\varphi_2(\Lambda\tau)g_1` (:func:`trackmodel.modal.phi012`), or, for a defective
  :math:`A_m` (one wheel or none on the ground: a rigid-body mode), the same formula on a basis
  that completes the eigenvectors with the Jordan chains of the rigid-body modes
  (:func:`trackmodel.modal.decompose` with ``jordan=True``); a mode whose basis fails the one
  accuracy test there stops the run with a one-line error.

The switching functions are, per station,
:math:`\sigma_i = \min(c_i, c_i + (D_{w,i}/K_{w,i})\dot c_i)` [m] (contact iff > 0),
:math:`d_i - d_{b,i}` and :math:`-d_i - s_{r,i}` [m] (a stop engaged iff > 0), and
:math:`\dot d_i - v_k`, :math:`-\dot d_i - v_k` [m/s] (the damper beyond its knee iff > 0); only
those of the stops and limits the set defines are checked.  At the end of each step they are
checked against the mode; where one disagrees, its root inside the step is found by Brent's
method on the exact within-step solution (``xtol`` 1e-15 s), the state is propagated to the
earliest root, the mode switches and the step continues.  The root is that of
:math:`\sigma = \mp\epsilon/2` with :math:`\epsilon` = :data:`SIGMA_TOL` = 1e-13 m
(:data:`SIGMA_TOL_VELOCITY` = 1e-10 m/s for a damper limit; so that a switch just made is not
found again), which places each instant within about :math:`\epsilon/|\dot\sigma|` of the
exact root, i.e. to round-off.  At a road corner the rate
input jumps, so the contact function of a station can jump; the mode is re-checked there.

The time loop is written once, compiled with numba (:mod:`trackmodel._contact_kernel`, case
by case).  The per-mode tables (:mod:`trackmodel.contact_modes`) are built for the modes a run
meets, once per parameter set and output step, with BLAS limited to one thread.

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

from ._tools import check_number, field_error, pwl_eval, rule_error
from .inputs import InputError, RoadProfile, wheel_path
from .contact_modes import ALL_ON, NS, NX, SIGMA_TOL, SWITCH_KINDS, _base, _limits, _mode_bits, \
    _sigma_data, _tables, mode_matrices
from .model import OUTPUT_NAMES
from .params import VehicleParams, load_params
from .reporting import pct_diff
from .timeresp import OutputTable, SolverError, default_t_end

__all__ = ["CONTACT_MODELS", "EXTRA_OUTPUTS", "ALL_OUTPUTS", "SIGMA_TOL", "ContactResponse",
           "simulate_contact", "contact_metrics", "mode_matrices", "ALL_ON", "SWITCH_KINDS",
           "sweep",
           "compare_phrase", "model_of",
           "MODEL_TEXT"]

CONTACT_MODELS = ("linear", "unilateral")
"""``linear``: the article's model (:func:`trackmodel.solver.simulate`); ``unilateral``: this
one."""
MODEL_TEXT = {"linear": "the article's linear model (every wheel held on the ground)",
              "unilateral": "the contact model (wheels may leave the ground, bump stops act)"}
"""How the book names each model of :data:`CONTACT_MODELS`."""
_ST = range(1, NS + 1)
EXTRA_OUTPUTS: tuple[str, ...] = (tuple(f"a_{i}" for i in _ST) + tuple(f"c_{i}" for i in _ST)
                                  + tuple(f"F_bump_{i}" for i in _ST)
                                  + tuple(f"F_rebound_{i}" for i in _ST)
                                  + tuple(f"F_damper_{i}" for i in _ST)
                                  + tuple(f"in_contact_{i}" for i in _ST))
"""Road height under station i [m], track compression c_i [m], bump-stop and rebound-stop
forces [N] (on the hull, up positive), the damper's force with its limit [N] (on the hull, up
positive in compression) and contact state (1 on the ground, 0 off) of each station."""
ALL_OUTPUTS = OUTPUT_NAMES + EXTRA_OUTPUTS


# -- the time loop ----------------------------------------------------------------------------
@functools.lru_cache(maxsize=256)
def _chattering() -> SolverError:
    """The error of a contact problem that switches without end within one output step."""
    return rule_error("contact", "more than 10000 switches within one output step (chattering)",
                      "a well-posed contact problem", error=SolverError)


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

    def kernel_road(self) -> tuple:
        """``(x, z, slopes, offsets)`` as :mod:`trackmodel._contact_kernel` reads the road."""
        return (self.road.x, self.road.z, self._m, self.off)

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


# -- response --------------------------------------------------------------------------------
@dataclass
class ContactResponse(OutputTable):
    """Response of the contact model, batched over cases (speeds).

    Attributes
    ----------
    t : (n_t,) time [s];  y : (n_cases, n_t, n_outputs) outputs named in ``output_names``.
    params : VehicleParams;  speed_mps : (n_cases,) [m/s];  road : RoadProfile.
    switches : list of arrays (one per case), rows ``(t [s], station 1-5, kind, new_state)``,
        kind the index of :data:`SWITCH_KINDS` (0 track contact, 1 bump stop, 2 rebound stop,
        3 and 4 the damper limit in jounce and in rebound); new_state 1 = on the ground / stop
        or limit engaged.
    mode : (n_cases, n_t) int mode at each grid point (:func:`mode_matrices`).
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

    def _engagements(self, kinds: tuple[int, ...]) -> np.ndarray:
        out = np.zeros((self.n_cases, NS), int)
        for c, sw in enumerate(self.switches):
            if sw.size:
                m = np.isin(sw[:, 2], kinds) & (sw[:, 3] == 1)
                np.add.at(out[c], sw[m, 1].astype(int) - 1, 1)
        return out

    @property
    def bump_stop_hits(self) -> np.ndarray:
        """(n_cases, 5) number of times each bump stop engaged."""
        return self._engagements((1,))

    @property
    def rebound_stop_hits(self) -> np.ndarray:
        """(n_cases, 5) number of times each rebound stop engaged."""
        return self._engagements((2,))

    @property
    def damper_limit_hits(self) -> np.ndarray:
        """(n_cases, 5) number of times each damper passed its knee (jounce or rebound)."""
        return self._engagements((3, 4))

    def switch_table(self, case: int = 0):
        """Every switch of one case as a :class:`pandas.DataFrame`, in time order.

        Parameters
        ----------
        case : int
            Case index (0-based).

        Returns
        -------
        pandas.DataFrame
            ``t_s`` the switching instant [s], ``station`` (1-5), ``kind`` (a name of
            :data:`SWITCH_KINDS`), ``event`` (``'lands'``, ``'leaves the ground'``,
            ``'engages'``, ``'releases'``) and ``road_position_m`` the distance of that
            station from the road's start at that instant [m] (``V t - (L_1 - L_i)``).
        """
        sw = self.switches[case]
        kind = sw[:, 2].astype(int)
        contact = kind == 0
        on = sw[:, 3] == 1
        df = pd.DataFrame({"t_s": sw[:, 0], "station": sw[:, 1].astype(int),
                           "kind": np.asarray(SWITCH_KINDS, dtype=object)[kind],
                           "event": np.where(contact,
                                             np.where(on, "lands", "leaves the ground"),
                                             np.where(on, "engages", "releases"))})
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
        X, M = states(np.array([tt]))[:2]
        return float(out(X, M)[0])

    taus = np.linspace(t[j - 1], t[j + 1], 2 * n_pts - 1)
    vals = out(*states(taus)[:2])
    i = int(np.argmax(sign * vals))
    lo, hi = taus[max(i - 1, 0)], taus[min(i + 1, taus.size - 1)]
    r = minimize_scalar(lambda tt: -sign * val(tt), bounds=(lo, hi), method="bounded",
                        options={"xatol": 1e-12})
    if -r.fun > sign * vals[i]:
        return sign * -r.fun, float(r.x)
    return vals[i], taus[i]


def _suspension_forces(p: VehicleParams, X: np.ndarray, mode: np.ndarray):
    """Suspension forces per station [N] (..., 5) from states X (..., 14) and modes (...):
    the total ``F_i`` (on the hull, up positive), and its bump-stop, rebound-stop and damper
    parts (the damper's with its limit)."""
    L = np.asarray(p.L)
    d = X[..., 4::2] - X[..., :1] - L * X[..., 2:3]
    dd = X[..., 5::2] - X[..., 1:2] - L * X[..., 3:4]
    LV, LS, LT, LC, ACT = _limits(p)
    zero = np.zeros_like(d)
    part = {}
    for kind in range(1, len(SWITCH_KINDS)):
        sl = slice(kind * NS, (kind + 1) * NS)
        if not LC[sl].any():             # the set does not define this kind
            part[kind] = zero
            continue
        u = dd if LV[sl].any() else d
        part[kind] = _mode_bits(mode, kind) * LC[sl] * (u - LS[sl] * LT[sl])
    Fd = np.asarray(p.D) * dd + part[3] + part[4]
    F = np.asarray(p.k) * d + Fd + part[1] + part[2]
    return F, part[1], part[2], Fd


def _state_output(p: VehicleParams, name: str):
    """``(X (k, 14), modes (k,)) -> (k,)``: one output of :data:`_STATE_OUTPUTS`."""
    col = {"y_o": 0, "y_o_dot": 1, "theta": 2, "theta_dot": 3}
    if name in col:
        return lambda X, M: X[:, col[name]]
    w, div = (np.ones(NS), p.M_o) if name == "y_o_ddot" else (np.asarray(p.L), p.J_o)

    def f(X, M):
        return (_suspension_forces(p, X, M)[0] * w).sum(-1) / div
    return f


def _advance_many_fn(p, roads, c, x0, m0, ta, dt):
    """``taus -> (X, modes)``: case ``c`` advanced exactly from ``(x0, m0)`` at ``ta`` to each
    time of ``taus`` (the compiled kernel's :func:`~trackmodel._contact_kernel.advance`)."""
    from ._contact_kernel import CHATTER, NEED_LOG
    kern = _contact_kernel()
    tab = _tables(p, float(dt))
    fixed = (roads.knots[c], float(roads.V[c]), roads.kernel_road(), _sigma_data(p))
    logs = [np.zeros(64), np.zeros(64, np.int64), np.zeros(64, np.int64)]
    x0 = np.array(x0, float)

    def fast(taus):
        taus = np.asarray(taus, float)
        X = np.empty((taus.size, NX))
        M = np.empty(taus.size, np.int64)
        nl = np.zeros(1, np.int64)
        while True:
            i, st = kern["advance_many"](x0, int(m0), float(ta), taus, X, M, *fixed,
                                         tab.args(), *logs, nl)
            if st == 0:
                return X, M, logs, nl
            if st == NEED_LOG:
                size = 4 * logs[0].size
                logs[:] = [np.zeros(size), np.zeros(size, np.int64), np.zeros(size, np.int64)]
            elif st == CHATTER:
                raise _chattering()
            else:
                tab.fill(int(st) - 1)
    return fast


def _outputs(p: VehicleParams, X: np.ndarray, a: np.ndarray, s: np.ndarray, mode: np.ndarray,
             names: Sequence[str]) -> np.ndarray:
    """Outputs (..., n_names) from states X (..., 14), road a, s (..., 5) and modes (...)."""
    M, C, K, E, Fs = _base(p)
    yo, yod, th, thd = X[..., 0], X[..., 1], X[..., 2], X[..., 3]
    yw, ywd = X[..., 4::2], X[..., 5::2]
    L = np.asarray(p.L)
    d = yw - yo[..., None] - L * th[..., None]
    on = _mode_bits(mode).astype(float)
    F, Fb, Fr, Fd = _suspension_forces(p, X, mode)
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
        out[f"F_rebound_{i + 1}"] = Fr[..., i]
        out[f"F_damper_{i + 1}"] = Fd[..., i]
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
        Simulated time [s]; default :func:`trackmodel.timeresp.default_t_end` for the slowest.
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
    # resolve the initial mode (e.g. a road that starts above zero): the switches at t = 0
    for c in range(n):
        start = _advance_many_fn(p, roads, c, X[c], ALL_ON, 0.0, dt)
        Xc, Mc, lg, nl = start(np.zeros(1))
        X[c], mode[c] = Xc[0], Mc[0]
        k = int(nl[0])
        logs[c].extend(zip(lg[0][:k].tolist(), lg[1][:k].tolist(), lg[2][:k].tolist()))
    Xg[:, 0], Mg[:, 0] = X, mode
    _run(p, roads, t, dt, Xg, Mg, Ag, Sg, corner, logs, progress)
    Y = _outputs(p, Xg, Ag, Sg, Mg, names)
    sw = []
    for lg in logs:
        arr = np.array([(tt, b % NS + 1, b // NS, new) for tt, b, new in lg], float)
        sw.append(arr.reshape(-1, 4))
    return ContactResponse(t=t, y=Y, output_names=names, params=p, speed_mps=V, road=road,
                           switches=sw, mode=Mg, x_grid=Xg)


def _contact_kernel() -> dict:
    """The compiled time loop (:mod:`trackmodel._contact_kernel`); numba is a dependency."""
    from . import _contact_kernel
    kern = _contact_kernel.get()
    if kern is None:
        raise rule_error("numba", "cannot be imported", "numba installed (a dependency of "
                         "trackmodel: pip install numba)", error=SolverError)
    return kern


def _run(p, roads, t, dt, Xg, Mg, Ag, Sg, corner, logs, progress) -> None:
    """The time loop by the compiled kernel; switch logs are appended to ``logs``."""
    from ._contact_kernel import CHATTER, NEED_LOG
    kern = _contact_kernel()
    tab = _tables(p, float(dt))
    n, n_t = Mg.shape
    kn_ptr = np.zeros(n + 1, np.int64)
    kn_ptr[1:] = np.cumsum([k.size for k in roads.knots])
    kn_all = np.concatenate(roads.knots) if n else np.zeros(0)
    rd = roads.kernel_road()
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
                                kn_all, kn_ptr, roads.V, rd, sd, tab.args(), LT, LB, LN, NLOG)
            if st == 0:
                break
            if st == NEED_LOG:
                size *= 4
                LT, LB, LN = (np.concatenate([A, np.zeros((n, size - A.shape[1]), A.dtype)],
                                             axis=1) for A in (LT, LB, LN))
            elif st == CHATTER:
                raise _chattering()
            else:
                tab.fill(int(st) - 1)
        if progress:
            print(f"[contact] {100 * (gi + 1) / len(groups):.0f} % of the cases", flush=True)
    for c in range(n):
        k = int(NLOG[c])
        logs[c].extend(zip(LT[c, :k].tolist(), LB[c, :k].tolist(), LN[c, :k].tolist()))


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
        off the ground [s]), ``bump_stop_hits``, ``rebound_stop_hits`` and
        ``damper_limit_hits`` (per station, counts of engagements), ``n_switches`` (count).
    """
    return {"contact": resp.contact, "lift_off": bool(resp.lift_off[case]),
            "airborne_s": [float(v) for v in resp.airborne_s[case]],
            "bump_stop_hits": [int(v) for v in resp.bump_stop_hits[case]],
            "rebound_stop_hits": [int(v) for v in resp.rebound_stop_hits[case]],
            "damper_limit_hits": [int(v) for v in resp.damper_limit_hits[case]],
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
        ``airborne_s`` (n, 5), ``bump_stop_hits``, ``rebound_stop_hits`` and
        ``damper_limit_hits`` (n, 5), and ``t_end`` the simulated length.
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
           "bump_stop_hits": np.empty((n, NS), int), "rebound_stop_hits": np.empty((n, NS), int),
           "damper_limit_hits": np.empty((n, NS), int), "t_end": np.empty(n)}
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
        for key in ("bump_stop_hits", "rebound_stop_hits", "damper_limit_hits"):
            out[key][sel] = getattr(r, key)
        out["t_end"][sel] = te
        s = e
    out["peak"] = np.maximum(np.abs(out["min"]), np.abs(out["max"]))
    out["speed_mps"] = V
    return out


# -- the library entry: trackmodel.simulate(..., contact=, envelope=, bridging=) ---------------
def _simulate_entry(params, road, speed_mps, contact: str = "linear",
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
    (:func:`trackmodel.reporting.compare.pct_diff`) is below ``equal_pct`` in magnitude, else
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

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
from typing import Iterable, Sequence

import numpy as np

from ._tools import check_number, rule_error
from .inputs import InputError, RoadProfile
from .contact_modes import NS, NX, SIGMA_TOL, _base, _limits, _mode_bits, _sigma_data, \
    _tables, mode_matrices
from .model import OUTPUT_NAMES
from .params import VehicleParams, load_params
from .roadgrid import RoadGrid, station_offsets
from .timeresp import ALL_ON, SWITCH_KINDS, Response, SolverError, default_t_end

__all__ = ["EXTRA_OUTPUTS", "ALL_OUTPUTS", "SIGMA_TOL", "contact_metrics", "mode_matrices"]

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


# -- response --------------------------------------------------------------------------------
class _ContactExact:
    """The contact model's exact extrema, grid inputs and modes (the strategy a
    :class:`~trackmodel.timeresp.Response` of this model holds): the states ``x_grid`` (n,
    n_t, 14) and modes (n, n_t) at the grid points, from which any instant is propagated
    exactly."""

    def __init__(self, p: VehicleParams, roads: RoadGrid, x_grid: np.ndarray,
                 mode: np.ndarray):
        self.p, self.roads, self.x_grid, self._mode = p, roads, x_grid, mode

    def mode(self, resp) -> np.ndarray:
        """The mode at each grid point (:func:`mode_matrices`)."""
        return self._mode

    def u(self, resp) -> np.ndarray:
        """Road heights and right-hand slopes (n, n_t, 10) at the grid points."""
        a, sl = self.roads.values(resp.t)
        u = np.empty(a.shape[:2] + (2 * NS,))
        u[:, :, 0::2], u[:, :, 1::2] = a, sl
        return u

    def extrema(self, resp, k: int, n_candidates: int = 3, margin: float = 0.05,
                n_pts: int = 41) -> dict[str, np.ndarray]:
        """Min and max of output column ``k`` per case, refined between grid points.

        The grid extremum's two neighbouring steps are re-evaluated at ``n_pts`` points each
        with the exact propagator (corners and switches included), then the best of those is
        refined by a bounded scalar search on the exact solution.  Only the outputs that are
        functions of the state (hull and wheel motion, suspension forces) are refined; others
        are the grid values.  ``n_candidates`` and ``margin`` are the linear model's (unused).
        """
        name = resp.output_names[k]
        Y = resp.y[:, :, k]
        n = resp.n_cases
        res = {"min": np.empty(n), "max": np.empty(n), "t_min": np.empty(n),
               "t_max": np.empty(n)}
        for c in range(n):
            for key, sign in (("max", 1.0), ("min", -1.0)):
                j = int(np.argmax(sign * Y[c]))
                v, tv = Y[c, j], resp.t[j]
                if name in _STATE_OUTPUTS and 0 < j < resp.t.size - 1:
                    v2, t2 = _refine(self, resp, c, j, k, sign, n_pts)
                    if sign * v2 > sign * v:
                        v, tv = v2, t2
                res[key][c], res["t_" + key][c] = v, tv
        return res


_STATE_OUTPUTS = ("y_o", "y_o_dot", "y_o_ddot", "theta", "theta_dot", "theta_ddot")


def _refine(ex: _ContactExact, resp, c, j, k, sign, n_pts):
    """Extremum of output ``k`` of case ``c`` near grid point ``j``: a scan of the two
    neighbouring steps at ``n_pts`` points each, then a bounded Brent search, both on the exact
    solution (propagated from the grid state at ``t[j-1]`` through corners and switches)."""
    from scipy.optimize import minimize_scalar

    p, roads = ex.p, ex.roads
    t = resp.t
    x0 = ex.x_grid[c, j - 1].copy()
    m0 = int(ex._mode[c, j - 1])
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
    fixed = (roads.case_knots[c], float(roads.V[c]), roads.kernel_road(), _sigma_data(p))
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
    """Outputs (..., n_names) from states X (..., 14), road a, s (..., 5) and modes (...);
    the suspension forces and track forces only where ``names`` asks for them (a study that
    reads ``y_o_ddot`` alone skips the track forces)."""
    Fs = _base(p)[4]
    yo, yod, th, thd = X[..., 0], X[..., 1], X[..., 2], X[..., 3]
    yw, ywd = X[..., 4::2], X[..., 5::2]
    L = np.asarray(p.L)
    wants = {n.rstrip("0123456789").rstrip("_") for n in names}
    out = {"y_o": yo, "y_o_dot": yod, "theta": th, "theta_dot": thd}
    for i in range(NS):
        out[f"y_w{i + 1}"] = yw[..., i]
        out[f"y_w{i + 1}_dot"] = ywd[..., i]
        out[f"a_{i + 1}"] = a[..., i]
    if wants & {"defl"}:
        d = yw - yo[..., None] - L * th[..., None]
        for i in range(NS):
            out[f"defl_{i + 1}"] = d[..., i]
    if wants & {"y_o_ddot", "theta_ddot", "F_bump", "F_rebound", "F_damper"}:
        F, Fb, Fr, Fd = _suspension_forces(p, X, mode)
        out["y_o_ddot"], out["theta_ddot"] = F.sum(-1) / p.M_o, (F * L).sum(-1) / p.J_o
        for i in range(NS):
            out[f"F_bump_{i + 1}"] = Fb[..., i]
            out[f"F_rebound_{i + 1}"] = Fr[..., i]
            out[f"F_damper_{i + 1}"] = Fd[..., i]
    if wants & {"P_dyn", "P_tot", "c", "in_contact"}:
        on = _mode_bits(mode).astype(float)
        Kw, Dw = np.asarray(p.K_w), np.asarray(p.D_w)
        c = Fs / Kw + a - yw
        T = on * (Kw * c + Dw * (s - ywd))
        for i in range(NS):
            out[f"P_dyn_{i + 1}"] = T[..., i] - Fs[i]
            out[f"P_tot_{i + 1}"] = T[..., i]
            out[f"c_{i + 1}"] = c[..., i]
            out[f"in_contact_{i + 1}"] = on[..., i]
    return np.stack([np.broadcast_to(out[n], X.shape[:-1]) for n in names], axis=-1)


def _make_roads(road: RoadProfile, p: VehicleParams, V: np.ndarray) -> RoadGrid:
    """The road under the stations of set ``p`` at speeds ``V`` [m/s], checked continuous."""
    dx = np.diff(road.x)
    if np.any((dx == 0) & (np.diff(road.z) != 0)):
        raise rule_error(road.name, "the contact model needs a continuous road (this one has a jump)",
                         "a road without jumps, e.g. with --envelope R", error=InputError)
    return RoadGrid(road.x, road.z, station_offsets(p.L), V)


def _simulate(params: "VehicleParams | str | None", road: RoadProfile,
              speed_mps: "float | Iterable[float]", *, t_end: float | None = None,
              dt: float = 1e-3, outputs: Sequence[str] | None = None,
              progress: bool = False) -> Response:
    """Simulate the contact model exactly for one parameter set and one or many speeds
    (``trackmodel.simulate(..., model='unilateral')``).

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
    Response
        With ``model='unilateral'`` and the switches of each case.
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
    Ag[:], Sg[:] = roads.values(t)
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
    return Response(t=t, y=Y, output_names=names, speed_mps=V, params=[p] * n,
                    model="unilateral", method="exact", road=road, switches=sw,
                    _exact=_ContactExact(p, roads, Xg, Mg))


def _contact_kernel() -> dict:
    """The compiled time loop (:mod:`trackmodel._contact_kernel`); numba is a dependency."""
    from . import _contact_kernel
    return _contact_kernel.get()


def _run(p, roads, t, dt, Xg, Mg, Ag, Sg, corner, logs, progress) -> None:
    """The time loop by the compiled kernel; switch logs are appended to ``logs``."""
    from ._contact_kernel import CHATTER, NEED_LOG
    kern = _contact_kernel()
    tab = _tables(p, float(dt))
    n, n_t = Mg.shape
    kn_ptr = np.zeros(n + 1, np.int64)
    knots = roads.case_knots
    kn_ptr[1:] = np.cumsum([k.size for k in knots])
    kn_all = np.concatenate(knots) if n else np.zeros(0)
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


def contact_metrics(resp: Response, case: int = 0) -> dict:
    """The contact keys of one case, as ``trackmodel run --json`` prints them.

    Parameters
    ----------
    resp : Response
        A response of :func:`trackmodel.simulate` (either model; the linear model's counts are
        zero).
    case : int
        Case index (0-based).

    Returns
    -------
    dict
        ``contact`` (the model's name), ``lift_off`` (bool), ``airborne_s`` (per station, time
        off the ground [s]), ``bump_stop_hits``, ``rebound_stop_hits`` and
        ``damper_limit_hits`` (per station, counts of engagements), ``n_switches`` (count).
    """
    return {"contact": resp.model, "lift_off": bool(resp.lift_off[case]),
            "airborne_s": [float(v) for v in resp.airborne_s[case]],
            "bump_stop_hits": [int(v) for v in resp.bump_stop_hits[case]],
            "rebound_stop_hits": [int(v) for v in resp.rebound_stop_hits[case]],
            "damper_limit_hits": [int(v) for v in resp.damper_limit_hits[case]],
            "n_switches": int(resp.n_switches[case])}

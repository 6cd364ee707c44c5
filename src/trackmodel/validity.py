r"""Does the linear model still hold?  Wheel lift-off, bump-stop contact, and the speeds at
which they start.

The article's model (section 2) assumes that every road wheel stays on the ground and that the
suspension stays linear.  Two checks on any response:

* **Lift-off.**  The total track force at station *i*, ``P_tot_i`` = static load share +
  dynamic force ``K_w (a_i - y_wi) + D_w (a_i' - y_wi')`` (compression positive; the model's
  ``P_tot_*`` outputs), must stay >= 0.  A negative value is a tensile contact force: the real
  wheel would leave the track/ground and the linear model no longer describes it.
* **Bump stop.**  The suspension deflection ``defl_i`` (compression positive, measured from the
  static position) must stay below the jounce travel to the bump stop: the parameter set's own
  ``bump_travel`` (per station; the contact model's bump stop), or :data:`BUMP_STOP_TRAVEL_M`
  for a set that defines none; optionally its extension below a rebound travel.

Choice of the bump-stop travel
------------------------------
:data:`BUMP_STOP_TRAVEL_M` = 0.20 m of jounce from the static position.  **An assumption**: the
article gives no travel and no published FV101/Tosan figure was found; 0.20 m is a round value
of the order of the dynamic road-wheel travel of light tracked vehicles, and with the reference
set's static sag (about 0.07 m) it puts the bump stop 0.27 m above the unloaded position.  It is
the reference set's ``bump_travel`` too.  Every function here takes the travel from the parameter
set unless ``travel_m`` overrides it for all stations; the lift-off criterion does not depend on it.

Speed limits of validity
------------------------
:func:`validity_limit_speed` finds the lowest speed at which a criterion fails: a batched sweep
over speeds (one solver call per group of similar speeds), then a batched Illinois
(safeguarded false-position) refinement of the first crossing
(:func:`trackmodel.search.first_crossing`).  As for
:func:`trackmodel.metrics.critical_speed`, a crossing that starts and ends between two sweep
speeds is missed; refine ``n_sweep`` to rule that out.

The track force has a direct feed-through of the road rate, so its extremes are taken on the
output grid (not between samples): with ``dt`` = 1 ms the sampled minimum of the hill's track
force is within about 1 % of the force amplitude of the exact one, which moves the lift-off
speed by well under 0.1 km/h (compare ``dt`` = 0.25 ms in ``tests/test_validity.py``).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from ._tools import check_choice, check_number, rule_error
from .censored import Censored, exact
from .inputs import RoadProfile
from .model import mass_damping_stiffness, static_equilibrium
from .params import G, N_STATIONS, VehicleParams, load_params
from .roadgrid import station_offsets
from .search import Crossing, first_crossing
from .solver import _as_list, broadcast_cases, simulate
from .sweep import sweep
from .timeresp import Reduction

__all__ = ["BUMP_STOP_TRAVEL_M", "station_travel", "force_margin", "FORCE_OUTPUTS", "DEFL_OUTPUTS",
           "VALIDITY_OUTPUTS",
           "ValidityReport", "check_response", "sweep_table", "SWEEP_COLUMNS", "SWEEP_REDUCTION",
           "validity_margins", "LimitSpeed", "validity_limit_speed", "CRITERIA",
           "quasi_static_track_force", "rest_minimum", "lift_off_speed", "onset_forces"]

BUMP_STOP_TRAVEL_M = 0.20
"""Jounce travel from the static position to the bump stop [m] (an assumption, see above)."""
FORCE_OUTPUTS = tuple(f"P_tot_{i}" for i in range(1, N_STATIONS + 1))
DEFL_OUTPUTS = tuple(f"defl_{i}" for i in range(1, N_STATIONS + 1))
VALIDITY_OUTPUTS = FORCE_OUTPUTS + DEFL_OUTPUTS
"""Outputs :func:`check_response` needs (pass as ``simulate(..., outputs=VALIDITY_OUTPUTS)``)."""
CRITERIA = ("lift_off", "bump_stop", "either")


def _check_travel(travel_m: float, name: str = "travel_m") -> float:
    return check_number(travel_m, name, lo=0.0, unit="m")


def station_travel(params: VehicleParams, travel_m: float | None = None) -> np.ndarray:
    """Jounce travel to the bump stop per station [m], shape (5,).

    Parameters
    ----------
    params : VehicleParams
        Its ``bump_travel`` (the contact model's bump stop) is used where it is set.
    travel_m : float, optional
        One travel for every station [m] (> 0), overriding the set's; if None, the set's
        ``bump_travel``, or :data:`BUMP_STOP_TRAVEL_M` for a set without a bump stop.

    Returns
    -------
    ndarray (5,)
        Travel of stations 1-5 [m].
    """
    if travel_m is not None:
        return np.full(N_STATIONS, _check_travel(travel_m))
    if params.has_bump_stop:
        return np.asarray(params.bump_travel, float)
    return np.full(N_STATIONS, BUMP_STOP_TRAVEL_M)


@dataclass
class ValidityReport:
    """Result of :func:`check_response`; arrays have a leading case axis.

    Attributes
    ----------
    min_force_N, t_min_force : (n_cases, 5)
        Smallest total track force per station [N] (compression positive) and its time [s].
    lift_off : (n_cases, 5) bool
        The force turns tensile somewhere (the wheel would lift).
    t_lift_off : (n_cases,)
        First time any station's force is < 0 [s] (NaN if never).
    max_defl_m, min_defl_m : (n_cases, 5)
        Largest compression and largest extension (negative) of each suspension [m].
    bump_stop : (n_cases, 5) bool
        Compression beyond ``travel_m`` (or extension beyond ``rebound_m`` if given).
    travel_m : (n_cases, 5)
        The jounce travel checked, per case and station [m].
    t_bump_stop : (n_cases,)
        First time of a travel violation [s] (NaN if never).
    invalid : (n_cases, n_t) bool
        Samples at which any station violates either criterion (to shade plots).
    valid : (n_cases,) bool
        Neither criterion is violated anywhere.
    """

    t: np.ndarray
    min_force_N: np.ndarray
    t_min_force: np.ndarray
    lift_off: np.ndarray
    t_lift_off: np.ndarray
    max_defl_m: np.ndarray
    min_defl_m: np.ndarray
    bump_stop: np.ndarray
    t_bump_stop: np.ndarray
    invalid: np.ndarray = field(repr=False)
    travel_m: np.ndarray | None = None
    rebound_m: float | None = None

    @property
    def valid(self) -> np.ndarray:
        return ~(self.lift_off.any(axis=1) | self.bump_stop.any(axis=1))


def _stack(resp, names: Sequence[str]) -> np.ndarray:
    missing = [n for n in names if n not in resp.output_names]
    if missing:
        raise ValueError(f"resp: missing outputs {', '.join(missing)}; simulate with "
                         "outputs=trackmodel.validity.VALIDITY_OUTPUTS (or all outputs)")
    return np.stack([resp[n] for n in names], axis=1)        # (n_cases, 5, n_t)


def _first_time(t: np.ndarray, mask: np.ndarray) -> np.ndarray:
    anym = mask.any(axis=-1)
    first = np.argmax(mask, axis=-1)
    return np.where(anym, t[first], np.nan)


def check_response(resp, travel_m: float | None = None,
                   rebound_m: float | None = None) -> ValidityReport:
    """Check lift-off and bump-stop travel on a :class:`~trackmodel.timeresp.Response`.

    Parameters
    ----------
    resp : Response
        Must hold the outputs :data:`VALIDITY_OUTPUTS` (``P_tot_i``, ``defl_i``).
    travel_m : float, optional
        Jounce travel to the bump stop from the static position [m], for every station; if
        None (default) each case's parameter set gives it (:func:`station_travel`).
    rebound_m : float, optional
        Extension travel from the static position [m]; not checked if None.

    Returns
    -------
    ValidityReport
    """
    travel = np.array([station_travel(p, travel_m) for p in resp.params])   # (n_cases, 5)
    rebound = None if rebound_m is None else _check_travel(rebound_m, "rebound_m")
    P = _stack(resp, FORCE_OUTPUTS)
    d = _stack(resp, DEFL_OUTPUTS)
    t = resp.t
    jmin = np.argmin(P, axis=-1)
    minP = np.take_along_axis(P, jmin[..., None], -1)[..., 0]
    tens = P < 0
    over = d > travel[:, :, None]
    if rebound is not None:
        over = over | (d < -rebound)
    return ValidityReport(
        t=t, min_force_N=minP, t_min_force=t[jmin], lift_off=tens.any(axis=-1),
        t_lift_off=_first_time(t, tens.any(axis=1)), max_defl_m=d.max(axis=-1),
        min_defl_m=d.min(axis=-1), bump_stop=over.any(axis=-1),
        t_bump_stop=_first_time(t, over.any(axis=1)), invalid=(tens | over).any(axis=1),
        travel_m=travel, rebound_m=rebound)


# -- the table of a sweep (trackmodel sweep) -------------------------------------------------
SWEEP_COLUMNS = ("speed_kmh", "hull_accel_min", "t_hull_accel_min", "hull_accel_max",
                 "t_hull_accel_max", "hull_accel_rms", "min_track_force_N", "min_force_station",
                 "t_min_track_force", "force_margin", "t_end_s")
"""The columns of :func:`sweep_table` (SI; speed in km/h at this edge): ``speed_kmh``;
``hull_accel_min``, ``t_hull_accel_min``, ``hull_accel_max``, ``t_hull_accel_max`` [m/s^2, s]
exact extrema of the hull vertical acceleration (as
:meth:`trackmodel.timeresp.Response.extrema`); ``hull_accel_rms`` [m/s^2] over the grid points;
``min_track_force_N`` [N] the smallest total track force ``P_tot = static + dynamic`` over the
stations and the grid points (as :func:`check_response`), ``min_force_station`` (1-5) where it
occurs, ``t_min_track_force`` [s]; ``force_margin`` = min over stations of ``P_tot_i / static
load share_i`` (< 0: a wheel lifts off and the linear model no longer holds, as
:func:`validity_margins`); ``t_end_s`` [s] the time simulated."""
SWEEP_REDUCTION = Reduction(extrema=("y_o_ddot",), minima=FORCE_OUTPUTS, rms=("y_o_ddot",))
"""What :func:`sweep_table` needs of :func:`trackmodel.sweep.sweep`: the hull acceleration's
exact extrema and RMS, each station's smallest total track force."""


def sweep_table(result: dict, params):
    """A sweep's result as the ``trackmodel sweep`` table (:data:`SWEEP_COLUMNS`), one row per case.

    Parameters
    ----------
    result : dict
        A result of :func:`trackmodel.sweep.sweep` with :data:`SWEEP_REDUCTION`.
    params : VehicleParams, name, or sequence of them
        The parameter set(s) swept (their static track loads give the force margin).

    Returns
    -------
    pandas.DataFrame
        One row per case, the :data:`SWEEP_COLUMNS` (units there).
    """
    # local import, measured: pandas adds about 0.6 s to `import trackmodel.cli` (python -X
    # importtime), which every command pays and only the sweep's table needs
    import pandas as pd

    V = result["speed_mps"]
    plist, _ = broadcast_cases([load_params(q) for q in _as_list(params)], V)
    a = result["extrema"]["y_o_ddot"]
    Pmin = np.stack([result["extrema"][nm]["min"] for nm in FORCE_OUTPUTS], axis=1)  # (n, 5)
    tP = np.stack([result["extrema"][nm]["t_min"] for nm in FORCE_OUTPUTS], axis=1)
    cache: dict = {}                  # one static equilibrium per distinct set
    for p in plist:
        if id(p) not in cache:
            cache[id(p)] = static_equilibrium(p)["track_load_N"]
    static = np.array([cache[id(p)] for p in plist], float)                         # (n, 5)
    i = np.argmin(Pmin, axis=1)
    rows = np.arange(V.size)
    cols = {"speed_kmh": V * 3.6, "hull_accel_min": a["min"], "t_hull_accel_min": a["t_min"],
            "hull_accel_max": a["max"], "t_hull_accel_max": a["t_max"],
            "hull_accel_rms": result["rms"]["y_o_ddot"], "min_track_force_N": Pmin[rows, i],
            "min_force_station": i + 1, "t_min_track_force": tP[rows, i],
            "force_margin": (Pmin / static).min(axis=1), "t_end_s": result["t_end"]}
    return pd.DataFrame(cols)


def _plist(params) -> list[VehicleParams]:
    if params is None or isinstance(params, (VehicleParams, str)):
        return [load_params(params)]
    return [load_params(p) for p in params]


def force_margin(resp) -> np.ndarray:
    """The lift-off margin of each case of a response: min over stations and time of
    ``P_tot_i / static load share_i`` (the one definition; < 0: lift-off).

    Parameters
    ----------
    resp : trackmodel.solver.Response
        A linear-model response holding :data:`FORCE_OUTPUTS` (one set per case in
        ``resp.params``).

    Returns
    -------
    ndarray (n_cases,)
        The smallest total track force of any station on the output grid over that station's
        static load (:func:`trackmodel.model.static_equilibrium`) [-]: 1 at rest.
    """
    P = _stack(resp, FORCE_OUTPUTS)
    static = np.array([static_equilibrium(p)["track_load_N"] for p in resp.params])
    return (P / static[:, :, None]).min(axis=(1, 2))


def validity_margins(params, road: RoadProfile, speeds_mps,
                     travel_m: float | None = None, rebound_m: float | None = None,
                     dt: float = 1e-3, settle: float = 1.5) -> dict:
    """Lift-off and travel margins for pairs (params, speed), broadcast (equal lengths or 1).

    Parameters
    ----------
    params : VehicleParams, name, or sequence of them
        Parameter set(s), broadcast against ``speeds_mps``.
    road : RoadProfile
        Road height over distance [m].
    speeds_mps : float or array_like
        Speed(s) [m/s], finite and > 0.
    travel_m : float, optional
        Jounce travel to the bump stop [m] for every station; if None (default), each set's
        own (:func:`station_travel`).
    rebound_m : float, optional
        Extension travel from the static position [m]; not checked if None.
    dt : float
        Output step of the simulations [s] (default 1 ms).
    settle : float
        Time simulated after station 5 leaves the road's last knot [s].

    Returns
    -------
    dict of arrays (n,)
        ``force_margin`` = min over stations and time of ``P_tot_i / static load share_i``
        (:func:`force_margin`; < 0: lift-off; 1 would mean no dynamic unloading); ``min_force_N`` [N];
        ``travel_margin_m`` = min over stations of ``travel_i - max defl_i`` (and
        ``rebound_m + min defl`` if given; the smaller) [m] (< 0: bump stop);
        ``travel_margin_frac`` the same with each station's margin divided by its travel [-];
        ``max_defl_m`` [m].
    """
    rebound = None if rebound_m is None else _check_travel(rebound_m, "rebound_m")
    plist = _plist(params)
    plist, V = broadcast_cases(plist, speeds_mps)
    if not np.all(np.isfinite(V) & (V > 0)):
        raise rule_error("speeds_mps", None, "finite speeds > 0 m/s")
    travel = np.array([station_travel(p, travel_m) for p in plist])          # (n, 5)

    def reducer(resp):
        P = _stack(resp, FORCE_OUTPUTS)
        d = _stack(resp, DEFL_OUTPUTS)
        return np.concatenate([P.min(axis=-1), force_margin(resp)[:, None],       # 0:5, 5
                               d.max(axis=-1), d.min(axis=(1, 2))[:, None]],      # 6:11, 11
                              axis=1)

    r = sweep(plist, road, V, reduce=reducer, outputs=VALIDITY_OUTPUTS, settle=settle, dt=dt)
    ns = N_STATIONS
    minF, fm, dmax_st, dmin = r[:, :ns], r[:, ns], r[:, ns + 1:2 * ns + 1], r[:, 2 * ns + 1]
    tm = (travel - dmax_st).min(axis=1)
    tf = (1.0 - dmax_st / travel).min(axis=1)
    if rebound is not None:
        tm = np.minimum(tm, rebound + dmin)
        tf = np.minimum(tf, 1.0 + dmin / rebound)
    return {"force_margin": fm, "min_force_N": minF.min(axis=1), "min_force_station_N": minF,
            "travel_margin_m": tm, "travel_margin_frac": tf, "max_defl_m": dmax_st.max(axis=1),
            "min_defl_m": dmin, "speed_mps": V}


@dataclass
class LimitSpeed(Crossing):
    """Result of :func:`validity_limit_speed` (arrays over the parameter sets given): the one
    speed search's :class:`~trackmodel.search.Crossing` (``speed_mps``, the sweep bracket, the
    censored :meth:`~trackmodel.search.Crossing.outcome`) with the criterion, each set's
    ``travel_m`` (n_sets, 5) [m], and the sweep's margin (< 0: the criterion fails).
    """

    criterion: str = "lift_off"
    travel_m: np.ndarray | None = None

    @property
    def sweep_margin(self) -> np.ndarray:
        """The margin at the sweep speeds, ``-sweep_g`` (< 0 where the criterion fails)."""
        return -self.sweep_g


def validity_limit_speed(params, road: RoadProfile, criterion: str = "lift_off",
                         travel_m: float | None = None, rebound_m: float | None = None,
                         v_min: float = 0.5 / 3.6, v_max: float = 100.0 / 3.6,
                         n_sweep: int = 40, xtol: float = 1e-3, dt: float = 1e-3,
                         settle: float = 1.5) -> LimitSpeed:
    """Lowest speed at which the linear model's assumptions fail on a road (batched).

    Parameters
    ----------
    params : VehicleParams, name, or sequence of them
        One limit speed per parameter set (all searched together).
    road : RoadProfile
        Road height over distance [m].
    criterion : {'lift_off', 'bump_stop', 'either'}
        Tensile track force at any station; suspension deflection beyond ``travel_m`` (or
        ``rebound_m``); or whichever comes first.
    travel_m, rebound_m : float
        See :func:`check_response`.
    v_min, v_max : float
        Speed range [m/s] (default 0.5 to 100 km/h).
    n_sweep : int
        Uniform sweep points.
    xtol : float
        Final bracket width [m/s] (default 1 mm/s = 0.0036 km/h).
    dt : float
        Output step of the simulations [s].
    settle : float
        Time simulated after station 5 leaves the road's last knot [s].

    Returns
    -------
    LimitSpeed
    """
    check_choice(criterion, "criterion", CRITERIA)
    plist = _plist(params)
    travel = np.array([station_travel(p, travel_m) for p in plist])          # (n_sets, 5)

    def g(idx, v):
        m = validity_margins([plist[i] for i in idx], road, v, travel_m, rebound_m, dt, settle)
        # g >= 0 where the criterion fails; the force margin is normalised by the static load,
        # each station's travel margin by its travel, so 'either' compares like with like
        fl = -m["force_margin"]
        bs = -m["travel_margin_frac"]
        return {"lift_off": fl, "bump_stop": bs, "either": np.maximum(fl, bs)}[criterion]

    r = first_crossing(g, len(plist), v_min, v_max, n_sweep=n_sweep, xtol=xtol)
    return LimitSpeed(**vars(r), criterion=criterion, travel_m=travel)


# -- what unloads the first wheel: the quasi-static and the dynamic part ---------------------
def quasi_static_track_force(params: VehicleParams, road: RoadProfile, x_front) -> np.ndarray:
    """Total track force per station of the vehicle at rest at positions on the road [N].

    The zero-speed limit of the model: for station 1 at distance ``x_front`` along the road, the
    static solution ``K q = F(a)`` with the road heights ``a_i`` under the stations, and
    ``P_i = P_static,i + K_wi (a_i - y_wi)`` (compression positive).  The difference between a
    simulated track force and this one, at the same position, is the part the motion adds.

    Parameters
    ----------
    params : VehicleParams
        Parameter set (SI units).
    road : RoadProfile
        Road height over distance [m].
    x_front : float or array_like (n,)
        Distance of station 1 along the road [m]; station i is ``L_1 - L_i`` behind it.

    Returns
    -------
    ndarray (n, 5)
        Track force of stations 1-5 at each position [N].
    """
    return _quasi_static(params, road, x_front)[2]


def _quasi_static(p: VehicleParams, road: RoadProfile, x_front):
    """The vehicle at rest at positions ``x_front`` [m]: the road heights under the stations
    ``a`` (n, 5) [m], the static solution ``q`` (n, 7) of ``K q = F(a)`` from the static
    equilibrium [m, rad] and the total track forces (n, 5) [N]."""
    x = np.atleast_1d(np.asarray(x_front, float))
    _, _, K = mass_damping_stiffness(p)
    Kw, off = np.asarray(p.K_w, float), station_offsets(p.L)
    a = np.stack([road.height(x - off[i]) for i in range(N_STATIONS)], axis=1)
    F = np.zeros((x.size, 2 + N_STATIONS))
    F[:, 2:] = Kw * a
    q = np.linalg.solve(K, F.T).T
    return a, q, static_equilibrium(p)["track_load_N"] + Kw * (a - q[:, 2:])


def rest_minimum(params: VehicleParams, road: RoadProfile) -> dict:
    """The smallest track force of the vehicle at rest anywhere on the road: the zero-speed
    limit of lift-off.

    The quasi-static force (:func:`quasi_static_track_force`) is linear in the road heights,
    which are piecewise linear in the position, so its minimum over all positions lies where
    some station stands on a knot of the road: those positions are evaluated, exactly.  A
    negative minimum means a wheel lifts off at any speed however low (the geometry alone).

    Parameters
    ----------
    params : VehicleParams
        Parameter set (SI units).
    road : RoadProfile
        Road height over distance [m].

    Returns
    -------
    dict
        ``force_N`` the smallest track force [N], ``station`` (1-5) and ``x_front_m`` where
        (station 1's distance along the road [m]), ``margin`` that force over the station's
        static load [-], and ``lifts_at_rest`` (``margin < 0``: the road's geometry alone lifts
        a wheel, at any speed however low; the one test of it).
    """
    x = np.unique(np.asarray(road.x, float)[None, :] + station_offsets(params.L)[:, None])
    P = quasi_static_track_force(params, road, x)
    k, i = np.unravel_index(int(np.argmin(P)), P.shape)
    static = static_equilibrium(params)["track_load_N"]
    margin = float((P / static).min())
    return {"force_N": float(P[k, i]), "station": int(i) + 1, "x_front_m": float(x[k]),
            "margin": margin, "lifts_at_rest": margin < 0}


def lift_off_speed(params: "VehicleParams | str | None", road: RoadProfile,
                   v_min: float | None = None, v_max: float = 100.0 / 3.6,
                   n_sweep: int = 25) -> Censored:
    """The speed from which a wheel of the set lifts off ``road``: 0 (exact) where a wheel
    lifts even at rest (:func:`rest_minimum`, margin < 0: the road's geometry alone unloads
    it), else the search of :func:`validity_limit_speed`, criterion ``'lift_off'``.

    Parameters
    ----------
    params : VehicleParams, name or path, or None
        The set (``None``: the reference set).
    road : RoadProfile
        Road height over distance [m].
    v_min, v_max : float
        Searched speeds [m/s] (default from the lift-off floor
        :data:`trackmodel.constants.LIFT_OFF_FLOOR_KMH` to 100 km/h).
    n_sweep : int
        Uniform sweep points of the search.

    Returns
    -------
    Censored
        The lift-off speed [m/s]: exact (0 at rest), at or below ``v_min``, or not reached up
        to ``v_max``.
    """
    from .constants import LIFT_OFF_FLOOR_KMH

    p = load_params(params)
    if rest_minimum(p, road)["lifts_at_rest"]:
        return exact(0.0)
    return validity_limit_speed(p, road, "lift_off",
                                v_min=LIFT_OFF_FLOOR_KMH / 3.6 if v_min is None else v_min,
                                v_max=v_max, n_sweep=n_sweep).outcome()


def onset_forces(params: VehicleParams, road: RoadProfile, speed_mps: float,
                 dt: float = 2.5e-4) -> dict:
    """The most tensile track force of one crossing, and the forces acting on that wheel.

    Simulates the crossing at ``speed_mps``, takes the station and instant of the smallest
    total track force, and splits it two ways: through the wheel's equation of motion,
    ``P_tot = M_w (y_w'' + g) + k delta_tot + D delta'`` (the spring's total force, static
    preload included; the inertia term is what the equation leaves), and into its static share,
    the quasi-static part (:func:`quasi_static_track_force` at the same position) and the
    dynamic rest.

    At ``speed_mps = 0`` (the onset of a set that lifts a wheel at rest) nothing is simulated:
    the vehicle stands at the position of :func:`rest_minimum`, the smallest track force at
    rest, so the damper terms are zero, the inertia term is the wheel's weight ``M_w g``, the
    whole force is quasi-static and the dynamic part is zero.

    Parameters
    ----------
    params : VehicleParams
        Parameter set (SI units).
    road : RoadProfile
        Road height over distance [m].
    speed_mps : float
        Speed [m/s], >= 0 (0: the vehicle at rest).
    dt : float
        Output step [s] (default 0.25 ms).

    Returns
    -------
    dict
        ``station`` (1-5), ``t_s`` [s] (None at rest), ``position_m`` {station i: distance from the road's
        start [m]}, ``wheel_terms`` {name: force [N]}, ``track_terms`` {name: force [N]},
        ``total_N``, ``static_N`` (the station's static load), ``preload_N`` (the spring's
        static force), ``quasi_static_N`` (at rest at the same position) and ``dynamic_N``
        (``total_N - quasi_static_N``) [N].
    """
    p = params
    speed_mps = check_number(speed_mps, "speed_mps", lo=0.0, lo_open=False, unit="m/s")
    if speed_mps == 0:
        return _rest_forces(p, road)
    rr = simulate(p, road, speed_mps, dt=dt)
    P = np.stack([rr[f"P_tot_{i}"][0] for i in range(1, N_STATIONS + 1)])
    ist, jt = np.unravel_index(np.argmin(P), P.shape)
    st = int(ist) + 1
    t_c = float(rr.t[jt])
    ss = static_equilibrium(p)
    dd = rr[f"defl_{st}"][0][jt]
    ddot = rr[f"y_w{st}_dot"][0][jt] - rr["y_o_dot"][0][jt] - p.L[ist] * rr["theta_dot"][0][jt]
    x1 = speed_mps * t_c
    a_t = road.height([x1 - (p.L[0] - p.L[ist])])[0]
    total = float(rr[f"P_tot_{st}"][0][jt])
    terms = {"suspension spring k (static + dynamic)": ss["spring_load_N"][ist] + p.k[ist] * dd,
             "suspension damper D": p.D[ist] * ddot}
    # the wheel's equation of motion gives the rest: its inertia and weight
    terms["inertia and weight M_w (y_w'' + g)"] = total - sum(terms.values())
    kw = ss["track_load_N"][ist] + p.K_w[ist] * (a_t - rr[f"y_w{st}"][0][jt])
    track = {"track spring K_w (static + dynamic)": kw, "track damper D_w": total - kw}
    qs = float(quasi_static_track_force(p, road, x1)[0, ist])
    return {"station": st, "t_s": t_c,
            "position_m": {i: x1 - (p.L[0] - p.L[i - 1]) for i in range(1, N_STATIONS + 1)},
            "wheel_terms": {k: float(v) for k, v in terms.items()},
            "track_terms": {k: float(v) for k, v in track.items()}, "total_N": total,
            "static_N": float(ss["track_load_N"][ist]),
            "preload_N": float(ss["spring_load_N"][ist]), "quasi_static_N": qs,
            "dynamic_N": total - qs}


def _rest_forces(p: VehicleParams, road: RoadProfile) -> dict:
    """:func:`onset_forces` at rest: the terms of the smallest track force of the vehicle
    standing on the road (:func:`rest_minimum`'s position), from the static solution there."""
    rest = rest_minimum(p, road)
    ist, x1 = rest["station"] - 1, rest["x_front_m"]
    _, q, P = _quasi_static(p, road, x1)
    ss = static_equilibrium(p)
    dd = q[0, 2 + ist] - q[0, 0] - p.L[ist] * q[0, 1]
    total = float(P[0, ist])
    spring = float(ss["spring_load_N"][ist] + p.k[ist] * dd)
    # at rest y_w'' = 0 and every velocity is 0: the wheel's equation P_tot = M_w g + k delta_tot
    # holds with the track force from the track side (K_w), to round-off
    terms = {"suspension spring k (static + dynamic)": spring, "suspension damper D": 0.0,
             "inertia and weight M_w (y_w'' + g)": float(p.M_w[ist]) * G}
    track = {"track spring K_w (static + dynamic)": total, "track damper D_w": 0.0}
    return {"station": ist + 1, "t_s": None,
            "position_m": {i: x1 - (p.L[0] - p.L[i - 1]) for i in range(1, N_STATIONS + 1)},
            "wheel_terms": terms, "track_terms": track, "total_N": total,
            "static_N": float(ss["track_load_N"][ist]),
            "preload_N": float(ss["spring_load_N"][ist]), "quasi_static_N": total,
            "dynamic_N": 0.0}

"""A thin pipeline over the model: one named study case in, response and metrics out.

This is the API the notebooks and the command line share::

    from trackmodel.pipeline import run_case
    res = run_case("hill", speed_kmh=25)          # reference parameters, article geometry
    res.metrics["hull_accel_max"], res.frame()     # m/s^2; pandas DataFrame of all outputs

Speeds enter in km/h here (the edge of the library); everything inside is SI.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ._tools import atomic_write_texts, check_choice, check_number, field_error, rule_error
from .constants import MAX_SPEED_KMH
from .contact import contact_metrics
from .inputs import (InputError, RoadProfile, hill, initial_state,
                     reference_terrain, step_input, terrain_from_csv, wheel_path)
from .metrics import SETTLING_BAND, settling_time
from .params import G, VehicleParams, load_params
from .solver import simulate
from .timeresp import MODELS, Response

__all__ = ["KINDS", "MAX_SPEED_KMH", "CaseResult", "run_case", "check_speed_kmh", "make_road",
           "prepare_case", "case_metrics", "write_outputs", "format_frame", "MODEL_VARIANTS",
           "compare_models", "wheel_checks"]

KINDS = ("step", "initial", "hill", "terrain")


def check_speed_kmh(speed_kmh: Any) -> float:
    """Validate a speed in km/h: finite, > 0 and <= 150 (:data:`MAX_SPEED_KMH`).

    Parameters
    ----------
    speed_kmh : float or str
        Vehicle speed [km/h] (anything :class:`float` accepts).

    Returns
    -------
    float
        The speed [km/h]; else :class:`InputError`, one line naming ``speed`` and the range.
    """
    return check_number(speed_kmh, "speed", lo=0.0, hi=MAX_SPEED_KMH, unit="km/h",
                        allowed=f"0 < speed <= {MAX_SPEED_KMH:g} km/h", error=InputError)


def make_road(kind: str, terrain: "str | Path | RoadProfile | None" = None,
              **hill_kw: Any) -> RoadProfile:
    """The road of a study: the Belgian-block hill or a terrain profile.

    Parameters
    ----------
    kind : {'hill', 'terrain'}
        Which road.
    terrain : str, path or RoadProfile, optional
        For ``'terrain'``: a CSV file (columns ``x_m``, ``z_m`` [m]) or a profile; default the
        shipped profile (:func:`trackmodel.inputs.reference_terrain`).
    **hill_kw
        For ``'hill'``: keyword arguments of :func:`trackmodel.inputs.hill` (``h``, ``x1``,
        ``x2``, ``x3`` [m], ``beta_deg`` [deg]).

    Returns
    -------
    RoadProfile
        Road height over distance [m].
    """
    if kind == "hill":
        return hill(**hill_kw)
    if kind == "terrain":
        if terrain is None:
            return reference_terrain()
        if isinstance(terrain, RoadProfile):
            return terrain
        return terrain_from_csv(terrain)
    raise field_error("kind", kind, "hill, terrain", error=InputError)


def prepare_case(kind: str, speed_kmh: float | None,
                 params: "VehicleParams | str | Path | None", *,
                 terrain: "str | Path | RoadProfile | None" = None,
                 hill_kw: dict | None = None) -> tuple[VehicleParams, float | None,
                                                       RoadProfile | None]:
    """Validate a study case: returns the parameter set, the speed [km/h] and the road.

    The road is ``None`` for the standard inputs (``step``, ``initial``); the speed is required
    (0 < speed <= 150 km/h) for ``hill`` and ``terrain`` and optional otherwise.

    Parameters
    ----------
    kind : {'step', 'initial', 'hill', 'terrain'}
        The study case (see :func:`run_case`).
    speed_kmh : float or None
        Vehicle speed [km/h].
    params : VehicleParams, shipped set name, file path or None
        The parameter set (None: the reference set).
    terrain : str, path or RoadProfile, optional
        The terrain profile (``kind='terrain'``), see :func:`make_road`.
    hill_kw : dict, optional
        Keyword arguments of :func:`trackmodel.inputs.hill` (``kind='hill'``; lengths [m]).

    Returns
    -------
    tuple
        ``(params, speed_kmh, road)``: the validated set, the speed [km/h] (or None) and the
        road [m] (or None); bad input raises :class:`InputError` or :class:`ParameterError`.
    """
    check_choice(kind, "kind", KINDS, error=InputError)
    p = load_params(params)
    if kind in ("hill", "terrain"):
        if speed_kmh is None:
            raise rule_error("speed", f"required for {kind}", f"0 < speed <= {MAX_SPEED_KMH:g} km/h",
                             error=InputError)
        v = check_speed_kmh(speed_kmh)
        return p, v, make_road(kind, terrain=terrain, **(hill_kw or {}))
    return p, (None if speed_kmh is None else check_speed_kmh(speed_kmh)), None


def case_metrics(kind: str, speed_kmh: float | None, p: VehicleParams, resp, method: str,
                 settling_band: float = SETTLING_BAND) -> dict[str, Any]:
    """The metrics of one case's response (see :func:`run_case` for the keys).

    Parameters
    ----------
    kind : str
        The study case (recorded).
    speed_kmh : float or None
        Vehicle speed [km/h] (recorded).
    p : VehicleParams
        The parameter set (its name is recorded).
    resp : Response
        A single-case response with the output ``y_o_ddot`` [m/s^2].
    method : str
        The solver method used (recorded).
    settling_band : float
        Relative band of :func:`trackmodel.metrics.settling_time` [-].

    Returns
    -------
    dict
        The metrics: extrema of the hull acceleration [m/s^2] and their times [s], the peak [g],
        the settling time [s].
    """
    ext = resp.extrema("y_o_ddot")
    a = resp["y_o_ddot"][0]
    peak = max(abs(float(ext["max"][0])), abs(float(ext["min"][0])))
    return {
        "kind": kind,
        "speed_kmh": speed_kmh,
        "params": p.name,
        "method": method,
        "hull_accel_min": float(ext["min"][0]),
        "hull_accel_max": float(ext["max"][0]),
        "t_hull_accel_min": float(ext["t_min"][0]),
        "t_hull_accel_max": float(ext["t_max"][0]),
        "hull_accel_peak_g": peak / G,
        "settling_time": float(settling_time(resp.t, a, band=settling_band)),
        "settling_band": settling_band,
    }


@dataclass
class CaseResult:
    """One study case: its :class:`~trackmodel.timeresp.Response` (single case) and metrics."""

    kind: str
    speed_kmh: float | None
    params: VehicleParams
    response: Response
    metrics: dict[str, Any] = field(default_factory=dict)
    road: RoadProfile | None = None

    def frame(self):
        """Time series as a DataFrame: ``t`` [s] then every output (see ``OUTPUT_NAMES``)."""
        return self.response.to_frame(0)


def run_case(kind: str, speed_kmh: float | None = None,
             params: "VehicleParams | str | Path | None" = None, *,
             terrain: "str | Path | RoadProfile | None" = None, hill_kw: dict | None = None,
             t_end: float | None = None, dt: float = 1e-3, method: str = "exact",
             settling_band: float = SETTLING_BAND, x0: np.ndarray | None = None,
             step_height: float = 1.0, contact: str = "linear",
             envelope: float | None = None, bridging: float | None = None) -> CaseResult:
    """Run one study case of the article.

    Parameters
    ----------
    kind : {'step', 'initial', 'hill', 'terrain'}
        Unit step under all stations, free response from the hull lifted 0.1 m (or ``x0``), the
        Belgian-block hill, or irregular terrain.
    speed_kmh : float
        Vehicle speed [km/h], required for ``hill`` and ``terrain`` (0 < speed <= 150).
    params : VehicleParams, shipped set name or file path
        Default: the reference set.
    terrain : str, path or RoadProfile, optional
        The terrain profile (``kind='terrain'``), see :func:`make_road`.
    hill_kw : dict, optional
        Keyword arguments of :func:`trackmodel.inputs.hill` (``kind='hill'``; lengths [m]).
    t_end : float, optional
        Simulated time [s] (default: :func:`trackmodel.timeresp.default_t_end`).
    dt : float
        Output step [s] (default 1 ms).
    method : str
        Solver method of :func:`trackmodel.solver.simulate` (default ``'exact'``).
    settling_band : float
        Relative band of :func:`trackmodel.metrics.settling_time` [-].
    x0 : ndarray (14,), optional
        Initial state of ``kind='initial'`` [m, m/s, rad, rad/s] (default
        :func:`trackmodel.inputs.initial_state`: the hull lifted 0.1 m).
    step_height : float
        Height of the step of ``kind='step'`` [m] (default 1: the unit step).
    contact : {'linear', 'unilateral'}
        ``linear``: the article's model (every wheel held on the ground, default);
        ``unilateral``: the contact model of :mod:`trackmodel.contact` (wheels may leave the
        ground, bump stops), hill and terrain only.
    envelope, bridging : float, optional
        What the wheels roll on (:func:`trackmodel.inputs.wheel_path`): the envelope of a wheel
        of this radius [m], or a track-bridging average over this span [m] (at most the
        vehicle's first-to-last station length).  Either model.

    Returns
    -------
    CaseResult
        ``metrics`` holds ``kind``, ``speed_kmh``, ``params``, ``hull_accel_min``,
        ``hull_accel_max`` [m/s^2, up positive, exact], ``t_hull_accel_min``, ``t_hull_accel_max``
        [s], ``hull_accel_peak_g`` [g], ``settling_time`` [s] and ``settling_band``; with
        ``contact='unilateral'`` also ``contact``, ``lift_off``, ``airborne_s`` (per station,
        s), ``bump_stop_hits`` (per station) and ``n_switches``; ``wheel_path`` names the road
        option.
    """
    check_choice(contact, "contact", MODELS, error=InputError)
    p, v, road = prepare_case(kind, speed_kmh, params, terrain=terrain, hill_kw=hill_kw)
    if (envelope is not None or bridging is not None or contact != "linear") and road is None:
        raise InputError(f"contact, envelope, bridging: apply to hill and terrain; got {kind!r}")
    if road is not None:
        road = wheel_path(road, envelope, bridging, max_span_m=p.L[0] - p.L[-1])
    if contact == "unilateral":
        resp = simulate(p, road, v / 3.6, model="unilateral", t_end=t_end, dt=dt)
        metrics = case_metrics(kind, v, p, resp, "exact", settling_band)
        metrics.update(contact_metrics(resp))
        metrics["wheel_path"] = road.meta.get("wheel_path", {}).get("kind", "point")
        return CaseResult(kind, v, p, resp, metrics, road)
    if road is not None:
        resp = simulate(p, road, v / 3.6, t_end=t_end, dt=dt, method=method)
    elif kind == "step":
        resp = simulate(p, step_input(step_height), t_end=t_end, dt=dt, method=method)
    else:
        resp = simulate(p, None, t_end=t_end, dt=dt, method=method,
                        x0=initial_state() if x0 is None else x0)
    metrics = case_metrics(kind, v, p, resp, method, settling_band)
    if envelope is not None or bridging is not None:
        metrics["wheel_path"] = road.meta["wheel_path"]["kind"]
    return CaseResult(kind, v, p, resp, metrics, road)


def format_frame(df, float_format: str = "%.9g") -> str:
    """CSV text of a DataFrame with fixed float formatting (byte-reproducible).

    Parameters
    ----------
    df : pandas.DataFrame
        The table (values in their units; not changed).
    float_format : str
        printf-style format of the floats (default ``'%.9g'``).

    Returns
    -------
    str
        CSV text, ``\\n`` line ends, no index; a missing value (NaN, None) is an empty cell.

    Raises
    ------
    ValueError
        If a cell holds an infinite number: a value not reached is a censored value (an empty
        cell beside a bound and a flag column, :mod:`trackmodel.censored`), never ``inf``.
    """
    num = df.select_dtypes("number")
    if num.size and np.isinf(num.to_numpy(float)).any():
        bad = [c for c in num.columns if np.isinf(num[c].to_numpy(float)).any()]
        raise field_error(", ".join(map(str, bad)), "inf", "finite numbers or empty cells (a value "
                          "not reached is a bound and a flag, trackmodel.censored)", fmt="s")
    return df.to_csv(index=False, float_format=float_format, lineterminator="\n")


def write_outputs(result: CaseResult, out_dir: "str | Path") -> dict[str, Path]:
    """Write ``timeseries.csv`` and ``metrics.json`` into ``out_dir`` atomically, as a pair.

    Both are written to temporary names in the folder and then renamed
    (:func:`trackmodel._tools.atomic_write_texts`): a failure leaves no half-written file and
    neither new file (what the folder held before stays).

    Parameters
    ----------
    result : CaseResult
        The case (its response's outputs in their units, its metrics).
    out_dir : str or Path
        Folder to write into (created if missing).

    Returns
    -------
    dict of Path
        ``'timeseries'`` and ``'metrics'``: the files written.
    """
    out = Path(out_dir)
    ts_text = format_frame(result.frame())
    m_text = json.dumps(result.metrics, indent=2, sort_keys=True, allow_nan=False) + "\n"
    paths = {"timeseries": out / "timeseries.csv", "metrics": out / "metrics.json"}
    atomic_write_texts({paths["timeseries"]: ts_text, paths["metrics"]: m_text})
    return paths


def _station_list(mask) -> list[int]:
    return [int(i) + 1 for i in np.flatnonzero(np.asarray(mask, bool))]


def wheel_checks(result: CaseResult) -> dict[str, Any]:
    """Does a wheel lift off, is a bump stop hit?  The validity checks of one run.

    The linear model (every wheel held on the ground) is checked by
    :func:`trackmodel.validity.check_response`: a wheel "lifts off" where its total track force
    turns tensile, a bump stop is "hit" where a suspension compresses beyond the set's
    ``bump_travel``.  The contact model reports what it did
    (:func:`trackmodel.contact.contact_metrics`: airborne time, bump-stop hits).

    Parameters
    ----------
    result : CaseResult
        A run of :func:`run_case` (any kind; a response without the validity outputs, such as
        the AMCP-style model's, is reported as not checked).

    Returns
    -------
    dict
        ``checked`` (bool), ``model`` (``'linear'`` or the contact model's name),
        ``lift_off`` and ``bump_stop`` (bool), ``lift_off_stations`` and
        ``bump_stop_stations`` (1-based station numbers), ``t_lift_off_s`` and
        ``t_bump_stop_s`` (first time [s], None if never or not known); for the linear model
        also ``bump_travel_m`` (per station [m]).  Strict JSON: no NaN.
    """
    from .validity import VALIDITY_OUTPUTS, check_response

    m = result.metrics
    if "airborne_s" in m:                               # the contact model's own record
        return {"checked": True, "model": m["contact"], "lift_off": bool(m["lift_off"]),
                "lift_off_stations": _station_list(np.asarray(m["airborne_s"]) > 0),
                "t_lift_off_s": None,
                "bump_stop": bool(sum(m["bump_stop_hits"]) > 0),
                "bump_stop_stations": _station_list(np.asarray(m["bump_stop_hits"]) > 0),
                "t_bump_stop_s": None}
    resp = result.response
    names = getattr(resp, "output_names", ())
    if not all(n in names for n in VALIDITY_OUTPUTS):
        return {"checked": False, "model": "linear", "lift_off": False, "bump_stop": False,
                "lift_off_stations": [], "bump_stop_stations": [], "t_lift_off_s": None,
                "t_bump_stop_s": None}
    rep = check_response(resp)

    def t_of(x):
        x = float(x)
        return None if math.isnan(x) else x

    return {"checked": True, "model": "linear", "lift_off": bool(rep.lift_off[0].any()),
            "lift_off_stations": _station_list(rep.lift_off[0]),
            "t_lift_off_s": t_of(rep.t_lift_off[0]),
            "bump_stop": bool(rep.bump_stop[0].any()),
            "bump_stop_stations": _station_list(rep.bump_stop[0]),
            "t_bump_stop_s": t_of(rep.t_bump_stop[0]),
            "bump_travel_m": [float(v) for v in rep.travel_m[0]]}


MODEL_VARIANTS = {
    "linear": {"contact": "linear"},
    "contact": {"contact": "unilateral"},
    "linear, wheel envelope": {"contact": "linear", "envelope": "default"},
    "contact, wheel envelope": {"contact": "unilateral", "envelope": "default"},
}
"""The four models the book sets side by side: the article's linear model, the contact model
that lets wheels leave the ground (:mod:`trackmodel.contact`), each on the point-contact road or
on the envelope of a road wheel of the set's own radius (its ``wheel_radius``, as on the contact
page; :data:`trackmodel.params.DEFAULT_WHEEL_RADIUS` for a set that does not give one)."""


def _same_linear_case(case: CaseResult, kind: str, speed_kmh: float, p: VehicleParams,
                      road: RoadProfile) -> None:
    """Check that ``case`` is the ``'linear'`` variant of this comparison (else one line)."""
    m = case.metrics
    dt = float(case.response.t[1] - case.response.t[0]) if case.response.t.size > 1 else math.nan
    same = (case.kind == kind and case.speed_kmh == speed_kmh and case.params == p
            and m.get("method") == "exact" and "contact" not in m and "wheel_path" not in m
            and m.get("settling_band") == SETTLING_BAND and math.isclose(dt, 1e-3, rel_tol=1e-9)
            and case.road is not None and np.array_equal(case.road.x, road.x)
            and np.array_equal(case.road.z, road.z))
    if not same:
        raise rule_error("linear", "got a case that is not this comparison's linear variant",
                         f"run_case({kind!r}, {speed_kmh:g}, params) with the same road "
                         "and the defaults (method 'exact', dt 1 ms, point contact)", error=InputError)


def compare_models(kind: str, speed_kmh: float, params=None, *, terrain=None,
                   hill_kw: dict | None = None, linear: CaseResult | None = None
                   ) -> dict[str, dict]:
    """The metrics of one case under each of :data:`MODEL_VARIANTS`.

    Parameters
    ----------
    kind : {'hill', 'terrain'}
        The road.
    speed_kmh : float
        Vehicle speed [km/h].
    params : VehicleParams, shipped set name or file path, optional
        Default: the reference set.
    terrain : str, path or RoadProfile, optional
        The terrain profile (``kind='terrain'``), see :func:`make_road`.
    hill_kw : dict, optional
        Keyword arguments of :func:`trackmodel.inputs.hill` (``kind='hill'``; lengths [m]).
    linear : CaseResult, optional
        The ``'linear'`` variant already run (``run_case(kind, speed_kmh, params)`` with its
        defaults), used instead of running it again; checked to be that case (same road, speed
        and set, method ``'exact'``, ``dt`` 1 ms, point contact), else :class:`InputError`.

    Returns
    -------
    dict
        Variant name -> the :func:`run_case` metrics of that variant (``hull_accel_min``,
        ``hull_accel_max`` [m/s^2], ``hull_accel_peak_g`` [g], ``settling_time`` [s]; the contact
        variants also ``lift_off``, ``airborne_s`` [s] per station and ``n_switches``).
    """
    if linear is not None:
        p, v, road = prepare_case(kind, speed_kmh, params, terrain=terrain, hill_kw=hill_kw)
        _same_linear_case(linear, kind, v, p, road)
    radius = load_params(params).wheel_radius        # the set's own road wheel
    out = {}
    for name, kw in MODEL_VARIANTS.items():
        if name == "linear" and linear is not None:
            out[name] = dict(linear.metrics)
            continue
        kw = dict(kw)
        if kw.get("envelope") == "default":
            kw["envelope"] = radius
        out[name] = run_case(kind, speed_kmh, params, terrain=terrain, hill_kw=hill_kw,
                             **kw).metrics
    return out

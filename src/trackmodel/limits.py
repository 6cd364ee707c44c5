r"""What damper force limits and rebound stops change: the contact model run with ASSUMED values.

No shipped parameter set defines a damper force limit or a rebound stop (no published value
was found for the article's vehicle or the APC: the sets' ``[sources]`` say "NOT SET"), yet both
act exactly where the contact model's numbers come from: at the hill's peak the hull force is
mostly one station's linear damper at several m/s of damper velocity, and airborne wheels extend
their suspension without limit.  This module runs the contact model
(``trackmodel.simulate(..., model='unilateral')``, :func:`trackmodel.metrics.critical_speed` with
``model='unilateral'``) for a
small grid of assumed variants of a set and tabulates what each changes.  Every variant is an
assumption, labelled so; none is a property of the vehicle.

The variants (:func:`assumed_variants`) are chosen relative to the set, so that they mean the
same for another vehicle:

* **Damper knees** at fractions :data:`KNEE_FRACTIONS` of the largest damper velocity the set
  itself reaches at :data:`BASIS_SPEED_KMH` (over its stations with a damper): a knee above
  every velocity reached would change nothing, and an absolute knee (say 1 m/s) is a strong
  limit for one vehicle and none for another.  One blow-off ratio, :data:`BLOWOFF_RATIO`
  (the slope beyond the knee, a fraction of the damper's own ``D``).
* **Rebound stops** at fractions :data:`STOP_FRACTIONS` of the set's suspension travel (its mean
  ``bump_travel``, the jounce travel to the bump stop; a set without a bump stop: of the largest
  extension below static that the set itself reaches at the study's top speed), with a stiffness
  :data:`STOP_STIFFNESS_FACTOR` times the set's mean suspension stiffness ``k``: a stop is a
  fraction of the travel for any vehicle, and much stiffer than its spring.
* **Both**: the middle knee together with the shallower stop.

Units: SI inside (m, m/s, N/m, m/s^2); the speeds of the table are in km/h, its critical
speeds :class:`trackmodel.censored.Censored` in km/h.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .solver import simulate
from .inputs import RoadProfile
from .metrics import critical_speed
from .params import G, N_STATIONS, VehicleParams, load_params

__all__ = ["KNEE_FRACTIONS", "BLOWOFF_RATIO", "STOP_FRACTIONS", "STOP_STIFFNESS_FACTOR",
           "BASIS_SPEED_KMH", "KINDS", "LimitVariant", "LimitsStudy", "damper_velocities",
           "largest_extension", "assumed_variants", "limits_study"]

KNEE_FRACTIONS = (0.1, 0.2, 0.4)
"""Assumed damper knees, as fractions of the largest damper velocity reached at
:data:`BASIS_SPEED_KMH` (dimensionless)."""
BLOWOFF_RATIO = 0.3
"""Assumed slope of the damper force beyond the knee, as a fraction of ``D`` (dimensionless)."""
STOP_FRACTIONS = (0.4, 0.75)
"""Assumed rebound travels, as fractions of the set's suspension travel (dimensionless)."""
STOP_STIFFNESS_FACTOR = 10.0
"""Assumed rebound-stop stiffness, as a multiple of the set's mean suspension stiffness ``k``."""
BASIS_SPEED_KMH = 25.0
"""The speed [km/h] whose damper velocities set the knees (the article's upper standard speed)."""
KINDS = ("as the set defines it", "damper limit", "rebound stop", "damper limit and rebound stop")
"""The kinds of variant (:attr:`LimitVariant.kind`)."""


@dataclass(frozen=True)
class LimitVariant:
    """One variant of a set: the values it replaces, or None to keep the set's own.

    Parameters
    ----------
    name : str
        Short key (``'set'``, ``'knee_0.2'``, ``'stop_0.4'``, ``'both'``).
    kind : str
        One of :data:`KINDS`.
    knee_mps : float or None
        Damper knee velocity [m/s], every station.
    blowoff_ratio : float or None
        Slope beyond the knee, a fraction of ``D`` [-].
    rebound_travel_m : float or None
        Rebound travel from the static position [m], every station.
    rebound_stiffness_Npm : float or None
        Rebound-stop stiffness [N/m], every station.
    """

    name: str
    kind: str
    knee_mps: float | None = None
    blowoff_ratio: float | None = None
    rebound_travel_m: float | None = None
    rebound_stiffness_Npm: float | None = None

    def apply(self, p: VehicleParams) -> VehicleParams:
        """The set with this variant's values (same name; the others kept).

        Parameters
        ----------
        p : VehicleParams
            The set.

        Returns
        -------
        VehicleParams
        """
        ch = {}
        if self.knee_mps is not None:
            ch["damper_knee_velocity"] = (float(self.knee_mps),) * N_STATIONS
            ch["damper_blowoff_ratio"] = (float(self.blowoff_ratio),) * N_STATIONS
        if self.rebound_travel_m is not None:
            ch["rebound_travel"] = (float(self.rebound_travel_m),) * N_STATIONS
            ch["rebound_stiffness"] = (float(self.rebound_stiffness_Npm),) * N_STATIONS
        return p.replace(name=p.name, **ch) if ch else p


def damper_velocities(resp) -> np.ndarray:
    """The largest ``|d'|`` of each station's suspension over a contact response.

    Parameters
    ----------
    resp : Response
        A response of :func:`trackmodel.simulate` (all outputs).

    Returns
    -------
    ndarray (n_cases, 5)
        Largest absolute rate of the suspension compression ``d_i = y_wi - y_o - L_i theta``
        [m/s] (the damper velocity), on the output grid.
    """
    L = np.array([p.L for p in resp.params])                       # (n_cases, 5)
    v = np.stack([resp[f"y_w{i}_dot"] - resp["y_o_dot"] - L[:, i - 1, None] * resp["theta_dot"]
                  for i in range(1, N_STATIONS + 1)], axis=-1)
    return np.abs(v).max(axis=1)


def largest_extension(resp) -> np.ndarray:
    """The largest extension below static of any station's suspension, per case.

    Parameters
    ----------
    resp : Response
        A response of :func:`trackmodel.simulate`.

    Returns
    -------
    ndarray (n_cases,)
        ``max(0, -min d_i)`` over the stations and the output grid [m].
    """
    d = np.stack([resp[f"defl_{i}"] for i in range(1, N_STATIONS + 1)], axis=-1)
    return np.maximum(-d.min(axis=(1, 2)), 0.0)


def assumed_variants(p: VehicleParams, v_damper_mps: float, travel_m: float, *,
                     knee_fractions=KNEE_FRACTIONS, blowoff_ratio: float = BLOWOFF_RATIO,
                     stop_fractions=STOP_FRACTIONS,
                     stiffness_factor: float = STOP_STIFFNESS_FACTOR) -> list[LimitVariant]:
    """The assumed variants of a set (the module docstring says why they are relative).

    Parameters
    ----------
    p : VehicleParams
        The set (its mean ``k`` [N/m] scales the stops' stiffness).
    v_damper_mps : float
        The damper velocity the knees are fractions of [m/s] (> 0).
    travel_m : float
        The suspension travel the stops are fractions of [m] (> 0).
    knee_fractions, stop_fractions : sequence of float
        Fractions of ``v_damper_mps`` and ``travel_m`` [-].
    blowoff_ratio : float
        Slope beyond the knee, a fraction of ``D`` [-] (0 to 1).
    stiffness_factor : float
        Stop stiffness as a multiple of the mean ``k`` [-].

    Returns
    -------
    list of LimitVariant
        The set as it is, one per knee, one per stop, and the middle knee with the shallower
        stop.
    """
    k_stop = float(stiffness_factor * np.mean(p.k))
    knees = [LimitVariant(f"knee_{f:g}", KINDS[1], f * v_damper_mps, blowoff_ratio)
             for f in knee_fractions]
    stops = [LimitVariant(f"stop_{f:g}", KINDS[2], rebound_travel_m=f * travel_m,
                          rebound_stiffness_Npm=k_stop) for f in stop_fractions]
    out = [LimitVariant("set", KINDS[0])] + knees + stops
    if knees and stops:
        mid, shallow = knees[len(knees) // 2], min(stops, key=lambda s: s.rebound_travel_m)
        out.append(LimitVariant("both", KINDS[3], mid.knee_mps, mid.blowoff_ratio,
                                shallow.rebound_travel_m, shallow.rebound_stiffness_Npm))
    return out


@dataclass(frozen=True)
class LimitsStudy:
    """The result of :func:`limits_study`.

    Parameters
    ----------
    table : pandas.DataFrame
        One row per variant: ``variant``, ``kind``, the values used (``knee_mps``,
        ``blowoff_ratio``, ``rebound_travel_m``, ``rebound_stiffness_Npm``; NaN: the set's own,
        i.e. none where the set has none), per speed ``v`` [km/h] ``peak_v<v>`` (largest
        absolute hull acceleration [m/s^2], exact extrema), ``min_v<v>``, ``max_v<v>`` [m/s^2] and
        ``extension_v<v>`` (:func:`largest_extension` [m]), the hits of each kind summed over the
        stations and speeds (``damper_limit_hits``, ``rebound_stop_hits``, ``bump_stop_hits``),
        the critical speed at ``limit_g`` as ``critical_kmh``, ``bound_kmh``, ``censored`` and
        ``c`` (the :class:`~trackmodel.censored.Censored` [km/h]).
    variants : list of LimitVariant
    speeds_kmh : tuple of float
        The speeds of the peaks [km/h].
    limit_g : float
        The critical speed's limit [g].
    v_damper_mps : float
        The damper velocity the knees are fractions of [m/s].
    travel_m : float
        The travel the stops are fractions of [m].
    travel_basis : str
        ``'bump_travel'`` or ``'extension'`` (what ``travel_m`` is).
    """

    table: pd.DataFrame
    variants: list
    speeds_kmh: tuple
    limit_g: float
    v_damper_mps: float
    travel_m: float
    travel_basis: str

    def row(self, name: str) -> pd.Series:
        """The table's row of one variant (by :attr:`LimitVariant.name`).

        Parameters
        ----------
        name : str
            The variant's key.

        Returns
        -------
        pandas.Series
        """
        return self.table.set_index("variant").loc[name]


def _run(q: VehicleParams, road: RoadProfile, speeds_kmh) -> dict:
    resp = simulate(q, road, np.asarray(speeds_kmh, float) / 3.6, model="unilateral")
    ex = resp.extrema("y_o_ddot")
    return {"resp": resp, "min": ex["min"], "max": ex["max"],
            "peak": np.maximum(np.abs(ex["min"]), np.abs(ex["max"])),
            "ext": largest_extension(resp)}


def _take(r: dict, idx: list) -> dict:
    """The cases of a :func:`_run` in the order ``idx`` (a permutation: the response is kept
    whole, and only its hit counts summed over the cases are read from it)."""
    return {"resp": r["resp"], **{k: np.asarray(r[k])[idx] for k in ("min", "max", "peak",
                                                                       "ext")}}


def limits_study(params: "VehicleParams | str", road: RoadProfile, speeds_kmh=(10.0, 25.0, 40.0),
                 limit_g: float = 3.2, *, variants=None, n_sweep: int = 30,
                 v_max: float = 100.0 / 3.6) -> LimitsStudy:
    """What damper force limits and rebound stops change: the contact model over assumed variants.

    Runs the set as it is at ``speeds_kmh`` and :data:`BASIS_SPEED_KMH`, takes from it the
    damper velocity and (for a set without a bump stop) the extension the variants are relative
    to, then runs each variant (:func:`assumed_variants`) at ``speeds_kmh`` and searches its
    contact critical speed (:func:`trackmodel.metrics.critical_speed`,
    ``model='unilateral'``).  The values are assumptions (no shipped set publishes them), the
    study is what they would change.

    Parameters
    ----------
    params : VehicleParams or name
        The set.
    road : RoadProfile
        What the wheels roll on (continuous).
    speeds_kmh : sequence of float
        Speeds of the peaks [km/h].
    limit_g : float
        Limit of the critical speed [g] (> 0).
    variants : list of LimitVariant, optional
        Default :func:`assumed_variants` of the set.
    n_sweep : int
        Sweep speeds of each critical-speed search (from 5 km/h to ``v_max``).
    v_max : float
        Top of each search [m/s].

    Returns
    -------
    LimitsStudy
    """
    p = load_params(params)
    speeds = tuple(float(v) for v in speeds_kmh)
    base = _run(p, road, sorted(set(speeds) | {BASIS_SPEED_KMH}))
    vs = sorted(set(speeds) | {BASIS_SPEED_KMH})
    vd = damper_velocities(base["resp"])[vs.index(BASIS_SPEED_KMH)]
    damped = np.asarray(p.D) > 0
    v_damper = float(vd[damped].max() if damped.any() else vd.max())
    if p.has_bump_stop:
        travel, basis = float(np.mean(p.bump_travel)), "bump_travel"
    else:
        travel, basis = float(base["ext"][vs.index(max(speeds))]), "extension"
    if variants is None:
        variants = assumed_variants(p, v_damper, travel)
    rows = []
    for var in variants:
        q = var.apply(p)
        # the set as it is, at the same speeds, was the basis run (in another order: a case
        # does not depend on the others of its run, whose length the slowest speed sets)
        r = (_take(base, [vs.index(v) for v in speeds]) if q is p and sorted(speeds) == vs
             else _run(q, road, speeds))
        resp = r["resp"]
        row = {"variant": var.name, "kind": var.kind, "knee_mps": var.knee_mps,
               "blowoff_ratio": var.blowoff_ratio, "rebound_travel_m": var.rebound_travel_m,
               "rebound_stiffness_Npm": var.rebound_stiffness_Npm}
        for j, v in enumerate(speeds):
            row.update({f"peak_v{v:g}": r["peak"][j], f"min_v{v:g}": r["min"][j],
                        f"max_v{v:g}": r["max"][j], f"extension_v{v:g}": r["ext"][j]})
        for key in ("damper_limit_hits", "rebound_stop_hits", "bump_stop_hits"):
            row[key] = int(getattr(resp, key).sum())
        c = critical_speed(q, road, limit_g * G, v_max=v_max, n_sweep=n_sweep,
                           model="unilateral", progressive=True).outcome_kmh
        row.update({"critical_kmh": c.value, "bound_kmh": c.bound,
                    "censored": c.flag if c.censored else "", "c": c})
        rows.append(row)
    table = pd.DataFrame(rows).astype({k: float for k in ("knee_mps", "blowoff_ratio",
                                                          "rebound_travel_m",
                                                          "rebound_stiffness_Npm")})
    return LimitsStudy(table, list(variants), speeds, float(limit_g), v_damper, travel, basis)

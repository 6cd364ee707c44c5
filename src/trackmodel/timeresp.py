"""The one response type of the package and what every model builds on: named outputs, exact
extrema, the events of the contact model, the solver's error and the default simulated length.

A base module: the linear solver (:mod:`trackmodel.solver`), the contact model
(:mod:`trackmodel.contact`) and the article's AMCP model (:mod:`trackmodel.article.amcp`) each
build on it, and none of them needs another to do so.  As python-control's ``TimeResponseData``
serves every time response, :class:`Response` serves both models of :func:`trackmodel.simulate`:
each model hands it a private strategy for its exact extrema (and its grid inputs and modes),
and the contact model its switches; for the linear model nothing switches, so the switch
table is empty and every count zero.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from ._tools import TrackmodelError
from .inputs import RoadProfile
from .params import N_STATIONS

__all__ = ["SolverError", "OutputTable", "Response", "Reduction", "default_t_end", "MODELS",
           "SWITCH_KINDS", "ALL_ON"]

MODELS = ("linear", "unilateral")
"""The models of :func:`trackmodel.simulate` (``model=``): ``'linear'``, the article's model
(every wheel held on the ground, :mod:`trackmodel.solver`); ``'unilateral'``, wheels may leave
the ground and stops act (:mod:`trackmodel.contact`)."""
SWITCH_KINDS = ("track contact", "bump stop", "rebound stop", "damper limit (jounce)",
                "damper limit (rebound)")
"""What each kind of switch is (the ``kind`` column of :attr:`Response.switches`: bit ``b`` of a
mode is station ``b % 5 + 1``, kind ``b // 5``)."""
ALL_ON = (1 << N_STATIONS) - 1
"""Mode of every wheel on the ground and no stop or limit engaged (bits 0-4: contact); the
linear model's mode at every grid point."""
_NS = N_STATIONS


class SolverError(TrackmodelError):
    """The model cannot be simulated as asked (unstable or non-diagonalisable set, bad grid)."""


class OutputTable:
    """Named access to the outputs ``y`` (n_cases, n_t, n_outputs) of a response.

    Shared by :class:`Response` and the AMCP model's response; needs the attributes ``t``,
    ``y`` and ``output_names``.
    """

    def index(self, name: str) -> int:
        """Position of output ``name`` in ``output_names`` (``KeyError`` if absent)."""
        try:
            return self.output_names.index(name)
        except ValueError:
            raise KeyError(f"unknown output {name!r}; available: {', '.join(self.output_names)}")

    def __getitem__(self, name: str) -> np.ndarray:
        """Output ``name`` for every case, shape (n_cases, n_t)."""
        return self.y[:, :, self.index(name)]

    def to_frame(self, case: int = 0):
        """A :class:`pandas.DataFrame` of one case: column ``t`` then one column per output."""
        import pandas as pd

        data = {"t": self.t}
        data.update({n: self.y[case, :, k] for k, n in enumerate(self.output_names)})
        return pd.DataFrame(data)


@dataclass(frozen=True)
class Reduction:
    """What :func:`trackmodel.sweep.sweep` keeps of each case.

    Parameters
    ----------
    extrema : sequence of str
        Outputs whose minimum and maximum over each case's time, and their times, are kept:
        exact (between grid points, as :meth:`Response.extrema`) for state-only outputs, the
        grid extremes for outputs with a direct feed-through (track forces).
    minima : sequence of str
        Outputs of which only the minimum and its time are kept (as for ``extrema``).
    rms : sequence of str
        Outputs whose root mean square over each case's grid points is kept.
    n_candidates, margin : as in :meth:`Response.extrema`.
    """

    extrema: tuple = ("y_o_ddot",)
    minima: tuple = ()
    rms: tuple = ()
    n_candidates: int = 3
    margin: float = 0.05

    def outputs(self) -> tuple[str, ...]:
        """The outputs named, each once, in the order extrema, minima, rms."""
        out = []
        for nm in tuple(self.extrema) + tuple(self.minima) + tuple(self.rms):
            if nm not in out:
                out.append(nm)
        return tuple(out)


@dataclass
class Response(OutputTable):
    """Result of :func:`trackmodel.simulate`, for either model.

    Attributes
    ----------
    t : ndarray (n_t,)
        Time [s], uniform from 0 with step ``dt``.
    y : ndarray (n_cases, n_t, n_outputs)
        Outputs named in ``output_names`` (units in :data:`trackmodel.model.OUTPUT_UNITS`;
        the contact model's extra ones in :data:`trackmodel.contact.EXTRA_OUTPUTS`), up
        positive, measured from static equilibrium (``P_tot_*`` include the static load).
    output_names : tuple of str
        The outputs' names.
    speed_mps : ndarray (n_cases,)
        Speed of each case [m/s] (NaN where the input is not a road met at a speed).
    params : list
        Parameter set of each case (:class:`~trackmodel.params.VehicleParams`, or the system
        given to :func:`trackmodel.solver.simulate_ss`).
    model : str
        Which model ran: a name of :data:`MODELS`.
    method : str
        ``'exact'`` or ``'zoh'`` (the linear model's zero-order hold).
    road : RoadProfile, StationInputs or None
        What the stations met (the wheel path, for ``envelope=`` or ``bridging=``).
    switches : list of ndarray (k, 4)
        One array per case, rows ``(t [s], station 1-5, kind, new_state)``, kind the index of
        :data:`SWITCH_KINDS`, new_state 1 = on the ground / stop or limit engaged; empty
        (0, 4) for the linear model, where nothing switches.
    """

    t: np.ndarray
    y: np.ndarray
    output_names: tuple
    speed_mps: np.ndarray
    params: list
    model: str
    method: str
    road: object
    switches: list = field(repr=False)
    # the model's exact-extrema strategy: extrema(resp, k, n_candidates, margin) -> dict,
    # u(resp) -> (n, n_t, 10), mode(resp) -> (n, n_t)
    _exact: object = field(repr=False)
    _extrema_cache: dict = field(default_factory=dict, repr=False)

    @property
    def n_cases(self) -> int:
        """Number of cases."""
        return self.y.shape[0]

    @property
    def dt(self) -> float:
        """Output step [s]."""
        return float(self.t[1] - self.t[0]) if self.t.size > 1 else 0.0

    @property
    def u(self) -> np.ndarray:
        """(n_cases, n_t, 10) road inputs at the grid points in the order of
        :data:`trackmodel.model.INPUT_NAMES` (heights [m], and their right-hand slopes as the
        rate inputs [m/s]), built on access."""
        return self._exact.u(self)

    @property
    def mode(self) -> np.ndarray:
        """(n_cases, n_t) int mode at each grid point (bits as in
        :func:`trackmodel.contact.mode_matrices`; :data:`ALL_ON` throughout for the linear
        model)."""
        return self._exact.mode(self)

    def extrema(self, name: str = "y_o_ddot", n_candidates: int = 3,
                margin: float = 0.05) -> dict[str, np.ndarray]:
        """Exact minimum and maximum of an output over the simulated time, per case.

        For outputs that depend on the states only (hull, pitch, wheels, deflections) the
        extremum between grid points is located on the exact solution: the linear model
        evaluates it inside the steps around the ``n_candidates`` largest grid local extrema
        and zooms in (to about ``1e-10 dt``), skipping candidates whose grid value is more than
        ``margin`` (relative) below the best; the contact model re-evaluates the two steps
        around the grid extremum (corners and switches included) and refines the best point
        by a bounded scalar search (``n_candidates`` and ``margin`` are the linear model's).
        For outputs with a direct feed-through (track forces) and for the ``zoh`` method the
        grid extrema are returned.

        Parameters
        ----------
        name : str
            Output name.
        n_candidates : int
            Grid local extrema refined per case (linear model).
        margin : float
            Relative distance below the best grid value within which a candidate is refined
            (linear model).

        Returns
        -------
        dict
            ``max``, ``t_max``, ``min``, ``t_min``: arrays (n_cases,) in the output's unit and s.
        """
        key = (name, n_candidates, margin)
        if key not in self._extrema_cache:
            self._extrema_cache[key] = self._exact.extrema(self, self.index(name),
                                                           n_candidates, margin)
        return self._extrema_cache[key]

    # -- events (the contact model's switches; none for the linear model) ----------------------
    @property
    def n_switches(self) -> np.ndarray:
        """(n_cases,) number of switches (contacts, stops and limits) per case."""
        return np.array([len(s) for s in self.switches], dtype=int)

    def airborne_intervals(self, case: int = 0) -> list[tuple[int, float, float]]:
        """``(station 1-5, t_off, t_on)`` of every span a wheel is off the ground [s]
        (``t_on`` = end of record if it has not landed); empty for the linear model.

        Parameters
        ----------
        case : int
            Case index (0-based).

        Returns
        -------
        list of (int, float, float)
            Sorted by ``t_off``.
        """
        out = []
        sw = self.switches[case]
        for st in range(1, _NS + 1):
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
        out = np.zeros((self.n_cases, _NS))
        for c in range(self.n_cases):
            for st, t0, t1 in self.airborne_intervals(c):
                out[c, st - 1] += t1 - t0
        return out

    @property
    def lift_off(self) -> np.ndarray:
        """(n_cases,) some wheel left the ground."""
        return self.airborne_s.sum(axis=1) > 0

    def _engagements(self, kinds: tuple[int, ...]) -> np.ndarray:
        out = np.zeros((self.n_cases, _NS), int)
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
            station from the road's start at that instant [m] (``V t - (L_1 - L_i)``); no
            rows for the linear model.
        """
        import pandas as pd

        sw = self.switches[case]
        kind = sw[:, 2].astype(int)
        contact = kind == 0
        on = sw[:, 3] == 1
        df = pd.DataFrame({"t_s": sw[:, 0], "station": sw[:, 1].astype(int),
                           "kind": np.asarray(SWITCH_KINDS, dtype=object)[kind],
                           "event": np.where(contact,
                                             np.where(on, "lands", "leaves the ground"),
                                             np.where(on, "engages", "releases"))})
        L = np.asarray(self.params[case].L)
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
            (with ``linear``) and ``in_contact_i`` (1 on the ground, 0 off); needs the
            contact model's outputs ``a_i`` and ``in_contact_i``.
        """
        import pandas as pd

        keep = self.t <= (self.t[-1] if t_max is None else t_max)
        cols = {"t": self.t[keep]}
        for i in range(1, _NS + 1):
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
        L = self.params[case].L
        span = float(self.road.x[-1]) + L[0] - L[-1]
        return float(min(self.t[-1], factor * span / self.speed_mps[case] + settle_s))


def default_t_end(road: RoadProfile | None, speeds: np.ndarray, L: Sequence[float],
                  t0: float = 0.0, settle: float = 4.0, minimum: float = 6.0) -> float:
    """A simulation length [s] long enough for every station to cross the road and settle.

    ``max(minimum, t0 + (x_end + L_1 - L_5) / V_min + settle)``.

    Parameters
    ----------
    road : RoadProfile or None
        Road height over distance [m]; ``None`` (free response): ``minimum``.
    speeds : array_like or None
        Speeds [m/s]; the lowest sets the length.  ``None``: ``minimum``.
    L : sequence of float
        Station positions ahead of the centroid [m] (first and last used).
    t0 : float
        Time at which station 1 reaches ``x = 0`` of the road [s].
    settle : float
        Time simulated after station 5 leaves the road's last knot [s].
    minimum : float
        Shortest length returned [s].

    Returns
    -------
    float
        Simulation length [s].
    """
    if road is None or speeds is None:
        return minimum
    V = float(np.min(speeds))
    span = road.x[-1] + (L[0] - L[-1])
    return max(minimum, t0 + span / V + settle)

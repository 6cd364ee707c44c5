r"""Frequency domain: modes drawn on the vehicle, transmissibility with wheel-base filtering, and
the spectral route to ride metrics on ISO 8608 random roads.

Station responses and wheel-base filtering
------------------------------------------
With the model ``x' = A x + B u``, ``y = C x + D u`` (:func:`trackmodel.model.state_space`) and
the inputs of station *i* being its road height :math:`a_i` and rate :math:`\dot a_i = j\omega
a_i`, the response of an output to a unit harmonic height under station *i* alone is

.. math:: H_i(j\omega) = C\,(j\omega I - A)^{-1}\,(B_{a,i} + j\omega B_{v,i})
          + D_{a,i} + j\omega D_{v,i},

evaluated through the eigen-decomposition :math:`A = V\Lambda V^{-1}` (exact to round-off; a
direct solve where the basis fails the accuracy test of :func:`trackmodel.modal.decompose`).
A road met at constant speed ``V`` reaches station *i* ``(L_1 - L_i)/V`` after station 1, so the
response to the road height under station 1 is

.. math:: H(j\omega; V) = \sum_i H_i(j\omega)\,e^{-j\omega (L_1 - L_i)/V}

(the "wheel-base filtering": wavelengths that fit the station spacing cancel or add up).

Spectral route (stationary random road)
---------------------------------------
A road of displacement PSD :math:`G_d(n)` [m^3] met at speed ``V`` is, in time frequency
``f = V n``, a height PSD :math:`G(f) = G_d(f/V)/V` [m^2/Hz], so the acceleration PSD is
:math:`S_a(f) = |H(j2\pi f; V)|^2 G_d(f/V)/V` and

.. math:: a_{rms}^2 = \int |W(f)|^2 S_a(f)\,df, \qquad
          P_{abs} = \int |H_{ap}(f)|^2 (\mathrm{ft/m})^2 S_a(f)\,df

over the band ``V n_min <= f <= V n_max``.  The integral is evaluated on one logarithmic
frequency grid shared by all speeds (the exact integral of the piecewise-linear interpolant of
the integrand, band edges included; ``n_per_decade`` points per decade, default 400, which
resolves the least-damped wheel-hop resonance (zeta ~ 0.09) with about 8 points across its
half-power band).  :func:`time_domain_ride` computes the same quantities from the exact time
response to a synthesised profile; ``tests/test_frequency.py`` checks that the two agree.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np
import pandas as pd

from . import _kernel, comfort
from ._tools import check_number, field_error, rule_error
from .constants import MAX_SPEED_MPS
from .modal import decompose
from .model import OUTPUT_NAMES, canonical_shape, modal_analysis, state_space
from .params import N_STATIONS, VehicleParams, load_params
from .roadgrid import station_offsets
from .roughness import N_BAND, gd_n0, road_psd
from .search import first_crossing
from .timeresp import SolverError

__all__ = ["modes", "mode_table", "mode_shape_on_vehicle", "overdamped_stations",
           "station_responses", "transmissibility",
           "SpectralRide", "spectral_ride", "ride_limited_speed", "time_domain_ride",
           "HULL_HALF_LENGTH_M"]

HULL_HALF_LENGTH_M = 2.2
"""Half the hull length used to draw mode shapes [m] (FV101 hull envelope 4.4 m, as ``J_o``)."""


def _plist(params) -> list[VehicleParams]:
    if params is None or isinstance(params, (VehicleParams, str)):
        return [load_params(params)]
    return [load_params(p) for p in params]


# -- modes -----------------------------------------------------------------------------------
def modes(params: "VehicleParams | str | None" = None) -> dict:
    """Natural frequencies, damping ratios, mode shapes and a label for each mode.

    Wraps :func:`trackmodel.model.modal_analysis` and adds ``label`` (``'bounce'``,
    ``'pitch'`` or ``'wheel hop'`` by the largest share of modal kinetic energy
    ``M |shape|^2``) and ``energy`` (n_dof=7, n_modes) those shares
    (rows: hull bounce, hull pitch, wheels 1..5).

    Parameters
    ----------
    params : VehicleParams, name, or None
        Parameter set (see :func:`trackmodel.params.load_params`; SI units); ``None`` for the
        reference set.

    Returns
    -------
    dict
        Everything of ``modal_analysis`` plus ``label`` (list of str) and ``energy``.
    """
    p = load_params(params)
    m = modal_analysis(p)
    mass = np.array([p.M_o, p.J_o, *p.M_w])
    e = mass[:, None] * np.abs(m["shape"]) ** 2
    e = e / e.sum(axis=0, keepdims=True)
    labels = []
    for j in range(e.shape[1]):
        if e[2:, j].sum() > 0.5:
            labels.append("wheel hop")
        else:
            labels.append("bounce" if e[0, j] >= e[1, j] else "pitch")
    out = dict(m)
    out["label"] = labels
    out["energy"] = e
    return out


COORDINATE_LABELS = ("hull bounce", "hull pitch") + tuple(f"wheel {i}" for i in range(1, 6))
"""Names of the 7 coordinates ``[y_o, theta, y_w1..y_w5]`` in mode descriptions."""

DOMINANT_SHARE = 0.15
"""A coordinate is named among a mode's dominant motions when it holds more than this share of
the mode's kinetic energy [-]."""


def mode_table(params: "VehicleParams | str | None" = None) -> pd.DataFrame:
    """One row per oscillatory mode, described so that round-off cannot change the text.

    Columns: ``mode`` (1-based, ascending frequency), ``cluster`` (modes whose frequencies lie
    within :data:`trackmodel.model.MODE_CLUSTER_RTOL` of each other share it),
    ``f_n_Hz``, ``f_d_Hz`` [Hz], ``zeta`` [-], ``label`` (``bounce``/``pitch``/``wheel hop``)
    and ``dominant`` (the coordinates holding more than :data:`DOMINANT_SHARE` of the mode's
    kinetic energy, listed in coordinate order, not by share: equal shares, as those of two
    symmetric stations, then give the same text on every machine) and ``in_cluster`` (how many
    modes its cluster holds).

    Parameters
    ----------
    params : VehicleParams, name, or None
        Parameter set (see :func:`trackmodel.params.load_params`; SI units); ``None`` for the
        reference set.

    Returns
    -------
    pandas.DataFrame
        One row per oscillatory mode, with the columns above.
    """
    m = modes(params)
    e = m["energy"]
    dom = [" + ".join(COORDINATE_LABELS[c] for c in range(e.shape[0]) if e[c, j] > DOMINANT_SHARE)
           for j in range(e.shape[1])]
    cl = np.asarray(m["cluster"])
    size = np.array([int((cl == c).sum()) for c in cl])
    return pd.DataFrame({"mode": np.arange(1, len(dom) + 1), "cluster": cl, "in_cluster": size,
                         "f_n_Hz": m["f_n_Hz"], "f_d_Hz": m["f_d_Hz"], "zeta": m["zeta"],
                         "label": m["label"], "dominant": dom})


def mode_shape_on_vehicle(params: "VehicleParams | str | None" = None, mode: int = 0,
                          scale: float = 0.3, half_length: float = HULL_HALF_LENGTH_M) -> dict:
    """Coordinates to draw one mode shape on the side view of the vehicle.

    The complex shape is scaled by :func:`trackmodel.model.canonical_shape` (its reference
    component, the first of the largest moduli, becomes exactly 1) and its real part is drawn,
    scaled so that the largest vertical displacement on the drawing (hull ends or wheels) is
    ``scale`` [m].  The hull is rigid: its height at ``x`` is
    ``y_o + x theta``.

    Parameters
    ----------
    params : VehicleParams, name, or None
        Parameter set (see :func:`trackmodel.params.load_params`; SI units); ``None`` for the
        reference set.
    mode : int
        Index of the oscillatory mode, 0-based in ascending frequency (``0..n_modes - 1``).
    scale : float
        Largest vertical displacement on the drawing [m], finite and > 0 (default 0.3 m).
    half_length : float
        Half the hull length drawn [m] (default :data:`HULL_HALF_LENGTH_M`).

    Returns
    -------
    dict
        ``hull_x`` (2,) hull end positions [m], ``hull_y`` (2,) their displacements [m],
        ``wheel_x`` (5,) station positions L [m], ``wheel_y`` (5,) wheel displacements [m],
        ``attach_y`` (5,) hull displacement above each station [m], ``f_n_Hz``, ``zeta``,
        ``label``.
    """
    p = load_params(params)
    m = modes(p)
    n_modes = m["shape"].shape[1]
    if isinstance(mode, bool) or not isinstance(mode, (int, np.integer)) or not 0 <= mode < n_modes:
        raise field_error("mode", mode, f"an integer 0..{n_modes - 1}")
    check_number(scale, "scale", lo=0.0, unit="m")
    s = canonical_shape(m["shape"][:, mode]).real   # reference component exactly 1 + 0j
    hx = np.array([half_length, -half_length])
    L = np.asarray(p.L)
    hy = s[0] + hx * s[1]
    ay = s[0] + L * s[1]
    wy = s[2:]
    k = scale / max(np.max(np.abs(hy)), np.max(np.abs(wy)), 1e-300)
    return {"hull_x": hx, "hull_y": hy * k, "wheel_x": L, "wheel_y": wy * k,
            "attach_y": ay * k, "f_n_Hz": float(m["f_n_Hz"][mode]),
            "zeta": float(m["zeta"][mode]), "label": m["label"][mode]}


def overdamped_stations(params: "VehicleParams | str | None" = None) -> dict:
    """Which stations' wheels move in the overdamped (real-eigenvalue) motions.

    For each real eigenvalue of :func:`trackmodel.model.modal_analysis` the eigenvector's
    displacement part is weighted by the mass of each coordinate (``M |shape|^2``, as
    :func:`modes`); a station is named when its wheel holds more than :data:`DOMINANT_SHARE` of
    that share in at least one real eigenvector.  (Two symmetric stations may share one
    eigenvector, so the union over the eigenvectors is what is reported.)

    Parameters
    ----------
    params : VehicleParams, name, or None
        Parameter set (see :func:`trackmodel.params.load_params`; SI units); ``None`` for the
        reference set.

    Returns
    -------
    dict
        ``real_eigenvalues`` (n_real,) [1/s], ascending (as ``modal_analysis``);
        ``stations`` sorted list of 0-based station indices (0 = station 1); ``hull_share``
        the largest share of the hull (bounce + pitch) in a real eigenvector [-] (0 when there
        is none).
    """
    p = load_params(params)
    real = modal_analysis(p)["real_eigenvalues"]
    lam, vec = np.linalg.eig(state_space(p).A)
    is_real = np.abs(lam.imag) <= 1e-9 * np.maximum(np.abs(lam), 1e-300)
    mass = np.array([p.M_o, p.J_o, *p.M_w])
    stations, hull = set(), 0.0
    for j in np.where(is_real)[0]:
        e = mass * np.abs(vec[0::2, j]) ** 2
        e = e / e.sum()
        stations.update(int(i) for i in np.where(e[2:] > DOMINANT_SHARE)[0])
        hull = max(hull, float(e[0] + e[1]))
    return {"real_eigenvalues": real, "stations": sorted(stations), "hull_share": hull}


# -- transfer functions ----------------------------------------------------------------------
def _output_rows(outputs: Sequence[str]) -> list[int]:
    rows = []
    for nm in outputs:
        if nm not in OUTPUT_NAMES:
            raise rule_error("outputs", f"unknown output {nm!r}", ', '.join(OUTPUT_NAMES))
        rows.append(OUTPUT_NAMES.index(nm))
    return rows


def _check_freq(f) -> np.ndarray:
    f = np.atleast_1d(np.asarray(f, float))
    if f.ndim != 1 or not np.all(np.isfinite(f)) or np.any(f < 0):
        raise ValueError("f: expected a 1-D array of finite frequencies >= 0 Hz")
    return f


def station_responses(params, f, outputs: Sequence[str] = ("y_o_ddot",)) -> np.ndarray:
    """Response of outputs to a unit harmonic road height under each station alone.

    Parameters
    ----------
    params : VehicleParams, name, or sequence of them
        Parameter set(s) (see :func:`trackmodel.params.load_params`; SI units); ``None`` for
        the reference set.
    f : array_like (n_f,)
        Frequencies [Hz], >= 0.
    outputs : sequence of str
        Output names of :data:`trackmodel.model.OUTPUT_NAMES`.

    Returns
    -------
    ndarray (n_params, n_outputs, 5, n_f), complex
        ``H_i(j 2 pi f)`` in output unit per metre of road height (e.g. (m/s^2)/m), with the
        rate input ``j w a_i`` included (module docstring).
    """
    plist = _plist(params)
    f = _check_freq(f)
    rows = _output_rows(outputs)
    s = 2j * np.pi * f
    out = np.empty((len(plist), len(rows), N_STATIONS, f.size), complex)
    cache: dict = {}
    for ip, p in enumerate(plist):
        if p in cache:
            out[ip] = cache[p]
            continue
        ss = state_space(p)
        C, D = ss.C[rows], ss.D[rows]
        try:                          # the one accuracy test of a modal basis
            lam, V, Vinv = decompose(ss.A)[:3]
            ok = True
        except SolverError:
            ok = False
        if ok:
            CV = C @ V                            # (n_out, nx)
            Bm = Vinv @ ss.B                      # (nx, 10)
            res = 1.0 / (s[:, None] - lam[None, :])   # (n_f, nx)
            # einsum (not matmul): these products are tiny, and multithreaded BLAS on tiny
            # complex products is slower than a plain loop on a busy machine
            Hu = np.einsum("om,fm,mk->okf", CV, res, Bm)
            Hu = Hu + D[:, :, None]
        else:
            M = s[:, None, None] * np.eye(ss.A.shape[0])[None] - ss.A[None]
            X = np.linalg.solve(M, np.broadcast_to(ss.B, (f.size,) + ss.B.shape))
            Hu = np.einsum("ox,fxk->okf", C, X) + D[:, :, None]
        H = Hu[:, 0::2, :] + s[None, None, :] * Hu[:, 1::2, :]
        cache[p] = H
        out[ip] = H
    return out


def _check_speeds(speed_mps) -> np.ndarray:
    v = np.atleast_1d(np.asarray(speed_mps, float))
    if v.ndim != 1 or not np.all(np.isfinite(v)) or np.any(v <= 0):
        raise field_error("speed_mps", speed_mps, "finite speeds > 0 m/s")
    return v


def _combine_outputs(H: np.ndarray, outputs: Sequence[str], x_d: float | None) -> np.ndarray:
    """(n_p, n_out, ...) -> (n_p, ...) : the single output, or y_o_ddot + x_d theta_ddot."""
    if x_d is None:
        return H[:, 0]
    return H[:, 0] + float(x_d) * H[:, 1]


def _outputs_for(output: str, x_d: float | None) -> tuple[str, ...]:
    if x_d is None:
        return (output,)
    if not math.isfinite(float(x_d)):
        raise field_error("x_d", x_d, "finite (or None for the centroid)", unit="m")
    if output != "y_o_ddot":
        raise ValueError(f"output: x_d applies to 'y_o_ddot' only, got {output!r}")
    return ("y_o_ddot", "theta_ddot")


def transmissibility(params, f, speed_mps, output: str = "y_o_ddot",
                     x_d: float | None = None) -> np.ndarray:
    """Response to the road height met by station 1, including wheel-base filtering.

    ``H(j w; V) = sum_i H_i(j w) exp(-j w (L_1 - L_i) / V)`` (module docstring).

    Parameters
    ----------
    params : VehicleParams, name, or sequence of them
        Parameter set(s) (see :func:`trackmodel.params.load_params`; SI units); ``None`` for
        the reference set.
    f : array_like (n_f,)
        Frequencies [Hz], >= 0.
    speed_mps : float or array (n_V,)
        Speeds [m/s], finite and > 0.
    output : str
        Output name of :data:`trackmodel.model.OUTPUT_NAMES` (default ``'y_o_ddot'``, hull
        vertical acceleration, (m/s^2) per m of road height); must be ``'y_o_ddot'`` when
        ``x_d`` is given.
    x_d : float, optional
        If given, the acceleration at ``x_d`` [m] ahead of the centroid
        (``y_o'' + x_d theta''``, :func:`trackmodel.comfort.driver_accel`).

    Returns
    -------
    ndarray (n_params, n_V, n_f)
        Complex response, in output unit per metre of road height (e.g. (m/s^2)/m).
    """
    plist = _plist(params)
    f = _check_freq(f)
    V = _check_speeds(speed_mps)
    H = _combine_outputs(station_responses(plist, f, _outputs_for(output, x_d)),
                         _outputs_for(output, x_d), x_d)          # (n_p, 5, n_f)
    w = 2 * np.pi * f
    out = np.empty((len(plist), V.size, f.size), complex)
    for ip, p in enumerate(plist):
        ph = np.exp(-1j * w[None, None, :] * station_offsets(p.L)[None, :, None] / V[:, None, None])
        out[ip] = np.einsum("sf,vsf->vf", H[ip], ph)
    return out


# -- spectral route --------------------------------------------------------------------------
def _hat_weights(x: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Weights W (n_lo, n_x) with sum_j W_j g_j = int_lo^hi of the linear interpolant of g."""
    x = np.asarray(x, float)
    lo = np.atleast_1d(lo)[:, None]
    hi = np.atleast_1d(hi)[:, None]
    W = np.zeros((lo.shape[0], x.size))
    # left half of hat j lives on [x_{j-1}, x_j] (j >= 1), rising 0 -> 1
    xl, xr = x[:-1][None, :], x[1:][None, :]
    h = xr - xl
    a = np.clip(lo, xl, xr)
    b = np.clip(hi, xl, xr)
    W[:, 1:] += ((b - xl) ** 2 - (a - xl) ** 2) / (2 * h)
    # right half of hat j lives on [x_j, x_{j+1}] (j <= n-2), falling 1 -> 0
    W[:, :-1] += ((xr - a) ** 2 - (xr - b) ** 2) / (2 * h)
    return W


@dataclass
class SpectralRide:
    """Spectral ride evaluator for a batch of parameter sets on an ISO 8608 road.

    Built once (station responses on a shared log-frequency grid, the expensive part), then
    evaluated at any speeds, cheaply, by :meth:`evaluate`.  Use :func:`spectral_ride` for a
    one-off evaluation.

    Parameters
    ----------
    params : sequence of VehicleParams
        Parameter sets (SI units; a single set, name or ``None`` is accepted too).
    road_class : 'A'..'H' or float
        ISO 8608 class letter, or ``Gd(n0)`` [m^3] > 0 (default ``'D'``).
    v_range : (v_lo, v_hi)
        Speeds [m/s] the grid must serve.
    x_d : float or None
        Driver position ahead of the centroid [m] (None: the centroid, ``y_o_ddot``).
    n_band : (n_min, n_max)
        Spatial-frequency band [cycles/m] (default the ISO 8608 band).
    n_per_decade : int
        Frequency-grid density [points per decade] (default 400).
    output : str
        Output name (default ``'y_o_ddot'``; must be ``'y_o_ddot'`` when ``x_d`` is given).
    """

    params: list
    road_class: "str | float" = "D"
    v_range: tuple = (0.5, 45.0)
    x_d: float | None = None
    n_band: tuple = N_BAND
    n_per_decade: int = 400
    output: str = "y_o_ddot"

    def __post_init__(self):
        self.params = _plist(self.params)
        self.gd0 = gd_n0(self.road_class)
        n_min, n_max = self.n_band
        if not (0 < n_min < n_max):
            raise field_error("n_band", self.n_band, "0 < n_min < n_max cycles/m")
        v_lo, v_hi = (float(v) for v in self.v_range)
        if not (0 < v_lo <= v_hi and math.isfinite(v_hi)):
            raise field_error("v_range", self.v_range, "0 < v_lo <= v_hi", unit="m/s")
        f_lo, f_hi = v_lo * n_min, v_hi * n_max
        n = max(int(math.ceil(self.n_per_decade * math.log10(f_hi / f_lo))), 8) + 1
        self.f = np.geomspace(f_lo, f_hi, n)
        outs = _outputs_for(self.output, self.x_d)
        self.H = _combine_outputs(station_responses(self.params, self.f, outs), outs, self.x_d)
        self.delays = station_offsets([p.L for p in self.params])            # (n_p, 5)
        self._gain = {None: np.ones(self.f.size),
                      "Wk": comfort.weighting_gain("Wk", self.f) ** 2,
                      "Wd": comfort.weighting_gain("Wd", self.f) ** 2,
                      "absorbed": comfort.absorbed_power_gain(self.f)}

    def evaluate(self, speed_mps, weighting: str | None = "absorbed",
                 cases: np.ndarray | None = None) -> np.ndarray:
        """Weighted RMS [m/s^2] (``weighting`` None, 'Wk', 'Wd') or absorbed power [W]
        (``'absorbed'``) at the given speeds.

        ``speed_mps``: array (n_V,) evaluated for every parameter set -> (n_p, n_V); or, with
        ``cases`` (m,) indices into ``params``, one speed per case -> (m,).
        """
        if weighting not in self._gain:
            raise field_error("weighting", weighting, "None, 'Wk', 'Wd', 'absorbed'")
        V = _check_speeds(speed_mps)
        v_lo, v_hi = self.v_range
        if np.any(V < v_lo * (1 - 1e-12)) or np.any(V > v_hi * (1 + 1e-12)):
            raise ValueError(f"speed_mps: outside the grid's v_range [{v_lo:g}, {v_hi:g}] m/s")
        n_min, n_max = self.n_band
        lnf = np.log(self.f)
        w = 2 * np.pi * self.f
        gain = self._gain[weighting]

        def spectral_weight(vv):
            # S_a(f) df = |H|^2 Gd(f/V)/V df and df = f dln f; exact hat-weights in ln f
            Wt = _hat_weights(lnf, np.log(vv * n_min), np.log(vv * n_max))
            return (gain[None, :] * road_psd(self.f[None, :] / vv[:, None], self.gd0)
                    / vv[:, None] * self.f[None, :] * Wt)

        shared = bool(np.all(self.delays == self.delays[:1]))
        if cases is None and shared:
            # one phase table and one weight per speed, shared by every parameter set
            out = np.empty((len(self.params), V.size))
            for j, v in enumerate(V):
                ph = np.exp(-1j * w[None, :] * self.delays[0][:, None] / v)       # (5, n_f)
                Hv = np.einsum("psf,sf->pf", self.H, ph)
                out[:, j] = np.einsum("pf,f->p", np.abs(Hv) ** 2,
                                      spectral_weight(np.array([v]))[0])
            out = out.ravel()
        else:
            if cases is None:
                idx = np.repeat(np.arange(len(self.params)), V.size)
                VV = np.tile(V, len(self.params))
            else:
                idx = np.asarray(cases, int)
                VV = np.broadcast_to(V, idx.shape).astype(float)
            out = np.empty(idx.size)
            step = 256
            if not hasattr(self, "_HriD"):
                self._HriD = (np.ascontiguousarray(self.H.real),
                              np.ascontiguousarray(self.H.imag),
                              np.ascontiguousarray(self.delays, dtype=float))
            Hr, Hi, dl = self._HriD
            for s0 in range(0, idx.size, step):
                ii, vv = idx[s0:s0 + step], VV[s0:s0 + step]
                # one weight row per distinct speed (a sweep's cases share their speeds; the
                # rows are computed row by row, so the same numbers)
                u, inv = np.unique(vv, return_inverse=True)
                # the sum compiled: no (cases, 5, n_f) phase table
                _kernel.ride_power(Hr, Hi, np.ascontiguousarray(ii, dtype=np.int64), dl,
                                   np.ascontiguousarray(vv, dtype=float), w,
                                   spectral_weight(u)[inv.ravel()], out[s0:s0 + step])
        if weighting != "absorbed":
            out = np.sqrt(out)
        return out.reshape(len(self.params), V.size) if cases is None else out


def spectral_ride(params, speed_mps, road_class: "str | float" = "D",
                  weighting: str | None = "absorbed", x_d: float | None = None,
                  n_band: tuple = N_BAND, n_per_decade: int = 400) -> np.ndarray:
    """Ride metric on an ISO 8608 road by the spectral route (module docstring).

    Parameters
    ----------
    params : VehicleParams, name, or sequence of them
        Parameter set(s) (see :func:`trackmodel.params.load_params`; SI units); ``None`` for
        the reference set.
    speed_mps : float or array (n_V,)
        Speeds [m/s], finite and > 0.
    road_class : 'A'..'H' or float
        ISO 8608 class letter, or ``Gd(n0)`` [m^3] > 0 (default ``'D'``).
    weighting : {'absorbed', None, 'Wk', 'Wd'}
        ``'absorbed'`` (default): Pradko-Lee absorbed power; ``None``: unweighted RMS; ``'Wk'``
        or ``'Wd'``: ISO 2631-1 weighted RMS.
    x_d : float, optional
        Driver position ahead of the hull centroid [m]; the acceleration there is
        ``y_o'' + x_d theta''`` (:func:`trackmodel.comfort.driver_accel`).  ``None`` (default):
        the centroid, ``y_o_ddot``.
    n_band : (float, float)
        Spatial-frequency band ``(n_min, n_max)`` [cycles/m], ``0 < n_min < n_max`` (default the
        ISO 8608 band 0.011..2.83).
    n_per_decade : int
        Frequency-grid density [points per decade], an integer >= 1 (default 400, module
        docstring).

    Returns
    -------
    ndarray (n_params, n_V)
        Absorbed power [W] for ``weighting='absorbed'``; RMS acceleration [m/s^2] for None
        (unweighted), ``'Wk'`` or ``'Wd'``.
    """
    V = _check_speeds(speed_mps)
    ev = SpectralRide(_plist(params), road_class, (float(V.min()), float(V.max())), x_d,
                      n_band, n_per_decade)
    return ev.evaluate(V, weighting)


def ride_limited_speed(params, road_class: "str | float" = "D",
                       limit_w: float = comfort.RIDE_LIMIT_W, x_d: float | None = None,
                       v_min: float = 1.0 / 3.6, v_max: float = MAX_SPEED_MPS,
                       n_sweep: int = 40, xtol: float = 1e-4, n_band: tuple = N_BAND,
                       n_per_decade: int = 400) -> dict:
    """NRMM ride-limited speed: the lowest speed at which absorbed power reaches ``limit_w``.

    Spectral route on an ISO 8608 road.  A geometric sweep of ``n_sweep`` speeds in
    ``[v_min, v_max]`` brackets the first crossing for every parameter set at once; a batched
    Illinois (safeguarded false position) iteration then refines each to ``xtol`` m/s
    (:func:`trackmodel.search.first_crossing`).

    Parameters
    ----------
    params : VehicleParams, name, or sequence of them
        Parameter set(s) (see :func:`trackmodel.params.load_params`; SI units); ``None`` for
        the reference set.
    road_class : 'A'..'H' or float
        ISO 8608 class letter, or ``Gd(n0)`` [m^3] > 0 (default ``'D'``).
    limit_w : float
        Absorbed-power limit [W], finite and > 0 (default :data:`trackmodel.comfort.RIDE_LIMIT_W`,
        6 W).
    x_d : float, optional
        Driver position ahead of the hull centroid [m]; the acceleration there is
        ``y_o'' + x_d theta''`` (:func:`trackmodel.comfort.driver_accel`).  ``None`` (default):
        the centroid, ``y_o_ddot``.
    v_min, v_max : float
        Speed range [m/s], ``0 < v_min < v_max`` (default 1 to 150 km/h).
    n_sweep : int
        Number of sweep speeds (geometric spacing), an integer >= 2 (default 40).
    xtol : float
        Tolerance of the refined speed [m/s] (default 1e-4).
    n_band : (float, float)
        Spatial-frequency band ``(n_min, n_max)`` [cycles/m], ``0 < n_min < n_max`` (default the
        ISO 8608 band 0.011..2.83).
    n_per_decade : int
        Frequency-grid density [points per decade], an integer >= 1 (default 400, module
        docstring).

    Returns
    -------
    trackmodel.search.Crossing
        Arrays (n_params,): ``speed_mps`` [m/s] (NaN where not reached by ``v_max``),
        ``found``, ``below_at_v_min`` (False: already over the limit at ``v_min``),
        ``bracket_lo``, ``bracket_hi`` [m/s]; ``outcome(j)`` the censored value [m/s].
    """
    plist = _plist(params)
    check_number(limit_w, "limit_w", lo=0.0, unit="W")
    if not (0 < v_min < v_max and math.isfinite(v_max)):
        raise field_error("v_min, v_max", (v_min, v_max), "0 < v_min < v_max", unit="m/s")
    ev = SpectralRide(plist, road_class, (v_min, v_max), x_d, n_band, n_per_decade)

    def g(idx, v):
        return np.log(ev.evaluate(v, "absorbed", cases=idx) / limit_w)

    return first_crossing(g, len(plist), v_min, v_max, n_sweep=n_sweep, xtol=xtol,
                          spacing="geometric")


# -- the time-domain route -------------------------------------------------------------------
def time_domain_ride(params, road, speed_mps, t_settle: float = 5.0, t_measure: float = 20.0,
                   dt: float = 2e-3, x_d: float | None = None, method: str = "fft") -> dict:
    """Ride metrics from the exact time response to a road profile (batched over speeds).

    The response is simulated for ``t_settle + t_measure`` s from rest, filtered over the whole
    record (:func:`trackmodel.comfort.apply_filter`), and averaged over the last ``t_measure``
    s only, so that the start-up transient is left out.

    Parameters
    ----------
    params : VehicleParams, name, or sequence of them
        Parameter set(s) (see :func:`trackmodel.params.load_params`; SI units); ``None`` for
        the reference set.
    road : RoadProfile
        Road height over distance [m] (e.g. :func:`trackmodel.roughness.iso8608_profile`).
    speed_mps : float or array (n_V,)
        Speeds [m/s], finite and > 0; broadcast against ``params``.
    t_settle : float
        Time left out at the start [s], finite and >= 0 (default 5 s).
    t_measure : float
        Averaging window after ``t_settle`` [s], finite and > 0 (default 20 s).
    dt : float
        Output step of the simulation [s] (default 2 ms, i.e. 500 Hz sampling).
    x_d : float, optional
        Driver position ahead of the hull centroid [m]; the acceleration there is
        ``y_o'' + x_d theta''`` (:func:`trackmodel.comfort.driver_accel`).  ``None`` (default):
        the centroid, ``y_o_ddot``.
    method : {'fft', 'bilinear'}
        Discretisation of the weighting filters (:func:`trackmodel.comfort.apply_filter`;
        default ``'fft'``).

    Returns
    -------
    dict of arrays (n_cases,)
        ``rms`` unweighted, ``Wk`` and ``Wd`` weighted RMS [m/s^2], ``absorbed`` absorbed power
        [W], ``vdv_Wk`` VDV over the measuring window [m/s^1.75], ``peak`` max ``|a|``
        [m/s^2] in the window; and ``speed_mps``.
    """
    from .solver import simulate

    check_number(t_settle, "t_settle", lo=0.0, lo_open=False, unit="s")
    check_number(t_measure, "t_measure", lo=0.0, unit="s")
    V = _check_speeds(speed_mps)
    outs = ["y_o_ddot"] if x_d is None else ["y_o_ddot", "theta_ddot"]
    resp = simulate(params, road, V, t_end=t_settle + t_measure, dt=dt, outputs=outs)
    a = resp["y_o_ddot"] if x_d is None else comfort.driver_accel(
        resp["y_o_ddot"], resp["theta_ddot"], x_d)
    fs = 1.0 / dt
    keep = resp.t >= t_settle - 1e-12
    out = {"speed_mps": resp.speed_mps, "rms": np.sqrt(np.mean(a[:, keep] ** 2, axis=1))}
    for wname in ("Wk", "Wd"):
        aw = comfort.weighted(a, fs, wname, method)[:, keep]
        out[wname] = np.sqrt(np.mean(aw ** 2, axis=1))
        if wname == "Wk":
            out["vdv_Wk"] = (np.sum(aw ** 4, axis=1) / fs) ** 0.25
    y = comfort.apply_filter(a * comfort.FT_PER_M, fs, "absorbed", method)[:, keep]
    out["absorbed"] = np.mean(y * y, axis=1)
    out["peak"] = np.abs(a[:, keep]).max(axis=1)
    return out

r"""Ride-quality metrics: ISO 2631-1 frequency weightings, VDV/MTVV, absorbed power, NRMM limits.

Everything here works on sampled accelerations ``a`` [m/s^2] at a sampling rate ``fs`` [Hz], with
time on the **last** axis (so a whole batch of cases, shape ``(n_cases, n_t)``, is one call).

Frequency weightings (ISO 2631-1:1997, Annex A)
-----------------------------------------------
Each weighting is the product of analog transfer functions in :math:`p = j\omega`
(:math:`\omega_i = 2\pi f_i`):

.. math::

   H_h &= \frac{1}{1 + \sqrt2\,\omega_1/p + (\omega_1/p)^2}
        \quad\text{(band limit, high pass)}, &
   H_l &= \frac{1}{1 + \sqrt2\,p/\omega_2 + (p/\omega_2)^2}
        \quad\text{(band limit, low pass)},\\
   H_t &= \frac{1 + p/\omega_3}{1 + p/(Q_4\omega_4) + (p/\omega_4)^2}
        \quad\text{(a-v transition)}, &
   H_s &= \frac{1 + p/(Q_5\omega_5) + (p/\omega_5)^2}{1 + p/(Q_6\omega_6) + (p/\omega_6)^2}
          \left(\frac{\omega_5}{\omega_6}\right)^2 \quad\text{(upward step)}.

``Wk`` (vertical, seated/standing, z axis): f1 = 0.4 Hz, f2 = 100 Hz (second-order Butterworth,
Q = 1/sqrt 2), f3 = f4 = 12.5 Hz, Q4 = 0.63, f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91.
``Wd`` (horizontal): the same band limits, f3 = f4 = 2.0 Hz, Q4 = 0.63, no upward step.
The gains this gives agree with the tabulated weightings of ISO 2631-1 (e.g. Wk: 0.482 at 1 Hz,
1.039 at 5 Hz; Wd: 1.011 at 1 Hz) to the table's three digits (``tests/test_comfort.py``).

Absorbed power (Pradko and Lee; the NRMM ride criterion)
--------------------------------------------------------
The vertical acceleration in **ft/s^2** is passed through

.. math:: H_{ap}(s) = \frac{14.5\,s\,(s + 44)}{(s + 63)(s^2 + 24 s + 750)}

and the mean square of the result is the absorbed power in **watts**.  The NRMM ride-limited
speed is the speed at which it reaches :data:`RIDE_LIMIT_W` = 6 W; the NRMM obstacle-crossing
limit is a peak acceleration of :data:`OBSTACLE_LIMIT_G` = 2.5 g.

Applying the analog filters to sampled signals
----------------------------------------------
``method="fft"`` (default): frequency-domain filtering.  The record is zero-padded by the time
the slowest pole of the filter needs to decay by ``e^-40`` (for Wk: 22.5 s), transformed,
multiplied by the analog response :math:`H(j2\pi f_k)` at each FFT bin and transformed back.  This
is the analog (causal) response to the band-limited interpolation of the samples, with no
frequency warping: the gain is exact at every frequency below Nyquist.  (Where the record stops
abruptly, sampling the analog response in frequency rings over a few samples before the end, at
about 1e-4 of the signal for a sine at fs = 200 Hz; ``tests/test_comfort.py``.)  ``periodic=True`` skips
the padding and treats the record as one period of a periodic signal (exact steady state, no
start-up transient: a sine with an integer number of periods gives exactly
:math:`|W(j\omega)|A/\sqrt2`).

``method="bilinear"``: a causal IIR cascade, each analog section mapped by the bilinear
transform **pre-warped at its own corner frequency** (f1, f2, f4, sqrt(f5 f6); for absorbed power
sqrt(750) rad/s and 63 rad/s), so that every corner is placed exactly.  The residual gain error
(measured against the analog response, ``tests/test_comfort.py``) at fs = 1000 Hz is below
0.1 % up to 20 Hz, 0.8 % up to 50 Hz, 2.1 % at 80 Hz and 3.3 % at 100 Hz; it scales with
``(f/fs)^2``, so sample at >= 1 kHz or use ``fft``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from ._tools import check_choice, check_number, field_error, first_crossing_sampled, rule_error
from .censored import Censored, above, below, exact
from .params import DEFAULT_DRIVER_X, G

__all__ = [
    "WEIGHTINGS", "FT_PER_M", "RIDE_LIMIT_W", "OBSTACLE_LIMIT_G", "OBSTACLE_LIMIT_MPS2",
    "DRIVER_X_M", "Section", "sections", "frequency_response", "weighting_gain",
    "apply_filter", "weighted", "weighted_rms", "running_rms", "mtvv", "crest_factor", "vdv",
    "absorbed_power", "absorbed_power_gain", "driver_accel", "crossing",
]

FT_PER_M = 1.0 / 0.3048
"""Feet per metre (the absorbed-power filter takes ft/s^2)."""
RIDE_LIMIT_W = 6.0
"""NRMM ride-limited speed criterion: 6 W of absorbed power at the driver."""
OBSTACLE_LIMIT_G = 2.5
"""NRMM obstacle-crossing criterion: 2.5 g peak vertical acceleration at the driver."""
OBSTACLE_LIMIT_MPS2 = OBSTACLE_LIMIT_G * G
"""The obstacle-crossing limit in m/s^2 (2.5 x 9.80665)."""
DRIVER_X_M = DEFAULT_DRIVER_X
"""Default driver position ahead of the hull centroid [m]: the reference set's ``driver_x``
(1.5 m, an assumption: the FV101 driver sits in the front of the 4.4 m hull).  A page takes the
build's own seat, ``VehicleParams.driver_x`` (see :mod:`trackmodel.params`)."""

#: ISO 2631-1:1997 Annex A, Table A.1 (frequencies in Hz).  ``None``: the section is absent.
WEIGHTINGS: dict[str, dict[str, float | None]] = {
    "Wk": {"f1": 0.4, "f2": 100.0, "f3": 12.5, "f4": 12.5, "Q4": 0.63,
           "f5": 2.37, "Q5": 0.91, "f6": 3.35, "Q6": 0.91},
    "Wd": {"f1": 0.4, "f2": 100.0, "f3": 2.0, "f4": 2.0, "Q4": 0.63,
           "f5": None, "Q5": None, "f6": None, "Q6": None},
}
_SQRT2 = math.sqrt(2.0)


@dataclass(frozen=True)
class Section:
    """One analog section ``b(s)/a(s)`` (coefficients highest power first, s in rad/s).

    ``w_warp`` [rad/s] is the frequency at which the bilinear transform is pre-warped.
    """

    b: tuple[float, ...]
    a: tuple[float, ...]
    w_warp: float
    name: str

    def response(self, w: np.ndarray) -> np.ndarray:
        s = 1j * np.asarray(w, float)
        return np.polyval(self.b, s) / np.polyval(self.a, s)


def _w(f: float) -> float:
    return 2.0 * math.pi * f


def sections(weighting: str) -> list[Section]:
    """The analog sections of a weighting: ``'Wk'``, ``'Wd'`` or ``'absorbed'`` (Pradko-Lee).

    Parameters
    ----------
    weighting : {'Wk', 'Wd', 'absorbed'}
        ISO 2631-1 Annex A weighting (``'Wk'`` vertical, ``'Wd'`` horizontal; s in rad/s), or
        the Pradko-Lee absorbed-power filter (input in ft/s^2).

    Returns
    -------
    list of Section
        Their product is the transfer function (ISO 2631-1 Annex A; Pradko & Lee for absorbed
        power, which takes acceleration in ft/s^2).
    """
    if weighting == "absorbed":
        return [Section((14.5, 14.5 * 44.0, 0.0), (1.0, 24.0, 750.0), math.sqrt(750.0),
                        "pradko-lee second order"),
                Section((1.0,), (1.0, 63.0), 63.0, "pradko-lee first order")]
    c = _weighting_constants(weighting)
    w1, w2, w3, w4 = _w(c["f1"]), _w(c["f2"]), _w(c["f3"]), _w(c["f4"])
    out = [
        # H_h = p^2 / (p^2 + sqrt2 w1 p + w1^2)
        Section((1.0, 0.0, 0.0), (1.0, _SQRT2 * w1, w1 * w1), w1, "high pass"),
        # H_l = w2^2 / (p^2 + sqrt2 w2 p + w2^2)
        Section((w2 * w2,), (1.0, _SQRT2 * w2, w2 * w2), w2, "low pass"),
        # H_t = (1 + p/w3) / (1 + p/(Q4 w4) + p^2/w4^2) = (w4^2/w3)(p + w3) / (p^2 + w4/Q4 p + w4^2)
        Section((w4 * w4 / w3, w4 * w4), (1.0, w4 / c["Q4"], w4 * w4), w4, "a-v transition"),
    ]
    if c["f5"] is not None:
        w5, w6 = _w(c["f5"]), _w(c["f6"])
        # H_s = (1 + p/(Q5 w5) + p^2/w5^2) / (1 + p/(Q6 w6) + p^2/w6^2) * (w5/w6)^2
        #     = (p^2 + w5/Q5 p + w5^2) / (p^2 + w6/Q6 p + w6^2)
        out.append(Section((1.0, w5 / c["Q5"], w5 * w5), (1.0, w6 / c["Q6"], w6 * w6),
                           math.sqrt(w5 * w6), "upward step"))
    return out


def _weighting_constants(weighting: str) -> dict:
    check_choice(weighting, "weighting", WEIGHTINGS)
    return WEIGHTINGS[weighting]


def _check_name(weighting: str) -> None:
    if weighting != "absorbed":
        _weighting_constants(weighting)


def frequency_response(weighting: str, f) -> np.ndarray:
    """Complex analog response ``H(j 2 pi f)`` of a weighting at frequencies ``f`` [Hz].

    Parameters
    ----------
    weighting : {'Wk', 'Wd', 'absorbed'}
        ``'Wk'``, ``'Wd'`` (ISO 2631-1 Annex A, dimensionless) or ``'absorbed'``
        (Pradko-Lee, W per (ft/s^2)^2 when squared).
    f : array_like
        Frequency [Hz].

    Returns
    -------
    ndarray
        Complex response, same shape as ``f`` ([-] for ``'Wk'``/``'Wd'``).
    """
    _check_name(weighting)
    w = 2.0 * np.pi * np.asarray(f, float)
    h = np.ones(w.shape, complex)
    for sec in sections(weighting):
        h = h * sec.response(w)
    return h


def weighting_gain(weighting: str, f) -> np.ndarray:
    """``|W(j 2 pi f)|`` of an ISO 2631-1 weighting (``'Wk'`` or ``'Wd'``) at ``f`` [Hz].

    Parameters
    ----------
    weighting : {'Wk', 'Wd', 'absorbed'}
        ISO 2631-1 Annex A weighting (``'absorbed'`` is accepted too and gives the modulus of
        the Pradko-Lee filter, see :func:`frequency_response`).
    f : array_like
        Frequency [Hz].

    Returns
    -------
    ndarray
        Gain [-], same shape as ``f``.
    """
    return np.abs(frequency_response(weighting, f))


def absorbed_power_gain(f) -> np.ndarray:
    """Absorbed power per unit mean-square acceleration at ``f`` [Hz]: ``|H_ap(j 2 pi f)|^2
    FT_PER_M^2`` [W per (m/s^2)^2].  A sine of amplitude ``A`` m/s^2 absorbs ``gain A^2 / 2`` W;
    a random acceleration of one-sided PSD ``S_a(f)`` absorbs ``int gain S_a df``.

    Parameters
    ----------
    f : array_like
        Frequency [Hz].

    Returns
    -------
    ndarray
        Gain [W per (m/s^2)^2], same shape as ``f``.
    """
    return np.abs(frequency_response("absorbed", f)) ** 2 * FT_PER_M ** 2


# -- applying the filters --------------------------------------------------------------------
def _check_signal(a, fs, name: str = "a") -> tuple[np.ndarray, float]:
    a = np.asarray(a, dtype=float)
    if a.ndim == 0 or a.shape[-1] < 2:
        raise ValueError(f"{name}: expected samples along the last axis (at least 2), got shape "
                         f"{a.shape}")
    if not np.all(np.isfinite(a)):
        raise rule_error(name, "contains NaN or infinite values", "finite numbers")
    fs = check_number(fs, "fs", lo=0.0, unit="Hz")
    return a, fs


def _slowest_time_constant(secs: Sequence[Section]) -> float:
    tau = 0.0
    for sec in secs:
        poles = np.roots(sec.a)
        tau = max(tau, float(np.max(1.0 / -poles.real)))
    return tau


def apply_filter(a, fs: float, weighting: str, method: str = "fft",
                 periodic: bool = False) -> np.ndarray:
    """Filter sampled signals by a weighting's analog transfer function.

    Parameters
    ----------
    a : array_like (..., n_t)
        Signal(s), time on the last axis, sampled at ``fs``: acceleration [m/s^2] for
        ``'Wk'``/``'Wd'``, [ft/s^2] for ``'absorbed'`` (at least 2 samples, all finite).
    fs : float
        Sampling rate [Hz], finite and > 0.
    weighting : {'Wk', 'Wd', 'absorbed'}
        ISO 2631-1 Annex A weighting, or the Pradko-Lee absorbed-power filter.
    method : {'fft', 'bilinear'}
        Discretisation (module docstring): frequency-domain filtering with the exact analog
        response (default), or a pre-warped bilinear IIR cascade.
    periodic : bool
        ``fft`` only: treat the record as one period (no zero padding, no start-up transient).

    Returns
    -------
    ndarray (..., n_t)
        Filtered signal, in the unit of ``a`` (times the filter's unit).
    """
    a, fs = _check_signal(a, fs)
    _check_name(weighting)
    secs = sections(weighting)
    if method == "fft":
        n = a.shape[-1]
        pad = 0 if periodic else int(math.ceil(40.0 * _slowest_time_constant(secs) * fs))
        nfft = n + pad
        if not periodic:
            nfft = 1 << int(math.ceil(math.log2(max(nfft, 2))))
        f = np.fft.rfftfreq(nfft, 1.0 / fs)
        h = frequency_response(weighting, f)
        if nfft % 2 == 0:   # the Nyquist bin of a real signal must stay real
            h[-1] = h[-1].real
        y = np.fft.irfft(np.fft.rfft(a, nfft, axis=-1) * h, nfft, axis=-1)
        return y[..., :n]
    if method == "bilinear":
        # local import, measured: scipy.signal costs about 1.5 s (python -X importtime, after
        # this module's 8 ms); only this optional method needs it
        from scipy.signal import bilinear, lfilter

        y = a
        for sec in secs:
            k = sec.w_warp / math.tan(sec.w_warp / (2.0 * fs))   # pre-warped s = k (z-1)/(z+1)
            if not math.isfinite(k) or sec.w_warp / (2.0 * fs) >= math.pi / 2:
                raise rule_error("fs", f"{fs:g} Hz is too low for the bilinear {sec.name} section "
                                 f"(corner {sec.w_warp / (2 * math.pi):g} Hz)",
                                 f"fs > {sec.w_warp / math.pi:g} Hz")
            bz, az = bilinear(sec.b, sec.a, fs=k / 2.0)
            y = lfilter(bz, az, y, axis=-1)
        return y
    raise field_error("method", method, "'fft' or 'bilinear'")


def weighted(a, fs: float, weighting: str = "Wk", method: str = "fft",
             periodic: bool = False) -> np.ndarray:
    """Frequency-weighted acceleration ``a_w(t)`` [m/s^2] (ISO 2631-1 Annex A); see
    :func:`apply_filter` for the arguments.

    Parameters
    ----------
    a : array_like (..., n_t)
        Acceleration [m/s^2], time on the last axis (at least 2 samples, all finite).
    fs : float
        Sampling rate [Hz], finite and > 0.
    weighting : {'Wk', 'Wd'}
        ISO 2631-1 Annex A weighting: ``'Wk'`` vertical (default), ``'Wd'`` horizontal.
    method : {'fft', 'bilinear'}
        Discretisation of the analog filter (module docstring; default ``'fft'``).
    periodic : bool
        ``fft`` only: treat the record as one period (no zero padding, no start-up transient;
        default False).

    Returns
    -------
    ndarray (..., n_t)
        Weighted acceleration [m/s^2].
    """
    _weighting_constants(weighting)
    return apply_filter(a, fs, weighting, method, periodic)


def _rms(x: np.ndarray) -> np.ndarray:
    return np.sqrt(np.mean(x * x, axis=-1))


def weighted_rms(a, fs: float, weighting: str = "Wk", method: str = "fft",
                 periodic: bool = False) -> np.ndarray:
    """Frequency-weighted RMS acceleration, ISO 2631-1 eq. (1) [m/s^2].

    ``a_w = [ (1/T) int_0^T a_w(t)^2 dt ]^(1/2)`` over the whole record.

    Parameters
    ----------
    a : array_like (..., n_t)
        Acceleration [m/s^2], time on the last axis (at least 2 samples, all finite).
    fs : float
        Sampling rate [Hz], finite and > 0.
    weighting : {'Wk', 'Wd'}
        ISO 2631-1 Annex A weighting: ``'Wk'`` vertical (default), ``'Wd'`` horizontal.
    method : {'fft', 'bilinear'}
        Discretisation of the analog filter (module docstring; default ``'fft'``).
    periodic : bool
        ``fft`` only: treat the record as one period (no zero padding, no start-up transient;
        default False).

    Returns
    -------
    ndarray (...)
        Weighted RMS [m/s^2] per signal.
    """
    return _rms(weighted(a, fs, weighting, method, periodic))


def running_rms(a_w, fs: float, tau: float = 1.0) -> np.ndarray:
    """Running RMS of an (already weighted) signal, ISO 2631-1 eq. (2), linear integration.

    ``a_w(t0) = [ (1/tau) int_{t0 - tau}^{t0} a_w(t)^2 dt ]^(1/2)``, evaluated at every sample
    ``t0 >= tau`` (full windows only; the result has ``n_t - round(tau fs) + 1`` samples).

    Parameters
    ----------
    a_w : array_like (..., n_t)
        Weighted acceleration [m/s^2].
    fs : float
        Sampling rate [Hz].
    tau : float
        Integration time [s]; ISO 2631-1 recommends 1 s.  Between one sample and the record
        length.

    Returns
    -------
    ndarray (..., n_t - round(tau fs) + 1)
        Running RMS [m/s^2].
    """
    a_w, fs = _check_signal(a_w, fs, "a_w")
    check_number(tau, "tau", lo=0.0, unit="s")
    m = int(round(tau * fs))
    if m < 1 or m > a_w.shape[-1]:
        raise rule_error("tau", f"{tau:g} s is {m} samples",
                         f"between 1 sample and the record length ({a_w.shape[-1]} samples)")
    c = np.cumsum(a_w * a_w, axis=-1)
    c = np.concatenate([np.zeros(c.shape[:-1] + (1,)), c], axis=-1)
    ms = (c[..., m:] - c[..., :-m]) / m
    return np.sqrt(np.maximum(ms, 0.0))


def mtvv(a, fs: float, weighting: str = "Wk", tau: float = 1.0, method: str = "fft",
         periodic: bool = False) -> np.ndarray:
    """Maximum transient vibration value, ISO 2631-1 eq. (3): the largest running RMS
    (``tau`` = 1 s) of the weighted acceleration [m/s^2].

    Parameters
    ----------
    a : array_like (..., n_t)
        Acceleration [m/s^2], time on the last axis (at least 2 samples, all finite).
    fs : float
        Sampling rate [Hz], finite and > 0.
    weighting : {'Wk', 'Wd'}
        ISO 2631-1 Annex A weighting: ``'Wk'`` vertical (default), ``'Wd'`` horizontal.
    tau : float
        Integration time of the running RMS [s] (default 1 s, as ISO 2631-1 recommends).
    method : {'fft', 'bilinear'}
        Discretisation of the analog filter (module docstring; default ``'fft'``).
    periodic : bool
        ``fft`` only: treat the record as one period (no zero padding, no start-up transient;
        default False).

    Returns
    -------
    ndarray (...)
        MTVV [m/s^2] per signal.
    """
    aw = weighted(a, fs, weighting, method, periodic)
    return running_rms(aw, fs, tau).max(axis=-1)


def crest_factor(a, fs: float, weighting: str = "Wk", method: str = "fft",
                 periodic: bool = False) -> np.ndarray:
    """Crest factor (ISO 2631-1 clause 6.2.1): max ``|a_w|`` over the weighted RMS [-].

    ISO 2631-1 says the basic (RMS) method is normally sufficient for crest factors up to 9.

    Parameters
    ----------
    a : array_like (..., n_t)
        Acceleration [m/s^2], time on the last axis (at least 2 samples, all finite).
    fs : float
        Sampling rate [Hz], finite and > 0.
    weighting : {'Wk', 'Wd'}
        ISO 2631-1 Annex A weighting: ``'Wk'`` vertical (default), ``'Wd'`` horizontal.
    method : {'fft', 'bilinear'}
        Discretisation of the analog filter (module docstring; default ``'fft'``).
    periodic : bool
        ``fft`` only: treat the record as one period (no zero padding, no start-up transient;
        default False).

    Returns
    -------
    ndarray (...)
        Crest factor [-] per signal (inf or NaN for a zero signal).
    """
    aw = weighted(a, fs, weighting, method, periodic)
    r = _rms(aw)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.abs(aw).max(axis=-1) / r


def vdv(a, fs: float, weighting: str = "Wk", method: str = "fft",
        periodic: bool = False) -> np.ndarray:
    """Fourth-power vibration dose value, ISO 2631-1 eq. (5) [m/s^1.75].

    ``VDV = [ int_0^T a_w(t)^4 dt ]^(1/4)`` (rectangle rule over the samples).

    Parameters
    ----------
    a : array_like (..., n_t)
        Acceleration [m/s^2], time on the last axis (at least 2 samples, all finite).
    fs : float
        Sampling rate [Hz], finite and > 0.
    weighting : {'Wk', 'Wd'}
        ISO 2631-1 Annex A weighting: ``'Wk'`` vertical (default), ``'Wd'`` horizontal.
    method : {'fft', 'bilinear'}
        Discretisation of the analog filter (module docstring; default ``'fft'``).
    periodic : bool
        ``fft`` only: treat the record as one period (no zero padding, no start-up transient;
        default False).

    Returns
    -------
    ndarray (...)
        VDV [m/s^1.75] per signal.
    """
    aw = weighted(a, fs, weighting, method, periodic)
    _, fs = _check_signal(aw, fs)
    return (np.sum(aw ** 4, axis=-1) / fs) ** 0.25


def absorbed_power(a, fs: float, method: str = "fft", periodic: bool = False) -> np.ndarray:
    """Average absorbed power (Pradko & Lee; the NRMM ride criterion) [W].

    The acceleration is converted to ft/s^2, filtered by
    ``H(s) = 14.5 s (s + 44) / ((s + 63)(s^2 + 24 s + 750))`` and its mean square over the record
    is the absorbed power.  Compare with :data:`RIDE_LIMIT_W` (6 W).

    Parameters
    ----------
    a : array_like (..., n_t)
        Vertical acceleration [m/s^2] (at the driver: see :func:`driver_accel`).
    fs : float
        Sampling rate [Hz], finite and > 0.
    method : {'fft', 'bilinear'}
        Discretisation of the analog filter (module docstring; default ``'fft'``).
    periodic : bool
        ``fft`` only: treat the record as one period (no zero padding, no start-up transient;
        default False).

    Returns
    -------
    ndarray (...)
        Absorbed power [W] per signal.
    """
    a, fs = _check_signal(a, fs)
    y = apply_filter(a * FT_PER_M, fs, "absorbed", method, periodic)
    return np.mean(y * y, axis=-1)


def driver_accel(y_o_ddot, theta_ddot, x_d: float = DRIVER_X_M) -> np.ndarray:
    """Vertical acceleration at a point ``x_d`` ahead of the hull centroid [m/s^2].

    Rigid hull, small pitch angles: ``a_d = y_o'' + x_d theta''`` (up positive, pitch nose-up
    positive, ``x_d`` forward positive, so a nose-up pitch acceleration lifts a point ahead).

    Parameters
    ----------
    y_o_ddot : array_like
        Hull vertical acceleration [m/s^2].
    theta_ddot : array_like
        Hull pitch acceleration [rad/s^2], broadcastable with ``y_o_ddot``.
    x_d : float
        Distance ahead of the centroid [m], finite (default :data:`DRIVER_X_M`, an assumption).

    Returns
    -------
    ndarray
        Vertical acceleration at ``x_d`` [m/s^2], the broadcast shape of the inputs.
    """
    x = check_number(x_d, "x_d", unit="m")
    return np.asarray(y_o_ddot, float) + x * np.asarray(theta_ddot, float)


def crossing(x, y, limit: float) -> Censored:
    """The first sampled ``x`` at which ``y`` reaches ``limit``, as a censored value.

    The rule of :func:`trackmodel._tools.first_crossing_sampled` (linear interpolation
    between the bracketing samples), with its two ends named: ``below(x[0])`` where ``y[0]``
    already reaches the limit (the crossing is at or below the lowest sample), ``above(x[-1])``
    where no sample reaches it.

    Parameters
    ----------
    x : array_like (n,)
        Increasing abscissae (e.g. speeds [km/h]; the result is in their unit).
    y : array_like (n,)
        Values at ``x``, in the unit of ``limit``.
    limit : float
        The level to reach.

    Returns
    -------
    Censored
        ``exact(x*)``, ``below(x[0])`` or ``above(x[-1])`` [unit of ``x``].
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    if y[0] >= limit:
        return below(float(x[0]))
    v = first_crossing_sampled(x, y, limit)
    return above(float(x[-1])) if not np.isfinite(v) else exact(float(v))

r"""Random road profiles of the ISO 8608 roughness classes A to H.

ISO 8608 describes a road by the one-sided displacement PSD of its height over spatial frequency
``n`` [cycles/m],

.. math:: G_d(n) = G_d(n_0)\,(n/n_0)^{-w}, \qquad n_0 = 0.1\ \mathrm{cycle/m},\ w = 2,

with the class given by :math:`G_d(n_0)` [m^3]: 16, 64, 256, 1024, 4096, 16384, 65536, 262144
x 1e-6 m^3 for A..H (the geometric mean of each class; the class limits lie a factor 2 either
side).  The classification band is 0.011 <= n <= 2.83 cycles/m (wavelengths 0.35 m to 90 m).

Synthesis (:func:`iso8608_profile`): a sum of cosines on the harmonics ``n_k = k / length`` of
the profile length inside the band, with deterministic amplitudes :math:`\sqrt{2 P_k}`, where
:math:`P_k = \int G_d\,dn` over the harmonic's cell :math:`n_k \pm \Delta n/2` (``Delta n =
1/length``, clipped to the band), and independent phases uniform in ``[0, 2 pi)`` drawn from
``numpy.random.default_rng(seed)``.  The profile is therefore periodic with period ``length``,
its variance over one period is exactly :math:`\int_{n_{min}}^{n_{max}} G_d\,dn`
(:func:`profile_variance`), its periodogram over one period equals the cell average of
:math:`G_d` at every harmonic (within :math:`(\Delta n/2n)^2` of :math:`G_d(n_k)`), and the same
seed gives the same phases for every class: profiles of two classes with
one seed differ only by the factor :math:`\sqrt{G_{d,X}(n_0)/G_{d,Y}(n_0)}` (useful for a linear
model, whose mean-square responses then scale with :math:`G_d(n_0)`).
"""
from __future__ import annotations

import math
from typing import Iterable

import numpy as np

from ._tools import check_int, check_number, field_error, rule_error
from .inputs import RoadProfile

__all__ = ["N0", "WAVINESS", "ISO8608_CLASSES", "N_BAND", "gd_n0", "road_psd",
           "iso8608_profile", "psd_estimate", "fit_gd_n0", "classify", "classes",
           "profile_variance"]

N0 = 0.1
"""Reference spatial frequency n0 [cycles/m] (ISO 8608)."""
WAVINESS = 2.0
"""Exponent w of the ISO 8608 fit Gd(n) = Gd(n0) (n/n0)^-w."""
ISO8608_CLASSES: dict[str, float] = {c: 16e-6 * 4.0 ** i for i, c in enumerate("ABCDEFGH")}
"""Gd(n0) [m^3] of each ISO 8608 class (the geometric mean of the class range)."""
N_BAND = (0.011, 2.83)
"""Spatial-frequency band [cycles/m] over which ISO 8608 classifies a road."""


def gd_n0(road_class: "str | float") -> float:
    """``Gd(n0)`` [m^3] of an ISO 8608 class letter (``'A'`` to ``'H'``) or a value passed through.

    Class values from ISO 8608 (the geometric mean of each class range, :data:`ISO8608_CLASSES`).

    Parameters
    ----------
    road_class : 'A'..'H' or float
        ISO 8608 class letter (case-insensitive), or ``Gd(n0)`` [m^3], finite and > 0.

    Returns
    -------
    float
        ``Gd(n0)`` [m^3] at ``n0 = 0.1`` cycles/m.

    Raises
    ------
    ValueError
        Naming ``road_class``, for an unknown letter or a non-positive value.
    """
    if isinstance(road_class, str):
        key = road_class.strip().upper()
        if key not in ISO8608_CLASSES:
            raise field_error("road_class", road_class,
                              "one of " + ", ".join(ISO8608_CLASSES) + " or Gd(n0) > 0 in m^3")
        return ISO8608_CLASSES[key]
    try:
        v = float(road_class)
    except (TypeError, ValueError):
        raise field_error("road_class", road_class, "A..H or Gd(n0) > 0 in m^3") from None
    if not (math.isfinite(v) and v > 0):
        raise rule_error("road_class", f"got Gd(n0) = {road_class!r}", "finite and > 0 m^3")
    return v


def road_psd(n, road_class: "str | float", w: float = WAVINESS) -> np.ndarray:
    """One-sided displacement PSD ``Gd(n) = Gd(n0) (n/n0)^-w`` [m^3] at ``n`` [cycles/m] > 0.

    The ISO 8608 fit of the module docstring.

    Parameters
    ----------
    n : array_like
        Spatial frequency [cycles/m], every value > 0.
    road_class : 'A'..'H' or float
        ISO 8608 class letter (case-insensitive), or ``Gd(n0)`` [m^3], finite and > 0.
    w : float
        Waviness exponent [-] (ISO 8608: 2, :data:`WAVINESS`).

    Returns
    -------
    ndarray
        ``Gd(n)`` [m^3] (m^2 per cycle/m), same shape as ``n``.
    """
    n = np.asarray(n, float)
    if np.any(~(n > 0)):
        raise ValueError("n: spatial frequencies must be > 0 cycles/m")
    return gd_n0(road_class) * (n / N0) ** (-w)


def _check_band(n_min: float, n_max: float) -> None:
    if not (math.isfinite(n_min) and math.isfinite(n_max) and 0 < n_min < n_max):
        raise field_error("n_min, n_max", (n_min, n_max), "0 < n_min < n_max, finite", unit="cycles/m")


def _psd_integral(g0: float, lo, hi, w: float):
    """int_lo^hi Gd(n0) (n/n0)^-w dn, elementwise (closed form)."""
    lo = np.asarray(lo, float)
    hi = np.asarray(hi, float)
    if abs(w - 1.0) < 1e-12:
        return g0 * N0 * np.log(hi / lo)
    return g0 * N0 ** w * (hi ** (1 - w) - lo ** (1 - w)) / (1 - w)


def profile_variance(road_class: "str | float", n_min: float = N_BAND[0],
                     n_max: float = N_BAND[1], w: float = WAVINESS) -> float:
    """Variance [m^2] of the height in a band: ``int_{n_min}^{n_max} Gd(n) dn`` (closed form).

    For ``w = 2``: ``Gd(n0) n0^2 (1/n_min - 1/n_max)``.

    Parameters
    ----------
    road_class : 'A'..'H' or float
        ISO 8608 class letter (case-insensitive), or ``Gd(n0)`` [m^3], finite and > 0.
    n_min, n_max : float
        Band of spatial frequencies [cycles/m], finite, ``0 < n_min < n_max`` (default the
        ISO 8608 band 0.011..2.83).
    w : float
        Waviness exponent [-] (ISO 8608: 2, :data:`WAVINESS`).

    Returns
    -------
    float
        Variance of the height [m^2].
    """
    _check_band(n_min, n_max)
    return float(_psd_integral(gd_n0(road_class), n_min, n_max, w))


def iso8608_profile(road_class: "str | float", length: float = 200.0, dx: float = 0.02,
                    seed: int = 0, n_min: float = N_BAND[0], n_max: float = N_BAND[1],
                    w: float = WAVINESS, taper: float = 0.0, repeat: int = 1,
                    name: str | None = None) -> RoadProfile:
    """A random profile of an ISO 8608 class as a :class:`~trackmodel.inputs.RoadProfile`.

    Parameters
    ----------
    road_class : 'A'..'H' or float
        ISO 8608 class letter (case-insensitive), or ``Gd(n0)`` [m^3], finite and > 0.
    length : float
        Profile length [m]; also its period and the inverse of the harmonic spacing.
    dx : float
        Sampling step [m]; rounded so that ``length / dx`` is an integer.  The solver
        interpolates linearly between samples, which attenuates a cosine of spatial frequency
        ``n`` by about ``sinc^2(n dx)`` (1.1 % in amplitude at n = 2.83 cycles/m for dx = 2 cm).
        Must resolve the band: ``dx <= 1 / (2 n_max)``.
    seed : int
        Seed of the random phases (``numpy.random.default_rng``), an integer >= 0; fixed
        seed, same profile.
    n_min, n_max : float
        Band of spatial frequencies [cycles/m] (default: the ISO 8608 band 0.011..2.83).
    w : float
        Waviness exponent [-] (ISO 8608: 2, :data:`WAVINESS`).
    taper : float
        Length [m] of a raised-cosine ramp from 0 at both ends (0: none; the ISO PSD is exact
        only without it), so that a vehicle can start on level ground.
    repeat : int
        Number of periods laid end to end, an integer >= 1 (the road is ``repeat * length``
        long; the taper, if any, applies to the ends of the whole road).  A response measured
        over exactly one period in steady state then has the mean square of the spectral sum,
        with no cross terms between harmonics.
    name : str, optional
        Name of the profile, free text used in messages and outputs (default
        ``'iso8608-<class>-seed<seed>'``).

    Returns
    -------
    RoadProfile
        Knots at ``x = 0, dx, ..., length``; ``meta`` holds the class, ``Gd(n0)``, the band,
        the harmonics ``n_k``, amplitudes and phases.
    """
    g0 = gd_n0(road_class)
    _check_band(n_min, n_max)
    check_number(length, "length", lo=0.0, unit="m")
    check_number(dx, "dx", lo=0.0, hi=1.0 / (2.0 * n_max), unit="m",
                 allowed=f"0 < dx <= 1/(2 n_max) = {1.0 / (2.0 * n_max):g} m")
    check_number(taper, "taper", lo=0.0, lo_open=False, unit="m",
                 allowed="0 <= taper <= half the road length")
    check_int(seed, "seed", lo=0, integral_float=False)
    check_int(repeat, "repeat", lo=1, integral_float=False)
    n_x = int(round(length / dx))
    # every harmonic whose cell [k - 1/2, k + 1/2] / length overlaps the band
    k = np.arange(int(math.floor(n_min * length + 0.5)), int(math.ceil(n_max * length - 0.5)) + 1)
    k = k[(k >= 1) & (k < n_x / 2)]
    k = k[np.minimum((k + 0.5) / length, n_max) > np.maximum((k - 0.5) / length, n_min)]
    if k.size == 0:
        raise rule_error("length", f"{length:g} m holds no harmonic k/length in [{n_min:g}, "
                         f"{n_max:g}] cycles/m", "length >= 1/(n_max - n_min)")
    n_k = k / length
    dn = 1.0 / length
    # power of each harmonic: Gd integrated over its cell [n_k - dn/2, n_k + dn/2], clipped to
    # the band, so that the variance is exactly int_{n_min}^{n_max} Gd dn
    lo = np.maximum(n_k - dn / 2, n_min)
    hi = np.minimum(n_k + dn / 2, n_max)
    amp = np.sqrt(2.0 * _psd_integral(g0, lo, hi, w))
    phase = np.random.default_rng(int(seed)).uniform(0.0, 2.0 * np.pi, k.size)
    # z_j = sum_k amp_k cos(2 pi k j / n_x + phase_k), via one inverse real FFT
    X = np.zeros(n_x // 2 + 1, complex)
    X[k] = 0.5 * n_x * amp * np.exp(1j * phase)
    z = np.fft.irfft(X, n_x)
    z = np.append(np.tile(z, int(repeat)), z[0])     # close the last period
    total = length * int(repeat)
    x = np.linspace(0.0, total, n_x * int(repeat) + 1)
    if taper > total / 2:
        raise field_error("taper", taper, "0 <= taper <= half the road length", unit="m")
    if taper > 0:
        ramp = np.clip(np.minimum(x, total - x) / taper, 0.0, 1.0)
        z = z * 0.5 * (1.0 - np.cos(np.pi * ramp))
    label = road_class.upper() if isinstance(road_class, str) else f"{g0:g}"
    return RoadProfile(x, z, name=name or f"iso8608-{label}-seed{seed}",
                       meta={"road_class": label, "gd_n0": g0, "w": w, "n_band": (n_min, n_max),
                             "seed": int(seed), "dx": length / n_x, "taper": taper,
                             "period": length, "repeat": int(repeat),
                             "n_k": n_k, "amplitude": amp, "phase": phase})


def psd_estimate(profile: "RoadProfile | np.ndarray", dx: float | None = None,
                 segment_length: float = 100.0, **welch_kw) -> tuple[np.ndarray, np.ndarray]:
    """Welch estimate of the one-sided displacement PSD of a profile.

    Parameters
    ----------
    profile : RoadProfile or array
        A profile sampled at a uniform step (its knots), or heights [m] with ``dx`` given.
    dx : float, optional
        Sampling step [m] (required for an array; taken from the knots of a RoadProfile).
    segment_length : float
        Welch segment length [m] (Hann window, 50 % overlap, mean removed); the resolution is
        ``1/segment_length`` cycles/m.
    **welch_kw
        Passed to :func:`scipy.signal.welch` (e.g. ``window``, ``noverlap`` in samples);
        ``fs`` and ``nperseg`` are set here and may not be given.

    Returns
    -------
    n : ndarray
        Spatial frequency [cycles/m] (the zero bin dropped).
    G : ndarray
        PSD [m^3], i.e. m^2 per cycle/m, one-sided (integrates to the variance).
    """
    # local import, measured: scipy.signal costs about 1.5 s (python -X importtime, after this
    # module's 5 ms); only this estimate needs it, not the generation of roads
    from scipy.signal import welch

    if isinstance(profile, RoadProfile):
        steps = np.diff(profile.x)
        if steps.size < 1 or not np.allclose(steps, steps[0], rtol=1e-6, atol=0):
            raise ValueError("profile: knots must be uniformly spaced for a PSD estimate")
        dx = float(steps[0])
        z = profile.z
    else:
        z = np.asarray(profile, float)
        check_number(dx, "dx", lo=0.0, unit="m", allowed="finite and > 0 (required for an array)")
    if z.ndim != 1 or z.size < 8:
        raise ValueError("profile: expected a 1-D array of at least 8 heights")
    nper = int(round(segment_length / dx))
    if not (8 <= nper <= z.size):
        raise field_error("segment_length", segment_length,
                          f"between 8 dx and the profile length ({z.size * dx:g} m)", unit="m")
    welch_kw.setdefault("window", "hann")
    welch_kw.setdefault("detrend", "constant")
    n, G = welch(z, fs=1.0 / dx, nperseg=nper, **welch_kw)
    return n[1:], G[1:]


def fit_gd_n0(n, G, n_min: float = N_BAND[0], n_max: float = N_BAND[1],
              w: float = WAVINESS) -> float:
    """Least-squares fit of ``Gd(n0)`` [m^3] to a PSD with the exponent fixed at ``w``.

    Fits ``log G = log Gd(n0) - w log(n/n0)`` over ``n_min <= n <= n_max``, i.e. returns the
    geometric mean of ``G (n/n0)^w`` there.

    Parameters
    ----------
    n : array_like
        Spatial frequency [cycles/m].
    G : array_like
        One-sided displacement PSD [m^3] at ``n``; values <= 0 are ignored.
    n_min, n_max : float
        Fitting band [cycles/m] (default the ISO 8608 band 0.011..2.83); it must hold at least
        two positive PSD values.
    w : float
        Waviness exponent [-] (ISO 8608: 2, :data:`WAVINESS`).

    Returns
    -------
    float
        Fitted ``Gd(n0)`` [m^3].
    """
    n = np.asarray(n, float)
    G = np.asarray(G, float)
    sel = (n >= n_min) & (n <= n_max) & (G > 0)
    if np.count_nonzero(sel) < 2:
        raise ValueError(f"n: fewer than 2 positive PSD values inside [{n_min:g}, {n_max:g}] "
                         "cycles/m")
    return float(np.exp(np.mean(np.log(G[sel] * (n[sel] / N0) ** w))))


def classify(gd: float) -> str:
    """ISO 8608 class letter of a fitted ``Gd(n0)`` [m^3] (class limits: a factor 2 either side
    of the class values; below A is 'A', above H is 'H').

    Parameters
    ----------
    gd : float
        ``Gd(n0)`` [m^3], finite and > 0.

    Returns
    -------
    str
        Class letter ``'A'`` to ``'H'``.
    """
    check_number(gd, "gd", lo=0.0, unit="m^3")
    letters = list(ISO8608_CLASSES)
    i = int(math.floor(math.log(gd / 8e-6, 4.0)))   # A spans [8e-6, 32e-6)
    return letters[min(max(i, 0), len(letters) - 1)]


def classes(letters: Iterable[str] = "ABCDEFGH") -> list[str]:
    """Validated list of class letters (helper for loops over classes).

    Parameters
    ----------
    letters : iterable of str
        ISO 8608 class letters, each ``'A'`` to ``'H'`` (case-insensitive; default all eight).

    Returns
    -------
    list of str
        The letters in upper case, in the given order.

    Raises
    ------
    ValueError
        Naming ``road_class``, for an unknown letter.
    """
    out = []
    for c in letters:
        gd_n0(c)
        out.append(c.upper())
    return out

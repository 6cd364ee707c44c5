"""Vehicle words of the model pages (derivation, parameters, frequency): damping in words,
the modes, overdamped stations, stiffness ratios, axle spacing, nodes and wheel hop, the set's
features, the printed effects and the notches of the response spectrum.
"""
from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np
import pandas as pd

from .._tools import field_error
from ..frequency import DOMINANT_SHARE
from ._common import _g, _join, _sig
from .numbers import count_word, damper_stations, range_text, same_word, stations_text

__all__ = ["DAMPING_LIGHT", "DAMPING_HEAVY", "damping_word", "damping_thresholds_text", "modes_text",
           "overdamped_text", "stiffness_ratio_text", "spacing_text", "node_text", "wheel_hop_text",
           "set_features_text", "printed_effects_text", "dampers_clause", "mode_shapes_text",
           "notch_frequencies", "notches_text"]


DAMPING_LIGHT = 0.2
"""A mode with damping ratio below this is called lightly damped [-]."""

DAMPING_HEAVY = 0.7
"""A mode with damping ratio from this up to 1 is called heavily damped (between
:data:`DAMPING_LIGHT` and this: moderately damped; 1 and above: overdamped) [-]."""


def damping_word(zeta: float) -> str:
    """How damped a mode of damping ratio ``zeta`` [-] is.

    Parameters
    ----------
    zeta : float
        Damping ratio [-], finite.

    Returns
    -------
    str
        ``'unstable'`` (zeta < 0), ``'lightly damped'`` (< :data:`DAMPING_LIGHT`),
        ``'moderately damped'`` (< :data:`DAMPING_HEAVY`), ``'heavily damped'`` (< 1) or
        ``'overdamped'`` (>= 1).
    """
    z = float(zeta)
    if not math.isfinite(z):
        raise field_error("zeta", zeta, "a finite damping ratio")
    if z < 0:
        return "unstable"
    if z < DAMPING_LIGHT:
        return "lightly damped"
    if z < DAMPING_HEAVY:
        return "moderately damped"
    return "heavily damped" if z < 1 else "overdamped"


def damping_thresholds_text() -> str:
    """The thresholds of :func:`damping_word`, as the pages state them."""
    return (f"lightly damped below zeta = {DAMPING_LIGHT:g}, moderately damped below "
            f"{DAMPING_HEAVY:g}, heavily damped below 1")


def modes_text(table: pd.DataFrame) -> str:
    """The sentence on the oscillatory modes: frequency, damping ratio and damping word.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`trackmodel.frequency.mode_table`: columns ``label``, ``f_n_Hz`` [Hz], ``zeta``.

    Returns
    -------
    str
        e.g. ``'The pitch mode lies at 1.18 Hz (zeta = 0.51, moderately damped) and the bounce
        mode at 1.99 Hz (zeta = 0.42, moderately damped); the wheels hop at 29.7 Hz in three
        modes (zeta = 0.088, lightly damped).'``
    """
    hull = table[table["label"] != "wheel hop"]
    hop = table[table["label"] == "wheel hop"]
    parts = [f"the {r.label} mode {'lies ' if j == 0 else ''}at {_sig(r.f_n_Hz, 3)} Hz "
             f"(zeta = {_sig(r.zeta, 2)}, {damping_word(r.zeta)})"
             for j, r in enumerate(hull.itertuples())]
    head = _join(parts) if parts else "no hull mode oscillates"
    if len(hop):
        words = list(dict.fromkeys(damping_word(z) for z in sorted(hop["zeta"])))
        n = len(hop)
        tail = (f"the wheels hop at {range_text(hop['f_n_Hz'], 3, 'Hz')} in "
                f"{count_word(n)} mode{'s' if n > 1 else ''} "
                f"(zeta = {range_text(hop['zeta'], 2)}, {' to '.join(words)})")
    else:
        tail = "no wheel-hop mode oscillates"
    text = f"{head}; {tail}."
    return text[0].upper() + text[1:]


def overdamped_text(od: Mapping, D: Sequence[float], M_w: Sequence[float]) -> str:
    """The sentence on the overdamped motions (real eigenvalues) and where the dampers are.

    Parameters
    ----------
    od : mapping
        :func:`trackmodel.frequency.overdamped_stations`: ``real_eigenvalues`` [1/s],
        ``stations`` (0-based).
    D : sequence of float
        Suspension damping per station [N s/m].
    M_w : sequence of float
        Unsprung mass per station [kg].

    Returns
    -------
    str
        e.g. ``'Stations 1 and 5 are overdamped (four real eigenvalues): each carries a
        suspension damper, 20 kN s/m on a wheel of 60.7 kg.'`` or ``'No motion is overdamped:
        every eigenvalue is complex, so every mode oscillates.'``  When the real eigenvalues
        make fewer overdamped motions (a pair each) than wheels are named (three like damped
        wheels coupled through the hull with four real eigenvalues, or an overdamped bounce
        beside one in-phase wheel motion), ``'Four real eigenvalues (two overdamped motions)
        move the wheels of stations 1, 2 and 5, and the rest of their motion oscillates (the
        table of modes): ...'`` (``'the hull and the wheels'`` where the hull holds more than
        :data:`trackmodel.frequency.DOMINANT_SHARE` of a real motion's energy, ``od``'s
        ``hull_share``).
    """
    n = len(od["real_eigenvalues"])
    if n == 0:
        return "No motion is overdamped: every eigenvalue is complex, so every mode oscillates."
    st = list(od["stations"])
    ev = f"{count_word(n)} real eigenvalue{'s' if n > 1 else ''}"
    if not st:
        return f"The hull's motion is overdamped in {ev}; no station's wheel dominates them."
    name = stations_text(st, len(D))
    n_over = n // 2
    if n_over < len(st):
        # fewer overdamped motions than named wheels (a pair of real eigenvalues each): the
        # wheels share them (e.g. three like damped wheels coupled through the hull, or one
        # in-phase wheel motion beside an overdamped bounce), so no wheel is called overdamped
        hull = "the hull and " if od.get("hull_share", 0.0) > DOMINANT_SHARE else ""
        text = (f"{ev[0].upper() + ev[1:]} ({count_word(max(n_over, 1))} overdamped "
                f"motion{'s' if n_over > 1 else ''}) move {hull}the wheels of {name}, and the "
                "rest of their motion oscillates (the table of modes)")
    else:
        verb = "is" if len(st) == 1 else "are"
        text = f"{name[0].upper() + name[1:]} {verb} overdamped ({ev})"
    damped = set(damper_stations(D))
    if set(st) <= damped:
        d = _join(sorted({_g(D[i] / 1e3) for i in st})) + " kN s/m"
        m = _join(sorted({_g(M_w[i]) for i in st})) + " kg"
        each = "each carries" if len(st) > 1 else "it carries"
        return f"{text}: {each} a suspension damper, {d} on a wheel of {m}."
    return f"{text}; {stations_text(sorted(set(st) - damped), len(D))} without a suspension damper."


def stiffness_ratio_text(K_w: Sequence[float], k: Sequence[float]) -> str:
    """``'18 times'``: how many times the suspension spring the track is, station by station.

    Parameters
    ----------
    K_w, k : sequence of float
        Track and suspension stiffness per station [N/m] (``k > 0``).

    Returns
    -------
    str
        ``'N times'`` (two significant figures) or ``'N-M times'`` when the stations differ.
    """
    r = np.asarray(K_w, float) / np.asarray(k, float)
    return range_text(r, 2) + " times"


def spacing_text(L: Sequence[float]) -> str:
    """The wheel-base filtering clause: station spacing and the wavelengths that cancel.

    Parameters
    ----------
    L : sequence of float
        Station positions, front first [m].

    Returns
    -------
    str
        MyST Markdown (math as ``{math}`` roles, for ``{glue:md}``). Evenly spaced (within 1 mm):
        ``'for five stations 0.6 m apart, road wavelengths V/f near 3/k m, k not a multiple of
        5'``; otherwise the spacing range and the same rule for the mean spacing, said to hold
        only approximately.
    """
    d = -np.diff(np.asarray(L, float))
    n = d.size + 1
    s = float(d.mean())
    rule = (f"road wavelengths {{math}}`V/f` near {{math}}`{_g(n * s)}/k` m, {{math}}`k` not a "
            f"multiple of {n}")
    if np.ptp(d) <= 1e-3:
        return f"for {count_word(n)} stations {_g(s)} m apart, {rule}"
    return (f"for {count_word(n)} stations {_g(d.min())} to {_g(d.max())} m apart (unevenly, "
            f"so only approximately: the mean spacing is {_g(s)} m), {rule}")


def node_text(d: Mapping) -> str:
    """How a hull mode moves the hull, from its drawing (:func:`trackmodel.frequency.mode_shape_on_vehicle`).

    Parameters
    ----------
    d : mapping
        ``label``, ``hull_x`` (front end, rear end) [m] and ``hull_y`` their displacements [m];
        the hull is rigid, so its displacement is linear in ``x``.

    Returns
    -------
    str
        ``'the pitch mode rotating about a point 0.05 m behind the centroid'`` when the node is
        on the hull, else ``'the bounce mode moving the whole hull one way, its rear end 91 % as
        far as its front end'``.
    """
    (xf, xr), (yf, yr) = d["hull_x"], d["hull_y"]
    lab = d["label"]
    if yf * yr < 0:
        x0 = xf + yf * (xr - xf) / (yf - yr)          # where the rigid hull's line crosses 0
        where = ("at the centroid" if abs(x0) < 5e-3 else
                 f"{abs(x0):.2f} m {'ahead of' if x0 > 0 else 'behind'} the centroid")
        return f"the {lab} mode rotating about a point {where}"
    big, small, nb, ns = (yf, yr, "front", "rear") if abs(yf) >= abs(yr) else (yr, yf, "rear", "front")
    if big == 0:
        return f"the {lab} mode leaving the hull still"
    if abs(small) >= 0.995 * abs(big):
        return f"the {lab} mode moving the whole hull evenly (its ends within 1 % of each other)"
    return (f"the {lab} mode moving the whole hull one way, its {ns} end "
            f"{100 * abs(small) / abs(big):.0f} % as far as its {nb} end")


def wheel_hop_text(m: Mapping, share: float = 0.15) -> str:
    """Which stations the wheel-hop modes move, and how little of their energy is the hull's.

    Parameters
    ----------
    m : mapping
        :func:`trackmodel.frequency.modes`: ``label`` and ``energy`` (7, n_modes), the kinetic
        energy shares of ``[y_o, theta, y_w1..y_w5]`` [-].
    share : float
        A station is named when its wheel holds more than this share of a wheel-hop mode [-]
        (default 0.15, :data:`trackmodel.frequency.DOMINANT_SHARE`).

    Returns
    -------
    str
        ``'the wheel-hop modes moving stations 2-4 against a hull that holds at most 0.1 % of
        their kinetic energy'``, or ``'no wheel-hop mode (every wheel motion is overdamped)'``.
    """
    e = np.asarray(m["energy"], float)
    hop = [j for j, lab in enumerate(m["label"]) if lab == "wheel hop"]
    if not hop:
        return "no wheel-hop mode (every wheel motion is overdamped)"
    st = sorted({int(i) for j in hop for i in np.where(e[2:, j] > share)[0]})
    hull = max(float(e[0, j] + e[1, j]) for j in hop)
    return (f"the wheel-hop mode{'s' if len(hop) > 1 else ''} moving {stations_text(st, e.shape[0] - 2)} "
            f"against a hull that holds at most {_g(100 * hull, 2)} % of "
            f"{'their' if len(hop) > 1 else 'its'} kinetic energy")


def set_features_text(p) -> str:
    """The features of a set on which the printed forms of the article are ambiguous.

    Parameters
    ----------
    p : VehicleParams
        The parameter set (``L`` [m], ``k`` [N/m], ``D`` [N s/m], ``M_w`` [kg], ``K_w`` [N/m],
        ``D_w`` [N s/m]).

    Returns
    -------
    str
        MyST Markdown (math as ``{math}`` roles, for ``{glue:md}``), e.g. ``'its station 3 sits
        under the centroid (L_3 = 0), its springs are equal, its dampers are at stations 1 and 5
        and its wheels are alike (equal M_w, K_w and D_w)'``.
    """
    L3 = float(p.L[2])
    s3 = ("sits under the centroid ({math}`L_3 = 0`)" if abs(L3) < 1e-9 else
          f"sits {abs(L3):.3g} m {'ahead of' if L3 > 0 else 'behind'} the centroid")
    springs = "equal" if same_word(p.k) else "unequal"
    alike = same_word(p.M_w) and same_word(p.K_w) and same_word(p.D_w)
    dampers = stations_text(damper_stations(p.D), len(p.D))
    return (f"its station 3 {s3}, its springs are {springs}, its dampers are at {dampers} and "
            f"its wheels are {'alike' if alike else 'not alike'} "
            f"({'equal' if alike else 'unequal'} {{math}}`M_w`, {{math}}`K_w` and {{math}}`D_w`)")


def printed_effects_text(effects: pd.DataFrame, tol_pct: float = 0.05) -> str:
    """What the printed differences do to the peaks, counted from the effects table.

    Parameters
    ----------
    effects : pandas.DataFrame
        One row per printed difference: ``stable`` (``'yes'`` or ``'no, ...'``),
        ``min accel change [%]`` and ``max accel change [%]`` (NaN when unstable).
    tol_pct : float
        A difference changing neither extremum by more than this [%] has no effect.

    Returns
    -------
    str
        e.g. ``'6 of the 8 printed differences change neither peak by more than 0.05 %, 1
        changes them by up to 0.15 % and 1 makes the model unstable'``.
    """
    unstable = ~effects["stable"].astype(str).str.startswith("yes")
    ch = effects[["min accel change [%]", "max accel change [%]"]].abs().max(axis=1)
    none = (~unstable) & (ch <= tol_pct)
    some = (~unstable) & (ch > tol_pct)
    n = len(effects)
    parts = [f"{int(none.sum())} of the {n} printed differences change neither peak by more "
             f"than {tol_pct:g} %"]
    if some.any():
        k = int(some.sum())
        parts.append(f"{k} change{'s' if k == 1 else ''} them by up to {_sig(ch[some].max(), 2)} %")
    if unstable.any():
        k = int(unstable.sum())
        parts.append(f"{k} make{'s' if k == 1 else ''} the model unstable")
    return _join(parts)


def dampers_clause(D: Sequence[float]) -> str:
    """What takes the energy out of the suspension.

    Parameters
    ----------
    D : sequence of float
        Suspension damping per station [N s/m].

    Returns
    -------
    str
        ``'the suspension dampers at stations 1 and 5 and the track damping'``, ``'... at every
        station and ...'``, or ``'the track damping alone (no station carries a suspension
        damper)'``.
    """
    st = damper_stations(D)
    if not st:
        return "the track damping alone (no station carries a suspension damper)"
    return (f"the suspension damper{'s' if len(st) > 1 else ''} at {stations_text(st, len(D))} "
            "and the track damping")


def mode_shapes_text(shapes: Sequence[Mapping], m: Mapping) -> str:
    """What the drawn mode shapes show: each hull mode's motion (:func:`node_text`) and the
    wheel-hop modes (:func:`wheel_hop_text`).

    Parameters
    ----------
    shapes : sequence of mapping
        :func:`trackmodel.frequency.mode_shape_on_vehicle` for every oscillatory mode.
    m : mapping
        :func:`trackmodel.frequency.modes` of the same set.

    Returns
    -------
    str
        e.g. ``'the pitch mode rotating about a point at the centroid, the bounce mode moving
        the whole hull one way, ... and the wheel-hop modes moving stations 2-4 against ...'``.
    """
    return _join([node_text(d) for d in shapes if d["label"] != "wheel hop"]
                 + [wheel_hop_text(m)])


def notch_frequencies(f, ratio, below: float = 0.5, f_max: float | None = None) -> list[float]:
    """The notches of a transmissibility: local minima of its ratio to the in-phase limit.

    Parameters
    ----------
    f : array_like
        Frequencies [Hz], ascending.
    ratio : array_like
        ``|H(f; V)| / |H_in_phase(f)|`` at ``f`` [-].
    below : float
        Only minima deeper than this ratio count (default 0.5: the inputs cancel to less than
        half) [-].
    f_max : float, optional
        Highest frequency searched [Hz].

    Returns
    -------
    list of float
        Frequencies of the notches [Hz], ascending (grid points; no interpolation).
    """
    f = np.asarray(f, float)
    r = np.asarray(ratio, float)
    i = np.where((r[1:-1] < r[:-2]) & (r[1:-1] <= r[2:]) & (r[1:-1] < below))[0] + 1
    if f_max is not None:
        i = i[f[i] <= f_max]
    return [float(x) for x in f[i]]


def notches_text(notches: Sequence[float], f_even: float) -> str:
    """The notches found beside those of equal stations evenly spaced (multiples of ``f_even``).

    Parameters
    ----------
    notches : sequence of float
        Notch frequencies [Hz] (:func:`notch_frequencies`).
    f_even : float
        ``V / (N s)`` [Hz]: the first notch of ``N`` equal stations ``s`` apart at speed ``V``.

    Returns
    -------
    str
        e.g. ``'equal stations would put them at the multiples of 2.31 Hz; this set's lie at
        1.75, 4.35, 7.23 and 10.0 Hz'`` or ``'...; this set shows none that deep'``.
    """
    head = f"equal stations would put them at the multiples of {_sig(f_even, 3)} Hz"
    if not notches:
        return f"{head}; this set shows none that deep"
    return f"{head}; this set's lie at {_join([_sig(x, 3) for x in notches])} Hz"

"""Figures, tables and glued words of the frequency page, ``notebooks/frequency.md``.

They keep the page readable as text: the page calls one short function per figure or table.

Not part of the trackmodel library: the glue between the library and the page's text (the
numbers come from the library, the wording from :mod:`trackmodel.reporting`). Units: SI inside.
"""
from __future__ import annotations


import matplotlib.pyplot as plt
import numpy as np

import booktools as bt

__all__ = ["mode_drawings", "transmissibility_figure", "spectral_figure"]


def mode_drawings(key: str, shapes: list[dict], hull0: float = 0.6, wheel0: float = 0.0):
    """One side view per mode shape (:func:`trackmodel.frequency.mode_shape_on_vehicle`): grey
    at rest, blue the hull, orange the wheels, thin lines the suspensions; ``hull0`` and
    ``wheel0`` are the drawing heights of hull and wheels [m]."""
    fig, axs = plt.subplots(len(shapes), 1, figsize=(7, 1.45 * len(shapes)), sharex=True)
    axs = np.atleast_1d(axs)
    for j, (ax, d) in enumerate(zip(axs, shapes)):
        ax.plot(d["hull_x"], [hull0, hull0], color="0.75", lw=4, solid_capstyle="butt")
        ax.plot(d["hull_x"], hull0 + d["hull_y"], color="C0", lw=4, solid_capstyle="butt")
        for xw, wy, ay in zip(d["wheel_x"], d["wheel_y"], d["attach_y"]):
            ax.plot([xw, xw], [hull0 + ay, wheel0 + wy], color="0.4", lw=0.8)
            ax.plot(xw, wheel0, "o", ms=9, mfc="none", mec="0.75")
            ax.plot(xw, wheel0 + wy, "o", ms=9, color="C1")
        ax.axhline(-0.25, color="0.5", lw=0.6)
        ax.set_ylim(-0.3, 0.95)
        ax.set_yticks([])
        ax.set_title(f"mode {j + 1}: {d['label']}, {d['f_n_Hz']:.2f} Hz, zeta = {d['zeta']:.2f}",
                     fontsize=8.5, loc="left")
    axs[-1].set_xlabel("position along the hull, forward positive [m]")
    bt.show(key, fig)


def transmissibility_figure(key: str, tr, speeds_kmh, f_n_Hz):
    """|H| against frequency (columns ``f_Hz``, ``abs_H_<v>kmh``, ``abs_H_in_phase`` of
    ``tr``), dotted lines at the natural frequencies ``f_n_Hz`` [Hz]."""
    fig, ax = plt.subplots(figsize=(7, 3.8))
    ax.loglog(tr.f_Hz, tr.abs_H_in_phase, color="0.5", ls="--",
              label="all stations in phase ($V\\to\\infty$)")
    for v in speeds_kmh:
        ax.loglog(tr.f_Hz, tr[f"abs_H_{v}kmh"], label=f"{v} km/h")
    for fn in f_n_Hz:
        ax.axvline(fn, color="0.6", lw=0.6, ls=":")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("$|H|$: hull acceleration per road height [(m/s²)/m]")
    ax.set_ylim(1e-1, 1e5)
    ax.legend(fontsize=8)
    bt.show(key, fig)


def spectral_figure(key: str, curves, points, lift_label: str | None, v_lift: float,
                    v_top: float = 60.0):
    """RMS acceleration (unweighted, W_k) and absorbed power against speed: the spectral
    ``curves`` as lines, the time-domain ``points`` as markers, grey above ``v_lift`` [km/h]
    (labelled ``lift_label``; none when ``lift_label`` is None)."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8.5, 3.4))
    if lift_label is not None:
        for ax in (a1, a2):
            ax.axvspan(v_lift, v_top, color="0.9", zorder=0, label=lift_label)
    a1.plot(curves.speed_kmh, curves.rms_spectral, color="C0", label="unweighted, spectral")
    a1.plot(curves.speed_kmh, curves.Wk_spectral, color="C1", label="$W_k$, spectral")
    a1.plot(points.speed_kmh, points.rms_time, "o", color="C0", label="unweighted, time domain")
    a1.plot(points.speed_kmh, points.Wk_time, "s", color="C1", label="$W_k$, time domain")
    a2.plot(curves.speed_kmh, curves.absorbed_spectral, color="C2", label="spectral")
    a2.plot(points.speed_kmh, points.absorbed_time, "o", color="C2", label="time domain")
    a2.axhline(6.0, color="crimson", ls="--", lw=0.9, label="NRMM 6 W")
    a1.set_ylabel("RMS hull acceleration [m/s²]")
    a2.set_ylabel("absorbed power [W]")
    for ax in (a1, a2):
        ax.set_xlabel("speed [km/h]")
        ax.legend(fontsize=7.5)
    bt.show(key, fig)

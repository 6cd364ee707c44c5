"""Figures, tables and glued words of the standard inputs page, ``notebooks/standard_inputs.md``.

They keep the page readable as text: the page calls one short function per figure or table.

Not part of the trackmodel library: the glue between the library and the page's text (the
numbers come from the library, the wording from :mod:`trackmodel.reporting`). Units: SI inside.
"""
from __future__ import annotations


import numpy as np


__all__ = ["free_response_facts"]


def free_response_facts(frame, p) -> dict:
    """The glued values of the initial-condition section of the standard-inputs page, from the
    free response ``frame`` (columns ``y_o``, ``y_w1..y_w5`` [m]) of the set ``p``: the damper
    clause, the overshoots in words, the largest wheel motion and the release height [mm], the
    track/suspension stiffness ratio, the bounce mode's damping ratio and its swing factor
    ``exp(-pi zeta / sqrt(1 - zeta^2))`` and the full model's first swing (fraction of the
    release)."""
    from trackmodel import reporting as rp
    from trackmodel.frequency import mode_table

    y = frame.y_o.to_numpy()
    bounce = mode_table(p).query("label == 'bounce'").zeta
    zb = float(bounce.iloc[0]) if len(bounce) else float("nan")
    first = rp.overshoots(y, band=0.0)
    return {"si_dampers": rp.dampers_clause(p.D),
            "si_settling": rp.settling_text(rp.overshoots(y), float(y[0])),
            "si_wheel_max_mm": 1e3 * float(frame[[f"y_w{i}" for i in range(1, 6)]].abs().max().max()),
            "si_hull_mm": 1e3 * float(y[0]),
            "si_stiffness_ratio": rp.stiffness_ratio_text(p.K_w, p.k),
            "si_bounce_zeta": zb,
            "si_bounce_factor": float(np.exp(-np.pi * zb / np.sqrt(1 - zb ** 2))) if zb < 1 else 0.0,
            "si_first_swing": abs(first[0]) / abs(float(y[0])) if first else 0.0}

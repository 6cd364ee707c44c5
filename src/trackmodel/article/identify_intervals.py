r"""Identification from Table 1 as a statistical problem: error model, intervals, model selection.

:mod:`trackmodel.article.identify` fits the unpublished parameters to Table 1's eight hull-acceleration
extrema by bounded least squares.  This module states what that fit means statistically and what
the eight numbers can and cannot decide.

Error model
-----------
The relative residuals ``r_i = model_i / article_i - 1`` (i = 1..8) are independent, normal, with
zero mean and one unknown standard deviation ``sigma``.  ``sigma`` stands for everything the
model does not share with the article's computation (its unpublished parameters held fixed, its
numerics, the printing to two decimals), not for measurement noise: the article's numbers are
themselves computed.  The log-likelihood with ``sigma`` profiled out (``sigma^2 = RSS/n``) is

.. math::  \ell = -\tfrac{n}{2}\,\bigl(\ln(2\pi\,RSS/n) + 1\bigr),

so least squares is maximum likelihood, and every comparison below is a function of the RSS.

Bounds
------
The fitted quantities are bounded by the ranges of the priors (``data/priors/reference.toml``,
:func:`trackmodel.priors.load_priors`), which are those of :data:`trackmodel.article.identify.BOUNDS`.

Intervals
---------
Profile likelihood (:func:`profile_interval`): for a fitted quantity ``theta_j`` fixed on a grid
and the others refitted, the deviance ``n ln(RSS_j / RSS_min)`` is compared with the chi-square
(1 degree of freedom) quantile, 3.84 at 95 %.  Where the deviance stays below it up to a bound,
the interval is open there (reported as reaching the bound): the data do not exclude the bound.
With n = 8 the asymptotic chi-square is rough; the intervals are indications of what the data
determine, not exact coverage statements.  A Wald interval from the Jacobian (``sigma^2 (J^T
J)^-1`` in the logarithm of each value) is given for every candidate as a cheaper cross-check.

Model selection
---------------
Across the candidate readings that :mod:`trackmodel.article.identify` enumerates (hill geometry, sign
convention, damper layout) and the number of fitted quantities, :func:`selection_table` gives
AIC, the small-sample AICc, BIC (``k`` = fitted quantities + 1 for ``sigma``), the Akaike weights
from AICc, the held-out Table 3 error and the plausibility checks of
:func:`trackmodel.article.identify_checks.plausibility`.  A contact model (wheels leaving the ground) is not a
candidate yet: it does not exist in the library.
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np
import pandas as pd

from ..priors import load_priors
from . import identify as idf
from .identify_checks import plausibility
from .tables import TABLE1

__all__ = ["ERROR_MODEL", "prior_bounds", "loglik", "information_criteria", "wald_intervals",
           "profile_interval", "selection_table", "implausible", "near_bound", "CHI2_95"]

ERROR_MODEL = ("relative residuals model/article - 1 independent normal, zero mean, one unknown "
               "standard deviation (profiled out: sigma^2 = RSS/n)")
CHI2_95 = 3.841458820694124
"""95 % quantile of the chi-square distribution with 1 degree of freedom."""


def prior_bounds() -> dict[str, tuple[float, float, str]]:
    """Bounds of the fitted quantities from the priors (same layout as ``identify.BOUNDS``).

    Returns
    -------
    dict of str to (float, float, str)
        For each quantity of :data:`trackmodel.article.identify.BOUNDS`: ``(low, high, reason)`` in SI
        units (``M_o``, ``M_w`` [kg], ``K_w`` [N/m], ``D_w`` [N s/m], ``span`` [m]), the range of
        the prior factor of the same name where there is one (the reason then starts with
        ``'prior range: '``), else that of ``BOUNDS``.
    """
    pr = load_priors()
    out = dict(idf.BOUNDS)
    for f in pr.factors:
        if f.name in out:
            out[f.name] = (f.lo, f.hi, "prior range: " + f.source.split(";")[0])
    return out


def loglik(rss: float, n: int) -> float:
    """Gaussian log-likelihood with the standard deviation profiled out (module docstring).

    Parameters
    ----------
    rss : float
        Residual sum of squares of the relative residuals [-], > 0.
    n : int
        Number of residuals, >= 1.

    Returns
    -------
    float
        ``-n/2 (ln(2 pi rss/n) + 1)`` [-].
    """
    return -0.5 * n * (math.log(2 * math.pi * rss / n) + 1.0)


def information_criteria(fit: "idf.FitResult") -> dict:
    """n, k, RSS, sigma, log-likelihood, AIC, AICc, BIC of a fit (k = free + 1).

    Parameters
    ----------
    fit : trackmodel.article.identify.FitResult
        A fit (its relative residuals and its fitted quantities are used).

    Returns
    -------
    dict
        ``n`` (residuals), ``k`` (fitted quantities + 1 for ``sigma``), ``rss`` [-],
        ``sigma_pct`` (``100 sqrt(rss/n)``, [%]), ``loglik`` (:func:`loglik`), ``AIC``
        (``2k - 2 loglik``), ``AICc`` (``AIC + 2k(k+1)/(n-k-1)``, +inf when ``n - k - 1 <= 0``)
        and ``BIC`` (``k ln n - 2 loglik``), all [-].
    """
    r = np.asarray(fit.residual, float).ravel()
    n = r.size
    k = len(fit.free) + 1
    rss = float(np.sum(r * r))
    ll = loglik(rss, n)
    aic = 2 * k - 2 * ll
    aicc = aic + (2 * k * (k + 1) / (n - k - 1) if n - k - 1 > 0 else math.inf)
    return {"n": n, "k": k, "rss": rss, "sigma_pct": 100 * math.sqrt(rss / n), "loglik": ll,
            "AIC": aic, "AICc": aicc, "BIC": k * math.log(n) - 2 * ll}


def wald_intervals(fit: "idf.FitResult", level_chi2: float = CHI2_95, h: float = 1e-4) -> dict:
    """Wald intervals of the fitted quantities, ``exp(log v +- z se)`` with ``se`` from
    ``sigma^2 (J^T J)^-1`` (``J`` by forward differences in log value, one batched run).

    Parameters
    ----------
    fit : trackmodel.article.identify.FitResult
        A fit of Table 1 (:func:`trackmodel.article.identify.fit_peaks`); its ``geometry`` must be a
        key of :data:`trackmodel.article.identify.GEOMETRIES`.
    level_chi2 : float
        Chi-square (1 degree of freedom) quantile of the level [-], > 0; ``z =
        sqrt(level_chi2)`` (default :data:`CHI2_95`: z = 1.96, 95 %).
    h : float
        Forward-difference step in the natural logarithm of each value [-] (default 1e-4,
        0.01 %).

    Returns
    -------
    dict of str to (float, float)
        For each fitted quantity, ``(low, high)`` in its SI unit (kg, N/m, N s/m, m); ``(0,
        inf)`` for all if :func:`numpy.linalg.inv` cannot invert ``J^T J`` (singular).
    """
    free = fit.free
    th0 = np.log([fit.values[n] for n in free])
    sets = [idf.params_from_values(dict(zip(free, np.exp(th0 + h * e))), fit.params)
            for e in np.vstack([np.zeros(len(free)), np.eye(len(free))])]
    road = idf.candidate_road(fit.geometry)
    m = idf.model_peaks(sets, road, fit.speeds_kmh, fit.sign)
    r = (m / fit.target[None] - 1.0).reshape(len(sets), -1)
    J = ((r[1:] - r[0]) / h).T
    ic = information_criteria(fit)
    s2 = ic["rss"] / ic["n"]
    try:
        cov = s2 * np.linalg.inv(J.T @ J)
        se = np.sqrt(np.maximum(np.diag(cov), 0.0))
    except np.linalg.LinAlgError:
        se = np.full(len(free), np.inf)
    z = math.sqrt(level_chi2)
    return {n: (float(math.exp(t - z * s)), float(math.exp(t + z * s)))
            for n, t, s in zip(free, th0, se)}


def profile_interval(fit: "idf.FitResult", name: str, n_grid: int = 7,
                     bounds: dict | None = None, level_chi2: float = CHI2_95):
    """Profile-likelihood interval of one fitted quantity of ``fit``.

    The quantity is fixed on ``n_grid`` points each side of its estimate (geometric, out to its
    bounds), the other fitted quantities refitted from the estimate, and the deviance
    ``n ln(RSS/RSS_min)`` interpolated at ``level_chi2`` (log scale).

    Parameters
    ----------
    fit : trackmodel.article.identify.FitResult
        A fit of Table 1 (:func:`trackmodel.article.identify.fit_peaks`), taken as the minimum of the
        RSS; its ``geometry`` must be a key of :data:`trackmodel.article.identify.GEOMETRIES`.
    name : str
        The quantity to profile, one of ``fit.free`` and a key of ``bounds``.
    n_grid : int
        Grid points each side of the estimate, an integer >= 1 (default 7); each side stops at
        the first point whose deviance reaches ``level_chi2``.
    bounds : mapping of str to tuple, optional
        Per-quantity ``(low, high, ...)`` in SI units (kg, N/m, N s/m, m), ``0 < low < high``:
        the ends of the grid and the bounds of the refits (default :func:`prior_bounds`).
    level_chi2 : float
        Deviance level [-], > 0 (default :data:`CHI2_95`, 95 %).

    Returns
    -------
    dict
        ``name``, ``estimate``, ``low``, ``high`` (SI), ``low_open``, ``high_open`` (True: the
        deviance stays below the level up to the bound, the interval reaches it), and
        ``profile`` (DataFrame: ``value``, ``deviance``).
    """
    b = prior_bounds() if bounds is None else bounds
    lo, hi = b[name][0], b[name][1]
    est = fit.values[name]
    others = tuple(n for n in fit.free if n != name)
    ic = information_criteria(fit)
    n, rss0 = ic["n"], ic["rss"]
    rows = [{"value": est, "deviance": 0.0}]
    res = {}
    for side, end in (("low", lo), ("high", hi)):
        pts = np.geomspace(est, end, n_grid + 1)[1:] if abs(end / est - 1) > 1e-9 else []
        crossed, prev = None, (est, 0.0)
        base = fit.params
        for v in pts:
            b0 = idf.params_from_values({name: v}, base)
            if others:
                f = idf.fit_peaks(fit.target, fit.speeds_kmh, idf.candidate_road(fit.geometry),
                                  fit.sign, free=others, base=b0, bounds=b, tol=1e-8)
                rss = float(np.sum(f.residual ** 2))
                base = f.params                        # continue from the refitted point
            else:
                m = idf.model_peaks([b0], idf.candidate_road(fit.geometry), fit.speeds_kmh,
                                    fit.sign)[0]
                rss = float(np.sum((m / fit.target - 1) ** 2))
            dev = n * math.log(max(rss, 1e-300) / rss0)
            rows.append({"value": float(v), "deviance": dev})
            if dev >= level_chi2:
                (v1, d1) = prev
                w = (level_chi2 - d1) / (dev - d1)
                crossed = float(math.exp(math.log(v1) + w * (math.log(v) - math.log(v1))))
                break
            prev = (float(v), dev)
        res[side] = crossed if crossed is not None else float(end)
        res[side + "_open"] = crossed is None
    prof = pd.DataFrame(rows).sort_values("value").reset_index(drop=True)
    return {"name": name, "estimate": est, "low": res["low"], "high": res["high"],
            "low_open": res["low_open"], "high_open": res["high_open"], "profile": prof}


def near_bound(fit: "idf.FitResult", rel: float = 0.01, bounds: dict | None = None
               ) -> list[str]:
    """Fitted quantities within ``rel`` (relative) of a bound, e.g. ``'M_o (0.6 % from upper)'``.

    Parameters
    ----------
    fit : trackmodel.article.identify.FitResult
        A fit (its fitted quantities and their values are used).
    rel : float
        Relative distance ``|value/bound - 1|`` counted as near [-], >= 0 (default 0.01, 1 %).
    bounds : mapping of str to tuple, optional
        Per-quantity ``(low, high, ...)`` in SI units (default :func:`prior_bounds`); it must
        hold every fitted quantity.

    Returns
    -------
    list of str
        One entry per quantity and bound it is near, ``'<name> (<distance> % from lower|upper)'``
        (empty: none).
    """
    b = prior_bounds() if bounds is None else bounds
    out = []
    for n in fit.free:
        v, (lo, hi) = fit.values[n], b[n][:2]
        for lab, end in (("lower", lo), ("upper", hi)):
            d = abs(v / end - 1)
            if d <= rel:
                out.append(f"{n} ({100 * d:.1f} % from {lab})")
    return out


def implausible(p) -> list[str]:
    """The derived quantities of a set outside their expected range
    (:func:`trackmodel.article.identify_checks.plausibility`), as short strings ``'quantity = value'``.

    Parameters
    ----------
    p : VehicleParams
        Parameter set (SI units).

    Returns
    -------
    list of str
        One entry per implausible quantity, ``'<quantity> = <value> <unit> (expected
        <low>-<high>)'`` (empty: all plausible).
    """
    pl = plausibility(p)
    bad = pl[~pl["plausible"]]
    return [f"{r.quantity} = {r.value:.3g} {r.unit} (expected {r.low:g}-{r.high:g})"
            for r in bad.itertuples()]


def selection_table(fits: Sequence["idf.FitResult"], with_wald: bool = True):
    """Model-selection table of fitted candidates, best AICc first.

    Parameters
    ----------
    fits : sequence of trackmodel.article.identify.FitResult
        The fitted candidates (fits of the same Table 1 data; each ``geometry`` a key of
        :data:`trackmodel.article.identify.GEOMETRIES`), at least one.
    with_wald : bool
        Add each fitted quantity's Wald interval (:func:`wald_intervals`, one batched run per
        fit; default True).

    Returns
    -------
    pandas.DataFrame
        One row per fit, sorted by ``dAICc`` then ``dAIC``.  Columns: ``candidate``, ``free``
        (the fitted quantities), ``k``, ``rms_pct`` and ``max_abs_pct`` (relative residuals,
        [%]), ``sigma_pct`` [%], ``AIC``, ``AICc``, ``BIC`` [-], ``table3_rms_pct`` (held out,
        [%]), ``at_bound`` (quantities on a bound), ``near_bound`` (:func:`near_bound`),
        ``combat_mass_t`` (``2 (M_o + sum M_w)`` [t]), ``n_implausible`` and ``implausible``
        (:func:`implausible`), per fitted quantity its value [SI] and, with ``with_wald``,
        ``<name>_wald_low`` and ``<name>_wald_high`` [SI]; then ``dAICc`` (from the best finite
        AICc; +inf where AICc is not finite), ``weight`` (Akaike weight from AICc [-]),
        ``dAIC`` and ``dBIC`` (from the lowest).
    """
    rows = []
    for f in fits:
        ic = information_criteria(f)
        bad = implausible(f.params)
        row = {"candidate": f.label, "free": "+".join(f.free), "k": ic["k"], "n_points": ic["n"],
               "rms_pct": 100 * f.rms, "max_abs_pct": 100 * f.max_abs,
               "sigma_pct": ic["sigma_pct"], "AIC": ic["AIC"], "AICc": ic["AICc"],
               "BIC": ic["BIC"], "table3_rms_pct": idf.table3_error(f)[0],
               "at_bound": ", ".join(f"{n} ({b})" for n, b in f.at_bound.items() if b),
               "near_bound": ", ".join(near_bound(f)),
               "combat_mass_t": 2 * (f.params.M_o + sum(f.params.M_w)) / 1000,
               "n_implausible": len(bad), "implausible": "; ".join(bad)}
        wald = wald_intervals(f) if with_wald else {}
        for n in f.free:
            row[n] = f.values[n]
            if n in wald:
                row[n + "_wald_low"], row[n + "_wald_high"] = wald[n]
        rows.append(row)
    df = pd.DataFrame(rows)
    fin = np.isfinite(df["AICc"])
    best = df.loc[fin, "AICc"].min() if fin.any() else df["AIC"].min()
    crit = np.where(fin, df["AICc"], np.inf)
    df["dAICc"] = crit - best
    w = np.exp(-0.5 * df["dAICc"].to_numpy())
    df["weight"] = w / w.sum()
    df["dAIC"] = df["AIC"] - df["AIC"].min()
    df["dBIC"] = df["BIC"] - df["BIC"].min()
    return df.sort_values(["dAICc", "dAIC"]).reset_index(drop=True)


def table1_n() -> int:
    """Number of fitted data: Table 1's minima and maxima (8)."""
    return 2 * len(TABLE1.speeds_kmh)

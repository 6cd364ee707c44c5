"""Identification with intervals: closed-form criteria and a synthetic recovery.

The synthetic target is the model's own Table 1 for a known set, perturbed by fixed relative
errors of known size: the fit must find the known values inside its profile intervals.
"""
import math

import numpy as np
import pytest

from trackmodel.article import identify as idf
from trackmodel.article import identify_intervals as ii
from trackmodel.article import TABLE1


def test_information_criteria_closed_form():
    class F:  # a fit with known residuals
        residual = np.array([0.01, -0.02, 0.03, 0.0, 0.01, -0.01, 0.02, -0.03])
        free = ("M_o", "K_w")
    ic = ii.information_criteria(F)
    rss = float(np.sum(F.residual ** 2))
    ll = -4 * (math.log(2 * math.pi * rss / 8) + 1)
    assert ic["loglik"] == pytest.approx(ll)
    assert ic["AIC"] == pytest.approx(6 - 2 * ll)
    assert ic["AICc"] == pytest.approx(6 - 2 * ll + 24 / 4)
    assert ic["BIC"] == pytest.approx(3 * math.log(8) - 2 * ll)


def test_prior_bounds_are_the_priors():
    from trackmodel.priors import load_priors
    b = ii.prior_bounds()
    pr = {f.name: f for f in load_priors().factors}
    for n in ("M_o", "M_w", "K_w", "D_w", "span"):
        assert b[n][:2] == (pr[n].lo, pr[n].hi)


def test_synthetic_recovery_inside_profile_interval():
    true = {"M_o": 3600.0, "K_w": 2.5e6}
    base = idf.reference_params().replace(D=list(idf.DAMPER_LAYOUTS["all"]))
    p = idf.params_from_values(true, base)
    road = idf.candidate_road("beta45")
    m = idf.model_peaks([p], road, TABLE1.speeds_kmh)[0]
    noise = 0.02 * np.array([[1, -1, 0.5, -0.5], [-0.5, 1, -1, 0.5]])
    target = m * (1 + noise)
    start = base.replace(M_o=3900.0, K_w=[1.8e6] * 5)
    fit = idf.fit_peaks(target, TABLE1.speeds_kmh, road, free=idf.IDENTIFIABLE, base=start,
                        geometry="beta45")
    for n, v in true.items():
        pi = ii.profile_interval(fit, n, n_grid=5)
        assert pi["low"] <= v <= pi["high"], (n, pi["low"], v, pi["high"])
        assert pi["low"] < pi["estimate"] < pi["high"]
        lo, hi = ii.wald_intervals(fit)[n]
        assert lo <= v <= hi

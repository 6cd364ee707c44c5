"""Priors, sampling and uncertainty propagation (trackmodel.uncertainty).

Expected values come from closed forms (distribution moments, scipy.stats' independent inverse
CDFs) or from the library's scalar reference routines run separately (metrics.critical_speed,
validity.validity_limit_speed), never from the code under test.
"""
import math

import numpy as np
import pytest
from scipy import stats

from trackmodel import hill, reference_params, simulate
from trackmodel import uncertainty as uq
from trackmodel.params import VehicleParams


@pytest.fixture(scope="module")
def priors():
    return uq.load_priors()


def test_priors_are_documented_and_contain_the_reference(priors):
    assert set(priors.names) == {"M_o", "J_o", "M_w", "K_w", "D_w", "span", "x_c"}
    ref = priors.reference_values()
    for f, r in zip(priors.factors, ref):
        assert len(f.source) > 40, f.name          # a stated source or reasoning
        assert f.lo <= r <= f.hi, f.name
    assert priors.fixed == ("k", "D")
    # the reference values rebuild the reference set exactly
    assert priors.to_params(ref[None])[0] == reference_params()


def test_inverse_cdfs_match_scipy(priors):
    u = np.linspace(0.001, 0.999, 101)
    for f in priors.factors:
        if f.dist == "triangular":
            d = stats.triang((f.mode - f.lo) / (f.hi - f.lo), loc=f.lo, scale=f.hi - f.lo)
        elif f.dist == "uniform":
            d = stats.uniform(f.lo, f.hi - f.lo)
        else:
            d = stats.loguniform(f.lo, f.hi)
        np.testing.assert_allclose(f.ppf(u), d.ppf(u), rtol=1e-12, atol=1e-12 * f.hi)
        m, s = f.moments()
        assert m == pytest.approx(d.mean(), rel=1e-12)
        assert s == pytest.approx(d.std(), rel=1e-10)


def test_samples_seeded_valid_and_distributed(priors):
    a = priors.sample(4000, np.random.default_rng(7))
    b = priors.sample(4000, np.random.default_rng(7))
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, priors.sample(4000, np.random.default_rng(8)))
    for j, f in enumerate(priors.factors):
        m, s = f.moments()
        assert abs(a[:, j].mean() - m) < 4 * s / math.sqrt(a.shape[0]), f.name
        assert a[:, j].min() >= f.lo and a[:, j].max() <= f.hi
    ps = priors.to_params(a[:50])
    ref = reference_params()
    for p, row in zip(ps, a[:50]):
        assert isinstance(p, VehicleParams)
        assert p.k == ref.k and p.D == ref.D                    # published, fixed
        v = dict(zip(priors.names, row))
        assert p.J_o == pytest.approx(v["M_o"] * v["J_o"] ** 2)
        assert p.L[0] - p.L[-1] == pytest.approx(v["span"])
        assert -(p.L[0] + p.L[-1]) / 2 == pytest.approx(v["x_c"])
        assert np.allclose(np.diff(p.L), -v["span"] / 4)         # equally spaced


def test_bad_priors_name():
    with pytest.raises(uq.PriorError, match="no shipped priors"):
        uq.load_priors("nonexistent")

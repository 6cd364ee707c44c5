"""The article's probable numerics (trackmodel.article.numerics): invariants and convergence orders."""
import numpy as np
import pytest

from trackmodel import hill, reference_params
from trackmodel.article import TABLE3
from trackmodel.article.numerics import article_numerics, peaks_by_method


def test_samples_never_exceed_the_exact_peak_and_zoh_converges():
    p, road = reference_params(), hill()
    m = {"exact": ("exact", 1e-3), "s2": ("sampled", 2e-3), "s10": ("sampled", 1e-2),
         "z2": ("zoh", 2e-3), "z025": ("zoh", 2.5e-4), "z0125": ("zoh", 1.25e-4)}
    r = peaks_by_method(p, road, [10.0, 25.0], m)
    ex = r["exact"]
    for k in ("s2", "s10"):                  # a sample of a signal cannot exceed its max
        assert np.all(r[k][1] <= ex[1] + 1e-9) and np.all(r[k][0] >= ex[0] - 1e-9)
    # rectangular pulses tend to the exact response as the step shrinks
    err = {k: np.abs(r[k] / ex - 1).max() for k in ("z2", "z025", "z0125")}
    assert err["z2"] > 5 * err["z025"]
    assert err["z0125"] < 1e-3


def test_table_layout_and_gaps():
    d = article_numerics()
    assert set(d.table) == {"Table 1", "Table 3"}
    assert (d[d.method == "exact"].change_pct.abs() < 1e-12).all()
    t3 = d[(d.table == "Table 3") & (d.method == "exact")]
    gap = t3.set_index("extremum").gap_pct
    # the article's AMCP/TOSAN - 1 at 5 mph (closed form from the printed table)
    assert gap["min"].iloc[0] == pytest.approx(100 * (TABLE3.amcp_min[0] / TABLE3.tosan_min[0] - 1))
    assert gap["max"].iloc[1] == pytest.approx(100 * (TABLE3.amcp_max[1] / TABLE3.tosan_max[1] - 1))

"""The uncertainty page's alternatives (notebooks/pages/uncertainty.py, issue 20 item 5)
against independent routes: the down-positive reading is the up-positive extrema swapped and
negated (the sign leaves the peak magnitude, hence the critical speeds, alone), and the
45-degree hill's critical speed agrees with the scalar search of trackmodel.metrics (Brent on
a 100-speed sweep, another search than the uncertainty study's batched false position)."""
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "notebooks"))
from pages import uncertainty as mp  # noqa: E402
from trackmodel import priors as tp, propagation as pg, uncertainty as uq  # noqa: E402
from trackmodel.inputs import hill  # noqa: E402
from trackmodel.metrics import critical_speed  # noqa: E402
from trackmodel.params import load_params  # noqa: E402


@pytest.fixture(scope="module")
def alts():
    p = load_params("reference")
    pr = tp.load_priors("reference", base=p)
    s = pg.UQSettings()
    ref = uq.reference_values(pr, s)
    return p, s, ref, mp.uq_alternatives(p, pr, s, ref)


def test_down_positive_is_the_swap_and_keeps_the_critical_speeds(alts):
    p, s, ref, a = alts
    for v in ("10", "25", "30", "40"):
        for up, down in ((ref, a["down"]), (a["hill45"], a["hill45_down"])):
            assert down[f"hull_accel_max_v{v}"] == pytest.approx(-up[f"hull_accel_min_v{v}"], rel=1e-5)
            assert down[f"hull_accel_min_v{v}"] == pytest.approx(-up[f"hull_accel_max_v{v}"], rel=1e-5)
    for k in ("critical_speed_3p2g_kmh", "critical_speed_4g_kmh"):
        assert a["down"][k] == ref[k] and a["hill45_down"][k] == a["hill45"][k]


def test_45_degree_critical_speed_agrees_with_the_scalar_search(alts):
    p, s, ref, a = alts
    c = critical_speed(p, hill(beta_deg=45.0), 3.2 * 9.80665, v_min=10 / 3.6, v_max=60 / 3.6)
    assert c.found and a["hill45"]["critical_speed_3p2g_kmh"] == pytest.approx(c.speed_kmh, abs=0.1)
    assert a["hill45"]["critical_speed_3p2g_kmh"] < ref["critical_speed_3p2g_kmh"]   # steeper fall


def test_frame_and_json_are_strict(alts):
    import json
    p, s, ref, a = alts
    ref_c = {k: uq.censor(k, [v], s)[0] for k, v in ref.items()}
    f = mp.uq_alternatives_frame(a, ref_c, s)
    assert len(f) == 10 * 4 and set(f.reading) == {"single", *mp.READINGS}
    assert np.isfinite(f.value.dropna()).all()
    json.dumps(mp.uq_alternatives_json(a, s), allow_nan=False)

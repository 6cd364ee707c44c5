"""Identification (trackmodel.article.identify): the fit recovers known parameters from synthetic
peaks; the shipped fit's record names the hill the set reproduces its residuals on."""
from importlib import resources

import numpy as np
import pytest

from trackmodel.article import TABLE1
from trackmodel.article import identify as idf
from trackmodel.article import identify_checks as checks
from trackmodel.inputs import hill
from trackmodel.params import load_params, reference_params


@pytest.fixture(scope="module")
def road():
    return idf.candidate_road("beta45")


@pytest.mark.parametrize("sign", ["up", "down"])
def test_fit_recovers_known_parameters(road, sign):
    truth = {"M_o": 3500.0, "K_w": 1.6e6}
    p_true = idf.params_from_values(truth)
    speeds = (10.0, 25.0, 30.0, 40.0)
    target = idf.model_peaks([p_true], road, speeds, sign)[0]       # synthetic "Table 1"
    fit = idf.fit_peaks(target, speeds, road, sign, free=("M_o", "K_w"))   # starts at reference
    assert fit.values["M_o"] == pytest.approx(truth["M_o"], rel=2e-3)
    assert fit.values["K_w"] == pytest.approx(truth["K_w"], rel=2e-3)
    assert fit.max_abs < 1e-5
    assert not any(fit.at_bound.values())


def test_fit_runs_each_point_once_and_its_model_is_its_end_points_run(road, monkeypatch):
    """fit_peaks keeps the peaks of every point it ran: no set of a run is a set already run
    (the Jacobian's base point, the end point), and the fit's model is what a fresh run of the
    fitted set gives, bit for bit."""
    truth = {"M_o": 3500.0, "K_w": 1.6e6}
    speeds = (10.0, 25.0)
    target = idf.model_peaks([idf.params_from_values(truth)], road, speeds)[0]
    runs, orig = [], idf.model_peaks

    def counted(sets, *a, **kw):
        runs.extend((s.M_o, s.K_w) for s in sets)
        return orig(sets, *a, **kw)

    monkeypatch.setattr(idf, "model_peaks", counted)
    fit = idf.fit_peaks(target, speeds, road, free=("M_o", "K_w"))
    monkeypatch.undo()
    assert len(runs) == len(set(runs)) > 3
    np.testing.assert_array_equal(fit.model, orig([fit.params], road, speeds)[0])


def test_fit_recovers_three_parameters(road):
    truth = {"M_o": 3900.0, "K_w": 3.0e6, "M_w": 90.0}
    speeds = (10.0, 25.0, 30.0, 40.0)
    target = idf.model_peaks([idf.params_from_values(truth)], road, speeds)[0]
    fit = idf.fit_peaks(target, speeds, road, free=tuple(truth))
    for k, v in truth.items():
        assert fit.values[k] == pytest.approx(v, rel=1e-2), k


def test_wrong_sign_convention_fits_worse(road):
    # synthetic data reported positive-down are not fitted as well under the 'up' reading
    speeds = (10.0, 25.0, 30.0, 40.0)
    target = idf.model_peaks([idf.params_from_values({"M_o": 3500.0})], road, speeds, "down")[0]
    good = idf.fit_peaks(target, speeds, road, "down", free=("M_o", "K_w"))
    bad = idf.fit_peaks(target, speeds, road, "up", free=("M_o", "K_w"))
    assert good.rms < 1e-5 < 0.02 < bad.rms


def test_bounds_are_respected(road):
    # a target that wants a hull far heavier than 9 t: the fit stops at the physical bound
    speeds = (10.0, 40.0)
    target = idf.model_peaks([idf.params_from_values({"M_o": 3700.0})], road, speeds)[0] * 0.5
    fit = idf.fit_peaks(target, speeds, road, free=("M_o",))
    assert fit.values["M_o"] == pytest.approx(idf.BOUNDS["M_o"][1], rel=1e-6)
    assert fit.at_bound["M_o"] == "upper"


def test_jo_does_not_affect_bounce_of_a_symmetric_vehicle(road):
    # physics: symmetric stations and springs decouple bounce from pitch exactly
    ref = reference_params()
    s = checks.sensitivity(ref, road, speeds_kmh=(10.0, 40.0), names=("J_o", "M_o"))
    assert np.abs(s["J_o"]).max() < 1e-6
    assert np.all(s["M_o"] < -0.5)             # a heavier hull accelerates less
    off = ref.replace(L=[x + 0.3 for x in ref.L])
    s2 = checks.sensitivity(off, road, speeds_kmh=(10.0, 40.0), names=("J_o",))
    assert np.abs(s2["J_o"]).max() > 1e-3      # coupled once the centroid is off-centre


def test_params_from_values():
    p = idf.params_from_values({"M_w": 80.0, "span": 3.0})
    assert p.M_w == (80.0,) * 5
    assert p.L[0] - p.L[-1] == pytest.approx(3.0)
    assert p.L[2] == pytest.approx(0.0)
    with pytest.raises(KeyError):
        idf.params_from_values({"mass": 1.0})


def test_identified_set_is_marked_fitted_and_reproduces_its_residuals():
    text = resources.files("trackmodel.data.params").joinpath("identified.toml").read_text()
    assert "FITTED" in text and "Table 1" in text
    p = load_params("identified")
    # on the hill its fit record names (data, not repeated here)
    m = idf.model_peaks([p], idf.identified_hill(), TABLE1.speeds_kmh)[0]
    res = m / np.array([TABLE1.accel_min, TABLE1.accel_max]) - 1
    # the residual lines written in the file (rounded to 0.1 %) are those of the set itself
    for r in res.T.ravel():
        assert f"{100 * r:+7.1f} %" in text


def test_damper_layout_candidate_replaces_only_the_layout():
    f = idf.fit_table1("beta45", "up", free=("M_o",), dampers="all", n_starts=1)
    assert f.params.D == (20e3,) * 5
    assert f.params.k == reference_params().k
    g = idf.fit_table1("beta45", "up", free=("M_o",), dampers="1+5", n_starts=1)
    assert g.params.D == (20e3, 0.0, 0.0, 0.0, 20e3)


def test_fit_record_of_the_identified_set():
    rec = idf.fit_record("identified")
    assert rec["set"] == "identified"
    assert rec["geometry"] in idf.GEOMETRIES and rec["sign"] in idf.SIGNS
    assert rec["dampers"] in idf.DAMPER_LAYOUTS
    assert tuple(rec["fitted"]) == idf.IDENTIFIABLE
    # the record's hill is the candidate geometry it names, and the damper layout is the set's
    assert idf.fitted_hill_kw() == idf.GEOMETRIES[rec["geometry"]]
    assert load_params("identified").D == idf.DAMPER_LAYOUTS[rec["dampers"]]
    # the hill named in the set's own provenance comment (written by the same fit)
    text = resources.files("trackmodel.data.params").joinpath("identified.toml").read_text()
    kw = ", ".join(f"{k}={v}" for k, v in idf.fitted_hill_kw().items())
    assert f"trackmodel.inputs.hill({kw})" in text
    road, expected = idf.identified_hill(), hill(**idf.fitted_hill_kw())
    assert np.array_equal(road.x, expected.x) and np.array_equal(road.z, expected.z)


def test_fit_record_unknown_name():
    with pytest.raises(KeyError, match="available: identified"):
        idf.fit_record("nonesuch")

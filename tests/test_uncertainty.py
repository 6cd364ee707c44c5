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
from trackmodel import priors as tp, propagation as pg, uncertainty as uq
from trackmodel.params import VehicleParams, load_params


@pytest.fixture(scope="module")
def priors():
    return tp.load_priors()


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
    with pytest.raises(tp.PriorError, match="no shipped priors"):
        tp.load_priors("nonexistent")


# -- propagation against the library's scalar routines ---------------------------------------
def test_reference_values_match_scalar_routines(priors):
    """The batched chunk evaluation of the reference set agrees with the scalar routines
    (metrics.critical_speed: sweep + false position at 1 ms; validity.validity_limit_speed)."""
    from trackmodel.metrics import critical_speed
    from trackmodel.validity import validity_limit_speed

    ref = uq.reference_values(priors)
    p = reference_params()
    for lg in (3.2, 4.0):
        cs = critical_speed(p, hill(), lg * 9.80665, xtol=1e-6)
        assert ref[f"critical_speed_{lg:g}g_kmh".replace(".", "p")] == pytest.approx(
            cs.speed_kmh, abs=0.02)
    lo = validity_limit_speed(p, hill(), "lift_off", v_min=1 / 3.6).speed_kmh[0]
    assert ref["lift_off_kmh"] == pytest.approx(lo, abs=0.02)
    r = simulate(p, hill(), [v / 3.6 for v in (10, 25, 30, 40)], outputs=["y_o_ddot"])
    e = r.extrema("y_o_ddot")
    for j, v in enumerate((10, 25, 30, 40)):
        assert ref[f"hull_accel_min_v{v}"] == pytest.approx(e["min"][j], rel=1e-6)
        assert ref[f"hull_accel_max_v{v}"] == pytest.approx(e["max"][j], rel=1e-6)


def test_quantiles_count_not_reached_as_above():
    t = uq.quantile_table({"x": np.array([1.0, 2.0, np.nan, np.nan, np.nan])})
    assert t.loc["x", "n_not_reached"] == 3
    assert t.loc["x", "q5"] == pytest.approx(1.2)
    assert math.isinf(t.loc["x", "q95"])


def test_cli_quantiles_and_recomputable_rows(tmp_path, capsys):
    """Every row of --samples-out rebuilds its parameter set, whose fresh simulation gives the
    row's peaks; the JSON quantiles are those of the CSV's columns."""
    import json

    import pandas as pd

    from trackmodel.cli import main

    out = tmp_path / "s.csv"
    assert main(["uncertainty", "hill", "--samples", "3", "--seed", "11", "--json",
                 "--samples-out", str(out)]) == 0
    d = json.loads(capsys.readouterr().out)
    df = pd.read_csv(out)
    assert len(df) == 3
    for k, q in d["quantiles"].items():
        if q["n_above"] == q["n_below"] == 0:
            assert q["q50"]["value"] == pytest.approx(float(np.median(df[k])), rel=1e-12)
            assert q["q50"]["censored"] is None
    speeds = (10, 25, 30, 40)
    for _, row in df.iterrows():
        p = uq.params_from_row(row)
        r = simulate(p, hill(), [v / 3.6 for v in speeds], outputs=["y_o_ddot"])
        e = r.extrema("y_o_ddot")
        for j, v in enumerate(speeds):
            assert row[f"hull_accel_min_v{v}"] == pytest.approx(e["min"][j], rel=1e-6)
            assert row[f"hull_accel_max_v{v}"] == pytest.approx(e["max"][j], rel=1e-6)
    # same seed, same samples
    out2 = tmp_path / "s2.csv"
    assert main(["uncertainty", "hill", "--samples", "3", "--seed", "11",
                 "--samples-out", str(out2)]) == 0
    assert out.read_text() == out2.read_text()


@pytest.mark.slow
def test_cli_limits_draws_the_assumed_limits_inside_their_stated_ranges(tmp_path, capsys):
    """--limits joins the 'limits' priors: each draw's knee lies in 0.1-1 times the set's largest
    damper velocity at 25 km/h, its rebound travel in 0.3-1 times its travel (limits.toml)."""
    import json

    import pandas as pd

    from trackmodel.cli import main
    from trackmodel.propagation import limit_bases

    out = tmp_path / "s.csv"
    assert main(["uncertainty", "hill", "--samples", "2", "--contact", "unilateral", "--limits",
                 "--json", "--samples-out", str(out)]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["priors"] == "reference+limits" and d["wheel_path"] == "each draw's envelope"
    df = pd.read_csv(out)
    b = limit_bases(reference_params())
    knee = df[[c for c in df.columns if c.startswith("damper_knee_velocity")]].to_numpy()
    reb = df[[c for c in df.columns if c.startswith("rebound_travel")]].to_numpy()
    assert knee.size and reb.size
    assert np.all((knee >= 0.1 * b["damper_velocity"]) & (knee <= b["damper_velocity"]))
    assert np.all((reb >= 0.3 * b["travel"]) & (reb <= b["travel"]))
    # a row rebuilds its set, the drawn limits and wheel radius included
    q = uq.params_from_row(df.iloc[1])
    assert np.allclose(q.damper_knee_velocity, knee[1], rtol=1e-15)
    assert np.allclose(q.rebound_travel, reb[1], rtol=1e-15)
    assert q.wheel_radius == pytest.approx(df.iloc[1]["wheel_radius"], rel=1e-15)
    assert q.wheel_radius != reference_params().wheel_radius


@pytest.mark.parametrize("argv, field", [
    (["--limits"], "--limits"), (["--contact", "unilateral", "--limits", "--envelope", "0.3"],
                                 "--limits"),
    (["--samples", "0"], "--samples"), (["--seed", "-1"], "--seed"),
    (["--samples-out", "x.txt"], "--samples-out"), (["--priors", "nope"], "priors"),
    (["--params", "nope.toml"], "nope.toml"),
    (["--samples", "abc"], "--samples"), (["--contact", "elastic"], "--contact"),
    (["--envelope", "0.3", "--bridging", "1"], "--bridging")])
def test_cli_bad_input_one_line_exit_2(tmp_path, capsys, argv, field, monkeypatch):
    from trackmodel.cli import main

    monkeypatch.chdir(tmp_path)
    try:
        rc = main(["uncertainty", "hill", *argv])
    except SystemExit as exc:
        rc = exc.code
    assert rc == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and field in err
    assert list(tmp_path.iterdir()) == []


def test_param_columns_are_the_params_json_keys_per_station():
    d = reference_params().to_dict()
    want = []
    for k, v in d.items():
        want += [k] if not isinstance(v, list) else [f"{k}_{i}" for i in range(1, len(v) + 1)]
    assert uq.param_columns() == want
    row = uq._param_row(reference_params())
    assert uq.params_from_row(row) == reference_params()


# -- the contact model ------------------------------------------------------------------------
def test_contact_model_computes_peaks_and_critical_speeds_only():
    s = pg.UQSettings(model="unilateral")
    assert "lift_off_kmh" not in s.names and "ride_limited_kmh" not in s.names
    assert [k for k in s.names if k.startswith("critical")] == [
        "critical_speed_3p2g_kmh", "critical_speed_4g_kmh"]
    assert pg.UQSettings().names == pg.quantity_names()


def test_contact_model_peaks_are_the_contact_solvers(priors):
    """Two draws at two speeds in one batch: each case's peaks are those of a separate
    simulate(..., model="unilateral") run of that set and speed alone, refined between grid points (the
    exact solution does not depend on the batch), over the hill pages' default length; and the
    refined peaks are at least the grid ones in magnitude."""

    ps = priors.to_params(priors.sample(2, np.random.default_rng(3)))
    V = np.array([25.0, 40.0]) / 3.6
    got = pg.ContactModel().hull_peaks([ps[0], ps[1], ps[0]], hill(), V[[0, 0, 1]],
                                       pg.UQSettings(model="unilateral"))
    for (p, v), row in zip(((ps[0], V[0]), (ps[1], V[0]), (ps[0], V[1])), got):
        r = simulate(p, hill(), [v], outputs=["y_o_ddot"], model="unilateral")
        e, y = r.extrema("y_o_ddot"), r.y[0, :, 0]
        np.testing.assert_allclose(row, [e["min"][0], e["max"][0]], rtol=1e-9)
        assert row[0] <= y.min() and row[1] >= y.max()


def test_paired_changes_by_hand():
    lin = {"x": np.array([10.0, -20.0, 5.0, 7.0]), "v": np.array([20.0, np.nan, 30.0, 1.0])}
    con = {"x": np.array([9.0, -10.0]), "v": np.array([22.0, 25.0])}
    t = uq.paired_changes(lin, con)
    # x: (9 - 10)/10 = -10 %, (-10 + 20)/-20 = -50 %; only the first two draws count
    assert t.loc["x", "change_lo_pct"] == pytest.approx(-50.0)
    assert t.loc["x", "change_hi_pct"] == pytest.approx(-10.0)
    assert t.loc["x", "linear_lo"] == -20.0 and t.loc["x", "other_hi"] == 9.0
    # v: draw 2 not reached in the linear model: compared on draw 1 only, (22 - 20)/20 = +10 %
    assert t.loc["v", "n_compared"] == 1
    assert t.loc["v", "change_lo_pct"] == pytest.approx(10.0)
    assert math.isinf(t.loc["v", "linear_hi"])


def test_cli_contact_model(tmp_path, capsys):
    """--contact unilateral: only the quantities the contact model computes, and each row's
    peaks are a separate contact-model run of that row's parameter set."""
    import json

    import pandas as pd

    from trackmodel.cli import main

    out = tmp_path / "c.csv"
    assert main(["uncertainty", "hill", "--samples", "1", "--seed", "5", "--contact",
                 "unilateral", "--json", "--samples-out", str(out)]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["contact"] == "unilateral" and d["wheel_path"] == "point"
    assert "lift_off_kmh" not in d["quantiles"] and "ride_limited_kmh" not in d["quantiles"]
    row = pd.read_csv(out).iloc[0]
    e = simulate(uq.params_from_row(row), hill(), [25 / 3.6],
                         outputs=["y_o_ddot"], model="unilateral").extrema("y_o_ddot")
    assert row["hull_accel_max_v25"] == pytest.approx(e["max"][0], rel=1e-9)
    assert row["hull_accel_min_v25"] == pytest.approx(e["min"][0], rel=1e-9)


# -- the critical-speed search of a non-linear model ------------------------------------------
class _Scaled:
    """A stand-in model whose peaks are the linear model's times a factor (times ``low_boost``
    below 12 km/h): its critical speeds are the linear model's at the limit divided by the
    factor, a closed-form relation to check the search through another model."""

    computes = ("peaks", "critical")

    def __init__(self, factor, low_boost=1.0):
        self.factor, self.low_boost = factor, low_boost

    def hull_peaks(self, plist, road, speeds, s):
        r = pg.LinearModel().hull_peaks(plist, road, speeds, s)
        f = self.factor * np.where(np.asarray(speeds) < 12 / 3.6, self.low_boost, 1.0)
        return r * f[:, None]


@pytest.mark.parametrize("factor", [1.0005, 0.9, 1.3])
def test_another_models_critical_speed_is_the_linear_one_at_the_scaled_limit(priors, monkeypatch,
                                                                             factor):
    """peak_model(v) = factor peak_linear(v) reaches L where peak_linear reaches L / factor:
    the model's search agrees with the linear model's at the limits divided by the factor (a
    finer tolerance), to the model's tolerance."""
    monkeypatch.setitem(pg.MODELS, "scaled", _Scaled(factor))
    vals = priors.sample(3, np.random.default_rng(4))
    s = pg.UQSettings(model="scaled", xtol_kmh=0.25)
    got = pg.evaluate(vals, priors, s, chunk_size=3)
    lin = pg.UQSettings(limits_g=tuple(g / factor for g in s.limits_g), xtol_kmh=0.01)
    want = pg.evaluate(vals, priors, lin, chunk_size=3)
    want_keys = [k for k in want if k.startswith("critical_speed_")]   # in limit order
    assert np.isfinite(want[want_keys[0]]).sum() >= 2     # most draws reach the limit
    for lg, wk in zip(s.limits_g, want_keys):
        tag = f"{lg:g}".replace(".", "p")
        np.testing.assert_allclose(got[f"critical_speed_{tag}g_kmh"], want[wk], atol=0.25)


def test_search_keeps_the_first_crossing(priors, monkeypatch):
    """A model whose 10 km/h peak is 5x the linear one reaches 3.2 g already at 10 km/h (the
    grid's lowest speed), far below the linear speed: the search reports 10 km/h."""
    monkeypatch.setitem(pg.MODELS, "scaled", _Scaled(1.0005, low_boost=5.0))
    vals = priors.sample(2, np.random.default_rng(4))
    s = pg.UQSettings(model="scaled", xtol_kmh=0.25)
    got = pg.evaluate(vals, priors, s, chunk_size=1)
    pk10 = np.maximum(np.abs(got["hull_accel_min_v10"]), got["hull_accel_max_v10"]) / 9.80665
    assert np.all(pk10 > 4.0)                       # both limits reached at 10 km/h
    np.testing.assert_array_equal(got["critical_speed_3p2g_kmh"], 10.0)
    np.testing.assert_array_equal(got["critical_speed_4g_kmh"], 10.0)


def _cheap_contact_settings():
    # two Table 1 speeds keep the test short (each contact case costs about a second)
    return pg.UQSettings(model="unilateral", speeds_kmh=(10.0, 25.0), xtol_kmh=0.25)


@pytest.fixture(scope="module")
def contact_mc(priors):
    return uq.monte_carlo(2, 31, priors, _cheap_contact_settings(), chunk_size=1)


@pytest.mark.slow
def test_contact_monte_carlo_reproducible_any_chunking_and_workers(priors, contact_mc):
    """Same seed, same numbers, bit for bit: in one chunk of two draws, and one draw per
    chunk on a two-worker dask LocalCluster (each draw's contact runs depend on that draw
    only)."""
    s = _cheap_contact_settings()
    b = uq.monte_carlo(2, 31, priors, s, chunk_size=2)
    c = uq.monte_carlo(2, 31, priors, s, chunk_size=1, map_fn=uq.chunk_map(2))
    for other in (b, c):
        np.testing.assert_array_equal(other.values, contact_mc.values)
        assert other.results.keys() == contact_mc.results.keys()
        for k in contact_mc.results:
            np.testing.assert_array_equal(other.results[k], contact_mc.results[k], err_msg=k)


def test_contact_draw_agrees_with_separate_contact_runs(priors, contact_mc):
    """Independent path: the draw's parameter set rebuilt from its samples row
    (params_from_row), run alone through simulate(..., model="unilateral").  Its 25 km/h extrema
    (refined between grid points) are the study's; its 3.2 g critical speed, found by Brent's
    method on the peak of separate runs (to 1e-3 km/h), is the study's to the study's
    tolerance (0.25 km/h), and the peak stays below 3.2 g at 10 km/h and 1 km/h below the
    crossing (the crossing is the first one)."""
    from scipy.optimize import brentq


    row = contact_mc.frame().iloc[1]
    p = uq.params_from_row(row)
    lim = 3.2 * 9.80665

    def peak(v_kmh):
        e = simulate(p, hill(), [v_kmh / 3.6], outputs=["y_o_ddot"], model="unilateral").extrema("y_o_ddot")
        return e["min"][0], e["max"][0]

    lo, hi = peak(25.0)
    assert row["hull_accel_min_v25"] == pytest.approx(lo, rel=1e-9)
    assert row["hull_accel_max_v25"] == pytest.approx(hi, rel=1e-9)
    got = row["critical_speed_3p2g_kmh"]

    def g(v):
        return max(-peak(v)[0], peak(v)[1]) - lim

    assert g(10.0) < 0 and g(got - 1.0) < 0 and g(got + 1.0) > 0
    want = brentq(g, got - 1.0, got + 1.0, xtol=1e-3)
    assert got == pytest.approx(want, abs=0.25)


def test_critical_on_a_prefix_of_the_draws(priors, monkeypatch):
    """critical_on=2 of 3 draws: the critical speeds of the first two only, equal to those of
    the run over all three; the peaks of all three (a draw's chunk is split where needed)."""
    monkeypatch.setitem(pg.MODELS, "scaled", _Scaled(1.0005))
    vals = priors.sample(3, np.random.default_rng(4))
    s = pg.UQSettings(model="scaled", xtol_kmh=0.25)
    full = pg.evaluate(vals, priors, s, chunk_size=2)
    part = pg.evaluate(vals, priors, s, chunk_size=2, critical_on=2)
    for k in full:
        want = full[k][:2] if k.startswith("critical") else full[k]
        np.testing.assert_allclose(part[k], want, rtol=1e-12, err_msg=k)
    with pytest.raises(ValueError, match="critical_on"):
        pg.evaluate(vals, priors, s, critical_on=4)


# -- an asymmetric vehicle (issue 24: a bug hidden by the reference set's symmetry) ---------
ASYM_L = [1.375, 0.705, 0.035, -0.635, -1.305]       # centroid 3.5 cm behind mid-running-gear


def _asym_base():
    return reference_params().replace(name="asym", L=ASYM_L)


def test_to_params_at_the_base_values_is_the_base_set_on_an_asymmetric_vehicle():
    """Invariant: every factor at the base set's own value gives back the base set, stations
    included (the old ``L + (L1 + L5)/2`` moved them by twice the offset, 7 cm here)."""
    pr = tp.load_priors(base=_asym_base())
    got = pr.to_params(pr.reference_values()[None])[0]
    np.testing.assert_allclose(got.L, ASYM_L, rtol=0, atol=1e-12)
    assert got.replace(name="asym") == _asym_base().replace(L=got.L)


def test_to_params_offset_and_span_on_an_asymmetric_vehicle():
    """Hand-worked: span 2.68 m -> 2.68 * 1.1, offset -0.035 -> +0.1 m: the stations keep
    their relative spacing about the mid-running-gear point and that point sits at -offset."""
    pr = tp.load_priors(base=_asym_base())
    vals = pr.reference_values()
    j_span, j_off = pr.names.index("span"), pr.names.index("x_c")
    assert vals[j_span] == pytest.approx(2.68) and vals[j_off] == pytest.approx(-0.035)
    vals[j_span], vals[j_off] = 2.68 * 1.1, 0.1
    L = np.array(pr.to_params(vals[None])[0].L)
    mid = np.array(ASYM_L) - 0.035    # about the mid point (L1 + L5)/2 = 0.035 m, by hand
    np.testing.assert_allclose(L, mid * 1.1 - 0.1, atol=1e-12)


# -- priors relative to the build's set --------------------------------------------------------
APC = {"M_o": 4800.0, "J_o": 11900.0, "M_w": [110.0] * 5, "k": [410e3] * 5, "D": [5e3] * 5,
       "L": ASYM_L}


def _write_set(path):
    lines = [f"{k} = {v!r}" for k, v in APC.items()]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_relative_priors_are_centred_on_the_set(tmp_path):
    """Each relative range is [a, b] times the set's own value (the offset: own + [a, b] span),
    its mode the set's value; the draws at those values give the set back."""
    import tomllib
    from importlib import resources

    base = load_params(_write_set(tmp_path / "apc.toml"))
    pr = tp.load_priors("relative", base=base)
    raw = tomllib.loads(resources.files("trackmodel.data.priors").joinpath(
        "relative.toml").read_text())["factors"]
    own = {"M_o": 4800.0, "J_o": math.sqrt(11900.0 / 4800.0), "M_w": 110.0, "K_w": 2e6,
           "D_w": 2000.0, "span": 2.68, "x_c": -0.035}
    for f in pr.factors:
        a, b = raw[f.name]["relative"]
        if f.apply == "centroid_offset":
            assert (f.lo, f.hi) == pytest.approx((-0.035 + a * 2.68, -0.035 + b * 2.68))
        else:
            assert (f.lo, f.hi) == pytest.approx((a * own[f.name], b * own[f.name]))
        assert f.mode == pytest.approx(own[f.name]) and f.relative == (a, b)
        assert len(f.source) > 80, f.name             # the reason, in words
    got = pr.to_params(pr.reference_values()[None])[0]
    for k in ("M_o", "J_o", "M_w", "K_w", "D_w", "k", "D", "L"):
        np.testing.assert_allclose(getattr(got, k), getattr(base, k), rtol=1e-12, atol=1e-12)


def test_all_stations_factor_keeps_the_sets_station_ratios():
    base = reference_params().replace(M_w=[60.0, 60.0, 90.0, 60.0, 120.0])
    pr = tp.load_priors("relative", base=base)
    v = pr.reference_values()
    v[pr.names.index("M_w")] = 30.0                   # station 1 halved: every station halved
    np.testing.assert_allclose(pr.to_params(v[None])[0].M_w, [30, 30, 45, 30, 60])


def test_default_priors_reference_only_for_the_reference_values(tmp_path):
    assert tp.default_priors("reference") == "reference"
    assert tp.default_priors(reference_params().replace(name="copy")) == "reference"
    assert tp.default_priors(_write_set(tmp_path / "apc.toml")) == "relative"


@pytest.mark.parametrize("body, field", [
    ('relative = [1.2, 0.9]', "factors.M_o.relative"),
    ('relative = [0.9]', "factors.M_o.relative"),
    ('relative = [0.9, 1.1]\nlo = 1.0', "factors.M_o.lo"),
    ('lo = 1.0\nhi = 2.0', "factors.M_o.mode"),
    ('relative = ["a", 1.1]', "factors.M_o.relative")])
def test_bad_priors_file_names_file_and_field(tmp_path, capsys, monkeypatch, body, field):
    """Library and CLI: one line naming the file and the field; exit 2, nothing written."""
    from trackmodel.cli import main

    f = tmp_path / "my_priors.toml"
    f.write_text('[factors.M_o]\nparam = "M_o"\napply = "scalar"\nunit = "kg"\n'
                 f'dist = "uniform"\nsource = "a reason"\n{body}\n')
    with pytest.raises(tp.PriorError, match=f"my_priors.toml: {field}"):
        tp.load_priors(f)
    out = tmp_path / "out"
    out.mkdir()
    monkeypatch.chdir(out)
    assert main(["uncertainty", "hill", "--priors", str(f), "--samples", "2",
                 "--samples-out", "s.csv", "--json"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "my_priors.toml" in err and field in err
    assert list(out.iterdir()) == []


def test_cli_params_priors_strict_json_and_censored_csv(tmp_path, capsys):
    """--params F: relative priors by default, the set's name in the JSON; the JSON is strict;
    the samples CSV has no nan/inf text, a censored cell is empty with its flag and bound."""
    import json

    import pandas as pd

    from trackmodel.cli import main

    f = _write_set(tmp_path / "apc.toml")
    out = tmp_path / "s.csv"
    assert main(["uncertainty", "hill", "--params", str(f), "--samples", "4", "--seed", "3",
                 "--json", "--samples-out", str(out)]) == 0
    text = capsys.readouterr().out
    d = json.loads(text, parse_constant=lambda c: pytest.fail(f"not strict JSON: {c}"))
    assert d["priors"] == "relative" and d["params"] == "apc"
    csv = out.read_text()
    assert not any(w in csv.lower() for w in ("nan", "inf"))
    df = pd.read_csv(out, keep_default_na=False)
    for k in ("critical_speed_3p2g_kmh", "lift_off_kmh"):
        for _, row in df.iterrows():
            flag = row[f"{k}_censored"]
            assert flag in ("", "above", "below")
            assert (row[k] == "") == (flag != "") == (row[f"{k}_bound"] != "")
        q = d["quantiles"][k]
        n_ab = int((df[f"{k}_censored"] == "above").sum())
        assert q["n_above"] == n_ab and q["n"] == 4
    # the base of the priors is the file's set: sample 0 at the file's k, D
    assert df.loc[0, "k_1"] == 410e3 and df.loc[0, "D_3"] == 5e3


def test_censor_and_censored_quantiles_by_hand():
    import dataclasses
    s = dataclasses.replace(pg.UQSettings(), lift_v=(1.0, 64.0))   # lift-off: 1 .. 64 km/h
    v = np.array([1.0, 1.0, 1.3, 2.0, np.nan])
    flags = [c.flag for c in uq.censor("lift_off_kmh", v, s)]
    assert flags == ["below", "below", "exact", "exact", "above"]
    # a wheel that lifts at rest: 0, exactly (not a bound at the floor)
    rest = uq.censor("lift_off_kmh", [0.0], s)[0]
    assert rest.flag == "exact" and rest.value == 0.0
    cq = uq.censored_quantiles("lift_off_kmh", v, s, q=(0.05, 0.5, 0.7, 0.95))
    assert (cq["n"], cq["n_above"], cq["n_below"]) == (5, 1, 2)
    assert (cq["below_bound"], cq["above_bound"]) == (1.0, 64.0)
    qs = cq["quantiles"]
    # positions 0.2, 2, 2.8, 3.8 of 0..4: the first uses a below draw, the last the above one
    assert qs[0.05].flag == "below" and qs[0.05].bound == 1.0
    assert qs[0.5].flag == "exact" and qs[0.5].value == pytest.approx(1.3)
    assert qs[0.7].value == pytest.approx(1.3 + 0.8 * 0.7)
    assert qs[0.95].flag == "above" and qs[0.95].bound == 64.0
    assert all(c.flag == "exact" for c in uq.censor("hull_accel_min_v10", [-1.0, 5.0], s))
    assert uq.search_range("critical_speed_4g_kmh", s) == (10.0, 60.0)


def test_censored_columns_put_no_inf_in_a_file():
    """A quantile beyond the search's top (inf) or at its floor becomes (empty, bound, flag)."""
    import math

    import pandas as pd

    from trackmodel.pipeline import format_frame
    s = pg.UQSettings()
    top, floor = float(s.crit_v[-1]), float(s.lift_v[0])
    t = pd.DataFrame({"q5": [20.0, floor, -12.0], "q95": [math.inf, 3.0, -8.0]},
                     index=pd.Index(["critical_speed_3p2g_kmh", "lift_off_kmh",
                                     "hull_accel_min_v10"], name="quantity"))
    c = uq.censored_columns(t, s).set_index("quantity")
    assert list(c.columns) == ["q5", "q5_bound", "q5_censored", "q95", "q95_bound", "q95_censored"]
    assert c.loc["critical_speed_3p2g_kmh", "q5"] == 20.0
    assert (c.loc["critical_speed_3p2g_kmh", "q95_bound"], c.loc["critical_speed_3p2g_kmh",
            "q95_censored"]) == (top, "above")
    assert math.isnan(c.loc["critical_speed_3p2g_kmh", "q95"])
    assert (c.loc["lift_off_kmh", "q5_bound"], c.loc["lift_off_kmh", "q5_censored"]) == (floor, "below")
    assert c.loc["hull_accel_min_v10", "q95"] == -8.0              # not searched: never censored
    assert "inf" not in format_frame(c.reset_index())
    with pytest.raises(ValueError, match="inf"):
        format_frame(t.reset_index())


def test_lift_off_is_zero_exactly_where_a_wheel_lifts_at_rest(ref):
    """The zero-speed limit: a set whose vehicle at rest on the block already has a track
    force below zero (soft track, stiff suspension: the block's height goes to the springs)
    gets lift-off speed 0; the reference set, whose wheels keep a load at rest, is searched
    and lifts above the floor of the search."""
    from trackmodel.validity import rest_minimum
    road = pg.UQSettings().road
    soft = ref.replace(K_w=[0.3e6] * 5, k=[400e3] * 5)
    assert rest_minimum(soft, road)["margin"] < 0 <= rest_minimum(ref, road)["margin"]
    s = pg.UQSettings(speeds_kmh=(25.0,), limits_g=(3.2,))

    class Given:                     # priors that turn row j into the j-th of the two sets
        def to_params(self, values):
            return [[soft, ref][int(j)] for j in np.asarray(values)[:, 0]]

    out = pg.evaluate_chunk(pg.SampleChunk(np.array([[0.0], [1.0]]), Given(), s))
    assert out["lift_off_kmh"][0] == 0.0
    assert out["lift_off_kmh"][1] > s.lift_v[0]

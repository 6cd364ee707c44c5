"""Metrics: settling time (closed forms), critical speed (root and earliest crossing)."""
import numpy as np
import pytest

import trackmodel as tm
from trackmodel.metrics import critical_speed, peak_abs_accel, settling_time


def test_settling_time_of_an_exponential():
    # y = exp(-t/tau) leaves the 5 % band for the last time at tau ln 20 (closed form).
    tau = 0.4
    t = np.linspace(0, 5, 5001)
    ts = settling_time(t, np.exp(-t / tau), band=0.05)
    assert ts == pytest.approx(tau * np.log(20), abs=1e-6)
    ts2 = settling_time(t, np.exp(-t / tau), band=0.02)
    assert ts2 == pytest.approx(tau * np.log(50), abs=1e-6)


def test_settling_time_reference_and_absolute_band():
    t = np.linspace(0, 5, 5001)
    y = 2 * np.exp(-t)
    assert settling_time(t, y, absolute=0.2) == pytest.approx(np.log(10), abs=1e-6)
    assert settling_time(t, y, absolute=0.2, t_ref=1.0) == pytest.approx(np.log(10) - 1, abs=1e-6)
    assert settling_time(t, np.zeros_like(t), absolute=0.1) == 0.0


def test_settling_time_is_vectorised():
    t = np.linspace(0, 5, 5001)
    taus = np.array([0.2, 0.5, 1.0])
    y = np.exp(-t[None, :] / taus[:, None])
    assert np.allclose(settling_time(t, y), taus * np.log(20), atol=1e-6)


def test_critical_speed_solves_peak_equals_limit(ref):
    road = tm.hill()
    limit = 3.2 * 9.80665
    cs = critical_speed(ref, road, limit, v_min=2 / 3.6, v_max=60 / 3.6, n_sweep=30)
    assert cs.found and cs.bracket[0] <= cs.speed_mps <= cs.bracket[1]
    assert peak_abs_accel(ref, road, [cs.speed_mps])[0] == pytest.approx(limit, rel=1e-5)
    # no earlier crossing: an independent, finer sweep below the result stays under the limit
    V = np.linspace(2 / 3.6, cs.speed_mps * 0.999, 150)
    assert np.all(peak_abs_accel(ref, road, V) < limit)


def test_critical_speed_not_reached(ref):
    cs = critical_speed(ref, tm.hill(h=0.01), 4 * 9.80665, v_max=30 / 3.6, n_sweep=10)
    assert not cs.found and np.isnan(cs.speed_mps)


def test_critical_speed_earliest_crossing_of_a_non_monotonic_peak(monkeypatch, ref):
    # A peak curve that crosses the limit at 10, falls back below at 20 and crosses again at
    # 30 m/s: the solver must return the first crossing.
    from trackmodel import metrics

    def fake_peak(params, road, speeds, output="y_o_ddot", **kw):
        v = np.asarray(speeds, float)
        return 1.0 + np.sin(np.pi * (v - 5.0) / 10.0) * (v < 20) + (v >= 20) * (v - 29.0)

    monkeypatch.setattr(metrics, "peak_abs_accel", fake_peak)
    cs = metrics.critical_speed(ref, tm.hill(), 1.0 + 1e-9, v_min=0.5, v_max=40.0, n_sweep=80)
    assert cs.speed_mps == pytest.approx(5.0, abs=1e-4)


# ---- the critical speed's outcome as a censored value (issue 24) ------------------------------

def test_from_crossing_three_outcomes_hand_worked():
    """peak(V) = V on the sweep 1, 2, 3 m/s: the search of g = peak - limit, by hand."""
    from trackmodel.search import first_crossing
    from trackmodel.censored import above, below, exact
    from trackmodel.metrics import CriticalSpeed

    def cs(limit):
        r = first_crossing(lambda i, v: v - limit, 1, 1.0, 3.0, n_sweep=3, xtol=1e-12)
        return CriticalSpeed.from_crossing(r, 0, limit)

    # never reaches 10: not reached up to V[-1] = 3 m/s
    assert cs(10.0).outcome == above(3.0)
    # already over 0.5 at V[0]: at or below 1 m/s
    assert cs(0.5).outcome == below(1.0)
    # first over 1.8 at V[1] = 2: the root in [V[0], V[1]], exact for a linear g
    c = cs(1.8)
    assert c.outcome == exact(1.8) and c.bracket == (1.0, 2.0)
    assert c.outcome_kmh == exact(1.8 * 3.6)
    np.testing.assert_allclose(c.sweep_peak, [1.0, 2.0, 3.0], rtol=0, atol=1e-15)


def test_critical_speed_outcomes_and_strict_json(ref):
    import json

    lo = critical_speed(ref, tm.hill(h=0.01), 4 * 9.80665, v_max=30 / 3.6, n_sweep=10)
    assert lo.outcome.flag == "above" and lo.outcome.bound == pytest.approx(30 / 3.6)
    d = lo.to_dict()
    assert d["critical_speed_kmh"] == {"value": None, "bound": 30.0, "censored": "above"}
    assert d["bracket_kmh"] is None
    json.dumps(d, allow_nan=False)                   # raises on NaN or inf
    # 0.01 g is exceeded at 1 km/h already (the block's peak there is about 0.14 g)
    hi = critical_speed(ref, tm.hill(), 0.01 * 9.80665, v_max=30 / 3.6, n_sweep=10)
    assert hi.outcome.flag == "below" and hi.outcome_kmh.bound == pytest.approx(1.0)
    json.dumps(hi.to_dict(), allow_nan=False)
    ok = critical_speed(ref, tm.hill(), 3.2 * 9.80665, v_min=2 / 3.6, v_max=60 / 3.6, n_sweep=30)
    d = ok.to_dict()
    assert d["critical_speed_kmh"]["censored"] is None
    assert d["critical_speed_kmh"]["value"] == pytest.approx(ok.speed_mps * 3.6, abs=1e-6)
    assert d["bracket_kmh"][0] <= d["critical_speed_kmh"]["value"] <= d["bracket_kmh"][1]


def test_progressive_sweep_finds_the_same_first_crossing(monkeypatch, ref):
    """progressive=True runs the sweep one speed at a time from the lowest and stops at the
    first that reaches the limit: on a peak curve with two windows over the limit (10-20 and
    from 30 m/s, hand-made) the same first crossing and bracket as the whole sweep, with the
    speeds after it not run (NaN) and none run above the crossing's sweep point."""
    from trackmodel import metrics

    asked = []

    def fake_peak(params, road, speeds, output="y_o_ddot", **kw):
        v = np.asarray(speeds, float)
        asked.extend(v.tolist())
        return 1.0 + np.sin(np.pi * (v - 5.0) / 10.0) * (v < 20) + (v >= 20) * (v - 29.0)

    monkeypatch.setattr(metrics, "peak_abs_accel", fake_peak)
    kw = dict(v_min=0.5, v_max=40.0, n_sweep=80)
    full = metrics.critical_speed(ref, tm.hill(), 1.5, **kw)
    n_full = len(asked)
    asked.clear()
    prog = metrics.critical_speed(ref, tm.hill(), 1.5, progressive=True, **kw)
    # sin(pi (v - 5)/10) = 0.5 first at v = 5 + 10/6 m/s
    assert prog.speed_mps == pytest.approx(5.0 + 10.0 / 6.0, abs=1e-4)
    assert prog.speed_mps == full.speed_mps and prog.bracket == full.bracket
    j = int(np.searchsorted(full.sweep_speed_mps, prog.bracket[1]))
    np.testing.assert_array_equal(prog.sweep_peak[:j + 1], full.sweep_peak[:j + 1])
    assert np.all(np.isnan(prog.sweep_peak[j + 1:]))
    assert max(asked) <= prog.bracket[1] and len(asked) < n_full

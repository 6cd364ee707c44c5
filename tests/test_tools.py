"""The shared helpers of trackmodel._tools: the field validator's one-line messages, the
first-crossing rule on sampled values, piecewise-linear evaluation.

Expected values come from closed forms (a straight line, a power law, a hand-built polyline),
never from the code under test.
"""
import math

import numpy as np
import pytest

from trackmodel import _tools as tl
from trackmodel.inputs import InputError
from trackmodel.params import ParameterError


# -- the field validator ----------------------------------------------------------------------
def _message(call):
    with pytest.raises(ValueError) as e:
        call()
    msg = str(e.value)
    assert "\n" not in msg
    return msg


@pytest.mark.parametrize("call, expected", [
    (lambda: tl.check_number(0.0, "xtol", lo=0.0), "xtol: got 0.0; allowed: finite and > 0"),
    (lambda: tl.check_number(-1, "settle", lo=0.0, lo_open=False, unit="s"),
     "settle: got -1 s; allowed: finite and >= 0"),
    (lambda: tl.check_number(math.nan, "speed", lo=0.0, unit="m/s"),
     "speed: got nan m/s; allowed: finite and > 0"),
    (lambda: tl.check_number(math.inf, "x1"), "x1: got inf; allowed: finite"),
    (lambda: tl.check_number(91, "beta_deg", lo=0.0, hi=90.0),
     "beta_deg: got 91; allowed: 0 < beta_deg <= 90"),
    (lambda: tl.check_number("abc", "speed", lo=0.0), "speed: got 'abc'; allowed: finite and > 0"),
    (lambda: tl.check_number(None, "dt", lo=0.0), "dt: got None; allowed: finite and > 0"),
    (lambda: tl.check_number(True, "dt", lo=0.0), "dt: got True; allowed: finite and > 0"),
    (lambda: tl.check_number(0.0, "M_o", lo=0.0, allowed="finite and > 0 (kg)", fmt="g"),
     "M_o: got 0; allowed: finite and > 0 (kg)"),
    (lambda: tl.check_int(0, "--n", lo=1, hi=10), "--n: got 0; allowed: an integer in [1, 10]"),
    (lambda: tl.check_int(2.5, "n_sweep", lo=2), "n_sweep: got 2.5; allowed: an integer >= 2"),
    (lambda: tl.check_int(True, "seed", lo=0), "seed: got True; allowed: an integer >= 0"),
    (lambda: tl.check_range(2.0, 1.0, "v_min, v_max"),
     "v_min, v_max: got (2.0, 1.0); allowed: 0 < v_min < v_max"),
    (lambda: tl.check_range(0.0, 1.0, "v_min, v_max"),
     "v_min, v_max: got (0.0, 1.0); allowed: 0 < v_min < v_max"),
    (lambda: tl.check_choice("cubic", "scale", ("linear", "loglog")),
     "scale: got 'cubic'; allowed: linear, loglog"),
])
def test_validator_writes_one_line_naming_the_field_value_and_range(call, expected):
    assert _message(call) == expected


def test_rule_error_states_the_problem_or_only_what_is_allowed():
    e = tl.rule_error("outputs", "unknown output 'zz'", "y_o, theta")
    assert str(e) == "outputs: unknown output 'zz'; allowed: y_o, theta"
    assert str(tl.rule_error("speeds", None, "finite speeds > 0")) == \
        "speeds: allowed: finite speeds > 0"
    assert type(e) is tl.TrackmodelError
    assert type(tl.rule_error("k", "missing", "a name", error=KeyError)) is KeyError


def test_one_exception_base_for_the_package_and_it_is_a_value_error():
    import trackmodel as tm
    from trackmodel.priors import PriorError
    assert tm.TrackmodelError is tl.TrackmodelError and issubclass(tl.TrackmodelError, ValueError)
    for cls in (tm.ParameterError, tm.InputError, tm.SolverError, PriorError):
        assert issubclass(cls, tl.TrackmodelError), cls
    assert type(tl.field_error("x", 1, "finite")) is tl.TrackmodelError
    # a module's own check raises the base, with the one-line text
    from trackmodel import design
    with pytest.raises(tl.TrackmodelError, match=r"^peak: got 'x'; allowed: 'exact' or 'grid'$"):
        design.design_map([1e5], [1e4], peak="x", progress=False)


def test_validator_returns_the_value_and_accepts_the_edges():
    assert tl.check_number("2.5", "x", lo=0.0) == 2.5
    assert tl.check_number(0.0, "x", lo=0.0, lo_open=False) == 0.0
    assert tl.check_number(90, "beta_deg", lo=0.0, hi=90.0) == 90.0
    assert tl.check_int(np.int64(3), "n", lo=1) == 3 and tl.check_int(4.0, "n") == 4
    assert tl.check_range(1, 2, "lo, hi") == (1.0, 2.0)
    assert tl.check_choice("hill", "kind", ("hill", "terrain")) == "hill"


def test_validator_raises_the_class_it_is_given():
    with pytest.raises(InputError):
        tl.check_number(-1, "speed", lo=0.0, error=InputError)
    with pytest.raises(ParameterError):
        tl.check_int(0, "n", lo=1, error=ParameterError)
    e = tl.field_error("--samples-out", "x.txt", "a path ending in .csv", error=InputError)
    assert isinstance(e, InputError) and str(e) == \
        "--samples-out: got 'x.txt'; allowed: a path ending in .csv"


# -- the first crossing of sampled values -----------------------------------------------------
def test_sampled_crossing_of_a_straight_line_is_exact():
    v = np.linspace(0.0, 10.0, 11)
    y = 3.0 * v - 4.0                       # crosses 11 at v = 5 exactly, 12.5 at v = 5.5
    assert tl.first_crossing_sampled(v, y, 11.0) == pytest.approx(5.0, abs=1e-12)
    assert tl.first_crossing_sampled(v, y, 12.5) == pytest.approx(5.5, abs=1e-12)


def test_sampled_crossing_loglog_is_exact_for_a_power_law():
    v = np.geomspace(2.0, 100.0, 14)
    y = 0.01 * v ** 2.5                     # y = 6 at v = (600)^(1/2.5)
    want = 600.0 ** (1 / 2.5)
    assert tl.first_crossing_sampled(v, y, 6.0, scale="loglog") == pytest.approx(want, rel=1e-12)
    lin = tl.first_crossing_sampled(v, y, 6.0)              # a chord of a convex curve: above
    assert lin < want


def test_sampled_crossing_edges_first_of_several_never_and_at_once():
    v = np.arange(6.0)
    y = np.array([0.0, 2.0, 0.0, 0.0, 4.0, 0.0])           # reaches 1 first between 0 and 1
    assert tl.first_crossing_sampled(v, y, 1.0) == pytest.approx(0.5)
    assert math.isnan(tl.first_crossing_sampled(v, y, 5.0))
    assert tl.first_crossing_sampled(v, y + 10.0, 1.0) == 0.0
    assert tl.first_crossing_sampled(v, y, 2.0) == 1.0     # reached exactly at a sample


@pytest.mark.parametrize("f, a, b", [
    (lambda x: x ** 3 - 2 * x - 5, 2.0, 3.0),
    (lambda x: x - np.cos(x), 0.1, 1.0),
    (lambda x: np.tanh(20 * (x - 0.3)) + 0.1, 0.05, 2.0),
])
@pytest.mark.parametrize("xtol", [1e-4, 1e-12])
def test_first_crossing_is_within_xtol_of_scipys_brentq(f, a, b, xtol):
    """The one search's tolerance rule: within ``xtol`` of the root (scipy's Brent to 1e-15,
    an independent method), in fewer iterations than bisection would need."""
    from scipy.optimize import brentq

    want = brentq(f, a, b, xtol=1e-15)
    from trackmodel.search import first_crossing

    r = first_crossing(lambda i, v: f(v), 1, a, b, n_sweep=2, xtol=xtol)
    assert abs(r.speed_mps[0] - want) <= xtol + 4e-16
    assert r.iterations[0] <= math.ceil(math.log2((b - a) / xtol))
    assert r.outcome().flag == "exact"


def test_the_sampled_crossing_metrics_exports_is_the_one_rule():
    from trackmodel import metrics
    assert metrics.first_crossing_sampled is tl.first_crossing_sampled


# -- piecewise-linear evaluation --------------------------------------------------------------
def test_pwl_eval_value_and_right_slope_with_a_jump():
    tk = np.array([0.0, 1.0, 1.0, 3.0])      # ramp 0 -> 2, jump to 5, ramp down to 1
    zk = np.array([0.0, 2.0, 5.0, 1.0])
    t = np.array([-1.0, 0.0, 0.5, 1.0, 2.0, 3.0, 4.0])
    val, slope = tl.pwl_eval(tk, zk, t)
    np.testing.assert_allclose(val, [0.0, 0.0, 1.0, 5.0, 3.0, 1.0, 1.0], atol=1e-15)
    np.testing.assert_allclose(slope, [0.0, 2.0, 2.0, -2.0, -2.0, 0.0, 0.0], atol=1e-15)
    v1, s1 = tl.pwl_eval(np.array([2.0]), np.array([7.0]), t)
    assert np.all(v1 == 7.0) and np.all(s1 == 0.0)

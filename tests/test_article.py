"""The article's data and its literal printed models (trackmodel.article: tables and printed).

Expected values come from the printed tables (transcribed independently here), from hand
arithmetic, or from physics (an isolated wheel with a negative spring), never from the code.
"""
import importlib
import math

import numpy as np
import pytest
from scipy.linalg import expm

from trackmodel import article as ar
from trackmodel.article import printed, tables
from trackmodel.inputs import hill
from trackmodel.model import mass_damping_stiffness, state_space
from trackmodel.params import reference_params
from trackmodel.solver import simulate, simulate_ss


@pytest.fixture(scope="module")
def ref():
    return reference_params()


@pytest.fixture(scope="module")
def asym(ref):
    # everything the printed equations get wrong made visible: L3 != 0, unequal k, dampers at
    # every station, unequal wheels
    return ref.replace(L=[1.3, 0.7, -0.15, -0.6, -1.1], k=[100e3, 125e3, 110e3, 95e3, 130e3],
                       D=[20e3, 2e3, 3e3, 4e3, 15e3], M_w=[58.0, 60.0, 62.0, 64.0, 66.0],
                       K_w=[1.8e6, 1.9e6, 2.0e6, 2.1e6, 2.2e6], D_w=[1.5e3, 1.8e3, 2e3, 2.2e3, 2.5e3])


# -- the tables -------------------------------------------------------------------------------
def test_table2_duplicates_table1_cell_for_cell():
    # printed: Table 2 (terrain) == Table 1 (hill) in every cell
    assert ar.TABLE2.accel_min == (-15.79, -35.79, -44.60, -48.65)
    assert ar.TABLE2.accel_max == (13.69, 32.64, 39.19, 45.95)
    assert ar.TABLE2.settling_s == (3.53, 2.0, 1.69, 1.54)
    for f in ("speeds_kmh", "accel_min", "accel_max", "settling_s"):
        assert getattr(ar.TABLE2, f) == getattr(ar.TABLE1, f)
    # ... while the text of section 7 runs the terrain at 10, 25, 40 and 50 km/h
    assert set(ar.TABLE2_TEXT_SPEEDS_KMH) != set(ar.TABLE2.speeds_kmh)


def test_mph_conversion():
    assert ar.TABLE3.speeds_kmh[0] == pytest.approx(8.04672, abs=1e-9)
    assert ar.TABLE3.speeds_kmh[1] == pytest.approx(24.14016, abs=1e-9)


def test_table3_differences_from_its_own_numbers():
    d = ar.table3_differences()
    assert d[("Min", "5 Mph")] == pytest.approx(100 * 0.22 / 12.34, rel=1e-9)
    assert d[("Max", "5 Mph")] == pytest.approx(100 * 0.08 / 10.37, rel=1e-9)
    assert d[("Min", "15 Mph")] == pytest.approx(100 * 0.42 / 35.5, rel=1e-9)
    assert d[("Max", "15 Mph")] == pytest.approx(100 * 0.09 / 31.1, rel=1e-9)


def test_table3_scrambled_columns_resolved():
    cells = [c["cell"] for c in ar.table3_difference_assignment()]
    # printed left to right ~2, ~1.2, ~1, ~0.3 %: they are Min/5, Min/15, Max/5, Max/15
    assert cells == [("Min", "5 Mph"), ("Min", "15 Mph"), ("Max", "5 Mph"), ("Max", "15 Mph")]
    wrong = [c for c in ar.table3_difference_assignment() if not c["label_correct"]]
    assert len(wrong) == 2


def test_table_critical_speed_by_hand():
    lim = 3.2 * 9.80665
    assert ar.table_critical_speed(lim) == pytest.approx(10 + 15 * (lim - 15.79) / (35.79 - 15.79))
    lim4 = 4.0 * 9.80665
    assert ar.table_critical_speed(lim4) == pytest.approx(25 + 5 * (lim4 - 35.79) / (44.60 - 35.79))
    # 3.2 g is reached below 25 km/h: "25 km/h is safe at 3.2 g" contradicts Table 1
    assert ar.table_critical_speed(lim) < 25.0
    assert math.isnan(ar.table_critical_speed(100.0))


# -- the printed models ----------------------------------------------------------------------
@pytest.mark.parametrize("variant", ["a", "b"])
def test_no_errata_is_the_consistent_model(asym, variant):
    # built force by force here, from M, C, K in trackmodel.model: two formulations, one model
    m = ar.printed_state_space(asym, variant, errata=())
    ss = state_space(asym)
    assert np.allclose(m.A, ss.A, rtol=0, atol=1e-9 * np.abs(ss.A).max())
    assert np.allclose(m.B, ss.B, rtol=0, atol=1e-9 * np.abs(ss.B).max())


def test_variant_b_is_unstable_with_the_isolated_wheel_growth_rate(ref):
    m = ar.printed_state_space(ref, "b")
    inst = ar.instability(m)
    assert not m.stable and not inst["stable"]
    # physics: eq. (3)'s +K_w makes each wheel a mass on a negative spring k - K_w; the wheel
    # without a suspension damper (station 2) grows fastest, at
    # s = -c/2m + sqrt((c/2m)^2 + (K_w - k)/m), c = D_w; the heavy hull barely moves.
    c, mw, Kw, k = ref.D_w[1], ref.M_w[1], ref.K_w[1], ref.k[1]
    s = -c / (2 * mw) + math.sqrt((c / (2 * mw)) ** 2 + (Kw - k) / mw)
    assert inst["growth_rate_per_s"] == pytest.approx(s, rel=0.02)
    assert inst["n_unstable"] == 5          # one diverging wheel mode per station


def test_only_eq3_sign_makes_variant_b_unstable(asym):
    assert ar.printed_state_space(asym, "b", errata=("station3_rear", "eq1_2_dampers_1_5")).stable
    assert not ar.printed_state_space(asym, "b", errata=("eq3_Kw_sign",)).stable


def test_variant_a_printed_is_stable(ref):
    assert ar.printed_state_space(ref, "a").stable


def test_eq10_typo_matters_only_with_unequal_k(ref, asym):
    cons = ar.printed_state_space(ref, "a", errata=())
    typo = ar.printed_state_space(ref, "a", errata=("eq10_K1",))
    assert np.array_equal(cons.A, typo.A)          # equal k_i (the article): no effect
    cons = ar.printed_state_space(asym, "a", errata=())
    typo = ar.printed_state_space(asym, "a", errata=("eq10_K1",))
    rows = np.nonzero(np.any(cons.A != typo.A, axis=1))[0]
    assert rows.tolist() == [7]                    # only the station-2 wheel equation (Z8')


def test_station3_sign_matters_only_off_centre(ref, asym):
    for e in ("station3_front",):
        assert np.array_equal(ar.printed_state_space(ref, "a", errata=(e,)).A,
                              ar.printed_state_space(ref, "a", errata=()).A)   # L3 = 0
        assert not np.array_equal(ar.printed_state_space(asym, "a", errata=(e,)).A,
                                  ar.printed_state_space(asym, "a", errata=()).A)
    # with L3 < 0 the rear sign of eq. (2) is the right one: no change
    assert np.array_equal(ar.printed_state_space(asym, "b", errata=("station3_rear",)).A,
                          ar.printed_state_space(asym, "b", errata=()).A)


def test_dampers_and_common_wheel_matter_only_when_stations_differ(ref, asym):
    for e in ("dampers_1_5_only", "common_wheel"):
        assert np.array_equal(ar.printed_state_space(ref, "a", errata=(e,)).A,
                              ar.printed_state_space(ref, "a", errata=()).A)
        assert not np.array_equal(ar.printed_state_space(asym, "a", errata=(e,)).A,
                                  ar.printed_state_space(asym, "a", errata=()).A)


def _implied_stiffness(A, p):
    M = mass_damping_stiffness(p)[0]
    pos = np.arange(7) * 2
    return -M @ A[np.ix_(pos + 1, pos)]


def test_eq12_sign_breaks_reciprocity(ref):
    Kc = _implied_stiffness(ar.printed_state_space(ref, "a", errata=()).A, ref)
    Kp = _implied_stiffness(ar.printed_state_space(ref, "a", errata=("eq12_l4_sign",)).A, ref)
    assert np.allclose(Kc, Kc.T)
    assert not np.allclose(Kp, Kp.T)
    # the asymmetry is exactly the station-4 coupling 2 k_4 l_4 between pitch and wheel 4
    asym_part = Kp - Kp.T
    assert abs(asym_part[5, 1]) == pytest.approx(2 * ref.k[3] * abs(ref.L[3]), rel=1e-12)


def _van_loan_reference(model, inputs, t, x0=None):
    """An independent exact integrator (the one article.py carried before issue 13): between
    consecutive break points (grid and every input knot) the input is linear, and one step is
    ``x1 = Phi x0 + G1 u0 + G2 u1`` from the exponential of the augmented matrix
    ``[[A tau, B tau, 0], [0, 0, I tau], [0, 0, 0]]`` (Van Loan 1978)."""
    A, B = model.A, model.B
    n, m = B.shape
    knots = np.unique(np.concatenate(inputs.t))
    tb = np.unique(np.concatenate([t, knots[(knots > t[0]) & (knots < t[-1])]]))
    a, ad = inputs.values(tb)
    U0 = np.empty((tb.size, m))
    U0[:, 0::2], U0[:, 1::2] = a.T, ad.T
    U1 = np.zeros_like(U0)
    U1[:, 0::2] = ad.T
    x = np.zeros(n) if x0 is None else np.asarray(x0, float).copy()
    X = np.empty((tb.size, n))
    X[0] = x
    cache = {}
    for j in range(tb.size - 1):
        tau = tb[j + 1] - tb[j]
        if round(tau, 15) not in cache:
            Z = np.zeros((n + 2 * m, n + 2 * m))
            Z[:n, :n], Z[:n, n:n + m], Z[n:n + m, n + m:] = A * tau, B * tau, np.eye(m) * tau
            cache[round(tau, 15)] = expm(Z)
        E = cache[round(tau, 15)]
        x = E[:n, :n] @ x + E[:n, n:n + m] @ U0[j] + E[:n, n + m:] @ U1[j]
        X[j + 1] = x
    return (X @ model.C.T + U0 @ model.D.T)[np.isin(tb, t)]


@pytest.mark.parametrize("which", ["consistent", "printed a", "printed a asym", "printed b"])
def test_printed_models_on_simulate_ss_agree_with_an_independent_integrator(ref, asym, which):
    # the printed models run on the library's modal solver (solver.simulate_ss) against the
    # augmented-matrix integrator above, stable and unstable, from rest and from a state
    model = {"consistent": ar.consistent_state_space(ref),
             "printed a": ar.printed_state_space(ref, "a"),
             "printed a asym": ar.printed_state_space(asym, "a"),
             "printed b": ar.printed_state_space(ref, "b")}[which]
    p = asym if which.endswith("asym") else ref
    t_end = 0.15 if which == "printed b" else 1.5
    t = np.arange(int(round(t_end / 1e-3)) + 1) * 1e-3
    inp = hill().at_speed(25 / 3.6, p.L)
    x0 = np.zeros(14)
    x0[[0, 2, 4]] = 0.01, 0.005, -0.002
    for start in (None, x0):
        y = simulate_ss(model, inp, t_end=t_end, dt=1e-3, x0=start).y[0]
        y_ref = _van_loan_reference(model, inp, t, start)
        # round-off of two exact methods: relative to each output's largest value (for the
        # unstable model, which grows by about 1e11 over 0.15 s, to its largest value so far)
        scale = (np.abs(y_ref).max(axis=0) if model.stable else
                 np.maximum.accumulate(np.abs(y_ref), axis=0) + np.abs(y_ref[:20]).max(axis=0))
        assert np.all(np.abs(y - y_ref) <= 1e-8 * scale), which


def test_the_consistent_printed_model_on_simulate_ss_is_the_library_solver(ref):
    # the consistent model in printed form through simulate_ss, and the parameter set through
    # simulate: the same outputs
    road = hill()
    for v in (10 / 3.6, 40 / 3.6):
        y = simulate_ss(ar.consistent_state_space(ref), road.at_speed(v, ref.L), t_end=3.0,
                        dt=1e-3).y[0]
        r = simulate(ref, road, v, t_end=3.0, dt=1e-3, outputs=list(ar.HULL_OUTPUTS))
        scale = np.abs(r.y[0]).max(axis=0)
        assert np.all(np.abs(y - r.y[0]).max(axis=0) <= 1e-8 * scale)


def test_literal_a_on_the_reference_set_differs_only_through_eq12(ref):
    df = ar.literal_effect(ref, "a", speeds_kmh=[25], dt=1e-3, t_end=3.0)
    assert df["stable"].all()
    assert df["max_abs_diff_over_peak"].iloc[0] > 1e-4      # the printed model is different...
    only12 = ar.literal_effect(ref, "a", errata=("eq12_l4_sign",), speeds_kmh=[25], dt=1e-3,
                               t_end=3.0)
    assert only12["literal_min"].iloc[0] == pytest.approx(df["literal_min"].iloc[0], rel=1e-12)
    rest = [e for e in ar.ERRATA_A if e != "eq12_l4_sign"]
    none = ar.literal_effect(ref, "a", errata=rest, speeds_kmh=[25], dt=1e-3, t_end=3.0)
    assert none["max_abs_diff_over_peak"].iloc[0] < 1e-12   # ...only through eq. (12)


def test_literal_b_reports_growth_not_peaks(ref):
    df = ar.literal_effect(ref, "b", speeds_kmh=[10], dt=1e-3, t_end=1.0)
    assert not df["stable"].iloc[0]
    assert np.isnan(df["literal_min"].iloc[0])
    assert df["growth_rate_per_s"].iloc[0] > 100


def test_bad_errata_rejected(ref):
    with pytest.raises(ValueError, match="errata"):
        ar.printed_state_space(ref, "a", errata=("eq3_Kw_sign",))
    with pytest.raises(ValueError, match="variant"):
        ar.printed_state_space(ref, "c")


def test_former_flat_paths_are_gone_and_the_article_names_are_its_modules():
    # the article's studies live in trackmodel.article only (the 0.1.0 import finder is removed)
    for old in ("amcp", "identify", "identify_intervals", "settling_study", "numerics"):
        with pytest.raises(ModuleNotFoundError):
            importlib.import_module(f"trackmodel.{old}")
    assert ar.TABLE1 is tables.TABLE1
    assert ar.printed_state_space is printed.printed_state_space
    for name in ar.__all__:
        assert hasattr(ar, name), name

"""Design maps: grid convention, agreement with the scalar routes, engine independence.

Independent methods: scipy's Brent root of the scalar peak of ``trackmodel.metrics`` inside the
bracket of its own 150-speed sweep (the solver's default run length at 1 ms, not the map's
batched Illinois search at 4 ms) and the
spectral ride-limited speed of ``trackmodel.frequency`` at the finer frequency grid.
"""
import pickle
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from trackmodel import design as de, frequency as fr, metrics
from trackmodel.censored import above, below, exact
from trackmodel.inputs import hill, reference_terrain
from trackmodel.params import G, reference_params

LIMIT = 3.2 * G


def test_grid_params_put_k_everywhere_and_D_at_the_end_stations():
    p = de.grid_params(150e3, 30e3)
    assert p.k == (150e3,) * 5
    assert p.D == (30e3, 0.0, 0.0, 0.0, 30e3)
    ref = reference_params()
    assert (p.M_o, p.J_o, p.L, p.K_w) == (ref.M_o, ref.J_o, ref.L, ref.K_w)
    # the article's design point is the reference set
    q = de.grid_params(*de.DESIGN_POINT)
    assert (q.k, q.D) == (ref.k, ref.D)


@pytest.mark.parametrize("k,D", [(110e3, 20e3), (300e3, 5.4e3), (60e3, 45e3)])
def test_map_critical_speed_matches_the_scalar_critical_speed(k, D):
    # (300 kN/m, 5.4 kN s/m) is lightly damped: peak(V) crosses 3.2 g near 61 km/h, falls back
    # below near 70 km/h and crosses again above 120 km/h; the map must report the first one
    m = de.design_map([k], [D], progress=False, design_point=None)
    from scipy.optimize import brentq

    p = de.grid_params(k, D)
    cs = metrics.critical_speed(p, hill(), LIMIT, v_min=3 / 3.6, v_max=150 / 3.6, n_sweep=150)
    assert m.found[0, 0] and cs.found
    want = brentq(lambda v: metrics.peak_abs_accel(p, hill(), [v])[0] - LIMIT, *cs.bracket,
                  xtol=1e-6)
    assert m.speed_kmh[0, 0] == pytest.approx(want * 3.6, abs=0.02)


def test_design_point_of_the_map_is_its_own_evaluation():
    m = de.design_map([100e3, 120e3], [20e3], progress=False)
    cs = metrics.critical_speed(reference_params(), hill(), LIMIT)
    assert m.design["speed_mps"] * 3.6 == pytest.approx(cs.speed_kmh, abs=0.02)
    assert m.design["k"] == 110e3 and m.design["D"] == 20e3


# an asymmetric set with a damper at every station, of unequal values (not the reference's
# pattern), and one with the reference's pattern but other values
APC = reference_params().replace(
    M_o=4800.0, J_o=11900.0, M_w=[110.0] * 5, k=[410e3] * 5, D=[5e3, 4e3, 4e3, 4e3, 6e3],
    L=[1.375, 0.705, 0.035, -0.635, -1.305], bump_travel=[0.15] * 5, bump_stiffness=[4.1e6] * 5,
    name="apc-like")
STIFF = reference_params().replace(k=[150e3] * 5, D=[30e3, 0, 0, 0, 30e3], name="stiff")
APC_HEAVY = APC.replace(D=[15e3, 12e3, 12e3, 12e3, 18e3], name="apc-like, heavy dampers")


def test_results_page_search_is_the_one_the_map_uses():
    # the results page's own search, read from its source (the page calls pages/results.py's
    # critical_speeds, which searches with RESULTS_SEARCH): the design point must use it
    nb = Path(__file__).parents[1] / "notebooks"
    assert "mp.critical_speeds(p)" in (nb / "results.md").read_text()
    src = (nb / "pages" / "results.py").read_text()
    assert "critical_speed(p, road, lim * bt.G, **RESULTS_SEARCH)" in src
    assert de.RESULTS_SEARCH == {"v_min": 5 / 3.6, "v_max": 150 / 3.6, "n_sweep": 30}


@pytest.mark.parametrize("p", [reference_params(), APC, APC_HEAVY],
                         ids=["reference", "apc", "apc-heavy"])
def test_design_point_speed_equals_the_results_page_critical_speed(p):
    # the results page: metrics.critical_speed of the set itself, 5-150 km/h, 30 sweep speeds
    cs = metrics.critical_speed(p, hill(), LIMIT, v_min=5 / 3.6, v_max=150 / 3.6, n_sweep=30)
    k0, D0 = max(p.k), max(p.D)
    m = de.design_map([k0], [D0], base=p, progress=False)
    d = m.design
    assert (d["k"], d["D"]) == (k0, D0)
    if cs.found and cs.below_at_v_min:
        assert d["speed"].flag == "exact" and d["speed"].value == cs.speed_mps
        assert p.name == "reference" or p is APC_HEAVY      # the case is exercised
    elif not cs.found:
        assert d["speed"] == above(150 / 3.6)
        assert p is APC                    # light dampers: 3.2 g not reached on the hill
    else:
        assert d["speed"] == below(5 / 3.6)
    # the map's own search at the same point agrees within its tolerance where both find it
    if m.found[0, 0] and d["speed"].flag == "exact":
        assert m.speed_kmh[0, 0] == pytest.approx(d["speed"].value * 3.6, abs=0.1)


def test_grid_params_scale_the_sets_own_pattern():
    # every damper scales by the same factor, stations keep their ratios; the own point is the set
    q = de.grid_params(820e3, 12e3, APC)
    assert q.k == (820e3,) * 5
    assert q.D == pytest.approx((10e3, 8e3, 8e3, 8e3, 12e3), rel=1e-15)
    assert (q.L, q.M_o) == (APC.L, APC.M_o)
    own = de.grid_params(*de.design_point(APC), APC)
    assert (own.k, own.D) == (APC.k, APC.D)
    assert de.design_point(APC) == (410e3, 6e3)
    with pytest.raises(ValueError, match="^D: "):
        de.design_point(reference_params().replace(D=[0.0] * 5))


def test_default_grid_is_the_articles_for_the_reference_and_about_the_sets_own_point():
    k, D = de.default_grid(40, 40)
    np.testing.assert_array_equal(k, np.geomspace(40e3, 300e3, 40))
    np.testing.assert_array_equal(D, np.geomspace(4e3, 60e3, 40))
    k, D = de.default_grid(5, 4, APC)
    # the article's factors about its point: 40/110 .. 300/110 and 4/20 .. 60/20
    assert (k[0], k[-1]) == pytest.approx((410e3 * 4 / 11, 410e3 * 30 / 11), rel=1e-12)
    assert (D[0], D[-1]) == pytest.approx((6e3 / 5, 6e3 * 3), rel=1e-12)
    assert k[0] < 410e3 < k[-1] and D[0] < 6e3 < D[-1]


def test_article_point_only_where_the_set_has_the_articles_pattern():
    k, D = de.default_grid(3, 3)
    assert de.is_article_pattern(reference_params())
    assert de.article_point_on_map(reference_params(), k, D) == (110e3, 20e3)
    assert not de.is_article_pattern(APC)
    assert de.article_point_on_map(APC, *de.default_grid(3, 3, APC)) is None
    assert de.is_article_pattern(STIFF)
    assert de.article_point_on_map(STIFF, *de.default_grid(3, 3, STIFF)) == (110e3, 20e3)
    # the article's pattern but the point off the grid: not shown
    assert de.article_point_on_map(STIFF, [200e3, 400e3], [25e3, 50e3]) is None
    assert not de.is_article_pattern(reference_params().replace(k=[110e3, 110e3, 110e3, 110e3,
                                                                   100e3]))


def test_censored_cells_carry_bound_and_flag():
    m = de.design_map([110e3], [20e3, 30e3], limit=50 * G, v_max=40 / 3.6, progress=False,
                      design_point=None)
    assert m.cell(0, 0) == above(40 / 3.6)
    df = m.to_frame()
    assert list(df.censored) == ["above", "above"]
    assert list(df.bound_kmh) == pytest.approx([40.0, 40.0])
    m = de.design_map([110e3], [20e3], limit=0.01 * G, progress=False, design_point=None)
    assert m.cell(0, 0) == below(3 / 3.6)
    assert m.to_frame().censored[0] == "below" and m.to_frame().bound_kmh[0] == pytest.approx(3)
    m = de.design_map([110e3], [20e3], "ride_limited_speed", progress=False, design_point=None)
    c = m.cell(0, 0)
    assert c.flag == "exact" and c.value == m.speed_mps[0, 0]
    assert m.to_frame().censored[0] == "" and np.isnan(m.to_frame().bound_kmh[0])
    s = de.map_slices(m, (100e3, 25e3))
    assert (s["i"], s["j"]) == (0, 0) and s["along_k"][0] == c.scaled(3.6)


def test_ride_limited_map_matches_the_spectral_route_at_the_finer_grid():
    k, D = [80e3, 200e3], [10e3, 40e3]
    m = de.design_map(k, D, "ride_limited_speed", progress=False, design_point=None)
    for i, d in enumerate(D):
        for j, kk in enumerate(k):
            r = fr.ride_limited_speed(de.grid_params(kk, d), "D", n_per_decade=400,
                                      xtol=1e-5)
            assert m.speed_mps[i, j] == pytest.approx(r.speed_mps[0], rel=1e-3)


def test_result_does_not_depend_on_the_engine_or_the_chunking():
    k, D = [70e3, 110e3, 250e3], [8e3, 30e3]
    kw = dict(quantity="ride_limited_speed", progress=False, design_point=None)
    serial = de.design_map(k, D, chunk_size=4, **kw)
    with ThreadPoolExecutor(2) as ex:
        threaded = de.design_map(k, D, chunk_size=1, map_fn=ex.map, **kw)
    np.testing.assert_array_equal(serial.speed_mps, threaded.speed_mps)
    # chunks are picklable and their evaluation is pure (what a process/dask engine needs)
    ch = de.make_chunks(k, D, "ride_limited_speed", chunk_size=2, base=reference_params())
    again = pickle.loads(pickle.dumps(ch[0]))
    np.testing.assert_array_equal(de.evaluate_chunk(again)["speed_mps"],
                                  de.evaluate_chunk(ch[0])["speed_mps"])
    assert serial.speed_mps.shape == (2, 3)
    df = serial.to_frame()
    assert list(df.columns[:3]) == ["k_N_per_m", "D_Ns_per_m", "speed_kmh"] and len(df) == 6


def test_exact_peak_equals_the_solver_route_and_grid_peak_is_close_on_the_terrain():
    ps = [de.grid_params(k, D) for k, D in [(110e3, 20e3), (250e3, 50e3)]]
    V = np.array([25.0, 60.0]) / 3.6
    exact = de.peak_accel(ps, hill(), V)
    ref = [metrics.peak_abs_accel(p, hill(), [v])[0] for p, v in zip(ps, V)]
    np.testing.assert_allclose(exact, ref, rtol=1e-6)
    terrain = reference_terrain(spacing=0.05)
    Vt = np.array([20.0, 150.0]) / 3.6
    ex = de.peak_accel(ps, terrain, Vt, dt=2e-3)
    gr = de.peak_accel(ps, terrain, Vt, dt=2e-3, peak="grid")
    assert np.all(gr <= ex * (1 + 1e-9)) and np.all(gr >= ex * (1 - 2e-3))


def test_not_reached_and_already_over_are_reported():
    # a high limit is never reached; a tiny one is already exceeded at v_min
    m = de.design_map([110e3], [20e3], limit=50 * G, v_max=40 / 3.6, progress=False,
                      design_point=None)
    assert not m.found[0, 0] and np.isnan(m.speed_mps[0, 0])
    # the sweep keeps the peaks: at v_max it is the exact peak there
    assert m.sweep_v[-1] == pytest.approx(40 / 3.6)
    assert m.sweep_value[0, 0, -1] == pytest.approx(
        metrics.peak_abs_accel(reference_params(), hill(), [40 / 3.6])[0], rel=1e-6)
    m = de.design_map([110e3], [20e3], limit=0.01 * G, progress=False, design_point=None)
    assert m.found[0, 0] and not m.below_at_v_min[0, 0]
    assert m.speed_mps[0, 0] == pytest.approx(3 / 3.6)


def test_progress_bar_runs():
    m = de.design_map([110e3], [20e3], "ride_limited_speed", progress=True, design_point=None)
    assert m.found[0, 0]


@pytest.mark.parametrize("kw,match", [
    (dict(quantity="comfort"), "quantity"),
    (dict(k_values=[-1.0]), "k_values"),
    (dict(D_values=[np.nan]), "D_values"),
    (dict(road="mud"), "road"),
    (dict(limit=0.0), "limit"),
    (dict(peak="guess"), "peak"),
    (dict(chunk_size=0), "chunk_size"),
])
def test_bad_input_raises_value_error_naming_the_parameter(kw, match):
    args = dict(k_values=[1e5], D_values=[1e4], progress=False, design_point=None)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        de.design_map(**args)


# -- the contact-model map ---------------------------------------------------------------------
@pytest.mark.slow
def test_contact_map_critical_speed_reaches_the_limit_by_solve_ivp():
    """Independent method: solve_ivp with event location (tests/contact_ivp.py), written force
    by force from the equations, run at the map's critical speed: its peak hull acceleration
    (on a 0.05 ms output grid) is the 3.2 g limit, within what the 0.05 km/h tolerance moves."""
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).parent))
    from contact_ivp import reference

    k, D = 110e3, 20e3
    m = de.contact_critical_speed_map([k], [D], v_min=15 / 3.6, v_max=35 / 3.6, n_sweep=3,
                                      xtol=0.05 / 3.6)
    assert de.map_model(m) == "unilateral" and m.found[0, 0]
    v = float(m.speed_mps[0, 0])
    p = de.grid_params(k, D)
    t = np.arange(0, (hill().x[-1] + p.L[0] - p.L[-1]) / v + 0.5, 5e-5)
    Z, _ = reference(p, hill(), v, t)
    L = np.asarray(p.L)
    d = Z[:, 4::2] - Z[:, :1] - L * Z[:, 2:3]
    dd = Z[:, 5::2] - Z[:, 1:2] - L * Z[:, 3:4]
    F = np.asarray(p.k) * d + np.asarray(p.D) * dd + np.asarray(p.bump_stiffness) * np.maximum(
        d - np.asarray(p.bump_travel), 0)
    peak = np.abs(F.sum(axis=1) / p.M_o).max()
    assert peak == pytest.approx(LIMIT, rel=1e-2)


def test_map_model_names_the_model():
    m = de.design_map([110e3], [20e3], "critical_speed", v_min=15 / 3.6, v_max=40 / 3.6,
                      n_sweep=3, design_point=None, progress=False)
    assert de.map_model(m) == "linear"


@pytest.mark.parametrize("kw, match", [
    ({"road": "moon"}, "^road: got 'moon'"),
    ({"k_values": [-1.0]}, "^k_values: "),
    ({"limit": 0.0}, "^limit: got 0.0"),
    ({"chunk_size": 0}, "^chunk_size: got 0"),
])
def test_contact_map_bad_input(kw, match):
    args = {"k_values": [110e3], "D_values": [20e3]}
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        de.contact_critical_speed_map(args.pop("k_values"), args.pop("D_values"), **args)


def test_draw_map_shows_censored_cells_and_the_points_in_its_legend():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    m = de.design_map([110e3, 200e3], [20e3, 30e3], limit=50 * G, v_max=40 / 3.6,
                      progress=False, design_point=None)
    m.found[0, 0], m.below_at_v_min[0, 0], m.speed_mps[0, 0] = True, False, 3 / 3.6
    fig, ax = plt.subplots()
    de.draw_map(ax, m, (150e3, 25e3), (110e3, 20e3), labels=de.axis_labels(APC))
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert texts == ["not reached up to 40 km/h", "at or below 3 km/h",
                     "design point (this set)", "the article's design point"]
    assert ax.get_ylabel() == "largest station damping $D$ (every station in proportion) [kN s/m]"
    assert [t.get_text() for t in ax.get_xticklabels() if t.get_text()]   # plain numbers
    fig, ax = plt.subplots()
    de.draw_map(ax, m, (110e3, 20e3), (110e3, 20e3))
    assert [t.get_text() for t in ax.get_legend().get_texts()][-1] == \
        "design point (this set, the article's)"
    plt.close("all")


def test_peak_slices_leave_out_unevaluated_cells():
    m = de.design_map([110e3, 200e3], [20e3, 30e3], v_min=15 / 3.6, v_max=40 / 3.6, n_sweep=3,
                      limit=50 * G,
                      design_point=None, progress=False)
    m.sweep_value[0, 1, -1] = np.nan               # a sweep that stopped after its crossing
    s = de.peak_slices(m, (110e3, 20e3), 1 / G)
    assert list(s["k"]) == [110e3] and s["along_k"][0] == exact(m.sweep_value[0, 0, -1] / G)
    assert list(s["D"]) == [20e3, 30e3]


def _fake_map(speed_kmh, found, below_ok, v_min_kmh, v_max_kmh=100.0):
    sp = np.array(speed_kmh, float) / 3.6
    return de.DesignMap(np.array([1e5, 2e5]), np.array([1e4, 2e4])[:sp.shape[0]], sp,
                        np.array(found),
                        np.array(below_ok), "critical_speed",
                        settings={"v_min": v_min_kmh / 3.6, "v_max": v_max_kmh / 3.6})


def test_contact_comparison_counts_and_differences_only_between_found_speeds():
    # cells: both found | contact at or below its 5 km/h, linear found | contact only | none
    contact = _fake_map([[30.0, 5.0]], [[True, True]], [[True, False]], 5.0)
    linear = _fake_map([[28.0, 12.0]], [[True, True]], [[True, True]], 3.0)
    c = de.contact_comparison(contact, linear)
    assert c["diff_kmh"][0, 0] == pytest.approx(2.0) and np.isnan(c["diff_kmh"][0, 1])
    assert (c["n_low"], c["n_only_linear"], c["only_contact"], c["n"]) == (1, 0, [], 2)
    linear = _fake_map([[np.nan, np.nan]], [[False, False]], [[True, True]], 3.0)
    c = de.contact_comparison(contact, linear)
    assert [x.flag for x in c["only_contact"]] == ["exact", "below"]
    assert [x.bound_or_value for x in c["only_contact"]] == pytest.approx([30.0, 5.0])
    assert c["n_low"] == 0 and np.isnan(c["diff_kmh"]).all()
    assert de.contact_frame(contact, linear).difference_kmh.isna().all()
    c = de.contact_comparison(linear, contact)
    assert c["n_only_linear"] == 2 and c["only_contact"] == []


def test_map_words_and_summary_read_the_map():
    m = _fake_map([[20.0, np.nan], [10.0, 10.05]], [[True, False], [True, True]],
                  [[True, True], [True, True]], 3.0)
    m.design = {"k": 1e5, "D": 1e4, "speed": exact(20 / 3.6)}
    w = de.map_words(m, (1e5, 1e4))
    assert w["k"] == "as k grows from 100 to 200 kN/m it rises from 20.0 km/h to not reached up to 100 km/h"
    assert w["D"] == "as D grows from 10 to 20 kN s/m it falls from 20.0 km/h to 10.0 km/h"
    assert w["censored"].startswith("1 of 4 cells does not reach the limit up to 100 km/h")
    # the row moves by at least 80 km/h (to the bound), the column by 10: k dominates anyway
    assert w["dominant"].startswith("On this map k matters more than D")
    s = de.map_summary({"hill": m}, m)
    assert s["hill_design_point_kmh"] == {"value": pytest.approx(20.0), "bound": None,
                                          "censored": None}
    assert s["hill_best_on_grid"]["k"] == 1e5 and s["hill_found_points"] == 3

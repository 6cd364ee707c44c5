"""The errata page's bookkeeping (trackmodel.article.errata): rows in order, exact zeros worded."""
import math

import pandas as pd
import pytest

from trackmodel.article import ERRATA_A
from trackmodel.article import errata as er
from trackmodel.article.errata import COLUMNS, ErrataSummary, peak_change_text
from trackmodel.article.tables import MPH
from trackmodel.inputs import hill
from trackmodel.params import G, load_params, reference_params


def test_summary_keeps_rows_in_order_and_rejects_repeats():
    s = ErrataSummary()
    s.note("a", "eq. (1)", "x", "none")
    s.note("b", "Table 3", "y", "1.2 %")
    df = s.frame()
    assert list(df.columns) == list(COLUMNS)
    assert list(df["erratum"]) == ["a", "b"] and len(s) == 2
    assert df.iloc[1].tolist() == ["b", "Table 3", "y", "1.2 %"]
    with pytest.raises(ValueError, match="noted twice"):
        s.note("a", "", "", "")


def test_empty_summary_has_the_columns():
    assert list(ErrataSummary().frame().columns) == list(COLUMNS)


def test_peak_change_text():
    col = "peak change at 25 km/h [%]"
    eff = pd.DataFrame({"set": ["reference", "reference", "identified"],
                        "erratum": ["eq10_K1", "eq12_l4_sign", "eq12_l4_sign"],
                        col: [3e-12, 0.3141, 3.049]})
    assert peak_change_text(eff, "reference", "eq10_K1") == "none (exactly)"   # round-off only
    assert peak_change_text(eff, "reference", "eq12_l4_sign") == "0.31 %"
    assert peak_change_text(eff, "identified", "eq12_l4_sign") == "3 %"
    with pytest.raises(KeyError, match="0 rows"):
        peak_change_text(eff, "identified", "eq10_K1")


# -- the page's sections (trackmodel.article.errata.Finding producers) ------------------------


def test_add_notes_every_row_in_order_and_returns_the_table():
    s = ErrataSummary()
    t = pd.DataFrame({"x": [1]})
    assert s.add(er.Finding(t, [("a", "w", "x", "e"), ("b", "w", "y", "f")])) is t
    assert list(s.frame()["erratum"]) == ["a", "b"]
    assert s.add(er.Finding(None)) is None and len(s) == 2


@pytest.mark.parametrize("key", list(er.PRINTED_ONLY))
def test_printed_only_row_is_its_table(key):
    f = er.printed_only(key)
    assert f.rows == [(key, *er.PRINTED_ONLY[key])]
    assert f.table.iloc[0].tolist() == list(f.rows[0]) and list(f.table.columns) == list(COLUMNS)


def test_printed_only_unknown_key():
    with pytest.raises(KeyError):
        er.printed_only("no such erratum")


def test_hill_angles_closed_form():
    a = er.hill_angles()       # tan(beta) = h / x3 with h = 0.15 m, x3 = 0.375 m
    assert a["beta_from_x3_deg"] == pytest.approx(21.801409, abs=1e-6)
    assert a["x3_from_beta45_m"] == pytest.approx(0.15, abs=1e-12)


def test_table2_facts_from_the_printed_tables():
    f = er.table2_facts()
    assert f["identical to Table 1"] is True
    assert f["Table 2 columns"] == [10, 25, 30, 40]
    assert f["terrain speeds of the text"] == [10, 25, 40, 50]
    assert f["columns above 4 g"] == [30, 40]    # 44.60 and 48.65 m/s^2 > 4 g = 39.23 m/s^2
    assert f["longest settling time"] == 3.53


def test_limits_first_speeds_by_hand():
    f = er.limits_table1()
    # Table 1 peaks 15.79, 35.79, 44.60, 48.65 m/s^2 against 22.56, 31.38, 39.23 m/s^2
    assert f.table["over 2.3 g"].tolist() == [False, True, True, True]
    assert f.table["over 4 g"].tolist() == [False, False, True, True]
    assert f.table["peak [g]"].iloc[0] == pytest.approx(15.79 / G)
    assert f.rows[0][3] == "Table 1 exceeds 2.3 g from 25 km/h, 3.2 g from 25 km/h, 4 g from 30 km/h"


def test_critical_speed_claims_by_hand():
    f = er.critical_speed_claims()
    # linear between (10, 15.79) and (25, 35.79): 3.2 g = 31.381 m/s^2
    v32 = 10 + 15 * (3.2 * G - 15.79) / (35.79 - 15.79)
    v4 = 25 + 5 * (4 * G - 35.79) / (44.60 - 35.79)
    col = f.table["its Table 1 implies [km/h]"]
    assert col.iloc[0] == pytest.approx(v32, abs=0.05) and col.iloc[2] == pytest.approx(v32, abs=0.05)
    assert col.iloc[1] == pytest.approx(v4, abs=0.05)
    assert f.table["article [km/h]"].tolist() == [25, 30, 40]
    assert f"{v32:.1f} km/h" in f.rows[0][3]


def test_table3_columns_min_min_max_max():
    f = er.table3_columns()
    assert f.table["cell"].tolist() == ["Min / 5 Mph", "Min / 15 Mph", "Max / 5 Mph",
                                        "Max / 15 Mph"]
    assert f.table["label_correct"].tolist() == [True, False, False, True]
    assert f.rows[0][3].startswith("values are Min/5, Min/15, Max/5, Max/15 mph: ")


def test_height_scaling_is_the_height_ratio_for_a_linear_model():
    f = er.height_scaling(reference_params())
    assert f.table["max"].iloc[0] == pytest.approx(0.1524 / 0.15, rel=1e-6)
    assert f.table["min"].iloc[0] == pytest.approx(0.1524 / 0.15, rel=1e-6)
    assert f.rows[0][3] == "+1.6 % on every response (linear)"


def test_eq3_doubling_time_is_ln2_over_growth():
    ref = reference_params()
    f = er.eq3_instability({"reference": (ref, hill())})
    r = f.table.iloc[0]
    assert r["growth rate [1/s]"] > 0 and r["unstable eigenvalues"] >= 1
    assert r["doubling time [ms]"] == pytest.approx(1000 * math.log(2) / r["growth rate [1/s]"])
    assert bool(r["stable without eq. 3's sign"])
    assert f"{r['growth rate [1/s]']:.0f} 1/s" in f.rows[0][3]


def test_symmetric_set_hides_four_misprints_and_hypothetical_vehicles_show_them():
    ref = reference_params()
    eff = er.printed_form_effects({"reference": (ref, hill())})
    by = eff.set_index("erratum")["peak change at 25 km/h [%]"]
    for e in ("station3_front", "eq10_K1", "dampers_1_5_only", "common_wheel"):
        assert by[e] < er.EXACTLY_NONE_PCT, e
    assert by["eq12_l4_sign"] > 0.01
    hyp = er.hypothetical_effects(load_params("identified"), hill(beta_deg=45))
    assert list(hyp["erratum"]) == list(er.HYPOTHETICAL)
    assert (hyp["peak change at 25 km/h [%]"] > 1e-3).all()


def test_eqs6_14_rows_with_and_without_a_hypothetical_vehicle():
    col = "peak change at 25 km/h [%]"
    keys = list(ERRATA_A)
    eff = pd.DataFrame([{"set": s, "erratum": e, col: (0.0 if s == "reference" else 2.0)}
                        for s in ("reference", "identified") for e in keys])
    hyp = pd.DataFrame([{"erratum": "eq10_K1", "hypothetical vehicle": "stiffer k_2", col: 0.0481}])
    rows = {r[0]: r for r in er.eqs6_14_finding(eff, hyp).rows}
    assert list(rows) == keys
    assert rows["eq10_K1"][3] == ("hull peaks at 25 km/h: reference none (exactly), identified "
                                  "2 %; 0.048 % with stiffer k_2")
    assert rows["eq12_l4_sign"][3].endswith("identified 2 %")          # no hypothetical vehicle
    assert rows["eq10_K1"][2] == "the station-2 wheel is coupled through K_1 instead of k_2"


def test_printed_models_series_shapes_and_growth():
    a, b = er.printed_models_series(reference_params(), hill())
    assert len(a) == 3001 and len(b) == 1501
    assert a.t.iloc[-1] == pytest.approx(3.0) and b.t.iloc[-1] == pytest.approx(0.15)
    # the consistent model at t = 0.1 s, from both time steps (an exact discretisation)
    assert b.consistent.iloc[1000] == pytest.approx(a.consistent.iloc[100], rel=1e-6, abs=1e-9)
    assert abs(b.printed_1_3.iloc[-1]) > 100 * abs(b.consistent).max()  # eq. (3) diverges


def test_speed_labels_effect_is_worded_from_its_table():
    f = er.speed_labels(load_params("identified"), hill(beta_deg=45))
    t = f.table
    assert t.speed_kmh.tolist() == pytest.approx([5 * MPH, 10, 15 * MPH, 24, 25])
    d10 = 100 * (t["min [m/s²]"][1] / t["min [m/s²]"][0] - 1)
    assert f"minimum {d10:+.0f} %" in f.rows[0][3]
    assert (t["min [m/s²]"] < 0).all() and (t["max [m/s²]"] > 0).all()


def test_section9_checks_rows_and_counts():
    ref = reference_params()
    f = er.section9_checks({"reference": (ref, hill())}, speeds_kmh=(10.0, 40.0))
    t = f.table
    assert len(t) == 2
    assert t["static track force [kN]"].iloc[0] == pytest.approx(
        (ref.M_o + sum(ref.M_w)) * G / 5 / 1000)
    rows = {r[0]: r[3] for r in f.rows}
    assert rows["settling time"].startswith("mean 2.19 s, largest 3.53 s")  # Table 1, by hand
    n = int((t["lowest track force [kN]"] < 0).sum())
    assert rows["tracks in contact"].startswith(f"linear track force negative (tension) in {n} of 2")

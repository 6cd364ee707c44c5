"""The book's table helper (notebooks/booktools.py): hand-worked cells."""
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "notebooks"))
import booktools as bt  # noqa: E402


def test_a_value_that_rounds_to_zero_prints_without_a_sign():
    df = pd.DataFrame({"a": [-0.0001, -1.5, -0.0], "b": ["x", "y", "z"]})
    md = bt.md_table(df, index=False, floatfmt=".2f").data
    cells = [row.split("|")[1].strip() for row in md.splitlines()[2:]]
    assert cells == ["0.00", "-1.50", "0.00"]
    assert "-0.00" not in md


def test_missing_values_print_as_a_dash():
    md = bt.md_table(pd.DataFrame({"a": [1.0, float("nan")]}), index=False).data
    assert "nan" not in md and "–" in md


def test_column_labels_in_words_with_units_symbols_kept():
    """Hand-worked labels (issue 23, item 5): code names in words, the unit in brackets, the
    model's symbols as written."""
    cases = {"speed_kmh": "speed [km/h]", "10 km/h settling_s": "10 km/h settling [s]",
             "rms_pct": "rms [%]", "amcp_mps2": "AMCP [m/s²]", "f_d_Hz": "f_d [Hz]",
             "M_o": "M_o", "x_c": "x_c", "M_o_bound": "M_o bound", "K_w [N/m]": "K_w [N/m]",
             "n_within_10pct": "n within 10 %", "zoh_5ms": "zoh 5 ms",
             "hull_accel_min_v10": "hull accel min at 10 km/h",
             "corrected: d_max_pct": "corrected: d max [%]", "quantity": "quantity"}
    for name, want in cases.items():
        assert bt.label_words(name) == want, name


def test_md_table_shows_words_and_keeps_the_data():
    df = pd.DataFrame({"speed_kmh": [10.0], "M_o": [3700.0]})
    md = bt.md_table(df, index=False).data
    assert "speed \\[km/h\\]" in md and "M\\_o" in md and "speed\\_kmh" not in md
    assert list(df.columns) == ["speed_kmh", "M_o"]          # the caller's frame is untouched
    assert "speed\\_kmh" in bt.md_table(df, index=False, words=False).data


# -- issue 23, item 5: the tables not built through md_table before, and their labelling rules --

def _cells(md: str, col: int = 0) -> list[str]:
    """The stripped cells of column ``col`` of a markdown table, below its header."""
    return [row.strip("|").split("|")[col].strip() for row in md.splitlines()[2:]]


def test_the_article_tables_are_named_as_it_names_them():
    assert bt.label_words("table1_peak_kmh") == "Table 1 peak [km/h]"
    assert bt.label_words("table3_rms_pct") == "Table 3 rms [%]"
    assert bt.label_words("notable1") == "notable1"          # only the word table<N>
    assert bt.label_words("article_tosan_mps2") == "article TOSAN [m/s²]"
    assert bt.label_words("amcp_diff_pct") == "AMCP diff [%]"
    assert bt.label_words("tosanx") == "tosanx"              # only the models' names


def test_settling_columns_in_words():
    from pages import identification as pi

    assert pi.settling_label("T@10") == "T at 10 km/h [s]"
    assert pi.settling_label("T@2.5") == "T at 2.5 km/h [s]"
    assert pi.settling_label("lead_in") == "lead-in time [s]"
    assert pi.settling_label("rms_error_s") == "rms_error_s"     # label_words' part


def test_speeds_print_as_the_article_prints_them_whatever_the_float_format():
    # hand-worked: 10 -> "10", 2.5 -> "2.5", 5 mph = 8.04672 km/h -> "8.05" (two decimals, zeros
    # dropped), a speed held as text ("25.0", as a table's index level) read back: "25"
    df = pd.DataFrame({"speed_kmh": [10.0, 2.5, 8.04672, 25.0], "x [s]": [1.0, 2.0, 3.0, 4.0]})
    md = bt.md_table(df, index=False, floatfmt=".4f").data
    assert _cells(md, 0) == ["10", "2.5", "8.05", "25"]
    assert _cells(md, 1) == ["1.0000", "2.0000", "3.0000", "4.0000"]   # other numbers keep it
    assert "10.0000" not in md
    as_text = df.astype({"speed_kmh": str}).set_index("speed_kmh")
    assert _cells(bt.md_table(as_text, floatfmt=".4f").data, 0) == ["10", "2.5", "8.05", "25"]
    # a finer search asks for more decimals: 8.04672 -> 8.047, still no trailing zeros
    assert _cells(bt.md_table(df, index=False, speed_digits=3).data, 0) == ["10", "2.5", "8.047", "25"]


def test_a_speed_column_in_words_is_left_as_it_is():
    df = pd.DataFrame({"bracket [km/h]": ["20-25", "not reached up to 60 km/h"], "v [km/h]": [1.0, 2.0]})
    md = bt.md_table(df, index=False, floatfmt=".3f").data
    assert _cells(md, 0) == ["20-25", "not reached up to 60 km/h"]
    assert _cells(md, 1) == ["1", "2"]
    assert bt.is_speed_label("speed_kmh") and bt.is_speed_label("ours [km/h]")
    assert not bt.is_speed_label("speed") and not bt.is_speed_label("accel [m/s²]")


def test_a_padded_negative_zero_loses_its_sign():
    # right-aligned numbers are padded: "|    -0 |" must read 0 too (the validity page's cause
    # table printed "-0" for a track damper force of -0.3 N at ".0f")
    df = pd.DataFrame({"force [N]": [7852.0, -0.3, -5475.2]})
    md = bt.md_table(df, index=False, floatfmt=".0f").data
    assert _cells(md) == ["7852", "0", "-5475"]
    widths = {len(row) for row in md.splitlines()}
    assert len(widths) == 1                                       # the column keeps its width


def test_the_uncertainty_quantities_in_words():
    cases = {"hull_accel_max_v25": "maximum hull acceleration at 25 km/h",
             "hull_accel_min_v2p5": "minimum hull acceleration at 2.5 km/h",
             "critical_speed_3p2g_kmh": "3.2 g critical speed",
             "critical_speed_4g_kmh": "4 g critical speed",
             "lift_off_kmh": "lift-off speed", "ride_limited_kmh": "ride-limited speed",
             "settling_s": "settling [s]"}                       # not a study quantity: words
    for key, want in cases.items():
        assert bt.quantity_words(key) == want, key


def test_peaks_table_rows_columns_and_the_missing_peak():
    rows = {"exact": {"hull_accel_min": -1.5, "hull_accel_max": 2.0, "hull_accel_peak_g": 0.2,
                      "settling_time": 6.5},
            "pulses": {"hull_accel_min": -1.25, "hull_accel_max": 1.75, "settling_time": 7.0}}
    t = bt.peaks_table({"exact": rows["exact"]})
    assert t.index.name == "input" and list(t.index) == ["exact"]
    assert list(t.columns) == ["min accel [m/s²]", "max accel [m/s²]", "peak [g]", "settling time [s]"]
    assert t.loc["exact"].tolist() == [-1.5, 2.0, 0.2, 6.5]
    t2 = bt.peaks_table(rows, peak=False)                       # a run without a peak in g
    assert "peak [g]" not in t2.columns and t2.loc["pulses", "settling time [s]"] == 7.0
    assert "input" in bt.md_table(t2).data.splitlines()[0]     # no blank header


def test_yes_no_changes_the_boolean_columns_only():
    t = pd.DataFrame({"lifts": [True, False], "force [kN]": [1.0, 0.0], "n": [1, 0]})
    y = bt.yes_no(t)
    assert y["lifts"].tolist() == ["yes", "no"]
    assert y["force [kN]"].tolist() == [1.0, 0.0] and y["n"].tolist() == [1, 0]
    assert t["lifts"].tolist() == [True, False]                  # the caller's frame is untouched


def test_the_mode_and_output_tables_read_in_words():
    from trackmodel.article.amcp import SIX_OUTPUTS
    from trackmodel.frequency import mode_table

    cols = [bt.label_words(c) for c in mode_table("reference").rename(columns=bt.MODE_WORDS).columns]
    assert cols == ["mode", "cluster", "modes in its cluster", "f_n [Hz]", "f_d [Hz]",
                    "damping ratio ζ", "label", "dominant"]
    assert set(bt.OUTPUT_WORDS) == set(SIX_OUTPUTS)
    assert len(set(bt.OUTPUT_WORDS.values())) == 6              # six different words


def test_every_misprint_of_eqs_6_14_has_short_words():
    from pages import errata as pe
    from trackmodel.article.printed import ERRATA_A

    assert set(pe.ERRATUM_WORDS) == set(ERRATA_A)
    df = pd.DataFrame({"erratum": ["common_wheel", "all five (as printed)"], "x": [1, 2]})
    assert pe.errata_words(df)["erratum"].tolist() == ["one wheel for all stations",
                                                       "all five (as printed)"]
    assert df["erratum"].tolist()[0] == "common_wheel"


def test_amcp_numerics_summary_hand_worked():
    from pages import amcp as pa
    from trackmodel.article.numerics import METHODS

    assert set(pa.NUMERICS_WORDS) <= set(METHODS)
    # two Table 3 cells (speed, extremum) with the article's gap and each method's change [%]
    change = {"exact": (0.0, 0.0), "sampled_5ms": (-0.5, -0.25), "sampled_10ms": (-2.0, -1.0),
              "zoh_1ms": (0.1, -0.2), "zoh_5ms": (-1.0, -0.5), "zoh_10ms": (-3.0, -2.5)}
    rows = [{"table": "Table 3", "speed_kmh": 8.05, "extremum": e, "gap_pct": g, "method": m,
             "change_pct": change[m][k]}
            for k, (e, g) in enumerate([("min", -1.5), ("max", 0.75)]) for m in change]
    rows.append({"table": "Table 1", "speed_kmh": 10.0, "extremum": "min", "gap_pct": 9.0,
                 "method": "zoh_10ms", "change_pct": -99.0})       # not Table 3: ignored
    table, facts = pa.numerics_summary(pd.DataFrame(rows))
    assert list(table.columns) == ["speed_kmh", "extremum", "article AMCP/TOSAN - 1 [%]",
                                   *pa.NUMERICS_WORDS.values()]
    assert facts == {"sampled_10ms": -2.0, "sampled_5ms": -0.5, "zoh_1ms": (0.1, -0.2),
                     "gap_pct": (0.75, 1.5), "zoh_10ms": -3.0}


def test_amcp_gaps_shown_in_words():
    from pages import amcp as pa

    cmp = pd.DataFrame({"speed_kmh": [8.04672], "output": ["theta_ddot"], "gravity": ["correct"],
                        "d_min_pct": [1.23456], "d_max_pct": [-0.5], "max_abs_diff_over_peak": [0.01]})
    shown = pa.gaps_shown(cmp)
    assert shown["output"].tolist() == ["pitch acceleration"]
    assert list(shown.columns)[-1] == "largest gap / peak [-]" and shown["d_min_pct"].iloc[0] == 1.2346
    assert cmp["output"].iloc[0] == "theta_ddot"


def test_the_variants_table_counts_switches_in_whole_numbers():
    from pages import shared

    m = {"hull_accel_min": -1.0, "hull_accel_max": 2.0, "hull_accel_peak_g": 0.2, "settling_time": 1.5}
    t = shared.variants_table({"linear": m, "contact": {**m, "n_switches": 3, "airborne_s": [0.25, 0.5]}})
    assert t.index.name == "model" and t["switches (contact, stops, limits)"].tolist() == [0, 3]
    assert t.loc["contact", "wheels airborne, summed [s]"] == 0.75
    md = bt.md_table(t, floatfmt=".2f").data
    assert _cells(md, 5) == ["0", "3"] and _cells(md, 0) == ["linear", "contact"]


def test_the_pages_words_survive_label_words():
    """A page's own column words go through md_table's label_words again: they must come out as
    written (a 'P_dyn' would read 'P dyn')."""
    from pages import amcp as pa
    from pages import ride_quality as pq
    from pages import random_terrain as pr

    for words in (pr.RUN_WORDS, pq.RQ_WORDS, pa.NUMERICS_WORDS, pa.GAP_WORDS, bt.MODE_WORDS):
        for name, label in words.items():
            assert bt.label_words(label) == label, (name, label)
            assert "_" not in label or all(bt._SYMBOL.match(t) for t in label.split() if "_" in t)

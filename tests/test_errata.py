"""The errata page's bookkeeping (trackmodel.article.errata): rows in order, exact zeros worded."""
import pandas as pd
import pytest

from trackmodel.article.errata import COLUMNS, ErrataSummary, peak_change_text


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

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
             "rms_pct": "rms [%]", "amcp_mps2": "amcp [m/s²]", "f_d_Hz": "f_d [Hz]",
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

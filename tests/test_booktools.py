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

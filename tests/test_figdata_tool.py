"""The figure-data comparison (pytest-regressions with figdata's tolerances) passes on equal data
and on round-off, and fails on real changes: synthetic trees with known differences."""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from test_figure_regression import check_data_file, figdata

ROOT = Path(__file__).resolve().parents[1]


def _tree(root: Path, scale: float = 1.0, zero_noise: float = 0.0, extra: dict | None = None):
    """A run tree: one CSV (a column that is zero in exact arithmetic at t = 0) and one JSON."""
    t = np.linspace(0, 1, 201)
    a = scale * np.sin(7 * t)
    a[0] = zero_noise                         # exactly 0 in exact arithmetic
    df = pd.DataFrame({"t": t, "a": a, "b": np.cos(3 * t) * 1e3, "label": "x"})
    (root / "hill" / "v10").mkdir(parents=True)
    (root / "hill" / "v10" / "fig.csv").write_text(df.to_csv(index=False, float_format="%.9g"))
    m = {"peak": 12.5 * scale, "name": "hill", "list": [1.0, 2.0], "flag": True, "none": None}
    m.update(extra or {})
    (root / "hill" / "v10" / "metrics.json").write_text(json.dumps(m, sort_keys=True))
    (root / "hill" / "v10" / "_build_info.json").write_text(json.dumps({"when": str(scale)}))


def _write_references(dataframe_regression, gen: Path, ref: Path):
    """Create the references as `make regen` would (the first check creates and fails)."""
    for rel in figdata.data_files(gen):
        with pytest.raises(pytest.fail.Exception, match="created"):
            check_data_file(dataframe_regression, rel, gen, ref)


def _diffs(dataframe_regression, new: Path, ref: Path) -> list[str]:
    out = []
    for rel in figdata.data_files(new):
        try:
            check_data_file(dataframe_regression, rel, new, ref)
        except AssertionError as exc:
            out.append(str(exc))
    return out


@pytest.fixture
def ref_tree(tmp_path, dataframe_regression):
    _tree(tmp_path / "gen0")
    _write_references(dataframe_regression, tmp_path / "gen0", tmp_path / "ref")
    return tmp_path / "ref"


def test_private_files_are_not_data(tmp_path):
    _tree(tmp_path)
    assert [str(p) for p in figdata.data_files(tmp_path)] == ["hill/v10/fig.csv",
                                                            "hill/v10/metrics.json"]


def test_json_reference_is_a_flat_table(ref_tree):
    ref = figdata.read_reference(ref_tree / "hill" / "v10" / "metrics.json.csv")
    assert list(ref.columns) == ["key", "value", "text"]
    assert set(ref["key"]) == {"peak", "name", "list/0", "list/1", "flag", "none"}


def test_identical_trees_pass(tmp_path, ref_tree, dataframe_regression):
    _tree(tmp_path / "new")
    assert _diffs(dataframe_regression, tmp_path / "new", ref_tree) == []


def test_round_off_passes(tmp_path, ref_tree, dataframe_regression):
    # 1e-9 relative everywhere, and a value that is zero in exact arithmetic becoming 1e-15
    _tree(tmp_path / "new", scale=1 + 1e-9, zero_noise=1e-15)
    assert _diffs(dataframe_regression, tmp_path / "new", ref_tree) == []


def test_one_percent_change_fails_and_names_file_and_column(tmp_path, ref_tree,
                                                            dataframe_regression):
    _tree(tmp_path / "new", scale=1.01)
    d = _diffs(dataframe_regression, tmp_path / "new", ref_tree)
    assert len(d) == 2                        # the CSV and the JSON
    text = "\n".join(d)
    assert "hill/v10/fig.csv" in text and "obtained_a" in text
    assert "platform difference" in text
    assert text.index("platform difference") < text.index("make regen")


def test_text_change_fails(tmp_path, ref_tree, dataframe_regression):
    _tree(tmp_path / "new", extra={"name": "terrain"})
    d = _diffs(dataframe_regression, tmp_path / "new", ref_tree)
    assert len(d) == 1 and "metrics.json" in d[0]


def test_added_column_fails(tmp_path, ref_tree, dataframe_regression):
    _tree(tmp_path / "new")
    f = tmp_path / "new" / "hill" / "v10" / "fig.csv"
    df = pd.read_csv(f)
    df["c"] = 1.0
    f.write_text(df.to_csv(index=False))
    d = _diffs(dataframe_regression, tmp_path / "new", ref_tree)
    assert len(d) == 1 and "columns changed" in d[0]


def test_floor_follows_the_column_scale():
    ref = pd.DataFrame({"t": [0.0, 1.0], "force_N": [0.0, 2.0e4], "n": [1, 2]})
    tol = figdata.tolerances(ref, "x.csv", is_json=False)
    assert tol["force_N"]["atol"] == pytest.approx(figdata.FLOOR * 2.0e4)
    assert tol["force_N"]["rtol"] == figdata.RTOL
    assert "n" in tol and tol["n"]["atol"] == pytest.approx(figdata.FLOOR * 2)


def test_make_regen_command_is_documented():
    text = (ROOT / "Makefile").read_text()
    assert "--force-regen" in text
    p = subprocess.run([sys.executable, "-c", "import pytest_regressions"], capture_output=True)
    assert p.returncode == 0


def test_overrides_apply_to_matching_columns_only():
    ref = pd.DataFrame({"candidate": ["a"], "M_o_wald_low": [1.0], "M_o": [2.0]})
    tol = figdata.tolerances(ref, "model_selection.csv", is_json=False)
    assert tol["M_o_wald_low"]["rtol"] == 1e-3
    assert tol["M_o"]["rtol"] == figdata.RTOL
    assert figdata.tolerances(ref, "other.csv", is_json=False)["M_o_wald_low"]["rtol"] == figdata.RTOL
    for o in figdata.OVERRIDES.values():
        assert o["reason"]

"""The figure-data comparison (pytest-regressions with figdata's tolerances) passes on equal data
and on round-off, and fails on real changes: synthetic trees with known differences."""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from cli_runner import IN_PROCESS, run_main, run_subprocess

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


# -- make diff: the largest change per column -------------------------------------------------
DIFF = ROOT / "scripts" / "diff_figdata.py"


def _by_column(changes):
    return {(c["file"], c["column"]): c for c in changes}


def test_identical_trees_have_no_changes(tmp_path, ref_tree):
    _tree(tmp_path / "new")
    assert figdata.tree_changes(tmp_path / "new", ref_tree) == []


def test_one_percent_change_is_measured_where_it_is(tmp_path, ref_tree):
    # a = s sin(7 t) on t = 0, 0.005, ..., 1: a 1 % change of s moves a by 0.01 |sin(7 t)|, most
    # at the grid point nearest 7 t = pi/2 (t = 0.225), 1 % of the column's largest value; the
    # JSON peak 12.5 moves by 0.125 (1 %); b, the text and the list do not change
    _tree(tmp_path / "new", scale=1.01)
    c = _by_column(figdata.tree_changes(tmp_path / "new", ref_tree))
    assert set(c) == {("hill/v10/fig.csv", "a"), ("hill/v10/metrics.json", "value")}
    a = c[("hill/v10/fig.csv", "a")]
    assert a["abs"] == pytest.approx(0.01 * np.sin(7 * 0.225), rel=1e-6)
    assert a["rel"] == pytest.approx(0.01, rel=1e-6)
    assert a["row"] == "46 (t = 0.225)" and a["beyond"]
    v = c[("hill/v10/metrics.json", "value")]
    assert v["abs"] == pytest.approx(0.125) and v["rel"] == pytest.approx(0.01)
    assert v["row"] == "6 (key = peak)"   # keys sorted: flag, list/0, list/1, name, none, peak
    assert v["beyond"]


def test_round_off_is_listed_but_within_tolerance(tmp_path, ref_tree):
    _tree(tmp_path / "new", scale=1 + 1e-9, zero_noise=1e-15)
    changes = figdata.tree_changes(tmp_path / "new", ref_tree)
    assert changes and not any(c["beyond"] for c in changes)


def test_text_shape_column_and_file_changes_are_named(tmp_path, ref_tree):
    _tree(tmp_path / "new", extra={"name": "terrain"})
    run = tmp_path / "new" / "hill" / "v10"
    df = pd.read_csv(run / "fig.csv")
    df["c"] = 1.0
    df.to_csv(run / "fig.csv", index=False)
    (run / "more.csv").write_text("x,y\n0,1\n")
    c = _by_column(figdata.tree_changes(tmp_path / "new", ref_tree))
    assert c[("hill/v10/metrics.json", "text")]["note"] == "text changed in 1 row(s)"
    assert c[("hill/v10/metrics.json", "text")]["row"] == "4 (key = name)"
    assert c[("hill/v10/fig.csv", "c")]["note"] == "column added"
    assert c[("hill/v10/more.csv", "(file)")]["note"] == "file added"
    df.iloc[:-1].to_csv(run / "fig.csv", index=False)
    c = _by_column(figdata.tree_changes(tmp_path / "new", ref_tree))
    assert c[("hill/v10/fig.csv", "(rows)")]["note"] == "201 rows -> 200 rows"


def test_table_is_sorted_beyond_tolerance_first_then_by_size():
    ch = [{"file": "f.csv", "column": "small", "abs": 1.0, "rel": 0.001, "row": "1 (t = 0)",
           "beyond": True, "note": ""},
          {"file": "f.csv", "column": "big", "abs": 1e-12, "rel": 0.5, "row": "2 (t = 1)",
           "beyond": False, "note": ""},
          {"file": "f.csv", "column": "large", "abs": 2.0, "rel": 0.02, "row": "3 (t = 2)",
           "beyond": True, "note": ""},
          {"file": "g.json", "column": "text", "abs": None, "rel": None, "row": "1 (key = k)",
           "beyond": True, "note": "text changed in 1 row(s)"}]
    lines = figdata.change_table(ch).splitlines()
    assert lines[0].startswith("| file | column | largest absolute change")
    assert [ln.split("|")[2].strip() for ln in lines[2:]] == ["`text`", "`large`", "`small`",
                                                             "`big`"]
    assert "| 2 | 2 % | 3 (t = 2) | yes |" in lines[3]
    assert lines[5].endswith("| no |")
    assert figdata.change_table([]).count("\n") == 1          # header only


def test_regression_failure_prints_the_change_table(tmp_path, ref_tree, dataframe_regression):
    _tree(tmp_path / "new", scale=1.01)
    d = _diffs(dataframe_regression, tmp_path / "new", ref_tree)
    csv = next(x for x in d if "fig.csv" in x)
    assert "largest absolute change" in csv and "| `a` |" in csv and "46 (t = 0.225)" in csv
    assert csv.index("| `a` |") < csv.index("platform difference")


@pytest.fixture(params=IN_PROCESS)
def diff(request, capfd):
    """``scripts/diff_figdata.py ARGS`` -> (exit status, stdout, stderr), in this process or as
    a subprocess (``cli_runner.IN_PROCESS``)."""
    def run(*args):
        if request.param == "in-process":
            import diff_figdata
            return run_main(diff_figdata.main, args, capfd)
        return run_subprocess([sys.executable, str(DIFF)], args, cwd=ROOT)
    return run


def test_diff_cli_writes_the_report(diff, tmp_path, ref_tree):
    _tree(tmp_path / "new", scale=1.01)
    out = tmp_path / "page" / "what_changed.md"
    rc, stdout, stderr = diff("--new", tmp_path / "new", "--ref", ref_tree, "--out", out)
    assert rc == 0, stderr
    assert stdout.startswith("2 column(s) of 2 of 2 files differ from the figure data in ref/; "
                             "2 beyond the regression's tolerances")
    assert "| `hill/v10/fig.csv` | `a` |" in stdout and out.read_text() == stdout
    _tree(tmp_path / "same")
    rc, stdout, _ = diff("--new", tmp_path / "same", "--ref", ref_tree)
    assert rc == 0 and stdout.startswith("No figure data changed: 2 files")


@pytest.mark.parametrize("ref", ["no-such-revision-xyz", "0" * 40, "empty-dir", "root"])
def test_diff_bad_ref_is_one_line_exit_2(diff, tmp_path, ref):
    _tree(tmp_path / "new")
    if ref == "empty-dir":
        (tmp_path / "empty-dir").mkdir()
        ref = tmp_path / "empty-dir"
    elif ref == "root":                       # the first commit, before any reference existed
        p = subprocess.run(["git", "rev-list", "--max-parents=0", "HEAD"], capture_output=True,
                           text=True, cwd=ROOT)
        if p.returncode != 0 or not p.stdout.strip():
            pytest.skip("not a git checkout")
        ref = p.stdout.split()[0]
    out = tmp_path / "o.md"
    rc, stdout, stderr = diff("--new", tmp_path / "new", "--ref", ref, "--out", out)
    assert rc == 2 and len(stderr.strip().splitlines()) == 1, stderr
    assert "REF=" in stderr and stdout == "" and not out.exists()


def test_diff_reads_a_revisions_committed_references(tmp_path):
    sys.path.insert(0, str(ROOT / "scripts"))
    import diff_figdata
    rel = "tests/reference/hill/v10/fig_road.csv"
    p = subprocess.run(["git", "show", f"HEAD:{rel}"], capture_output=True, cwd=ROOT)
    if p.returncode != 0:
        pytest.skip("no committed hill/v10 reference")
    top = diff_figdata.revision_references("HEAD", tmp_path)
    assert (top / "hill" / "v10" / "fig_road.csv").read_bytes() == p.stdout


def test_make_diff_and_book_diff_are_wired():
    text = (ROOT / "Makefile").read_text()
    assert "scripts/diff_figdata.py --new $(GEN) $(if $(REF),--ref $(REF))" in text
    assert "--check --label DIFF --ref $(DIFF)" in text          # a bad DIFF before the sweep
    assert "$(if $(DIFF),--diff $(DIFF))" in text

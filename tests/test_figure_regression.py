"""CI regression of the book's figure data (pytest-regressions), and proof that the guard can fail.

``make test`` runs the notebook sweep first (the same code path as ``make book``), then this file
compares every saved figure-data CSV and metrics JSON under ``book/generated/`` with its
reference under ``tests/reference/`` through ``dataframe_regression``, one test per file, with the
per-column tolerances of ``scripts/figdata.py`` (relative 1e-6, a round-off floor tied to each
column's physical scale).  ``tests/test_portability.py`` proves that another BLAS kernel and
thread count give the same data.  After a deliberate change, ``make regen`` rewrites the
references (``--force-regen``); review their diff like code.
"""
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import figdata  # noqa: E402

GEN = figdata.GENERATED
REF = figdata.REFERENCE
RUNNER = ROOT / "scripts" / "run_notebook.py"
REQUIRE = os.environ.get("CI", "").lower() not in ("", "0", "false", "no") or \
    os.environ.get("TRACKRIDE_REQUIRE_FIGURES") == "1"


def check_data_file(dataframe_regression, rel: Path, generated: Path, reference: Path = REF,
                    regen: bool = False):
    """Compare one data file of a run tree with its reference (AssertionError on a change).

    With ``regen`` (``--force-regen``) a file whose columns changed is rewritten like any other.
    """
    ref_path = figdata.reference_path(rel, reference)
    new = figdata.frame_of(generated / rel)
    tol = {}
    ref = None
    if ref_path.is_file():
        ref = figdata.read_reference(ref_path)
        tol = figdata.tolerances(ref, Path(rel).name, Path(rel).suffix == ".json")
        have, want = list(new.reset_index().columns), list(ref.columns)
        if have != want and not regen:
            raise AssertionError(f"{rel}: columns changed: {want} -> {have}\n"
                                 + _change_table(new, ref, rel) + figdata.PLATFORM_HINT)
    try:
        dataframe_regression.check(new, fullpath=ref_path, tolerances=tol)
    except AssertionError as exc:
        table = _change_table(new, ref, rel) if ref is not None else ""
        raise AssertionError(f"figure data changed: {rel}\n{table}{figdata.PLATFORM_HINT}\n\n"
                             f"{exc}") from None


def _change_table(new, ref, rel) -> str:
    """The largest change per column, the table of `make diff`, for a failure message."""
    return ("Largest change per column (as `make diff` prints it):\n"
            + figdata.change_table(figdata.column_changes(new, ref, str(rel))) + "\n\n")


def _generated_files():
    return {str(p) for p in figdata.data_files(GEN)}


def _reference_files():
    return {str(figdata.generated_of(p)) for p in figdata.data_files(REF)
            if not str(p).endswith(".obtained.csv")}


FILES = sorted(_generated_files() | _reference_files())


def _need_sweep():
    if not figdata.data_files(GEN):
        msg = "no figure data under book/generated: run `make sweep` (make test does it first)"
        if REQUIRE:
            pytest.fail(msg)
        pytest.skip(msg)


def test_references_exist():
    assert _reference_files(), "tests/reference is empty: run `make regen` once"


@pytest.mark.parametrize("rel", FILES)
def test_figure_data(rel, dataframe_regression, request):
    _need_sweep()
    rel = Path(rel)
    regen = request.config.getoption("force_regen")
    if not (GEN / rel).is_file():
        ref_path = figdata.reference_path(rel)
        if regen:
            ref_path.unlink()
            pytest.fail(f"{rel}: no longer generated; its reference {ref_path} was removed")
        pytest.fail(f"{rel}: the reference has it but the sweep no longer writes it "
                    "(make regen if intended)")
    check_data_file(dataframe_regression, rel, GEN, regen=regen)


# -- the guard can fail ---------------------------------------------------------------------------
def _run(tmp: Path, params: str, tag: str) -> Path:
    out = tmp / tag
    p = subprocess.run([sys.executable, str(RUNNER), "hill", "--speed", "10", "--params",
                        params, "--out", str(out)], capture_output=True, text=True, timeout=600,
                       cwd=ROOT)
    assert p.returncode == 0, p.stdout + p.stderr
    return out


@pytest.fixture(scope="module")
def hill10_runs(tmp_path_factory):
    """Two unperturbed runs of the hill page at 10 km/h and one with k_3 raised by 1 %."""
    if not (REF / "hill" / "v10").is_dir():
        pytest.skip("no reference for hill/v10")
    tmp = tmp_path_factory.mktemp("guard")
    from trackmodel import reference_params
    p = reference_params()
    k = list(p.k)
    k[2] *= 1.01
    f = tmp / "k3_plus_1pct.json"
    f.write_text(p.replace(k=k).to_json())
    return _run(tmp, "reference", "a"), _run(tmp, "reference", "b"), _run(tmp, str(f), "k3")


def _changed(dataframe_regression, run_dir: Path) -> list[str]:
    """The data files of a hill@10 run that differ from the references (same comparator)."""
    bad = []
    for rel in figdata.data_files(run_dir):
        try:
            check_data_file(dataframe_regression, rel, run_dir, REF / "hill" / "v10")
        except AssertionError as exc:
            bad.append(f"{rel}: {exc}")
    return bad


@pytest.mark.slow   # three runs of the hill page
def test_guard_passes_when_nothing_changes(hill10_runs, dataframe_regression):
    a, _, _ = hill10_runs
    assert _changed(dataframe_regression, a) == []


@pytest.mark.slow   # three runs of the hill page
def test_guard_fails_on_a_one_percent_parameter_change(hill10_runs, dataframe_regression):
    _, _, k3 = hill10_runs
    bad = _changed(dataframe_regression, k3)
    assert any(b.startswith("fig_outputs.csv") for b in bad), "a 1 % change of k_3 went unnoticed"
    text = "\n".join(bad)
    assert "Values are not sufficiently close" in text and "platform difference" in text
    # the hint comes before any mention of regenerating
    assert text.index("platform difference") < text.index("make regen")


@pytest.mark.slow   # three runs of the hill page
def test_two_clean_runs_are_byte_identical(hill10_runs):
    a, b, _ = hill10_runs
    files = figdata.data_files(a)
    assert files and files == figdata.data_files(b)
    for rel in files:
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), rel

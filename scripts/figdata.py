"""The book's figure data as tables for ``pytest-regressions``, with tolerances tied to physics.

Every CSV and JSON file that the notebook runs save under ``book/generated/`` (figure data and
metrics) has a reference under ``tests/reference/`` at the same relative path (a JSON file's
reference is its flattened table, ``<name>.json.csv``).  Files and folders whose name starts
with ``_`` or ``.`` (build information, a copied parameter file, checkpoints) and executed
notebooks are not compared.  The comparison itself is ``pytest-regressions``'
``dataframe_regression`` (``tests/test_figure_regression.py``); this module only says what is
compared and how closely.

What is compared
----------------
* A CSV file: its table, first column as the index (so the stored reference has the same
  columns as the figure data).
* A JSON file: one row per leaf, ``key`` (the path, e.g. ``contact/min_track_force_N/2``),
  ``value`` (numbers) and ``text`` (strings, booleans and null), in the file's order.

Tolerances (per column: :func:`tolerances`)
--------------------------------------------
A point passes when ``|new - ref| <= atol + RTOL |ref|`` (numpy's ``isclose``) with

* ``RTOL = 1e-6``: a real change of the model (a 1 % change of one stiffness moves the peaks by
  1e-3 and more) is three orders above it, while round-off of another CPU, BLAS kernel or thread
  count (1e-13 to 1e-9 relative on these data) is three orders below;
* ``atol = FLOOR * max|ref column|`` with ``FLOOR = 1e-7``: the round-off floor of a column is set
  by its physical scale, its largest magnitude, so a value that is zero in exact arithmetic (an
  acceleration at ``t = 0``, a force where the road is flat) cannot fail on round-off;
* a JSON ``value`` column mixes quantities of different units, so its floor is absolute,
  ``JSON_ATOL = 1e-9`` (SI units: 1 nm, 1 ns, 1e-9 N), and the notebooks write quantities that are
  zero in exact arithmetic as exactly zero or leave them out (e.g. the derivation page's
  verdict instead of its residual);
* :data:`OVERRIDES` lists the columns with tolerances of their own, each with its reason.

What changed (``make diff``, a regression failure)
--------------------------------------------------
:func:`column_changes` measures, per column, the largest absolute and relative change and where
it is, and whether it is beyond the tolerances above (the test's own rule, ``numpy.isclose``
with :func:`tolerances`); :func:`change_table` prints it as a Markdown table sorted by size;
:func:`tree_changes` does it for every file of a tree (``scripts/diff_figdata.py``).

Text, integer and boolean columns must match exactly; they are never derived from round-off
(mode names list coordinates in coordinate order, mode shapes are normalised by a documented
rule, :func:`trackmodel.model.canonical_shape`).
"""
from __future__ import annotations

import fnmatch
import io
import json
import math
import os
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
GENERATED = ROOT / "book" / "generated"
REFERENCE = ROOT / "tests" / "reference"
RTOL = 1e-6
FLOOR = 1e-7
JSON_ATOL = 1e-9

OVERRIDES: dict[tuple[str, str], dict] = {
    # (file name, column pattern): {"rtol": ..., "atol": ...} (either or both) and the reason
    ("model_selection.csv", "*_wald_*"): {
        "rtol": 1e-3,
        "reason": "Wald bounds come from a finite-difference Hessian (relative step 1e-4) at a "
                  "fit converged to its optimiser's tolerance; for the ill-conditioned "
                  "five-quantity fits another BLAS kernel moves them by up to 2e-4 relative. "
                  "The page shows the profile-likelihood intervals (profile_intervals.csv); "
                  "the Wald bounds are in the data file only, for comparison."},
}
"""Columns with tolerances of their own (``fnmatch`` patterns of column names), each with its
reason; the others get ``RTOL`` and ``FLOOR * max|ref|``."""


def data_files(top: Path) -> list[Path]:
    """Relative paths of the CSV and JSON files below ``top`` that are compared."""
    out = []
    if not top.is_dir():
        return out
    for dirpath, dirnames, filenames in os.walk(top):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith(("_", ".")))
        for f in sorted(filenames):
            if f.startswith(("_", ".")) or not f.endswith((".csv", ".json")):
                continue
            out.append((Path(dirpath) / f).relative_to(top))
    return out


def reference_path(rel: Path, reference: Path = REFERENCE) -> Path:
    """Where the reference of the data file ``rel`` is stored."""
    rel = Path(rel)
    return reference / (str(rel) + ".csv" if rel.suffix == ".json" else rel)


def generated_of(ref_rel: Path) -> Path:
    """The data file (relative path) whose reference is ``ref_rel`` (inverse of the above)."""
    s = str(ref_rel)
    return Path(s[:-4]) if s.endswith(".json.csv") else Path(s)


def _flatten(x, key: str, rows: list) -> None:
    if isinstance(x, dict):
        for k in x:
            _flatten(x[k], f"{key}/{k}" if key else str(k), rows)
    elif isinstance(x, list):
        if not x:
            rows.append((key, math.nan, "[]"))
        for i, v in enumerate(x):
            _flatten(v, f"{key}/{i}", rows)
    elif isinstance(x, bool) or x is None or isinstance(x, str):
        rows.append((key, math.nan, json.dumps(x) if not isinstance(x, str) else x))
    else:
        rows.append((key, float(x), ""))


def frame_of(path: Path) -> pd.DataFrame:
    """The table that is compared for one data file (see the module docstring)."""
    path = Path(path)
    if path.suffix == ".json":
        rows: list = []
        _flatten(json.loads(path.read_text(encoding="utf-8")), "", rows)
        df = pd.DataFrame(rows, columns=["key", "value", "text"])
        return df.set_index("key")
    df = pd.read_csv(path, comment="#")
    for c in df.columns:                      # text columns: no NaN (pytest-regressions wants str)
        if df[c].dtype == object or pd.api.types.is_string_dtype(df[c]):
            df[c] = df[c].fillna("").astype(str)
    return df.set_index(df.columns[0])


def tolerances(ref: pd.DataFrame, name: str, is_json: bool) -> dict[str, dict[str, float]]:
    """Per-column ``{'rtol', 'atol'}`` for ``dataframe_regression.check``, from the reference."""
    out = {}
    table = ref.reset_index()
    for c in table.columns:
        col = table[c]
        if not pd.api.types.is_numeric_dtype(col) or pd.api.types.is_bool_dtype(col):
            continue
        rtol = RTOL
        if is_json:
            atol = JSON_ATOL
        else:
            v = col.to_numpy(float)
            v = v[np.isfinite(v)]
            atol = FLOOR * float(np.abs(v).max()) if v.size else 0.0
        for (fname, pattern), o in OVERRIDES.items():
            if fname == name and fnmatch.fnmatchcase(str(c), pattern):
                rtol, atol = o.get("rtol", rtol), o.get("atol", atol)
        out[str(c)] = {"rtol": rtol, "atol": atol}
    return out


def read_reference(path: Path) -> pd.DataFrame:
    """A stored reference table (as ``dataframe_regression`` wrote it)."""
    return pd.read_csv(path)


PLATFORM_HINT = (
    "How to read this failure, before anything else:\n"
    "  * a platform difference (another CPU, BLAS kernel or thread count) is round-off: a few\n"
    "    points near zero, or a quantity whose sign, order or text depends on round-off (a mode\n"
    "    shape, a cluster of equal frequencies, a value that is zero in exact arithmetic). That is\n"
    "    a bug in how the data are made canonical: fix the notebook or the library, do NOT\n"
    "    regenerate. Check: `OPENBLAS_CORETYPE=Haswell make sweep` and `OPENBLAS_NUM_THREADS=2\n"
    "    make sweep` must give the same data (tests/test_portability.py does this);\n"
    "  * a real change moves many points of a column by far more than 1e-6 of its values.\n"
    "Only when the change is real and intended: `make regen`, then review `git diff tests/reference`.")


# -- what changed: the largest change per column (make diff, a regression failure) -------------
CHANGE_HEADER = ("| file | column | largest absolute change | largest relative change | where "
                 "(row) | beyond tolerance |\n|---|---|---:|---:|---|---|")


def _row_label(table: pd.DataFrame, i: int) -> str:
    """Where a change is: the row number and the value of the table's first column there."""
    first = table.columns[0]
    v = table[first].iloc[i]
    if isinstance(v, float):
        v = f"{v:.6g}"
    return f"{i + 1} ({first} = {v})"


def column_changes(new: pd.DataFrame, ref: pd.DataFrame, rel: str) -> list[dict]:
    """The largest change of every column of one data file against its reference.

    Parameters
    ----------
    new : pandas.DataFrame
        The data file's table, as :func:`frame_of` returns it (first column as the index).
    ref : pandas.DataFrame
        Its reference, as :func:`read_reference` returns it (index as the first column).
    rel : str
        The data file's relative path (its name selects :data:`OVERRIDES`).

    Returns
    -------
    list of dict
        One entry per column that changed: ``file``, ``column``, ``abs`` (largest
        ``|new - ref|``, in the column's unit; ``None`` for text), ``rel`` (for a CSV column
        the largest ``|new - ref|`` over the column's largest ``|ref|``, its physical scale as
        in the round-off floor; for a JSON file's values, which mix units, the largest
        ``|new - ref| / |ref|`` over the values above ``JSON_ATOL``; ``None`` when undefined),
        ``row`` (where the largest absolute change is, or the first changed text), ``beyond``
        (whether some point is beyond the tolerances of :func:`tolerances`, by the test's own
        rule ``numpy.isclose``) and ``note`` (a change of shape or of columns).  Columns that
        did not change are left out.
    """
    rel = str(rel)
    name = Path(rel).name
    json_file = rel.endswith(".json") or rel.endswith(".json.csv")
    tol = tolerances(ref, name, json_file)
    # the data as the test reads them: written like a reference and read back (so that, as in
    # the test, "null" and an empty text are the same missing value)
    table = pd.read_csv(io.StringIO(new.to_csv(float_format="%.17g")))
    out = []
    have, want = [str(c) for c in table.columns], [str(c) for c in ref.columns]
    for c in [c for c in want if c not in have]:
        out.append({"file": rel, "column": c, "abs": None, "rel": None, "row": "",
                    "beyond": True, "note": "column removed"})
    for c in [c for c in have if c not in want]:
        out.append({"file": rel, "column": c, "abs": None, "rel": None, "row": "",
                    "beyond": True, "note": "column added"})
    if len(table) != len(ref):
        out.append({"file": rel, "column": "(rows)", "abs": None, "rel": None, "row": "",
                    "beyond": True, "note": f"{len(ref)} rows -> {len(table)} rows"})
        return out
    for c in [c for c in have if c in want]:
        a, b = table[c], ref[c]
        numeric = all(pd.api.types.is_numeric_dtype(s) and not pd.api.types.is_bool_dtype(s)
                      for s in (a, b))
        if not numeric:
            sa, sb = a.fillna("").astype(str).to_numpy(), b.fillna("").astype(str).to_numpy()
            changed = np.flatnonzero(sa != sb)
            if changed.size:
                out.append({"file": rel, "column": c, "abs": None, "rel": None,
                            "row": _row_label(table, int(changed[0])), "beyond": True,
                            "note": f"text changed in {changed.size} row(s)"})
            continue
        x, y = a.to_numpy(float), b.to_numpy(float)
        nan_changed = np.isnan(x) != np.isnan(y)
        d = np.abs(x - y)
        d[np.isnan(d)] = 0.0
        if not d.any() and not nan_changed.any():
            continue
        t = tol.get(str(c), {"rtol": RTOL, "atol": 0.0})
        beyond = bool(np.any(~np.isclose(x, y, equal_nan=True, **t)))
        i = int(np.argmax(d))
        if json_file:                         # mixed quantities: relative to each value
            big = np.isfinite(y) & (np.abs(y) > t["atol"])
            r = float(np.max(d[big] / np.abs(y[big]))) if big.any() else None
        else:                                 # relative to the column's physical scale
            scale = np.nanmax(np.abs(y)) if np.isfinite(y).any() else 0.0
            r = float(d.max() / scale) if scale > 0 else None
        out.append({"file": rel, "column": c, "abs": float(d[i]), "rel": r,
                    "row": _row_label(table, i), "beyond": beyond,
                    "note": f"{int(nan_changed.sum())} value(s) appeared or vanished"
                    if nan_changed.any() else ""})
    return out


def _order(c: dict) -> tuple:
    """Sort key of a change: beyond tolerance first, then by relative, then absolute size."""
    if c["rel"] is not None:
        size = c["rel"]
    else:                                     # a change of text or shape outranks any number
        size = math.inf if c["abs"] is None else 0.0
    return (not c["beyond"], -size, -(c["abs"] or 0.0), c["file"], c["column"])


def change_table(changes: list[dict]) -> str:
    """The changes as a Markdown table sorted by size (beyond tolerance first).

    Parameters
    ----------
    changes : list of dict
        Entries of :func:`column_changes` (of one or of many files).

    Returns
    -------
    str
        The table (with a header even when empty), one row per changed column; numbers with
        four significant digits, relative changes in percent; text and shape changes say so in
        words.
    """
    rows = [CHANGE_HEADER]
    for c in sorted(changes, key=_order):
        a = f"{c['abs']:.4g}" if c["abs"] is not None else c["note"]
        r = f"{100 * c['rel']:.4g} %" if c["rel"] is not None else "-"
        if c["abs"] is not None and c["note"]:
            a += f" ({c['note']})"
        rows.append(f"| `{c['file']}` | `{c['column']}` | {a} | {r} | {c['row'] or '-'} | "
                    f"{'yes' if c['beyond'] else 'no'} |")
    return "\n".join(rows)


def tree_changes(new_top: Path, ref_top: Path) -> list[dict]:
    """The changes of every data file of a run tree against a reference tree.

    Parameters
    ----------
    new_top : pathlib.Path
        A run tree (``book/generated`` or a run folder): the data files of :func:`data_files`.
    ref_top : pathlib.Path
        A reference tree in the layout of ``tests/reference`` (a JSON file's reference is its
        flattened table ``<name>.json.csv``) or another run tree (its JSON files are
        flattened the same way).

    Returns
    -------
    list of dict
        The entries of :func:`column_changes` for every file, plus one entry per file that is
        only on one side (``note`` ``"file added"`` or ``"file removed"``).
    """
    new_top, ref_top = Path(new_top), Path(ref_top)
    new_files = {str(p) for p in data_files(new_top)}
    ref_files: dict[str, Path] = {}
    for p in data_files(ref_top):
        if str(p).endswith(".obtained.csv"):
            continue
        ref_files[str(generated_of(p))] = ref_top / p
    # a tree of stored references (JSON files as flattened tables) or another run tree
    stored = not any(p.endswith(".json") for p in map(str, data_files(ref_top)))
    out = []
    for rel in sorted(new_files | set(ref_files)):
        if rel not in ref_files or rel not in new_files:
            out.append({"file": rel, "column": "(file)", "abs": None, "rel": None, "row": "",
                        "beyond": True,
                        "note": "file added" if rel in new_files else "file removed"})
            continue
        rp = ref_files[rel]
        ref = read_reference(rp) if stored else frame_of(rp).reset_index()
        out += column_changes(frame_of(new_top / rel), ref, rel)
    return out

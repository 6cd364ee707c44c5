"""The edition's own records: how to cite it, its version on every page, how each page was run.

Called by ``scripts/build_book.py html`` (the pages) and ``scripts/run_notebook.py`` (a run's
record); everything here reads files and writes files, nothing is computed twice:

* :func:`run_record`: what a run records about itself in ``<run>/_run.json`` (status, time,
  the versions of Python, numpy, scipy and numba and the BLAS kernel it ran with); a file
  whose name starts with ``_`` is not figure data (``scripts/figdata.py``);
* :func:`write_pages`: under ``<src>/generated/``, ``_edition.json`` (version and commit, read by
  the footer extension ``book/_ext/edition_footer.py``), ``cite.inc`` (the BibTeX of the edition
  and of the article, on the introduction), ``execution.md`` (the execution report, a page) and
  ``execution_summary.inc`` (its summary, on the introduction's "This build"), and, when the
  build is asked to compare (``make book DIFF=<rev>``), ``what_changed.md``.

The edition's metadata come from ``CITATION.cff`` (title, authors) and the installed package
``trackmodel`` (version); the article's BibTeX is its entry in ``book/references.bib``.
"""
from __future__ import annotations

import json
import platform
import re
import sys
import time
from importlib import metadata
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CITATION = ROOT / "CITATION.cff"
BIB = ROOT / "book" / "references.bib"
ARTICLE_KEY = "elhami"
RECORD = "_run.json"
EDITION = "_edition.json"
VERSIONED = ("numpy", "scipy", "numba")

sys.path.insert(0, str(ROOT / "scripts"))


class BadInput(Exception):
    """A bad ``DIFF`` (one line)."""


# -- a run's record -------------------------------------------------------------------------------
def blas_kernel() -> list[dict]:
    """The BLAS libraries of numpy and scipy in this process, as :mod:`threadpoolctl` reports
    them (each wheel ships its own OpenBLAS; the model calls both).

    Returns
    -------
    list of dict
        One per library, sorted by owner: ``owner`` (``numpy``, ``scipy``, or the library's
        file name), ``library`` (e.g. ``openblas``), ``version``, ``kernel`` (the CPU kernel it
        chose, e.g. ``Haswell``; ``OPENBLAS_CORETYPE`` forces one), ``threading`` and
        ``threads``; what ``threadpoolctl`` does not know is ``"unknown"``.
    """
    import numpy  # noqa: F401  (loads numpy's BLAS)
    import scipy.linalg  # noqa: F401  (loads scipy's)
    from threadpoolctl import threadpool_info

    out = []
    for i in threadpool_info():
        if i.get("user_api") != "blas":
            continue
        path = Path(i.get("filepath") or "unknown")
        owner = next((p.name[: -len(".libs")] for p in path.parents
                      if p.name.endswith(".libs")), path.name)
        out.append({"owner": owner, "library": i.get("internal_api") or "unknown",
                    "version": i.get("version") or "unknown",
                    "kernel": i.get("architecture") or "unknown",
                    "threading": i.get("threading_layer") or "unknown",
                    "threads": i.get("num_threads", "unknown")})
    return sorted(out, key=lambda b: b["owner"])


def run_record(notebook: str, tag: str, speed_kmh: float | None, params: dict, seconds: float,
               status: str = "ok") -> dict:
    """What a run records about itself (``_run.json`` beside its executed notebook).

    Parameters
    ----------
    notebook, tag : str
        The notebook's name and the run's folder name (``v10``, ``once``).
    speed_kmh : float or None
        The run's speed [km/h] (None for a page run once).
    params : dict
        The parameter set: ``name``, ``digest`` and ``file`` (a file's name, or ``shipped``).
    seconds : float
        Wall-clock time of the execution [s].
    status : str
        ``ok`` (a failed run leaves no folder: the previous good run stays).

    Returns
    -------
    dict
        The record; the versions are those of the interpreter and environment that the
        notebook's kernel inherits (the same virtual environment and BLAS settings).
    """
    versions = {}
    for dist in VERSIONED:
        try:
            versions[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            versions[dist] = "not installed"
    return {"notebook": notebook, "tag": tag, "speed_kmh": speed_kmh, "params": params,
            "status": status, "seconds": round(float(seconds), 1),
            "finished_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "python": platform.python_version(), "versions": versions, "blas": blas_kernel()}


def write_run_record(folder: Path, record: dict) -> None:
    """Write a run's record into its (not yet published) folder."""
    (Path(folder) / RECORD).write_text(json.dumps(record, indent=1, sort_keys=True) + "\n",
                                       encoding="utf-8")


# -- the execution report ------------------------------------------------------------------------
def environment_text(rec: dict) -> str:
    """One line: the versions and BLAS kernels of a run's record."""
    v = rec.get("versions", {})
    blas = []
    for b in rec.get("blas", []):
        threads = b.get("threads", "unknown")
        blas.append(f"{b['owner']}'s {b['library']} {b['version']} (kernel {b['kernel']}, "
                    f"{b['threading']}, {threads} thread{'' if threads == 1 else 's'})")
    return (f"Python {rec.get('python', 'unknown')}, numpy {v.get('numpy', 'unknown')}, "
            f"scipy {v.get('scipy', 'unknown')}, numba {v.get('numba', 'unknown')}; BLAS: "
            + ("; ".join(blas) if blas else "unknown"))


def _duration(seconds: float) -> str:
    if seconds < 10:
        return f"{seconds:.1f} s"
    if seconds < 600:
        return f"{seconds:.0f} s"
    return f"{seconds / 60:.0f} min"


def _speed(v) -> str:
    return "once" if v is None else f"{float(v):g} km/h"


def read_records(src: Path, runs: list[dict]) -> list[dict | None]:
    """Each configured run's record (None for a run made before runs kept one)."""
    out = []
    for r in runs:
        f = Path(src) / Path(r["ipynb"]).parent / RECORD
        out.append(json.loads(f.read_text(encoding="utf-8")) if f.is_file() else None)
    return out


def execution_report(runs: list[dict], records: list[dict | None]) -> tuple[str, str]:
    """The execution report page and its one-paragraph summary for the introduction.

    Parameters
    ----------
    runs : list of dict
        The configured runs in book order (``generated/.make/runs.json``: ``notebook``, ``tag``,
        ``speed_kmh``, ``ipynb``).
    records : list of dict or None
        Their records (:func:`read_records`).

    Returns
    -------
    page, summary : str
        The page (MyST Markdown: a table with one row per run, the environments listed below it
        by letter) and the summary sentence.
    """
    envs: list[str] = []
    rows = ["| page | speed | parameter set | status | time | environment |",
            "|---|---|---|---|---:|---|"]
    total, missing, statuses = 0.0, 0, {}
    for r, rec in zip(runs, records):
        link = f"{{doc}}`{r['notebook']} <{r['ipynb'][len('generated/'):-len('.ipynb')]}>`"
        if rec is None:
            missing += 1
            rows.append(f"| {link} | {_speed(r['speed_kmh'])} | - | no record | - | - |")
            continue
        env = environment_text(rec)
        if env not in envs:
            envs.append(env)
        p = rec.get("params", {})
        pset = p.get("name", "unknown") + (f" (file {p['file']})" if p.get("file") not in
                                           (None, "shipped") else "")
        statuses[rec["status"]] = statuses.get(rec["status"], 0) + 1
        total += rec["seconds"]
        rows.append(f"| {link} | {_speed(rec['speed_kmh'])} | {pset} "
                    f"(`{p.get('digest', '?')}`) | {rec['status']} | {_duration(rec['seconds'])} "
                    f"| {chr(ord('A') + envs.index(env))} |")
    n = len(runs)
    done = n - missing
    status_text = ", ".join(f"{k} {v}" for k, v in sorted(statuses.items())) or "none"
    summary = (f"{n} run{'' if n == 1 else 's'}: {done} with a record (status: {status_text}), "
               f"{_duration(total)} of run time in all" + (f"; {missing} made before runs kept a record "
                                    "(rerun them to record them)" if missing else "")
               + ". Every run's page, speed, parameter set, status, time and versions are in the "
               "{ref}`execution report <execution-report>`.")
    env_lines = [f"* **{chr(ord('A') + i)}**: {e}" for i, e in enumerate(envs)]
    page = ("(execution-report)=\n# Execution report\n\n"
            "How each page of this build was executed, from the record every run writes beside "
            "its executed notebook (`_run.json`): the parameter set with its values digest, the "
            "status, the wall-clock time and the environment it ran with.\n\n"
            + summary.replace(" Every run's page, speed, parameter set, status, time and "
                              "versions are in the {ref}`execution report <execution-report>`.",
                              "") + "\n\n"
            + "\n".join(rows) + "\n\n"
            + ("Environments (the versions of Python, numpy, scipy and numba, and the BLAS "
               "library with the CPU kernel it chose):\n\n" + "\n".join(env_lines) + "\n"
               if envs else ""))
    return page, summary


# -- citation -------------------------------------------------------------------------------------
def citation() -> dict:
    """``CITATION.cff``, parsed."""
    import yaml

    return yaml.safe_load(CITATION.read_text(encoding="utf-8"))


def edition_version() -> str:
    """The edition's version: the installed package's (``pyproject.toml``)."""
    return metadata.version("trackmodel")


def bib_entry(key: str, bib: Path = BIB) -> str:
    """The BibTeX entry ``key`` of a ``.bib`` file, verbatim."""
    text = bib.read_text(encoding="utf-8")
    m = re.search(r"^@\w+\{" + re.escape(key) + r",.*?^\}", text, re.S | re.M)
    if m is None:
        raise KeyError(f"{bib.name}: no entry {key!r}")
    return m.group(0)


def _bib_escape(s: str) -> str:
    return re.sub(r"([&%$#_])", r"\\\1", s)


def edition_bibtex(cff: dict, version: str, commit: str, year: str, dirty: bool = False) -> str:
    """The edition's BibTeX entry (``@misc``, readable by every BibTeX style).

    Parameters
    ----------
    cff : dict
        ``CITATION.cff`` (title, authors: persons or entities).
    version, commit, year : str
        The package's version, the build's git commit and the commit's year.
    dirty : bool
        Whether the build's sources differ from that commit (said in the note).
    """
    names = []
    for a in cff["authors"]:
        if "name" in a:
            names.append("{" + a["name"] + "}")
        else:
            names.append(f"{a['family-names']}, {a.get('given-names', '')}".rstrip(", "))
    note = f"Version {version}, git commit {commit}" + (" with uncommitted changes" if dirty
                                                         else "")
    if cff.get("references"):
        note += "; an executable edition of " + cff["references"][0]["title"]
    lines = ["@misc{trackride_edition,",
             f"  author  = {{{' and '.join(names)}}},",
             f"  title   = {{{_bib_escape(cff['title'])}}},",
             f"  year    = {{{year}}},",
             f"  version = {{{version}}},",
             f"  note    = {{{_bib_escape(note)}}}",
             "}"]
    return "\n".join(lines)


def cite_include(cff: dict, version: str, commit: str, year: str, dirty: bool = False) -> str:
    """The introduction's "How to cite" blocks: the edition's and the article's BibTeX."""
    return ("The edition (this version, built from this commit):\n\n```bibtex\n"
            + edition_bibtex(cff, version, commit, year, dirty) + "\n```\n\n"
            "The article it re-runs:\n\n```bibtex\n" + bib_entry(ARTICLE_KEY) + "\n```\n")


def footer_text(version: str, commit: str, dirty: bool) -> str:
    """The version and commit line of every page's footer."""
    return (f"trackride edition {version}, git commit {commit[:12]}"
            + (" with uncommitted changes" if dirty else "") + ".")


# -- the pages ------------------------------------------------------------------------------------
def write_pages(src: Path, runs: list[dict], commit: str, dirty: bool, year: str,
                diff: str = "") -> list[str]:
    """Write the edition's records under ``<src>/generated`` (see the module docstring).

    Returns
    -------
    list of str
        The generated pages to list in the table of contents (``generated/execution``, and
        ``generated/what_changed`` with ``diff``).

    Raises
    ------
    BadInput
        ``diff`` names a revision that does not exist or has no references.
    """
    import tempfile

    import diff_figdata                           # pandas: only for the book, not for a run

    gen = Path(src) / "generated"
    version = edition_version()
    pages = ["generated/execution"]
    what = gen / "what_changed.md"
    if diff:
        with tempfile.TemporaryDirectory() as tmp:
            try:
                ref, against = diff_figdata.resolve_ref(diff, Path(tmp), "DIFF")
            except diff_figdata.BadInput as exc:
                raise BadInput(str(exc)) from None
            text = diff_figdata.report(gen, ref, against)
        _write(what, "(what-changed)=\n# What changed\n\nThe figure data of this build against "
               + f"{against}: the largest change of every column, largest first (`make diff` "
               "with the same `REF` prints the same table).\n\n" + text)
        pages.append("generated/what_changed")
    else:                # dropped: the page, and its HTML (Sphinx keeps a removed page's output
        what.unlink(missing_ok=True)            # in build_book's work folder, then publishes it)
        (Path(src) / "_build" / ".work" / "html" / "generated" / "what_changed.html").unlink(
            missing_ok=True)
    _write(gen / EDITION, json.dumps({"version": version, "commit": commit, "dirty": dirty,
                                      "footer": footer_text(version, commit, dirty)},
                                     indent=1) + "\n")
    _write(gen / "cite.inc", cite_include(citation(), version, commit, year, dirty))
    page, summary = execution_report(runs, read_records(src, runs))
    _write(gen / "execution.md", page)
    _write(gen / "execution_summary.inc", summary + "\n")
    return pages


def _write(path: Path, text: str) -> None:
    if path.exists() and path.read_text(encoding="utf-8") == text:
        return                                    # unchanged: Sphinx need not re-read it
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)

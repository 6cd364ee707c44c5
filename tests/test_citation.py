"""The edition as a citable artifact: CITATION.cff against the Citation File Format 1.2.0, the
"How to cite" BibTeX, the version and commit of every page's footer, and the execution report
built from the runs' own records (scripts/edition.py, book/_ext/edition_footer.py)."""
import json
import re
import subprocess
import sys
from importlib import metadata
from pathlib import Path

import jsonschema
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import edition  # noqa: E402
import edition_footer  # noqa: E402

CFF = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))

# -- the Citation File Format 1.2.0, written from its specification -----------------------------
# (https://github.com/citation-file-format/citation-file-format/blob/1.2.0/README.md): the
# required keys of a file (cff-version, message, title, authors) and of a reference (type,
# title, authors), the two kinds of author (a person: family-names/given-names/...; an entity:
# name required), the formats of the keys this file could use (a date is YYYY-MM-DD, an ORCID a
# https://orcid.org/ address, a DOI 10.<registrant>/<suffix>), the file's two types and the
# reference types the specification lists. Unknown keys are invalid (the schema is closed).
_ORCID = r"^https://orcid\.org/[0-9]{4}-[0-9]{4}-[0-9]{4}-[0-9]{3}[0-9X]{1}$"
_DOI = r"^10\.\d{4,9}(\.\d+)?/[A-Za-z0-9:/_;\-\.\(\)\[\]\\]+$"
_DATE = r"^[0-9]{4}-[0-9]{2}-[0-9]{2}$"
_TEXT = {"type": "string", "minLength": 1}
_PERSON = {"type": "object", "additionalProperties": False, "properties": {
    k: _TEXT for k in ("family-names", "given-names", "name-particle", "name-suffix",
                       "affiliation", "alias", "email", "address", "city", "country", "website")}
    | {"orcid": {"type": "string", "pattern": _ORCID}},
    "anyOf": [{"required": ["family-names"]}, {"required": ["given-names"]},
              {"required": ["alias"]}]}
_ENTITY = {"type": "object", "additionalProperties": False, "required": ["name"],
           "properties": {k: _TEXT for k in ("name", "alias", "email", "address", "city",
                                             "country", "website", "location")}
           | {"orcid": {"type": "string", "pattern": _ORCID},
              "date-start": {"type": "string", "pattern": _DATE},
              "date-end": {"type": "string", "pattern": _DATE}}}
_AUTHORS = {"type": "array", "minItems": 1, "items": {"oneOf": [_PERSON, _ENTITY]}}
_REFERENCE_TYPES = [
    "art", "article", "audiovisual", "bill", "blog", "book", "catalogue", "conference",
    "conference-paper", "data", "database", "dictionary", "edited-work", "encyclopedia",
    "film-broadcast", "generic", "government-document", "grant", "hearing",
    "historical-work", "legal-case", "legal-rule", "magazine-article", "manual", "map",
    "multimedia", "music", "newspaper-article", "pamphlet", "patent", "personal-communication",
    "proceedings", "report", "serial", "slides", "software", "software-code",
    "software-container", "software-executable", "software-virtual-machine",
    "sound-recording", "standard", "statute", "thesis", "unpublished", "video", "website"]
_COMMON = {"title": _TEXT, "abstract": _TEXT, "version": {"type": ["string", "number"]},
           "doi": {"type": "string", "pattern": _DOI},
           "date-released": {"type": "string", "pattern": _DATE},
           "keywords": {"type": "array", "items": _TEXT},
           "license": _TEXT, "url": _TEXT, "repository-code": _TEXT, "commit": _TEXT,
           "authors": _AUTHORS}
_REFERENCE = {"type": "object", "required": ["type", "title", "authors"],
              "properties": _COMMON | {"type": {"enum": _REFERENCE_TYPES}, "notes": _TEXT,
                                       "journal": _TEXT, "year": {"type": "integer"},
                                       "volume": {"type": ["string", "integer"]}}}
SCHEMA = {"type": "object", "additionalProperties": False,
          "required": ["cff-version", "message", "title", "authors"],
          "properties": _COMMON | {"cff-version": {"const": "1.2.0"}, "message": _TEXT,
                                   "type": {"enum": ["software", "dataset"]},
                                   "references": {"type": "array", "items": _REFERENCE},
                                   "preferred-citation": _REFERENCE}}


# made once (jsonschema.validate checks the schema against its metaschema at every call, a tenth
# of a second; test_citation_file_is_valid_cff_1_2_0 does that check)
VALIDATOR = jsonschema.validators.validator_for(SCHEMA)(SCHEMA)


def _valid(doc) -> bool:
    return VALIDATOR.is_valid(doc)


def test_citation_file_is_valid_cff_1_2_0():
    jsonschema.validate(CFF, SCHEMA)


@pytest.mark.parametrize("broken", [
    {"cff-version": "1.1.0"},                                  # another version of the format
    {"message": None}, {"title": None}, {"authors": None},     # a required key missing
    {"authors": []},
    {"authors": [{"given-names": "M.", "orcid": "0000-0002-1825-0097"}]},   # not an address
    {"authors": [{"email": "x@example.org"}]},                 # neither a person nor an entity
    {"date-released": "19 Dec 2026"}, {"doi": "doi:10.1/x"}, {"type": "book"},
    {"references": [{"type": "paper", "title": "t", "authors": [{"name": "n"}]}]},
    {"colour": "blue"},                                        # not a key of the format
])
def test_the_schema_rejects_what_the_format_forbids(broken):
    doc = json.loads(json.dumps(CFF)) | broken
    doc = {k: v for k, v in doc.items() if v is not None}
    assert not _valid(doc)


def test_the_schema_accepts_the_formats_the_specification_shows():
    doc = json.loads(json.dumps(CFF)) | {
        "doi": "10.5281/zenodo.1234567", "date-released": "2026-12-19",
        "authors": [{"family-names": "Druskat", "given-names": "Stephan",
                     "orcid": "https://orcid.org/0000-0003-4925-7248"}, {"name": "A team"}]}
    assert _valid(doc)


def test_citation_agrees_with_the_package_the_book_and_the_bibliography():
    assert str(CFF["version"]) == metadata.version("trackmodel")
    book = yaml.safe_load((ROOT / "book" / "_config.yml").read_text(encoding="utf-8"))
    assert CFF["title"] == book["title"]
    article = CFF["references"][0]
    bib = edition.bib_entry(edition.ARTICLE_KEY)
    assert f"title  = {{{article['title']}}}" in bib
    assert article["authors"][0]["family-names"] in bib


# -- how to cite, the footer ----------------------------------------------------------------------
def test_edition_bibtex_carries_title_version_commit_and_year():
    b = edition.edition_bibtex(CFF, "0.1.0", "a" * 40, "2026")
    assert b.startswith("@misc{trackride_edition,") and b.endswith("}")
    assert "author  = {{the trackride project}}," in b           # an entity, not "project, the"
    assert f"title   = {{{CFF['title']}}}," in b
    assert "year    = {2026}," in b and "version = {0.1.0}," in b
    assert f"git commit {'a' * 40}" in b and "uncommitted" not in b
    assert f"git commit {'a' * 40} with uncommitted changes" in edition.edition_bibtex(
        CFF, "0.1.0", "a" * 40, "2026", dirty=True)
    assert b.count("{") == b.count("}")
    person = {"authors": [{"family-names": "Doe", "given-names": "J."}, {"name": "Lab & Co"}],
              "title": "50% of a_b"}
    p = edition.edition_bibtex(person, "1", "c", "2020")
    assert "author  = {Doe, J. and {Lab & Co}}," in p and r"{50\% of a\_b}" in p


def test_cite_include_has_both_entries_as_bibtex_blocks():
    text = edition.cite_include(CFF, "0.1.0", "b" * 40, "2026")
    assert text.count("```bibtex\n") == 2
    assert "@misc{trackride_edition," in text and "@misc{elhami," in text


def test_bib_entry_is_verbatim_and_missing_key_is_named(tmp_path):
    f = tmp_path / "x.bib"
    f.write_text("@misc{a,\n  title = {A}\n}\n\n@book{b,\n  title = {B {nested}}\n}\n")
    assert edition.bib_entry("b", f) == "@book{b,\n  title = {B {nested}}\n}"
    with pytest.raises(KeyError, match="no entry 'c'"):
        edition.bib_entry("c", f)


@pytest.mark.parametrize("dirty, tail", [(False, "commit 0123456789ab."),
                                         (True, "commit 0123456789ab with uncommitted changes.")])
def test_footer_names_version_and_commit(dirty, tail):
    t = edition.footer_text("0.1.0", "0123456789abcdef" * 2 + "01234567", dirty)
    assert t == "trackride edition 0.1.0, git " + tail


def test_footer_extension_appends_to_the_theme_footer(tmp_path):
    rec = {"footer": "trackride edition 0.1.0, git commit 0123456789ab <x>."}
    f = edition_footer.footer("Built offline.", rec)
    assert f.startswith("Built offline. <span class=\"edition-version\">")
    assert "&lt;x&gt;" in f                                   # escaped: the footer is HTML
    assert edition_footer.footer("", rec).startswith("<span")

    class App:
        srcdir = str(tmp_path)

    class Config:
        html_theme_options = {"extra_footer": "Built offline.", "other": 1}

    with pytest.raises(Exception, match="_edition.json is missing"):
        edition_footer._config_inited(App, Config)
    (tmp_path / "generated").mkdir()
    (tmp_path / "generated" / "_edition.json").write_text(json.dumps(rec))
    edition_footer._config_inited(App, Config)
    assert Config.html_theme_options["extra_footer"] == f and Config.html_theme_options["other"] == 1


def test_the_footer_extension_is_configured():
    book = yaml.safe_load((ROOT / "book" / "_config.yml").read_text(encoding="utf-8"))
    assert book["sphinx"]["local_extensions"]["edition_footer"] == "_ext"


# -- the execution report -------------------------------------------------------------------------
def _record(nb, tag, speed, seconds, kernel="Haswell", threads=1, status="ok"):
    return {"notebook": nb, "tag": tag, "speed_kmh": speed, "status": status,
            "params": {"name": "m113", "digest": "0123abcd", "file": "shipped"},
            "seconds": seconds, "python": "3.11.7",
            "versions": {"numpy": "2.4.6", "scipy": "1.17.1", "numba": "0.68.1"},
            "blas": [{"owner": "numpy", "library": "openblas", "version": "0.3.31",
                      "kernel": kernel, "threading": "pthreads", "threads": threads},
                     {"owner": "scipy", "library": "openblas", "version": "0.3.30",
                      "kernel": kernel, "threading": "pthreads", "threads": threads}]}


RUNS = [{"notebook": "hill", "tag": "v10", "speed_kmh": 10.0, "ipynb": "generated/hill/v10/hill.ipynb"},
        {"notebook": "hill", "tag": "v8p05", "speed_kmh": 8.05,
         "ipynb": "generated/hill/v8p05/hill.ipynb"},
        {"notebook": "results", "tag": "once", "speed_kmh": None,
         "ipynb": "generated/results/once/results.ipynb"}]


def test_report_lists_every_run_with_its_environment():
    recs = [_record("hill", "v10", 10.0, 3.24), _record("hill", "v8p05", 8.05, 42.0,
                                                         kernel="SkylakeX", threads=2),
            _record("results", "once", None, 700.0)]
    page, summary = edition.execution_report(RUNS, recs)
    assert page.startswith("(execution-report)=\n# Execution report")
    rows = [ln for ln in page.splitlines() if ln.startswith("| {doc}")]
    assert rows == [
        "| {doc}`hill <hill/v10/hill>` | 10 km/h | m113 (`0123abcd`) | ok | 3.2 s | A |",
        "| {doc}`hill <hill/v8p05/hill>` | 8.05 km/h | m113 (`0123abcd`) | ok | 42 s | B |",
        "| {doc}`results <results/once/results>` | once | m113 (`0123abcd`) | ok | 12 min | A |"]
    assert ("* **A**: Python 3.11.7, numpy 2.4.6, scipy 1.17.1, numba 0.68.1; BLAS: numpy's "
            "openblas 0.3.31 (kernel Haswell, pthreads, 1 thread); scipy's openblas 0.3.30 "
            "(kernel Haswell, pthreads, 1 thread)") in page
    assert "scipy's openblas 0.3.30 (kernel SkylakeX, pthreads, 2 threads)" in page
    # 3.24 + 42 + 700 s = 745.24 s, over 600 s: in minutes
    assert summary.startswith("3 runs: 3 with a record (status: ok 3), 12 min of run time in all.")
    assert "{ref}`execution report <execution-report>`" in summary
    assert "{ref}" not in page


def test_report_says_which_runs_have_no_record_and_names_a_parameter_file():
    rec = _record("hill", "v10", 10.0, 1.0)
    rec["params"]["file"] = "my.toml"
    page, summary = edition.execution_report(RUNS[:2], [rec, None])
    assert "| m113 (file my.toml) (`0123abcd`) |" in page
    assert "| {doc}`hill <hill/v8p05/hill>` | 8.05 km/h | - | no record | - | - |" in page
    assert summary.startswith("2 runs: 1 with a record (status: ok 1), 1.0 s of run time in all; "
                              "1 made before runs kept a record (rerun them to record them).")
    page, summary = edition.execution_report(RUNS[:1], [None])
    assert "status: none" in summary and "Environments" not in page


def test_run_record_has_the_versions_and_the_blas_kernel(tmp_path):
    import numpy
    import scipy
    rec = edition.run_record("hill", "v10", 10.0, {"name": "reference", "digest": "d",
                                                   "file": "shipped"}, 1.234)
    assert rec["status"] == "ok" and rec["seconds"] == 1.2 and rec["speed_kmh"] == 10.0
    assert rec["versions"]["numpy"] == numpy.__version__
    assert rec["versions"]["scipy"] == scipy.__version__
    assert rec["versions"]["numba"] == metadata.version("numba")
    assert rec["python"] == ".".join(map(str, sys.version_info[:3]))
    owners = [b["owner"] for b in rec["blas"]]
    assert owners == sorted(owners) and {"numpy", "scipy"} <= set(owners)   # both wheels' BLAS
    assert all(set(b) == {"owner", "library", "version", "kernel", "threading", "threads"}
               for b in rec["blas"])
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", rec["finished_utc"])
    edition.write_run_record(tmp_path, rec)
    assert json.loads((tmp_path / "_run.json").read_text()) == rec


def test_blas_kernel_follows_openblas_coretype():
    # OpenBLAS picks its kernel at load time; OPENBLAS_CORETYPE forces one (the portability
    # test's switch): the record must report the forced one, not a constant
    code = ("import sys; sys.path.insert(0, 'scripts'); import edition; "
            "b = edition.blas_kernel()[0]; print(b['library'], b['kernel'])")
    out = {}
    for core in ("Sandybridge", "Haswell"):
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           cwd=ROOT, env={"OPENBLAS_CORETYPE": core, "OPENBLAS_NUM_THREADS": "1",
                                          "PATH": "/usr/bin:/bin"})
        assert p.returncode == 0, p.stderr
        out[core] = p.stdout.split()
    if out["Haswell"][0] != "openblas":
        pytest.skip("numpy is not linked to OpenBLAS")
    assert out["Sandybridge"][1].lower() == "sandybridge" and out["Haswell"][1].lower() == "haswell"


def test_write_pages_writes_every_record(tmp_path):
    src = tmp_path / "book"
    run = src / "generated" / "hill" / "v10"
    run.mkdir(parents=True)
    edition.write_run_record(run, _record("hill", "v10", 10.0, 2.0))
    pages = edition.write_pages(src, RUNS[:1], "f" * 40, False, "2026")
    gen = src / "generated"
    assert pages == ["generated/execution"] and not (gen / "what_changed.md").exists()
    rec = json.loads((gen / "_edition.json").read_text())
    assert rec["version"] == metadata.version("trackmodel") and rec["commit"] == "f" * 40
    assert rec["footer"] == f"trackride edition {rec['version']}, git commit ffffffffffff."
    assert "@misc{trackride_edition," in (gen / "cite.inc").read_text()
    assert "| ok | 2.0 s | A |" in (gen / "execution.md").read_text()
    assert (gen / "execution_summary.inc").read_text().startswith("1 run: 1 with a record")
    with pytest.raises(edition.BadInput, match="^DIFF=no-such-rev-xyz: no such git revision$"):
        edition.write_pages(src, RUNS[:1], "f" * 40, False, "2026", diff="no-such-rev-xyz")


def test_write_pages_with_diff_adds_the_what_changed_page(tmp_path):
    src = tmp_path / "book"
    run = src / "generated" / "hill" / "v10"
    run.mkdir(parents=True)
    (run / "fig.csv").write_text("t,a\n0,1\n1,2\n")
    ref = tmp_path / "other" / "hill" / "v10"
    ref.mkdir(parents=True)
    (ref / "fig.csv").write_text("t,a\n0,1\n1,2.5\n")
    pages = edition.write_pages(src, [], "f" * 40, True, "2026", diff=str(tmp_path / "other"))
    assert pages == ["generated/execution", "generated/what_changed"]
    text = (src / "generated" / "what_changed.md").read_text()
    assert text.startswith("(what-changed)=\n# What changed\n")
    # a: 2.5 -> 2, 0.5 absolute, 20 % of the column's largest value 2.5, at row 2 (t = 1)
    assert "| `hill/v10/fig.csv` | `a` | 0.5 | 20 % | 2 (t = 1) | yes |" in text
    assert str(tmp_path) not in text                         # no path of the machine on a page
    built = src / "_build" / ".work" / "html" / "generated" / "what_changed.html"
    built.parent.mkdir(parents=True)
    built.write_text("old")
    edition.write_pages(src, [], "f" * 40, True, "2026")
    assert not (src / "generated" / "what_changed.md").exists() and not built.exists()

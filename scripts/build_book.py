#!/usr/bin/env python3
"""The book's build steps, called by the Makefile (``make book``, ``make sweep``).

    python scripts/build_book.py plan --src book [--params reference] [--priors P] [--strict]
    python scripts/build_book.py html --src book
    python scripts/build_book.py locked -- make ...

``plan`` reads ``config/speeds.toml`` (which notebooks run, at which speeds, in which part of the
book), checks it and the parameter set, and writes under ``<src>/generated/.make/``:

* ``runs.mk``: one make rule per run (its notebook, its entry of the config, the library sources,
  the parameter file), so that ``make -j`` executes only the stale runs, in parallel;
* ``<notebook>.spec``: that notebook's entry, rewritten only when it changes, so that adding a
  speed to one notebook leaves the runs of the others up to date;
* ``runs.json``: the configured runs in book order.

It also removes run folders that are no longer configured and leftovers of interrupted runs. For
a ``--src`` other than ``book`` (``make book PARAMS=...``) it first lays out that source tree: links
to the committed pages of ``book/`` plus its own ``generated/`` folder.

``html`` writes the table of contents (``generated/_toc.yml``), the build record
(``generated/build_info.inc``: git commit, versions, parameter set) and the edition's records
(``scripts/edition.py``: how to cite, the footer's version and commit, the execution report from
the runs' ``_run.json``, and with ``--diff REV`` a "What changed" page), then builds by the public
route: ``jupyter-book config sphinx`` writes ``<src>/conf.py`` from ``_config.yml`` (plus the few
lines of ``CONF_EXTRA``), and ``sphinx-build -W --keep-going`` builds into
``<src>/_build/.work/html`` (incremental); only when that succeeds is ``<src>/_build/html``
replaced by the new build, so a failed build leaves the last good book in place.

Integrity: every run records its files (name, size, sha256) in ``_manifest.json``
(``scripts/run_notebook.py``).  ``plan`` reruns a run whose files differ from its manifest
(changed, truncated, missing, added; it says which); ``html`` checks every manifest again before
and after Sphinx, leaves out of the published copy any download that no run wrote, and
publishes by replacing the link ``<src>/_build/html`` in one rename (:func:`publish`), so an
interrupted build leaves the last good book whole.  ``locked`` runs ``make`` holding the
checkout's lock: a second ``make book`` (or ``make sweep``) at the same time refuses in one line.

Bad input (config or parameters): one line naming the file and the field, exit status 2.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import time
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / "config" / "speeds.toml"
NOTEBOOKS = ROOT / "notebooks"
BOOK = ROOT / "book"
EXIT_BAD_INPUT = 2
ENTRY_KEYS = {"speeds_kmh", "part", "needs", "title", "depends", "slow"}
# pages of book/ that are not runs: (file, part caption); the intro is the root page
STATIC_FRONT = "intro"
STATIC_BACK = ("About this book", ["rerun", "api", "references"])
STAGED = ("_config.yml", "_ext", "_static", "intro.md", "rerun.md", "api.md", "references.md",
          "references.bib", "LAYOUT.md")


class BadInput(Exception):
    pass


sys.path.insert(0, str(ROOT / "scripts"))
# one definition of the run folder names and of a run's manifest
from run_notebook import MANIFEST, file_sha256, manifest_problem, tag_for  # noqa: E402


# -- config ---------------------------------------------------------------------------------
def read_config(path: Path = CONFIG) -> list[dict]:
    """The configured notebooks in book order: name, speeds (list or None), part, needs."""
    rel = path.relative_to(ROOT) if path.is_relative_to(ROOT) else path
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise BadInput(f"{rel}: no such file") from None
    except tomllib.TOMLDecodeError as exc:
        raise BadInput(f"{rel}: not valid TOML ({exc})") from None
    from trackmodel.inputs import InputError
    from trackmodel.pipeline import check_speed_kmh

    entries, part = [], None
    for name, entry in data.items():
        if not isinstance(entry, dict):
            raise BadInput(f"{rel}: {name}: expected a table [{name}], got {entry!r}")
        unknown = sorted(set(entry) - ENTRY_KEYS)
        if unknown:
            raise BadInput(f"{rel}: [{name}] {unknown[0]}: unknown key; allowed: "
                           + ", ".join(sorted(ENTRY_KEYS)))
        speeds = entry.get("speeds_kmh")
        if speeds is not None:
            if not isinstance(speeds, list) or not speeds:
                raise BadInput(f"{rel}: [{name}] speeds_kmh: expected a non-empty list of km/h")
            try:
                if any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in speeds):
                    raise InputError(f"expected numbers, got {speeds!r}")
                speeds = [check_speed_kmh(v) for v in speeds]
            except InputError as exc:
                raise BadInput(f"{rel}: [{name}] speeds_kmh: {exc}") from None
            tags = [tag_for(v) for v in speeds]
            if len(set(tags)) != len(tags):
                raise BadInput(f"{rel}: [{name}] speeds_kmh: a speed is listed twice")
        part = entry.get("part", part)
        needs = entry.get("needs", [])
        if not isinstance(needs, list) or not all(isinstance(n, str) for n in needs):
            raise BadInput(f"{rel}: [{name}] needs: expected a list of notebook names")
        for n in needs:
            if n not in [e["name"] for e in entries]:
                raise BadInput(f"{rel}: [{name}] needs: {n!r} is not a notebook listed above it")
        depends = entry.get("depends", [])
        if not isinstance(depends, list) or not all(isinstance(d, str) for d in depends):
            raise BadInput(f"{rel}: [{name}] depends: expected a list of file paths")
        for d in depends:
            if not (ROOT / d).is_file():
                raise BadInput(f"{rel}: [{name}] depends: no such file {d!r} (paths are "
                               "relative to the repository root)")
        slow = entry.get("slow", False)
        if not (isinstance(slow, bool) or (isinstance(slow, (int, float)) and 0 < slow < 1e4)):
            raise BadInput(f"{rel}: [{name}] slow: expected true, false or the run's rough "
                           f"time in seconds (0-10000), got {slow!r}")
        entries.append({"name": name, "speeds": speeds, "part": part, "needs": needs,
                        "title": entry.get("title"), "depends": depends, "slow": slow})
    return entries


def runs_of(entry: dict) -> list[tuple[str, float | None]]:
    if entry["speeds"] is None:
        return [("once", None)]
    return [(tag_for(v), v) for v in entry["speeds"]]


def _write_if_changed(path: Path, text: str) -> bool:
    if path.exists() and path.read_text(encoding="utf-8") == text:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)
    return True


def _rel(p: Path) -> str:
    p = Path(os.path.abspath(p))
    return p.relative_to(ROOT).as_posix() if p.is_relative_to(ROOT) else p.as_posix()


# -- plan -----------------------------------------------------------------------------------
def stage_source(src: Path) -> None:
    """Lay out a book source tree other than book/: links to the committed pages."""
    src.mkdir(parents=True, exist_ok=True)
    for name in STAGED:
        target = BOOK / name
        link = src / name
        if not target.exists():
            continue
        if link.is_symlink() or link.exists():
            if link.is_symlink() and Path(os.readlink(link)) == target:
                continue
            link.unlink() if not link.is_dir() or link.is_symlink() else shutil.rmtree(link)
        link.symlink_to(target)


def check_params(value: str, priors: str = "") -> None:
    from run_notebook import BadInput as RunBadInput, check_params as check, check_priors
    try:
        check_priors(priors, check(value))
    except RunBadInput as exc:
        raise BadInput(str(exc)) from None


def _declares(name: str, parameter: str) -> bool:
    """Whether notebook ``name``'s parameters cell declares ``parameter``."""
    import jupytext
    from run_notebook import declared_parameters

    nb = jupytext.reads((NOTEBOOKS / f"{name}.md").read_text(encoding="utf-8"), fmt="md:myst")
    return parameter in declared_parameters(nb)[1]


def plan(src: Path, params: str, strict: bool, config: Path = CONFIG, priors: str = "") -> int:
    entries = read_config(config)
    check_params(params, priors)
    from trackmodel._tools import check_writable
    check_writable(src / "generated", "--src", folder=True, error=BadInput)
    if src.resolve() != BOOK.resolve():
        stage_source(src)
    gen = src / "generated"
    make_dir = gen / ".make"
    present, skipped = [], []
    for e in entries:
        if (NOTEBOOKS / f"{e['name']}.md").is_file():
            present.append(e)
        else:
            skipped.append(e["name"])
    if skipped:
        msg = ", ".join(f"notebooks/{n}.md" for n in skipped)
        if strict:
            raise BadInput(f"{_rel(config)}: listed notebook(s) missing: {msg}")
        print(f"[plan] note: skipping notebook(s) listed in {_rel(config)} but not present: {msg}")
    names = {e["name"] for e in present}
    for e in present:
        missing = [n for n in e["needs"] if n not in names]
        if missing:
            raise BadInput(f"{_rel(config)}: [{e['name']}] needs: notebook {missing[0]} is missing")

    runs = []
    for e in present:
        for tag, v in runs_of(e):
            runs.append({"notebook": e["name"], "tag": tag, "speed_kmh": v, "part": e["part"],
                         "title": e["title"], "slow": e["slow"],
                         "ipynb": f"generated/{e['name']}/{tag}/{e['name']}.ipynb"})
    n = len(runs)
    for e in present:
        spec = {"notebook": e["name"], "speeds_kmh": e["speeds"], "needs": e["needs"],
                "depends": e["depends"], "params": params}
        if priors and _declares(e["name"], "priors"):      # the pages that use the priors
            spec["priors"] = priors
        _write_if_changed(make_dir / f"{e['name']}.spec", json.dumps(spec, sort_keys=True) + "\n")

    g = _rel(gen)
    # make -j starts prerequisites in list order: the slow runs first, the longest first
    # (slow = seconds; true counts as 10 s), shortens the parallel build
    schedule = sorted(runs, key=lambda r: -float(r["slow"] * 10 if r["slow"] is True
                                                 else r["slow"]))
    lines = ["# Generated by scripts/build_book.py plan from config/speeds.toml: do not edit.",
             "# One rule per run; RUN_DEPS and RUN_NOTEBOOK are defined in the Makefile.", "",
             "BOOK_RUNS := " + " ".join(f"{g}/{r['notebook']}/{r['tag']}/{r['notebook']}.ipynb"
                                       for r in schedule), ""]
    for i, r in enumerate(runs, 1):
        nb, tag = r["notebook"], r["tag"]
        target = f"{g}/{nb}/{tag}/{nb}.ipynb"
        need_targets = [f"{g}/{x['notebook']}/{x['tag']}/{x['notebook']}.ipynb" for x in runs
                        if x["notebook"] in next(e for e in present if e["name"] == nb)["needs"]]

        entry = next(e for e in present if e["name"] == nb)
        deps = ([f"notebooks/{nb}.md", f"{g}/.make/{nb}.spec", "$(RUN_DEPS)"] + entry["depends"]
                + need_targets)
        speed = "" if r["speed_kmh"] is None else f" --speed {r['speed_kmh']:g}"
        lines += [f"{target}: {' '.join(deps)}",
                  f"\t@$(RUN_NOTEBOOK) {nb}{speed} --out {g}/{nb}/{tag} --progress {i}/{n}", ""]
    _write_if_changed(make_dir / "runs.mk", "\n".join(lines))
    _write_if_changed(make_dir / "runs.json", json.dumps(runs, indent=1) + "\n")

    # prune run folders that are no longer configured, and leftovers of interrupted runs
    wanted = {(r["notebook"], r["tag"]) for r in runs}
    if gen.is_dir():
        for nb_dir in sorted(p for p in gen.iterdir() if p.is_dir() and not p.name.startswith(".")):
            for run_dir in sorted(p for p in nb_dir.iterdir() if p.is_dir()):
                stale = run_dir.name.startswith(".") or (nb_dir.name, run_dir.name) not in wanted
                if stale:
                    print(f"[plan] removing {_rel(run_dir)} (not configured)")
                    shutil.rmtree(run_dir)
            if not any(nb_dir.iterdir()):
                nb_dir.rmdir()
    # a run whose files are not the ones it wrote (changed, truncated, missing, added) is run
    # again: its folder goes, so make sees its notebook missing
    for r in runs:
        run_dir = gen / r["notebook"] / r["tag"]
        if run_dir.is_dir():
            problem = manifest_problem(run_dir)
            if problem:
                print(f"[plan] rerunning {r['notebook']} {r['tag']}: {problem}", flush=True)
                shutil.rmtree(run_dir)
    return 0


def check_runs(src: Path, runs: list[dict]) -> set[str]:
    """Every run's files as its manifest records them (else :class:`BadInput`, naming the run
    and the file); returns the sha256 of every file the runs wrote."""
    shas: set[str] = set()
    for r in runs:
        run_dir = src / "generated" / r["notebook"] / r["tag"]
        problem = manifest_problem(run_dir)
        if problem:
            raise BadInput(f"{_rel(run_dir)}: {problem}; make book reruns it")
        files = json.loads((run_dir / MANIFEST).read_text(encoding="utf-8"))["files"]
        shas.update(f["sha256"] for f in files.values())
    return shas


def unwritten_downloads(html_dir: Path, shas: set[str]) -> list[str]:
    """The data files a built book offers for download (``_downloads/``) that no run wrote (their
    sha256 is in no run's manifest: a leftover of an earlier build in Sphinx's incremental
    output), as paths relative to ``html_dir``."""
    downloads = html_dir / "_downloads"
    if not downloads.is_dir():
        return []
    return [f.relative_to(html_dir).as_posix() for f in sorted(downloads.rglob("*"))
            if f.is_file() and file_sha256(f) not in shas]


def publish(built: Path, out_html: Path, leave_out: list[str] = ()) -> Path:
    """Publish a copy of the built book at ``out_html``, in one atomic step.

    ``out_html`` is a symbolic link to a sibling folder ``.html-<n>``; the copy goes to a new
    such folder and the link is replaced by one rename, so a reader (or a build interrupted at
    any instant, even by SIGKILL) finds either the last good book or the new one, whole.  The
    folders of older books are removed afterwards.  ``leave_out``: files (relative to
    ``built``) not copied.
    """
    build = out_html.parent
    new = build / f".html-{time.time_ns()}"
    shutil.copytree(built, new, symlinks=False)
    for name in leave_out:
        (new / name).unlink(missing_ok=True)
    (new / "index.html").touch()     # make's record of this build (copytree kept old mtimes)
    link = build / ".html.link"
    link.unlink(missing_ok=True)
    link.symlink_to(new.name)
    if out_html.is_dir() and not out_html.is_symlink():
        # a book published by a build before the link (once per checkout): moved aside, then
        # the link; Ctrl-C and SIGTERM wait for both steps (a SIGKILL between them leaves the
        # old book in .html-<n>, and the next build publishes)
        import signal
        held = {signal.SIGINT, signal.SIGTERM}
        signal.pthread_sigmask(signal.SIG_BLOCK, held)
        try:
            os.replace(out_html, build / f".html-{time.time_ns()}")
            os.replace(link, out_html)
        finally:
            signal.pthread_sigmask(signal.SIG_UNBLOCK, held)
    else:
        os.replace(link, out_html)   # the one step that publishes
    for old in build.glob(".html-*"):
        if old != new:
            shutil.rmtree(old, ignore_errors=True)
    for old in (build / ".html.new", build / ".html.old"):   # leftovers of the older swap
        shutil.rmtree(old, ignore_errors=True)
    return out_html


# -- html -----------------------------------------------------------------------------------
def write_toc(src: Path, runs: list[dict], extra: list[str] = ()) -> Path:
    parts: list[tuple[str, list[str]]] = []
    for r in runs:
        caption = r["part"] or "Notebooks"
        if not parts or parts[-1][0] != caption:
            parts.append((caption, []))
        parts[-1][1].append(r["ipynb"][: -len(".ipynb")])
    parts.append((STATIC_BACK[0], list(STATIC_BACK[1]) + list(extra)))
    lines = ["# Generated by scripts/build_book.py html from config/speeds.toml: do not edit.",
             "format: jb-book", f"root: {STATIC_FRONT}", "parts:"]
    for caption, files in parts:
        lines.append(f"  - caption: {json.dumps(caption)}")
        lines.append("    chapters:")
        lines += [f"      - file: {f}" for f in files]
    toc = src / "generated" / "_toc.yml"
    _write_if_changed(toc, "\n".join(lines) + "\n")
    return toc


def _git(*args: str) -> str:
    try:
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True,
                              timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def write_build_info(src: Path, params: str) -> tuple[str, bool]:
    """Write ``generated/build_info.inc``; return the commit and whether the sources are dirty."""
    from importlib import metadata

    commit = _git("rev-parse", "HEAD") or "unknown (not a git checkout)"
    dirty = _git("status", "--porcelain", "--untracked-files=no", "--", "src", "notebooks",
                 "config", "scripts", "book")
    versions = []
    for dist in ("trackmodel", "numpy", "scipy", "pandas", "matplotlib", "sympy", "papermill",
                 "jupytext", "jupyter-book", "sphinx", "myst-nb"):
        try:
            versions.append(f"{dist} {metadata.version(dist)}")
        except metadata.PackageNotFoundError:
            versions.append(f"{dist} (not installed)")
    from trackmodel.params import load_params

    p = Path(params)
    vp = load_params(params)
    # the file's name only: a page never shows a path of the machine it was built on
    pname = f"{vp.name} (file {p.name})" if p.is_file() else f"{params} (shipped set)"
    digest = vp.digest()
    text = (
        f"- **git commit**: `{commit}`"
        + (" (with uncommitted changes to the sources)" if dirty else "") + "\n"
        f"- **parameter set**: `{pname}` (values digest `{digest}`, as in every run's `metrics.json`)\n"
        f"- **Python** {platform.python_version()}; " + "; ".join(versions) + "\n")
    _write_if_changed(src / "generated" / "build_info.inc", text)
    return commit, bool(dirty)


CONF_EXTRA = """
# ---- added by scripts/build_book.py (not by jupyter-book) -----------------------------------
import os as _os
import sys as _sys

_sys.path.insert(0, _os.path.abspath("_ext"))   # the book's local Sphinx extension
# sphinx-thebe (live code cells, off in this book) would declare its CDN address twice on every
# page, a console error; the book does not use it
extensions = [e for e in extensions if e != "sphinx_thebe"]
"""


ROOT_REDIRECT = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>trackride</title>
<link rel="icon" href="_static/favicon.svg" type="image/svg+xml">
<meta http-equiv="Refresh" content="0; url={page}">
</head>
<body><p><a href="{page}">trackride</a></p></body>
</html>
"""


def write_root_redirect(html: Path) -> None:
    """The book's root ``index.html``: the redirect to the first page that Sphinx's external
    TOC writes, with the book's icon and a title, so that a browser opening the root asks for
    nothing the book does not have (without an icon link it asks for ``/favicon.ico``)."""
    index = html / "index.html"
    m = re.search(r'url=([^"\s;]+)', index.read_text(encoding="utf-8")) if index.exists() else None
    page = m.group(1) if m else "intro.html"
    index.write_text(ROOT_REDIRECT.format(page=page), encoding="utf-8")


def write_sphinx_conf(src: Path, toc: Path) -> Path:
    """``<src>/conf.py`` by the public route, ``jupyter-book config sphinx``, plus CONF_EXTRA."""
    conf = src / "conf.py"
    conf.unlink(missing_ok=True)
    jb = Path(sys.executable).with_name("jupyter-book")
    cmd = [str(jb) if jb.exists() else "jupyter-book", "config", "sphinx",
           str(src.resolve()), "--toc", str(toc.resolve())]
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    if p.returncode != 0 or not conf.is_file():
        raise BadInput(f"jupyter-book config sphinx failed: {(p.stderr or p.stdout).strip()[-300:]}")
    conf.write_text(conf.read_text(encoding="utf-8") + CONF_EXTRA, encoding="utf-8")
    return conf


def _refresh_api_page() -> None:
    """Mark the API page changed when the library is newer than it: Sphinx re-reads a page only
    when its source changes, and the API page is generated from the library's docstrings."""
    api = BOOK / "api.md"
    lib = [f.stat().st_mtime for f in (ROOT / "src" / "trackmodel").rglob("*.py")]
    if api.is_file() and lib and max(lib) > api.stat().st_mtime:
        os.utime(api)


def html(src: Path, params: str, diff: str = "") -> int:
    gen = src / "generated"
    runs_file = gen / ".make" / "runs.json"
    if not runs_file.is_file():
        raise BadInput(f"{_rel(runs_file)}: missing; run the plan step first (make book)")
    runs = json.loads(runs_file.read_text(encoding="utf-8"))
    missing = [r["ipynb"] for r in runs if not (src / r["ipynb"]).is_file()]
    if missing:
        raise BadInput(f"{_rel(src)}: run output missing: {missing[0]} (make book runs it)")
    check_runs(src, runs)            # what the runs wrote, and nothing else, is published
    commit, dirty = write_build_info(src, params)
    # the edition's records: citation, footer, execution report, what changed (scripts/edition.py)
    import edition
    try:
        extra = edition.write_pages(src, runs, commit, dirty,
                                    _git("log", "-1", "--format=%cd", "--date=format:%Y")
                                    or time.strftime("%Y"), diff)
    except edition.BadInput as exc:
        raise BadInput(str(exc)) from None
    toc = write_toc(src, runs, extra)
    write_sphinx_conf(src, toc)
    _refresh_api_page()

    build = src / "_build"
    work = build / ".work"
    out_html = build / "html"
    work.mkdir(parents=True, exist_ok=True)
    log_path = build / "sphinx.log"
    print(f"[book] sphinx-build: {len(runs)} runs + {2 + len(STATIC_BACK[1])} pages, warnings "
          f"are errors (log: {_rel(log_path)}) ...", flush=True)
    t0 = time.monotonic()
    sphinx = Path(sys.executable).with_name("sphinx-build")
    cmd = [str(sphinx) if sphinx.exists() else "sphinx-build", "-W", "--keep-going", "-q",
           "-b", "html", "-d", str((work / ".doctrees").resolve()), "-w", str(log_path.resolve()),
           str(src.resolve()), str((work / "html").resolve())]
    p = subprocess.run(cmd, cwd=src.resolve(), capture_output=True, text=True)
    if p.stdout.strip():
        with open(log_path, "a", encoding="utf-8") as log:
            log.write(p.stdout)
    if p.returncode != 0:
        sys.stderr.write(p.stderr)
        sys.stderr.write(f"[book] FAILED: the Sphinx build had warnings or errors (see above and "
                         f"{_rel(log_path)}); the last good book is left in {_rel(out_html)}\n")
        return 1
    write_root_redirect(work / "html")
    # publish a copy taken after the runs were checked again (nothing changed them meanwhile)
    stale = unwritten_downloads(work / "html", check_runs(src, runs))
    if stale:
        print(f"[book] note: left out of the published book {len(stale)} download file(s) no "
              f"run wrote (leftovers of an earlier build), e.g. {stale[0]}", flush=True)
    publish(work / "html", out_html, stale)
    print(f"[book] built in {time.monotonic() - t0:.1f} s: {_rel(out_html / 'index.html')}",
          flush=True)
    return 0


# -- one build at a time ------------------------------------------------------------------------
LOCK = BOOK / "generated" / ".make" / "book.lock"


def locked(cmd: list[str], lock: Path = LOCK) -> int:
    """Run ``cmd`` holding the checkout's build lock; refuse in one line if another holds it.

    The lock is an ``flock`` on ``lock``; ``cmd`` (make) and what it starts inherit it, so it is
    held until the last process of the build ends, and released by the system when they do,
    however they end (Ctrl-C, SIGTERM, SIGKILL).  A Ctrl-C reaches the whole foreground process
    group: this process waits for ``cmd`` to stop and exits with its status; a SIGTERM sent to
    this process alone is passed on to ``cmd``.
    """
    import fcntl
    import signal

    if not cmd:
        raise BadInput("locked: no command given (build_book.py locked -- make ...)")
    lock.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = os.pread(fd, 200, 0).decode("utf-8", "replace").strip() or "a process"
        os.close(fd)
        raise BadInput(f"another make book or make sweep is running in this checkout ({holder}); "
                       f"not started (wait for it to end; the lock is {_rel(lock)})") from None
    os.ftruncate(fd, 0)
    os.pwrite(fd, f"pid {os.getpid()}, started {time.strftime('%H:%M:%S')}".encode(), 0)
    os.set_inheritable(fd, True)
    child = subprocess.Popen(cmd, close_fds=False)      # make's jobserver and the lock pass on
    signal.signal(signal.SIGINT, lambda *_: None)       # the child got it too: wait for it
    signal.signal(signal.SIGTERM, lambda *_: child.send_signal(signal.SIGTERM))
    rc = child.wait()
    return 128 - rc if rc < 0 else rc


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="trackride book build steps (see module docstring)")
    sub = ap.add_subparsers(dest="cmd", required=True)
    lk = sub.add_parser("locked", help="run a command holding the checkout's build lock")
    lk.add_argument("--lock", default=str(LOCK), help="the lock file (default: %(default)s)")
    lk.add_argument("command", nargs=argparse.REMAINDER, help="-- make ...")
    for name in ("plan", "html"):
        sp = sub.add_parser(name)
        sp.add_argument("--src", default="book", help="book source folder (default: book)")
        sp.add_argument("--params", default="reference",
                        help="parameter file or shipped set name (default: reference)")
        if name == "plan":
            sp.add_argument("--priors", default="",
                            help="priors file or shipped name of the uncertainty page "
                                 "(default: chosen by the page from the parameter set)")
            sp.add_argument("--strict", action="store_true",
                            help="a notebook listed in config/speeds.toml but missing is an error")
            sp.add_argument("--config", default=str(CONFIG),
                            help="the run configuration (default: config/speeds.toml)")
        else:
            sp.add_argument("--diff", default="",
                            help="add a 'What changed' page: the figure data against this git "
                                 "revision's references or this folder (make book DIFF=...)")
    a = ap.parse_args(argv)
    try:
        if a.cmd == "locked":
            cmd = a.command[1:] if a.command[:1] == ["--"] else a.command
            return locked(cmd, Path(a.lock))
        src = Path(a.src)
        if a.cmd == "plan":
            return plan(src, a.params, a.strict, Path(a.config).resolve(), a.priors)
        return html(src, a.params, a.diff)
    except BadInput as exc:
        sys.stderr.write(f"build_book: error: {exc}\n")
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())

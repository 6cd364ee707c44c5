"""Faults of the machine around the model (issue 22): nothing lost, one line, exit status 2.

* outputs that cannot be written are refused before any work, and a write that fails midway
  leaves nothing half-written;
* an unreachable scheduler is reported within seconds; a worker killed during a sweep changes
  nothing; a cluster without workers fails in one line and writes nothing;
* a cell that hangs is reported like a cell that raises (notebook, speed, cell, the limit);
* the book's runs carry a manifest of their outputs, checked before the book is built.
"""
from __future__ import annotations

import errno
import os
import subprocess
import sys
from pathlib import Path

import pytest

from trackmodel import _tools
from trackmodel.cli import main

ROOT = Path(__file__).resolve().parent.parent
RUNNER = ROOT / "scripts" / "run_notebook.py"
BUILDER = ROOT / "scripts" / "build_book.py"


def cli(*args, timeout=120):
    p = subprocess.run([sys.executable, "-m", "trackmodel.cli", *args], capture_output=True,
                       text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def one_line(err: str) -> str:
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    return lines[0]


# -- 1. outputs ------------------------------------------------------------------------------
@pytest.fixture
def a_file(tmp_path):
    f = tmp_path / "FILE"
    f.write_text("not a folder\n")
    return f


@pytest.mark.parametrize("args", [
    ["run", "hill", "--speed", "10", "--out", "{f}/x"],
    ["run", "step", "--out", "{f}"],
    ["sweep", "hill", "--n", "3", "--out", "{f}/s.csv"],
    ["sweep", "hill", "--n", "3", "--out", "{f}/deeper/s.csv"],
    ["uncertainty", "hill", "--samples", "2", "--samples-out", "{f}/s.csv"],
])
def test_an_output_that_cannot_be_written_is_one_line_exit_2(a_file, args):
    rc, out, err = cli(*[x.format(f=a_file) for x in args])
    line = one_line(err)
    assert rc == 2 and "Traceback" not in err
    opt = next(x for x in args if x.startswith("--") and "out" in x)
    assert line.startswith(f"trackmodel: error: {opt}: cannot write "), line
    assert "is a file" in line
    assert a_file.read_text() == "not a folder\n"


def test_the_parent_is_a_file_in_the_issue_words(a_file):
    rc, _, err = cli("run", "hill", "--speed", "10", "--out", f"{a_file}/x")
    assert rc == 2
    assert one_line(err) == f"trackmodel: error: --out: cannot write {a_file}/x: its parent is a file"


def test_a_folder_where_the_csv_should_go_is_refused(tmp_path):
    rc, _, err = cli("sweep", "hill", "--n", "3", "--out", str(tmp_path))
    assert rc == 2 and "it is a folder, not a file" in one_line(err)


@pytest.mark.parametrize("args", [
    ["run", "hill", "--speed", "10", "--out", "{d}/o"],
    ["sweep", "hill", "--n", "3", "--out", "{d}/s.csv"],
    ["uncertainty", "hill", "--samples", "2", "--samples-out", "{d}/s.csv"],
])
def test_the_destination_is_checked_before_any_work(tmp_path, monkeypatch, capsys, args):
    """A folder the user may not write (os.access says no: the tests may run as root, who may
    write anywhere) is refused before the model runs: the work functions would raise."""
    locked = tmp_path / "locked"
    locked.mkdir()
    real = os.access
    monkeypatch.setattr(_tools.os, "access",
                        lambda p, mode, **kw: False if Path(p) == locked else real(p, mode, **kw))
    import trackmodel.pipeline as pipeline
    import trackmodel.sweep as sweep
    import trackmodel.uncertainty as uq

    def boom(*a, **k):
        raise AssertionError("the work started before the destination was checked")
    monkeypatch.setattr(pipeline, "run_case", boom)
    monkeypatch.setattr(sweep, "sweep", boom)
    monkeypatch.setattr(uq, "monte_carlo", boom)
    rc = main([x.format(d=locked) for x in args])
    err = capsys.readouterr().err
    assert rc == 2
    assert "cannot write" in one_line(err) and f"no permission to write {locked}" in err
    assert list(locked.iterdir()) == []


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write a read-only folder")
def test_a_read_only_folder_is_refused(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        rc, _, err = cli("sweep", "hill", "--n", "3", "--out", str(ro / "s.csv"))
    finally:
        ro.chmod(0o700)
    assert rc == 2 and "no permission" in one_line(err)


def test_a_write_that_fails_midway_is_one_line_and_leaves_nothing(tmp_path, monkeypatch, capsys):
    """The disk fills while the CSV is written: one line, exit 2, no file, no temporary file."""
    def full(src, dst):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(dst))
    monkeypatch.setattr(_tools.os, "replace", full)
    out = tmp_path / "s.csv"
    rc = main(["sweep", "hill", "--n", "2", "--speed-min", "10", "--speed-max", "20",
               "--out", str(out), "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2
    assert one_line(err) == f"trackmodel: error: {out}: {os.strerror(errno.ENOSPC)}"
    assert list(tmp_path.iterdir()) == []


def test_make_run_output_root_that_is_a_file_is_one_line_exit_2(a_file):
    p = subprocess.run([sys.executable, str(RUNNER), "hill", "--speed", "10", "--out-root",
                        str(a_file)], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    line = one_line(p.stderr)
    assert line.startswith("run_notebook: error: --out-root: cannot write ") and "is a file" in line
    assert "[run" not in p.stdout        # refused before the run started


def test_book_source_under_a_file_is_one_line_exit_2(a_file):
    p = subprocess.run([sys.executable, str(BUILDER), "plan", "--src", f"{a_file}/book"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    assert "--src: cannot write" in one_line(p.stderr) and "is a file" in p.stderr

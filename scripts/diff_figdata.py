#!/usr/bin/env python3
"""What a change did to the book's figure data: the largest change of every column.

    python scripts/diff_figdata.py [--ref REV|DIR] [--new DIR] [--out FILE.md]

Compares every figure-data file of ``--new`` (default ``book/generated``, the last ``make sweep``)
with the references: by default ``tests/reference/`` of the working tree; with ``--ref`` a git
revision (its committed ``tests/reference/``, the figure data of that revision's build) or a
folder (another build's ``generated/`` or a reference tree).  Prints, as Markdown for a pull
request, one row per changed column, sorted by size (beyond the regression's tolerances first):
the file, the column, the largest absolute and relative change and where it is
(``figdata.column_changes``; the tolerances are ``figdata.tolerances``, the test's own).
``--out`` also writes it to a file (the book's "What changed" page).

Bad input (a revision that does not exist or has no references, a folder without figure data):
one line naming it, exit status 2, nothing written.
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
import figdata  # noqa: E402

EXIT_BAD_INPUT = 2
REF_DIR = "tests/reference"


class BadInput(Exception):
    pass


def _git(*args: str, **kw) -> subprocess.CompletedProcess:
    return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, **kw)


def revision_references(rev: str, into: Path, label: str = "REF") -> Path:
    """Extract ``tests/reference/`` as committed at ``rev`` into ``into``; return its folder."""
    p = _git("rev-parse", "--verify", "--quiet", f"{rev}^{{commit}}", text=True)
    if p.returncode != 0 or not p.stdout.strip():
        raise BadInput(f"{label}={rev}: no such git revision")
    sha = p.stdout.strip()
    tree = _git("ls-tree", "-d", "--name-only", sha, REF_DIR, text=True)
    if not tree.stdout.strip():
        raise BadInput(f"{label}={rev}: revision {sha[:12]} has no build to compare with (no "
                       f"{REF_DIR}/)")
    archive = into / "ref.tar"
    with open(archive, "wb") as f:
        a = subprocess.run(["git", "archive", "--format=tar", sha, REF_DIR], cwd=ROOT,
                           stdout=f, stderr=subprocess.PIPE)
    if a.returncode != 0:
        raise BadInput(f"{label}={rev}: git archive failed: {a.stderr.decode().strip()[:200]}")
    with tarfile.open(archive) as t:
        t.extractall(into, filter="data")
    return into / REF_DIR


def resolve_ref(ref: str, tmp: Path, label: str = "REF") -> tuple[Path, str]:
    """The reference tree named by ``REF`` and how the report names it.

    ``""``: ``tests/reference/`` of the working tree; a folder: that folder (another build's
    ``generated/`` or a reference tree); anything else: a git revision, whose committed
    references are extracted into ``tmp``.  Raises :class:`BadInput` (one line).
    """
    if not ref:
        return figdata.REFERENCE, f"the references ({REF_DIR}/)"
    if Path(ref).is_dir():
        if not figdata.data_files(Path(ref)):
            raise BadInput(f"{label}={ref}: a folder without figure data")
        name = Path(ref).resolve().name
        return Path(ref), (f"the references ({REF_DIR}/)" if Path(ref).resolve() ==
                           figdata.REFERENCE else f"the figure data in {name}/")
    return revision_references(ref, tmp, label), f"the references of revision {ref}"


def summary(changes: list[dict], n_files: int, against: str) -> str:
    """One sentence: how many files and columns changed, how many beyond tolerance."""
    files = {c["file"] for c in changes}
    beyond = [c for c in changes if c["beyond"]]
    if not changes:
        return f"No figure data changed: {n_files} files compared with {against}."
    return (f"{len(changes)} column(s) of {len(files)} of {n_files} files differ from {against}; "
            f"{len(beyond)} beyond the regression's tolerances"
            + (" (the table lists them first)." if beyond else "."))


NOTE = ("Relative change: for a CSV column, the largest absolute change over the column's largest "
        "reference magnitude; for a metrics file, over each value. \"Beyond tolerance\": by the "
        "regression test's own rule and tolerances (scripts/figdata.py).")


def report(new: Path, ref: Path, against: str) -> str:
    """The Markdown report: a summary sentence, the table, and how to read it."""
    changes = figdata.tree_changes(new, ref)
    n_files = len({str(p) for p in figdata.data_files(new)})
    text = summary(changes, n_files, against) + "\n"
    if changes:
        text += "\n" + figdata.change_table(changes) + "\n\n" + NOTE + "\n"
    return text


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ref", default="", help="git revision or folder (default: tests/reference)")
    ap.add_argument("--new", default=str(figdata.GENERATED),
                    help="the build's figure data (default: book/generated)")
    ap.add_argument("--out", default="", help="also write the report to this Markdown file")
    ap.add_argument("--label", default="REF", help="the make variable named in an error")
    ap.add_argument("--check", action="store_true",
                    help="only check --ref (exit 2 if bad), e.g. before a long build")
    a = ap.parse_args(argv)
    try:
        new = Path(a.new)
        if not a.check and not figdata.data_files(new):
            raise BadInput(f"new={a.new}: no figure data (run make sweep first)")
        with tempfile.TemporaryDirectory() as tmp:
            ref, against = resolve_ref(a.ref, Path(tmp), a.label)
            if a.check:
                return 0
            text = report(new, ref, against)
    except BadInput as exc:
        sys.stderr.write(f"diff: error: {exc}\n")
        return EXIT_BAD_INPUT
    sys.stdout.write(text)
    if a.out:
        out = Path(a.out)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(text, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())

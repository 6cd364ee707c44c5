#!/usr/bin/env python3
"""The whole book as one PDF, offline: Sphinx's single-page build printed by Debian's Chromium.

    python scripts/make_pdf.py [--src book] [--out FILE.pdf] [--chromium /usr/bin/chromium]

Run by ``make pdf`` after ``make book`` (the same source tree, its executed notebooks and
environment): ``sphinx-build -b singlehtml`` writes every page into one HTML file (figures,
tables and MathJax served from the book's own ``_static``: nothing is fetched from the network),
and ``chromium --headless --print-to-pdf`` prints it after MathJax has typeset the equations.
Prints the PDF's path, its page count and its size; fails (exit 1) when the PDF does not open as
a PDF, has no pages or does not carry the book's title.

Bad input (no built book, no Chromium): one line naming it, exit status 2.
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import zlib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXIT_BAD_INPUT = 2
CHROMIUM = ("/usr/bin/chromium", "/usr/bin/chromium-browser")
MATHJAX_BUDGET_MS = 60000      # virtual time for the page's scripts (MathJax) before printing


class BadInput(Exception):
    pass


def page_count(pdf: bytes) -> int:
    """The number of pages of a PDF: its ``/Type /Page`` objects (not ``/Pages``), also inside
    compressed object streams."""
    def count(b: bytes) -> int:
        return len(re.findall(rb"/Type\s*/Page(?![a-zA-Z])", b))

    n = count(pdf)
    for m in re.finditer(rb"/Type\s*/ObjStm.*?stream\r?\n(.*?)endstream", pdf, re.S):
        try:
            n += count(zlib.decompress(m.group(1)))
        except zlib.error:
            continue
    return n


def _decode(raw: bytes) -> str:
    if raw.startswith(b"<"):
        data = bytes.fromhex(re.sub(rb"\s", b"", raw[1:-1]).decode())
    else:
        data = re.sub(rb"\\(.)", rb"\1", raw[1:-1])
    if data.startswith(b"\xfe\xff"):
        return data[2:].decode("utf-16-be", "replace")
    return data.decode("latin-1")


def pdf_titles(pdf: bytes) -> list[str]:
    """Every ``/Title`` string of a PDF, decoded, in file order: the document's title (its
    information dictionary) and the titles of the outline (the headings, with Chromium's
    ``--generate-pdf-document-outline``)."""
    return [_decode(m.group(1)) for m in
            re.finditer(rb"/Title\s*(\((?:\\.|[^\\)])*\)|<[0-9A-Fa-f\s]*>)", pdf)]


def images_and_math(pdf: bytes) -> tuple[int, bool]:
    """The number of image objects of a PDF, and whether it embeds a MathJax font (the
    equations were typeset before printing, not left as TeX source)."""
    return (len(re.findall(rb"/Subtype\s*/Image", pdf)),
            re.search(rb"/FontName\s*/[A-Z]{6}\+MathJax_", pdf) is not None)


def first_heading(src: Path) -> str:
    """The text of the book's first heading (the introduction's title)."""
    for line in (src / "intro.md").read_text(encoding="utf-8").splitlines():
        if line.startswith("# "):
            return line[2:].strip()
    return ""


def _chromium(arg: str) -> str:
    for c in ([arg] if arg else []) + list(CHROMIUM):
        if c and os.access(c, os.X_OK):
            return c
    raise BadInput(f"chromium: not found ({arg or ', '.join(CHROMIUM)}); install Debian's "
                   "chromium")


def singlehtml(src: Path) -> Path:
    """Build the book as one HTML page (``<src>/_build/singlehtml/<root page>.html``)."""
    if not (src / "conf.py").is_file() or not (src / "_build" / "html" / "index.html").is_file():
        raise BadInput(f"src={src}: no built book (run make book first)")
    out = src / "_build" / "singlehtml"
    sphinx = Path(sys.executable).with_name("sphinx-build")
    cmd = [str(sphinx) if sphinx.exists() else "sphinx-build", "-q", "-b", "singlehtml",
           "-d", str((src / "_build" / ".work" / ".doctrees").resolve()),
           str(src.resolve()), str(out.resolve())]
    p = subprocess.run(cmd, cwd=src.resolve(), capture_output=True, text=True)
    pages = sorted(out.glob("*.html"), key=lambda f: f.stat().st_size)
    if p.returncode != 0 or not pages:
        sys.stderr.write(p.stderr[-3000:])
        raise RuntimeError("sphinx-build -b singlehtml failed (see above)")
    return pages[-1]          # the root page holds the book (index.html only redirects to it)


def print_pdf(chromium: str, page: Path, pdf: Path) -> None:
    """Print one HTML page to PDF with headless Chromium (no network, no profile left behind)."""
    with tempfile.TemporaryDirectory(prefix="trackride-chromium-") as profile:
        cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-extensions",
               "--no-first-run", f"--user-data-dir={profile}", "--no-pdf-header-footer",
               "--generate-pdf-document-outline",
               "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=<-loopback>",
               f"--virtual-time-budget={MATHJAX_BUDGET_MS}", "--run-all-compositor-stages-before-draw",
               f"--print-to-pdf={pdf.resolve()}", page.resolve().as_uri()]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    if p.returncode != 0 or not pdf.is_file():
        raise RuntimeError(f"chromium failed ({p.returncode}): {p.stderr.strip()[-500:]}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--src", default="book", help="the built book's source folder")
    ap.add_argument("--out", default="", help="the PDF (default: <src>/_build/trackride.pdf)")
    ap.add_argument("--chromium", default=os.environ.get("TRACKRIDE_CHROMIUM", ""))
    a = ap.parse_args(argv)
    src = Path(a.src)
    try:
        chromium = _chromium(a.chromium)
        page = singlehtml(src)
    except BadInput as exc:
        sys.stderr.write(f"make_pdf: error: {exc}\n")
        return EXIT_BAD_INPUT
    out = Path(a.out) if a.out else src / "_build" / "trackride.pdf"
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".tmp.pdf")
    print_pdf(chromium, page, tmp)
    data = tmp.read_bytes()
    n, heading = page_count(data), first_heading(src)
    # Chromium's outline drops the space at a heading's line break: compare without spaces
    titles = {re.sub(r"\s+", "", t) for t in pdf_titles(data)}
    html = page.read_text(encoding="utf-8")
    n_img, typeset = images_and_math(data)
    problem = ("Chromium's output is not a PDF" if not data.startswith(b"%PDF-") else
               "the PDF has no pages" if n == 0 else
               f"the PDF's outline lacks the first heading {heading!r}"
               if re.sub(r"\s+", "", heading) not in titles else
               "the book has figures but the PDF no image" if "<img" in html and not n_img else
               "the equations were not typeset (no MathJax font in the PDF)"
               if 'class="math' in html and not typeset else "")
    if problem:
        tmp.unlink()
        sys.stderr.write(f"make_pdf: error: {problem}\n")
        return 1
    shutil.move(tmp, out)
    rel = out.resolve().relative_to(ROOT) if out.resolve().is_relative_to(ROOT) else out
    print(f"[pdf] {rel}: {n} pages, {len(data) / 1e6:.1f} MB; first heading {heading!r}, "
          f"{n_img} images, equations typeset")
    return 0


if __name__ == "__main__":
    sys.exit(main())

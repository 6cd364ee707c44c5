"""make pdf: the PDF checks (page count, titles of the outline) on PDFs of known content, a
real print by the system's Chromium of a two-page HTML file, and bad input."""
import subprocess
import sys
import zlib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import make_pdf  # noqa: E402


def test_page_count_counts_pages_not_the_page_tree():
    pdf = (b"%PDF-1.4\n1 0 obj <</Type /Pages /Kids [2 0 R 3 0 R] /Count 2>> endobj\n"
           b"2 0 obj <</Type /Page /Parent 1 0 R>> endobj\n"
           b"3 0 obj <</Type/Page/Parent 1 0 R>> endobj\n")
    assert make_pdf.page_count(pdf) == 2
    packed = zlib.compress(b"<</Type /Page>> <</Type /Page>> <</Type /Pages>>")
    pdf += b"4 0 obj <</Type /ObjStm /Length 9>> stream\n" + packed + b"endstream\n"
    assert make_pdf.page_count(pdf) == 4


def test_titles_are_decoded_literal_escaped_and_utf16():
    pdf = (b"<</Title (a \\(b\\) c)>> <</Title <FEFF00E9007400E9>>> "
           b"<</Title <48 69>>>")
    assert make_pdf.pdf_titles(pdf) == ["a (b) c", "\u00e9t\u00e9", "Hi"]


def test_first_heading_is_the_introductions_title():
    first = next(ln for ln in (ROOT / "book" / "intro.md").read_text().splitlines()
                 if ln.startswith("# "))
    assert make_pdf.first_heading(ROOT / "book") == first[2:]


def test_chromium_prints_two_pages_with_their_headings(tmp_path):
    try:
        chromium = make_pdf._chromium("")
    except make_pdf.BadInput:
        pytest.skip("no chromium on this machine")
    page = tmp_path / "p.html"
    page.write_text("<html><head><title>Doc title</title></head><body><h1>First heading</h1>"
                    "<div style='page-break-before: always'><h2>Second</h2></div></body></html>")
    pdf = tmp_path / "p.pdf"
    make_pdf.print_pdf(chromium, page, pdf)
    data = pdf.read_bytes()
    assert data.startswith(b"%PDF-") and make_pdf.page_count(data) == 2
    titles = make_pdf.pdf_titles(data)
    assert titles[0] == "Doc title" and {"First heading", "Second"} <= set(titles)


def test_no_built_book_is_one_line_exit_2(tmp_path):
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "make_pdf.py"), "--src",
                        str(tmp_path)], capture_output=True, text=True)
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1
    assert "no built book" in p.stderr or "chromium" in p.stderr
    assert not list(tmp_path.iterdir())


def test_images_and_typeset_math_are_recognised():
    pdf = (b"<</Type /XObject /Subtype /Image /Width 2>> <</Subtype/Image>> "
           b"<</Type /FontDescriptor /FontName /EAAAAA+MathJax_Math-Italic>>")
    assert make_pdf.images_and_math(pdf) == (2, True)
    assert make_pdf.images_and_math(b"<</FontName /AAAAAA+DejaVuSans>>") == (0, False)


def test_make_pdf_is_wired():
    text = (ROOT / "Makefile").read_text()
    assert "pdf: book\n\t@$(PY) scripts/make_pdf.py --src $(BOOK_SRC)" in text

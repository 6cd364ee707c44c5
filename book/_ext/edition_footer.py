"""Sphinx extension: the edition's version and git commit in the footer of every page.

Reads ``generated/_edition.json`` (written by ``scripts/build_book.py html`` through
``scripts/edition.py``: the package's version, the build's commit) and appends its ``footer``
line to the theme's ``extra_footer`` (``html.extra_footer`` of ``_config.yml``).  A build
without that file (a bare ``sphinx-build``) fails: a page without its version is not the edition.
"""
from __future__ import annotations

import html
import json
from pathlib import Path

from sphinx.errors import ExtensionError

RECORD = Path("generated") / "_edition.json"


def footer(existing: str, record: dict) -> str:
    """The theme's footer with the edition's line appended (HTML-escaped)."""
    line = f'<span class="edition-version">{html.escape(record["footer"])}</span>'
    return f"{existing} {line}".strip() if existing else line


def _config_inited(app, config) -> None:
    path = Path(app.srcdir) / RECORD
    if not path.is_file():
        raise ExtensionError(f"edition_footer: {RECORD} is missing (build with make book)")
    record = json.loads(path.read_text(encoding="utf-8"))
    options = dict(config.html_theme_options or {})
    options["extra_footer"] = footer(options.get("extra_footer", ""), record)
    config.html_theme_options = options


def setup(app):
    app.connect("config-inited", _config_inited)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}

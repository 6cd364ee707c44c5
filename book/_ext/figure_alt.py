"""Sphinx extension: every figure's image gets alt text, from its caption when the page gives none.

A figure written ``{glue:figure}`` with an ``:alt:`` option keeps it; one without gets the first
sentence of its caption (as plain text, math included as its source), so a screen reader or a
failed image load shows what the figure is, never the file name (issue 23, item 5).
"""
from __future__ import annotations

import re

from docutils import nodes

_SENTENCE = re.compile(r"^(.+?[.:;])(\s|$)")


def caption_alt(text: str, limit: int = 240) -> str:
    """The alt text of a figure from its caption: the first sentence, at most ``limit`` chars."""
    text = " ".join(text.split())
    m = _SENTENCE.match(text)
    first = (m.group(1) if m else text).rstrip(".:;")
    return first if len(first) <= limit else first[: limit - 1].rsplit(" ", 1)[0] + "…"


def _fill_alt(app, doctree, docname) -> None:
    for fig in doctree.findall(nodes.figure):
        caps = list(fig.findall(nodes.caption))
        if not caps:
            continue
        alt = caption_alt(caps[0].astext())
        for img in fig.findall(nodes.image):
            if not (img.get("alt") or "").strip() and alt:
                img["alt"] = alt


def setup(app):
    app.connect("doctree-resolved", _fill_alt)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

"""The built book, opened in a real browser (headless Chromium driven by ChromeDriver).

For every HTML page of the book, served from a local ``http.server`` on 127.0.0.1:

* the page loads without a console error (Chromium's browser log at level SEVERE: script
  errors, failed loads such as a missing image or style sheet);
* every image has loaded (``naturalWidth > 0``);
* the page requested nothing off this machine (the browser's resource timing entries);
* math is typeset by the book's own MathJax (pages holding math get ``mjx-container`` elements);
* every internal link resolves: the target file is served (HTTP 200) and, for a link with a
  ``#fragment``, the target page has an element with that id.

The book is the one ``make book`` built (``book/_build/html``; ``TRACKRIDE_BOOK_HTML`` overrides).
``make test`` builds it before running the tests. The test is skipped, with the reason, when the
book has not been built or when no Chromium/ChromeDriver is installed (``.ci/run`` installs
Debian's ``chromium`` and ``chromium-driver``); with ``TRACKRIDE_REQUIRE_BROWSER=1`` (set by
``.ci/run``) those skips become failures, so CI cannot pass without the check. No browser is ever
downloaded: only the system's ``/usr/bin/chromium`` and ``/usr/bin/chromedriver`` are used.

The WebDriver client is a few lines over ``urllib`` (W3C WebDriver over HTTP to ChromeDriver),
so the test needs no extra Python package.
"""
from __future__ import annotations

import functools
import http.server
import json
import os
import shutil
import socket
import subprocess
import tempfile
import threading
import time
import urllib.error
import urllib.parse
import urllib.request
from html.parser import HTMLParser
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow   # opens every page of the built book in a browser

ROOT = Path(__file__).resolve().parent.parent
BOOK = Path(os.environ.get("TRACKRIDE_BOOK_HTML", ROOT / "book" / "_build" / "html"))
CHROMIUM = [os.environ.get("TRACKRIDE_CHROMIUM", ""), "/usr/bin/chromium",
            "/usr/bin/chromium-browser"]
CHROMEDRIVER = [os.environ.get("TRACKRIDE_CHROMEDRIVER", ""), "/usr/bin/chromedriver"]
REQUIRE = os.environ.get("TRACKRIDE_REQUIRE_BROWSER", "") not in ("", "0", "false", "no")
CHROME_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--no-first-run",
                "--disable-quic", "--disable-extensions", "--window-size=1280,900"]


def _skip_or_fail(reason: str):
    if REQUIRE:
        pytest.fail(f"{reason} (TRACKRIDE_REQUIRE_BROWSER is set, so this is a failure)")
    pytest.skip(reason)


def _first_executable(candidates):
    for c in candidates:
        if c and Path(c).is_file() and os.access(c, os.X_OK):
            return c
    return None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# -- a minimal W3C WebDriver client -----------------------------------------------------------
class WebDriverError(RuntimeError):
    pass


class WebDriver:
    def __init__(self, port: int):
        self.base = f"http://127.0.0.1:{port}"
        self.session = None

    def _cmd(self, method: str, path: str, body=None, timeout: float = 60):
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(self.base + path, data=data, method=method,
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return json.loads(r.read() or b"{}").get("value")
        except urllib.error.HTTPError as exc:
            try:
                v = json.loads(exc.read()).get("value", {})
                msg = f"{v.get('error')}: {v.get('message', '')[:300]}"
            except Exception:
                msg = str(exc)
            raise WebDriverError(f"{method} {path}: {msg}") from None

    def wait_ready(self, timeout: float = 20):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                if (self._cmd("GET", "/status", timeout=2) or {}).get("ready"):
                    return
            except (OSError, WebDriverError):
                pass
            time.sleep(0.1)
        raise WebDriverError("chromedriver did not become ready")

    def start(self, binary: str, user_data_dir: str):
        caps = {"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": binary,
                                   "args": CHROME_FLAGS + [f"--user-data-dir={user_data_dir}"]},
            "goog:loggingPrefs": {"browser": "ALL"},
            "pageLoadStrategy": "normal",
            "timeouts": {"pageLoad": 30000, "script": 30000},
        }}}
        self.session = self._cmd("POST", "/session", caps)["sessionId"]

    def get(self, url: str):
        self._cmd("POST", f"/session/{self.session}/url", {"url": url})

    def js(self, script: str, *args):
        return self._cmd("POST", f"/session/{self.session}/execute/sync",
                         {"script": script, "args": list(args)})

    def js_async(self, script: str, *args):
        return self._cmd("POST", f"/session/{self.session}/execute/async",
                         {"script": script, "args": list(args)})

    def set_width(self, width: int, height: int = 900):
        self._cmd("POST", f"/session/{self.session}/window/rect",
                  {"width": int(width), "height": int(height)})

    def logs(self):
        return self._cmd("POST", f"/session/{self.session}/se/log", {"type": "browser"}) or []

    def quit(self):
        if self.session:
            try:
                self._cmd("DELETE", f"/session/{self.session}", timeout=10)
            except (OSError, WebDriverError):
                pass
            self.session = None


# -- fixtures -------------------------------------------------------------------------------
class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def book_server():
    if not (BOOK / "index.html").is_file():
        _skip_or_fail(f"the book is not built ({BOOK / 'index.html'} missing): run `make book`")
    port = _free_port()
    handler = functools.partial(_QuietHandler, directory=str(BOOK))
    srv = http.server.ThreadingHTTPServer(("127.0.0.1", port), handler)
    th = threading.Thread(target=srv.serve_forever, daemon=True)
    th.start()
    yield f"http://127.0.0.1:{port}"
    srv.shutdown()
    srv.server_close()


@pytest.fixture(scope="module")
def browser():
    chromium = _first_executable(CHROMIUM)
    driver = _first_executable(CHROMEDRIVER)
    if not chromium or not driver:
        _skip_or_fail("no browser: the browser test needs Chromium and ChromeDriver "
                      "(Debian: apt-get install chromium chromium-driver)")
    port = _free_port()
    profile = tempfile.mkdtemp(prefix="trackride-chromium-")
    proc = subprocess.Popen([driver, f"--port={port}", "--allowed-ips=127.0.0.1"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wd = WebDriver(port)
    try:
        wd.wait_ready()
        wd.start(chromium, profile)
        yield wd
    finally:
        wd.quit()
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
        shutil.rmtree(profile, ignore_errors=True)


# -- the page checks ------------------------------------------------------------------------
def book_pages() -> list[str]:
    if not BOOK.is_dir():
        return []
    return sorted(p.relative_to(BOOK).as_posix() for p in BOOK.rglob("*.html")
                  if "_static" not in p.parts and "_sources" not in p.parts)


class _Anchors(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids: set[str] = set()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        d = dict(attrs)
        for key in ("id", "name"):
            if d.get(key):
                self.ids.add(d[key])
        if tag == "a" and d.get("href"):
            self.links.append(d["href"])


@functools.lru_cache(maxsize=None)
def _parse(path: Path) -> _Anchors:
    p = _Anchors()
    p.feed(path.read_text(encoding="utf-8", errors="replace"))
    return p


WAIT_LOADED = """
const done = arguments[arguments.length - 1];
const imgs = Array.from(document.images);
const loads = imgs.map(i => i.complete ? Promise.resolve() :
    new Promise(r => { i.addEventListener('load', r); i.addEventListener('error', r); }));
const mj = (window.MathJax && MathJax.startup && MathJax.startup.promise) || Promise.resolve();
Promise.all([mj, ...loads]).then(() => done(true), () => done(false));
setTimeout(() => done(false), 20000);
"""

PAGE_STATE = """
return {
  images: Array.from(document.images).map(i => [i.getAttribute('src'), i.naturalWidth]),
  resources: performance.getEntriesByType('resource').map(e => e.name),
  hasMathSource: document.querySelectorAll('.math, div.math, span.math').length,
  mathTypeset: document.querySelectorAll('mjx-container').length,
  title: document.title,
};
"""


def test_book_has_pages():
    """The built book holds the pages the TOC promises (not just an index)."""
    if not (BOOK / "index.html").is_file():
        _skip_or_fail(f"the book is not built ({BOOK / 'index.html'} missing): run `make book`")
    pages = book_pages()
    assert "intro.html" in pages and "references.html" in pages, pages
    runs = [p for p in pages if p.startswith("generated/")]
    assert runs, "no executed notebook pages in the book"


def test_every_page_in_the_browser(book_server, browser):
    pages = book_pages()
    assert pages, f"no HTML pages under {BOOK}"
    problems: list[str] = []
    origin = book_server
    browser.logs()  # drop anything logged before the first page
    typeset_pages = 0
    for page in pages:
        url = f"{origin}/{page}"
        browser.get(url)
        ok = browser.js_async(WAIT_LOADED)
        state = browser.js(PAGE_STATE)
        if not ok:
            problems.append(f"{page}: images or MathJax did not finish loading within 20 s")
        for entry in browser.logs():
            if entry.get("level") == "SEVERE":
                problems.append(f"{page}: console error: {entry.get('message', '')[:300]}")
        for src, width in state["images"]:
            if not width:
                problems.append(f"{page}: image not loaded (naturalWidth 0): {src}")
        for res in state["resources"]:
            if not res.startswith(origin + "/") and not res.startswith(("data:", "blob:")):
                problems.append(f"{page}: requested a resource off this machine: {res}")
        if state["hasMathSource"]:
            if state["mathTypeset"] == 0:
                problems.append(f"{page}: has math but MathJax typeset none of it")
            typeset_pages += 1
    assert not problems, f"{len(problems)} problem(s) in the browser:\n" + "\n".join(problems[:60])
    assert typeset_pages > 0, "no page with math was found: the MathJax check checked nothing"


LAYOUT_STATE = """
const art = document.querySelector('article.bd-article') || document.querySelector('main');
const column = art ? art.clientWidth : document.documentElement.clientWidth;
const tables = Array.from(document.querySelectorAll('table')).map(t => [
  (t.querySelector('th, td') || {textContent: ''}).textContent.trim().slice(0, 40),
  t.scrollWidth]);
const imgs = Array.from(document.images).map(i => [i.getAttribute('src'),
                                                   (i.getAttribute('alt') || '').trim()]);
return {column: column, tables: tables, imgs: imgs};
"""


def test_tables_fit_and_figures_have_alt_text(book_server, browser):
    """At a 1,400 px window no table is wider than the text column (no sideways scrolling, nothing
    cut off), and every image has alt text in words (not empty, not a file name).  The widths
    are the browser's own layout of the built pages (issue 23, item 5)."""
    browser.set_width(1400)
    problems: list[str] = []
    n_tables = n_imgs = 0
    try:
        for page in book_pages():
            browser.get(f"{book_server}/{page}")
            st = browser.js(LAYOUT_STATE)
            for i, (first, width) in enumerate(st["tables"]):
                n_tables += 1
                if width > st["column"] + 1:
                    problems.append(f"{page}: table {i} ({first!r}...) is {width} px wide, the "
                                    f"text column {st['column']} px")
            for src, alt in st["imgs"]:
                if "_images/" not in (src or ""):
                    continue            # theme logos and icons
                n_imgs += 1
                words = alt.replace("_", " ").split()
                if len(words) < 3 or alt.lower().endswith((".png", ".svg", ".jpg")):
                    problems.append(f"{page}: figure {src} has alt text {alt!r}")
    finally:
        browser.set_width(1280)
    assert n_tables and n_imgs, "no table or figure was found: the check checked nothing"
    assert not problems, f"{len(problems)} layout problem(s):\n" + "\n".join(problems[:60])


def test_figures_are_opaque():
    """Every figure is an opaque PNG (a white card), so it stays legible in the theme's dark
    mode: a transparent figure would draw black axes on the dark background."""
    from PIL import Image

    imgs = sorted((BOOK / "_images").glob("*.png")) if BOOK.is_dir() else []
    if not imgs:
        _skip_or_fail(f"the book is not built (no figures under {BOOK / '_images'})")
    see_through = []
    for f in imgs:
        with Image.open(f) as im:
            rgba = im.convert("RGBA")
            w, h = rgba.size
            corners = [rgba.getpixel(xy)[3] for xy in ((0, 0), (w - 1, 0), (0, h - 1),
                                                       (w - 1, h - 1))]
        if min(corners) < 255:
            see_through.append(f.name)
    assert not see_through, f"transparent figures: {see_through[:10]}"


def test_internal_links_resolve(book_server):
    """Every internal link of every page points to a served file and, if any, an existing id."""
    pages = book_pages()
    assert pages
    bad: list[str] = []
    checked_files: dict[str, int] = {}
    n_links = 0
    for page in pages:
        src = BOOK / page
        for href in _parse(src).links:
            parts = urllib.parse.urlsplit(href)
            if parts.scheme or parts.netloc or href.startswith(("mailto:", "javascript:")):
                continue  # external: not checked (and not loaded by the page)
            n_links += 1
            target = src if not parts.path else (src.parent / urllib.parse.unquote(parts.path))
            target = Path(os.path.normpath(target))
            if target.is_dir():
                target = target / "index.html"
            try:
                rel = target.relative_to(BOOK).as_posix()
            except ValueError:
                bad.append(f"{page}: link {href!r} leaves the book")
                continue
            if rel not in checked_files:
                try:
                    with urllib.request.urlopen(f"{book_server}/{urllib.parse.quote(rel)}",
                                                timeout=10) as r:
                        checked_files[rel] = r.status
                except urllib.error.HTTPError as exc:
                    checked_files[rel] = exc.code
            if checked_files[rel] != 200:
                bad.append(f"{page}: link {href!r} -> {rel}: HTTP {checked_files[rel]}")
                continue
            frag = urllib.parse.unquote(parts.fragment)
            if frag and target.suffix == ".html" and frag not in _parse(target).ids:
                bad.append(f"{page}: link {href!r}: no element with id {frag!r} in {rel}")
    assert n_links > 0
    assert not bad, f"{len(bad)} broken internal link(s):\n" + "\n".join(bad[:60])


def test_figures_link_their_data():
    """Every figure of an executed notebook page has a download link to a CSV beside it."""
    if not (BOOK / "index.html").is_file():
        _skip_or_fail(f"the book is not built ({BOOK / 'index.html'} missing): run `make book`")
    missing = []
    for page in book_pages():
        if not page.startswith("generated/"):
            continue
        html = (BOOK / page).read_text(encoding="utf-8")
        for fig in html.split("<figure")[1:]:
            body = fig.split("</figure>")[0]
            if "<img" in body and ".csv" not in body:
                missing.append(f"{page}: a figure without a CSV link")
    assert not missing, "\n".join(missing)


def test_no_page_shows_warnings_or_machine_paths():
    """No rendered page shows a stderr stream (warnings belong to the build's terminal) or an
    absolute path of the machine that built it (the guide: nothing in a page belongs to another
    build)."""
    if not (BOOK / "index.html").is_file():
        _skip_or_fail(f"the book is not built ({BOOK / 'index.html'} missing): run `make book`")
    root = str(ROOT)
    bad = []
    for page in book_pages():
        html = (BOOK / page).read_text(encoding="utf-8")
        if 'class="output stderr' in html:
            bad.append(f"{page}: shows a stderr output (a warning or progress text)")
        if root in html:
            bad.append(f"{page}: shows the absolute path {root}")
    assert not bad, "\n".join(bad)


def test_caption_alt_is_the_captions_first_sentence():
    """Hand-worked cases of the alt text the book's extension derives from a caption."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("figure_alt", ROOT / "book/_ext/figure_alt.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert mod.caption_alt("Hull  acceleration on the hill. The dashed line is 3.2 g.") == \
        "Hull acceleration on the hill"
    assert mod.caption_alt("The six outputs: bounce and pitch") == "The six outputs"
    assert mod.caption_alt("No full stop at all") == "No full stop at all"
    long = "word " * 100
    out = mod.caption_alt(long, limit=40)
    assert len(out) <= 40 and out.endswith("…") and " " in out

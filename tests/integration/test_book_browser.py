"""The built book in a real browser, with no network: math, figures, stand-ins, no errors.

Serves ``book/_build/html`` on 127.0.0.1 and opens every page in headless Chromium: the
lectures and the reference pages (``reference/``, the API pages in ``reference/api/``).
Screenshots go to ``artifacts/book-*.png`` (git-ignored) for a person to look at.

One search box on every page of both books: sphinx-book-theme's, at the top of the primary
sidebar. pydata-sphinx-theme, which it builds on, added a second one to a header bar above
it on every page (``book/conf.py``, ``navbar_persistent``). A search box is a search field
(``search-button-field``, which opens the search dialog) or a search input outside that
dialog (the search page's own); the dialog (``#pst-search-dialog``) is not one, nor is the
icon the article's header shows instead of the sidebar's field on a narrow screen.
"""

from __future__ import annotations

from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import urlparse

import pytest

from .conftest import BOOK, ROOT, need, serve

STUDENT = ROOT / "book" / "_build" / "student" / "html"

PAGES = sorted(
    p.relative_to(BOOK).as_posix() for p in BOOK.rglob("*.html")
    if not p.relative_to(BOOK).parts[0].startswith("_")
    and p.stem not in ("genindex", "search"))


# The search controls a reader sees (outside the dialog they open).
VISIBLE_SEARCH = """() => [...document.querySelectorAll(
    '.search-button-field, .search-button, input[type=search]')]
  .filter(e => !e.closest('#pst-search-dialog'))
  .filter(e => { const r = e.getBoundingClientRect(), s = getComputedStyle(e);
                 return r.width > 0 && r.height > 0 && s.visibility !== 'hidden'; })
  .map(e => e.className || e.tagName)"""


def open_page(browser, url):
    """Open ``url``; return the page, its console errors and the hosts it asked for."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    errors, hosts = [], set()
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("request", lambda r: hosts.add(urlparse(r.url).hostname or r.url.split(":")[0]))
    page.on("response", lambda r: errors.append(f"HTTP {r.status}: {r.url}") if r.status >= 400
            else None)
    page.goto(url, wait_until="networkidle")
    return page, errors, hosts


@pytest.mark.parametrize("name", PAGES or ["index.html"])
def test_page_renders_offline(browser, book_url, artifacts, name):
    page, errors, hosts = open_page(browser, f"{book_url}/{name}")
    try:
        has_math = page.locator("div.math, span.math").count() > 0
        if has_math:
            page.wait_for_selector("mjx-container", state="attached", timeout=20_000)
            assert page.locator("mjx-container").count() >= page.locator(
                "div.math, span.math").count() * 0.9
            assert page.locator("mjx-merror").count() == 0, "MathJax could not parse a formula"
        broken = page.evaluate(
            "Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0))"
            ".map(i => i.src.slice(0, 80))"
        )
        assert not broken, f"images that did not load: {broken}"
        no_alt = page.evaluate(
            "Array.from(document.images).filter(i => !i.alt.trim()).map(i => i.src.slice(0, 80))")
        assert not no_alt, f"images without alternative text: {no_alt}"
        shown = page.evaluate(VISIBLE_SEARCH)
        assert len(shown) == 1, f"search controls on screen: {shown}"
        # For a reader to look over: a lecture whole, a reference page as it opens (a
        # whole-page picture of a long page takes 1-5 s; 38 reference pages, 1-2 minutes).
        shot = name[:-5].replace("/", "-")
        page.screenshot(path=str(artifacts / f"book-{shot}.png"),
                        full_page="/" not in name)
    finally:
        page.close()
    assert hosts <= {"127.0.0.1"}, f"requests left 127.0.0.1: {sorted(hosts)}"
    assert not errors, f"console errors: {errors}"


def test_free_vibration_page_has_figures_and_a_working_standin(browser, book_url, artifacts):
    page, errors, _ = open_page(browser, f"{book_url}/04_free_vibration.html")
    try:
        assert page.locator("img[src*='_images/']").count() >= 4, "figures are missing"
        anim = page.locator("div.animation").first
        anim.scroll_into_view_if_needed()
        frame = anim.locator("img").first
        first = frame.get_attribute("src")
        anim.locator("button[title='Next frame']").click()
        page.wait_for_timeout(300)
        assert frame.get_attribute("src") != first, "the stand-in's frames do not change"
        anim.locator("button[title='Last frame']").click()
        page.wait_for_timeout(300)
        anim.screenshot(path=str(artifacts / "book-standin-last-frame.png"))
        # A collapsed solution opens and its math is typeset.
        summary = page.locator("summary", has_text="Solution 4.2")
        details = page.locator("details", has=summary).first
        summary.click()
        assert details.locator("mjx-container").count() > 0, "math in a solution is not typeset"
    finally:
        page.close()
    assert not errors, f"console errors: {errors}"


# --- One search box per page ------------------------------------------------------------
VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source",
        "track", "wbr"}


class SearchBoxes(HTMLParser):
    """The search boxes of a page, outside the search dialog."""

    def __init__(self) -> None:
        super().__init__()
        self.boxes: list[str] = []
        self._open: list[str] = []  # the tags open around the current one
        self._dialog: int | None = None  # how many were open at the dialog, inside it

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        classes = (attrs.get("class") or "").split()
        if tag == "dialog" and attrs.get("id") == "pst-search-dialog":
            self._dialog = len(self._open)
        if self._dialog is None:
            if "search-button-field" in classes:
                self.boxes.append(f"{tag}.search-button-field")
            elif tag == "input" and attrs.get("type") == "search":
                self.boxes.append("input[type=search]")
        if tag not in VOID:
            self._open.append(tag)

    def handle_endtag(self, tag):
        if tag in VOID or tag not in self._open:
            return
        while self._open and self._open.pop() != tag:
            pass
        if self._dialog is not None and len(self._open) <= self._dialog:
            self._dialog = None


def search_boxes(path: Path) -> list[str]:
    parser = SearchBoxes()
    parser.feed(path.read_text(encoding="utf-8"))
    return parser.boxes


@pytest.fixture(scope="module", params=["instructor", "student"])
def either_book(request) -> Path:
    root = {"instructor": BOOK, "student": STUDENT}[request.param]
    need((root / "index.html").exists(), f"no {request.param}'s book at {root}")
    return root


def test_one_search_box_per_page(either_book):
    pages = sorted(p for p in either_book.rglob("*.html")
                   if not p.relative_to(either_book).parts[0].startswith("_"))  # _static
    assert len(pages) > 40, "the lectures and the reference pages"
    counts = {p.relative_to(either_book).as_posix(): search_boxes(p) for p in pages}
    wrong = {page: boxes for page, boxes in counts.items() if len(boxes) != 1}
    assert not wrong, f"{len(wrong)} of {len(pages)} pages: {dict(list(wrong.items())[:5])}"
    assert counts["search.html"] == ["input[type=search]"], "the search page's own field"
    for page in ("index.html", "04_free_vibration.html"):  # the dialog the box opens
        assert (either_book / page).read_text(encoding="utf-8").count(
            'id="pst-search-dialog"') == 1


@pytest.mark.parametrize("width", [900, 420])
def test_one_search_control_on_a_narrow_screen(browser, width, artifacts):
    """At a tablet's and a phone's width: the header's icon, the sidebar folded away."""
    need((BOOK / "index.html").exists(), f"no built book at {BOOK}: run `make book`")
    page = browser.new_page(viewport={"width": width, "height": 800})
    try:
        with serve(BOOK) as url:
            page.goto(f"{url}/reference/glossary.html", wait_until="load")
            shown = page.evaluate(VISIBLE_SEARCH)
            page.screenshot(path=str(artifacts / f"book-search-{width}px.png"))
        assert len(shown) == 1, f"search controls on screen at {width} px: {shown}"
    finally:
        page.close()

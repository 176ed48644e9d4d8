"""The exported HTML book in a real browser, opened from disk with the network off.

Every page: no console errors, no failed requests, every image loaded, the equations typeset,
and each pre-rendered scrubber showing a different frame when it is moved. Where a live view
runs (tests/test_live_html.py), its scrubbers are folded under it; the scrubber tests unfold
them first, as a reader does by clicking "Pre-rendered frames".
"""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser

import nbformat
import pytest
from armbook.export import book_notebooks, build_book, page_name
from browser import CHROMIUM_ARGS, require_browser

NOTEBOOK_OF = {page_name(p): p for p in book_notebooks()}
PAGES = list(NOTEBOOK_OF)


@pytest.fixture(scope="module")
def book(tmp_path_factory):
    out = tmp_path_factory.mktemp("book")
    build_book(out)
    return out


@pytest.fixture(scope="module")
def offline_context():
    executable = require_browser()
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        context = browser.new_context(offline=True)
        yield context
        browser.close()


def open_page(context, url):
    page = context.new_page()
    problems = []
    page.on("console", lambda m: problems.append(f"console {m.type}: {m.text}") if m.type == "error" else None)
    page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
    page.on("requestfailed", lambda r: problems.append(f"failed request: {r.url}"))
    page.goto(url)
    page.wait_for_load_state("load")
    if page.locator('script[src*="mathjax/MathJax.js"]').count():  # Sphinx loads MathJax where there is math
        page.wait_for_selector("body[data-mathjax-done]", timeout=60_000)
    page.wait_for_function("() => Array.from(document.querySelectorAll('.armbook-live'))"
                           ".every(r => r.dataset.state !== 'pending')", timeout=60_000)  # live views started
    return page, problems


def unfold_scrubbers(page) -> None:
    """Open the pre-rendered frames that a running live view has folded, as a reader would."""
    folded = page.locator("details.armbook-fallback:not([open]) > summary")
    for k in range(folded.count()):
        folded.first.click()


@pytest.mark.parametrize("name", PAGES)
def test_page_works_offline(book, offline_context, name):
    page, problems = open_page(offline_context, (book / name).as_uri())
    assert problems == []
    broken = page.evaluate("Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.alt || i.src.slice(0, 60))")
    assert broken == [], f"images that did not load: {broken}"
    has_math = any("$" in c.source for c in nbformat.read(NOTEBOOK_OF[name], as_version=4).cells if c.cell_type == "markdown")
    n_math_sources = page.evaluate("document.querySelectorAll('script[type^=\"math/tex\"]').length")
    n_typeset = page.evaluate("document.querySelectorAll('.MathJax, .MathJax_Display, .MathJax_SVG').length")
    assert n_typeset >= n_math_sources, f"{n_math_sources} formulas found but only {n_typeset} typeset"
    assert n_typeset > 0 or not has_math, "the notebook has $...$ math but nothing was typeset"
    errors = page.evaluate("document.querySelectorAll('.MathJax_Error, merror').length")
    assert errors == 0, "MathJax reported errors"
    page.close()


@pytest.mark.parametrize("name", PAGES)
def test_every_scrubber_changes_frame_when_moved(book, offline_context, name):
    page, problems = open_page(offline_context, (book / name).as_uri())
    unfold_scrubbers(page)
    scrubbers = page.locator(".armbook-scrubber")
    for k in range(scrubbers.count()):
        scrubber = scrubbers.nth(k)
        slider = scrubber.locator("input.armbook-range")
        last = int(slider.get_attribute("max"))
        assert last >= 1, "a scrubber needs at least two frames"
        srcs, labels = [], []
        for value in sorted({0, last // 2, last}):  # a full-turn sweep may end where it starts
            slider.evaluate("(el, v) => { el.value = v; el.dispatchEvent(new Event('input')); }", value)
            srcs.append(tuple(img.get_attribute("src") for img in scrubber.locator("img").all()))
            labels.append(scrubber.locator(".armbook-label").inner_text())
        assert len(set(srcs)) >= 2, f"scrubber {k} on {name} shows the same frame wherever it is moved"
        assert len(set(labels)) == len(labels), f"scrubber {k} on {name}: labels do not follow the slider"
    assert problems == []
    page.close()


def test_navigation_links_follow_reading_order(book):
    chapters = [n for n in PAGES if n != "index.html"]
    index = (book / "index.html").read_text()
    for name in chapters:
        assert f'href="{name}"' in index
    order = ["index.html", *chapters]
    for before, after in zip(order, order[1:]):
        assert re.search(rf'<link rel="next"[^>]*href="{after}"', (book / before).read_text()), f"{before} -> {after}"
        assert re.search(rf'<link rel="prev"[^>]*href="{before}"', (book / after).read_text()), f"{after} <- {before}"


def test_search_works_from_disk(book, offline_context):
    """Sphinx's full-text search, opened from file:// with the network off, finds the Jacobian chapter."""
    page, problems = open_page(offline_context, (book / "search.html").as_uri() + "?q=pseudo-inverse")
    page.wait_for_selector("#search-results li", timeout=30_000)
    hits = page.locator("#search-results li a").evaluate_all("links => links.map(a => a.getAttribute('href'))")
    assert any(h.startswith("07_singularities.html") for h in hits), hits
    assert problems == []
    page.close()


class _VisibleText(HTMLParser):
    """The text a person sees in an HTML fragment: tags dropped, entities decoded."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.parts: list[str] = []

    def handle_data(self, data: str) -> None:
        self.parts.append(data)


def visible_text(fragment: str) -> str:
    parser = _VisibleText()
    parser.feed(fragment)
    parser.close()
    return "".join(parser.parts)


def squash(text: str) -> str:
    """Text without any white space (a table's cells are tab-separated in innerText)."""
    return re.sub(r"[\s\u00a0]+", "", text)


def scrubber_payloads(page_html: str) -> list[dict]:
    """Each scrubber's frames, labels and captions, parsed in Python the way JSON.parse reads them."""
    return [json.loads(m) for m in
            re.findall(r"<script[^>]*class=\"armbook-data\"[^>]*>(.*?)</script>", page_html, re.S)]


@pytest.mark.parametrize("name", PAGES)
def test_every_scrubber_frame_shows_the_right_text(book, offline_context, name):
    """For every frame of every scrubber, what a person reads (label and readout) is that frame's
    text, not its HTML source, and the pictures are that frame's pictures."""
    payloads = scrubber_payloads((book / name).read_text(encoding="utf-8"))
    page, problems = open_page(offline_context, (book / name).as_uri())
    unfold_scrubbers(page)
    scrubbers = page.locator(".armbook-scrubber")
    assert scrubbers.count() == len(payloads)
    for k, payload in enumerate(payloads):
        shown = scrubbers.nth(k).evaluate("""root => {
            const range = root.querySelector("input.armbook-range"), out = [];
            for (let i = 0; i <= parseInt(range.max, 10); i++) {
                range.value = i; range.dispatchEvent(new Event("input"));
                out.push({label: root.querySelector(".armbook-label").innerText,
                          caption: root.querySelector(".armbook-caption").innerText,
                          srcs: Array.from(root.querySelectorAll("img.armbook-frame")).map(img => img.src)});
            }
            return out;
        }""")
        assert len(shown) == len(payload["frames"])
        for i, frame in enumerate(shown):
            where = f"{name}, scrubber {k}, frame {i}"
            assert frame["label"] == payload["labels"][i], where
            assert frame["srcs"] == payload["frames"][i], where
            if payload["captions"]:
                expected = visible_text(payload["captions"][i])
                assert squash(frame["caption"]) == squash(expected), f"{where}: the readout shows {frame['caption'][:120]!r}"
                assert not re.search(r"<[a-z/]|&[a-z]+;|&#", frame["caption"]), f"{where}: markup in the readout"
    assert problems == []
    page.close()


def printed_markdown_tables(notebook) -> int:
    """How many Markdown tables the notebook's cells printed (``Markdown(...)`` outputs)."""
    outputs = [o for c in nbformat.read(notebook, as_version=4).cells if c.cell_type == "code" for o in c.outputs]
    return sum(len(re.findall(r"^\|(?:\s*:?-+:?\s*\|)+\s*$", o.get("data", {}).get("text/markdown", ""), re.M))
               for o in outputs)


@pytest.mark.parametrize("name", PAGES)
def test_printed_markdown_reads_as_tables_not_as_markup(book, offline_context, name):
    """Tables a cell printed (the front page's learning map, chapter 11's glossary) are tables a
    person reads, with no pipes, dashes, tags or entities of the Markdown behind them."""
    page, problems = open_page(offline_context, (book / name).as_uri())
    text = page.evaluate("""() => {  // the prose and tables, without code (which may show <body> on purpose)
        const main = document.querySelector("main").cloneNode(true);
        main.querySelectorAll("pre, code, script, style, .MathJax, .MathJax_Display").forEach(el => el.remove());
        document.body.appendChild(main);
        const text = main.innerText;
        main.remove();
        return text;
    }""")
    assert not re.search(r"\|\s*[-—–]{1,3}\s*\|", text), f"{name}: raw Markdown table syntax is shown"
    assert not re.search(r"<br>|<[a-z]+>|&[a-z]+;|&#", text), f"{name}: markup shown as text"
    expected = printed_markdown_tables(NOTEBOOK_OF[name])
    assert page.locator("main table").count() >= expected, f"{name}: {expected} printed tables, fewer rendered"
    if name == "index.html":
        rows = page.locator("main table").first.locator("tbody tr").count()
        assert rows == len(PAGES) - 1, f"the learning map has {rows} rows for {len(PAGES) - 1} chapters"
    assert problems == []
    page.close()

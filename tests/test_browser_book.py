"""The exported HTML book in a real browser, opened from disk with the network off.

Every page, in English and in Chinese: no console errors, no failed requests, every image loaded,
the equations typeset, and each pre-rendered scrubber showing a different frame when it is moved.
Chinese pages also draw every character with a real glyph (no missing-glyph boxes), and the
language switch leads to the same chapter in the other language and back. Where a live view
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
NOTEBOOK_OF.update({f"zh/{page_name(p)}": p.parent / "zh" / p.name for p in book_notebooks()
                    if (p.parent / "zh" / p.name).is_file()})
PAGES = list(NOTEBOOK_OF)
ENGLISH_PAGES = [n for n in PAGES if not n.startswith("zh/")]
CHINESE_PAGES = [n for n in PAGES if n.startswith("zh/")]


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
    settle(page)
    return page, problems


def settle(page) -> None:
    """Wait until the page has loaded, typeset its math and started its live views."""
    page.wait_for_load_state("load")
    if page.locator('script[src*="mathjax/MathJax.js"]').count():  # Sphinx loads MathJax where there is math
        page.wait_for_selector("body[data-mathjax-done]", timeout=60_000)
    page.wait_for_function("() => Array.from(document.querySelectorAll('.armbook-live'))"
                           ".every(r => r.dataset.state !== 'pending')", timeout=60_000)  # live views started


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


@pytest.mark.parametrize("edition", ["", "zh/"])
def test_navigation_links_follow_reading_order(book, edition):
    folder = book / edition
    chapters = [n[len(edition):] for n in PAGES if n.startswith(edition) and n[len(edition):] != "index.html"
                and "/" not in n[len(edition):]]
    index = (folder / "index.html").read_text()
    for name in chapters:
        assert f'href="{name}"' in index
    order = ["index.html", *chapters]
    for before, after in zip(order, order[1:]):
        assert re.search(rf'<link rel="next"[^>]*href="{after}"', (folder / before).read_text()), f"{before} -> {after}"
        assert re.search(rf'<link rel="prev"[^>]*href="{before}"', (folder / after).read_text()), f"{after} <- {before}"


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
    if name in ("index.html", "zh/index.html"):
        rows = page.locator("main table").first.locator("tbody tr").count()
        assert rows == len(ENGLISH_PAGES) - 1, f"the learning map has {rows} rows for {len(ENGLISH_PAGES) - 1} chapters"
    assert problems == []
    page.close()


# --- the Chinese edition ----------------------------------------------------------------------------

#: Draws characters with the page's own font stack and compares each with the box a font draws for
#: a character it lacks (two unassigned code points, which must look alike: the detector's own check).
GLYPH_CHECK = """() => {
    const article = document.querySelector("article") || document.body;
    const chars = Array.from(new Set(article.innerText.match(/[\\u3400-\\u9fff\\u3000-\\u303f\\uff00-\\uffef]/g) || []));
    const family = getComputedStyle(article.querySelector("p") || article).fontFamily;
    const canvas = document.createElement("canvas");
    canvas.width = canvas.height = 48;
    const g = canvas.getContext("2d", {willReadFrequently: true});
    const draw = (ch) => {
        g.clearRect(0, 0, 48, 48);
        g.font = `36px ${family}`;
        g.fillText(ch, 4, 40);
        return g.getImageData(0, 0, 48, 48).data.join(",");
    };
    const box = draw("\\u{10FFFD}");
    return {family, count: chars.length, tofu: chars.filter((ch) => draw(ch) === box),
            detector: {same_box: draw("\\u{10FFFC}") === box, latin_differs: draw("A") !== box}};
}"""


@pytest.mark.parametrize("name", CHINESE_PAGES)
def test_chinese_pages_draw_every_character(book, offline_context, name):
    page, problems = open_page(offline_context, (book / name).as_uri())
    assert page.evaluate("document.documentElement.lang") == "zh-CN"
    found = page.evaluate(GLYPH_CHECK)
    assert found["detector"] == {"same_box": True, "latin_differs": True}, "the missing-glyph detector does not work here"
    assert found["family"].startswith('"Noto Sans CJK SC"'), f"the page's font stack is {found['family']}"
    assert found["count"] > 100, f"only {found['count']} distinct Chinese characters on {name}"
    assert found["tofu"] == [], f"{name} draws missing-glyph boxes for {''.join(found['tofu'][:40])}"
    assert problems == []
    page.close()


def test_the_language_switch_leads_to_the_same_chapter_both_ways(book, offline_context):
    for name in ENGLISH_PAGES:
        page, problems = open_page(offline_context, (book / name).as_uri())
        english_title = page.title()
        page.click("a.armbook-language-switch")
        settle(page)
        assert page.url == (book / "zh" / name).as_uri(), f"{name}: the switch led to {page.url}"
        assert page.evaluate("document.documentElement.lang") == "zh-CN"
        assert page.locator("a.armbook-language-switch").inner_text() == "English"
        assert page.title() != english_title
        page.click("a.armbook-language-switch")
        settle(page)
        assert page.url == (book / name).as_uri(), f"zh/{name}: the switch back led to {page.url}"
        assert page.locator("a.armbook-language-switch").inner_text() == "中文"
        assert problems == []
        page.close()


def test_chinese_search_finds_a_chapter_by_its_term(book, offline_context):
    """The Chinese edition's search (words cut by jieba, the term table as its dictionary) finds
    the Jacobian chapter for 雅可比矩阵 and the singularity chapter for 阻尼最小二乘."""
    for query, chapter in (("雅可比矩阵", "06_jacobian.html"), ("阻尼最小二乘", "07_singularities.html")):
        page, problems = open_page(offline_context, (book / "zh" / "search.html").as_uri() + f"?q={query}")
        page.wait_for_selector("#search-results li", timeout=30_000)
        hits = page.locator("#search-results li a").evaluate_all("links => links.map(a => a.getAttribute('href'))")
        assert any(h.startswith(chapter) for h in hits), (query, hits)
        assert problems == []
        page.close()

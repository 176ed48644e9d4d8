"""The HTML book: a page per notebook, an index, no error output, no dead widgets, every link and
anchor resolved, search and math from inside the book."""

import posixpath
import re
from html.parser import HTMLParser

import nbformat
import pytest
from armbook.export import (
    WIDGET_MIME,
    book_notebooks,
    build_book,
    external_resources,
    heading_anchor,
    page_name,
    rewrite_links,
    strip_live_widgets,
)


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    out = tmp_path_factory.mktemp("html")
    build_book(out)
    return out


def test_every_notebook_has_a_page_and_the_index_links_it(exported):
    index = (exported / "index.html").read_text()
    for nb in book_notebooks():
        page = exported / page_name(nb)
        assert page.exists() and page.stat().st_size > 1000
        if page.name != "index.html":
            assert f'href="{page.name}"' in index


@pytest.mark.parametrize("nb", book_notebooks(), ids=lambda p: p.name)
def test_pages_hold_no_errors_and_no_live_widgets(exported, nb):
    html = (exported / page_name(nb)).read_text()
    assert "Traceback (most recent call last)" not in html
    assert external_resources(html) == [], "a page must load nothing from the network"
    assert not re.search(r'href="(?!https?:|_sources/)[^"]*\.ipynb', html), "links between notebooks must point at the pages"
    assert "output stderr" not in html

    assert WIDGET_MIME not in html


def test_workspace_page_has_working_scrubbers(exported):
    html = (exported / "04_workspace.html").read_text()
    assert html.count('class="armbook-scrubber"') >= 3
    assert html.count('type="range"') >= 3


def test_strip_keeps_fallback_and_notes_missing_ones():
    nb = nbformat.v4.new_notebook()
    with_fallback = nbformat.v4.new_output("display_data", data={WIDGET_MIME: {"model_id": "a"}, "text/plain": "VBox()", "text/html": "<div>scrub</div>"})
    without = nbformat.v4.new_output("display_data", data={WIDGET_MIME: {"model_id": "b"}, "text/plain": "VBox()"})
    nb.cells.append(nbformat.v4.new_code_cell("demo", outputs=[with_fallback, without]))
    nb.metadata["widgets"] = {"state": {}}
    assert strip_live_widgets(nb) == 2
    first, second = nb.cells[0].outputs
    assert first.data == {"text/html": "<div>scrub</div>"}
    assert "JupyterLab" in second.data["text/html"] and WIDGET_MIME not in second.data
    assert "widgets" not in nb.metadata


def test_mathjax_is_shipped_with_the_book(exported):
    assert (exported / "_static" / "mathjax" / "MathJax.js").exists()
    html = (exported / "04_workspace.html").read_text()
    assert 'src="_static/mathjax/MathJax.js' in html


def test_search_and_the_sidebar_come_with_the_book(exported):
    index = (exported / "searchindex.js").read_text()
    assert "jacobian" in index.lower() and "06_jacobian" in index
    page = (exported / "06_jacobian.html").read_text()
    assert 'href="search.html"' in page and 'class="bd-sidebar-primary' in page
    assert 'href="_sources/06_jacobian.ipynb"' in page, "the download button offers the notebook"


class _Links(HTMLParser):
    """Every href and every id of a page."""

    def __init__(self) -> None:
        super().__init__()
        self.hrefs: list[str] = []
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if attrs.get("id"):
            self.ids.add(attrs["id"])
        if tag == "a" and attrs.get("href"):
            self.hrefs.append(attrs["href"])


def links_of(path):
    parser = _Links()
    parser.feed(path.read_text(encoding="utf-8"))
    return parser


def test_every_link_between_pages_and_every_anchor_resolves(exported):
    """In-page links (chapter 10's rows), links to other chapters and the language switches, in
    both editions, land on a page and an id that exist."""
    pages = {p.relative_to(exported).as_posix(): links_of(p) for p in sorted(exported.glob("*.html")) + sorted(exported.glob("zh/*.html"))}
    anchors, switches = {"": 0, "zh/": 0}, 0
    for name, links in pages.items():
        folder = posixpath.dirname(name)
        for href in links.hrefs:
            if re.match(r"(https?:|mailto:|javascript:)", href):
                continue
            target, _, anchor = href.partition("#")
            target = posixpath.normpath(posixpath.join(folder, target)) if target else name
            if re.match(r"(zh/)?(_static|_sources|_images)/", target):
                continue
            assert target in pages, f"{name}: link to a missing page {href!r}"
            switches += posixpath.dirname(target) != folder
            if anchor:
                anchors["zh/" if name.startswith("zh/") else ""] += 1
                assert anchor in pages[target].ids, f"{name}: link {href!r} points at no heading of {target}"
    assert anchors[""] > 20 and anchors["zh/"] == anchors[""], anchors
    assert switches >= 2 * 13, "every page of both editions links to the same page in the other"
    assert 'href="08_inverse_kinematics.html"' in (exported / "12_concept_map.html").read_text(), \
        "the glossary's chapter links (a Markdown output) lead to the pages"


def test_jupyterlab_anchors_become_myst_anchors():
    assert heading_anchor("Row-1:-no-convergence,-the-joints-jump") == "row-1-no-convergence-the-joints-jump"
    assert heading_anchor("Row-5:-a-stale-or-all-zero-Jacobian") == "row-5-a-stale-or-all-zero-jacobian"
    text = ("see [row 1](#Row-1:-no-convergence,-the-joints-jump), [chapter 10](10_troubleshooting.ipynb#Row-2:-x), "
            "[home](00_index.ipynb), [MuJoCo](https://mujoco.org/#Top) and ![a](pic.png)")
    assert rewrite_links(text) == (
        "see [row 1](#row-1-no-convergence-the-joints-jump), [chapter 10](10_troubleshooting.ipynb#row-2-x), "
        "[home](index.ipynb), [MuJoCo](https://mujoco.org/#Top) and ![a](pic.png)")


def test_external_resources_finds_network_loads():
    page = '<script src="https://cdn.example/x.js"></script><img src="//cdn.example/a.png"><a href="https://mujoco.org">ok</a>'
    assert external_resources(page) == ["https://cdn.example/x.js", "//cdn.example/a.png"]


def test_a_new_build_replaces_an_earlier_one(tmp_path):
    """A page left from an earlier build (a chapter since removed) does not survive the next build."""
    one = [p for p in book_notebooks() if p.name.startswith("04_")]
    out = tmp_path / "html"
    build_book(out, one)
    (out / "99_removed.html").write_text("an old page")
    build_book(out, one)
    assert (out / "04_workspace.html").is_file() and not (out / "99_removed.html").exists()


def test_export_writes_into_the_current_checkout_and_says_where(tmp_path, monkeypatch, capsys):
    """Run from another checkout (here: a folder with one notebook), the book goes to *its* build/html."""
    from armbook.export import main

    other = tmp_path / "second-checkout"
    (other / "notebooks").mkdir(parents=True)
    nb = nbformat.v4.new_notebook()
    nb.cells.append(nbformat.v4.new_markdown_cell("# A chapter of the other checkout"))
    nbformat.write(nb, other / "notebooks" / "01_only.ipynb")
    monkeypatch.chdir(other)
    assert main([]) == 0
    page = other / "build" / "html" / "01_only.html"
    assert page.is_file() and "A chapter of the other checkout" in page.read_text()
    assert str(other / "build" / "html") in capsys.readouterr().out
    custom = tmp_path / "elsewhere"
    assert main(["--out", str(custom)]) == 0
    assert (custom / "01_only.html").is_file()

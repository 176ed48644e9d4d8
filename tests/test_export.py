"""The HTML export: a page per notebook, an index, no error output, no dead widgets."""

import re

import nbformat
import pytest
from armbook.export import (
    WIDGET_MIME,
    book_notebooks,
    export_book,
    external_resources,
    page_name,
    strip_live_widgets,
)


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    out = tmp_path_factory.mktemp("html")
    export_book(out)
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
    assert not re.search(r'href="(?!https?:)[^"]*\.ipynb', html), "links between notebooks must point at the pages"
    assert 'data-mime-type="application/vnd.jupyter.stderr"' not in html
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
    assert (exported / "mathjax" / "MathJax.js").exists()
    html = (exported / "04_workspace.html").read_text()
    assert 'src="mathjax/MathJax.js' in html


def test_external_resources_finds_network_loads():
    page = '<script src="https://cdn.example/x.js"></script><img src="//cdn.example/a.png"><a href="https://mujoco.org">ok</a>'
    assert external_resources(page) == ["https://cdn.example/x.js", "//cdn.example/a.png"]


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

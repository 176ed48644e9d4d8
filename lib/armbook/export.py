"""Export the book to a self-contained static HTML site: it works from a USB stick, offline.

    python -m armbook.export [--out build/html] [notebook.ipynb ...]

Nothing is executed: the pages show the outputs committed with the notebooks.

* The front page (``00_index``) becomes ``index.html``; every chapter gets previous / contents
  / next links, in reading order (the order of the file names).
* Links between notebooks (``04_workspace.ipynb``) are rewritten to the exported pages.
* Math is typeset in the browser by a MathJax copied into the book (from the
  ``jupyter-server-mathjax`` package) with its own STIX-Web fonts.
  Nothing is fetched from the network: the require.js tag nbconvert adds is removed, and
  :func:`external_resources` lists anything a page would still load from outside.
* Live widget views are dropped, because without a kernel they would be dead boxes; a demo
  that recorded a kernel-free scrubber (:mod:`armbook.interactive`) keeps it as HTML, and a widget
  with no fallback is replaced by a note that says so.
"""

from __future__ import annotations

import argparse
import html
import re
import shutil
import sys
import time
from pathlib import Path

import nbformat
from nbconvert import HTMLExporter

REPO_ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS_DIR = REPO_ROOT / "notebooks"
WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
NO_FALLBACK_NOTE = "<p><em>[An interactive widget: open this notebook in JupyterLab to use it.]</em></p>"
FRONT_PAGE = "00_index"
MATHJAX_DIR = "mathjax"
MATHJAX_URL = f"{MATHJAX_DIR}/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe"
# The packaged MathJax carries the STIX-Web fonts only (not MathJax's TeX fonts): say so, so that
# it never asks for files it does not have; and its placeholder font "about:blank" is replaced,
# since browsers refuse it from file://.
MATHJAX_CONFIG = """<script type="text/x-mathjax-config">
MathJax.Hub.Config({ "HTML-CSS": { availableFonts: ["STIX-Web"], preferredFont: "STIX-Web", webFont: "STIX-Web",
                                   imageFont: null,
                                   styles: { "@font-face": { "font-family": "MathJax_Blank", src: "local('MathJax_Blank')" } } },
                     showMathMenu: false });
MathJax.Hub.Queue(function () { document.body.setAttribute("data-mathjax-done", "1"); });
</script>
"""
NAV_STYLE = ("display:flex;justify-content:space-between;max-width:1000px;margin:12px auto;padding:6px 12px;"
             "font-family:sans-serif;border:1px solid #ddd;border-radius:4px;background:#fafafa")


def book_root() -> Path:
    """The checkout to export: the current folder if it holds ``notebooks/``, else the one armbook
    is installed from (so a second checkout run with the first one's environment exports itself)."""
    here = Path.cwd()
    return here if (here / "notebooks").is_dir() else REPO_ROOT


def book_notebooks(folder: Path | None = None) -> list[Path]:
    """The book's notebooks in reading order (file names start with their chapter number)."""
    folder = book_root() / "notebooks" if folder is None else folder
    return sorted(p for p in folder.glob("*.ipynb") if not p.name.startswith("."))


def page_name(notebook: Path | str) -> str:
    """The exported file name of a notebook: ``index.html`` for the front page, else ``<stem>.html``."""
    stem = Path(notebook).stem
    return "index.html" if stem == FRONT_PAGE else f"{stem}.html"


def strip_live_widgets(nb: nbformat.NotebookNode) -> int:
    """Remove widget views from ``nb`` in place (keeping any HTML fallback); return how many."""
    removed = 0
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            if WIDGET_MIME in data:
                removed += 1
                del data[WIDGET_MIME]
                if "text/html" not in data:
                    data["text/html"] = NO_FALLBACK_NOTE
                data.pop("text/plain", None)  # "VBox(children=...)" says nothing to a reader
    nb.metadata.pop("widgets", None)
    return removed


def title_of(nb: nbformat.NotebookNode, fallback: str) -> str:
    """The first Markdown heading of the notebook, without the leading #s."""
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            for line in cell.source.splitlines():
                if line.startswith("#"):
                    return line.lstrip("#").strip()
    return fallback


def rewrite_notebook_links(body: str) -> str:
    """Point relative links to ``NN_name.ipynb`` (optionally with ``#anchor``) at the exported pages."""
    def fix(match: re.Match) -> str:
        target, anchor = match.group(2), match.group(3) or ""
        return f'{match.group(1)}"{page_name(target)}{anchor}"'

    return re.sub(r'(href=)"(?!https?:)([^"#]+?\.ipynb)(#[^"]*)?"', fix, body)


def external_resources(body: str) -> list[str]:
    """URLs that a page would *load* from the network (scripts, styles, images, frames)."""
    loads = re.findall(r'<(?:script|img|iframe|source|audio|video)[^>]*\ssrc="((?:https?:)?//[^"]+)"', body)
    loads += re.findall(r'<link[^>]*\shref="((?:https?:)?//[^"]+)"', body)
    loads += re.findall(r'@import\s+url\(["\']?((?:https?:)?//[^"\')]+)', body)
    return loads


def navigation(prev_page: tuple[str, str] | None, next_page: tuple[str, str] | None) -> str:
    """A bar with links to the previous chapter, the contents (front page) and the next chapter."""
    def link(entry, arrow_left: bool) -> str:
        if entry is None:
            return "<span></span>"
        name, title = entry
        text = f"&larr; {html.escape(title)}" if arrow_left else f"{html.escape(title)} &rarr;"
        rel = "prev" if arrow_left else "next"
        return f'<a class="armbook-{rel}" rel="{rel}" href="{name}">{text}</a>'

    return (f'<nav class="armbook-nav" style="{NAV_STYLE}">{link(prev_page, True)}'
            f'<a class="armbook-contents" href="index.html">Contents</a>{link(next_page, False)}</nav>')


def contents_list(entries: list[tuple[str, str]]) -> str:
    """The chapters in reading order, as an HTML list (added to the front page)."""
    items = "\n".join(f'<li><a href="{name}">{html.escape(title)}</a></li>' for name, title in entries)
    return (f'<div class="armbook-toc" style="max-width:1000px;margin:12px auto;font-family:sans-serif">'
            f'<h2>Contents</h2><ul style="list-style:none;padding-left:0">{items}</ul>'
            "<p>Every demo in this HTML book is pre-rendered: drag its slider to explore it; no Python is needed."
            " To change the code and see live results, open the notebooks in JupyterLab.</p></div>")


def render_page(nb: nbformat.NotebookNode, title: str, exporter: HTMLExporter) -> str:
    """One notebook as an HTML page with offline MathJax and no network loads."""
    body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": title}})
    body = body.replace(f'<script src="{exporter.require_js_url}"></script>', "")
    body = body.replace("<script src=\"" + MATHJAX_URL, MATHJAX_CONFIG + "<script src=\"" + MATHJAX_URL, 1)
    return rewrite_notebook_links(body)


def copy_mathjax(out_dir: Path) -> Path:
    """Copy MathJax's files from the installed jupyter-server-mathjax package into the book."""
    try:
        import jupyter_server_mathjax
    except ImportError as err:
        raise RuntimeError("the HTML export needs the package jupyter-server-mathjax (pip install -e '.[html]')") from err
    source = Path(jupyter_server_mathjax.__file__).parent / "static"
    target = out_dir / MATHJAX_DIR
    if target.exists():
        shutil.rmtree(target)
    shutil.copytree(source, target, ignore=shutil.ignore_patterns("*.md"))
    return target


def export_book(out_dir: Path, notebooks: list[Path] | None = None) -> list[Path]:
    """Export ``notebooks`` (default: the whole book) into ``out_dir``; return the pages written."""
    notebooks = sorted(notebooks) if notebooks else book_notebooks()
    if not notebooks:
        raise FileNotFoundError(f"no notebooks found in {book_root() / 'notebooks'}")
    out_dir.mkdir(parents=True, exist_ok=True)
    copy_mathjax(out_dir)
    exporter = HTMLExporter(template_name="lab", mathjax_url=MATHJAX_URL)
    loaded = []
    for path in notebooks:
        nb = nbformat.read(path, as_version=4)
        strip_live_widgets(nb)
        loaded.append((path, nb, title_of(nb, path.stem)))
    chapters = [(page_name(p), t) for p, _, t in loaded if p.stem != FRONT_PAGE]
    pages = []
    for k, (path, nb, title) in enumerate(loaded):
        body = render_page(nb, title, exporter)
        name = page_name(path)
        if path.stem == FRONT_PAGE:
            prev_page, next_page = None, (chapters[0] if chapters else None)
            extra = contents_list(chapters)
        else:
            i = chapters.index((name, title))
            prev_page = chapters[i - 1] if i > 0 else ("index.html", "Front page")
            next_page = chapters[i + 1] if i + 1 < len(chapters) else None
            extra = ""
        nav = navigation(prev_page, next_page)
        body = re.sub(r"(<body[^>]*>)", lambda m: m.group(1) + nav, body, count=1)
        body = body.replace("</body>", extra + nav + "</body>", 1)
        page = out_dir / name
        page.write_text(body, encoding="utf-8")
        pages.append(page)
    if not any(p.stem == FRONT_PAGE for p, _, _ in loaded):  # a partial export still gets a contents page
        index = out_dir / "index.html"
        index.write_text(f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>armbook</title></head>"
                         f"<body>{contents_list(chapters)}</body></html>", encoding="utf-8")
        pages.insert(0, index)
    return pages


def folder_size(folder: Path) -> int:
    """Total size in bytes of every file below ``folder``."""
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Export the armbook notebooks to a static, offline HTML book.")
    parser.add_argument("--out", type=Path, default=None,
                        help="output folder (default: build/html in the checkout being exported)")
    parser.add_argument("notebooks", nargs="*", type=Path, help="notebooks to export (default: all)")
    args = parser.parse_args(argv)
    args.out = (args.out or book_root() / "build" / "html").resolve()
    t0 = time.perf_counter()
    pages = export_book(args.out, args.notebooks)
    seconds = time.perf_counter() - t0
    print(f"exported {len(pages)} pages to {args.out} in {seconds:.1f} s; "
          f"{folder_size(args.out) / 1e6:.1f} MB in all ({folder_size(args.out / MATHJAX_DIR) / 1e6:.1f} MB of it MathJax)")
    print(f"open {args.out / 'index.html'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

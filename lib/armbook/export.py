"""Build the book as a static HTML site with Sphinx, MyST-NB and sphinx-book-theme, offline.

    python -m armbook.export [--out build/html] [notebook.ipynb ...]

Nothing is executed: the pages show the outputs committed with the notebooks. The stack gives
the sidebar, full-text search (which works from disk), per-page contents, previous/next links,
dark mode and a download button; this module only prepares the sources:

* the front page (``00_index``) becomes ``index.html`` and gets the book's table of contents
  (the chapters in reading order, the order of their file names);
* links between notebooks keep working: ``00_index.ipynb`` is renamed with the front page, and
  JupyterLab-style anchors (``#Row-1:-no-convergence,-the-joints-jump``) become the anchors that
  MyST gives the same heading (``#row-1-no-convergence-the-joints-jump``);
* live widget views are dropped, because without a kernel they would be dead boxes; a demo that
  recorded a kernel-free scrubber (:mod:`armbook.interactive`) keeps it as HTML, and a widget
  with no fallback is replaced by a note that says so;
* every demo that :mod:`armbook.live` knows runs live: real MuJoCo (WebAssembly) in the reader's
  browser, its spec derived here from the stored output and the demo call (no re-execution),
  with the scrubber kept, folded, as the fallback;
* math is typeset by a MathJax shipped inside the book (from the ``jupyter-server-mathjax``
  package, with its STIX-Web fonts), so no page loads anything from the network;
* the Chinese edition (``notebooks/zh``, see :mod:`armbook.translation`) is built the same way
  into ``zh/`` with Sphinx's Chinese search (words cut by jieba, with the glossary's terms as its
  dictionary) and a CJK font stack; every page that exists in both languages has a language
  switch at its top that leads to the same chapter in the other language.

Every Sphinx warning (a broken link, an unknown anchor) fails the build.
"""

from __future__ import annotations

import argparse
import io
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING

from armbook import live
from armbook.language import in_language, tr

if TYPE_CHECKING:
    import nbformat

REPO_ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS_DIR = REPO_ROOT / "notebooks"
WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
NO_FALLBACK_NOTE = "<p><em>[{note}]</em></p>"
FRONT_PAGE = "00_index"
STATIC = "_static"
#: The languages of the book, and where each one's pages go inside the book.
LANGUAGE_DIRS = {"en": "", "zh": "zh"}
#: What the language switch says, in the language it leads to.
LANGUAGE_NAMES = {"en": "English", "zh": "中文"}
#: The Chinese pages' fonts: Noto / Source Han Sans (Linux), PingFang (macOS), Microsoft YaHei
#: (Windows), then whatever sans-serif font the system has.
CJK_CSS = """:root {
  --pst-font-family-base: "Noto Sans CJK SC", "Source Han Sans SC", "PingFang SC", "Microsoft YaHei",
    "Hiragino Sans GB", "WenQuanYi Micro Hei", system-ui, sans-serif;
  --pst-font-family-heading: var(--pst-font-family-base);
}
body { font-family: var(--pst-font-family-base); }
"""
LANGUAGE_CSS = """p.armbook-language { text-align: right; margin: 0 0 0.5rem 0; font-size: 0.95rem; }
"""
MATHJAX_DIR = "mathjax"
#: Sets ``data-mathjax-done`` on the page's body once MathJax has typeset it (the browser tests wait for it).
MATHJAX_DONE_JS = """(function () {
  // MathJax loads asynchronously (and MyST-NB sets window.MathJax to a MathJax 3 config of its own):
  // wait for MathJax 2's Hub, then mark the page when it has typeset everything.
  const wait = setInterval(function () {
    if (window.MathJax && MathJax.Hub && MathJax.Hub.Register) {
      clearInterval(wait);
      MathJax.Hub.Register.StartupHook("End", function () { document.body.setAttribute("data-mathjax-done", "1"); });
    }
  }, 20);
})();
"""
#: MathJax 2 reads the math Sphinx writes (``\\(...\\)`` in ``class="math"``) and uses the STIX-Web
#: fonts the package ships (not its TeX fonts); the placeholder font "about:blank" is replaced,
#: since browsers refuse it from file://.
MATHJAX2_CONFIG = {
    "tex2jax": {"inlineMath": [["\\(", "\\)"]], "displayMath": [["\\[", "\\]"]], "processEscapes": True,
                "processClass": "math|output_area", "ignoreClass": "document"},
    "HTML-CSS": {"availableFonts": ["STIX-Web"], "preferredFont": "STIX-Web", "webFont": "STIX-Web", "imageFont": None,
                 "styles": {"@font-face": {"font-family": "MathJax_Blank", "src": "local('MathJax_Blank')"}}},
    "showMathMenu": False,
}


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
                    data["text/html"] = NO_FALLBACK_NOTE.format(
                        note=tr("An interactive widget: open this notebook in JupyterLab to use it."))
                data.pop("text/plain", None)  # "VBox(children=...)" says nothing to a reader
    nb.metadata.pop("widgets", None)
    return removed


def heading_anchor(jupyterlab_anchor: str) -> str:
    """The anchor MyST gives a heading, from the anchor JupyterLab gives it.

    JupyterLab keeps the heading's text with spaces turned into ``-``
    (``Row-1:-no-convergence,-the-joints-jump``); MyST lower-cases it, drops punctuation and
    joins the words with ``-`` (``row-1-no-convergence-the-joints-jump``).
    """
    words = re.sub(r"[^\w\- ]", "", jupyterlab_anchor.replace("-", " ")).split()
    return "-".join(words).lower()


def rewrite_links(markdown: str) -> str:
    """Markdown links for the book: the front page's new name, and MyST's heading anchors.

    ``(00_index.ipynb)`` becomes ``(index.ipynb)``; ``(10_troubleshooting.ipynb#Row-1:-...)`` and
    ``(#Row-1:-...)`` get the anchor :func:`heading_anchor` computes. Web links stay as they are.
    The same holds for Markdown that a cell printed (chapter 11's tables), which MyST-NB reads as
    MyST too (``nb_render_markdown_format``).
    """
    def fix(match: re.Match) -> str:
        target, anchor = match.group(1), match.group(2)
        if target == f"{FRONT_PAGE}.ipynb":
            target = "index.ipynb"
        return f"]({target}{'#' + heading_anchor(anchor) if anchor is not None else ''})"

    return re.sub(r"\]\((?!https?:|mailto:)([^()\s#]*?(?:\.ipynb)?)(?:#([^()\s]+))?\)", fix, markdown)


def toctree(chapters: list[str]) -> str:
    """The hidden table of contents that gives the book its sidebar and previous/next order."""
    return "```{toctree}\n:hidden:\n:maxdepth: 1\n\n" + "\n".join(chapters) + "\n```"


def language_switch(stem: str, language: str) -> str:
    """The switch at the top of a page: a link to the same chapter in the other language."""
    other = "zh" if language == "en" else "en"
    href = f"{LANGUAGE_DIRS[other]}/{page_name(stem)}" if other != "en" else f"../{page_name(stem)}"
    lang = "zh-CN" if other == "zh" else "en"
    return (f'<p class="armbook-language"><a class="armbook-language-switch" href="{href}" hreflang="{lang}" '
            f'lang="{lang}">{LANGUAGE_NAMES[other]}</a></p>')


def prepare_sources(notebooks: list[Path], src: Path, language: str = "en",
                    counterparts: frozenset[str] = frozenset()) -> list[str]:
    """Write the notebooks, ready for Sphinx, into ``src``; return the chapters' document names.

    ``counterparts`` names the notebooks (stems) that exist in the other language: their pages
    get the language switch (in a Chinese notebook it replaces the JupyterLab link to the English one).
    """
    import nbformat  # here, not at import time: the front page imports this module for book_notebooks

    from armbook.translation import SWITCH_CELL_ID

    chapters = [p.stem for p in notebooks if p.stem != FRONT_PAGE]
    front = None
    for path in notebooks:
        nb = nbformat.read(path, as_version=4)
        nb.cells = [c for c in nb.cells if c.get("id") != SWITCH_CELL_ID]
        strip_live_widgets(nb)
        live.attach_live(nb)
        for cell in nb.cells:
            if cell.cell_type == "markdown":
                cell.source = rewrite_links(cell.source)
            for out in cell.get("outputs", []):
                if "text/markdown" in out.get("data", {}):
                    out["data"]["text/markdown"] = rewrite_links(out["data"]["text/markdown"])
        if path.stem in counterparts:
            nb.cells.insert(0, nbformat.v4.new_markdown_cell(language_switch(path.stem, language)))
        if path.stem == FRONT_PAGE:
            front = nb
        else:
            nbformat.write(nb, src / path.name)
    if front is None:  # a partial export still gets a front page
        front = nbformat.v4.new_notebook()
        front.cells.append(nbformat.v4.new_markdown_cell(tr("# armbook\n\nThe chapters of this export.")))
    front.cells.append(nbformat.v4.new_markdown_cell(toctree(chapters)))
    nbformat.write(front, src / "index.ipynb")
    return chapters


def copy_mathjax(static: Path) -> Path:
    """Copy MathJax's files from the installed jupyter-server-mathjax package into ``static``."""
    try:
        import jupyter_server_mathjax
    except ImportError as err:
        raise RuntimeError("the HTML book needs the package jupyter-server-mathjax (pip install -e '.[html]')") from err
    target = static / MATHJAX_DIR
    shutil.copytree(Path(jupyter_server_mathjax.__file__).parent / "static", target,
                    ignore=shutil.ignore_patterns("*.md"), dirs_exist_ok=True)
    return target


def sphinx_config(language: str = "en", search_dictionary: Path | None = None, shared: str = "") -> dict:
    """The whole Sphinx configuration (there is no conf.py): MyST-NB without execution, the book theme.

    For Chinese: Sphinx's Chinese search, its words cut by jieba with ``search_dictionary`` (the
    glossary's terms, :func:`write_search_dictionary`) added to jieba's own, and the CJK fonts.
    ``shared`` is the way from this edition's ``_static`` to the one that holds MathJax and the
    live-view scripts (``"../../_static/"`` for the Chinese pages, which use the English edition's).
    """
    config = {
        "project": "armbook",
        "author": "the armbook authors",
        "root_doc": "index",
        "language": "en",
        "extensions": ["myst_nb"],
        "exclude_patterns": ["**.ipynb_checkpoints"],
        "nb_execution_mode": "off",
        "nb_output_stderr": "remove",
        "nb_render_markdown_format": "myst",  # Markdown that a cell prints (tables, links) is read as MyST, not bare CommonMark
        "myst_enable_extensions": ["dollarmath", "amsmath"],
        "myst_heading_anchors": 3,
        "html_theme": "sphinx_book_theme",
        "html_title": "armbook",
        "html_static_path": [STATIC],
        "html_js_files": [(shared + "armbook-mathjax-done.js", {"priority": 200}),
                          (shared + live.LOADER_JS, {"defer": "defer"})],
        "html_context": {"default_mode": "auto"},
        "html_theme_options": {"home_page_in_toc": True, "show_toc_level": 2, "use_download_button": True},
        "html_show_sphinx": False,
        "html_show_search_summary": False,  # summaries are fetched from the pages, which file:// forbids
        "mathjax_path": f"{shared}{MATHJAX_DIR}/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe",
        "mathjax2_config": MATHJAX2_CONFIG,
        "html_css_files": ["armbook-language.css"],
    }
    if language == "zh":
        config.update({
            "language": "zh_CN",
            "html_title": "armbook 中文版",
            "html_css_files": ["armbook-language.css", "armbook-cjk.css"],
            "html_search_language": "zh",
            "html_search_options": {"dict": str(search_dictionary)} if search_dictionary else {},
        })
    return config


def register_chinese_search() -> None:
    """Sphinx's Chinese search, with its page script fixed.

    Sphinx 9's ``SearchChinese`` stems Latin words with the English stemmer but names it after
    itself, so every Chinese page's ``language_data.js`` ends in ``window.Stemmer =
    ChineseStemmer`` (undefined: a page error, and no search). The subclass only gives the
    stemmer its real name; words are still cut by jieba.
    """
    import logging

    from sphinx import search
    from sphinx.search.zh import SearchChinese

    logging.getLogger("jieba").setLevel(logging.WARNING)  # its dictionary-loading chatter is not a reader's concern

    class SearchChineseFixed(SearchChinese):
        language_name = "English"  # the JS stemmer class it loads: english-stemmer.js defines EnglishStemmer

    search.languages["zh"] = SearchChineseFixed


def write_search_dictionary(path: Path) -> Path:
    """A jieba user dictionary of the term table's Chinese terms, so that search finds
    雅可比矩阵 or 阻尼最小二乘 as one word (a line per term: the word and a frequency)."""
    from armbook.glossary import term_table

    words = {w.replace(" ", "") for t in term_table() for w in (t.chinese, *t.accepted) if re.search(r"[\u4e00-\u9fff]", w)}
    words = {re.sub(r"[（(].*?[)）]", "", w) for w in words}
    path.write_text("".join(f"{w} 100000\n" for w in sorted(words) if w), encoding="utf-8")
    return path


def build_book(out_dir: Path, notebooks: list[Path] | None = None, quiet: bool = True,
               languages: tuple[str, ...] = ("en", "zh")) -> list[Path]:
    """Build ``notebooks`` (default: the whole book) into ``out_dir``, and their Chinese
    editions (``notebooks/zh/<same name>``, where they exist) into ``out_dir/zh``; return the pages.

    An earlier build in ``out_dir`` (Sphinx's ``.buildinfo`` is there) is replaced as a whole, so
    that no page of a removed chapter stays behind; any other folder is only added to.

    Raises RuntimeError listing the warnings when Sphinx warns (a broken link, a missing anchor).
    """
    notebooks = sorted(notebooks) if notebooks else book_notebooks()
    if not notebooks:
        raise FileNotFoundError(f"no notebooks found in {book_root() / 'notebooks'}")
    editions = {"en": notebooks,
                "zh": [p.parent / "zh" / p.name for p in notebooks if (p.parent / "zh" / p.name).is_file()]}
    pages = []
    for language in languages:
        if not editions[language]:
            continue
        other = "zh" if language == "en" else "en"
        counterparts = frozenset(p.stem for p in editions[other]) if other in languages else frozenset()
        target = out_dir / LANGUAGE_DIRS[language]  # "" for English: out_dir itself
        shared = "../../_static/" if language != "en" and editions["en"] and "en" in languages else ""
        with in_language(language):
            pages += _build_edition(target, editions[language], language, counterparts, quiet, shared)
    return pages


def _build_edition(out_dir: Path, notebooks: list[Path], language: str, counterparts: frozenset[str],
                   quiet: bool, shared: str) -> list[Path]:
    """One language's pages into ``out_dir`` (see :func:`build_book`)."""
    from sphinx.application import Sphinx
    from sphinx.util.console import nocolor
    from sphinx.util.docutils import docutils_namespace, patch_docutils

    with tempfile.TemporaryDirectory(prefix="armbook-book-") as tmp:
        src, html = Path(tmp) / "src", Path(tmp) / "html"
        (src / STATIC).mkdir(parents=True)
        chapters = prepare_sources(notebooks, src, language, counterparts)
        (src / STATIC / "armbook-language.css").write_text(LANGUAGE_CSS)
        (src / STATIC / "armbook-cjk.css").write_text(CJK_CSS)
        if not shared:  # MathJax and the live-view scripts, once per book
            copy_mathjax(src / STATIC)
            (src / STATIC / "armbook-mathjax-done.js").write_text(MATHJAX_DONE_JS)
            live.copy_live_static(src / STATIC)
        dictionary = None
        if language == "zh":
            dictionary = write_search_dictionary(Path(tmp) / "terms.txt")
            register_chinese_search()
        warnings = io.StringIO()
        nocolor()
        with patch_docutils(None), docutils_namespace():  # as sphinx-build does: one build's docutils state
            app = Sphinx(str(src), None, str(html), str(Path(tmp) / "doctrees"), "html",
                         confoverrides=sphinx_config(language, dictionary, shared), status=None if quiet else sys.stdout,
                         warning=warnings, freshenv=True)
            app.build()
        problems = [line for line in warnings.getvalue().splitlines() if "WARNING" in line or "ERROR" in line]
        if problems:
            raise RuntimeError(f"the book ({LANGUAGE_NAMES[language]}) has problems:\n" + "\n".join(problems))
        if (out_dir / ".buildinfo").is_file():  # an earlier build of the book: replace it, leave nothing stale
            shutil.rmtree(out_dir)
        shutil.copytree(html, out_dir, dirs_exist_ok=True)
    return [out_dir / "index.html"] + [out_dir / f"{c}.html" for c in chapters]


def external_resources(body: str) -> list[str]:
    """URLs that a page would *load* from the network (scripts, styles, images, frames)."""
    loads = re.findall(r'<(?:script|img|iframe|source|audio|video)[^>]*\ssrc="((?:https?:)?//[^"]+)"', body)
    loads += re.findall(r'<link[^>]*\shref="((?:https?:)?//[^"]+)"', body)
    loads += re.findall(r'@import\s+url\(["\']?((?:https?:)?//[^"\')]+)', body)
    return loads


def folder_size(folder: Path) -> int:
    """Total size in bytes of every file below ``folder``."""
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Build the armbook notebooks into a static, offline HTML book.")
    parser.add_argument("--out", type=Path, default=None,
                        help="output folder (default: build/html in the checkout being exported)")
    parser.add_argument("notebooks", nargs="*", type=Path, help="notebooks to build (default: all)")
    args = parser.parse_args(argv)
    args.out = (args.out or book_root() / "build" / "html").resolve()
    t0 = time.perf_counter()
    pages = build_book(args.out, args.notebooks)
    seconds = time.perf_counter() - t0
    mathjax = folder_size(args.out / STATIC / MATHJAX_DIR)
    print(f"built {len(pages)} pages into {args.out} in {seconds:.1f} s; "
          f"{folder_size(args.out) / 1e6:.1f} MB in all ({mathjax / 1e6:.1f} MB of it MathJax)")
    print(f"open {args.out / 'index.html'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

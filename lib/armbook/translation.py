"""The Chinese edition, kept in step with the English source (authors and translators only).

The work behind ``./book translate update`` and ``./book translate build`` (:mod:`armbook.translate`
is the command; :mod:`armbook.translation_checks` the checks).

One source, two languages. The English notebooks are the source of code, numbers and
structure. The Chinese text lives in gettext catalogs:

* ``notebooks/locale/zh_CN/LC_MESSAGES/NN_name.po``, one per chapter, a message per paragraph,
  heading, list item or table row of its Markdown (:mod:`armbook.markdown_messages`);
* ``lib/armbook/locale/zh_CN/LC_MESSAGES/<module>.po``, one per module of the book's code, a
  message per ``tr("...")`` or ``N_("...")`` (:mod:`armbook.language`).

``update`` merges what the English says now into them (Babel's merge: a new message arrives
empty, a changed one keeps its old translation marked *fuzzy* with the old English beside it, a
removed one becomes obsolete, ``#~``; ``--prune`` drops the obsolete ones). A translator then
edits the ``.po`` files (Poedit, Weblate or a text editor), clears the fuzzy flags, and runs
``build``: each Chinese notebook is the English one with its Markdown translated and a first
cell ``set_language("zh")``; code cells are identical; stored outputs are carried over from the
Chinese notebook already there where its code cell is unchanged, else from the English one, and
``./book execute notebooks/zh/NN_name.ipynb`` re-runs it so that its feedback is Chinese.
``check`` (and the tests) fail on an untranslated, fuzzy or obsolete message, a translation whose
placeholders differ from the English, a term the term table forbids, or a Chinese notebook that
``build`` would change.
"""

from __future__ import annotations

import ast
import copy
import io
import json
import re
from pathlib import Path

from armbook.language import LOCALE_DIR as CODE_LOCALE_DIR
from armbook.language import read_po
from armbook.markdown_messages import markdown_messages, translate_markdown

REPO_ROOT = Path(__file__).resolve().parents[2]
PACKAGE_DIR = Path(__file__).resolve().parent
NOTEBOOKS_DIR = REPO_ROOT / "notebooks"
ZH_DIR = NOTEBOOKS_DIR / "zh"
NOTEBOOK_LOCALE_DIR = NOTEBOOKS_DIR / "locale" / "zh_CN" / "LC_MESSAGES"
#: The first cell of every Chinese notebook.
LANGUAGE_CELL = 'from armbook.language import set_language\n\nset_language("zh")'
LANGUAGE_CELL_ID = "set-language-zh"
#: The first cell of every Chinese notebook: a link to the same chapter in English (JupyterLab
#: opens it; the HTML book puts its own language switch here).
SWITCH_CELL_ID = "language-switch-zh"


def english_notebooks() -> list[Path]:
    """The English notebooks, in reading order."""
    return sorted(p for p in NOTEBOOKS_DIR.glob("[0-9][0-9]_*.ipynb"))


def chinese_path(english: Path) -> Path:
    """Where the Chinese notebook of ``english`` lives: ``notebooks/zh/<same name>``."""
    return ZH_DIR / english.name


def select_notebooks(paths: list[Path], chapters: list[str]) -> list[Path]:
    """``paths`` whose name starts with one of ``chapters`` (two-digit numbers); all if none given."""
    return [p for p in paths if not chapters or p.name[:2] in chapters or p.stem in chapters]


# --- the notebooks' messages ----------------------------------------------------------------------


def notebook_messages(path: Path) -> list[tuple[str, int]]:
    """Every Markdown message of the notebook at ``path``, with the number of its cell (from 1)."""
    nb = json.loads(path.read_text(encoding="utf-8"))
    found = []
    for index, cell in enumerate(nb["cells"]):
        if cell["cell_type"] == "markdown":
            found += [(m, index + 1) for m in markdown_messages("".join(cell["source"]))]
    return found


def notebook_catalog_path(english: Path) -> Path:
    return NOTEBOOK_LOCALE_DIR / f"{english.stem}.po"


# --- the code's messages --------------------------------------------------------------------------


def _string_value(node: ast.AST) -> str | None:
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    return None


def code_messages(path: Path) -> list[tuple[str, int]]:
    """Every ``tr("...")`` and ``N_("...")`` message in the module at ``path``, with its line.

    A call whose message is not a string literal (``tr(label)``) translates a message marked
    elsewhere and is not listed; an f-string there is an error, since its text is never the same.
    """
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("tr", "N_") \
                and node.args:
            if isinstance(node.args[0], ast.JoinedStr):
                raise ValueError(f"{path.name}:{node.lineno}: {node.func.id}() of an f-string cannot be "
                                 "translated; use placeholders: tr('r = {r:.3f} m', r=r)")
            text = _string_value(node.args[0])
            if text:
                found.append((text, node.lineno))
    return sorted(found, key=lambda item: item[1])


def code_modules() -> dict[str, Path]:
    """The book's modules that have messages, by catalog name (``exercises.ch04_workspace``)."""
    modules = {}
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        if path.name == "language.py":
            continue
        if re.search(r"\b(tr|N_)\(", path.read_text(encoding="utf-8")) and code_messages(path):
            parts = path.relative_to(PACKAGE_DIR).with_suffix("").parts
            name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            modules[name] = path
    return modules


def selected_modules(chapters: list[str]) -> dict[str, Path]:
    """:func:`code_modules` of ``chapters``: two-digit numbers pick ``exercises.chNN_*`` and
    ``studies.chNN_*``; other words name modules (``workspace``, ``demos.workspace``); all if none."""
    return {module: path for module, path in code_modules().items()
            if not chapters or module in chapters or any(f".ch{c}_" in module for c in chapters)}


def code_catalog_path(module: str) -> Path:
    return CODE_LOCALE_DIR / f"{module}.po"


# --- catalogs -------------------------------------------------------------------------------------


def _template(messages: list[tuple[str, int]], source: str, what: str):
    from babel.messages.catalog import Catalog

    template = Catalog(project="armbook", header_comment=f"# Chinese messages of {source}.\n# {what}",
                       fuzzy=False)
    for text, where in messages:
        template.add(text, locations=[(source, where)])
    return template


def _read_catalog(path: Path):
    from babel.messages.catalog import Catalog
    from babel.messages.pofile import read_po as babel_read_po

    if not path.exists():
        return Catalog(locale="zh_CN", project="armbook", version="1", fuzzy=False,
                       last_translator="the armbook translators", language_team="armbook <zh_CN>")
    with path.open("rb") as f:
        return babel_read_po(f, locale="zh_CN")


def _write_catalog(path: Path, catalog, prune: bool) -> bool:
    """Write ``catalog`` to ``path``; return whether the file changed."""
    from babel.messages.pofile import write_po

    buffer = io.BytesIO()
    write_po(buffer, catalog, width=0, omit_header=False, ignore_obsolete=prune, include_previous=True,
             sort_output=False)
    # the header's dates change on every run; keep the old file's so that a no-op update is a no-op
    text = re.sub(r'"(POT-Creation-Date|PO-Revision-Date): [^"]*\\n"\n', "", buffer.getvalue().decode("utf-8"))
    if path.exists() and path.read_text(encoding="utf-8") == text:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return True


def update_catalog(path: Path, messages: list[tuple[str, int]], source: str, what: str, prune: bool = False) -> str:
    """Merge ``messages`` into the catalog at ``path``; return a one-line summary of the catalog."""
    template = _template(messages, source, what)
    catalog = _read_catalog(path)
    catalog.update(template, no_fuzzy_matching=False, update_header_comment=True)
    changed = _write_catalog(path, catalog, prune)
    entries = read_po(path.read_text(encoding="utf-8"))
    live = [e for e in entries if not e.obsolete]
    missing = sum(not e.msgstr for e in live)
    fuzzy = sum(e.fuzzy for e in live)
    obsolete = 0 if prune else sum(e.obsolete for e in entries)
    return (f"{path.relative_to(REPO_ROOT)}: {len(live)} messages, {missing} untranslated, {fuzzy} fuzzy, "
            f"{obsolete} obsolete{'' if changed else ' (unchanged)'}")


def update(chapters: list[str], prune: bool = False, code: bool = True) -> list[str]:
    """``./book translate update``: merge the English messages into every catalog (or the chapters')."""
    report = []
    for english in select_notebooks(english_notebooks(), chapters):
        report.append(update_catalog(notebook_catalog_path(english), notebook_messages(english),
                                     f"notebooks/{english.name}", "One message per paragraph, heading, list item "
                                     "or table row; generated by ./book translate update.", prune))
    if code:
        for module, path in selected_modules(chapters).items():
            report.append(update_catalog(code_catalog_path(module), code_messages(path),
                                         f"lib/armbook/{path.relative_to(PACKAGE_DIR).as_posix()}",
                                         "The messages of tr() and N_(); generated by ./book translate update.",
                                         prune))
    return report


def translations(path: Path) -> dict[str, str]:
    """The usable translations of a catalog: translated, not fuzzy, not obsolete."""
    if not path.exists():
        return {}
    return {e.msgid: e.msgstr for e in read_po(path.read_text(encoding="utf-8"))
            if e.msgstr and not e.fuzzy and not e.obsolete}


# --- the Chinese notebooks ------------------------------------------------------------------------


def _anchor(heading: str) -> str:
    """JupyterLab's anchor for a heading: its text with spaces turned into ``-``."""
    return heading.strip().replace(" ", "-")


def _heading_anchors(english: Path, table: dict[str, str]) -> dict[str, str]:
    """English heading anchor -> Chinese heading anchor, for the headings of ``english``."""
    nb = json.loads(english.read_text(encoding="utf-8"))
    anchors = {}
    for cell in nb["cells"]:
        if cell["cell_type"] == "markdown":
            for line in "".join(cell["source"]).split("\n"):
                m = re.match(r"^#{1,6}\s+(.*)$", line)
                if m and m.group(1).strip() in table:
                    anchors[_anchor(m.group(1))] = _anchor(table[m.group(1).strip()])
    return anchors


def _rewrite_anchors(markdown: str, own: dict[str, str], others: dict[str, dict[str, str]]) -> str:
    """Links to English headings (``#Row-1:-...``, ``10_troubleshooting.ipynb#Row-1:-...``) now
    point at the same headings in Chinese."""
    def fix(match: re.Match) -> str:
        target, anchor = match.group(1), match.group(2)
        table = own if not target else others.get(Path(target).stem, {})
        return f"]({target}#{table.get(anchor, anchor)})"

    return re.sub(r"\]\((?!https?:)([^()\s#]*)#([^()\s]+)\)", fix, markdown)


def chinese_notebook(english: Path, existing: dict | None = None) -> dict:
    """The Chinese notebook of ``english``: Markdown translated (English where a message has no
    usable translation yet), code cells identical, the language cell first, outputs carried over."""
    import nbformat

    nb = nbformat.read(english, as_version=4)
    table = translations(notebook_catalog_path(english))
    others = {p.stem: _heading_anchors(p, translations(notebook_catalog_path(p))) for p in english_notebooks()}
    old_outputs = {}
    if existing is not None:
        for cell in existing["cells"]:
            if cell["cell_type"] == "code":
                old_outputs[cell.get("id")] = cell
    zh = copy.deepcopy(nb)
    cells = []
    for cell in zh["cells"]:
        if cell["cell_type"] == "markdown":
            text = translate_markdown("".join(cell["source"]), lambda m: table.get(m, m))
            cell["source"] = _rewrite_anchors(text, others[english.stem], others)
        elif cell["cell_type"] == "code" and cell.get("id") in old_outputs and \
                old_outputs[cell.get("id")]["source"] == cell["source"]:  # unchanged code: keep its Chinese outputs
            old = old_outputs[cell.get("id")]
            for key in ("outputs", "execution_count", "metadata"):
                cell[key] = copy.deepcopy(old.get(key, cell.get(key)))
        cells.append(cell)
    first_code = next((i for i, c in enumerate(cells) if c["cell_type"] == "code"), len(cells))
    language_cell = {"cell_type": "code", "execution_count": None, "id": LANGUAGE_CELL_ID, "metadata": {},
                     "outputs": [], "source": LANGUAGE_CELL}
    if existing is not None:
        for cell in existing["cells"]:
            if cell.get("id") == LANGUAGE_CELL_ID:
                for key in ("outputs", "execution_count", "metadata"):
                    language_cell[key] = copy.deepcopy(cell.get(key, language_cell[key]))
    cells.insert(first_code, language_cell)
    switch = {"cell_type": "markdown", "id": SWITCH_CELL_ID, "metadata": {},
              "source": f"[English](../{english.name}) · **中文**"}
    zh["cells"] = [switch] + cells
    zh["metadata"]["language_info"] = nb["metadata"].get("language_info", {})
    return zh


def normalised(nb: dict) -> str:
    """A notebook as the text nbformat writes (the form two notebooks are compared in)."""
    import nbformat

    return nbformat.writes(nbformat.from_dict(nb))


def build(chapters: list[str]) -> list[str]:
    """``./book translate build``: write the Chinese notebooks and their py:percent twins."""
    import jupytext
    import nbformat

    report = []
    for english in select_notebooks(english_notebooks(), chapters):
        target = chinese_path(english)
        existing = nbformat.read(target, as_version=4) if target.exists() else None
        zh = nbformat.from_dict(chinese_notebook(english, existing))
        text = nbformat.writes(zh)
        changed = not target.exists() or target.read_text(encoding="utf-8") != text + "\n"
        target.parent.mkdir(parents=True, exist_ok=True)
        if changed:
            target.write_text(text + "\n", encoding="utf-8")
        jupytext.write(zh, target.with_suffix(".py"), fmt="py:percent")
        stale = sum(1 for c in zh.cells if c.cell_type == "code" and c.get("execution_count") is None)
        report.append(f"{target.relative_to(REPO_ROOT)}: {'written' if changed else 'unchanged'}"
                      + (f", {stale} code cells without outputs: run ./book execute {target.relative_to(REPO_ROOT)}"
                         if stale else ""))
    return report

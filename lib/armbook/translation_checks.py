"""The checks that keep the Chinese edition complete, in step and consistent (``./book translate check``).

:func:`check` lists every problem: a catalog message that is missing, untranslated, fuzzy
(its English changed) or obsolete; a code message whose translation has other placeholders
than the English; the same code message translated two ways; a term that breaks the glossary's
term table (:func:`armbook.glossary.term_table`); a Chinese notebook that ``./book translate
build`` would change. The tests run it on the whole book.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from armbook.language import read_po
from armbook.translation import (
    REPO_ROOT,
    select_notebooks,
    chinese_notebook,
    chinese_path,
    code_catalog_path,
    code_messages,
    english_notebooks,
    normalised,
    notebook_catalog_path,
    notebook_messages,
    selected_modules,
    translations,
)

_PLACEHOLDER = re.compile(r"(?<!\{)\{([^{}]*)\}(?!\})")


@dataclass(frozen=True)
class Problem:
    """Something ``check`` found: where, and what."""

    where: str
    what: str

    def __str__(self) -> str:
        return f"{self.where}: {self.what}"


def placeholders(message: str) -> list[str]:
    """The placeholders of a message, sorted: ``{name:format}`` for :func:`~armbook.language.tr`,
    and ``{{name}}``, which ``tr`` leaves as ``{name}`` for the page script (armbook.live) to fill."""
    return sorted(_PLACEHOLDER.findall(message) + re.findall(r"\{\{\w+\}\}", message))


def catalog_problems(path: Path, expected: list[str], code: bool) -> list[Problem]:
    """Untranslated, fuzzy, obsolete, missing and unexpected entries; placeholder mismatches."""
    where = str(path.relative_to(REPO_ROOT))
    if not path.exists():
        return [Problem(where, "the catalog is missing: run ./book translate update")]
    problems = []
    entries = read_po(path.read_text(encoding="utf-8"))
    present = {e.msgid for e in entries if not e.obsolete}
    for message in dict.fromkeys(expected):
        if message not in present:
            problems.append(Problem(where, f"the English message {message[:60]!r} is not in the catalog: "
                                           "run ./book translate update"))
    for e in entries:
        short = e.msgid[:60].replace("\n", " ")
        if e.obsolete:
            problems.append(Problem(where, f"obsolete entry {short!r}: reuse its text, then ./book translate update --prune"))
        elif e.msgid not in expected:
            problems.append(Problem(where, f"{short!r} is no longer in the English: run ./book translate update"))
        elif not e.msgstr:
            problems.append(Problem(where, f"untranslated: {short!r}"))
        elif e.fuzzy:
            problems.append(Problem(where, f"fuzzy (the English changed): {short!r}"))
        elif code and placeholders(e.msgid) != placeholders(e.msgstr):
            problems.append(Problem(where, f"placeholders {placeholders(e.msgstr)} differ from the English "
                                           f"{placeholders(e.msgid)} in {short!r}"))
    return problems


def term_problems(pairs: list[tuple[str, str, str]]) -> list[Problem]:
    """Translations that break the term table (:func:`armbook.glossary.term_table`).

    ``pairs`` holds (where, English, Chinese). A Chinese text must not use a term's forbidden
    renderings; where the English uses one of the core terms, the Chinese uses its standard term.
    """
    from armbook.glossary import term_table

    problems = []
    pairs = [(where, re.sub(r"`[^`]*`|\$[^$]*\$|\]\([^)]*\)", " ", english), chinese) for where, english, chinese in pairs]
    for term in term_table():
        for where, english, chinese in pairs:
            for wrong in term.avoid:
                if wrong in chinese:
                    problems.append(Problem(where, f"{wrong!r} for {term.english!r}: the term table says "
                                                   f"{term.chinese!r} (in {chinese[:50]!r})"))
            if term.required and term.pattern.search(english) and not any(c in chinese for c in term.accepted):
                problems.append(Problem(where, f"the English says {term.english!r} but the Chinese has none of "
                                               f"{list(term.accepted)} (in {chinese[:50]!r})"))
    return problems


def orphan_catalogs() -> list[Problem]:
    """Catalogs that belong to nothing: a chapter or a module that was renamed or removed, or a
    module that no longer has messages (and Chinese notebooks without an English one)."""
    from armbook.translation import CODE_LOCALE_DIR, NOTEBOOK_LOCALE_DIR, ZH_DIR, code_modules

    chapters = {p.stem for p in english_notebooks()}
    modules = set(code_modules())
    found = [p for p in sorted(NOTEBOOK_LOCALE_DIR.glob("*.po")) if p.stem not in chapters]
    found += [p for p in sorted(CODE_LOCALE_DIR.glob("*.po")) if p.stem not in modules]
    found += [p for p in sorted(ZH_DIR.glob("*.ipynb")) if p.stem not in chapters]
    return [Problem(str(p.relative_to(REPO_ROOT)), "belongs to no English notebook or module with messages: "
                    "remove it (or restore what it translates)") for p in found]


def check(chapters: list[str] | None = None) -> list[Problem]:
    """Everything that keeps the Chinese edition from being complete and in step."""
    import nbformat

    chapters = chapters or []
    problems, pairs = [], []
    for english in select_notebooks(english_notebooks(), chapters):
        path = notebook_catalog_path(english)
        expected = [m for m, _ in notebook_messages(english)]
        problems += catalog_problems(path, expected, code=False)
        pairs += [(str(path.relative_to(REPO_ROOT)), m, t) for m, t in translations(path).items()]
        target = chinese_path(english)
        if not target.exists():
            problems.append(Problem(str(target.relative_to(REPO_ROOT)), "missing: run ./book translate build"))
            continue
        existing = nbformat.read(target, as_version=4)
        if normalised(chinese_notebook(english, existing)) != normalised(existing):
            problems.append(Problem(str(target.relative_to(REPO_ROOT)),
                                    "out of date with the English notebook or its catalog: run ./book translate build"))
    problems += orphan_catalogs() if not chapters else []
    seen: dict[str, tuple[str, str]] = {}
    for module, source in selected_modules(chapters).items():
        path = code_catalog_path(module)
        problems += catalog_problems(path, [m for m, _ in code_messages(source)], code=True)
        for message, text in translations(path).items():
            pairs.append((str(path.relative_to(REPO_ROOT)), message, text))
            if message in seen and seen[message][1] != text:
                problems.append(Problem(str(path.relative_to(REPO_ROOT)),
                                        f"{message[:50]!r} is translated differently in {seen[message][0]}"))
            seen.setdefault(message, (module, text))
    problems += term_problems(pairs)
    return problems

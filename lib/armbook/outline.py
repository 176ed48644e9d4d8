"""The book's outline, read from the notebooks: each chapter's core, exercises and deep dives.

A chapter's **core** is every cell before its first ``## Deep dive: ...`` heading; the deep
dives come after the summary and nothing later depends on them. Exercises are the headings
``## Exercise N.k: ...``, write-it-yourself cells the headings ``## Write it yourself: ...``.
Text inside ``<details>`` (hints, solutions, answers) is folded away and not counted as reading.

The reading time is an estimate with one stated assumption: technical prose read with its
cells run at :data:`WORDS_PER_MINUTE`; practice time is :data:`MINUTES_PER_EXERCISE` for each
exercise and write-it-yourself cell. The front page prints this table; the tests check the
structure it reads.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from pathlib import Path

from armbook.export import book_notebooks
from armbook.language import language, tr

#: Words of core prose per minute of reading, cells run and looked at included (an assumption).
WORDS_PER_MINUTE = 100
#: Minutes for one exercise or write-it-yourself cell (an assumption).
MINUTES_PER_EXERCISE = 5

EXERCISE = re.compile(r"^## Exercise (\d+)\.(\d+): (.+)$", re.M)
WRITE_IT = re.compile(r"^## Write it yourself: (.+)$", re.M)
DEEP_DIVE = re.compile(r"^## Deep dive: (.+)$", re.M)
_FOLDED = re.compile(r"<details>.*?</details>", re.S)


@dataclass(frozen=True)
class ChapterOutline:
    """What one notebook holds: its title, the size of its core and its practice and deep dives."""

    notebook: str
    title: str
    core_words: int
    core_lines: int
    exercises: tuple[str, ...]
    write_it_yourself: tuple[str, ...]
    deep_dives: tuple[str, ...]

    @property
    def reading_minutes(self) -> int:
        """Core words / WORDS_PER_MINUTE, rounded up to whole minutes."""
        return math.ceil(self.core_words / WORDS_PER_MINUTE)

    @property
    def practice_minutes(self) -> int:
        """MINUTES_PER_EXERCISE for every exercise and write-it-yourself cell."""
        return MINUTES_PER_EXERCISE * (len(self.exercises) + len(self.write_it_yourself))


def notebook_sources(path: Path | str, cell_type: str | None = None) -> list[str]:
    """The source of every cell (or every ``cell_type`` cell) of a v4 ``.ipynb``, read as plain JSON:
    the strings nbformat.read gives, without importing nbformat (a second of a fresh kernel's time)."""
    nb = json.loads(Path(path).read_text(encoding="utf-8"))
    return ["".join(c["source"]) if isinstance(c["source"], list) else c["source"]
            for c in nb["cells"] if cell_type is None or c["cell_type"] == cell_type]


def chapter_outline(path: Path | str) -> ChapterOutline:
    """Read the outline of one notebook (``path`` to its ``.ipynb``)."""
    path = Path(path)
    sources = notebook_sources(path, "markdown")
    text = "\n".join(sources)
    title = next((line[2:].strip() for line in text.splitlines() if line.startswith("# ")), path.stem)
    core = []
    for source in sources:
        if DEEP_DIVE.search(source):
            break
        core.append(_FOLDED.sub("", source))
    return ChapterOutline(
        notebook=path.name,
        title=title,
        core_words=sum(len(s.split()) for s in core),
        core_lines=sum(len(s.splitlines()) for s in core),
        exercises=tuple(f"{m[0]}.{m[1]}: {m[2]}" for m in EXERCISE.findall(text)),
        write_it_yourself=tuple(WRITE_IT.findall(text)),
        deep_dives=tuple(DEEP_DIVE.findall(text)),
    )


def book_outline(folder: Path | None = None) -> list[ChapterOutline]:
    """The outline of every chapter (the front page, ``00_...``, left out), in reading order."""
    return [chapter_outline(p) for p in book_notebooks(folder) if not p.name.startswith("00_")]


def _chinese_headings(notebook: str) -> dict[str, str]:
    """English heading -> Chinese heading of one chapter, from its notebook catalog (none: {})."""
    from armbook.translation import NOTEBOOK_LOCALE_DIR, translations

    return translations(NOTEBOOK_LOCALE_DIR / f"{Path(notebook).stem}.po")


def _deep_dive_name(chinese_heading: str) -> str:
    """A translated ``Deep dive: name`` heading without its "Deep dive" label."""
    return re.split(r"[：:]\s*", chinese_heading, maxsplit=1)[-1].strip()


def _practice(o: ChapterOutline) -> str:
    exercises, written = len(o.exercises), len(o.write_it_yourself)
    if exercises and written:
        text = tr("{exercises} exercises, {written} write-it-yourself", exercises=exercises, written=written)
    elif exercises:
        text = tr("{exercises} exercises", exercises=exercises)
    elif written:
        text = tr("none, {written} write-it-yourself", written=written)
    else:
        text = tr("none")
    return text + (tr(" (~{minutes} min)", minutes=o.practice_minutes) if o.practice_minutes else "")


def learning_map_table(outlines: list[ChapterOutline]) -> str:
    """A Markdown table: chapter, core reading time, practice, and the deep dives.

    In the Chinese edition the chapter titles and the deep dives' names come from the chapters'
    catalogs (English where a heading has no translation yet); the counts are the English
    source's, so the reading time is the English text's.
    """
    chinese = language() == "zh"
    rows = [tr("| Chapter | Core reading | Practice | Deep dives (optional) |"), "|---|---|---|---|"]
    for o in outlines:
        title, dives = o.title, list(o.deep_dives)
        if chinese:
            headings = _chinese_headings(o.notebook)
            title = headings.get(title, title)
            dives = [_deep_dive_name(headings[f"Deep dive: {d}"]) if f"Deep dive: {d}" in headings else d
                     for d in dives]
        reading = tr("~{minutes} min ({words} words)", minutes=o.reading_minutes, words=o.core_words)
        dives_text = ("；" if chinese else "; ").join(dives) or tr("none")
        rows.append(f"| [{title}]({o.notebook}) | {reading} | {_practice(o)} | {dives_text} |")
    rows.append("\n" + tr("Times at {wpm} words a minute of core prose and {minutes} minutes per exercise or "
                          "write-it-yourself cell.", wpm=WORDS_PER_MINUTE, minutes=MINUTES_PER_EXERCISE))
    return "\n".join(rows)

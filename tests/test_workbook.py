"""The book as a workbook: checked exercises in every chapter, a check for every write-it-yourself
cell, a core that reads in about 25 minutes and deep dives after it (read from the notebooks)."""

from __future__ import annotations

import importlib
import pkgutil
import re
from pathlib import Path

import nbformat
import pytest

import armbook.exercises
from armbook.export import book_notebooks
from armbook.outline import DEEP_DIVE, EXERCISE, WORDS_PER_MINUTE, WRITE_IT, book_outline

TESTS = Path(__file__).resolve().parent
CHAPTERS = [p for p in book_notebooks() if re.match(r"(0[1-9]|1[01])_", p.name)]
#: The write-it-yourself cells the workbook issue asks for: chapter -> how many at least.
WRITE_IT_YOURSELF = {"03": 1, "06": 1, "07": 1, "08": 2, "09": 1}
#: The source chapter's four exercises, in the chapters that hold them.
SOURCE_EXERCISES = {"03": ("3.1", 2), "04": ("4.1", 1), "06": ("6.1", 3), "07": ("7.1", 4)}
#: About 25 minutes of core reading.
MAX_CORE_WORDS = 25 * WORDS_PER_MINUTE


def cells(path):
    return nbformat.read(path, as_version=4).cells


def code_after(all_cells, k):
    """The code cells after markdown cell ``k``, up to the next markdown cell with a heading."""
    found = []
    for cell in all_cells[k + 1:]:
        if cell.cell_type == "markdown" and re.search(r"^#{1,3} ", cell.source, re.M):
            break
        if cell.cell_type == "code":
            found.append(cell)
    return found


def stdout(cell) -> str:
    return "".join(o.get("text", "") for o in cell.outputs if o.output_type == "stream")


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_every_chapter_has_at_least_two_checked_exercises_in_reading_order(path):
    number = int(path.name[:2])
    found = [(int(n), int(k)) for cell in cells(path) if cell.cell_type == "markdown"
             for n, k, _ in EXERCISE.findall(cell.source)]
    assert len(found) >= 2, f"{path.name} has {len(found)} exercises; the workbook asks for at least two"
    assert found == [(number, k) for k in range(1, len(found) + 1)], (
        f"{path.name}: exercises must be numbered {number}.1, {number}.2, ... in reading order, found {found}")


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_every_exercise_has_a_hint_a_folded_solution_and_a_checker_cell(path):
    all_cells = cells(path)
    for k, cell in enumerate(all_cells):
        if cell.cell_type != "markdown":
            continue
        for n, i, title in EXERCISE.findall(cell.source):
            where = f"{path.name}, Exercise {n}.{i} ({title})"
            assert "<details><summary>Hint</summary>" in cell.source, f"{where} has no folded hint"
            assert "<details><summary>Solution</summary>" in cell.source, f"{where} has no folded solution"
            code = code_after(all_cells, k)
            calls = [c for c in code if f"check_exercise_{n}_{i}(" in c.source]
            assert calls, f"{where}: no code cell after it calls check_exercise_{n}_{i}"
            out = stdout(calls[0])
            assert re.search(r"^(All correct\.|Not quite;)", out, re.M), f"{where}: the stored output is no checker feedback"


@pytest.mark.parametrize("chapter,expected", SOURCE_EXERCISES.items())
def test_the_source_chapters_exercises_say_where_they_come_from(chapter, expected):
    path = next(p for p in CHAPTERS if p.name.startswith(chapter))
    number, source = expected
    text = next(c.source for c in cells(path) if c.cell_type == "markdown" and f"## Exercise {number}:" in c.source)
    assert re.search(rf"exercise {source} of the source chapter", text, re.I), (
        f"{path.name}: Exercise {number} should say that it is exercise {source} of the source chapter")


def checkers() -> dict[str, object]:
    found = {}
    for info in pkgutil.iter_modules(armbook.exercises.__path__):
        module = importlib.import_module(f"armbook.exercises.{info.name}")
        found |= {name: getattr(module, name) for name in dir(module)
                  if re.fullmatch(r"(check_exercise_\d+_\d+|compare_\w+)", name)
                  and getattr(getattr(module, name), "__module__", "") == module.__name__}
    return found


def test_every_checker_is_used_by_a_chapter_and_tested():
    notebooks = "\n".join(c.source for p in CHAPTERS for c in cells(p) if c.cell_type == "code")
    tests = "\n".join(p.read_text() for p in TESTS.glob("test_*.py"))
    names = checkers()
    assert len([n for n in names if n.startswith("check_exercise_")]) >= 20
    for name in names:
        assert re.search(rf"\b{name}\(", notebooks), f"{name} is used by no chapter"
        assert re.search(rf"\b{name}\b", tests), f"{name} has no test (accept and reject cases)"


@pytest.mark.parametrize("chapter,count", WRITE_IT_YOURSELF.items())
def test_every_write_it_yourself_cell_is_checked_and_the_stored_version_passes(chapter, count):
    path = next(p for p in CHAPTERS if p.name.startswith(chapter))
    all_cells = cells(path)
    found = 0
    for k, cell in enumerate(all_cells):
        if cell.cell_type != "markdown" or not WRITE_IT.search(cell.source):
            continue
        found += 1
        title = WRITE_IT.search(cell.source).group(1)
        checks = [c for c in code_after(all_cells, k) if re.search(r"\bcompare_\w+\(", c.source)]
        assert checks, f"{path.name}, write it yourself: {title}: no compare_... check follows"
        assert all(re.search(r"^All correct\.", stdout(c), re.M) for c in checks), (
            f"{path.name}, write it yourself: {title}: the stored reader's version must pass its check")
    assert found >= count, f"{path.name} has {found} write-it-yourself cells, expected at least {count}"


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_deep_dives_come_after_the_core(path):
    headings = [line for c in cells(path) if c.cell_type == "markdown" for line in c.source.splitlines()
                if line.startswith("## ")]
    dives = [k for k, h in enumerate(headings) if DEEP_DIVE.match(h)]
    if not dives:
        return
    core, after = headings[:dives[0]], headings[dives[0]:]
    assert "## Summary" in core, f"{path.name}: the deep dives must come after the summary"
    strays = [h for h in after if not DEEP_DIVE.match(h)]
    assert not strays, f"{path.name}: core sections after the first deep dive: {strays}"
    for c in cells(path):
        for m in DEEP_DIVE.finditer(c.source if c.cell_type == "markdown" else ""):
            rest = [line for line in c.source[m.end():].splitlines() if line.strip()]
            assert rest and re.match(r"^\*[^*].*", rest[0]), (
                f"{path.name}, deep dive {m.group(1)!r}: open with one italic line saying what it is for")


@pytest.mark.parametrize("outline", [o for o in book_outline() if o.notebook[:2] in {f"{n:02d}" for n in range(1, 11)}],
                         ids=lambda o: o.notebook)
def test_each_core_reads_in_about_25_minutes(outline):
    assert outline.core_words <= MAX_CORE_WORDS, (
        f"{outline.notebook}: the core has {outline.core_words} words ({outline.reading_minutes} min at "
        f"{WORDS_PER_MINUTE} words a minute); move detail to a deep dive")


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_no_demo_authoring_notes_in_the_student_text(path):
    text = "\n".join(c.source for c in cells(path) if c.cell_type == "markdown")
    assert not re.search(r"Demo\.offline|\.offline\(", text), f"{path.name}: a demo-authoring note in the student text"


def test_the_stale_results_pitfall_is_taught_once_in_chapter_3():
    heading = re.compile(r"^## Pitfall: stale", re.M)
    owners = [p.name for p in CHAPTERS for c in cells(p) if c.cell_type == "markdown" and heading.search(c.source)]
    assert owners == ["03_forward_kinematics.ipynb"], owners

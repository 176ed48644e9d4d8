"""The concept map and glossary: complete, rendered faithfully, and every link and function real."""

import re

import nbformat
import pytest
from nbconvert.filters import markdown2html

from armbook.export import rewrite_links
from armbook.glossary import (CONCEPTS, GLOSSARY, NOTEBOOKS_DIR, CheckReport, Entry, check_entries, markdown_table,
                              resolve)

ALL = CONCEPTS + GLOSSARY
CJK = re.compile(r"[\u4e00-\u9fff]")

#: The source chapter's concept table (section 4.13): a word of each English term, and its Chinese term.
SECTION_4_13 = [("link", "连杆"), ("joint", "关节"), ("dof", "自由度"), ("pose", "位姿"), ("tcp", "工具中心点"),
                ("workspace", "工作空间"), ("fk", "正运动学"), ("ik", "逆运动学"), ("jacobian", "雅可比矩阵"),
                ("singularity", "奇异位形"), ("redundancy", "冗余")]

#: Terms the glossary must hold (English word, Chinese term).
REQUIRED_GLOSSARY = [("hinge", "旋转关节"), ("prismatic", "移动关节"), ("spherical wrist", "球面腕"),
                     ("end effector", "末端执行器"), ("homogeneous transform", "齐次变换"), ("quaternion", "四元数"),
                     ("dh parameters", "DH 参数"), ("damped least squares", "阻尼最小二乘"), ("pseudo-inverse", "伪逆"),
                     ("null space", "零空间"), ("manipulability", "可操作度"), ("singular value", "奇异值")]


def _words(term: str) -> set[str]:
    return {w.lower() for w in re.findall(r"[A-Za-z][A-Za-z-]*", term)}


def test_every_entry_checks_out():
    report = check_entries(ALL)
    assert report.ok, str(report)
    assert str(report) == f"all {len(ALL)} links and functions verified"


@pytest.mark.parametrize("entry", ALL, ids=lambda e: e.term)
def test_entry_notebook_exists_and_function_imports(entry):
    assert (NOTEBOOKS_DIR / entry.notebook).is_file()
    assert callable(resolve(entry.function)) or isinstance(resolve(entry.function), property)


def test_the_concept_table_of_section_4_13_is_complete_and_in_order():
    assert len(CONCEPTS) == len(SECTION_4_13)
    for entry, (word, chinese) in zip(CONCEPTS, SECTION_4_13):
        assert word in _words(entry.term), (entry.term, word)
        assert entry.chinese == chinese
        assert entry.in_mujoco, f"{entry.term} has no MuJoCo counterpart"


def test_the_glossary_holds_the_required_terms_and_is_long_enough():
    assert 30 <= len(GLOSSARY) <= 50
    for word, chinese in REQUIRED_GLOSSARY:
        matches = [e for e in GLOSSARY if word in e.term.lower()]
        assert matches, f"no glossary entry for {word!r}"
        assert matches[0].chinese == chinese, (word, matches[0].chinese)


def test_chinese_terms_meanings_and_names_are_sound():
    terms = [e.term.lower() for e in ALL]
    assert len(terms) == len(set(terms)), "a term is listed twice"
    for e in ALL:
        assert e.chinese.strip() and CJK.search(e.chinese), f"{e.term}: Chinese term {e.chinese!r}"
        assert e.meaning.strip() and "\n" not in e.meaning and len(e.meaning) <= 120, e.term
        assert re.fullmatch(r"\d\d_[a-z0-9_]+\.ipynb", e.notebook), e.notebook
        assert e.function.startswith("armbook."), e.function


def test_render_holds_every_term_and_link():
    for entries in (CONCEPTS, GLOSSARY):
        table = markdown_table(entries)
        lines = table.splitlines()
        assert len(lines) == len(entries) + 2  # header, rule, one row each
        assert all(line.startswith("| ") and line.endswith(" |") for line in lines[:1] + lines[2:])
        for e, line in zip(entries, lines[2:]):
            for text in (e.term, e.chinese, e.meaning, e.function):
                assert text.replace("|", "\\|") in line, (text, line)  # a pipe in a cell is escaped
            assert f"[{e.chapter}]({e.notebook})" in line
            assert f"**{e.term.replace('|', chr(92) + '|')}**<br>{e.chinese} |" in line
    assert "In MuJoCo" in markdown_table(CONCEPTS) and "In MuJoCo" not in markdown_table(GLOSSARY)


def test_render_links_are_plain_notebook_links_that_the_html_book_resolves():
    """JupyterLab opens ``08_....ipynb`` links; the book's build leaves them as they are and MyST
    turns them into its pages (tests/test_export.py checks the built page)."""
    markdown = markdown_table(CONCEPTS)
    assert rewrite_links(markdown) == markdown
    html = markdown2html(markdown)
    assert 'href="08_inverse_kinematics.ipynb"' in html
    assert "<table>" in html and html.count("<tr>") == len(CONCEPTS) + 1
    glossary_html = markdown2html(markdown_table(GLOSSARY))
    assert "|L1 - L2|" in glossary_html and glossary_html.count("<tr>") == len(GLOSSARY) + 1  # escaped pipes survive


def test_render_escapes_pipes_and_refuses_nothing():
    e = Entry("a | b", "甲", "x | y", "04_workspace.ipynb", "armbook.workspace.annulus_radii")
    row = markdown_table([e]).splitlines()[2]
    assert row.count(" | ") == 3  # four columns, and the pipes inside the cells escaped
    assert "a \\| b" in row and "x \\| y" in row
    with pytest.raises(ValueError):
        markdown_table([])


def test_broken_entries_are_reported(tmp_path):
    nb = nbformat.v4.new_notebook()
    nb.cells.append(nbformat.v4.new_markdown_cell("# 1 · A chapter\n\nIt talks about links only."))
    nbformat.write(nb, tmp_path / "01_chapter.ipynb")
    good = Entry("Link", "连杆", "A rigid part.", "01_chapter.ipynb", "armbook.anatomy.body_tree")
    broken = [
        Entry("Missing notebook", "缺", "m.", "02_missing.ipynb", "armbook.ik.solve_ik"),
        Entry("Bad name", "名", "m.", "chapter.ipynb", "armbook.ik.solve_ik"),
        Entry("No module", "模", "m.", "01_chapter.ipynb", "armbook.no_such_module.f", aliases=("links",)),
        Entry("No function", "函", "m.", "01_chapter.ipynb", "armbook.ik.no_such_function", aliases=("links",)),
        Entry("Not armbook", "外", "m.", "01_chapter.ipynb", "numpy.linalg.pinv", aliases=("links",)),
        Entry("Unmentioned", "未", "m.", "01_chapter.ipynb", "armbook.ik.solve_ik"),
        Entry("No Chinese", "", "m.", "01_chapter.ipynb", "armbook.ik.solve_ik", aliases=("links",)),
        Entry("Link", "连杆", "Twice.", "01_chapter.ipynb", "armbook.anatomy.body_tree"),
    ]
    assert check_entries([good], tmp_path).ok
    report = check_entries([good, *broken], tmp_path)
    assert isinstance(report, CheckReport) and not report and report.count == 9
    text = str(report)
    assert not text.startswith("all")
    expected = {"Missing notebook": "does not exist", "Bad name": "not of the form", "No module": "does not import",
                "No function": "no_such_function", "Not armbook": "not inside the armbook package",
                "Unmentioned": "never mentions", "No Chinese": "empty chinese", "Link": "listed twice"}
    for term, phrase in expected.items():
        assert any(p.startswith(repr(term)) and phrase in p for p in report.problems), (term, report.problems)
    assert len(report.problems) == len(expected)
    assert check_entries([broken[5]], tmp_path, mentions=False).ok


def test_resolve_finds_modules_classes_and_methods():
    from armbook import fk, ik

    assert resolve("armbook.ik") is ik
    assert resolve("armbook.ik.solve_ik") is ik.solve_ik
    assert resolve("armbook.fk.KinematicChain.fk") is fk.KinematicChain.fk
    for bad in ("", "armbook..ik", "armbook.ik.solve_ik()", "os.path", 3):
        with pytest.raises(ValueError):
            resolve(bad)
    with pytest.raises(ImportError):
        resolve("armbook.nope")
    with pytest.raises(AttributeError, match="armbook.fk.KinematicChain has no attribute 'nope'"):
        resolve("armbook.fk.KinematicChain.nope")


def test_spellings_split_abbreviations_and_alternatives():
    assert set(CONCEPTS[2].spellings()) >= {"Degree of freedom (DOF)", "Degree of freedom", "DOF"}
    hinge = next(e for e in GLOSSARY if e.term.startswith("Hinge"))
    assert {"Hinge", "revolute joint"} <= set(hinge.spellings())


def test_the_chapter_notebook_runs_the_check_and_shows_both_tables():
    nb = nbformat.read(NOTEBOOKS_DIR / "12_concept_map.ipynb", as_version=4)
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    printed = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert f"all {len(ALL)} links and functions verified" in printed
    shown = [o.data["text/markdown"] for o in outputs if "text/markdown" in o.get("data", {})]
    assert markdown_table(CONCEPTS) in shown and markdown_table(GLOSSARY) in shown


def test_the_glossary_runs_in_chapter_order():
    chapters = [e.chapter for e in GLOSSARY]
    assert chapters == sorted(chapters)


def test_the_chinese_edition_shows_the_chinese_term_first_and_the_meaning_in_chinese():
    from armbook.language import set_language

    english = markdown_table(CONCEPTS)
    try:
        set_language("zh")
        table = markdown_table(CONCEPTS)
        report = str(check_entries(ALL))  # still checks the English notebooks, from any folder
    finally:
        set_language("en")
    lines = table.splitlines()
    assert len(lines) == len(english.splitlines()) and CJK.search(lines[0]) and "Meaning" not in lines[0]
    for e, line in zip(CONCEPTS, lines[2:]):
        assert f"**{e.chinese}**<br>{e.term} |" in line
        assert e.meaning not in line and CJK.search(line.split(" | ")[1]), line
        assert f"[{e.chapter}]({e.notebook})" in line and f"`{e.function}`" in line
    assert CJK.search(report) and str(len(ALL)) in report
    assert markdown_table(CONCEPTS) == english  # English again once the language is back

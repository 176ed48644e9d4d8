"""The Chinese edition: complete, in step with the English source, and consistent in its terms.

The whole check (:func:`armbook.translation.check`) must come out clean: every message of every
catalog translated and not fuzzy, no obsolete entries, placeholders as in the English, the term
table respected, and every Chinese notebook what ``./book translate build`` makes of the English
one. The machinery itself is tested on small made-up inputs, including each way it must fail.
"""

from __future__ import annotations

import json
import re

import nbformat
import pytest
from armbook import language, translation, translation_checks
from armbook.glossary import CHINESE_TERM_RULES, GLOSSARY, term_table
from armbook.language import N_, in_language, read_po, set_language, tr
from armbook.markdown_messages import markdown_messages, markdown_units, translate_markdown
from armbook.translation import LANGUAGE_CELL, chinese_notebook, chinese_path, english_notebooks
from armbook.translation_checks import catalog_problems, check, placeholders, term_problems

CJK = re.compile(r"[\u4e00-\u9fff]")


@pytest.fixture(autouse=True)
def english_after():
    yield
    set_language("en")


# --- the whole edition ------------------------------------------------------------------------------


def test_the_chinese_edition_is_complete_and_in_step():
    problems = check()
    assert not problems, f"{len(problems)} problem(s):\n" + "\n".join(map(str, problems[:40]))


@pytest.mark.parametrize("english", english_notebooks(), ids=lambda p: p.stem)
def test_every_chapter_exists_in_chinese_with_the_same_code(english):
    zh = nbformat.read(chinese_path(english), as_version=4)
    en = nbformat.read(english, as_version=4)
    zh_code = [c.source for c in zh.cells if c.cell_type == "code"]
    en_code = [c.source for c in en.cells if c.cell_type == "code"]
    assert zh_code[0] == LANGUAGE_CELL
    assert zh_code[1:] == en_code, "code cells must be identical to the English ones"
    zh_text = "\n".join(c.source for c in zh.cells if c.cell_type == "markdown")
    assert len(CJK.findall(zh_text)) > 0.3 * len(re.sub(r"\s", "", zh_text)) / 3, "the prose is not Chinese"
    assert all(c.get("execution_count") for c in zh.cells if c.cell_type == "code"), \
        "every code cell has stored outputs from a run (./book execute notebooks/zh/...)"


@pytest.mark.parametrize("english", english_notebooks(), ids=lambda p: p.stem)
def test_the_chinese_pair_is_in_sync(english):
    import jupytext

    zh = chinese_path(english)
    text = zh.with_suffix(".py").read_text(encoding="utf-8")
    assert text == jupytext.writes(nbformat.read(zh, as_version=4), fmt="py:percent")


def test_the_code_catalogs_cover_every_module_with_messages():
    modules = translation.code_modules()
    assert {"exercises", "workspace", "live_text"} <= set(modules)
    for module in modules:
        assert translation.code_catalog_path(module).is_file(), module


# --- markdown messages ---------------------------------------------------------------------------------


SAMPLE = """# 4 · The workspace

**Learning goals.** After this chapter you can

1. say which points a planar arm can reach,
   and prove it;
2. find both elbows.

| a | b |
|---|---|
| 1 | 2 |

$$x = L_1 \\sin q_1$$

```
a --> b
```

<details><summary>Hint</summary>

Look at the radii.
</details>"""


def test_markdown_is_cut_into_paragraphs_headings_items_rows_and_fences():
    assert markdown_messages(SAMPLE) == [
        "4 · The workspace", "**Learning goals.** After this chapter you can",
        "say which points a planar arm can reach, and prove it;", "find both elbows.", "| a | b |", "| 1 | 2 |",
        "```\na --> b\n```", "<details><summary>Hint</summary>", "Look at the radii."]
    kept = [u.text for u in markdown_units(SAMPLE) if not u.message]
    assert kept == ["|---|---|", "$$x = L_1 \\sin q_1$$", "</details>"]


def test_a_quote_is_one_message_and_keeps_its_marker():
    quote = "> A quote over\n> two lines.\n\nAfter it."
    assert markdown_messages(quote) == ["A quote over two lines.", "After it."]
    assert translate_markdown(quote, lambda m: m.upper()) == "> A QUOTE OVER TWO LINES.\n\nAFTER IT."


def test_pad_counts_a_chinese_character_as_two_columns():
    assert language.pad("雅可比", 8) + "|" == "雅可比  |"
    assert language.pad("ab", 4, align=">") == "  ab"
    with pytest.raises(ValueError, match="align"):
        language.pad("ab", 4, align="^")
    with pytest.raises(ValueError, match="width"):
        language.pad("ab", 2.5)
    with pytest.raises(TypeError, match="text must be a string"):
        language.text_width(None)


def test_translated_markdown_keeps_the_structure():
    out = translate_markdown(SAMPLE, lambda m: f"<{m}>" if "radii" in m or m.startswith("say") else m)
    assert "1. <say which points a planar arm can reach, and prove it;>\n2. find both elbows." in out
    assert "\n\n<Look at the radii.>\n</details>" in out
    assert markdown_messages(translate_markdown(SAMPLE, lambda m: m)) == markdown_messages(SAMPLE)


def test_every_english_message_survives_a_round_trip():
    for english in english_notebooks():
        for cell in nbformat.read(english, as_version=4).cells:
            if cell.cell_type == "markdown":
                once = translate_markdown(cell.source, lambda m: m)
                assert markdown_messages(once) == markdown_messages(cell.source), english.name
                assert translate_markdown(once, lambda m: m) == once


# --- tr, catalogs and checks ----------------------------------------------------------------------------


def test_tr_formats_in_english_and_translates_in_chinese():
    assert tr("right: {text}", text="x") == "right: x"
    with in_language("zh"):
        assert tr("right: {text}", text="x") == "正确：x"
        assert tr("a message nobody translated, {n}", n=3) == "a message nobody translated, 3"
    assert language.language() == "en"
    assert N_("kept {as} written") == "kept {as} written"


def test_set_language_refuses_what_it_does_not_know():
    with pytest.raises(ValueError, match="code must be one of"):
        set_language("fr")
    with pytest.raises(TypeError, match="code must be a language code"):
        set_language(None)
    with pytest.raises(TypeError, match="message must be a string"):
        tr(3)


def test_chinese_figures_get_a_font_with_chinese_glyphs():
    import matplotlib

    import io
    import warnings

    import matplotlib.pyplot as plt

    set_language("zh")
    assert language.cjk_font() in language.CJK_FONTS
    assert matplotlib.rcParams["font.sans-serif"][1] == language.cjk_font()
    fig, ax = plt.subplots()
    ax.set_title("雅可比矩阵的奇异值 σ_min (m/rad)")
    ax.set_xlabel("关节角 q₁ [rad]")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # "Glyph ... missing from font(s) DejaVu Sans" would be raised
        fig.savefig(io.BytesIO(), format="png")
    plt.close(fig)


PO = '''msgid ""
msgstr ""
"Language: zh_CN\\n"

#: a.py:1
msgid "one {n}"
msgstr "一 {n}"

#, fuzzy
#| msgid "two"
msgid "two {n}"
msgstr "二"

msgid ""
"three, "
"continued"
msgstr ""

#~ msgid "gone"
#~ msgstr "没了"
'''


def test_read_po_reads_flags_continuations_and_obsolete_entries():
    entries = {e.msgid: e for e in read_po(PO)}
    assert set(entries) == {"one {n}", "two {n}", "three, continued", "gone"}
    assert entries["two {n}"].fuzzy and not entries["one {n}"].fuzzy
    assert entries["three, continued"].msgstr == ""
    assert entries["gone"].obsolete and entries["gone"].msgstr == "没了"


def test_a_catalog_of_a_removed_module_is_an_orphan():
    stray = translation.CODE_LOCALE_DIR / "no_such_module.po"
    stray.write_text("", encoding="utf-8")
    try:
        assert [p.where for p in translation_checks.orphan_catalogs()] == [str(stray.relative_to(translation.REPO_ROOT))]
    finally:
        stray.unlink()
    assert translation_checks.orphan_catalogs() == []


def test_catalog_problems_name_every_kind_of_gap(tmp_path):
    path = translation.REPO_ROOT / "build" / "test-catalog.po"
    path.parent.mkdir(exist_ok=True)
    try:
        path.write_text(PO.replace('msgstr "一 {n}"', 'msgstr "一"'), encoding="utf-8")
        problems = [p.what for p in catalog_problems(path, ["one {n}", "two {n}", "three, continued", "four"], code=True)]
    finally:
        path.unlink()
    text = "\n".join(problems)
    assert "'four' is not in the catalog" in text
    assert "fuzzy (the English changed): 'two {n}'" in text
    assert "untranslated: 'three, continued'" in text
    assert "obsolete entry 'gone'" in text
    assert "placeholders [] differ from the English ['n']" in text


def test_placeholders_include_the_page_scripts_doubled_ones():
    assert placeholders("a {x:.3f} and {{version}}") == ["x:.3f", "{{version}}"]


def test_the_term_table_catches_a_wrong_or_missing_term():
    assert len(term_table()) == len(GLOSSARY) + 11
    assert set(CHINESE_TERM_RULES) <= {t.english for t in term_table()}
    ok = term_problems([("x", "The Jacobian at `armbook.jacobian`", "雅可比矩阵")])
    assert ok == []
    wrong = term_problems([("x", "The Jacobian", "雅克比矩阵"), ("y", "The site and the workspace", "标记点与工作区域")])
    found = "\n".join(map(str, wrong))
    assert "'雅克比' for 'Jacobian'" in found
    assert "'站点'" not in found and "the English says 'Workspace'" in found and "'工作区域' for 'Workspace'" in found
    assert term_problems([("z", "a site", "一个站点")])[0].what.startswith("'站点' for 'Site'")


def test_a_changed_english_paragraph_makes_the_chinese_notebook_stale(tmp_path, monkeypatch):
    english = english_notebooks()[4]
    nb = json.loads(english.read_text(encoding="utf-8"))
    first = next(c for c in nb["cells"] if c["cell_type"] == "markdown")
    first["source"] = "".join(first["source"]) + "\n\nA new paragraph nobody has translated."
    changed = tmp_path / english.name
    changed.write_text(json.dumps(nb), encoding="utf-8")
    monkeypatch.setattr(translation, "notebook_catalog_path", lambda p: translation.NOTEBOOK_LOCALE_DIR / f"{p.stem}.po")
    zh = chinese_notebook(changed, nbformat.read(chinese_path(english), as_version=4))
    text = "\n".join("".join(c["source"]) for c in zh["cells"] if c["cell_type"] == "markdown")
    assert "A new paragraph nobody has translated." in text  # shown in English until translated
    expected = [m for m, _ in translation.notebook_messages(changed)]
    problems = catalog_problems(translation.notebook_catalog_path(english), expected, code=False)
    assert any("A new paragraph" in p.what for p in problems)

"""Checking that an exercise checker speaks Chinese in the Chinese edition and judges as in English.

The chapter tests give a list of answers, ``(checker, args)`` pairs, to
:func:`assert_same_verdicts_in_chinese`: it computes the English verdicts ``bool(checker(*args))``,
then, with the book in Chinese (``armbook.language.in_language("zh")``, which restores the
language after), asserts that every verdict is the same and that the feedback reads in Chinese:
it has CJK characters and none of the English markers ("WRONG", "right:"). It returns the English
verdicts, for the test to compare with the ones it expects; the chapter's own extra checks stay in
the test.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence

from armbook.language import in_language

CJK = re.compile(r"[\u4e00-\u9fff]")
RIGHT_MARK, WRONG_MARK = "  正确：", "  错误："  # mark()'s "  right: " and "  WRONG: " in Chinese
ENGLISH_MARKS = ("WRONG", "right:")


def has_cjk(text: str) -> bool:
    """Whether ``text`` holds at least one CJK (Chinese) character."""
    return CJK.search(text) is not None


def without_mark(line: str) -> str:
    """A feedback line without its leading Chinese "right"/"wrong" marker."""
    return line.removeprefix(RIGHT_MARK).removeprefix(WRONG_MARK)


def assert_chinese(text: str, *, forbidden: Iterable[str] = ()) -> None:
    """``text`` has Chinese in it, and neither the English markers nor any of ``forbidden``."""
    assert has_cjk(text), text
    for english in (*ENGLISH_MARKS, *forbidden):
        assert english not in text, text


def assert_same_verdicts_in_chinese(answers: Sequence[tuple[Callable, tuple]], *, every_line: bool = False,
                                    wrong_lines: bool = False, same_line_count: bool = False,
                                    forbidden: Iterable[str] = ()) -> list[bool]:
    """Check each ``(check, args)`` of ``answers`` in Chinese against English; return the English verdicts.

    In Chinese, ``check(*args)`` must give the English verdict, and its text (``str``, written when
    shown) must pass :func:`assert_chinese` with ``forbidden``. Optionally also: ``every_line``,
    every line is Chinese after its marker, not only the marker; ``wrong_lines``, each line marked
    wrong is; ``same_line_count``, it has as many lines as the English feedback.
    """
    forbidden = tuple(forbidden)
    english = [check(*args) for check, args in answers]
    verdicts = [bool(feedback) for feedback in english]
    with in_language("zh"):
        for (check, args), in_english, verdict in zip(answers, english, verdicts, strict=True):
            feedback = check(*args)
            text = str(feedback)
            assert bool(feedback) == verdict, text
            assert_chinese(text, forbidden=forbidden)
            if same_line_count:
                assert len(feedback.lines) == len(in_english.lines), text
            for line in feedback.lines:
                if every_line or (wrong_lines and line.startswith(WRONG_MARK)):
                    assert has_cjk(without_mark(line)), line
    return verdicts

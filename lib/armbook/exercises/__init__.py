"""Checked exercises, one module per chapter in reading order: each checker says what is wrong.

Every checker recomputes the answer with the book's own helpers, so a wrong answer gets the
number it should have matched and the likely mistake, not just "wrong". The exercises are
numbered in reading order: 1 (chapter 3, the 2-link tip by hand), 2 (chapter 4, which points
a 2-link arm reaches), 3 (chapter 6, a numeric Jacobian), 4 (chapter 7, pinv and DLS near a
singularity).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class Feedback:
    """The verdict on an answer: one line per item, and whether all of it is right."""

    lines: list[str]
    all_correct: bool

    def __str__(self) -> str:
        head = "All correct." if self.all_correct else "Not quite; see the lines marked WRONG."
        return "\n".join([head, *self.lines])

    def _repr_pretty_(self, printer, cycle) -> None:
        printer.text(str(self))
